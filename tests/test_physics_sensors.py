"""What the controller sees: noise statistics, one consistent attitude, delays as exact shifts.

Scoring uses the true state; the controller gets seen(k) = true(k - N) + bias(k) + sigma n(k)
(reference.sensors). The statistics are checked against bounds computed from the
number of samples: the sample mean of n values of standard deviation s is within
5 s / sqrt(n) of the true mean, and the sample standard deviation within
5 s / sqrt(2 (n - 1)) of s (its standard error for normal data), except with a
probability below 1e-6 each.
"""
import math

import numpy as np
import pytest

from reference import nanoplus, simulate
from reference.dynamics import NanoplusDynamics
from reference.rotations import euler_of_quat, euler_to_quat, quat_to_rot
from reference.sensors import SensorNoise, quat_of_euler
from reference.world import World

FREE = dict(min_time=1e9, fly_away_m=1e9, max_speed=1e9, max_spin=1e9)
SIGMA = {"pos": 0.004, "vel": 0.03, "euler": 0.006, "omega": 0.05}


def moving(t, qn):
    """0.3 m/s along x for 10 s, then at rest (t = inf: the stop)."""
    t = min(t, 10.0)
    return {"pos": [0.3 * t, 0, 1], "vel": [0.3 if t < 10.0 else 0.0, 0, 0], "acc": [0, 0, 0],
            "yaw": 0.0, "yawdot": 0.0}


class Recorder:
    """A controller that records what it was given and answers with a fixed, gently varying command."""

    def __init__(self):
        self.seen = []

    def __call__(self, qd, t, qn, params):
        q = qd[qn]
        self.seen.append(np.concatenate([q.pos, q.vel, q.quat, q.omega, q.euler, q.rot.reshape(-1)]))
        return params.mass * params.gravity * (1 + 0.05 * math.sin(3 * t)), [2e-5 * math.sin(5 * t), 1e-5, -1e-5]


def fly(world, t_final=4.0, controller=None, motors="first_order"):
    rec = controller or Recorder()
    res = simulate(rec, moving, nanoplus(), t_final=t_final, motors=motors, world=world,
                   initial_state={"quat": list(euler_to_quat(0.1, -0.2, 3.0)), "omega": [0.3, -0.2, 0.5]},
                   **FREE)
    return res, (np.array(rec.seen) if isinstance(rec, Recorder) else None)


def _mean_sd_within(x: np.ndarray, sigma: float):
    n = x.size
    assert abs(x.mean()) <= 5 * sigma / math.sqrt(n), (x.mean(), sigma)
    assert abs(x.std(ddof=1) - sigma) <= 5 * sigma / math.sqrt(2 * (n - 1)), (x.std(ddof=1), sigma)


def test_the_noise_the_controller_saw_has_the_mean_and_deviation_asked_for():
    res, seen = fly(World(noise=SensorNoise(5, SIGMA)), t_final=8.0)
    assert len(seen) == len(res.time) > 3000
    # seen minus the true state at the same tick: the noise, per field (all three axes together)
    _mean_sd_within(seen[:, 0:3] - res.pos, SIGMA["pos"])
    _mean_sd_within(seen[:, 3:6] - res.vel, SIGMA["vel"])
    _mean_sd_within(seen[:, 10:13] - res.omega, SIGMA["omega"])
    d_euler = seen[:, 13:16] - res.euler
    d_euler[:, 2] = (d_euler[:, 2] + math.pi) % (2 * math.pi) - math.pi  # yaw crosses +-pi here
    _mean_sd_within(d_euler, SIGMA["euler"])
    # each axis on its own too, and the axes uncorrelated (|r| within 5 / sqrt(n))
    for field, cols, truth in (("pos", slice(0, 3), res.pos), ("omega", slice(10, 13), res.omega)):
        noise = seen[:, cols] - truth
        for axis in range(3):
            _mean_sd_within(noise[:, axis], SIGMA[field])
        r = np.corrcoef(noise.T)
        assert np.abs(r[np.triu_indices(3, 1)]).max() <= 5 / math.sqrt(len(noise))
    # white: consecutive draws uncorrelated
    noise = (seen[:, 3:6] - res.vel).reshape(-1, 3)
    lag1 = np.mean(noise[1:] * noise[:-1]) / SIGMA["vel"] ** 2
    assert abs(lag1) <= 5 / math.sqrt(noise.size)


def test_the_attitude_is_perturbed_once_and_everything_about_it_agrees():
    res, seen = fly(World(noise=SensorNoise(8, {"euler": 0.05})))
    quat, euler, rot = seen[:, 6:10], seen[:, 13:16], seen[:, 16:25].reshape(-1, 3, 3)
    for k in range(0, len(seen), 37):
        np.testing.assert_allclose(np.linalg.norm(quat[k]), 1.0, atol=1e-12)
        np.testing.assert_allclose(euler_of_quat(*quat[k]), euler[k], atol=1e-12)
        np.testing.assert_allclose(quat_to_rot(quat[k]), rot[k], atol=1e-12)
        assert quat[k] @ res.quat[k] > 0  # on the true quaternion's side: no sign flips for a differencing controller
    # position, velocity and rates were left alone
    np.testing.assert_array_equal(seen[:, 0:6], np.concatenate([res.pos, res.vel], axis=1))
    np.testing.assert_array_equal(seen[:, 10:13], res.omega)


def test_quat_of_euler_is_equation_3():
    rng = np.random.default_rng(1)
    for roll, pitch, yaw in rng.uniform([-1.5, -3.1, -3.1], [1.5, 3.1, 3.1], size=(50, 3)):
        q = np.array(quat_of_euler(roll, pitch, yaw))
        ref = euler_to_quat(roll, pitch, yaw)
        np.testing.assert_allclose(q * np.sign(q @ ref), ref, atol=1e-12)
        np.testing.assert_allclose(euler_of_quat(*q), [roll, pitch, yaw], atol=1e-9)


def test_the_bias_is_a_random_walk_of_the_intensity_asked_for():
    walk = 0.02  # m/s per sqrt(s) on the velocity
    res, seen = fly(World(noise=SensorNoise(3, {}, {"vel": walk})), t_final=8.0)
    bias = seen[:, 3:6] - res.vel
    assert np.all(bias[0] == 0.0)  # it starts at zero
    steps = np.diff(bias, axis=0)
    _mean_sd_within(steps, walk * math.sqrt(1.0 / res.control_rate_hz))
    # no white noise was asked for: the position is exact
    np.testing.assert_array_equal(seen[:, 0:3], res.pos)


def test_noise_changes_what_the_controller_sees_not_the_flight_it_scores():
    """With a controller that ignores its input, the noisy flight is the calm flight, bit for bit."""
    def open_loop(qd, t, qn, params):
        return params.mass * params.gravity * (1 + 0.1 * math.sin(2 * t)), [1e-5 * math.cos(3 * t), 0.0, 2e-6]

    calm, _ = fly(None, controller=open_loop)
    noisy, _ = fly(World(noise=SensorNoise(1, SIGMA, {"pos": 0.01})), controller=open_loop)
    for name in ("time", "pos", "vel", "quat", "omega", "euler", "rotor_speeds", "thrust"):
        np.testing.assert_array_equal(getattr(noisy, name), getattr(calm, name), err_msg=name)
    assert np.abs(noisy.extra["seen_state"][:, :3] - noisy.pos).max() > 0.005


def test_the_same_seed_gives_the_same_flight_bit_for_bit():
    world = World(noise=SensorNoise(42, SIGMA, {"pos": 0.001, "euler": 0.002}))
    a, seen_a = fly(world)
    b, seen_b = fly(world)
    np.testing.assert_array_equal(seen_a, seen_b)
    for name in ("pos", "vel", "quat", "omega", "rotor_speeds", "commanded_thrust", "commanded_moment"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    _, seen_c = fly(World(noise=SensorNoise(43, SIGMA, {"pos": 0.001, "euler": 0.002})))
    assert not np.array_equal(seen_a, seen_c)


def test_changing_one_fields_noise_leaves_the_others_draws_alone():
    ra, a = fly(World(noise=SensorNoise(9, {"pos": 0.004, "vel": 0.03})))
    rb, b = fly(World(noise=SensorNoise(9, {"pos": 0.008, "vel": 0.03})))
    np.testing.assert_allclose(a[:, 3:6] - ra.vel, b[:, 3:6] - rb.vel, rtol=0, atol=1e-12)
    np.testing.assert_allclose(2 * (a[:, 0:3] - ra.pos), b[:, 0:3] - rb.pos, rtol=0, atol=1e-12)


# ----- delays ----------------------------------------------------------------------------
@pytest.mark.parametrize("n", [1, 3, 10])
def test_a_state_delay_of_n_ticks_is_an_exact_shift(n):
    res, seen = fly(World(state_ticks=n))
    true = np.concatenate([res.pos, res.vel, res.quat, res.omega, res.euler], axis=1)
    np.testing.assert_array_equal(seen[n:, :16], true[:-n])      # tick k saw tick k - n
    np.testing.assert_array_equal(seen[:n, :16], np.tile(true[0], (n, 1)))  # before that, the start
    np.testing.assert_array_equal(res.extra["seen_state"][n:], true[:-n, :13])


@pytest.mark.parametrize("motors", ["first_order", "ideal"])
@pytest.mark.parametrize("n", [1, 4])
def test_a_command_delay_of_n_ticks_is_an_exact_shift(n, motors):
    res, _ = fly(World(command_ticks=n), motors=motors)
    dyn = NanoplusDynamics(nanoplus(), motors)
    applied = np.array([dyn.rotor_command(F, M)[0] for F, M in zip(res.commanded_thrust, res.commanded_moment)])
    np.testing.assert_array_equal(res.rotor_speeds_commanded[n:], applied[:-n])  # given at k, applied at k + n
    start = nanoplus().hover_rotor_speed
    np.testing.assert_array_equal(res.rotor_speeds_commanded[:n], np.full((n, 4), start))
    # the flight is the undelayed flight of the commands shifted by n ticks
    shifted = list(zip(res.commanded_thrust[:-n], res.commanded_moment[:-n]))

    def replay(qd, t, qn, params):
        k = int(round(t * 500))
        if k < n:
            return params.mass * params.gravity, [0.0, 0.0, 0.0]  # the hover speeds the delay held
        F, M = shifted[k - n]
        return F, list(M)

    undelayed, _ = fly(None, controller=replay, motors=motors)
    np.testing.assert_allclose(undelayed.pos, res.pos, rtol=0, atol=1e-12)
    np.testing.assert_allclose(undelayed.rotor_speeds, res.rotor_speeds, rtol=1e-12)


def test_both_delays_and_noise_together():
    res, seen = fly(World(noise=SensorNoise(2, {"pos": 0.01}), state_ticks=2, command_ticks=3))
    _mean_sd_within(seen[2:, 0:3] - res.pos[:-2], 0.01)  # the noise rides on the delayed state
    np.testing.assert_array_equal(seen[2:, 3:6], res.vel[:-2])
