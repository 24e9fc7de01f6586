"""The robustness keys of a scenario file: what they load into, what the controller is told, the conditions."""
from __future__ import annotations

import math
import pickle
import re
from pathlib import Path

import pytest

from grader.scenarios import load_scenario, load_scenarios
from grader.scenarios.conditions import conditions
from reference import nanoplus
from reference.world import World

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "scenarios" / "README.md").read_text(encoding="utf-8")
MINIMAL = "name: {name}\nvisibility: public\ntrajectory: {{source: reference, name: hover}}\n"


def _write(tmp_path, text, name="s.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def same(a, b) -> bool:
    """Two VehicleParams with the same primary parameters."""
    return a.to_dict() == b.to_dict()


def _readme_robustness_example() -> str:
    section = README[README.index("## Robustness"):]
    return re.search(r"```yaml\n(.*?)```", section, re.S).group(1)


def test_a_plain_scenario_is_a_perfect_world(tmp_path):
    s = load_scenario(_write(tmp_path, MINIMAL.format(name="plain")))
    assert (s.wind, s.sensors, s.latency, s.motor_faults, s.controller_overrides) == (None, None, None, None, {})
    assert s.world() == World() and s.world().calm
    assert same(s.controller_vehicle(), nanoplus()) and same(s.vehicle_params(), nanoplus())
    assert conditions(s) == []


def test_the_controller_is_told_the_nanoplus_unless_the_file_says_otherwise(tmp_path):
    heavy = MINIMAL.format(name="heavy") + "vehicle:\n  overrides: {mass: 0.2, arm_length: 0.09}\n"
    s = load_scenario(_write(tmp_path, heavy))
    assert s.vehicle_params().mass == 0.2 and same(s.controller_vehicle(), nanoplus())
    # the thrust limits are multiples of m g, so a heavier vehicle has stronger rotors too
    assert conditions(s) == ["the controller is told mass 0.176 kg; the vehicle weighs 0.2 kg",
                             "the controller is told arm length 0.085 m; the vehicle's is 0.09 m",
                             "the controller is told maximum thrust maxF 4.32 N; the vehicle's is 4.91 N",
                             "the controller is told minimum thrust minF 0.0863 N; the vehicle's is 0.0981 N"]
    told = load_scenario(_write(tmp_path, heavy + "controller_params: {mass: 0.2, km: 25, maxangle: 0.5}\n"))
    assert told.controller_vehicle().mass == 0.2 and told.controller_vehicle().km == 25.0
    assert told.controller_vehicle().student_params()["maxangle"] == 0.5
    assert conditions(told) == [
        "the vehicle's mass is 0.2 kg (the handout's Nano+: 0.176 kg), and the controller is told so",
        "the controller is told arm length 0.085 m; the vehicle's is 0.09 m",
        "the controller is told motor gain km 25 1/s; the vehicle's is 20 1/s",
        "the vehicle's maximum thrust maxF is 4.91 N (the handout's Nano+: 4.32 N), and the controller is told so",
        "the vehicle's minimum thrust minF is 0.0981 N (the handout's Nano+: 0.0863 N), and the controller is told so",
        "the controller is told maxangle 0.5 rad (the handout's Nano+: 0.698 rad)"]


def test_the_readme_robustness_example_loads_into_its_world_and_reads_as_documented(tmp_path):
    s = load_scenario(_write(tmp_path, _readme_robustness_example()))
    world = s.world()
    assert world.wind.velocity == (0.0, -3.0, 0.0) and world.wind.drag_coefficient == 0.0031
    assert (world.wind.turbulence.sigma, world.wind.turbulence.time_scale, world.wind.turbulence.seed) == (0.7, 1.0, 7)
    assert (world.wind.gust.start, world.wind.gust.duration, world.wind.gust.peak) == (6.0, 0.4, (0.0, 0.0, -0.6))
    assert world.noise.seed == 620 and world.noise.sigma == {"pos": 0.003, "vel": 0.01, "euler": 0.003, "omega": 0.01}
    assert world.noise.walk == {"vel": 0.002}
    assert (world.state_ticks, world.command_ticks) == (1, 2)
    assert (world.speed_cut.rotor, world.speed_cut.factor, world.speed_cut.time) == (2, 0.85, 4.0)
    assert (world.km_drop.rotor, world.km_drop.factor, world.km_drop.time) == (4, 0.5, 2.0)
    assert same(s.controller_vehicle(), nanoplus()) and s.vehicle_params().maxF == pytest.approx(nanoplus().maxF)
    # the sentences the README lists are the ones the grader writes
    listed = README[README.index("for example (the file below"):README.index("A hidden scenario's conditions")]
    bullets = [line[2:] for line in listed.splitlines() if line.startswith("- ")]
    assert conditions(s) == bullets


def test_a_gust_falls_on_whole_control_ticks(tmp_path):
    base = MINIMAL.format(name="g") + "wind:\n  gust: {time: 1.0011, duration: 0.3007, force: [0, 1, 0]}\n"
    gust = load_scenario(_write(tmp_path, base)).world().wind.gust
    assert (gust.start, gust.duration) == (pytest.approx(1.002), pytest.approx(0.3))
    slow = load_scenario(_write(tmp_path, base + "control_rate_hz: 200\n")).world().wind.gust
    assert (slow.start, slow.duration) == (pytest.approx(1.005), pytest.approx(0.3))
    short = load_scenario(_write(tmp_path, MINIMAL.format(name="g") +
                                 "wind:\n  gust: {time: 1, duration: 0.0001, force: [0, 1, 0]}\n")).world().wind.gust
    assert short.duration == pytest.approx(0.002)  # at least one tick


def test_still_air_has_drag_and_no_wind_section_has_none(tmp_path):
    still = load_scenario(_write(tmp_path, MINIMAL.format(name="a") + "wind: {}\n"))
    assert still.world().wind.velocity == (0.0, 0.0, 0.0)
    assert still.world().wind.drag_coefficient == pytest.approx(0.5 * 1.225 * 0.005)
    assert conditions(still) == ["still air; drag coefficient 0.0031 kg/m (drag = coefficient x airspeed squared)"]
    assert load_scenario(_write(tmp_path, MINIMAL.format(name="b"))).world().wind is None


def test_latency_and_faults_alone(tmp_path):
    s = load_scenario(_write(tmp_path, MINIMAL.format(name="l") + "control_rate_hz: 250\n"
                             "latency: {command_ticks: 3}\nmotor_faults:\n  km_drop: {rotor: 1, factor: 0.25}\n"
                             "motors: first_order\n"))
    assert (s.world().state_ticks, s.world().command_ticks) == (0, 3)
    assert s.world().speed_cut is None and s.world().km_drop.time == 0.0
    assert conditions(s) == [
        "the rotors follow their commands with the motor lag of the handout's section 3.3: dω/dt = km (ω_des − ω), "
        "km = 20 1/s (a time constant of 50 ms), not at once as with perfect motors",
        "the controller is called 250 times a second (every 4 ms; the default is 500 Hz), its commands held in "
        "between",
        "its commands take effect 3 control ticks (12 ms) late",
        "from t = 0.00 s rotor 1's motor follows its command with km = 5 1/s instead of 20 1/s "
        "(time constant 200 ms instead of 50 ms)"]


def test_the_shipped_hidden_scenarios_say_what_their_controller_is_told():
    by_name = {s.name: s for s in load_scenarios([ROOT / "scenarios"], include_hidden=True)}
    eight = by_name["figure_eight"]
    assert eight.controller_vehicle().mass == eight.vehicle_params().mass == 0.1936
    payload = by_name["payload"]
    assert same(payload.controller_vehicle(), nanoplus()) and payload.vehicle_params().mass == 0.196
    # the Nano+'s own rotors carry the payload
    assert payload.vehicle_params().rotor_speed_max == pytest.approx(nanoplus().rotor_speed_max, rel=1e-6)
    assert conditions(payload)[0] == "the controller is told mass 0.176 kg; the vehicle weighs 0.196 kg"
    assert conditions(payload)[1].startswith("the controller is told inertia Ixx 0.00025")
    windy = by_name["windy_diamond"]
    assert windy.world().wind.turbulence is not None and windy.world().noise is not None
    assert [c.split(" ")[0] for c in conditions(windy)] == ["the", "wind", "a", "the"]
    assert "motor lag" in conditions(windy)[0]
    # the public ones are perfect worlds, but for the one that is about the motor lag (and the
    # course's conditions in scenarios/course, with its thrust rule)
    assert all(conditions(s) == [] for s in by_name.values()
               if not s.hidden and s.name != "motor_lag" and s.thrust_limits == "per_rotor")
    assert [c.split(":")[0] for c in conditions(by_name["motor_lag"])] == [
        "the rotors follow their commands with the motor lag of the handout's section 3.3"]


def test_a_scenario_with_a_world_survives_pickling():
    s = next(s for s in load_scenarios([ROOT / "scenarios"], include_hidden=True) if s.name == "windy_diamond")
    copy = pickle.loads(pickle.dumps(s))
    assert copy == s and conditions(copy) == conditions(s)
    a, b = s.world().wind.turbulence, copy.world().wind.turbulence
    assert a.velocity(3.3) == b.velocity(3.3) and not math.isnan(a.velocity(3.3)[0])
