import math

import numpy as np

times = [0.0, 2.0, 4.0, 6.0, 8.0]
corner = [[0, 0, 0],
          [0.25, math.sqrt(2), math.sqrt(2)],
          [0.5, 0, 2 * math.sqrt(2)],
          [0.75, -math.sqrt(2), math.sqrt(2)],
          [1, 0, 0]]


def diamond(t, qn):
    state = {'pos': np.array(corner[-1], dtype=float), 'vel': np.zeros(3), 'acc': np.zeros(3),
             'yaw': 0, 'yawdot': 0}
    for k in range(4):
        if times[k] <= t < times[k + 1]:
            T = times[k + 1] - times[k]
            u = (t - times[k]) / T
            s = 0.5 * (1 - math.cos(math.pi * u))
            sd = 0.5 * math.pi / T * math.sin(math.pi * u)
            sdd = 0.5 * (math.pi / T) ** 2 * math.cos(math.pi * u)
            p0 = np.array(corner[k], dtype=float)
            p1 = np.array(corner[k + 1], dtype=float)
            state['pos'] = p0 + s * (p1 - p0)
            state['vel'] = sd * (p1 - p0)
            state['acc'] = sdd * (p1 - p0)
    return state
