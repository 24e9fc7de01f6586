import numpy as np

from circle import septic

SIDE = 2.3
CORNERS = np.array([[0.0, 0.0, 0.0],
                    [0.25, 1.0, 1.0],
                    [0.5, 0.0, 2.0],
                    [0.75, -1.0, 1.0],
                    [1.0, 0.0, 0.0]])
CORNERS[:, 1:] *= np.sqrt(2.0)


def diamond(t, qn):
    n = 3 if t >= 3 * SIDE else int(max(t, 0.0) // SIDE)   # t = inf is the last side's end
    s, ds, dds = septic(t - n * SIDE, SIDE)
    a, b = CORNERS[n], CORNERS[n + 1]
    return {"pos": a + s * (b - a), "vel": ds * (b - a), "acc": dds * (b - a), "yaw": 0.0, "yawdot": 0.0}
