"""The ``grader`` command line. Each verb lives in its own module and registers itself here.

Exit codes: 0 all passed, 1 something failed, 2 bad usage or a bad scenario file,
3 ungradable (the grader's own failure).
"""
from __future__ import annotations

import argparse
import importlib
import sys

EXIT_OK, EXIT_FAILED, EXIT_USAGE, EXIT_UNGRADABLE = 0, 1, 2, 3

# Modules that define register(subparsers); each sets args.func(args) -> exit code.
COMMAND_MODULES = [
    "grader.commands.simulate",
    "grader.commands.grade",
    "grader.commands.selftest",
    "grader.commands.run",
    "grader.commands.validate",
    "grader.commands.queue",
    "grader.commands.status",
    "grader.commands.kit",
    "grader.commands.gradescope",
    "grader.commands.similarity",
    "grader.commands.gradebook",
    "grader.commands.calibrate",
    "grader.commands.scenario",
    "grader.commands.worker",
]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="grader", description=__doc__.splitlines()[0])
    from . import __version__
    parser.add_argument("--version", action="version", version=f"quadgrader {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMAND_MODULES:
        importlib.import_module(name).register(sub)
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return EXIT_USAGE
    try:
        return int(args.func(args))
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return EXIT_UNGRADABLE
    except BrokenPipeError:  # output piped into head or a closed pager: not an error of ours
        sys.stderr.close()
        return EXIT_OK


if __name__ == "__main__":
    sys.exit(main())
