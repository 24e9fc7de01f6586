"""The fixed-step integrator is classical RK4: its measured order of convergence must be 4.

One interval with a held command (zero-order hold), integrated with N equal
substeps for several N; the error against a far finer solution must shrink as
h^4. The state is lively on purpose (spinning, rotors far from their command,
tilted), so every equation contributes to the error.
"""
import math

import numpy as np

from reference import nanoplus
from reference.dynamics import NanoplusDynamics
from reference.rotations import euler_to_quat

INTERVAL_S = 0.4


def start_state(p):
    w0 = p.hover_rotor_speed
    return ([0.1, -0.2, 1.0, 0.5, 0.0, -0.3] + list(euler_to_quat(0.2, -0.1, 0.4))
            + [4.0, -3.0, 2.0] + [0.7 * w0, 1.2 * w0, 0.9 * w0, 1.1 * w0])


def command(p):
    w0 = p.hover_rotor_speed
    return [1.15 * w0, 0.85 * w0, 1.05 * w0, 0.95 * w0]


def measured_order(motors):
    p = nanoplus()
    dyn = NanoplusDynamics(p, motors)
    s0, w_des = start_state(p), command(p)
    fine = np.array(dyn.advance(s0, w_des, INTERVAL_S, 8192))
    steps = [40, 80, 160, 320]
    errors = []
    for n in steps:
        s = np.array(dyn.advance(s0, w_des, INTERVAL_S, n))
        # Position, velocity, attitude and rates; scaled so each matters.
        errors.append(np.abs(s[:13] - fine[:13]).max())
    h = INTERVAL_S / np.array(steps)
    slope = np.polyfit(np.log(h), np.log(errors), 1)[0]
    return slope, errors


def test_convergence_order_is_four_with_motor_lag():
    slope, errors = measured_order("first_order")
    assert 3.8 < slope < 4.2, f"measured order {slope:.2f}, errors {errors}"
    # Halving the step divides the error by about 16 at every halving.
    ratios = [a / b for a, b in zip(errors, errors[1:])]
    assert all(14 < r < 18 for r in ratios), ratios


def test_convergence_order_is_four_with_ideal_motors():
    slope, errors = measured_order("ideal")
    assert 3.8 < slope < 4.2, f"measured order {slope:.2f}, errors {errors}"


def test_a_first_order_method_would_be_caught():
    """Replacing RK4 by explicit Euler must give order 1, so the test above can fail."""

    class Euler(NanoplusDynamics):
        def rk4_step(self, s, w_des, h):
            d = self.derivative(s, w_des)
            out = [a + h * b for a, b in zip(s, d)]
            n = math.sqrt(sum(v * v for v in out[6:10]))
            out[6:10] = [v / n for v in out[6:10]]
            return out

    p = nanoplus()
    dyn = Euler(p)
    s0, w_des = start_state(p), command(p)
    fine = np.array(NanoplusDynamics(p).advance(s0, w_des, INTERVAL_S, 8192))
    errors = [np.abs(np.array(dyn.advance(s0, w_des, INTERVAL_S, n))[:13] - fine[:13]).max()
              for n in (10, 20, 40, 80)]
    slope = np.polyfit(np.log(INTERVAL_S / np.array([10, 20, 40, 80])), np.log(errors), 1)[0]
    assert 0.8 < slope < 1.2
