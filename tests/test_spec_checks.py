"""The handout's geometry checks on sampled trajectories: right ones pass, each wrong one is named."""
from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from grader.scoring.spec import check_trajectory, sample_times
from reference import trajectories
from reference.student_api import desired_from_student

SQ2 = math.sqrt(2.0)
TIMES = np.arange(2001) * 0.01  # 0 to 20 s


def sample(f, times=TIMES):
    """(times, samples, start, stop) of a student-API trajectory f(t, qn)."""
    s = np.array([desired_from_student(f(float(t), 0)) for t in times])
    return times, s, np.array(desired_from_student(f(0.0, 0))), np.array(desired_from_student(f(math.inf, 0)))


def by_name(checks):
    return {c.name: c for c in checks}


def failed(checks):
    return {c.name: c.detail for c in checks if not c.passed}


# ----- helix -------------------------------------------------------------------

def test_the_reference_helix_passes_every_check():
    checks = check_trajectory("helix", *sample(trajectories.make("helix")))
    assert failed(checks) == {}
    assert [c.name for c in checks] == ["finite", "start", "radius", "height", "counter_clockwise",
                                        "ends_at_rest", "stop", "vel_consistent", "acc_consistent"]
    assert all(set(c.to_dict()) == {"name", "passed", "detail"} for c in checks)


def test_a_clockwise_helix_is_named():
    bad = failed(check_trajectory("helix", *sample(trajectories.make("helix", clockwise=True))))
    assert bad == {"counter_clockwise": "the helix turns clockwise"}


def test_a_wrong_radius_is_named_with_its_value_and_time():
    bad = failed(check_trajectory("helix", *sample(trajectories.make("helix", radius=4.5))))
    assert bad["radius"].startswith("radius 4.50 m at t = ") and bad["radius"].endswith("expected 5 m")
    assert "start" in bad  # starts at (4.5, 0, 0)


def test_a_helix_that_rises_too_far_fails_height():
    bad = failed(check_trajectory("helix", *sample(trajectories.make("helix", height=3.0))))
    assert "z goes up to 3.00 m" in bad["height"]


def test_a_helix_still_moving_at_the_time_limit_does_not_end_at_rest():
    bad = failed(check_trajectory("helix", *sample(trajectories.make("helix", duration=25.0))))
    assert "does not come to rest" in bad["ends_at_rest"]


def test_a_stop_that_is_not_the_end_is_named():
    helix = trajectories.make("helix")

    def wrong_stop(t, qn):
        return helix(0.0) if math.isinf(t) else helix(t)
    bad = failed(check_trajectory("helix", *sample(wrong_stop)))
    assert set(bad) == {"stop"} and "from where the trajectory ends" in bad["stop"]


def test_vel_that_is_not_the_derivative_of_pos_fails():
    helix = trajectories.make("helix")

    def double_vel(t, qn):
        d = helix(t)
        return {**d, "vel": 2.0 * np.asarray(d["vel"])}
    bad = failed(check_trajectory("helix", *sample(double_vel)))
    assert "vel is not the derivative of pos" in bad["vel_consistent"]


def test_acc_left_at_zero_fails():
    helix = trajectories.make("helix")

    def no_acc(t, qn):
        return {**helix(t), "acc": [0.0, 0.0, 0.0]}
    bad = failed(check_trajectory("helix", *sample(no_acc)))
    assert set(bad) == {"acc_consistent"} and "acc is not the derivative of vel" in bad["acc_consistent"]


def test_non_finite_values_stop_the_other_checks():
    times, s, start, stop = sample(trajectories.make("helix"))
    s[300, 4] = np.nan
    checks = check_trajectory("helix", times, s, start, stop)
    assert [(c.name, c.passed) for c in checks] == [("finite", False)]
    assert "t = 3.00 s" in checks[0].detail


def test_a_wrong_shape_is_one_failed_check():
    times, s, start, stop = sample(trajectories.make("helix"))
    checks = check_trajectory("helix", times, s[:, :9], start, stop)
    assert [(c.name, c.passed) for c in checks] == [("shape", False)]


# ----- diamond -------------------------------------------------------------------

CORNERS = [(0.0, 0.0, 0.0), (0.25, SQ2, SQ2), (0.5, 0.0, 2 * SQ2), (0.75, -SQ2, SQ2), (1.0, 0.0, 0.0)]


def segments(corners, seg_s=2.0, rest_at_corners=True):
    """Straight segments between corners: a quintic rest-to-rest profile, or constant speed."""
    c = np.array(corners, dtype=float)
    n = len(c) - 1

    def f(t, qn):
        if t >= n * seg_s:
            return {"pos": c[-1], "vel": np.zeros(3), "acc": np.zeros(3), "yaw": 0.0, "yawdot": 0.0}
        i = min(int(t // seg_s), n - 1)
        x = (t - i * seg_s) / seg_s
        if rest_at_corners:
            s, ds, dds = 10 * x**3 - 15 * x**4 + 6 * x**5, (30 * x**2 - 60 * x**3 + 30 * x**4), (60 * x - 180 * x**2 + 120 * x**3)
        else:
            s, ds, dds = x, 1.0, 0.0
        d = c[i + 1] - c[i]
        return {"pos": c[i] + s * d, "vel": d * ds / seg_s, "acc": d * dds / seg_s**2, "yaw": 0.0, "yawdot": 0.0}
    return f


def test_the_reference_diamond_passes_every_check():
    checks = check_trajectory("diamond", *sample(trajectories.make("diamond_helix")))
    assert failed(checks) == {}
    assert "(0,0,2√2) at t = " in by_name(checks)["corners"].detail


def test_straight_segments_with_rest_at_each_corner_pass_with_no_velocity_jump():
    checks = by_name(check_trajectory("diamond", *sample(segments(CORNERS))))
    assert all(c.passed for c in checks.values())
    assert checks["acc_consistent"].detail == "acc matches the change of vel in every sample interval"


def test_constant_speed_segments_pass_and_their_velocity_jumps_are_named():
    checks = by_name(check_trajectory("diamond", *sample(segments(CORNERS, rest_at_corners=False))))
    assert all(c.passed for c in checks.values()), [c.detail for c in checks.values() if not c.passed]
    detail = checks["acc_consistent"].detail
    assert "4 velocity jump(s) at t = 2.00, 4.00, 6.00, 8.00 s" in detail


def test_a_missed_corner_is_named_with_the_distance_and_time():
    short = [CORNERS[0], CORNERS[1], (0.5, 0.0, 2.5), CORNERS[3], CORNERS[4]]
    bad = failed(check_trajectory("diamond", *sample(segments(short))))
    assert set(bad) == {"corners", "edges"}  # cutting a corner short also leaves the edges
    assert bad["corners"] == "corner (0,0,2√2) missed by 0.33 m (closest at t = 4.00 s)"


def test_the_sister_courses_diamond_at_one_is_named_as_such():
    at_one = [(0, 0, 0), (0.25, 1.0, 1.0), (0.5, 0.0, 2.0), (0.75, -1.0, 1.0), (1, 0, 0)]
    bad = failed(check_trajectory("diamond", *sample(segments(at_one))))
    assert bad["corners"].startswith("corner (0,√2,√2) missed by 0.59 m")
    assert "the corners of a diamond at ±1" in bad["corners"] and "±√2" in bad["corners"]
    # a corner missed in another way says nothing of the sister course
    short = [CORNERS[0], CORNERS[1], (0.5, 0.0, 2.5), CORNERS[3], CORNERS[4]]
    assert "±1" not in failed(check_trajectory("diamond", *sample(segments(short))))["corners"]


def test_corners_in_the_wrong_order_are_named():
    mirrored = [(x, -y, z) for x, y, z in CORNERS]
    bad = failed(check_trajectory("diamond", *sample(segments(mirrored))))
    assert "out of order" in bad["corners"]


def test_x_going_back_fails():
    back = [(0, 0, 0), (0.5, SQ2, SQ2), (0.25, 0, 2 * SQ2), (0.75, -SQ2, SQ2), (1, 0, 0)]
    bad = failed(check_trajectory("diamond", *sample(segments(back))))
    assert set(bad) == {"x_rises"} and "x goes back" in bad["x_rises"]


def test_x_that_never_reaches_1_fails():
    flat = [(0.0, y, z) for _, y, z in CORNERS]
    bad = failed(check_trajectory("diamond", *sample(segments(flat))))
    assert bad["x_rises"] == "x spans 0.000 to 0.000 m, expected 0 to 1"


def test_a_diamond_ending_elsewhere_fails_its_stop():
    wrong_end = CORNERS[:-1] + [(0.8, 0.0, 0.0)]
    bad = failed(check_trajectory("diamond", *sample(segments(wrong_end))))
    assert "expected (1, 0, 0)" in bad["stop"]


def test_a_diamond_must_start_at_the_origin():
    shifted = [(x, y + 0.1, z) for x, y, z in CORNERS]
    bad = failed(check_trajectory("diamond", *sample(segments(shifted))))
    assert "start" in bad and "0.100 m away" in bad["start"]


def test_sample_times_cover_the_time_limit_every_hundredth_second():
    times = sample_times(SimpleNamespace(termination=SimpleNamespace(t_final=12.0)))
    assert times[0] == 0.0 and times[-1] == pytest.approx(12.0) and len(times) == 1201
    np.testing.assert_allclose(np.diff(times), 0.01, rtol=1e-9)


def test_a_long_time_limit_is_sampled_to_its_end_more_coarsely():
    times = sample_times(SimpleNamespace(termination=SimpleNamespace(t_final=300.0)))
    assert len(times) == 6001 and times[-1] == pytest.approx(300.0)
    np.testing.assert_allclose(np.diff(times), 0.05, rtol=1e-9)


def test_an_unknown_spec_is_a_programming_error():
    with pytest.raises(ValueError):
        check_trajectory("square", *sample(trajectories.make("helix")))


def test_a_path_that_bulges_between_the_corners_fails_edges():
    """A circle in yz through all four corners is not a diamond."""
    def round_diamond(t, qn):
        T = 8.0
        a = 2 * math.pi * min(t, T) / T  # angle about the diamond's centre (0, √2), from the bottom corner
        w = 2 * math.pi / T if t < T else 0.0
        pos = [min(t, T) / T, SQ2 * math.sin(a), SQ2 - SQ2 * math.cos(a)]
        vel = [1 / T if t < T else 0.0, SQ2 * w * math.cos(a), SQ2 * w * math.sin(a)]
        acc = [0.0, -SQ2 * w * w * math.sin(a), SQ2 * w * w * math.cos(a)]
        return {"pos": pos, "vel": vel, "acc": acc, "yaw": 0.0, "yawdot": 0.0}
    bad = failed(check_trajectory("diamond", *sample(round_diamond)))
    assert "edges" in bad and "leaves the diamond's edges by 0.41 m" in bad["edges"]
    assert "corners" not in bad
