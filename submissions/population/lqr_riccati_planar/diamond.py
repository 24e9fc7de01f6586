import numpy as np

from circle import poly_eval, quintic_coeffs

h = np.sqrt(2)
WAYPOINTS = [(0.0, 0.0, 0.0), (0.25, h, h), (0.5, 0.0, 2 * h), (0.75, -h, h), (1.0, 0.0, 0.0)]
LEG_T = 2.1

# one quintic per leg and per axis, rest to rest
LEGS = []
for k in range(4):
    LEGS.append([quintic_coeffs(LEG_T, WAYPOINTS[k][ax], 0, 0, WAYPOINTS[k + 1][ax], 0, 0) for ax in range(3)])


def diamond(t, qn):
    if t >= 4 * LEG_T:
        return {"pos": np.array(WAYPOINTS[4]), "vel": np.zeros(3), "acc": np.zeros(3), "yaw": 0.0, "yawdot": 0.0}
    k = int(t / LEG_T)
    tl = t - k * LEG_T
    pva = np.array([poly_eval(LEGS[k][ax], tl) for ax in range(3)])   # rows x y z, cols p v a
    return {"pos": pva[:, 0], "vel": pva[:, 1], "acc": pva[:, 2], "yaw": 0.0, "yawdot": 0.0}
