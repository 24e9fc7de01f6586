"""``grader grade``: the instructor's command. Public and hidden scenarios, one submission or a class."""
from __future__ import annotations

import sys
from pathlib import Path

from .common import (EXIT_USAGE, add_broker_options, add_hidden_feedback_option, add_params_file_option,
                     exit_code_for, grade_class, load_or_exit, positive_seconds, print_summary)


def register(sub) -> None:
    p = sub.add_parser("grade", help="grade submissions on public and hidden scenarios (instructors)")
    p.add_argument("submissions", nargs="+", type=Path,
                   help="submission directories, or one directory holding a submission per subdirectory")
    p.add_argument("--scenarios", nargs="+", type=Path, metavar="DIR",
                   help="scenario directories or files (default: scenarios/public and scenarios/hidden)")
    p.add_argument("--out", type=Path, default=Path("reports"), help="output directory (default: reports/)")
    p.add_argument("--jobs", type=int, default=None, help="submissions graded in parallel (default: CPUs)")
    p.add_argument("--allow-weak-isolation", action="store_true",
                   help="grade even without filesystem/network isolation (every report then says so)")
    p.add_argument("--junit", type=Path, metavar="FILE", help="also write JUnit XML, one test case per scenario")
    p.add_argument("--budget", type=positive_seconds("a budget", "--budget 600"), metavar="S",
                   help="CPU time, s, one submission may use for all its scenarios, spent in order; the "
                        "scenarios after it runs out get budget_exhausted (default: none; the course "
                        "file's budget_s for the queue, docs/course.md)")
    add_params_file_option(p)
    add_broker_options(p)
    p.add_argument("--audience", choices=("instructor", "student"), default="instructor",
                   help="instructor (the default): reports that name each hidden scenario's verdict, the class "
                        "page and grades.csv; student: exactly the student's view, as the queue mails it and "
                        "Gradescope shows it (--hidden-feedback), and no class page")
    add_hidden_feedback_option(p, "with --audience student, what the reports tell of a hidden scenario")
    p.set_defaults(func=run)



def expand_submissions(paths: list[Path]) -> list[Path]:
    """A directory without a controller (controller.py or controller.m) but with subdirectories
    is a class: its subdirectories."""
    from ..grade.layout import has_controller
    out = []
    for p in paths:
        if p.is_dir() and not has_controller(p) and any(c.is_dir() for c in p.iterdir()):
            out.extend(sorted(c for c in p.iterdir() if c.is_dir() and not c.name.startswith(".")))
        else:
            out.append(p)
    return out


def run(args) -> int:
    from ..grade.pipeline import check_submission
    submissions = expand_submissions(args.submissions)
    problems = [msg for s in submissions for msg in check_submission(s)]
    if problems:
        for msg in problems:
            print(f"grader grade: {msg}", file=sys.stderr)
        return EXIT_USAGE
    scenarios = load_or_exit(args.scenarios, include_hidden=True, submissions=submissions)
    if scenarios is None:
        return EXIT_USAGE
    results, failed = grade_class("grade", submissions, scenarios, args.out, args)
    if results is None:
        return failed
    from ..report import redact_for_students
    shown = [redact_for_students(r, args.hidden_feedback) for r in results] if args.audience == "student" else results
    for r in shown:
        print_summary(r)
    if args.junit:
        from ..report import write_junit
        feedback = args.hidden_feedback if args.audience == "student" else "verdict"
        write_junit(args.junit, [redact_for_students(r, feedback) for r in results])
    print(f"reports written to {args.out}/")
    return exit_code_for(results)
