"""Batch grading speed: N submissions at --jobs 1 and --jobs 2, side by side in one run.

The class is made of copies of the reference and the starter solutions with small
variations: every second reference copy scales its position gains by a few per cent, so
the flights (and their completion times) differ, and each copy carries its own comment so
no two submissions have the same content hash.

Prints: the wall time of each run (s), the time per submission (s) and the speed-up
(wall at jobs 1 / wall at jobs 2).

Usage: python bench/bench_batch.py [--count 50] [--scenarios scenarios/public]
"""
from __future__ import annotations

import argparse
import os
import re
import shutil
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from grader.batch import grade_many  # noqa: E402
from grader.scenarios import load_scenarios  # noqa: E402


def make_class(target: Path, count: int) -> list[Path]:
    """count submissions: two thirds reference variants, one third starters."""
    subs = []
    for i in range(count):
        kind = "starter" if i % 3 == 2 else "reference"
        sub = target / f"student{i:03d}"
        shutil.copytree(ROOT / "submissions" / kind, sub, ignore=shutil.ignore_patterns("__pycache__"))
        controller = sub / "controller.py"
        text = controller.read_text()
        if kind == "reference" and i % 2 == 1:
            scale = 1.0 + 0.02 * (i % 5)  # up to 8 % stiffer position loop
            text = re.sub(r"KP_POS = np\.array\(\[([^\]]*)\]\)",
                          lambda m: "KP_POS = np.array([" + ", ".join(f"{float(v) * scale:.4f}" for v in m.group(1).split(",")) + "])",
                          text, count=1)
        controller.write_text(text + f"\n# submission {i}\n")
        subs.append(sub)
    return subs


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=50)
    parser.add_argument("--scenarios", nargs="+", type=Path, default=[ROOT / "scenarios/public"])
    args = parser.parse_args()
    scenarios = load_scenarios(args.scenarios, include_hidden=True)
    cpus = len(os.sched_getaffinity(0))
    print(f"{args.count} submissions x {len(scenarios)} scenarios ({', '.join(s.name for s in scenarios)}); "
          f"{cpus} usable CPUs; load average {os.getloadavg()[0]:.2f}")
    with tempfile.TemporaryDirectory(prefix="bench-batch-") as work:
        subs = make_class(Path(work) / "class", args.count)
        walls, summaries = {}, {}
        for jobs in (1, 2):
            started = time.perf_counter()
            results = grade_many(subs, scenarios, Path(work) / f"out{jobs}", jobs=jobs, progress=False)
            walls[jobs] = time.perf_counter() - started
            summaries[jobs] = [(r["submission"], r["score"]) for r in results]
            ungradable = sum(1 for r in results if r.get("verdict") == "ungradable")
            print(f"jobs={jobs}: {walls[jobs]:.1f} s wall, {walls[jobs] / args.count:.2f} s per submission, "
                  f"{sum(1 for r in results if r['passed'])} passed, {ungradable} ungradable")
        same = "the same" if summaries[1] == summaries[2] else "DIFFERENT"
        print(f"speed-up jobs 2 / jobs 1: {walls[1] / walls[2]:.2f}x (scores {same} in both runs)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
