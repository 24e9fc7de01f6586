"""The diamond helix of the handout's diamond task (section 7.1), the instructor's answer.

In the yz projection the path runs along the four edges of the diamond with
corners (0, 0), (sqrt2, sqrt2), (0, 2 sqrt2), (-sqrt2, sqrt2), in that order,
and back to (0, 0), while x advances evenly from 0 to 1: it starts at
(0, 0, 0) and ends at rest at (1, 0, 0) (from t = DURATION on, and for t = inf).

The path turns sharply at each corner, so the vehicle stops there: each edge
is a straight segment of EDGE_TIME seconds with a smooth start and stop
(quintic smoothstep in speed), and the acceleration is continuous throughout.

Student API: diamond(t, qn) -> dict with pos, m (3,); vel, m/s (3,);
acc, m/s^2 (3,); yaw, rad; yawdot, rad/s. Imports only numpy and math.
"""
import math

import numpy as np

R2 = math.sqrt(2.0)
CORNERS = np.array([[0.0, 0.0, 0.0],
                    [0.25, R2, R2],
                    [0.5, 0.0, 2.0 * R2],
                    [0.75, -R2, R2],
                    [1.0, 0.0, 0.0]])  # m
EDGE_TIME = 2.0                         # s per edge
DURATION = 4 * EDGE_TIME                # s


def progress(tau, T=EDGE_TIME):
    """Progress s in [0, 1] along one edge at tau (s) into it, with ds/dt and d2s/dt2.

    The speed rises along a quintic smoothstep for half the edge and falls back
    the same way (no cruise), which needs the least peak acceleration.
    """
    if tau <= 0.0:
        return 0.0, 0.0, 0.0
    if tau >= T:
        return 1.0, 0.0, 0.0
    half = 0.5 * T
    rate = 1.0 / half  # peak ds/dt

    def speeding_up(u):
        x = u / half
        s = rate * half * x ** 4 * (2.5 - 3.0 * x + x * x)
        sd = rate * x ** 3 * (10.0 - 15.0 * x + 6.0 * x * x)
        sdd = rate / half * 30.0 * x * x * (1.0 - x) ** 2
        return s, sd, sdd

    if tau <= half:
        return speeding_up(tau)
    s, sd, sdd = speeding_up(T - tau)
    return 1.0 - s, sd, -sdd


def diamond(t, qn):
    """Desired state at time t (s; inf for the stop) for quadrotor qn (unused)."""
    t = float(t)
    if t >= DURATION:
        return {"pos": CORNERS[-1].copy(), "vel": np.zeros(3), "acc": np.zeros(3),
                "yaw": 0.0, "yawdot": 0.0}
    edge = min(3, max(0, int(t // EDGE_TIME)))
    a, b = CORNERS[edge], CORNERS[edge + 1]
    s, sd, sdd = progress(t - edge * EDGE_TIME)
    return {"pos": a + (b - a) * s, "vel": (b - a) * sd, "acc": (b - a) * sdd,
            "yaw": 0.0, "yawdot": 0.0}
