"""``grader gradescope build``: the autograder zip for a Gradescope programming assignment."""
from __future__ import annotations

import sys
from pathlib import Path

from .common import EXIT_OK, EXIT_USAGE, add_hidden_feedback_option, add_params_file_option, params_file_of


def register(sub) -> None:
    p = sub.add_parser("gradescope", help="Gradescope integration: build the autograder zip")
    verbs = p.add_subparsers(dest="gradescope_command", metavar="VERB")
    build = verbs.add_parser("build", help="write the autograder zip (setup.sh, run_autograder, grader, scenarios)")
    build.add_argument("--out", type=Path, default=Path("dist/gradescope-autograder.zip"), metavar="FILE",
                       help="the zip to write (default: dist/gradescope-autograder.zip)")
    build.add_argument("--hidden-visibility", choices=("hidden", "after_due_date"), default="after_due_date",
                       help="when students see the hidden scenarios' tests (default: after_due_date)")
    build.add_argument("--allow-weak-isolation", action="store_true",
                       help="grade even where the image offers no filesystem and network isolation (relying "
                            "on Gradescope's container; every report then says so); by default such a run is "
                            "ungradable")
    build.add_argument("--form", choices=("functions", "flightsim"), default="functions",
                       help="the assignment's form: functions (controller, circle, diamond; the default) or "
                            "flightsim (SE3Control and WaypointTraj: the scenarios of scenarios/flightsim/)")
    add_params_file_option(build)
    add_hidden_feedback_option(build, "what a hidden scenario's test tells the student")
    build.set_defaults(func=run_build)
    p.set_defaults(func=lambda args: (p.print_help(), EXIT_USAGE)[1])


def run_build(args) -> int:
    from ..gradescope import build_autograder
    try:
        path = build_autograder(args.out, hidden_visibility=args.hidden_visibility,
                                allow_weak_isolation=args.allow_weak_isolation, hidden_feedback=args.hidden_feedback,
                                form=args.form, **params_file_of(args))
    except (ValueError, FileNotFoundError) as exc:
        print(f"grader gradescope build: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except OSError as exc:
        print(f"grader gradescope build: could not write {args.out}: {exc.strerror}", file=sys.stderr)
        return EXIT_USAGE
    print(f"autograder written to {path}; upload it in the assignment's Configure Autograder page")
    return EXIT_OK
