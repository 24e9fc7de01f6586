from math import cos, pi, sin, sqrt

import numpy as np

EDGE = 2.0
DIAMOND = np.array([[0, 0, 0], [0.25, sqrt(2), sqrt(2)], [0.5, 0, 2 * sqrt(2)], [0.75, -sqrt(2), sqrt(2)], [1, 0, 0]])


def diamond(t, qn):
    if t >= 4 * EDGE:
        return {"pos": DIAMOND[4], "vel": np.zeros(3), "acc": np.zeros(3), "yaw": 0.0, "yawdot": 0.0}
    i = int(t // EDGE)
    u = t - i * EDGE
    s = u / EDGE - sin(2 * pi * u / EDGE) / (2 * pi)
    ds = (1 - cos(2 * pi * u / EDGE)) / EDGE
    dds = 2 * pi * sin(2 * pi * u / EDGE) / EDGE ** 2
    d = DIAMOND[i + 1] - DIAMOND[i]
    return {"pos": DIAMOND[i] + s * d, "vel": ds * d, "acc": dds * d, "yaw": 0.0, "yawdot": 0.0}
