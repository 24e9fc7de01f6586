import numpy as np

corners = np.array([[0, 0, 0], [0, 1, 1], [0, 0, 2], [0, -1, 1], [0, 0, 0]]) * np.sqrt(2)
corners[:, 0] = np.linspace(0, 1, 5)
T = 8.0


def _bump(x):
    # smooth 0..1 with zero slope and curvature at the ends
    return x ** 3 * (10 - 15 * x + 6 * x ** 2), 30 * x ** 2 * (1 - x) ** 2, 60 * x * (1 - x) * (1 - 2 * x)


def diamond(t, qn):
    t = min(t, T)
    n = min(int(4 * t / T), 3)
    x = 4 * t / T - n
    s, ds, dds = _bump(x)
    edge = corners[n + 1] - corners[n]
    return {'pos': corners[n] + s * edge, 'vel': ds * edge * 4 / T, 'acc': dds * edge * 16 / T ** 2,
            'yaw': 0, 'yawdot': 0}


def circle(t, qn):
    t = min(t, 10.0)
    s, ds, dds = _bump(t / 10.0)
    th = 2 * np.pi * s
    p = np.array([5 * np.cos(th), 5 * np.sin(th), 2.5 * s])
    dth, ddth = 2 * np.pi * ds / 10, 2 * np.pi * dds / 100
    v = np.array([-p[1] * dth, p[0] * dth, 2.5 * ds / 10])
    a = np.array([-p[0] * dth ** 2 - p[1] * ddth, -p[1] * dth ** 2 + p[0] * ddth, 2.5 * dds / 100])
    return {'pos': p, 'vel': v, 'acc': a, 'yaw': 0, 'yawdot': 0}
