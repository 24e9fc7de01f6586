import math

import numpy as np

DUR = 10.0


def circle(t, qn):
    # s = (1 - cos(pi t / T)) / 2 : starts and ends with zero speed
    if t > DUR:
        t = DUR
    s = 0.5 * (1 - math.cos(math.pi * t / DUR))
    sdot = 0.5 * math.pi / DUR * math.sin(math.pi * t / DUR)
    sddot = 0.5 * (math.pi / DUR) ** 2 * math.cos(math.pi * t / DUR)
    if t == DUR:
        sdot = 0.0
        sddot = 0.0
    a = 2 * math.pi * s
    ad = 2 * math.pi * sdot
    add = 2 * math.pi * sddot
    pos = [5 * math.cos(a), 5 * math.sin(a), 2.5 * s]
    vel = [-5 * math.sin(a) * ad, 5 * math.cos(a) * ad, 2.5 * sdot]
    acc = [-5 * math.cos(a) * ad ** 2 - 5 * math.sin(a) * add,
           -5 * math.sin(a) * ad ** 2 + 5 * math.cos(a) * add,
           2.5 * sddot]
    return {'pos': np.array(pos), 'vel': np.array(vel), 'acc': np.array(acc), 'yaw': 0, 'yawdot': 0}
