"""Flight metrics against figures known by construction, and the path distance against brute force."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

from grader.scoring.metrics import METRIC_NAMES, compute_metrics, path_distances, tilt_deg
from reference import SimResult, nanoplus, simulate, trajectories


def make_result(time, pos, desired_pos, *, quat=None, saturated=None, status="complete",
                completion=None, stop=None) -> SimResult:
    n = len(time)
    z3, z4 = np.zeros((n, 3)), np.zeros((n, 4))
    quat = np.tile([1.0, 0, 0, 0], (n, 1)) if quat is None else np.asarray(quat, dtype=float)
    return SimResult(
        time=np.asarray(time, dtype=float), pos=np.asarray(pos, dtype=float), vel=z3, quat=quat, omega=z3,
        rotor_speeds=z4, euler=z3, desired_pos=np.asarray(desired_pos, dtype=float), desired_vel=z3,
        desired_acc=z3, desired_yaw=np.zeros(n), thrust=np.zeros(n), moment=z3, commanded_thrust=np.zeros(n),
        commanded_moment=z3, rotor_speeds_commanded=z4,
        saturated=np.zeros(n, dtype=int) if saturated is None else np.asarray(saturated),
        exit_status=status, message="", completion_time=completion,
        stop=None if stop is None else np.asarray(stop, dtype=float))


def line(n=501, speed=1.0, dt=0.01):
    t = np.arange(n) * dt
    return t, np.column_stack([speed * t, np.zeros(n), np.zeros(n)])


def test_a_constant_offset_gives_that_error_everywhere():
    t, des = line()
    pos = des + [0.0, 0.0, 0.1]
    stop = np.r_[des[-1], np.zeros(8)]
    m = compute_metrics(make_result(t, pos, des, completion=t[-1], stop=stop))
    assert set(m) == set(METRIC_NAMES)
    assert m["rms_error_m"] == pytest.approx(0.1, abs=1e-9)
    assert m["max_error_m"] == pytest.approx(0.1, abs=1e-9)
    assert m["path_error_m"] == pytest.approx(0.1, abs=1e-9)
    assert m["final_error_m"] == pytest.approx(0.1, abs=1e-9)
    assert m["completion_time_s"] == pytest.approx(5.0)


def test_lagging_on_the_path_costs_tracking_error_but_not_path_error():
    t, des = line()
    lag = 0.3  # s behind the desired point, exactly on the path
    pos = np.column_stack([np.maximum(t - lag, 0.0), np.zeros_like(t), np.zeros_like(t)])
    m = compute_metrics(make_result(t, pos, des, status="timeout"))
    assert m["path_error_m"] == pytest.approx(0.0, abs=1e-12)
    assert m["max_error_m"] == pytest.approx(0.3, abs=1e-9)
    assert m["rms_error_m"] > 0.25
    assert m["completion_time_s"] is None  # a timeout has no completion time


def test_path_distance_matches_brute_force_point_to_segment():
    rng = np.random.default_rng(3)
    s = np.linspace(0, 2 * math.pi, 400)
    path = np.column_stack([np.cos(s), np.sin(2 * s), 0.3 * s])
    points = path[rng.integers(0, 400, 200)] + rng.normal(scale=0.05, size=(200, 3))

    def brute(p):
        a, b = path[:-1], path[1:]
        ab = b - a
        u = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.einsum("ij,ij->i", ab, ab), 0, 1)
        return np.min(np.linalg.norm(p - (a + u[:, None] * ab), axis=1))
    expected = np.array([brute(p) for p in points])
    np.testing.assert_allclose(path_distances(points, path), expected, rtol=0, atol=1e-12)


def test_a_single_point_path_is_the_distance_to_it():
    d = path_distances(np.array([[3.0, 4.0, 0.0]]), np.array([[0.0, 0.0, 0.0]]))
    assert d[0] == pytest.approx(5.0)


def test_tilt_is_the_angle_of_b3_from_vertical():
    angles = np.radians([0.0, 10.0, 30.0, 90.0])
    roll = np.column_stack([np.cos(angles / 2), np.sin(angles / 2), np.zeros(4), np.zeros(4)])
    pitch = np.column_stack([np.cos(angles / 2), np.zeros(4), np.sin(angles / 2), np.zeros(4)])
    yaw_only = np.column_stack([np.cos(angles / 2), np.zeros(4), np.zeros(4), np.sin(angles / 2)])
    np.testing.assert_allclose(tilt_deg(roll), [0, 10, 30, 90], atol=1e-9)
    np.testing.assert_allclose(tilt_deg(pitch), [0, 10, 30, 90], atol=1e-9)
    np.testing.assert_allclose(tilt_deg(yaw_only), 0.0, atol=1e-9)


def test_peak_tilt_and_saturation_share():
    t, des = line(n=4)
    a = math.radians(25.0)
    quat = [[1, 0, 0, 0], [math.cos(a / 2), math.sin(a / 2), 0, 0], [1, 0, 0, 0], [1, 0, 0, 0]]
    m = compute_metrics(make_result(t, des, des, quat=quat, saturated=[0, 2, 4, 0]))
    assert m["peak_tilt_deg"] == pytest.approx(25.0, abs=1e-7)
    assert m["saturation_share"] == pytest.approx(0.5)


def test_controller_times_come_from_the_run_record():
    t, des = line(n=10)
    m = compute_metrics(make_result(t, des, des), {"call_ms_median": 0.05, "call_ms_max": 0.4})
    assert (m["controller_ms_median"], m["controller_ms_max"]) == (0.05, 0.4)
    assert compute_metrics(make_result(t, des, des))["controller_ms_median"] is None


def test_a_run_without_ticks_gives_nulls():
    empty = make_result(np.zeros(0), np.zeros((0, 3)), np.zeros((0, 3)), status="runtime_error")
    m = compute_metrics(empty)
    assert m == {name: None for name in METRIC_NAMES}
    assert compute_metrics(None) == m


def test_non_finite_rows_of_a_diverged_run_give_no_nan():
    t, des = line(n=20)
    pos = des.copy()
    pos[15:] = np.nan
    quat = np.tile([1.0, 0, 0, 0], (20, 1))
    quat[15:] = np.nan
    m = compute_metrics(make_result(t, pos, des, quat=quat, status="diverged", stop=np.r_[des[-1], np.zeros(8)]))
    text = json.dumps(m, allow_nan=False)  # raises on NaN or inf
    assert "NaN" not in text and m["rms_error_m"] == pytest.approx(0.0, abs=1e-12)


def test_metrics_of_a_real_flight_are_deterministic_and_plausible():
    """A hover flown with ideal motors by an exact-hover-thrust controller: no error, no tilt."""
    params = nanoplus()
    hover = trajectories.make("hover", position=[0, 0, 1])

    def exact_hover(qd, t, qn, p):
        return params.mass * params.gravity, [0.0, 0.0, 0.0]
    r1 = simulate(exact_hover, hover, params, t_final=1.0, motors="ideal")
    r2 = simulate(exact_hover, hover, params, t_final=1.0, motors="ideal")
    m1, m2 = compute_metrics(r1), compute_metrics(r2)
    assert m1 == m2
    assert m1["rms_error_m"] < 1e-9 and m1["peak_tilt_deg"] < 1e-6 and m1["saturation_share"] == 0.0
