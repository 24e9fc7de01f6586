from math import cos, pi, sin

import numpy as np

TOTAL = 10.0


def circle(t, qn):
    tc = min(max(t, 0.0), TOTAL)
    # raised cosine speed: s' = (1 - cos(2 pi t / T)) / T
    s = tc / TOTAL - sin(2 * pi * tc / TOTAL) / (2 * pi)
    ds = (1 - cos(2 * pi * tc / TOTAL)) / TOTAL
    dds = 2 * pi * sin(2 * pi * tc / TOTAL) / TOTAL ** 2
    th = 2 * pi * s
    return {"pos": np.array([5 * cos(th), 5 * sin(th), 2.5 * s]),
            "vel": np.array([-10 * pi * sin(th) * ds, 10 * pi * cos(th) * ds, 2.5 * ds]),
            "acc": np.array([-10 * pi * (cos(th) * 2 * pi * ds ** 2 + sin(th) * dds),
                             10 * pi * (-sin(th) * 2 * pi * ds ** 2 + cos(th) * dds), 2.5 * dds]),
            "yaw": 0.0, "yawdot": 0.0}
