"""Wall time of ``grader selftest submissions/reference`` on the public scenarios, report included.

Runs the real command (a fresh interpreter each time, as a student would) several
times and prints the median and the spread. Goal: at most 3 s on a 2-core machine.

    python bench/bench_selftest.py [--repeat 5]
"""
from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--submission", type=Path, default=ROOT / "submissions" / "reference")
    args = ap.parse_args()
    times = []
    for _ in range(args.repeat):
        with tempfile.TemporaryDirectory() as out:
            t0 = time.perf_counter()
            proc = subprocess.run([sys.executable, "-m", "grader", "selftest", str(args.submission),
                                   "--out", out], cwd=ROOT, capture_output=True, text=True)
            times.append(time.perf_counter() - t0)
            if proc.returncode not in (0, 1):
                print(proc.stdout, proc.stderr, file=sys.stderr)
                return 1
    print(f"grader selftest {args.submission.name}: {len(times)} runs")
    print(f"  wall median  {statistics.median(times):.3f} s")
    print(f"  wall min     {min(times):.3f} s")
    print(f"  wall max     {max(times):.3f} s")
    print(f"  goal         <= 3.000 s  ({'met' if statistics.median(times) <= 3.0 else 'MISSED'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
