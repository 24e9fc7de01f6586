import numpy as np

from circle import quintic

r2 = np.sqrt(2)
# corners in order; x goes 0 -> 1 evenly
P = np.array([[0, 0, 0],
              [0.25, r2, r2],
              [0.5, 0, 2 * r2],
              [0.75, -r2, r2],
              [1.0, 0, 0]])
T_EDGE = 2.2


def diamond(t, qn):
    if t >= 4 * T_EDGE:
        return {'pos': P[4].copy(), 'vel': np.zeros(3), 'acc': np.zeros(3), 'yaw': 0.0, 'yawdot': 0.0}
    k = int(t // T_EDGE)
    s, sd, sdd = quintic(t - k * T_EDGE, T_EDGE)
    d = P[k + 1] - P[k]
    return {'pos': P[k] + s * d, 'vel': sd * d, 'acc': sdd * d, 'yaw': 0.0, 'yawdot': 0.0}
