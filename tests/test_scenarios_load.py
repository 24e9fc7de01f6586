"""Scenario files: the shipped ones load, bad ones give one readable line per problem."""
from __future__ import annotations

import hashlib
import math
import pickle
import re
from pathlib import Path

import numpy as np
import pytest

from grader.scenarios import Scenario, ScenarioError, load_scenario, load_scenarios
from reference import nanoplus, trajectories

ROOT = Path(__file__).resolve().parents[1]
FIXTURES = ROOT / "tests" / "fixtures" / "scenarios"
SHIPPED = sorted([*(ROOT / "scenarios").glob("*/*.yaml"), *(ROOT / "scenarios" / "flightsim").glob("*/*.yaml")])


def _problems(path) -> ScenarioError:
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    return info.value


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_every_shipped_scenario_loads(path):
    s = load_scenario(path)
    assert isinstance(s, Scenario)
    # public/ holds public ones, hidden/ hidden ones; course/ the course simulator's conditions
    # for the student's own circle and diamond, public, decided by the flight alone as there
    assert s.visibility == {"course": "public"}.get(path.parent.name, path.parent.name)
    assert s.sha256 == hashlib.sha256(path.read_bytes()).hexdigest()
    assert s.scoring.points > 0 and (bool(s.scoring.thresholds) == (path.parent.name != "course"))


def test_shipped_scenarios_cover_the_brief():
    by_name = {s.name: s for s in load_scenarios([ROOT / "scenarios"], include_hidden=True)}
    assert by_name["helix"].trajectory_module == "circle" and by_name["helix"].spec == "helix"
    assert by_name["diamond"].trajectory_module == "diamond" and by_name["diamond"].spec == "diamond"
    hover = by_name["hover"]
    assert hover.trajectory_source == "reference" and hover.termination.min_time > 0
    start = np.array(hover.initial_state["pos"])
    assert 0.3 <= np.linalg.norm(start - hover.reference_trajectory()(0.0)[:3]) <= 0.5
    # the function form's hidden scenarios fly the grader's trajectories; the flightsim form's
    # (scenarios/flightsim/hidden) fly the student's WaypointTraj through the scenario's points
    hidden = [s for s in by_name.values() if s.hidden and s.vehicle_model == "nanoplus"]
    assert len(hidden) >= 3 and all(s.trajectory_source == "reference" for s in hidden)
    flightsim = [s for s in by_name.values() if s.vehicle_model == "crazyflie"]
    assert {s.trajectory_module for s in flightsim if s.trajectory_source == "student"} == {"waypoint_traj"}
    assert all(s.spec == "waypoints" and s.points for s in flightsim if s.trajectory_source == "student")


def test_the_readme_example_is_a_valid_scenario(tmp_path):
    text = (ROOT / "scenarios" / "README.md").read_text(encoding="utf-8")
    example = re.search(r"```yaml\n(.*?)```", text, re.S).group(1)
    path = tmp_path / "example.yaml"
    path.write_text(example, encoding="utf-8")
    s = load_scenario(path)
    assert s.trajectory_name == "helix" and s.trajectory_params == {"radius": 3.0, "duration": 7.0}
    assert s.scoring.time_credit.full_at_s == 8.0 and s.scoring.error_credit.zero_at_m == 0.10
    assert s.limits["controller_call_s"] == 0.05


# fixture -> (line, field, words in the message, words in the fix)
BAD = {
    "unknown_key_motor.yaml": (6, "motor", "unknown key", "did you mean 'motors'?"),
    "unknown_key_threshold.yaml": (8, "scoring.max_rms_eror_m", "unknown key", "did you mean 'max_rms_error_m'?"),
    "wrong_type_rate.yaml": (6, "control_rate_hz", "expected a number, got the text '500 Hz'", "plain number"),
    "zero_rate.yaml": (6, "control_rate_hz", "must be above 0", ""),
    "negative_tolerance.yaml": (8, "termination.pos_tol", "-0.01 is out of range", ""),
    "missing_visibility.yaml": (1, "", "missing required key 'visibility'", "visibility:"),
    "yaml_syntax_error.yaml": (5, "", "YAML syntax error", "indentation"),
    "empty.yaml": (1, "", "the file is empty", "README"),
    "comments_only.yaml": (1, "", "the file is empty", ""),
    "unknown_trajectory_name.yaml": (5, "trajectory.name", "unknown reference trajectory 'figure_eigth'",
                                     "did you mean 'figure_eight'?"),
    "bad_trajectory_param.yaml": (6, "trajectory.params", "radius", ""),
    "duplicate_key.yaml": (7, "motors", "appears twice (also on line 6)", "only one"),
    "spec_on_reference_trajectory.yaml": (6, "spec", "student's own trajectory", "spec: none"),
    "student_without_module.yaml": (3, "trajectory", "missing key 'module'", "module: circle"),
    "min_time_after_t_final.yaml": (8, "termination.min_time", "not before t_final 5 s", ""),
    "credit_shares_over_one.yaml": (6, "scoring", "add up to 1.2", "at most 1"),
    "vector_wrong_length.yaml": (7, "initial_state.pos", "a list of 3 numbers", "[0, 0, 0]"),
    "name_with_spaces.yaml": (1, "name", "'My Helix' may contain only", "helix_fast"),
    "not_a_mapping.yaml": (1, "", "holds a list", ""),
    # what the controller is told, and the world's disturbances
    "controller_params_unknown_key.yaml": (5, "controller_params.mas", "unknown key", "did you mean 'mass'?"),
    "controller_params_inertia_not_symmetric.yaml": (5, "controller_params.I", "not symmetric", "I[i][j]"),
    "maxangle_in_overrides.yaml": (6, "vehicle.overrides.maxangle", "does not change the vehicle",
                                   "under controller_params"),
    "wind_without_mapping.yaml": (4, "wind", "expected a mapping", ""),
    "wind_velocity_two_numbers.yaml": (5, "wind.velocity", "a list of 3 numbers", "[0, 0, 0]"),
    "wind_negative_drag.yaml": (6, "wind.drag_coefficient", "-0.003 is out of range: it must be at least 0", ""),
    "turbulence_zero_sigma.yaml": (6, "wind.turbulence.sigma", "must be above 0", ""),
    "turbulence_time_scale_with_unit.yaml": (7, "wind.turbulence.time_scale", "got the text '1 s'",
                                             "plain number"),
    "turbulence_without_seed.yaml": (6, "wind.turbulence", "missing required key 'seed'", "seed:"),
    "gust_after_t_final.yaml": (7, "wind.gust.time", "9.5 s is not before t_final 8 s", "earlier"),
    "gust_zero_duration.yaml": (7, "wind.gust.duration", "must be above 0", ""),
    "gust_force_scalar.yaml": (8, "wind.gust.force", "a list of 3 numbers, got the number 0.5", "[0, 0, 0]"),
    "sensors_without_seed.yaml": (4, "sensors", "missing required key 'seed'", "the same seed, the same noise"),
    "sensors_seed_not_whole.yaml": (5, "sensors.seed", "expected an integer, got 1.5", ""),
    "sensors_all_zero.yaml": (4, "sensors", "changes nothing", "remove 'sensors'"),
    "noise_negative_pos.yaml": (7, "sensors.noise.pos", "-0.005 is out of range", ""),
    "noise_vel_with_unit.yaml": (7, "sensors.noise.vel", "got the text '2 cm/s'", "without units"),
    "noise_euler_misspelt.yaml": (7, "sensors.noise.eulr", "unknown key", "did you mean 'euler'?"),
    "noise_omega_negative.yaml": (7, "sensors.noise.omega", "-0.02 is out of range", ""),
    "noise_not_a_mapping.yaml": (6, "sensors.noise", "expected a mapping", ""),
    "bias_walk_unknown_field.yaml": (7, "sensors.bias_walk.position", "unknown key", "pos, vel, euler, omega"),
    "bias_walk_negative_vel.yaml": (6, "sensors.bias_walk.vel", "-0.01 is out of range", ""),
    "latency_state_ticks_fraction.yaml": (5, "latency.state_ticks", "expected an integer, got 2.5", ""),
    "latency_command_ticks_negative.yaml": (5, "latency.command_ticks", "-1 is out of range", ""),
    "latency_in_seconds.yaml": (5, "latency.state_s", "unknown key", "did you mean 'state_ticks'?"),
    "speed_cut_rotor_five.yaml": (5, "motor_faults.speed_cut.rotor", "5 is out of range: it must be at least 1 "
                                                                       "and at most 4", ""),
    "speed_cut_factor_above_one.yaml": (7, "motor_faults.speed_cut.factor", "1.5 is out of range", ""),
    "speed_cut_after_t_final.yaml": (9, "motor_faults.speed_cut.time", "not before t_final 5 s", "earlier"),
    "km_drop_zero_factor.yaml": (7, "motor_faults.km_drop.factor", "must be above 0", ""),
    "km_drop_with_ideal_motors.yaml": (6, "motor_faults.km_drop", "ideal motors (the default) have no lag",
                                       "first_order"),
    "km_drop_with_default_motors.yaml": (5, "motor_faults.km_drop", "ideal motors (the default) have no lag",
                                         "first_order"),
    "derivatives_on_reference_trajectory.yaml": (5, "scoring.derivatives", "only a student trajectory with a spec",
                                                 "remove 'derivatives'"),
    "derivatives_unknown_rule.yaml": (5, "scoring.derivatives.on_failure", "ignore", "penalty"),
    "km_drop_without_rotor.yaml": (5, "motor_faults.km_drop", "missing required key 'rotor'", "rotor:"),
    "km_drop_negative_time.yaml": (8, "motor_faults.km_drop.time", "-2 is out of range", ""),
    "motor_faults_unknown_kind.yaml": (5, "motor_faults.stuck_rotor", "unknown key", "speed_cut, km_drop"),
}


def test_every_fixture_is_covered():
    assert {p.name for p in FIXTURES.glob("*.yaml")} == set(BAD) | {"many_problems.yaml"}


@pytest.mark.parametrize("name", sorted(BAD))
def test_a_bad_file_names_line_field_and_fix(name):
    line, field, message, fix = BAD[name]
    err = _problems(FIXTURES / name)
    assert len(err.problems) == 1, str(err)  # one mistake, one line: no echo of it elsewhere
    assert (err.line, err.field) == (line, field)
    assert message in err.message
    assert fix in err.fix
    assert err.path == FIXTURES / name
    rendered = str(err).splitlines()
    assert rendered[0].startswith(f"tests/fixtures/scenarios/{name}:{line}: " if Path.cwd() == ROOT
                                  else f"{FIXTURES / name}:{line}: ")
    assert "Traceback" not in str(err)


def test_the_rendered_line_reads_as_documented(monkeypatch):
    monkeypatch.chdir(ROOT)
    err = _problems(Path("tests/fixtures/scenarios/unknown_key_threshold.yaml"))
    assert str(err) == ("tests/fixtures/scenarios/unknown_key_threshold.yaml:8: scoring.max_rms_eror_m: "
                        "unknown key; did you mean 'max_rms_error_m'?")


def test_all_problems_of_a_file_are_reported_in_line_order():
    err = _problems(FIXTURES / "many_problems.yaml")
    got = [(p.line, p.field) for _, p in err.problems]
    assert got == [(2, "visibility"), (7, "control_rate_hz"), (9, "termination.vel_tol"), (11, "scoring.pointz")]
    assert len(str(err).splitlines()) == 4


def _write(tmp_path, text, name="s.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


MINIMAL = "name: {name}\nvisibility: public\ntrajectory: {{source: reference, name: hover}}\n"


def test_defaults_are_filled_in(tmp_path):
    s = load_scenario(_write(tmp_path, MINIMAL.format(name="plain")))
    # ideal motors by default: the handout's first approximation, what students design for
    assert (s.motors, s.control_rate_hz, s.initial_state, s.spec) == ("ideal", 500.0, None, None)
    assert s.termination.t_final == 20.0 and s.termination.pos_tol == 0.01
    assert s.limits == {} and s.vehicle_overrides == {}
    assert s.scoring.points == 10.0 and s.scoring.thresholds == {}


def test_student_module_implies_its_spec(tmp_path):
    for module, spec in (("circle", "helix"), ("diamond", "diamond")):
        s = load_scenario(_write(tmp_path, f"name: x\nvisibility: public\n"
                                           f"trajectory: {{source: student, module: {module}}}\n"))
        assert (s.trajectory_module, s.spec, s.reference_trajectory()) == (module, spec, None)
    s = load_scenario(_write(tmp_path, "name: x\nvisibility: public\n"
                                       "trajectory: {source: student, module: circle}\nspec: none\n"))
    assert s.spec is None


def test_vehicle_overrides_reach_the_vehicle(tmp_path):
    p = _write(tmp_path, MINIMAL.format(name="heavy") + "vehicle:\n  overrides:\n    mass: 0.2\n    arm_length: 0.086\n")
    params = load_scenario(p).vehicle_params()
    assert params.mass == 0.2 and params.arm_length == 0.086
    assert params.hover_rotor_speed == pytest.approx(nanoplus().hover_rotor_speed * math.sqrt(0.2 / 0.176))


def test_bad_vehicle_overrides(tmp_path):
    p = _write(tmp_path, MINIMAL.format(name="v") + "vehicle:\n  overrides:\n    mas: 0.2\n"
                                                     "    max_thrust_ratio: 0.9\n"
                                                     "    I: [[1, 0, 0], [0, 1, 0], [0.5, 0, 1]]\n")
    fields = {p.field: p for _, p in _problems(p).problems}
    assert "did you mean 'mass'?" in fields["vehicle.overrides.mas"].fix
    assert "cannot hold the vehicle up" in fields["vehicle.overrides.max_thrust_ratio"].message
    assert "not symmetric" in fields["vehicle.overrides.I"].message


def test_reference_trajectory_is_the_registrys_as_eleven_numbers(tmp_path):
    p = _write(tmp_path, "name: line\nvisibility: hidden\ntrajectory:\n  source: reference\n  name: line\n"
                         "  params: {start: [0, 0, 0], end: [2, 1, 1], duration: 3.0}\n")
    s = load_scenario(p)
    traj = s.reference_trajectory()
    expected = trajectories.make("line", start=[0, 0, 0], end=[2, 1, 1], duration=3.0)
    for t in (0.0, 1.3, 2.9, math.inf):
        got = traj(t)
        assert got.shape == (11,)
        np.testing.assert_array_equal(got[0:3], expected(t)["pos"])
        np.testing.assert_array_equal(got[3:6], expected(t)["vel"])
    np.testing.assert_array_equal(traj(math.inf)[0:3], [2, 1, 1])


def test_limits_are_the_sandbox_limits_keywords(tmp_path):
    p = _write(tmp_path, MINIMAL.format(name="l") + "limits:\n  controller_call_s: 0.02\n  run_cpu_s: 30\n"
                                                     "  output_kb: 64\n  memory_mb: 256\n")
    s = load_scenario(p)
    assert s.limits == {"controller_call_s": 0.02, "cpu_s": 30.0, "output_bytes": 65536, "memory_mb": 256}
    sandbox = pytest.importorskip("grader.sandbox")
    limits = sandbox.Limits(**s.limits)
    assert limits.cpu_s == 30.0 and limits.output_bytes == 65536


def test_limits_reject_wrong_names_and_values(tmp_path):
    p = _write(tmp_path, MINIMAL.format(name="l") + "limits:\n  memory_mb: 0.5\n  cpu_seconds: 3\n")
    fields = {p.field: p for _, p in _problems(p).problems}
    assert "integer" in fields["limits.memory_mb"].message
    assert "unknown key" in fields["limits.cpu_seconds"].message


def test_visibility_must_match_the_directory(tmp_path):
    (tmp_path / "public").mkdir()
    (tmp_path / "hidden").mkdir()
    p = _write(tmp_path / "public", MINIMAL.format(name="x").replace("public", "hidden"))
    assert "ships to students" in _problems(p).message
    q = _write(tmp_path / "hidden", MINIMAL.format(name="y"))
    assert "'hidden' directory but says public" in _problems(q).message
    # a directory further up does not count: a checkout may live under /home/someone/public/
    (tmp_path / "public" / "course").mkdir()
    r = _write(tmp_path / "public" / "course", MINIMAL.format(name="z").replace("public", "hidden"))
    assert load_scenario(r).hidden


def test_duplicate_names_name_both_files(tmp_path):
    a = _write(tmp_path, MINIMAL.format(name="same"), "a.yaml")
    b = _write(tmp_path, MINIMAL.format(name="same"), "b.yaml")
    with pytest.raises(ScenarioError) as info:
        load_scenarios([tmp_path], include_hidden=True)
    err = info.value
    assert err.path == b and err.line == 1 and err.field == "name"
    assert str(a) in err.message or a.name in err.message


def test_problems_of_several_files_are_reported_together(tmp_path):
    _write(tmp_path, MINIMAL.format(name="a") + "motor: ideal\n", "a.yaml")
    _write(tmp_path, MINIMAL.format(name="b") + "control_rate_hz: -1\n", "b.yaml")
    with pytest.raises(ScenarioError) as info:
        load_scenarios([tmp_path], include_hidden=True)
    lines = str(info.value).splitlines()
    assert len(lines) == 2 and "a.yaml:4: motor" in lines[0] and "b.yaml:4: control_rate_hz" in lines[1]


def test_a_missing_file_is_a_scenario_error(tmp_path):
    err = _problems(tmp_path / "nope.yaml")
    assert "cannot read" in err.message


def test_loading_is_deterministic():
    a = load_scenario(ROOT / "scenarios" / "public" / "helix.yaml")
    b = load_scenario(ROOT / "scenarios" / "public" / "helix.yaml")
    assert a == b


def test_numbers_written_with_an_exponent_are_numbers(tmp_path):
    # YAML 1.1 reads 1e-3 as text; an instructor writing it means a number
    p = _write(tmp_path, MINIMAL.format(name="e") + "termination: {pos_tol: 1e-3, vel_tol: 5E-3}\n"
                                                     "initial_state: {pos: [1e-1, 0, 2]}\n")
    s = load_scenario(p)
    assert (s.termination.pos_tol, s.termination.vel_tol) == (0.001, 0.005)
    assert s.initial_state["pos"] == [0.1, 0.0, 2.0]


def test_tabs_and_bytes_that_are_not_text(tmp_path):
    tabs = _write(tmp_path, "name: x\nvisibility: public\ntrajectory:\n\tsource: student\n", "tabs.yaml")
    err = _problems(tabs)
    assert err.line == 4 and "YAML syntax error" in err.message and "tabs" in err.fix
    binary = tmp_path / "binary.yaml"
    binary.write_bytes(b"\xff\xfe\x00")
    assert "not UTF-8" in _problems(binary).message


def test_a_trajectory_that_fails_to_build_is_a_sentence_not_a_traceback(tmp_path, monkeypatch):
    def broken(name, **params):
        raise ZeroDivisionError("division by zero")
    monkeypatch.setattr(trajectories, "make", broken)
    err = _problems(_write(tmp_path, MINIMAL.format(name="z")))
    assert err.field == "trajectory.params" and "ZeroDivisionError" in err.message


def test_a_scenario_survives_pickling_and_hashes():
    # the grading pipeline hands scenarios to worker processes
    s = load_scenario(ROOT / "scenarios" / "public" / "hover.yaml")
    copy = pickle.loads(pickle.dumps(s))
    assert copy == s and hash(copy) == hash(s) and len({s, copy}) == 1
    np.testing.assert_array_equal(copy.reference_trajectory()(0.5), s.reference_trajectory()(0.5))


def test_a_scenario_error_survives_pickling():
    err = _problems(FIXTURES / "many_problems.yaml")
    copy = pickle.loads(pickle.dumps(err))
    assert str(copy) == str(err) and copy.problems == err.problems and copy.line == err.line
