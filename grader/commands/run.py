"""``grader run``: one scenario, verbose, for debugging (instructors; may open any scenario)."""
from __future__ import annotations

import json
import sys
from pathlib import Path

from .common import EXIT_UNGRADABLE, EXIT_USAGE, add_params_file_option, exit_code_for, params_file_of

OUTPUT_SHOWN = 4000  # characters of each captured stream printed; the report shows more


def register(sub) -> None:
    p = sub.add_parser("run", help="fly one scenario and show everything about it")
    p.add_argument("submission", type=Path)
    p.add_argument("--scenario", type=Path, required=True, metavar="FILE")
    p.add_argument("--out", type=Path, default=Path("reports"), help="output directory (default: reports/)")
    p.add_argument("--in-process", action="store_true",
                   help="no sandbox: only for trusted code such as the answer key")
    p.add_argument("--allow-weak-isolation", action="store_true")
    add_params_file_option(p)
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
    artifacts: dict = {}
    try:
        results = grade_submission(args.submission, [scenario], args.out, audience="instructor",
                                   allow_weak_isolation=args.allow_weak_isolation, in_process=args.in_process,
                                   progress=None, artifacts_out=artifacts, **params_file_of(args))
    except Ungradable as exc:
        print(f"grader run: {exc}", file=sys.stderr)
        return EXIT_UNGRADABLE
    entry = results["scenarios"][0]
    if results["isolation"].get("warning"):
        print(results["isolation"]["warning"])
    print(f"scenario  {entry['name']} ({entry['visibility']}): {entry['description']}")
    for condition in entry.get("conditions", []):
        print(f"condition {condition}")
    print(f"verdict   {entry['verdict']}  {'PASSED' if entry['passed'] else 'FAILED'}  "
          f"{entry['points']}/{entry['max_points']} points")
    print(f"flight    {entry.get('message', '')}")
    for reason in entry.get("reasons", []):
        print(f"reason    {reason}")
    for check in entry.get("checks", []):
        print(f"check     {'ok  ' if check['passed'] else 'FAIL'} {check['name']}: {check['detail']}")
    print("metrics   " + json.dumps(entry.get("metrics"), sort_keys=True))
    print("run       " + json.dumps(entry.get("run"), sort_keys=True))
    shown = artifacts.get(entry["name"])
    for label, text in (("stdout", shown.stdout if shown else ""), ("stderr", shown.stderr if shown else "")):
        if text.strip():
            cut = text if len(text) <= OUTPUT_SHOWN else text[:OUTPUT_SHOWN] + f"\n[... {len(text) - OUTPUT_SHOWN} characters more]"
            print(f"{label} of the student's code:\n" + "\n".join("  | " + line for line in cut.splitlines()))
    print(f"report    {args.out / results['submission'] / 'index.html'}")
    return exit_code_for([results])
