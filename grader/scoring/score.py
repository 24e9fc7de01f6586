"""From a flight (or a fault) to a scenario's verdict, points and reasons.

The order of the rules decides which verdict a scenario gets:
    1. the grader's own failure (ungradable): points None, never a zero;
    2. a fault of the student's code (sandbox or pilot status): that verdict, 0 points;
    3. a flight that crashed (fly_away, which includes falling, over_speed,
       over_spin, diverged): its status, 0 points, its sentence first and any
       failed spec checks after it;
    4. a failed geometry check of the spec: spec_failed, 0 points, one reason per failed check;
    5. a flight that did not complete in time (timeout): timeout, 0 points;
    6. a completed flight that misses a threshold: threshold_missed, 0 points,
       one reason per missed threshold;
    7. otherwise ok: full points, less partial credit for speed and accuracy
       where the scenario asks for it, each lost part with a reason, and less the
       derivative penalty (below).

A trajectory whose vel or acc is not the derivative of its pos or vel, but whose geometry
is right, is flown and scored like any other and loses the scenario's
``scoring.derivatives.share`` of the points, with a sentence naming the check, where it
first failed and the fix; a scenario that says ``on_failure: fail`` makes it a geometry
failure again (rule 4).

A crash outranks a spec failure because it is what the student must fix
first: a controller that lets the vehicle fall fails whatever the trajectory
(the starter's zero controller reads "the quadrotor fell" on every scenario),
and the failed checks are still listed. A timeout does not: a trajectory that
breaks the spec (never comes to rest, say) is the likelier cause of it.
"""
from __future__ import annotations

from reference.loop import SIM_STATUSES

from ..scenarios.schema import THRESHOLDS
from .metrics import empty_metrics
from .spec import DERIVATIVE_CHECKS, DERIVATIVE_FIXES, SAMPLE_STEP_S

FLIGHT_STATUSES = frozenset(SIM_STATUSES) | {"diverged"}
CRASHES = frozenset({"fly_away", "over_speed", "over_spin", "diverged"})


def _pts(x: float) -> float:
    return round(float(x), 3)


def _num(x: float, unit: str) -> str:
    text = f"{x:.2f}" if abs(x) >= 1 else f"{x:.3f}"
    return f"{text} {unit}".strip() if unit else text


def _credit_fraction(value: float, full_at: float, zero_at: float) -> float:
    """1 at or below full_at, 0 at or above zero_at, linear in between."""
    if value <= full_at:
        return 1.0
    if value >= zero_at:
        return 0.0
    return (zero_at - value) / (zero_at - full_at)


def _entry(verdict, points, max_points, reasons, message, checks, metrics, thresholds, diagnosis) -> dict:
    return {
        "verdict": verdict,
        "passed": verdict == "ok",
        "points": points,
        "max_points": max_points,
        "reasons": reasons,
        "message": message,
        "diagnosis": list(diagnosis),
        "checks": [c.to_dict() for c in checks],
        "metrics": metrics,
        "thresholds": thresholds,
    }


def missed_keys(thresholds: dict, metrics: dict) -> list[str]:
    """The threshold keys the metrics miss, in the thresholds' order (an unmeasured metric misses)."""
    missed = []
    for key, limit in thresholds.items():
        value = metrics.get(THRESHOLDS[key][0])
        if value is None or value > limit:
            missed.append(key)
    return missed


def missed_thresholds(thresholds: dict, metrics: dict) -> list[str]:
    """One sentence per threshold the metrics miss (a metric that could not be measured misses)."""
    reasons = []
    for key in missed_keys(thresholds, metrics):
        limit = thresholds[key]
        metric, label, unit = THRESHOLDS[key]
        value = metrics.get(metric)
        if value is None:
            reasons.append(f"the {label} could not be measured, so it cannot meet the threshold "
                           f"{_num(limit, unit)}")
        else:
            reasons.append(f"{label[0].upper() + label[1:]} {_num(value, unit)} is above the threshold "
                           f"{_num(limit, unit)}")
    return reasons


def _partial_credit(scoring, metrics: dict, max_points: float) -> tuple[float, list[str]]:
    """Points kept on a passing flight, and a reason for every part lost."""
    points, reasons = max_points, []
    tc, ec = scoring.time_credit, scoring.error_credit
    # (credit, its metric, what the share is for, how the metric is named, unit, full at, none at)
    kinds = []
    if tc is not None:
        kinds.append((tc, "completion_time_s", "speed", "completion time", "s", tc.full_at_s, tc.zero_at_s))
    if ec is not None:
        kinds.append((ec, "rms_error_m", "accuracy", "RMS error", "m", ec.full_at_m, ec.zero_at_m))
    for credit, metric, purpose, label, unit, full_at, zero_at in kinds:
        value = metrics.get(metric)
        frac = 0.0 if value is None else _credit_fraction(value, full_at, zero_at)
        lost = max_points * credit.share * (1.0 - frac)
        if lost > 0:
            points -= lost
            reasons.append(f"{purpose} credit: {label} {_num(value, unit)} earns {frac:.0%} of the "
                           f"{credit.share:.0%} share for {purpose} (full at {_num(full_at, unit)}, none at "
                           f"{_num(zero_at, unit)}): {_pts(lost):g} point(s) lost")
    return max(0.0, points), reasons


def score_scenario(scenario, *, fault: tuple | None, result, metrics: dict | None, checks: list,
                   diagnosis: list = ()) -> dict:
    """The scored part of a scenario's results.json entry.

    Inputs:
        scenario: grader.scenarios.Scenario
        fault: (verdict, sentence) when the run did not give a usable flight, else None
        result: reference.SimResult or None; metrics: compute_metrics(...) or None
        checks: the spec checks (grader.scoring.spec.Check), [] when none ran
        diagnosis: sentences on why the flight went as it did (grader.scoring.diagnosis);
            a crash's reasons carry them after its own sentence
    Outputs: dict with verdict, passed, points (None when ungradable), max_points,
        reasons (sentences), message (the flight's or the fault's sentence), diagnosis,
        checks (dicts), metrics (every metric name, None where not measured), thresholds.
    """
    max_points = _pts(scenario.scoring.points)
    thresholds = dict(scenario.scoring.thresholds)
    metrics = dict(metrics) if metrics else empty_metrics()
    message = result.message if result is not None else (fault[1] if fault else "")

    def done(verdict, points, reasons, msg=message):
        return _entry(verdict, points, max_points, reasons, msg, checks, metrics, thresholds, diagnosis)

    if fault is not None:
        status, sentence = fault
        if status == "ungradable":
            return done("ungradable", None,
                        [f"the grader could not grade this scenario, which is not the student's fault: "
                         f"{sentence}"], sentence)
        return done(status, 0.0, [sentence], sentence)
    if result is None:
        return done("ungradable", None,
                    ["the grader produced no flight for this scenario, which is not the student's fault"],
                    "no flight")
    rule = scenario.scoring.derivatives
    failed = [c for c in checks if not c.passed]
    penalised = [c for c in failed if c.name in DERIVATIVE_CHECKS] if rule.on_failure == "penalty" else []
    spec_reasons = [f"trajectory spec: {c.detail}" for c in failed if c not in penalised]
    lost = max_points * rule.share if penalised else 0.0
    derivative_reasons = [_derivative_reason(penalised, lost, rule.share)] if penalised else []
    if result.exit_status not in FLIGHT_STATUSES:  # a pilot fault recorded in the flight
        return done(result.exit_status, 0.0, [result.message])
    if result.exit_status in CRASHES:
        return done(result.exit_status, 0.0, [result.message] + list(diagnosis) + spec_reasons + derivative_reasons)
    if spec_reasons:
        return done("spec_failed", 0.0, spec_reasons + derivative_reasons)
    if result.exit_status != "complete":
        return done(result.exit_status, 0.0, [result.message] + list(diagnosis) + derivative_reasons)
    missed = missed_thresholds(thresholds, metrics)
    if missed:
        return done("threshold_missed", 0.0, missed + derivative_reasons)
    points, reasons = _partial_credit(scenario.scoring, metrics, max_points)
    return done("ok", _pts(max(0.0, points - lost)), reasons + derivative_reasons)


def _derivative_reason(failed: list, lost: float, share: float) -> str:
    """One sentence for the failed derivative checks: what was found, where, the fix and the cost."""
    found = "; ".join(c.detail for c in failed)
    fixes = "; and ".join(DERIVATIVE_FIXES[c.name] for c in failed)
    return (f"trajectory derivatives (sampled every {SAMPLE_STEP_S:g} s): {found}. The trajectory was flown "
            f"and scored, less {share:.0%} of the points for its derivatives ({_pts(lost):g} point(s) lost). "
            f"To fix it, {fixes}")


def total(scenario_entries: list) -> tuple:
    """(score, max_score, passed) over scenario entries.

    An ungradable scenario (points None) counts in neither score nor max_score,
    so the grader's failure costs the student nothing; it still makes passed False.
    """
    score = max_score = 0.0
    passed = bool(scenario_entries)
    for e in scenario_entries:
        passed = passed and bool(e.get("passed"))
        if e.get("points") is None:
            continue
        score += float(e["points"])
        max_score += float(e.get("max_points") or 0.0)
    return _pts(score), _pts(max_score), passed


__all__ = ["score_scenario", "total", "missed_thresholds", "missed_keys", "FLIGHT_STATUSES"]
