"""The figures behind the robustness scenarios' thresholds, and the thresholds the rule gives.

    python3 bench/robustness_thresholds.py [FILE ...] [--seeds N]

Flies, in this process, the answer key (submissions/reference) and the
handout-style controllers of tests/fixtures/handout_pd on each scenario (default:
scenarios/hidden/payload.yaml and scenarios/hidden/windy_diamond.yaml) and prints:
    - per controller: verdict, completion time, RMS, peak and path error, peak tilt,
      saturation share, and the points the file's thresholds give it;
    - per threshold: the file's value and the rule's, where the rule is
          threshold = the larger of 1.5 x the answer key's figure and
                      1.25 x the textbook PD's figure, rounded up to two significant digits,
      so that the answer key passes with a margin and so does a sound PD of the
      handout's kind; the soft and stiff ones show where that leaves weaker designs;
    - with --seeds N, the answer key's and the textbook PD's figures over N other
      seeds of the scenario's turbulence and sensor noise (how much the thresholds
      depend on the one seed the file fixes).
To recalibrate after a change to the simulator or the answer key: run this, copy
the rule's thresholds into the files (and the figures into scenarios/README.md).
"""
from __future__ import annotations

import argparse
import dataclasses
import importlib.util
import math
import statistics
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from grader.scenarios import load_scenario  # noqa: E402
from grader.scenarios.schema import THRESHOLDS  # noqa: E402
from grader.scoring import compute_metrics, score_scenario  # noqa: E402
from reference import LocalPilot, PilotFault  # noqa: E402

DEFAULT_FILES = [ROOT / "scenarios" / "hidden" / "payload.yaml", ROOT / "scenarios" / "hidden" / "windy_diamond.yaml"]
POPULATION = {"answer key": ROOT / "submissions" / "reference" / "controller.py",
              **{name: ROOT / "tests" / "fixtures" / "handout_pd" / f"{name}.py"
                 for name in ("textbook", "soft", "stiff")}}
KEY_MARGIN, PD_MARGIN = 1.5, 1.25
RULE_KEYS = ("max_completion_time_s", "max_rms_error_m", "max_path_error_m", "max_peak_error_m")


def load_controller(path: Path):
    """A fresh module each time: a controller may keep state between calls."""
    spec = importlib.util.spec_from_file_location(f"calibrate_{path.stem}_{id(path)}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.controller


def fly(scenario, path: Path) -> dict:
    """The scenario's scored entry for the controller at path, flown in-process."""
    pilot = LocalPilot(load_controller(path), None, scenario.controller_params())
    try:
        result, fault = scenario.fly(pilot), None
    except PilotFault as f:
        result, fault = None, (f.status, f.message)
    metrics = compute_metrics(result) if result is not None and len(result.time) else None
    return score_scenario(scenario, fault=fault, result=result, metrics=metrics, checks=[])


def round_up(x: float, digits: int = 2) -> float:
    """x rounded up to `digits` significant digits."""
    if x <= 0:
        return x
    scale = 10 ** (math.floor(math.log10(x)) - digits + 1)
    return math.ceil(x / scale - 1e-9) * scale


def rule(key: str, entries: dict) -> float | None:
    metric = THRESHOLDS[key][0]
    figures = [KEY_MARGIN * (entries["answer key"]["metrics"] or {}).get(metric, math.nan),
               PD_MARGIN * (entries["textbook"]["metrics"] or {}).get(metric, math.nan)]
    figures = [f for f in figures if f is not None and math.isfinite(f)]
    return round_up(max(figures)) if figures else None


def reseeded(scenario, offset: int):
    """The scenario with its turbulence and noise seeds moved by offset."""
    changes = {}
    if scenario.wind and scenario.wind.get("turbulence"):
        turb = dict(scenario.wind["turbulence"], seed=scenario.wind["turbulence"]["seed"] + offset)
        changes["wind"] = dict(scenario.wind, turbulence=turb)
    if scenario.sensors:
        changes["sensors"] = dict(scenario.sensors, seed=scenario.sensors["seed"] + offset)
    return dataclasses.replace(scenario, **changes)


def _fmt(x, unit="", scale=1.0, digits=3) -> str:
    return "—" if x is None else f"{x * scale:.{digits}g}{unit}"


def report(path: Path, seeds: int) -> None:
    scenario = load_scenario(path)
    print(f"== {scenario.name} ({path.relative_to(ROOT) if path.is_relative_to(ROOT) else path})")
    entries = {name: fly(scenario, controller) for name, controller in POPULATION.items()}
    for name, e in entries.items():
        m = e["metrics"] or {}
        print(f"  {name:11s} {e['verdict']:16s} {e['points']:>5} of {e['max_points']:g}  "
              f"time {_fmt(m.get('completion_time_s'), ' s')}, rms {_fmt(m.get('rms_error_m'), ' cm', 100)}, "
              f"peak {_fmt(m.get('max_error_m'), ' cm', 100)}, path {_fmt(m.get('path_error_m'), ' cm', 100)}, "
              f"tilt {_fmt(m.get('peak_tilt_deg'), ' deg')}, saturated {_fmt(m.get('saturation_share'))}")
    print(f"  thresholds (rule: max({KEY_MARGIN:g} x answer key, {PD_MARGIN:g} x textbook), 2 digits up):")
    for key in sorted(set(RULE_KEYS) | set(scenario.scoring.thresholds)):
        given = scenario.scoring.thresholds.get(key)
        suggested = rule(key, entries)
        mark = "" if given is None or suggested is None or abs(given - suggested) <= 1e-12 else "  <- differs"
        print(f"    {key:24s} file {_fmt(given):>8s}  rule {_fmt(suggested):>8s}{mark}")
    if seeds and reseeded(scenario, 1) == scenario:
        print("  (no turbulence or sensor noise: nothing to reseed)")
    elif seeds:
        for name in ("answer key", "textbook"):
            runs = [fly(reseeded(scenario, i + 1), POPULATION[name]) for i in range(seeds)]
            for metric in ("rms_error_m", "path_error_m", "max_error_m", "completion_time_s"):
                values = [r["metrics"][metric] for r in runs if r["metrics"] and r["metrics"][metric] is not None]
                if values:
                    print(f"  {name:11s} over {seeds} other seeds: {metric} from {min(values):.4g} to "
                          f"{max(values):.4g} (median {statistics.median(values):.4g}); "
                          f"passed {sum(r['passed'] for r in runs)} of {seeds}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("files", nargs="*", type=Path, default=DEFAULT_FILES)
    ap.add_argument("--seeds", type=int, default=0, help="also fly N other seeds of the turbulence and noise")
    args = ap.parse_args(argv)
    for path in args.files:
        report(path.resolve(), args.seeds)
    return 0


if __name__ == "__main__":
    sys.exit(main())
