import numpy as np

from circle import DDS, DS, S

SQ2 = np.sqrt(2)
VERTS = [np.array(v, dtype=float) for v in
         ([0, 0, 0], [0.25, SQ2, SQ2], [0.5, 0, 2 * SQ2], [0.75, -SQ2, SQ2], [1, 0, 0])]
STARTS = [0.0, 2.1, 4.2, 6.3]
EDGE = 2.1


def diamond(t, qn):
    i = 0
    while i < 3 and t >= STARTS[i + 1]:
        i += 1
    tau = min(max((t - STARTS[i]) / EDGE, 0.0), 1.0)
    d = VERTS[i + 1] - VERTS[i]
    if tau == 1.0:
        return {'pos': VERTS[i + 1], 'vel': np.zeros(3), 'acc': np.zeros(3), 'yaw': 0.0, 'yawdot': 0.0}
    return {'pos': VERTS[i] + S(tau) * d, 'vel': DS(tau) / EDGE * d, 'acc': DDS(tau) / EDGE**2 * d,
            'yaw': 0.0, 'yawdot': 0.0}
