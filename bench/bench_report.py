"""What the reports cost: time to render, and bytes, beside the old layout in the same run.

    python3 bench/bench_report.py [--repeat 5] [--class-size 50]

Flies the answer key (submissions/reference: its controller on its helix and diamond,
and a hover at 1 m) in this process, then prints, in seconds:
    import       import of grader.report (after numpy and the simulator are loaded,
                 as in the grader);
    cold report  the first write_report in the process: reads and packs the plotting
                 library and compiles the templates, as `grader selftest` does once;
    warm report  median of further write_report calls (render and atomic write);
    results.json median of write_results_json;
and, in bytes, for the same three flights:
    single       one submission's report as selftest writes it (library inline), against
                 the old layout (the plotly package's whole plotly.min.js inline, the
                 figure data unpacked: grader.report.library.LEGACY);
    class        --class-size reports as `grader grade` writes a class (OUT/<name>/index.html
                 sharing OUT/<library file>, and the class page), against as many in
                 the old layout;
    parts        what each way of carrying the library and the data weighs.
Goals (issue 11): a single report at most 1.5 MB, a class at most a tenth of the old
layout's bytes. Budget (issue 4): the whole selftest within 3 s, so the report should
stay well under 0.5 s.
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


def tree_bytes(root: Path) -> int:
    return sum(p.stat().st_size for p in root.rglob("*") if p.is_file())


def write_class(root: Path, results: dict, artifacts: dict, n: int, library) -> int:
    """n reports of the same flights under root/<name>/, the class page, and (shared
    placement) the library file; returns the bytes of the whole tree."""
    from grader.batch.classpage import class_page
    from grader.report import write_report
    from grader.report.library import write_shared_library
    everyone = []
    if library.kind == "shared":
        write_shared_library(root)
    for i in range(n):
        mine = dict(results, submission=f"student{i:03d}")
        write_report(root / mine["submission"], mine, artifacts, library=library)
        everyone.append(mine)
    (root / "index.html").write_text(class_page(everyone), encoding="utf-8")
    return tree_bytes(root)


def parts(results: dict, artifacts: dict) -> list[tuple[str, int]]:
    """Bytes of each way to carry the library and the data."""
    import base64
    import zlib

    from grader.report import render_html
    from grader.report.library import INLINE, LEGACY, bundle_bytes, bundle_payload, full_plotly_js
    full = full_plotly_js().encode()
    new_page, old_page = render_html(results, artifacts, library=INLINE), render_html(results, artifacts, library=LEGACY)
    return [
        ("library: plotly.min.js, whole, inline", len(full)),
        ("library: plotly.min.js, whole, deflated + base64", len(base64.b64encode(zlib.compress(full, 9)))),
        ("library: gl3d partial bundle, raw (the shared file's content)", len(bundle_bytes())),
        ("library: gl3d partial bundle, deflated + base64 (inline, shared)", len(bundle_payload())),
        ("page without library: figures and replay unpacked (float32)", len(old_page) - len(full)),
        ("page without library: figures and replay packed (16-bit, delta, deflated)", len(new_page) - len(bundle_payload())),
    ]


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--class-size", type=int, default=50)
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
        from grader.report.library import LEGACY, shared
        old_single = write_report(Path(out) / "old", results, artifacts, library=LEGACY).stat().st_size
        t0 = time.perf_counter()
        new_class = write_class(Path(out) / "class-new", results, artifacts, args.class_size, shared(".."))
        t_class = time.perf_counter() - t0
        old_class = write_class(Path(out) / "class-old", results, artifacts, args.class_size, LEGACY)
        breakdown = parts(results, artifacts)
    ticks = sum(len(r.time) for r in runs.values())
    print(f"flights       {', '.join(f'{n} {len(r.time)} ticks' for n, r in runs.items())}")
    print(f"import        {t_import:.3f} s")
    print(f"cold report   {t_cold:.3f} s")
    print(f"warm report   {statistics.median(warm):.3f} s  (min {min(warm):.3f}, max {max(warm):.3f}, {args.repeat} runs)")
    print(f"results.json  {statistics.median(js) * 1e3:.1f} ms")
    print(f"class render  {t_class:.2f} s for {args.class_size} reports ({t_class / args.class_size:.3f} s each)")
    print(f"flown         {ticks} ticks in {len(runs)} scenarios")
    goal_single, goal_class = size <= 1_500_000, new_class * 10 <= old_class
    print(f"single        {size:>12,d} bytes   old layout {old_single:>12,d}   ratio 1/{old_single / size:.1f}"
          f"   goal <= 1,500,000: {'met' if goal_single else 'MISSED'}")
    print(f"class of {args.class_size:<4d} {new_class:>12,d} bytes   old layout {old_class:>12,d}   ratio 1/{old_class / new_class:.1f}"
          f"   goal <= 1/10: {'met' if goal_class else 'MISSED'}")
    for label, n in breakdown:
        print(f"  {label:<68s} {n:>10,d} bytes")
    return 0


if __name__ == "__main__":
    sys.exit(main())
