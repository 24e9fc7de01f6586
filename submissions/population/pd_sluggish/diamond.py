import numpy as np


def diamond(t, qn):
    T = 3.0   # per edge
    c = [np.array([0, 0, 0]), np.array([0.25, 2 ** 0.5, 2 ** 0.5]), np.array([0.5, 0, 2 * 2 ** 0.5]),
         np.array([0.75, -(2 ** 0.5), 2 ** 0.5]), np.array([1, 0, 0])]
    if t < T:
        k = 0
    elif t < 2 * T:
        k = 1
    elif t < 3 * T:
        k = 2
    elif t < 4 * T:
        k = 3
    else:
        return {'pos': c[4] * 1.0, 'vel': np.zeros(3), 'acc': np.zeros(3), 'yaw': 0, 'yawdot': 0}
    tt = t - k * T
    s = 3 * (tt / T) ** 2 - 2 * (tt / T) ** 3
    sd = 6 * tt / T ** 2 - 6 * tt ** 2 / T ** 3
    sdd = 6 / T ** 2 - 12 * tt / T ** 3
    return {'pos': c[k] + s * (c[k + 1] - c[k]), 'vel': sd * (c[k + 1] - c[k]), 'acc': sdd * (c[k + 1] - c[k]),
            'yaw': 0, 'yawdot': 0}
