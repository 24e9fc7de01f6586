"""Calibration speed: the shipped population on the shipped scenarios, where the time goes.

One run of each part, side by side:
    grading   grade_many over the population without writing reports (what the test does)
    reports   the same with every member's report written (what grader calibrate does)
    figures   calibration() and render_page() on the results (the page, plotly inlined)
and the number of flights. The grading is the same work at --jobs 1 and at the number of
CPUs; both are timed so the speed-up is measured, not assumed.

Usage: python bench/bench_calibrate.py [--population submissions/population] [--scenarios DIR...]
"""
from __future__ import annotations

import argparse
import functools
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from grader.batch import grade_many  # noqa: E402
from grader.calibrate import calibration, render_page  # noqa: E402
from grader.grade.pipeline import grade_submission  # noqa: E402
from grader.scenarios import load_scenarios  # noqa: E402


def timed(fn):
    start = time.perf_counter()
    value = fn()
    return value, time.perf_counter() - start


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--population", type=Path, default=ROOT / "submissions" / "population")
    parser.add_argument("--scenarios", nargs="+", type=Path,
                        default=[ROOT / "scenarios" / "public", ROOT / "scenarios" / "hidden"])
    args = parser.parse_args()
    scenarios = load_scenarios(args.scenarios, include_hidden=True)
    members = sorted(p for p in args.population.iterdir() if p.is_dir() and (p / "controller.py").is_file())
    cpus = len(os.sched_getaffinity(0))
    quiet = functools.partial(grade_submission, write=False)
    print(f"{len(members)} submissions x {len(scenarios)} scenarios = {len(members) * len(scenarios)} flights, "
          f"{cpus} CPUs")
    with tempfile.TemporaryDirectory() as tmp:
        _, one = timed(lambda: grade_many(members, scenarios, Path(tmp) / "a", jobs=1, progress=False,
                                          allow_weak_isolation=True, grade_fn=quiet))
        results, many = timed(lambda: grade_many(members, scenarios, Path(tmp) / "b", jobs=cpus, progress=False,
                                                 allow_weak_isolation=True, grade_fn=quiet))
        _, reports = timed(lambda: grade_many(members, scenarios, Path(tmp) / "c", jobs=cpus, progress=False,
                                              allow_weak_isolation=True))
    doc, stats_s = timed(lambda: calibration(results, scenarios, 0.8))
    page, page_s = timed(lambda: render_page(doc, command="grader calibrate"))
    print(f"grading, --jobs 1:          {one:7.1f} s")
    print(f"grading, --jobs {cpus}:          {many:7.1f} s  (speed-up {one / many:.2f})")
    print(f"grading with reports, {cpus} jobs: {reports:7.1f} s  (reports cost {reports - many:+.1f} s)")
    print(f"calibration figures:        {stats_s * 1000:7.1f} ms")
    print(f"page ({len(page) / 1e6:.1f} MB):             {page_s * 1000:7.1f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
