"""What a user waits for, this tree against another revision, side by side in one run.

Each command is run as a user runs it (a fresh `python -m grader ...` from the tree's root),
this tree and REV in turn (A B, then B A, ...), and the medians and their ratio are printed:
  - grader selftest submissions/reference        (a student's self-test, Python)
  - grader selftest submissions/reference-matlab (the same, Matlab, through Octave)
  - grader calibrate submissions/population      (an instructor's calibration, every shipped scenario)
  - with --suite, the whole test suite (the README's command), once per tree.
REV's tree is a copy of its files (git archive), given this checkout's fetched plotting
library so that both write reports the same way; each tree grades its own submissions on
its own scenarios: what a user of that version waits for.

    python bench/bench_waits.py --against REV [--repeat N] [--suite] [--only selftest|calibrate]
"""
from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from bench_sandbox import tree_at

ROOT = Path(__file__).resolve().parents[1]
LIBRARY = Path("grader/report/vendor/plotly-gl3d.min.js")
COMMANDS = {
    "selftest reference": ("selftest", ["selftest", "submissions/reference"]),
    "selftest reference-matlab": ("selftest", ["selftest", "submissions/reference-matlab"]),
    "calibrate population": ("calibrate", ["calibrate", "submissions/population"]),
}


def wall_s(tree: Path, argv: list, reports: bool = True) -> float:
    """Wall time of one command in tree, s (its reports, if it writes any, in a temporary directory)."""
    with tempfile.TemporaryDirectory() as out:
        t0 = time.perf_counter()
        done = subprocess.run(argv + (["--out", out] if reports else []), cwd=tree, capture_output=True, text=True)
        took = time.perf_counter() - t0
    if done.returncode not in (0, 1):  # 1: some scenario failed, which a calibration expects
        raise SystemExit(f"{' '.join(argv)} in {tree} failed ({done.returncode}):\n{done.stderr[-2000:]}")
    return took


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--against", metavar="REV", required=True)
    ap.add_argument("--repeat", type=int, default=3, help="runs of each command in each tree")
    ap.add_argument("--only", choices=("selftest", "calibrate"), help="only these commands")
    ap.add_argument("--suite", action="store_true", help="also the whole test suite, once in each tree")
    args = ap.parse_args()
    theirs = tree_at(args.against)
    if (ROOT / LIBRARY).is_file():
        shutil.copyfile(ROOT / LIBRARY, theirs / LIBRARY)
    trees = {"this tree": ROOT, args.against: theirs}
    print(f"each command {args.repeat} times in each tree, in turn; wall time, s")
    print(f"{'':28s}{'this tree':>12s}{args.against:>12s}{'ratio':>8s}")
    for name, (kind, argv) in COMMANDS.items():
        if args.only and kind != args.only:
            continue
        times = {tree: [] for tree in trees}
        for i in range(args.repeat):
            for tree in (list(trees) if i % 2 == 0 else list(trees)[::-1]):
                times[tree].append(wall_s(trees[tree], [sys.executable, "-m", "grader", *argv]))
        ours, old = statistics.median(times["this tree"]), statistics.median(times[args.against])
        print(f"{name:28s}{ours:12.2f}{old:12.2f}{ours / old:8.2f}")
    if args.suite:
        times = {}
        for tree in trees:  # once each: a run is many minutes
            times[tree] = wall_s(trees[tree], [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider"],
                                 reports=False)
        ours, old = times["this tree"], times[args.against]
        print(f"{'the test suite':28s}{ours:12.2f}{old:12.2f}{ours / old:8.2f}  (once each; the suites differ)")
    shutil.rmtree(theirs, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
