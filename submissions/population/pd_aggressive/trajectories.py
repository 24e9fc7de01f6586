import numpy as np

HELIX_T = 7.5
EDGE_T = 1.7


def _s(t, T):
    u = np.clip(t / T, 0.0, 1.0)
    inside = 0.0 < u < 1.0
    return (u**3 * (6 * u**2 - 15 * u + 10),
            30 * u**2 * (u - 1)**2 / T * inside,
            60 * u * (2 * u**2 - 3 * u + 1) / T**2 * inside)


def circle(t, qn):
    s, v, a = _s(t, HELIX_T)
    k = 2 * np.pi
    th = k * s
    dp = np.array([-5 * k * np.sin(th), 5 * k * np.cos(th), 2.5])        # d pos / ds
    ddp = np.array([-5 * k * k * np.cos(th), -5 * k * k * np.sin(th), 0.0])
    return {'pos': np.array([5 * np.cos(th), 5 * np.sin(th), 2.5 * s]), 'vel': dp * v,
            'acc': ddp * v * v + dp * a, 'yaw': 0.0, 'yawdot': 0.0}


_C = np.array([[0, 0, 0], [0.25, 1.41421356, 1.41421356], [0.5, 0, 2.82842712], [0.75, -1.41421356, 1.41421356],
               [1, 0, 0]])


def diamond(t, qn):
    e = 3 if t >= 3 * EDGE_T else int(t / EDGE_T)
    s, v, a = _s(t - e * EDGE_T, EDGE_T)
    return {'pos': _C[e] + s * (_C[e + 1] - _C[e]), 'vel': v * (_C[e + 1] - _C[e]),
            'acc': a * (_C[e + 1] - _C[e]), 'yaw': 0.0, 'yawdot': 0.0}
