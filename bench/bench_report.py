"""What the reports cost: the HTML page and results.json for three public flights.

    python3 bench/bench_report.py [--repeat 5]

Flies the answer key (submissions/reference: its controller on its helix and diamond,
and a hover at 1 m) in this process, then prints, in seconds:
    import       import of grader.report (after numpy and the simulator are loaded,
                 as in the grader);
    cold report  the first write_report in the process: reads plotly.min.js and
                 compiles the templates, as `grader selftest` does once;
    warm report  median of further write_report calls (render and atomic write);
    results.json median of write_results_json;
    and the page's size. Budget (issue 4): the whole selftest within 3 s, so the
    report should stay well under 0.5 s.
"""
from __future__ import annotations

import argparse
import importlib.util
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from reference.loop import simulate
from reference.vehicle import nanoplus

ROOT = Path(__file__).resolve().parents[1]
ANSWER_KEY = ROOT / "submissions" / "reference"


def _module(name: str):
    spec = importlib.util.spec_from_file_location(f"answer_key_{name}", ANSWER_KEY / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def hover(t, qn):
    return {"pos": np.array([0.0, 0.0, 1.0]), "vel": np.zeros(3), "acc": np.zeros(3), "yaw": 0.0, "yawdot": 0.0}


def flights() -> dict:
    controller = _module("controller").controller
    plans = {"helix": _module("circle").circle, "diamond": _module("diamond").diamond, "hover": hover}
    params = nanoplus()
    start = {"hover": {"pos": [0.0, 0.0, 0.0]}}  # climb to the hover point, not start on it
    return {name: simulate(controller, plan, params, t_final=20.0, initial_state=start.get(name))
            for name, plan in plans.items()}


def results_for(runs: dict) -> dict:
    scenarios = []
    for name, r in runs.items():
        err = np.linalg.norm(r.pos - r.desired_pos, axis=1)
        scenarios.append({
            "name": name, "description": f"{name} flown by the answer key", "visibility": "public",
            "scenario_sha256": "0" * 64, "verdict": "ok" if r.completed else r.exit_status,
            "passed": r.completed, "points": 10.0 if r.completed else 0.0, "max_points": 10.0,
            "reasons": [], "message": r.message, "checks": [],
            "metrics": {"completion_time_s": r.completion_time, "rms_error_m": float(np.sqrt(np.mean(err ** 2))),
                        "max_error_m": float(err.max()), "path_error_m": None},
            "thresholds": {"max_completion_time_s": 16.0, "max_rms_error_m": 0.1},
            "run": {"cpu_s": 1.0, "wall_s": 1.0, "max_rss_mb": 40.0, "isolation": ["bwrap"]},
        })
    return {"schema_version": 1, "grader_version": "0.1.0", "submission": "reference",
            "submission_sha256": "0" * 64, "audience": "student",
            "isolation": {"layers": ["bwrap"], "weakened": False, "warning": None},
            "score": sum(s["points"] for s in scenarios), "max_score": 10.0 * len(scenarios),
            "passed": all(s["passed"] for s in scenarios), "scenarios": scenarios}


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    if not ANSWER_KEY.is_dir():
        print(f"bench_report: {ANSWER_KEY} is missing; it flies the answer key", file=sys.stderr)
        return 2
    runs = flights()
    t0 = time.perf_counter()
    from grader.report import ScenarioArtifacts, write_report, write_results_json
    t_import = time.perf_counter() - t0
    params = nanoplus()
    artifacts = {name: ScenarioArtifacts(r, stdout="", rotor_speed_limits=(params.rotor_speed_min, params.rotor_speed_max))
                 for name, r in runs.items()}
    results = results_for(runs)
    with tempfile.TemporaryDirectory() as out:
        t0 = time.perf_counter()
        page = write_report(Path(out), results, artifacts)
        t_cold = time.perf_counter() - t0
        warm, js = [], []
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            write_report(Path(out), results, artifacts)
            warm.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            write_results_json(Path(out) / "results.json", results)
            js.append(time.perf_counter() - t0)
        size = page.stat().st_size
    ticks = sum(len(r.time) for r in runs.values())
    print(f"flights       {', '.join(f'{n} {len(r.time)} ticks' for n, r in runs.items())}")
    print(f"import        {t_import:.3f} s")
    print(f"cold report   {t_cold:.3f} s")
    print(f"warm report   {statistics.median(warm):.3f} s  (min {min(warm):.3f}, max {max(warm):.3f}, {args.repeat} runs)")
    print(f"results.json  {statistics.median(js) * 1e3:.1f} ms")
    print(f"page          {size / 1e6:.2f} MB for {ticks} ticks in {len(runs)} scenarios")
    return 0


if __name__ == "__main__":
    sys.exit(main())
