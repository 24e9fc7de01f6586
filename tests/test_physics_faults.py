"""Motor faults: the thrust ceiling of a rotor cut to a share of its top speed, and a motor's slower lag.

Thrust goes with the square of the rotor speed (F_i = kF w_i^2), so a rotor held to
factor * w_max can give at most factor^2 * maxF / 4; a motor whose gain drops to
factor * km follows its command with the time constant 1 / (factor km).
"""
import math

import numpy as np
import pytest

from reference import nanoplus, simulate
from reference.faults import MotorGainDrop, RotorSpeedCut
from reference.world import World

FREE = dict(min_time=1e9, fly_away_m=1e9, max_speed=1e9, max_spin=1e9)
RATE = 500.0


def stay(t, qn):
    return {"pos": [0, 0, 1], "vel": [0, 0, 0], "acc": [0, 0, 0], "yaw": 0.0, "yawdot": 0.0}


def full_thrust(qd, t, qn, params):
    return 10.0, [0.0, 0.0, 0.0]  # far above maxF: every rotor at its ceiling


def no_thrust(qd, t, qn, params):
    return 0.0, [0.0, 0.0, 0.0]   # every rotor at its floor


@pytest.mark.parametrize("rotor, factor", [(1, 0.8), (2, 0.5), (4, 0.35)])
def test_a_cut_rotor_gives_at_most_factor_squared_of_its_thrust(rotor, factor):
    p = nanoplus()
    cut_at = 0.1
    res = simulate(full_thrust, stay, p, t_final=0.3, motors="ideal",
                   world=World(speed_cut=RotorSpeedCut(rotor, factor, cut_at)), **FREE)
    before, after = res.time < cut_at - 1e-9, res.time >= cut_at - 1e-9
    np.testing.assert_allclose(res.thrust[before], p.maxF, rtol=1e-12)
    ceiling = (3.0 + factor ** 2) * p.maxF / 4.0
    np.testing.assert_allclose(res.thrust[after], ceiling, rtol=1e-12)
    speeds = res.rotor_speeds_commanded[after]
    np.testing.assert_allclose(speeds[:, rotor - 1], factor * p.rotor_speed_max, rtol=1e-12)
    others = [i for i in range(4) if i != rotor - 1]
    np.testing.assert_allclose(speeds[:, others], p.rotor_speed_max, rtol=1e-12)
    assert (res.saturated == 4).all()
    # the lost rotor's thrust is lost as a moment too: rotor 1 on +b1 makes pitch -L f1, so less of it pitches up
    L = p.arm_length
    expected_moment = {1: (0.0, L * (1 - factor ** 2) * p.maxF / 4, 0.0),
                       2: (-L * (1 - factor ** 2) * p.maxF / 4, 0.0, 0.0),
                       4: (L * (1 - factor ** 2) * p.maxF / 4, 0.0, 0.0)}[rotor]
    np.testing.assert_allclose(res.moment[after][:, :2], np.tile(expected_moment[:2], (after.sum(), 1)),
                               rtol=1e-9, atol=1e-15)


def test_a_cut_rotor_with_motor_lag_settles_at_its_new_ceiling():
    """At full speed when the fault comes, the rotor falls to the ceiling along exp(-km t)."""
    p = nanoplus()
    cut_at, factor = 0.2, 0.6
    res = simulate(full_thrust, stay, p, t_final=0.5, initial_state={"rotor_speeds": [p.rotor_speed_max] * 4},
                   world=World(speed_cut=RotorSpeedCut(3, factor, cut_at)), **FREE)
    after = res.time >= cut_at - 1e-9
    c = factor * p.rotor_speed_max
    expected = c + (p.rotor_speed_max - c) * np.exp(-p.km * (res.time[after] - cut_at))
    np.testing.assert_allclose(res.rotor_speeds[after, 2], expected, rtol=1e-7)
    np.testing.assert_allclose(res.rotor_speeds[:, [0, 1, 3]], p.rotor_speed_max, rtol=1e-12)


def test_a_ceiling_below_the_floor_takes_the_floor_with_it():
    p = nanoplus()
    factor = 0.1  # 420 rpm, below the 594 rpm minimum
    res = simulate(no_thrust, stay, p, t_final=0.05, motors="ideal",
                   world=World(speed_cut=RotorSpeedCut(2, factor)), **FREE)
    np.testing.assert_allclose(res.rotor_speeds[:, 1], factor * p.rotor_speed_max, rtol=1e-12)
    np.testing.assert_allclose(res.rotor_speeds[:, [0, 2, 3]], p.rotor_speed_min, rtol=1e-12)


def test_a_fault_starts_at_the_first_tick_at_or_after_its_time():
    p = nanoplus()
    res = simulate(full_thrust, stay, p, t_final=0.02, motors="ideal",
                   world=World(speed_cut=RotorSpeedCut(1, 0.5, 0.0101)), **FREE)
    k = int(np.argmax(res.rotor_speeds_commanded[:, 0] < p.rotor_speed_max * 0.9))
    assert res.time[k] == pytest.approx(0.012) and res.time[k - 1] == pytest.approx(0.010)


@pytest.mark.parametrize("factor", [0.5, 0.25])
def test_a_km_drop_shows_as_the_slower_time_constant(factor):
    """A step from the minimum speed: from the drop on, the faulty rotor's error to its command falls
    as exp(-factor km t), the healthy ones' as exp(-km t)."""
    p = nanoplus()
    drop_at = 0.05
    F = 1.3 * p.weight
    w1 = math.sqrt(F / 4.0 / p.kF)

    def step(qd, t, qn, params):
        return F, [0.0, 0.0, 0.0]

    res = simulate(step, stay, p, t_final=0.4, initial_state={"rotor_speeds": [p.rotor_speed_min] * 4},
                   world=World(km_drop=MotorGainDrop(2, factor, drop_at)), **FREE)
    t = res.time
    err = w1 - res.rotor_speeds
    after = (t >= drop_at - 1e-9) & (t <= 0.3)
    # the measured rate of decay, from a straight-line fit of log(error) against time
    slow = -np.polyfit(t[after], np.log(err[after, 1]), 1)[0]
    fast = -np.polyfit(t[after], np.log(err[after, 0]), 1)[0]
    assert slow == pytest.approx(factor * p.km, rel=1e-6)
    assert fast == pytest.approx(p.km, rel=1e-6)
    # before the drop every rotor followed km; the time constant went from 1/km to 1/(factor km)
    np.testing.assert_allclose(err[t < drop_at - 1e-9, 1], err[t < drop_at - 1e-9, 0], rtol=1e-12)
    k0 = int(round(drop_at * RATE))
    expected = err[k0, 1] * np.exp(-factor * p.km * (t[after] - t[k0]))
    np.testing.assert_allclose(err[after, 1], expected, rtol=1e-7)
