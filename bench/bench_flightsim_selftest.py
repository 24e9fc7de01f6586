"""``grader selftest`` of the flightsim answer key beside the Python answer key's, in one run.

Runs the real command for each (a fresh interpreter each time, as a student would),
alternating the two so that both see the same load, and prints each one's median and the
ratio. Goal (the flightsim form's issue): the flightsim key within 1.5 times the Python key.
The two selftests fly different public scenarios (each form's own), so the ratio also says
what each form's scenarios cost.

    python bench/bench_flightsim_selftest.py [--repeat 5]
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
KEYS = {"python": ROOT / "submissions" / "reference", "flightsim": ROOT / "submissions" / "reference-flightsim"}


def _once(submission: Path) -> float:
    with tempfile.TemporaryDirectory() as out:
        t0 = time.perf_counter()
        proc = subprocess.run([sys.executable, "-m", "grader", "selftest", str(submission), "--out", out],
                              cwd=ROOT, capture_output=True, text=True)
        wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"grader selftest {submission.name} failed:\n{proc.stdout}{proc.stderr}")
    return wall


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    times = {name: [] for name in KEYS}
    for _ in range(args.repeat):
        for name, key in KEYS.items():
            times[name].append(_once(key))
    for name, walls in times.items():
        print(f"grader selftest {KEYS[name].name}: median {statistics.median(walls):.3f} s "
              f"(min {min(walls):.3f}, max {max(walls):.3f}, {len(walls)} runs)")
    ratio = statistics.median(times["flightsim"]) / statistics.median(times["python"])
    print(f"  ratio flightsim / python  {ratio:.2f}  (goal <= 1.50: {'met' if ratio <= 1.5 else 'MISSED'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
