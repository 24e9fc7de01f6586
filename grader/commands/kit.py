"""``grader kit``: build the archive an instructor hands to students (no hidden scenarios, no answer key)."""
from __future__ import annotations

import sys
from pathlib import Path

from .common import EXIT_OK, EXIT_USAGE


def register(sub) -> None:
    p = sub.add_parser("kit", help="build the student kit: grader, simulator, public scenarios, starter, guide")
    p.add_argument("--out", type=Path, default=Path("dist/quadgrader-student-kit.zip"), metavar="FILE",
                   help="the archive to write, .zip or .tar.gz (default: dist/quadgrader-student-kit.zip)")
    p.add_argument("--language", choices=("python", "matlab"), default="python",
                   help="the students' language: which starter the kit ships (default: python; matlab ships "
                        "submissions/starter-matlab, graded by GNU Octave)")
    p.add_argument("--form", choices=("functions", "flightsim"), default="functions",
                   help="the assignment's form: functions (controller, circle, diamond; the default) or "
                        "flightsim (the course's Python since 2020: SE3Control and WaypointTraj on the "
                        "Crazyflie; ships submissions/starter-flightsim and scenarios/flightsim/public)")
    p.add_argument("--starter", default=None, metavar="DIR",
                   help="the starter submission, relative to the project (default: the language's, "
                        "submissions/starter or submissions/starter-matlab)")
    p.set_defaults(func=run)


def run(args) -> int:
    from ..kit import STARTERS, KitError, build_kit
    try:
        if args.form == "flightsim" and args.language == "matlab":
            raise KitError("the flightsim form is Python: leave out --language matlab")
        default = STARTERS["flightsim" if args.form == "flightsim" else args.language]
        path = build_kit(args.out, starter=args.starter or default)
    except (KitError, ValueError) as exc:
        print(f"grader kit: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except OSError as exc:
        print(f"grader kit: could not write {args.out}: {exc.strerror}", file=sys.stderr)
        return EXIT_USAGE
    print(f"student kit written to {path}")
    return EXIT_OK
