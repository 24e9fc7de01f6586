import numpy as np


def circle(t, qn):
    T = 10.0
    tt = min(t, T)
    a = 2 * np.pi / (T / 2) ** 2      # angular acceleration for the first half, then the same braking
    if tt < T / 2:
        th, w, al = 0.5 * a * tt ** 2, a * tt, a
    else:
        tb = T - tt
        th, w, al = 2 * np.pi - 0.5 * a * tb ** 2, a * tb, -a
    if tt >= T:
        al = 0.0
    s = th / (2 * np.pi)
    pos = np.array([5 * np.cos(th), 5 * np.sin(th), 2.5 * s])
    vel = np.array([-5 * np.sin(th) * w, 5 * np.cos(th) * w, 2.5 * w / (2 * np.pi)])
    acc = np.array([-5 * np.cos(th) * w ** 2 - 5 * np.sin(th) * al, -5 * np.sin(th) * w ** 2 + 5 * np.cos(th) * al,
                    2.5 * al / (2 * np.pi)])
    return {'pos': pos, 'vel': vel, 'acc': acc, 'yaw': 0, 'yawdot': 0}
