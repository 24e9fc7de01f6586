import math

import numpy as np

from traj_utils import smooth

r = math.sqrt(2)
legs = [((0, 0, 0), (0.25, r, r)), ((0.25, r, r), (0.5, 0, 2 * r)),
        ((0.5, 0, 2 * r), (0.75, -r, r)), ((0.75, -r, r), (1, 0, 0))]
T_LEG = 2.0


def diamond(t, qn):
    n = min(3, int(t / T_LEG)) if t < 4 * T_LEG else 3
    a, b = np.array(legs[n][0], float), np.array(legs[n][1], float)
    s, ds, dds = smooth(t - n * T_LEG, T_LEG)
    return {'pos': a + s * (b - a), 'vel': ds * (b - a), 'acc': dds * (b - a), 'yaw': 0.0, 'yawdot': 0.0}
