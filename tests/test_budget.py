"""The per-submission budget: CPU time charged across scenarios in order (grader/grade/budget.py).

The rule itself on made-up charges, then real gradings of a controller that spends 1.5 s of
CPU at the start of every flight, one scenario after another and side by side: the same
scenarios run out either way.
"""
from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace

import pytest
import yaml

from grader.grade.budget import apply_budget, capped, charge_of
from grader.grade.pipeline import grade_submission
from grader.scenarios import load_scenarios

ROOT = Path(__file__).resolve().parents[1]
BURNS = ROOT / "tests/fixtures/budget/burns_cpu"


def _scen(name, visibility="public"):
    return SimpleNamespace(name=name, visibility=visibility, limits={})


def _entry(name, cpu, verdict="ok"):
    return {"name": name, "verdict": verdict, "run": {"cpu_s": cpu}}


def _exhausted(scenario, sentence):
    return {"name": scenario.name, "verdict": "budget_exhausted", "reasons": [sentence]}


def test_charged_in_order_the_one_that_runs_out_and_all_after_it_are_exhausted():
    scenarios = [_scen("a"), _scen("b"), _scen("c"), _scen("d")]
    entries = [_entry("a", 3.0), _entry("b", 4.0), _entry("c", 1.0), _entry("d", 0.1)]
    out, summary = apply_budget(scenarios, entries, 6.0, _exhausted)
    assert [e["verdict"] for e in out] == ["ok", "budget_exhausted", "budget_exhausted", "budget_exhausted"]
    assert summary == {"limit_s": 6.0, "measure": "cpu_s", "used_s": 6.0, "exhausted": ["b", "c", "d"]}
    assert out[1]["reasons"][0] == ("the submission's budget of 6 s of CPU time for all its scenarios ran out "
                                    "during this scenario (used, in order: a 3.00 s, b 3.00 s (ran out)); "
                                    "it earns no points")
    assert "ran out before this scenario started" in out[2]["reasons"][0]
    # a later scenario's own cost never matters once an earlier one ran out (c is cheap)
    assert out[0] is entries[0]


def test_within_the_budget_nothing_changes_and_the_total_is_reported():
    scenarios = [_scen("a"), _scen("b")]
    entries = [_entry("a", 2.0), _entry("b", 3.999)]
    out, summary = apply_budget(scenarios, entries, 6.0, _exhausted)
    assert out == entries and summary["used_s"] == 5.999 and summary["exhausted"] == []
    assert apply_budget(scenarios, entries, None, _exhausted) == (entries, None)


def test_the_grader_failing_costs_the_student_nothing_and_hidden_usage_is_only_a_sum():
    scenarios = [_scen("a"), _scen("h1", "hidden"), _scen("h2", "hidden"), _scen("z")]
    entries = [_entry("a", 1.0), _entry("h1", 50.0, verdict="ungradable"), _entry("h2", 2.0), _entry("z", 9.0)]
    out, _ = apply_budget(scenarios, entries, 5.0, _exhausted)
    assert [e["verdict"] for e in out] == ["ok", "ungradable", "ok", "budget_exhausted"]
    assert "a 1.00 s, z 2.00 s (ran out), the hidden scenarios 2.00 s together" in out[3]["reasons"][0]
    assert "h1" not in out[3]["reasons"][0] and "h2" not in out[3]["reasons"][0]


def test_a_scenario_not_started_counts_as_after_the_exhaustion():
    scenarios = [_scen("a"), _scen("b"), _scen("c")]
    out, summary = apply_budget(scenarios, [_entry("a", 7.0), None, None], 6.0, _exhausted)
    assert summary["exhausted"] == ["a", "b", "c"]


def test_capped_lowers_only_the_cpu_limit_and_never_raises_it():
    scenario = load_scenarios([ROOT / "scenarios/public/hover.yaml"], include_hidden=False)[0]
    assert capped(scenario, 1e6) is scenario
    low = capped(scenario, 2.5)
    assert low.limits["cpu_s"] == 2.5 and low.name == scenario.name
    assert {k: v for k, v in low.limits.items() if k != "cpu_s"} == \
        {k: v for k, v in scenario.limits.items() if k != "cpu_s"}
    assert charge_of({"verdict": "import_error", "run": {"cpu_s": None}}) == 0.0


# ----- real gradings ----------------------------------------------------------------------

def _scenarios(tmp_path: Path) -> list:
    base = yaml.safe_load((ROOT / "scenarios/public/hover.yaml").read_text())
    base["termination"]["t_final"] = 4.0
    base["termination"]["min_time"] = 0.5
    base["scoring"] = {"points": 10}
    # the first call thinks for 1.5 s of CPU: give every call room for it
    base["limits"] = {"controller_call_s": 10.0, "trajectory_call_s": 10.0, "run_wall_s": 60}
    for name, folder, visibility in (("a_hover", "public", "public"), ("b_hover", "public", "public"),
                                     ("c_hover", "hidden", "hidden")):
        (tmp_path / folder).mkdir(exist_ok=True)
        (tmp_path / folder / f"{name}.yaml").write_text(yaml.safe_dump(dict(base, name=name, visibility=visibility)))
    return load_scenarios([tmp_path / "public", tmp_path / "hidden"], include_hidden=True)


@pytest.mark.parametrize("jobs", [1, 2], ids=["one_after_another", "side_by_side"])
def test_the_budget_runs_out_on_the_same_scenarios_however_they_run(tmp_path, jobs):
    scenarios = _scenarios(tmp_path)
    # a_hover costs about 1.5 s + start-up, b_hover as much again: 2.5 s runs out during b_hover
    results = grade_submission(BURNS, scenarios, tmp_path / "out", jobs=jobs, budget_s=2.5,
                               allow_weak_isolation=True)
    verdicts = {s["name"]: s["verdict"] for s in results["scenarios"]}
    assert verdicts["a_hover"] != "budget_exhausted"
    assert verdicts["b_hover"] == verdicts["c_hover"] == "budget_exhausted"
    a, b, c = results["scenarios"]
    assert 1.5 <= a["run"]["cpu_s"] < 2.5
    assert b["points"] == c["points"] == 0.0 and not b["passed"]
    assert results["budget"]["exhausted"] == ["b_hover", "c_hover"] and results["budget"]["limit_s"] == 2.5
    assert results["budget"]["used_s"] == 2.5
    reason = b["reasons"][0]
    assert reason.startswith("the submission's budget of 2.5 s of CPU time for all its scenarios ran out "
                             "during this scenario (used, in order: a_hover 1.")
    assert "b_hover 0." in reason and "(ran out)" in reason
    assert "ran out before this scenario started" in c["reasons"][0]
    assert results["score"] == a["points"] and results["max_score"] == 30.0
    assert any("budget of 2.5 s" in n for n in results["notes"])
    # what the student sees: the hidden one by pass or fail only (the handout's promise), the
    # public one with its verdict and its sentence
    written = json.loads((tmp_path / "out/burns_cpu/results.json").read_text())
    assert written["scenarios"][2] == {"name": "c_hover", "visibility": "hidden",
                                       "passed": False, "points": 0.0, "max_points": 10.0}
    assert written["scenarios"][1]["verdict"] == "budget_exhausted"
    page = (tmp_path / "out/burns_cpu/index.html").read_text()
    assert "budget_exhausted" in page and "budget of 2.5 s of CPU time" in page


def test_without_a_budget_every_scenario_flies(tmp_path):
    scenarios = _scenarios(tmp_path)[:1]
    results = grade_submission(BURNS, scenarios, tmp_path / "out", allow_weak_isolation=True)
    assert "budget" not in results and results["scenarios"][0]["verdict"] != "budget_exhausted"
    assert results["attempt"] == 1
