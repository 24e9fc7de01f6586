import numpy as np
from helpers import smooth

P = np.array([[0, 0, 0], [0.25, 2 ** .5, 2 ** .5], [0.5, 0, 2 * 2 ** .5],
              [0.75, -2 ** .5, 2 ** .5], [1, 0, 0]]).T   # columns, like matlab


def diamond(t, qn):
    t = min(t, 8.0)  # t = inf at the end
    k = min(int(t / 2.0), 3)
    s, sd, sdd = smooth(t - 2.0 * k, 2.0)
    d = P[:, [k + 1]] - P[:, [k]]
    # column vectors (3x1), as the matlab version had them
    return {'pos': P[:, [k]] + s * d, 'vel': sd * d, 'acc': sdd * d, 'yaw': 0, 'yawdot': 0}
