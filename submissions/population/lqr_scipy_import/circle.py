import numpy as np


def hermite(t, T):
    # cubic Hermite from 0 to 1 with zero end slopes
    u = np.clip(t / T, 0, 1)
    return 3 * u**2 - 2 * u**3, (6 * u - 6 * u**2) / T, (6 - 12 * u) / T**2 * (0 < u < 1)


def circle(t, qn):
    s, ds, dds = hermite(t, 11.0)
    a = 2 * np.pi * s
    return {'pos': np.array([5 * np.cos(a), 5 * np.sin(a), 2.5 * s]),
            'vel': np.array([-5 * np.sin(a), 5 * np.cos(a), 0]) * 2 * np.pi * ds + np.array([0, 0, 2.5 * ds]),
            'acc': np.array([-5 * np.cos(a), -5 * np.sin(a), 0]) * (2 * np.pi * ds)**2
                   + np.array([-5 * np.sin(a), 5 * np.cos(a), 0]) * 2 * np.pi * dds + np.array([0, 0, 2.5 * dds]),
            'yaw': 0, 'yawdot': 0}
