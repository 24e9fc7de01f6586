"""Your helix (handout, section 7.1, task 1a). Starter: it stays at the origin.

What to implement: circle(t, qn) -> desired state, a dict with
    pos, m (3,); vel, m/s (3,); acc, m/s^2 (3,); yaw, rad; yawdot, rad/s
for time t in seconds, t = inf included (asked for the stop, where your
quadrotor must come to rest). qn is the quadrotor's index (0).

The task: a helix in the xy plane of radius 5 m centred about (0, 0, 0),
starting at (5, 0, 0), going counter-clockwise, with z starting at 0 and
ending at 2.5 m. Start and end at rest; vel and acc must be the time
derivatives of pos, and the faster you go (within what your controller can
track) the better you score. yaw and yawdot may stay 0.
"""
import numpy as np


def circle(t, qn):
    return {"pos": np.zeros(3), "vel": np.zeros(3), "acc": np.zeros(3), "yaw": 0.0, "yawdot": 0.0}
