"""Your diamond helix (handout, section 7.1, task 1b). Starter: it stays at the origin.

What to implement: diamond(t, qn) -> desired state, a dict with
    pos, m (3,); vel, m/s (3,); acc, m/s^2 (3,); yaw, rad; yawdot, rad/s
for time t in seconds, t = inf included (asked for the stop, where your
quadrotor must come to rest). qn is the quadrotor's index (0).

The task: a "diamond helix" with corners (0, 0, 0), (0, sqrt2, sqrt2),
(0, 0, 2 sqrt2) and (0, -sqrt2, sqrt2) when projected into the yz plane,
visited in that order and back to the first, while x goes from 0 to 1: start
at (0, 0, 0), end at rest at (1, 0, 0). vel and acc must be the time
derivatives of pos; yaw and yawdot may stay 0.
"""
import numpy as np


def diamond(t, qn):
    return {"pos": np.zeros(3), "vel": np.zeros(3), "acc": np.zeros(3), "yaw": 0.0, "yawdot": 0.0}
