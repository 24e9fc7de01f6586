"""Batch grading speed: N submissions at --jobs 1 and --jobs 2, side by side in one run.

The class is made of copies of the reference and the starter solutions with small
variations: every second reference copy scales its position gains by a few per cent, so
the flights (and their completion times) differ, and each copy carries its own comment so
no two submissions have the same content hash.

Prints: the wall time of each setting (s), the time per submission (s), the speed-up
(wall at jobs 1 / wall at jobs 2), and any submission whose verdicts differ between the two
(on a loaded machine, a per-call deadline can be missed in one and not the other).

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
    parser.add_argument("--rounds", type=int, default=5,
                        help="the class is graded in this many slices, alternating which setting goes first, "
                             "so a change in the machine's load hits both settings alike")
    parser.add_argument("--scenarios", nargs="+", type=Path, default=[ROOT / "scenarios/public"])
    args = parser.parse_args()
    scenarios = load_scenarios(args.scenarios, include_hidden=True)
    cpus = len(os.sched_getaffinity(0))
    print(f"{args.count} submissions x {len(scenarios)} scenarios ({', '.join(s.name for s in scenarios)}); "
          f"{cpus} usable CPUs; load average {os.getloadavg()[0]:.2f}; {args.rounds} interleaved rounds")
    with tempfile.TemporaryDirectory(prefix="bench-batch-") as work:
        subs = make_class(Path(work) / "class", args.count)
        walls = {1: 0.0, 2: 0.0}
        results: dict[int, list[dict]] = {1: [], 2: []}
        slices = [subs[i::args.rounds] for i in range(args.rounds)]
        for number, part in enumerate(slices):
            for jobs in ((1, 2) if number % 2 == 0 else (2, 1)):
                started = time.perf_counter()
                results[jobs] += grade_many(part, scenarios, Path(work) / f"out{jobs}", jobs=jobs, progress=False)
                walls[jobs] += time.perf_counter() - started
        for jobs in (1, 2):
            done = results[jobs]
            ungradable = [r for r in done if r.get("verdict") == "ungradable"
                          or any(s["verdict"] == "ungradable" for s in r["scenarios"])]
            print(f"jobs={jobs}: {walls[jobs]:.1f} s wall, {walls[jobs] / args.count:.2f} s per submission, "
                  f"{sum(1 for r in done if r['passed'])} passed, {len(ungradable)} ungradable")
            for r in ungradable:
                print(f"    ungradable {r['submission']}: {r.get('ungradable_reason') or [s.get('reasons') for s in r['scenarios'] if s['verdict'] == 'ungradable']}")
        scores = [{r["submission"]: (r["score"], tuple(s["verdict"] for s in r["scenarios"])) for r in results[j]}
                  for j in (1, 2)]
        differ = sorted(n for n in scores[0] if scores[0][n] != scores[1][n])
        print(f"speed-up jobs 2 / jobs 1: {walls[1] / walls[2]:.2f}x; load average now {os.getloadavg()[0]:.2f}")
        print("verdicts the same in both settings" if not differ else
              f"verdicts differ for {len(differ)}: " + "; ".join(f"{n} {scores[0][n]} vs {scores[1][n]}" for n in differ))
    return 0


if __name__ == "__main__":
    sys.exit(main())
