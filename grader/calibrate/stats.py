"""A population's results reduced to the figures that set fair thresholds (calibration.json).

Definitions (docs/calibration-json.md says the same for readers of the file):

- gradable: a member whose verdict on the scenario is not ``ungradable`` (the grader's
  own failure says nothing about a threshold, so it is left out of every rate);
- completed flight: verdict ``ok`` or ``threshold_missed``, a flight that reached the stop
  with a trajectory that met its spec. Only these are decided by the scoring thresholds;
  a flight that flew away, timed out or whose code failed keeps its verdict whatever the
  thresholds are, so ``completed / gradable`` is the highest pass rate thresholds can give;
- a threshold "fails" a completed flight whose metric is above it (or was not measured);
  it fails it "alone" when it is the only threshold that flight misses, so loosening that
  one threshold would make it pass;
- the suggestion for a metric at target pass rate p is the k-th smallest value of that
  metric over the completed flights, k = ceil(p x gradable): the tightest limit under
  which k members pass on that metric alone. It is then rounded up to two significant
  digits (never below the k-th value). When fewer than k flights completed, no limit on
  any metric reaches p; the suggestion is then capped: the limit that passes every
  completed flight (k = the number of completed flights), the most thresholds can give.
"""
from __future__ import annotations

import math
import statistics

from .. import __version__
from ..scenarios.schema import THRESHOLDS
from ..scoring.score import missed_keys
from ..verdicts import VERDICTS

SCHEMA_VERSION = 1
# the metrics the calibration always shows, in the order an instructor reads them
SCORED_METRICS = ("completion_time_s", "rms_error_m", "path_error_m", "max_error_m", "peak_tilt_deg")
COMPLETED = ("ok", "threshold_missed")
THRESHOLD_OF = {metric: key for key, (metric, _, _) in THRESHOLDS.items()}
LABEL_OF = {metric: (label, unit) for _, (metric, label, unit) in THRESHOLDS.items()}
SCORABLE = frozenset(THRESHOLD_OF)
EDGE_SHARE = 0.05  # a member within 5 % of a threshold is decided by a hair, not by a gap


def order_statistic(values: list[float], k: int) -> float:
    """The k-th smallest of values (k from 1)."""
    if not 1 <= k <= len(values):
        raise ValueError(f"k = {k} is outside 1..{len(values)}")
    return sorted(values)[k - 1]


def needed_passes(target_pass: float, gradable: int) -> int:
    """How many of ``gradable`` members must pass to reach the share ``target_pass`` (0 < p <= 1)."""
    # the small allowance keeps 0.8 x 15 = 12.000000000000002 from asking for 13
    return max(1, math.ceil(target_pass * gradable - 1e-9)) if gradable else 0


def round_up(value: float, digits: int = 2) -> float | None:
    """value rounded up to ``digits`` significant digits, never below value; None for value <= 0.

    35.71 -> 36.0, 0.0853 -> 0.086, 0.12 -> 0.12. A limit of 0 is not a threshold the
    scenario format accepts, hence None.
    """
    if not (value > 0 and math.isfinite(value)):
        return None
    exponent = math.floor(math.log10(value)) - digits + 1
    step = 10.0 ** exponent
    decimals = max(0, -exponent)
    n = math.ceil(value / step * (1 - 1e-12))
    rounded = round(n * step, decimals)
    while rounded < value:  # the division's rounding must never move the limit below the value
        n += 1
        rounded = round(n * step, decimals)
    return rounded


def suggested_limit(suggested: dict) -> float:
    """The limit a suggestion proposes: its rounded value, or the exact one where rounding gave none (0)."""
    return suggested["rounded"] if suggested["rounded"] is not None else suggested["value"]


def _verdict_counts(verdicts: list[str]) -> dict:
    counts = {v: verdicts.count(v) for v in VERDICTS if v in verdicts}
    counts.update({v: verdicts.count(v) for v in sorted(set(verdicts)) if v not in counts})
    return counts


def _metrics_shown(thresholds: dict) -> list[str]:
    """SCORED_METRICS, then any other metric the scenario sets a threshold on."""
    extra = [THRESHOLDS[k][0] for k in THRESHOLDS if k in thresholds and THRESHOLDS[k][0] not in SCORED_METRICS]
    return list(SCORED_METRICS) + extra


def _entry_for(result: dict, name: str) -> dict:
    for entry in result.get("scenarios") or []:
        if entry.get("name") == name:
            return entry
    reason = result.get("ungradable_reason") or "the grading returned no result for this scenario"
    return {"name": name, "verdict": "ungradable", "passed": False, "points": None, "reasons": [reason],
            "message": reason, "metrics": {}}


def _change(current: float | None, suggested: float) -> str:
    if current is None:
        return "new"
    if math.isclose(suggested, current, rel_tol=1e-9):
        return "same"
    return "looser" if suggested > current else "tighter"


def nearest_values(values: list[dict], limit: float, decided: set | None = None) -> dict:
    """The completed flights closest to a threshold on either side: the largest value it passes
    (``below``, at or under the limit) and the smallest it fails (``above``), each with its
    member, and ``edge``: the members within EDGE_SHARE of the limit whose verdict this threshold
    alone decides (``decided``: those that miss no other threshold), where it decides by a hair
    (a 40.01° tilt against a 40° cap) rather than by a gap in the population."""
    inside = [v for v in values if v["value"] <= limit]
    beyond = [v for v in values if v["value"] > limit]
    below = max(inside, key=lambda v: (v["value"], v["submission"] or "")) if inside else None
    above = min(beyond, key=lambda v: (v["value"], v["submission"] or "")) if beyond else None
    close = sorted(v["submission"] for v in values if abs(v["value"] - limit) <= EDGE_SHARE * limit
                   and (decided is None or v["submission"] in decided))
    return {"below": {"value": below["value"], "submission": below["submission"]} if below else None,
            "above": {"value": above["value"], "submission": above["submission"]} if above else None,
            "edge": close}


def _metric_figures(metric: str, rows: list[dict], thresholds: dict, k: int, capped: bool) -> dict:
    key = THRESHOLD_OF.get(metric)
    limit = thresholds.get(key) if key else None
    label, unit = LABEL_OF.get(metric, (metric.replace("_", " "), ""))
    values = [{"submission": r["submission"], "verdict": r["verdict"], "value": r["metrics"].get(metric),
               "completed": r["completed"]} for r in rows if r["metrics"].get(metric) is not None]
    done = [v["value"] for v in values if v["completed"]]
    completed_rows = [r for r in rows if r["completed"]]
    out = {
        "metric": metric, "label": label, "unit": unit, "threshold_key": key, "threshold": limit,
        "values": values,
        "completed": {"count": len(done), "min": min(done) if done else None,
                      "median": statistics.median(done) if done else None, "max": max(done) if done else None},
        "fails": None, "fails_alone": None, "suggested": None,
    }
    out["nearest"] = None
    if limit is not None:
        out["fails"] = sum(1 for r in completed_rows if key in r["missed"])
        out["fails_alone"] = sum(1 for r in completed_rows if r["missed"] == [key])
        decided = {r["submission"] for r in completed_rows if set(r["missed"]) <= {key}}
        out["nearest"] = nearest_values([v for v in values if v["completed"]], limit, decided)
    if k and done:
        k = min(k, len(done))  # a completed flight always measures these; never ask for more than there are
        value = order_statistic(done, k)
        suggested = {"value": value, "rounded": round_up(value), "k": k, "capped": capped}
        shown = suggested_limit(suggested)
        out["suggested"] = dict(suggested, passes=sum(1 for v in done if v <= shown), change=_change(limit, shown))
    return out


def scenario_calibration(scenario, results: list[dict], target_pass: float) -> dict:
    """Figures of one scenario over the population (see the module docstring and docs/)."""
    thresholds = dict(scenario.scoring.thresholds)
    rows = []
    for result in results:
        entry = _entry_for(result, scenario.name)
        verdict = entry.get("verdict") or "ungradable"
        # the scorable metrics only: the controller's call times differ from run to run, and
        # the same population must give the same calibration, byte for byte
        metrics = {k: v for k, v in (entry.get("metrics") or {}).items()
                   if k in SCORABLE and isinstance(v, (int, float)) and not isinstance(v, bool)}
        completed = verdict in COMPLETED
        reasons = entry.get("reasons") or []
        rows.append({"submission": result.get("submission"), "verdict": verdict,
                     "passed": verdict == "ok", "points": entry.get("points"), "completed": completed,
                     "missed": missed_keys(thresholds, metrics) if completed else [],
                     "message": str(reasons[0]) if reasons else str(entry.get("message") or ""),
                     "metrics": metrics})
    gradable_rows = [r for r in rows if r["verdict"] != "ungradable"]
    gradable = len(gradable_rows)
    passed = sum(1 for r in rows if r["passed"])
    completed = sum(1 for r in rows if r["completed"])
    needed = needed_passes(target_pass, gradable)
    reachable = completed >= needed > 0
    k = needed if reachable else completed
    metrics = [_metric_figures(m, rows, thresholds, k, not reachable) for m in _metrics_shown(thresholds)]
    points = [r["points"] for r in gradable_rows if isinstance(r["points"], (int, float))]

    # every thresholded metric at its suggestion at once: different members fail different
    # metrics, so together they may pass fewer than each one alone
    proposal = {m["threshold_key"]: suggested_limit(m["suggested"])
                for m in metrics if m["threshold"] is not None and m["suggested"]}
    together = None
    if proposal and len(proposal) == len(thresholds):
        joint = dict(thresholds, **proposal)
        n = sum(1 for r in rows if r["completed"] and not missed_keys(joint, r["metrics"]))
        together = {"thresholds": proposal, "passes": n, "pass_rate": n / gradable if gradable else None}
    return {
        "name": scenario.name,
        "visibility": scenario.visibility,
        "description": scenario.description,
        "path": str(scenario.path),
        "scenario_sha256": scenario.sha256,
        "max_points": float(scenario.scoring.points),
        "thresholds": thresholds,
        "members": len(rows),
        "gradable": gradable,
        "passed": passed,
        "pass_rate": passed / gradable if gradable else None,
        "completed": completed,
        "reachable_pass_rate": completed / gradable if gradable else None,
        "needed": needed,
        "target_reachable": reachable,
        "verdicts": _verdict_counts([r["verdict"] for r in rows]),
        "beyond_thresholds": _verdict_counts([r["verdict"] for r in gradable_rows if not r["completed"]]),
        "points": {"mean": statistics.fmean(points) if points else None,
                   "median": statistics.median(points) if points else None},
        "metrics": metrics,
        "suggestion": together,
        "submissions": rows,
    }


def calibration(results: list[dict], scenarios: list, target_pass: float) -> dict:
    """The calibration of ``scenarios`` over a population.

    Inputs:
        results: one results dict per member (grader.grade.pipeline.grade_submission or
            grader.batch.grade_many, unredacted), in population order
        scenarios: the loaded scenarios they were graded on (grader.scenarios)
        target_pass: the share of the population that should pass, 0 < p <= 1
    Outputs: the calibration.json document (docs/calibration-json.md).
    """
    if not 0 < target_pass <= 1:
        raise ValueError(f"target_pass must be a share above 0 and at most 1, got {target_pass!r}")
    population = [{"submission": r.get("submission"), "submission_sha256": r.get("submission_sha256"),
                   "score": r.get("score"), "max_score": r.get("max_score"), "passed": bool(r.get("passed")),
                   "ungradable_reason": r.get("ungradable_reason")} for r in results]
    return {
        "schema_version": SCHEMA_VERSION,
        "kind": "calibration",
        "grader_version": __version__,
        "target_pass": float(target_pass),
        "scored_metrics": list(SCORED_METRICS),
        "population": population,
        "scenarios": [scenario_calibration(s, results, target_pass) for s in scenarios],
    }
