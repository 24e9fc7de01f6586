"""The helix of the handout's circle task (section 7.1), the instructor's answer.

A helix about the vertical axis through (0, 0, 0), radius 5 m, from (5, 0, 0),
one full counter-clockwise turn (seen from above) while z rises from 0 to
2.5 m, at rest at both ends: at rest at (5, 0, 2.5) from t = DURATION on,
and for t = inf.

The progress along the helix speeds up smoothly over RAMP seconds, cruises,
and slows down the same way (a quintic smoothstep in speed), so the desired
acceleration and jerk are continuous and the vehicle never needs more than
about 31 degrees of tilt.

Student API: circle(t, qn) -> dict with pos, m (3,); vel, m/s (3,);
acc, m/s^2 (3,); yaw, rad; yawdot, rad/s. Imports only numpy and math.
"""
import math

import numpy as np

RADIUS = 5.0        # m
HEIGHT = 2.5        # m, the rise in z
TURNS = 1.0         # counter-clockwise
DURATION = 9.0      # s, from the start to rest at the end
RAMP = 2.5          # s, to speed up and again to slow down


def progress(t, T=DURATION, ramp=RAMP):
    """Progress s in [0, 1] along the path at t (s), with ds/dt (1/s) and d2s/dt2 (1/s^2)."""
    if t <= 0.0:
        return 0.0, 0.0, 0.0
    if t >= T:
        return 1.0, 0.0, 0.0
    rate = 1.0 / (T - ramp)  # cruise ds/dt

    def speeding_up(tau):
        x = tau / ramp
        s = rate * ramp * x ** 4 * (2.5 - 3.0 * x + x * x)
        sd = rate * x ** 3 * (10.0 - 15.0 * x + 6.0 * x * x)
        sdd = rate / ramp * 30.0 * x * x * (1.0 - x) ** 2
        return s, sd, sdd

    if t < ramp:
        return speeding_up(t)
    if t <= T - ramp:
        return rate * (t - 0.5 * ramp), rate, 0.0
    s, sd, sdd = speeding_up(T - t)
    return 1.0 - s, sd, -sdd


def circle(t, qn):
    """Desired state at time t (s; inf for the stop) for quadrotor qn (unused)."""
    s, sd, sdd = progress(float(t))
    k = 2.0 * math.pi * TURNS  # rad of angle per unit of progress
    th = k * s
    c, sn = math.cos(th), math.sin(th)
    p = np.array([RADIUS * c, RADIUS * sn, HEIGHT * s])
    dp = np.array([-RADIUS * sn * k, RADIUS * c * k, HEIGHT])        # d pos / ds
    ddp = np.array([-RADIUS * c * k * k, -RADIUS * sn * k * k, 0.0])  # d2 pos / ds2
    return {"pos": p, "vel": dp * sd, "acc": ddp * sd * sd + dp * sdd, "yaw": 0.0, "yawdot": 0.0}
