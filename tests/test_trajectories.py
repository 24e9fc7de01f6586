"""Reference trajectories: derivatives consistent with positions, at rest at both ends, geometry."""
from __future__ import annotations

import math

import numpy as np
import pytest

from reference import trajectories

CASES = {
    "hover": ("hover", {"position": [1.0, -2.0, 3.0], "yaw": 0.3}),
    "line": ("line", {}),
    "line-speed-yaw-spin": ("line", {"start": [1, 2, 3], "end": [-1, 0, 2], "speed": 0.8,
                                     "yaw": 0.5, "yaw_end": -1.0}),
    "line-tangent": ("line", {"end": [-2, -1, 0.5], "yaw": "tangent", "ramp": 1.0}),
    "helix": ("helix", {}),
    "helix-cw-tangent": ("helix", {"clockwise": True, "turns": 1.5, "yaw": "tangent", "duration": 9.0}),
    "diamond_helix": ("diamond_helix", {}),
    "figure_eight": ("figure_eight", {}),
    "figure_eight-tangent": ("figure_eight", {"yaw": "tangent", "loops": 2, "climb": 1.0}),
    "waypoints": ("waypoints", {"points": [[0, 0, 0], [1, 0, 1], [2, 1, 1], [2, 2, 0.5]], "speed": 1.0}),
    "waypoints-jerk-yawlist": ("waypoints", {"points": [[0, 0, 0], [1, 1, 0], [0, 2, 1]], "order": "jerk",
                                             "yaw": [0.0, 1.0, 3.0], "duration": 5.0}),
    "waypoints-tangent": ("waypoints", {"points": [[0, 0, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1.5]],
                                        "yaw": "tangent", "speed": 0.7}),
}


def build(case):
    name, params = CASES[case]
    return trajectories.make(name, **params)


def sample_times(traj, n=97):
    if traj.duration == 0:
        return np.linspace(0.01, 2.0, n)
    # interior points, avoiding exact ramp and waypoint junctions
    return np.linspace(0.0, traj.duration, n + 2)[1:-1] + 1e-4 * math.pi


@pytest.mark.parametrize("case", sorted(CASES))
def test_velocity_and_acceleration_are_the_derivatives_of_position(case):
    traj = build(case)
    h = 1e-5
    worst = 0.0
    for t in sample_times(traj):
        lo, mid, hi = traj(t - h), traj(t), traj(t + h)
        vel_num = (hi["pos"] - lo["pos"]) / (2 * h)
        acc_num = (hi["vel"] - lo["vel"]) / (2 * h)
        yawdot_num = (hi["yaw"] - lo["yaw"]) / (2 * h)
        scale_v = 1.0 + np.max(np.abs(mid["vel"]))
        scale_a = 1.0 + np.max(np.abs(mid["acc"]))
        np.testing.assert_allclose(mid["vel"], vel_num, atol=1e-6 * scale_v, err_msg=f"vel at t={t}")
        np.testing.assert_allclose(mid["acc"], acc_num, atol=1e-6 * scale_a, err_msg=f"acc at t={t}")
        assert abs(mid["yawdot"] - yawdot_num) < 1e-6 * (1 + abs(mid["yawdot"])), f"yawdot at t={t}"
        worst = max(worst, float(np.max(np.abs(mid["vel"] - vel_num))))
    assert worst < 1e-6


@pytest.mark.parametrize("case", sorted(CASES))
def test_starts_at_rest_and_ends_at_rest_at_the_stop(case):
    traj = build(case)
    start, stop = traj(0.0), traj(math.inf)
    for state in (start, stop):
        assert np.all(state["vel"] == 0) and np.all(state["acc"] == 0) and state["yawdot"] == 0
        assert all(np.isfinite(state["pos"])) and math.isfinite(state["yaw"])
    # continuity into the rest states: just after the start and just before the end
    eps = 1e-4
    near_start, near_end = traj(eps), traj(traj.duration - eps)
    for near, rest in ((near_start, start), (near_end, stop)):
        assert np.linalg.norm(near["pos"] - rest["pos"]) < 1e-9
        assert np.linalg.norm(near["vel"]) < 1e-5
        assert np.linalg.norm(near["acc"]) < 1e-2
        assert abs(near["yaw"] - rest["yaw"]) < 1e-9
    # past the end it stays where t = inf puts it
    later = traj(traj.duration + 5.0)
    np.testing.assert_array_equal(later["pos"], stop["pos"])
    assert later["yaw"] == stop["yaw"]


@pytest.mark.parametrize("case", sorted(CASES))
def test_acceleration_is_continuous(case):
    traj = build(case)
    if traj.duration == 0:
        return
    t = np.linspace(0, traj.duration, 20001)
    acc = np.array([traj(v)["acc"] for v in t])
    step = np.max(np.linalg.norm(np.diff(acc, axis=0), axis=1))
    peak = np.max(np.linalg.norm(acc, axis=1))
    # a jump would show as one step of order the peak; smooth motion moves ~peak * dt / duration
    assert step < 2e-3 * (1 + peak)


@pytest.mark.parametrize("case", sorted(CASES))
def test_desired_array_matches_the_dict_and_is_deterministic(case):
    a, b = build(case), build(case)
    for t in (0.0, 0.37, 1.9, math.inf):
        d = a(t)
        expect = np.concatenate([d["pos"], d["vel"], d["acc"], [d["yaw"], d["yawdot"]]])
        np.testing.assert_array_equal(a.desired(t), expect)
        np.testing.assert_array_equal(b.desired(t), expect)
        assert a(t, 0)["yaw"] == d["yaw"]


def test_helix_defaults_are_the_handout_geometry():
    traj = trajectories.make("helix")
    t = np.linspace(0, traj.duration, 2001)
    pos = np.array([traj(v)["pos"] for v in t])
    vel = np.array([traj(v)["vel"] for v in t])
    np.testing.assert_allclose(np.hypot(pos[:, 0], pos[:, 1]), 5.0, rtol=1e-12)
    np.testing.assert_allclose(traj(0.0)["pos"], [5, 0, 0], atol=1e-12)
    np.testing.assert_allclose(traj(math.inf)["pos"], [5, 0, 2.5], atol=1e-12)
    assert pos[:, 2].min() == pytest.approx(0.0) and pos[:, 2].max() == pytest.approx(2.5)
    # counter-clockwise seen from above: positive angular momentum about z
    lz = pos[:, 0] * vel[:, 1] - pos[:, 1] * vel[:, 0]
    assert np.all(lz[1:-1] > 0)
    turned = np.unwrap(np.arctan2(pos[:, 1], pos[:, 0]))
    assert turned[-1] - turned[0] == pytest.approx(2 * math.pi)


def test_diamond_helix_visits_the_handout_corners_in_order():
    traj = trajectories.make("diamond_helix")
    r2 = math.sqrt(2)
    corners = [[0, 0, 0], [0.25, r2, r2], [0.5, 0, 2 * r2], [0.75, -r2, r2], [1, 0, 0]]
    for i, corner in enumerate(corners):
        state = traj(i * traj.duration / 4)
        np.testing.assert_allclose(state["pos"], corner, atol=1e-12)
        assert np.linalg.norm(state["vel"]) < 1e-12  # at rest at each corner
    # between corners it runs straight along the edge
    mid = traj(0.3 * traj.duration / 4)["pos"]
    direction = np.array(corners[1]) / np.linalg.norm(corners[1])
    assert np.linalg.norm(mid - np.dot(mid, direction) * direction) < 1e-12


def test_waypoints_are_passed_through_at_their_times():
    name, params = CASES["waypoints-tangent"]
    traj = trajectories.make(name, **params)
    for point, t in zip(params["points"], traj.waypoint_times):
        np.testing.assert_allclose(traj(t)["pos"], point, atol=1e-10)
    lengths = np.linalg.norm(np.diff(np.array(params["points"], float), axis=0), axis=1)
    assert traj.duration == pytest.approx(lengths.sum() / params["speed"])


@pytest.mark.parametrize("order, profile", [
    ("snap", lambda x: 35 * x**4 - 84 * x**5 + 70 * x**6 - 20 * x**7),
    ("jerk", lambda x: 10 * x**3 - 15 * x**4 + 6 * x**5),
])
def test_one_segment_is_the_known_rest_to_rest_polynomial(order, profile):
    # the minimum-snap (jerk) motion between two rests is the septic (quintic) smoothstep
    a, b = np.array([1.0, -1.0, 0.5]), np.array([3.0, 2.0, -0.5])
    traj = trajectories.make("waypoints", points=[a, b], duration=2.0, order=order)
    for t in np.linspace(0, 2, 11):
        np.testing.assert_allclose(traj(t)["pos"], a + (b - a) * profile(t / 2), atol=1e-12)


def test_minimum_snap_beats_other_smooth_paths_through_the_same_points():
    # perturbing the solution by any motion that keeps the waypoints and rests adds snap
    pts = [[0, 0, 0], [1, 0, 1], [2, 1, 1]]
    traj = trajectories.make("waypoints", points=pts, duration=3.0)
    t = np.linspace(0, 3, 30001)
    dt = t[1] - t[0]

    def snap_cost(x):
        d4 = np.diff(x, n=4, axis=0) / dt**4
        return float(np.sum(d4**2) * dt)

    x = np.array([traj(v)["pos"] for v in t])
    base = snap_cost(x)
    tw = traj.waypoint_times
    # bump: zero with its first 3 derivatives at 0, the interior waypoint, and the end
    bump = (t * (t - tw[1]) * (t - 3.0)) ** 4
    bump /= np.max(np.abs(bump))
    for eps in (0.05, -0.05):
        assert snap_cost(x + eps * bump[:, None]) > base


@pytest.mark.parametrize("name, params, words", [
    ("helx", {}, ["unknown trajectory", "helix"]),
    ("helix", {"radus": 5}, ["radus", "radius"]),
    ("helix", {"radius": -1}, ["radius", "greater than 0"]),
    ("helix", {"duration": 5, "speed": 2}, ["duration", "speed", "not both"]),
    ("helix", {"ramp": 20}, ["ramp", "half the duration"]),
    ("line", {"start": [0, 0, 0], "end": [0, 0, 0]}, ["same point"]),
    ("line", {"end": [0, 0, 1], "yaw": "tangent"}, ["tangent", "yaw as a number"]),
    ("line", {"end": [1, 2]}, ["end", "three"]),
    ("diamond_helix", {"yaw": "tangent"}, ["tangent", "number"]),
    ("figure_eight", {"yaw": "north"}, ["yaw", "tangent"]),
    ("waypoints", {"points": [[0, 0, 0]]}, ["points", "at least two"]),
    ("waypoints", {"points": [[0, 0, 0], [0, 0, 0], [1, 0, 0]]}, ["same", "remove"]),
    ("waypoints", {"yaw": [0.0, 1.0]}, ["yaw", "one yaw per waypoint"]),
    ("waypoints", {"order": "crackle"}, ["order", "snap"]),
    ("hover", {"yaw": float("nan")}, ["yaw", "finite"]),
])
def test_bad_parameters_are_named(name, params, words):
    with pytest.raises(ValueError) as info:
        trajectories.make(name, **params)
    for word in words:
        assert word in str(info.value)


def test_every_name_has_documented_parameters():
    assert set(trajectories.NAMES) == set(trajectories.PARAMETERS)
    for name in trajectories.NAMES:
        text = trajectories.describe(name)
        for key in trajectories.PARAMETERS[name]:
            assert key in text
        trajectories.make(name)  # the defaults make a valid trajectory
