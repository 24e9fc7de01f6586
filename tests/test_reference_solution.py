"""The answer key: the handout's geometry, and tracking well with motor lag (and without it)."""
from __future__ import annotations

import ast
import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest

from reference import nanoplus, simulate, trajectories

KEY = Path(__file__).resolve().parents[1] / "submissions" / "reference"
R2 = math.sqrt(2.0)


def load(module: str):
    spec = importlib.util.spec_from_file_location(f"answer_key_{module}", KEY / f"{module}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


controller = load("controller").controller
circle = load("circle").circle
diamond = load("diamond").diamond
CIRCLE_END = load("circle").DURATION
DIAMOND_END = load("diamond").DURATION


def sample(traj, t_end, n=4001):
    t = np.linspace(0.0, t_end, n)
    states = [traj(v, 0) for v in t]
    return t, {k: np.array([s[k] for s in states]) for k in ("pos", "vel", "acc", "yaw", "yawdot")}


def figures(r):
    err = np.linalg.norm(r.pos - r.desired_pos, axis=1)
    tilt = np.arccos(np.clip(1 - 2 * (r.quat[:, 1] ** 2 + r.quat[:, 2] ** 2), -1, 1))
    return {"rms": math.sqrt(float(np.mean(err ** 2))), "max": float(err.max()),
            "tilt_deg": math.degrees(float(tilt.max())), "saturated": float(np.mean(r.saturated > 0))}


@pytest.mark.parametrize("module", ["controller", "circle", "diamond"])
def test_modules_import_only_numpy_and_the_standard_library(module):
    tree = ast.parse((KEY / f"{module}.py").read_text())
    imported = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            imported |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            assert node.level == 0, f"{module}.py uses a relative import"
            imported.add(node.module.split(".")[0])
    assert imported <= {"math", "numpy"}, imported


# ----- geometry -------------------------------------------------------------------
def test_circle_is_the_handout_helix():
    t, s = sample(circle, CIRCLE_END)
    pos = s["pos"]
    np.testing.assert_allclose(np.hypot(pos[:, 0], pos[:, 1]), 5.0, rtol=1e-12)  # radius 5 about the z axis
    np.testing.assert_allclose(pos[0], [5, 0, 0], atol=1e-12)
    assert np.all(np.diff(pos[:, 2]) >= 0) and pos[0, 2] == 0.0 and pos[-1, 2] == pytest.approx(2.5)
    angle = np.unwrap(np.arctan2(pos[:, 1], pos[:, 0]))
    assert np.all(np.diff(angle) >= 0)                     # counter-clockwise from above
    assert angle[-1] - angle[0] == pytest.approx(2 * math.pi)  # one full turn
    stop = circle(math.inf, 0)
    np.testing.assert_allclose(stop["pos"], [5, 0, 2.5], atol=1e-12)
    assert not np.any(stop["vel"]) and not np.any(stop["acc"])
    assert not np.any(circle(0.0, 0)["vel"])


def test_diamond_is_the_handout_diamond_helix():
    t, s = sample(diamond, DIAMOND_END)
    pos = s["pos"]
    # every point lies on the diamond's edges in yz: |y| + |z - sqrt2| = sqrt2
    np.testing.assert_allclose(np.abs(pos[:, 1]) + np.abs(pos[:, 2] - R2), R2, atol=1e-12)
    assert np.all(np.diff(pos[:, 0]) >= 0) and pos[0, 0] == 0.0 and pos[-1, 0] == pytest.approx(1.0)
    # the corners, in the handout's order, then back to the start's yz
    corners_yz = [(0, 0), (R2, R2), (0, 2 * R2), (-R2, R2), (0, 0)]
    visits = []
    for y, z in corners_yz:
        hit = np.flatnonzero(np.hypot(pos[:, 1] - y, pos[:, 2] - z) < 1e-9)
        hit = hit[hit > (visits[-1] if visits else -1)]
        assert len(hit), f"corner {(y, z)} not visited after the previous one"
        visits.append(hit[0])
    stop = diamond(math.inf, 0)
    np.testing.assert_allclose(diamond(0.0, 0)["pos"], [0, 0, 0], atol=1e-12)
    np.testing.assert_allclose(stop["pos"], [1, 0, 0], atol=1e-12)
    assert not np.any(stop["vel"]) and not np.any(stop["acc"])


@pytest.mark.parametrize("traj, t_end", [(circle, CIRCLE_END), (diamond, DIAMOND_END)])
def test_answer_key_trajectories_have_consistent_derivatives(traj, t_end):
    h = 1e-5
    for t in np.linspace(0, t_end, 83)[1:-1] + 1e-3:
        lo, mid, hi = traj(t - h, 0), traj(t, 0), traj(t + h, 0)
        np.testing.assert_allclose(mid["vel"], (hi["pos"] - lo["pos"]) / (2 * h), atol=1e-6)
        np.testing.assert_allclose(mid["acc"], (hi["vel"] - lo["vel"]) / (2 * h), atol=1e-5)


# ----- flight ------------------------------------------------------------------------
# Measured (500 Hz, t_final 20 s): circle, first-order motors: complete at 8.850 s,
# RMS 0.01 cm, max 0.02 cm, tilt 25.5 deg; ideal motors 8.842 s, RMS 0.23 cm, max 0.51 cm.
# Diamond: 7.920 s, RMS 0.10 cm, max 0.23 cm, tilt 20.7 deg; ideal 8.338 s, RMS 1.34 cm, max 2.43 cm.
FLIGHTS = {
    ("circle", "first_order"): dict(done=9.3, rms=0.002, max=0.005, tilt=30),
    ("circle", "ideal"): dict(done=9.3, rms=0.005, max=0.01, tilt=30),
    ("diamond", "first_order"): dict(done=8.5, rms=0.005, max=0.01, tilt=25),
    ("diamond", "ideal"): dict(done=9.0, rms=0.025, max=0.04, tilt=25),
}


@pytest.mark.parametrize("name, motors", sorted(FLIGHTS))
def test_answer_key_completes_its_trajectories(name, motors):
    traj = {"circle": circle, "diamond": diamond}[name]
    r = simulate(controller, traj, nanoplus(), t_final=20.0, motors=motors)
    limits, got = FLIGHTS[(name, motors)], figures(r)
    assert r.exit_status == "complete", r.message
    assert r.completion_time < limits["done"]
    assert got["rms"] < limits["rms"] and got["max"] < limits["max"], got
    assert got["tilt_deg"] < limits["tilt"] and got["saturated"] == 0.0, got
    # at the end it sits at the handout's stop point
    np.testing.assert_allclose(r.pos[-1], traj(math.inf, 0)["pos"], atol=0.01)


def test_answer_key_runs_are_bit_identical():
    # the controller keeps per-run memory between calls; a second run must not see the first's
    a = simulate(controller, diamond, nanoplus(), t_final=3.0)
    b = simulate(controller, diamond, nanoplus(), t_final=3.0)
    np.testing.assert_array_equal(a.pos, b.pos)
    np.testing.assert_array_equal(a.commanded_moment, b.commanded_moment)


REFERENCE_FLIGHTS = [
    # (trajectory, initial state, min_time, limit on max error after the first second (m))
    (trajectories.make("hover", position=[0, 0, 1], yaw=1.0), {"pos": [0.3, -0.3, 1.3]}, 0.0, 0.35),
    (trajectories.make("line", end=[4, 2, 1], speed=2.0), None, 0.0, 0.01),
    (trajectories.make("figure_eight", yaw="tangent"), None, 12.0, 0.01),
    (trajectories.make("waypoints", points=[[0, 0, 0], [2, 0, 1], [2, 2, 1], [0, 2, 0]],
                       yaw=[0, 1.5, 3, 4.5], speed=1.5), None, 0.0, 0.01),
]


@pytest.mark.parametrize("index", range(len(REFERENCE_FLIGHTS)))
def test_answer_key_flies_the_reference_trajectories(index):
    traj, init, min_time, limit = REFERENCE_FLIGHTS[index]
    r = simulate(controller, traj, nanoplus(), t_final=traj.duration + 4.0, initial_state=init,
                 min_time=min_time)
    assert r.exit_status == "complete", r.message
    late = r.time >= 1.0
    assert np.max(np.linalg.norm(r.pos[late] - r.desired_pos[late], axis=1)) < limit
    # yaw follows too (compared on the circle: the desired yaw may be unwrapped)
    yaw_err = np.angle(np.exp(1j * (r.euler[late, 2] - r.desired_yaw[late])))
    assert np.max(np.abs(yaw_err)) < 0.05
