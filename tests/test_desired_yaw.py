"""A reference trajectory's desired yaw reaches the controller wrapped into (-pi, pi], like the
measured yaw, unless the scenario asks for it continuous; and why that matters on helix_facing."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from grader.grade.pipeline import run_scenario
from grader.scenarios import ScenarioError, load_scenario
from grader.scenarios.model import wrap_angle

ROOT = Path(__file__).resolve().parents[1]
HELIX_FACING = ROOT / "scenarios" / "hidden" / "helix_facing.yaml"
# a PD of equations (10) and (14)-(17) whose yaw error is yaw_des - yaw, not wrapped
HOVER_PD = ROOT / "submissions" / "hostile" / "_shared" / "hoverpd.py"


@pytest.fixture
def unwrapped_pd(tmp_path):
    sub = tmp_path / "unwrapped_pd"
    sub.mkdir()
    (sub / "hoverpd.py").write_text(HOVER_PD.read_text())
    (sub / "controller.py").write_text("from hoverpd import hover_command\n\n\n"
                                       "def controller(qd, t, qn, params):\n    return hover_command(qd, qn, params)\n")
    return sub


def _variant(tmp_path, desired_yaw=None, **changes) -> Path:
    doc = yaml.safe_load(HELIX_FACING.read_text())
    doc["trajectory"].pop("desired_yaw", None)
    if desired_yaw is not None:
        doc["trajectory"]["desired_yaw"] = desired_yaw
    doc.update(changes)
    path = tmp_path / "hidden" / "facing.yaml"
    path.parent.mkdir(exist_ok=True)
    path.write_text(yaml.safe_dump(doc))
    return path


def test_wrap_angle_is_exact_and_lands_in_the_half_open_range():
    for angle in np.linspace(-20, 20, 4001):
        w = wrap_angle(float(angle))
        assert -math.pi < w <= math.pi
        turns = (angle - w) / (2 * math.pi)
        assert abs(turns - round(turns)) < 1e-12
    assert wrap_angle(math.pi) == math.pi and wrap_angle(-math.pi) == math.pi
    assert wrap_angle(0.25) == 0.25 and wrap_angle(-3.0) == -3.0


def test_wrapped_is_the_default_and_changes_only_the_yaw(tmp_path):
    wrapped = load_scenario(_variant(tmp_path))
    assert wrapped.wrap_yaw
    continuous = load_scenario(_variant(tmp_path, "continuous"))
    assert not continuous.wrap_yaw
    a, b = wrapped.reference_trajectory(), continuous.reference_trajectory()
    raw = np.array([b(t)[9] for t in np.linspace(0, 12, 1201)])
    assert raw.max() > math.pi + 1  # the heading really runs past pi
    for t in np.linspace(0, 12, 1201):
        da, db = a(t), b(t)
        np.testing.assert_array_equal(np.delete(da, 9), np.delete(db, 9))  # pos, vel, acc, yawdot untouched
        assert -math.pi < da[9] <= math.pi and da[9] == wrap_angle(db[9])
    assert a(math.inf)[9] == wrap_angle(b(math.inf)[9])


def test_a_student_trajectory_cannot_ask_for_it(tmp_path):
    doc = yaml.safe_load((ROOT / "scenarios" / "public" / "helix.yaml").read_text())
    doc["trajectory"]["desired_yaw"] = "wrapped"
    path = tmp_path / "public" / "helix.yaml"
    path.parent.mkdir()
    path.write_text(yaml.safe_dump(doc))
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    assert "trajectory.desired_yaw" in str(info.value) and "as the student's module returns it" in str(info.value)


def test_an_unknown_choice_names_the_two(tmp_path):
    with pytest.raises(ScenarioError) as info:
        load_scenario(_variant(tmp_path, "unwrapped"))
    assert "trajectory.desired_yaw" in str(info.value) and "wrapped, continuous" in str(info.value)


def test_an_unwrapped_yaw_error_flies_away_only_when_the_desired_yaw_is_continuous(tmp_path, unwrapped_pd):
    """The reason helix_facing wraps: equation (10) as written jumps by 2 pi at the crossing."""
    continuous = run_scenario(unwrapped_pd, load_scenario(_variant(tmp_path, "continuous")), in_process=True).entry
    assert continuous["verdict"] == "fly_away", continuous["reasons"]
    assert 4.0 < float(continuous["message"].rsplit("t = ", 1)[1].split()[0]) < 5.5
    wrapped = run_scenario(unwrapped_pd, load_scenario(_variant(tmp_path, "wrapped")), in_process=True).entry
    assert wrapped["verdict"] == "ok", wrapped["reasons"]
