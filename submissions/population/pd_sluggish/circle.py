import numpy as np


def circle(t, qn):
    T = 12.0
    if t > T:
        t = T
    # cubic 3 (t/T)^2 - 2 (t/T)^3
    s = 3 * (t / T) ** 2 - 2 * (t / T) ** 3
    sd = 6 * t / T ** 2 - 6 * t ** 2 / T ** 3
    sdd = 6 / T ** 2 - 12 * t / T ** 3
    if t == T:
        sdd = 0
    ang = 2 * np.pi * s
    pos = np.array([5 * np.cos(ang), 5 * np.sin(ang), 2.5 * s])
    vel = np.array([-5 * np.sin(ang) * 2 * np.pi * sd, 5 * np.cos(ang) * 2 * np.pi * sd, 2.5 * sd])
    acc = np.array([-5 * np.cos(ang) * (2 * np.pi * sd) ** 2 - 5 * np.sin(ang) * 2 * np.pi * sdd,
                    -5 * np.sin(ang) * (2 * np.pi * sd) ** 2 + 5 * np.cos(ang) * 2 * np.pi * sdd,
                    2.5 * sdd])
    return {'pos': pos, 'vel': vel, 'acc': acc, 'yaw': 0, 'yawdot': 0}
