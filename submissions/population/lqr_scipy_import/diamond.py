import numpy as np

from circle import hermite

Q = np.sqrt(2)
PTS = np.array([[0, 0, 0], [0.25, Q, Q], [0.5, 0, 2 * Q], [0.75, -Q, Q], [1, 0, 0]])


def diamond(t, qn):
    leg = 3 if t >= 7.5 else int(t / 2.5)
    s, ds, dds = hermite(t - 2.5 * leg, 2.5)
    step = PTS[leg + 1] - PTS[leg]
    return {'pos': PTS[leg] + s * step, 'vel': ds * step, 'acc': dds * step, 'yaw': 0, 'yawdot': 0}
