"""``grader calibrate``: grade a population on scenarios and show where the thresholds fall (instructors).

Writes OUT/index.html (the calibration page, hidden scenarios in full), OUT/calibration.json
(docs/calibration-json.md) and each member's own report under OUT/submissions/.
"""
from __future__ import annotations

import shlex
import sys
import urllib.parse
from pathlib import Path

from .common import (EXIT_OK, EXIT_UNGRADABLE, EXIT_USAGE, add_broker_options, add_params_file_option, grade_class,
                     load_or_exit)

DEFAULT_OUT = Path("reports") / "calibration"


def register(sub) -> None:
    p = sub.add_parser("calibrate", help="grade a population of submissions and suggest fair thresholds (instructors)")
    p.add_argument("submissions", nargs="+", type=Path,
                   help="submission directories, or one directory holding a submission per subdirectory")
    p.add_argument("--scenarios", nargs="+", type=Path, metavar="DIR",
                   help="scenario directories or files, hidden ones included (default: scenarios/public and "
                        "scenarios/hidden)")
    p.add_argument("--out", type=Path, default=DEFAULT_OUT, help=f"output directory (default: {DEFAULT_OUT}/)")
    p.add_argument("--target-pass", type=float, default=0.8, metavar="SHARE",
                   help="the share of the population that should pass, above 0 and at most 1 (default 0.8)")
    p.add_argument("--jobs", type=int, default=None, help="submissions graded in parallel (default: CPUs)")
    p.add_argument("--allow-weak-isolation", action="store_true",
                   help="grade even without filesystem/network isolation (every report then says so)")
    add_params_file_option(p)
    add_broker_options(p)
    p.set_defaults(func=run)


def population(paths: list[Path]) -> tuple[list[Path], list[str]]:
    """(the members, usage problems). A directory of subdirectories is a class (as grader grade takes it).

    A member that is not a submission (no controller, say) stays in: it is graded as
    invalid_submission, like any other failure. Only a population with no submission in
    it at all is a usage problem.
    """
    from .grade import expand_submissions
    from ..grade.pipeline import check_submission
    problems = [f"{p}: no such directory" for p in paths if not p.exists()]
    problems += [f"{p}: not a directory; name submission directories, or a directory holding them"
                 for p in paths if p.exists() and not p.is_dir()]
    if problems:
        return [], problems
    members = expand_submissions(paths)
    reasons = [problem for m in members for problem in check_submission(m)[:1]]
    if len(reasons) < len(members):
        return members, []
    if all(not any(m.iterdir()) for m in members):
        detail = "it is empty" if len(members) == 1 else "they are empty"
    else:
        detail = f"{len(members)} director{'y is' if len(members) == 1 else 'ies are'} not submissions: "
        detail += "; ".join(reasons[:3]) + (f"; and {len(reasons) - 3} more" if len(reasons) > 3 else "")
    return [], [f"no submission to calibrate with in {', '.join(map(str, paths))} ({detail}). A submission "
                "is a directory with controller.py, circle.py and diamond.py (or their .m files); name last "
                "year's submissions, or the shipped population: grader calibrate submissions/population"]


def _command_line(args, members_given: list[Path]) -> str:
    words = ["grader", "calibrate", *map(str, members_given)]
    if args.scenarios:
        words += ["--scenarios", *map(str, args.scenarios)]
    words += ["--target-pass", f"{args.target_pass:g}"]
    if args.out != DEFAULT_OUT:
        words += ["--out", str(args.out)]
    return shlex.join(words)


def print_calibration(doc: dict, out=None) -> None:
    """One block per scenario: pass rate, verdicts, each threshold with what it fails and its
    suggestion; on out (default: sys.stdout as it is at the call, not at import)."""
    out = sys.stdout if out is None else out
    from ..calibrate.stats import suggested_limit
    from ..report.format import number
    target = doc["target_pass"]
    for s in doc["scenarios"]:
        rate = "-" if s["pass_rate"] is None else f"{s['pass_rate']:.0%}"
        mix = ", ".join(f"{v} {n}" for v, n in s["verdicts"].items())
        print(f"{s['name']} ({s['visibility']}): passed {s['passed']}/{s['gradable']} ({rate}); {mix}", file=out)
        if not s["target_reachable"]:
            print(f"  no threshold reaches {target:.0%}: {s['needed']} must pass, {s['completed']} completed; "
                  "each suggestion below passes every completed flight", file=out)
        for m in s["metrics"]:
            if m["threshold"] is None:  # the page shows every metric; the terminal only what is scored
                continue
            line = (f"  {m['label']:<24} threshold {number(m['threshold'], m['metric']):>10}  "
                    f"fails {m['fails']} (alone {m['fails_alone']})")
            if m["suggested"]:
                line += f"  suggested {number(suggested_limit(m['suggested']), m['metric'])}"
            print(line, file=out)
            near = m.get("nearest") or {}
            sides = [f"{number(near[side]['value'], m['metric'])} {word} ({near[side]['submission']})"
                     for side, word in (("below", "passes"), ("above", "fails")) if near.get(side)]
            if sides:
                warn = (f"  AT THE EDGE: {', '.join(near['edge'])} within 5 % of it, decided by it alone"
                        if near.get("edge") else "")
                print(f"  {'':<24} nearest: {'; '.join(sides)}{warn}", file=out)


def run(args) -> int:
    from ..atomic import write_json_atomic, write_text_atomic
    from ..calibrate import calibration, render_page
    if not 0 < args.target_pass <= 1:
        print(f"grader calibrate: --target-pass is the share of the population that should pass, above 0 and "
              f"at most 1 (0.8 for 80 %), not {args.target_pass:g}", file=sys.stderr)
        return EXIT_USAGE
    members, problems = population(args.submissions)
    for msg in problems:
        print(f"grader calibrate: {msg}", file=sys.stderr)
    if problems:
        return EXIT_USAGE
    scenarios = load_or_exit(args.scenarios, include_hidden=True, submissions=members)
    if scenarios is None:
        return EXIT_USAGE
    results, failed = grade_class("calibrate", members, scenarios, args.out / "submissions", args)
    if results is None:
        return failed
    doc = calibration(results, scenarios, args.target_pass)
    links = {r["submission"]: f"submissions/{urllib.parse.quote(str(r['submission']))}/index.html"
             for r in results}
    write_json_atomic(args.out / "calibration.json", doc)
    write_text_atomic(args.out / "index.html", render_page(doc, command=_command_line(args, args.submissions),
                                                            links=links))
    print_calibration(doc)
    print(f"calibration written to {args.out}/index.html and {args.out}/calibration.json")
    lost = {}  # member -> why the grader could not grade it (on some scenario)
    for s in doc["scenarios"]:
        for r in s["submissions"]:
            if r["verdict"] == "ungradable":
                lost.setdefault(r["submission"], r["message"])
    if lost:
        print(f"grader calibrate: the grader could not grade {len(lost)} of {len(results)} submissions on every "
              "scenario; they are left out of the rates:", file=sys.stderr)
        for reason in sorted(set(lost.values()))[:3]:
            names = sorted(str(n) for n, why in lost.items() if why == reason)
            print(f"  {', '.join(names[:5])}{' and more' if len(names) > 5 else ''}: {reason}", file=sys.stderr)
        return EXIT_UNGRADABLE
    return EXIT_OK
