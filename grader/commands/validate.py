"""``grader validate``: check scenario files, and that the answer key passes each one."""
from __future__ import annotations

import sys
from pathlib import Path

from .common import EXIT_FAILED, EXIT_OK, EXIT_USAGE, PROJECT_ROOT


def register(sub) -> None:
    p = sub.add_parser("validate", help="check scenario files and fly the answer key on each")
    p.add_argument("files", nargs="+", type=Path, metavar="FILE")
    p.add_argument("--answer-key", type=Path, default=None,
                   help="the reference solution to fly (default: the scenario form's, submissions/reference or, "
                        "for the flightsim form, submissions/reference-flightsim)")
    p.set_defaults(func=run)


def run(args) -> int:
    from ..grade.pipeline import run_scenario
    from ..scenarios import ScenarioError, load_scenario
    bad = 0
    loaded = []
    for f in args.files:
        try:
            loaded.append(load_scenario(f))
        except ScenarioError as err:
            print(str(err), file=sys.stderr)
            bad += 1
    if bad:
        print(f"{bad} of {len(args.files)} scenario file(s) invalid", file=sys.stderr)
        return EXIT_USAGE
    failed = 0
    keys = {"functions": PROJECT_ROOT / "submissions" / "reference",
            "flightsim": PROJECT_ROOT / "submissions" / "reference-flightsim"}
    for s in loaded:
        entry = run_scenario(args.answer_key or keys[s.form], s, in_process=True).entry
        ok = entry["passed"]
        failed += not ok
        m = entry.get("metrics") or {}
        ct = m.get("completion_time_s")
        print(f"{'ok  ' if ok else 'FAIL'} {s.path}: answer key {entry['verdict']}"
              + (f", {ct:.2f} s" if ct is not None else "")
              + (f", rms {m['rms_error_m'] * 100:.1f} cm" if m.get("rms_error_m") is not None else ""))
        if not ok:
            for reason in entry.get("reasons", []):
                print(f"     {reason}")
    if failed:
        print(f"{failed} scenario(s) that the answer key cannot pass", file=sys.stderr)
    return EXIT_FAILED if failed else EXIT_OK
