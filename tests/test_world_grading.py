"""Robustness scenarios through the grader: what the child is told, the conditions in results and report,
and the thresholds of the shipped robustness scenarios against the flights they were chosen from."""
from __future__ import annotations

import copy
import dataclasses
import importlib.util
import math
import textwrap
from pathlib import Path

import pytest

from grader.grade.pipeline import run_scenario
from grader.report import ScenarioArtifacts, redact_for_students, render_html
from grader.report.results_json import results_json_bytes
from grader.sandbox import probe_isolation
from grader.scenarios import load_scenario, load_scenarios
from grader.scenarios.schema import THRESHOLDS
from grader.scoring import compute_metrics, score_scenario
from reference import LocalPilot, nanoplus

ROOT = Path(__file__).resolve().parents[1]
HANDOUT_PD = ROOT / "tests" / "fixtures" / "handout_pd"
ANSWER_KEY = ROOT / "submissions" / "reference"

# A controller that holds the weight it is told about, open loop: the vehicle it flies then
# accelerates at g (1 - m_told / m) whatever it is, which shows which mass the child was told.
OPEN_LOOP = textwrap.dedent("""
    def controller(qd, t, qn, params):
        return params['mass'] * params['gravity'], [0.0, 0.0, 0.0]
""")
HEAVY = textwrap.dedent("""
    name: heavy
    visibility: public
    trajectory: {source: reference, name: hover, params: {position: [0, 0, 1]}}
    motors: ideal
    vehicle:
      overrides: {mass: 0.2}
    termination: {t_final: 1.0, min_time: 0.99, pos_tol: 1e-6, vel_tol: 1e-6, fly_away_m: 100}
""")


def _module(path: Path):
    spec = importlib.util.spec_from_file_location(f"world_grading_{path.stem}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.controller


@pytest.fixture
def open_loop_submission(tmp_path):
    sub = tmp_path / "sub"
    sub.mkdir()
    (sub / "controller.py").write_text(OPEN_LOOP)
    return sub


def _fall(result, told_mass, mass=0.2):
    """The height lost over the flight (m) against the closed form 1/2 g (1 - told / m) t^2."""
    t = result.time[-1]
    expected = 0.5 * nanoplus().gravity * (1 - told_mass / mass) * t * t
    return 1.0 - result.pos[-1, 2], expected


@pytest.mark.parametrize("in_process", [True, pytest.param(False, marks=pytest.mark.skipif(
    not probe_isolation().get("bwrap"), reason="bubblewrap not usable here"))])
def test_the_controller_is_told_controller_params_not_the_vehicle(tmp_path, open_loop_submission, in_process):
    untold = tmp_path / "untold.yaml"
    untold.write_text(HEAVY)
    told = tmp_path / "told.yaml"
    told.write_text(HEAVY + "controller_params: {mass: 0.2}\n")
    run = run_scenario(open_loop_submission, load_scenario(untold), in_process=in_process)
    fell, expected = _fall(run.artifacts.result, 0.176)
    assert fell == pytest.approx(expected, rel=1e-9) and expected > 0.05
    assert run.entry["conditions"] == ["the controller is told mass 0.176 kg; the vehicle weighs 0.2 kg",
                                       "the controller is told maximum thrust maxF 4.32 N; the vehicle's is 4.91 N",
                                       "the controller is told minimum thrust minF 0.0863 N; the vehicle's is 0.0981 N"]
    run = run_scenario(open_loop_submission, load_scenario(told), in_process=in_process)
    fell, _ = _fall(run.artifacts.result, 0.2)
    assert abs(fell) < 1e-9  # told the truth, the open-loop weight holds it up


def test_a_noisy_windy_scenario_grades_the_same_twice():
    windy = next(s for s in load_scenarios([ROOT / "scenarios"], include_hidden=True) if s.name == "windy_diamond")
    a, b = (run_scenario(ANSWER_KEY, windy, in_process=True) for _ in range(2))
    timing = ("controller_ms_median", "controller_ms_max")
    ma, mb = ({k: v for k, v in r.entry["metrics"].items() if k not in timing} for r in (a, b))
    assert ma == mb and a.entry["points"] == b.entry["points"] and a.entry["conditions"] == b.entry["conditions"]
    assert (a.artifacts.result.pos == b.artifacts.result.pos).all()


# ----- conditions in results.json and the report ------------------------------------------
def _flight_fixture():
    spec = importlib.util.spec_from_file_location("report_flight_fixture_w", ROOT / "tests/fixtures/report/flight.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def results_with_conditions():
    flight = _flight_fixture()
    step = flight.fly_step()
    results = flight.results_for(step)
    results["scenarios"][0]["conditions"] = ["wind 3.0 m/s from +x with turbulence sigma 0.5 m/s, seed 7",
                                             "the controller is told mass 0.176 kg " + flight.HOSTILE]
    results["scenarios"][1]["conditions"] = ["SECRET wind 9.9 m/s from -y"]
    return results, {"step": ScenarioArtifacts(step)}


def test_the_report_shows_a_public_scenarios_conditions_and_not_a_hidden_ones(results_with_conditions):
    results, artifacts = results_with_conditions
    for audience_results in (results, redact_for_students(results)):
        html = render_html(audience_results, artifacts)
        assert "<h3>Conditions</h3>" in html
        assert "<li>wind 3.0 m/s from +x with turbulence sigma 0.5 m/s, seed 7</li>" in html
        assert "the controller is told mass 0.176 kg &lt;script&gt;" in html  # escaped like every string
        assert "SECRET wind" not in html
    plain = copy.deepcopy(results)
    for s in plain["scenarios"]:
        s["conditions"] = []
    assert "<h3>Conditions</h3>" not in render_html(plain, artifacts)


def test_a_students_results_carry_no_hidden_conditions(results_with_conditions):
    results, _ = results_with_conditions
    public = redact_for_students(results)
    assert public["scenarios"][0]["conditions"] == results["scenarios"][0]["conditions"]
    assert "conditions" not in public["scenarios"][1]
    assert b"SECRET wind" not in results_json_bytes(public)
    assert b"SECRET wind" in results_json_bytes(results)  # the instructor's file keeps them


# ----- the shipped robustness scenarios and the flights their thresholds came from ---------------
ROBUSTNESS = ("payload", "windy_diamond")


def _entry(scenario, controller):
    pilot = LocalPilot(controller, None, scenario.controller_params())
    result = scenario.fly(pilot)
    return score_scenario(scenario, fault=None, result=result, metrics=compute_metrics(result), checks=[])


@pytest.fixture(scope="module")
def robustness_flights():
    scenarios = {s.name: s for s in load_scenarios([ROOT / "scenarios"], include_hidden=True) if s.name in ROBUSTNESS}
    return {(name, who): _entry(scenarios[name], _module(HANDOUT_PD / f"{who}.py"))
            for name in ROBUSTNESS for who in ("textbook", "soft", "stiff")}


@pytest.mark.parametrize("name", ROBUSTNESS)
def test_a_sound_handout_pd_passes_with_the_documented_margin(robustness_flights, name):
    e = robustness_flights[(name, "textbook")]
    assert e["verdict"] == "ok" and e["points"] == e["max_points"], e["reasons"]
    for key, limit in e["thresholds"].items():
        assert e["metrics"][THRESHOLDS[key][0]] * 1.25 <= limit + 1e-12, key
    assert robustness_flights[(name, "stiff")]["verdict"] == "ok"


@pytest.mark.parametrize("name", ROBUSTNESS)
def test_a_weak_handout_pd_fails_them(robustness_flights, name):
    e = robustness_flights[(name, "soft")]
    assert e["verdict"] == "threshold_missed"
    assert any(r.startswith("RMS error") for r in e["reasons"])
    assert any(r.startswith("Path error") for r in e["reasons"])


def test_told_the_payload_the_answer_key_flies_it_a_hundred_times_closer():
    payload = next(s for s in load_scenarios([ROOT / "scenarios"], include_hidden=True) if s.name == "payload")
    key = _module(ANSWER_KEY / "controller.py")
    untold = _entry(payload, key)["metrics"]["rms_error_m"]
    told = _entry(dataclasses.replace(payload, controller_overrides=dict(payload.vehicle_overrides)), key)
    assert told["metrics"]["rms_error_m"] < untold / 100 and not math.isnan(untold)
