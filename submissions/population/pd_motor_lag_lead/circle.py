import numpy as np

from traj_utils import smooth


def circle(t, qn):
    s, ds, dds = smooth(t, 9.2)
    q = 2 * np.pi * s
    qdot = 2 * np.pi * ds
    qddot = 2 * np.pi * dds
    x, y = 5 * np.cos(q), 5 * np.sin(q)
    vx, vy = -y * qdot, x * qdot
    ax, ay = -y * qddot - x * qdot ** 2, x * qddot - y * qdot ** 2
    return {'pos': np.array([x, y, 2.5 * s]), 'vel': np.array([vx, vy, 2.5 * ds]),
            'acc': np.array([ax, ay, 2.5 * dds]), 'yaw': 0.0, 'yawdot': 0.0}
