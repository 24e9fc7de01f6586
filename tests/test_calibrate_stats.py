"""The calibration's figures on populations made up here, against counts and order statistics
computed directly with numpy, and the page drawn from them (escaping, determinism, first line)."""
from __future__ import annotations

import json
import math
import random
import re
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from grader.calibrate import calibration, order_statistic, render_page, round_up
from grader.calibrate.stats import needed_passes
from grader.scenarios.model import Scoring
from grader.scoring.score import missed_keys, missed_thresholds

THRESHOLDS = {"max_completion_time_s": 10.0, "max_rms_error_m": 0.10}


def scenario(name="box", thresholds=THRESHOLDS, visibility="hidden"):
    return SimpleNamespace(name=name, visibility=visibility, description=f"the {name}", path=Path(f"{name}.yaml"),
                           sha256="ab" * 32, scoring=Scoring(points=10.0, thresholds=dict(thresholds)))


def member(name, verdict, metrics=None, scenario_name="box", reasons=None):
    entry = {"name": scenario_name, "verdict": verdict, "passed": verdict == "ok",
             "points": None if verdict == "ungradable" else (10.0 if verdict == "ok" else 0.0),
             "reasons": reasons if reasons is not None else [f"{verdict} happened"], "message": "",
             "metrics": dict(metrics or {})}
    return {"submission": name, "submission_sha256": name * 2, "score": entry["points"], "max_score": 10.0,
            "passed": verdict == "ok", "scenarios": [entry]}


def population(rng: np.random.Generator, n_complete=11):
    """n_complete completed flights with random time and RMS (verdict from the thresholds, as the
    scorer decides it), three that did not complete and one the grader could not grade."""
    out = []
    for i in range(n_complete):
        metrics = {"completion_time_s": float(rng.uniform(6, 13)), "rms_error_m": float(rng.uniform(0.01, 0.2)),
                   "path_error_m": float(rng.uniform(0.01, 0.1)), "max_error_m": float(rng.uniform(0.05, 0.4)),
                   "peak_tilt_deg": float(rng.uniform(5, 50)), "controller_ms_max": float(rng.uniform(0, 9))}
        verdict = "threshold_missed" if missed_keys(THRESHOLDS, metrics) else "ok"
        out.append(member(f"m{i:02d}", verdict, metrics))
    out.append(member("flew", "fly_away", {"rms_error_m": 0.9, "peak_tilt_deg": 120.0}))
    out.append(member("noimport", "import_error"))
    out.append(member("hung", "timeout", {"rms_error_m": 0.05}))
    out.append(member("lost", "ungradable"))
    return out


@pytest.mark.parametrize("seed", range(5))
def test_counts_rates_and_suggestions_match_a_direct_computation(seed):
    rng = np.random.default_rng(seed)
    results = population(rng)
    target = 0.5
    doc = calibration(results, [scenario()], target)
    s = doc["scenarios"][0]
    entries = [r["scenarios"][0] for r in results]
    gradable = [e for e in entries if e["verdict"] != "ungradable"]
    completed = [e for e in gradable if e["verdict"] in ("ok", "threshold_missed")]
    assert (s["members"], s["gradable"], s["completed"]) == (15, 14, 11)
    assert s["passed"] == sum(e["verdict"] == "ok" for e in entries)
    assert s["pass_rate"] == s["passed"] / 14 and s["reachable_pass_rate"] == 11 / 14
    assert s["verdicts"]["ungradable"] == 1 and sum(s["verdicts"].values()) == 15
    assert s["beyond_thresholds"] == {"timeout": 1, "fly_away": 1, "import_error": 1}
    k = math.ceil(target * 14)
    assert s["needed"] == k == 7 and s["target_reachable"]
    by_metric = {m["metric"]: m for m in s["metrics"]}
    assert list(by_metric) == ["completion_time_s", "rms_error_m", "path_error_m", "max_error_m", "peak_tilt_deg"]
    for key, limit in THRESHOLDS.items():
        metric = key[len("max_"):]
        values = np.array([e["metrics"][metric] for e in completed])
        others = [k2 for k2 in THRESHOLDS if k2 != key]
        alone = [e for e in completed if e["metrics"][metric] > limit
                 and all(e["metrics"][k2[len("max_"):]] <= THRESHOLDS[k2] for k2 in others)]
        m = by_metric[metric]
        assert m["threshold"] == limit and m["threshold_key"] == key
        assert m["fails"] == int(np.sum(values > limit))
        assert m["fails_alone"] == len(alone)
        assert m["suggested"]["value"] == np.sort(values)[k - 1]
        assert m["suggested"]["k"] == k and not m["suggested"]["capped"]
        rounded = m["suggested"]["rounded"]
        assert rounded >= m["suggested"]["value"] and m["suggested"]["passes"] == int(np.sum(values <= rounded))
        assert m["completed"]["median"] == pytest.approx(float(np.median(values)), abs=0)
        # the nearest completed flights on either side of the threshold, recomputed by hand
        near = m["nearest"]
        inside, beyond = values[values <= limit], values[values > limit]
        assert (near["below"] or {}).get("value") == (inside.max() if inside.size else None)
        assert (near["above"] or {}).get("value") == (beyond.min() if beyond.size else None)
        value_of = {r["submission"]: r["scenarios"][0]["metrics"][metric] for r in results
                    if r["scenarios"][0]["verdict"] in ("ok", "threshold_missed")}
        for side in ("below", "above"):
            if near[side]:
                assert value_of[near[side]["submission"]] == near[side]["value"]
        others = [k2 for k2 in THRESHOLDS if k2 != key]
        decided = sorted(r["submission"] for r in results if r["scenarios"][0]["verdict"] in ("ok", "threshold_missed")
                         and abs(r["scenarios"][0]["metrics"][metric] - limit) <= 0.05 * limit
                         and all(r["scenarios"][0]["metrics"][k2[4:]] <= THRESHOLDS[k2] for k2 in others))
        assert near["edge"] == decided
    # a metric without a threshold still gets its distribution and a suggestion, marked new
    tilt = by_metric["peak_tilt_deg"]
    assert tilt["threshold"] is None and tilt["fails"] is None and tilt["suggested"]["change"] == "new"
    # the flights that did not complete are listed, but never join the distribution
    assert [v["submission"] for v in by_metric["rms_error_m"]["values"] if not v["completed"]] == ["flew", "hung"]
    # both thresholds at their suggestions, recounted by hand
    t = s["suggestion"]["thresholds"]
    both = sum(1 for e in completed if e["metrics"]["completion_time_s"] <= t["max_completion_time_s"]
               and e["metrics"]["rms_error_m"] <= t["max_rms_error_m"])
    assert s["suggestion"]["passes"] == both and s["suggestion"]["pass_rate"] == both / 14
    # the calibration holds no timing: the same population gives the same document
    assert all("controller_ms_max" not in r["metrics"] for r in s["submissions"])
    assert json.dumps(doc, sort_keys=True) == json.dumps(calibration(results, [scenario()], target), sort_keys=True)


def test_a_member_within_five_percent_of_a_threshold_is_at_the_edge():
    # a 40.01 deg tilt against a 40 deg cap fails by a hair; 37.5 deg passes by a hair
    tilts = {"a": 40.01, "b": 37.5, "c": 15.0, "d": 44.2}
    cap = {"max_peak_tilt_deg": 40.0}
    results = [member(n, "threshold_missed" if v > 40 else "ok", {"peak_tilt_deg": v}) for n, v in tilts.items()]
    tilt = next(m for m in calibration(results, [scenario(thresholds=cap)], 0.8)["scenarios"][0]["metrics"]
                if m["metric"] == "peak_tilt_deg")
    assert tilt["nearest"] == {"below": {"value": 37.5, "submission": "b"},
                               "above": {"value": 40.01, "submission": "a"}, "edge": ["a"]}
    wide = [member(n, "ok" if v <= 40 else "threshold_missed", {"peak_tilt_deg": v})
            for n, v in {"c": 15.0, "e": 30.0, "d": 44.2}.items()]
    tilt = next(m for m in calibration(wide, [scenario(thresholds=cap)], 0.8)["scenarios"][0]["metrics"]
                if m["metric"] == "peak_tilt_deg")
    assert tilt["nearest"]["edge"] == [] and tilt["nearest"]["above"]["value"] == 44.2
    # a member that misses another threshold anyway is not decided by this one, however close
    both = {"max_peak_tilt_deg": 40.0, "max_completion_time_s": 5.0}
    slow = [member("s", "threshold_missed", {"peak_tilt_deg": 40.01, "completion_time_s": 9.0}),
            member("c", "ok", {"peak_tilt_deg": 15.0, "completion_time_s": 3.0})]
    tilt = next(m for m in calibration(slow, [scenario(thresholds=both)], 0.8)["scenarios"][0]["metrics"]
                if m["metric"] == "peak_tilt_deg")
    assert tilt["nearest"]["above"]["submission"] == "s" and tilt["nearest"]["edge"] == []


def test_an_unreachable_target_caps_the_suggestion_at_every_completed_flight():
    results = population(np.random.default_rng(7), n_complete=4)
    s = calibration(results, [scenario()], 0.8)["scenarios"][0]
    assert (s["gradable"], s["completed"], s["needed"]) == (7, 4, 6) and not s["target_reachable"]
    rms = next(m for m in s["metrics"] if m["metric"] == "rms_error_m")
    done = [v["value"] for v in rms["values"] if v["completed"]]
    assert rms["suggested"]["capped"] and rms["suggested"]["k"] == 4
    assert rms["suggested"]["value"] == max(done) and rms["suggested"]["passes"] == 4


def test_a_population_of_failures_has_no_suggestion():
    results = [member("a", "import_error"), member("b", "fly_away", {"rms_error_m": 1.0}), member("c", "ungradable")]
    s = calibration(results, [scenario()], 0.8)["scenarios"][0]
    assert (s["gradable"], s["completed"], s["passed"], s["pass_rate"]) == (2, 0, 0, 0.0)
    assert all(m["suggested"] is None for m in s["metrics"]) and s["suggestion"] is None
    everyone_lost = calibration([member("c", "ungradable")], [scenario()], 0.8)["scenarios"][0]
    assert everyone_lost["pass_rate"] is None and everyone_lost["needed"] == 0


def test_a_member_without_the_scenario_counts_as_ungradable_with_its_reason():
    result = {"submission": "w", "verdict": "ungradable", "ungradable_reason": "the grading worker was killed",
              "scenarios": []}
    s = calibration([result], [scenario()], 0.8)["scenarios"][0]
    assert s["submissions"][0]["verdict"] == "ungradable"
    assert s["submissions"][0]["message"] == "the grading worker was killed"


@pytest.mark.parametrize("target", [0.0, -0.1, 1.5, 80])
def test_a_target_outside_0_to_1_is_refused(target):
    with pytest.raises(ValueError, match="target_pass"):
        calibration([], [scenario()], target)


@pytest.mark.parametrize("p, n, k", [(0.8, 15, 12), (0.8, 16, 13), (1.0, 7, 7), (0.5, 14, 7), (0.01, 3, 1), (0.8, 0, 0)])
def test_needed_passes(p, n, k):
    assert needed_passes(p, n) == k


@pytest.mark.parametrize("value, rounded", [(35.71, 36.0), (0.0853, 0.086), (0.12, 0.12), (9.972, 10.0),
                                            (100.0, 100.0), (0.000123456, 0.00013), (2.1, 2.1), (44.2, 45.0)])
def test_round_up_examples(value, rounded):
    assert round_up(value) == rounded


def test_round_up_never_goes_below_and_keeps_two_significant_digits():
    rng = random.Random(3)
    for _ in range(3000):
        value = 10 ** rng.uniform(-5, 4)
        r = round_up(value)
        assert value <= r <= value * 1.1 + 1e-15
        digits = f"{r:.6e}".split("e")[0].replace(".", "").rstrip("0")
        assert len(digits) <= 2, (value, r)
    assert round_up(0.0) is None and round_up(-1.0) is None and round_up(math.nan) is None


def test_order_statistic():
    assert order_statistic([3.0, 1.0, 2.0], 1) == 1.0 and order_statistic([3.0, 1.0, 2.0], 3) == 3.0
    with pytest.raises(ValueError):
        order_statistic([1.0], 2)


def test_missed_keys_name_the_thresholds_the_sentences_are_about():
    metrics = {"completion_time_s": 12.0, "rms_error_m": 0.05, "path_error_m": None}
    thresholds = {"max_completion_time_s": 10.0, "max_rms_error_m": 0.1, "max_path_error_m": 0.2}
    assert missed_keys(thresholds, metrics) == ["max_completion_time_s", "max_path_error_m"]
    sentences = missed_thresholds(thresholds, metrics)
    assert len(sentences) == 2 and sentences[0].startswith("Completion time 12.00 s")
    assert "could not be measured" in sentences[1]


def test_page_escapes_what_submissions_wrote_and_is_deterministic():
    hostile = "<script>alert('x')</script>"
    results = population(np.random.default_rng(1))
    results.append(member("<b>bold</b>", "runtime_error", reasons=[f"controller raised ValueError: {hostile}"]))
    doc = calibration(results, [scenario(), scenario("open", visibility="public")], 0.8)
    page = render_page(doc, command="grader calibrate class --target-pass 0.8",
                       links={"<b>bold</b>": "submissions/%3Cb%3Ebold%3C/b%3E/index.html"})
    assert page.splitlines()[0].startswith("<!-- For instructors only: this calibration page shows hidden scenarios")
    assert '<div class="instructors" role="note">For instructors only' in page
    assert hostile not in page and "&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt;" in page
    assert "<b>bold</b>" not in page and "&lt;b&gt;bold&lt;/b&gt;" in page
    assert page == render_page(doc, command="grader calibrate class --target-pass 0.8",
                               links={"<b>bold</b>": "submissions/%3Cb%3Ebold%3C/b%3E/index.html"})
    # one figure per metric per scenario, and the verdict mix
    assert len(re.findall(r'<div class="plot[^"]*" data-figure="fig-', page)) == 2 * 5 + 1
