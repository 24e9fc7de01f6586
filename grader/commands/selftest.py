"""``grader selftest``: the student's command. Public scenarios only; never opens scenarios/hidden/."""
from __future__ import annotations

import sys
from pathlib import Path

from .common import (EXIT_UNGRADABLE, EXIT_USAGE, add_params_file_option, default_jobs, exit_code_for, load_or_exit,
                     params_file_of, print_summary)


def register(sub) -> None:
    p = sub.add_parser("selftest", help="test a submission on the public scenarios (students)")
    p.add_argument("submission", type=Path, help="your submission directory (controller.py, circle.py, diamond.py, or the same as .m files)")
    p.add_argument("--scenarios", nargs="+", type=Path, metavar="DIR",
                   help="public scenario directories or files (default: scenarios/public)")
    p.add_argument("--out", type=Path, default=Path("reports"), help="output directory (default: reports/)")
    p.add_argument("--junit", type=Path, metavar="FILE", help="also write JUnit XML, one test case per scenario")
    add_params_file_option(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from ..grade.pipeline import Ungradable, check_submission, grade_submission
    problems = check_submission(args.submission)
    if problems:
        print(f"grader selftest: {problems[0]}", file=sys.stderr)
        return EXIT_USAGE
    scenarios = load_or_exit(args.scenarios, include_hidden=False, submissions=[args.submission])
    if scenarios is None:
        return EXIT_USAGE
    try:
        results = grade_submission(args.submission, scenarios, args.out, audience="student",
                                   jobs=min(default_jobs(), len(scenarios)), progress=None,
                                   **params_file_of(args))
    except Ungradable as exc:
        print(f"grader selftest: {exc}", file=sys.stderr)
        return EXIT_UNGRADABLE
    print_summary(results)
    if args.junit:
        from ..report import write_junit
        write_junit(args.junit, [results])
    print(f"report: {args.out / results['submission'] / 'index.html'}")
    return exit_code_for([results])
