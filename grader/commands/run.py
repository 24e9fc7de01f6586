"""``grader run``: one scenario, verbose, for debugging (instructors; may open any scenario)."""
from __future__ import annotations

import json
import sys
from pathlib import Path

from .common import EXIT_UNGRADABLE, EXIT_USAGE, exit_code_for


def register(sub) -> None:
    p = sub.add_parser("run", help="fly one scenario and show everything about it")
    p.add_argument("submission", type=Path)
    p.add_argument("--scenario", type=Path, required=True, metavar="FILE")
    p.add_argument("--out", type=Path, default=Path("reports"), help="output directory (default: reports/)")
    p.add_argument("--in-process", action="store_true",
                   help="no sandbox: only for trusted code such as the answer key")
    p.add_argument("--allow-weak-isolation", action="store_true")
    p.set_defaults(func=run)


def run(args) -> int:
    from ..grade.pipeline import Ungradable, check_submission, grade_submission
    from ..scenarios import ScenarioError, load_scenario
    problems = check_submission(args.submission)
    if problems:
        print(f"grader run: {problems[0]}", file=sys.stderr)
        return EXIT_USAGE
    try:
        scenario = load_scenario(args.scenario)
    except ScenarioError as err:
        print(str(err), file=sys.stderr)
        return EXIT_USAGE
    try:
        results = grade_submission(args.submission, [scenario], args.out, audience="instructor",
                                   allow_weak_isolation=args.allow_weak_isolation, in_process=args.in_process,
                                   progress=None)
    except Ungradable as exc:
        print(f"grader run: {exc}", file=sys.stderr)
        return EXIT_UNGRADABLE
    entry = results["scenarios"][0]
    if results["isolation"].get("warning"):
        print(results["isolation"]["warning"])
    print(f"scenario  {entry['name']} ({entry['visibility']}): {entry['description']}")
    print(f"verdict   {entry['verdict']}  {'PASSED' if entry['passed'] else 'FAILED'}  "
          f"{entry['points']}/{entry['max_points']} points")
    print(f"flight    {entry.get('message', '')}")
    for reason in entry.get("reasons", []):
        print(f"reason    {reason}")
    for check in entry.get("checks", []):
        print(f"check     {'ok  ' if check['passed'] else 'FAIL'} {check['name']}: {check['detail']}")
    print("metrics   " + json.dumps(entry.get("metrics"), sort_keys=True))
    print("run       " + json.dumps(entry.get("run"), sort_keys=True))
    print(f"report    {args.out / results['submission'] / 'index.html'}")
    return exit_code_for([results])
