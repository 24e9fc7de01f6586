import math

import numpy as np


def bang_coast_bang(t, T, ta):
    """progress 0..1: constant acceleration for ta, coast, constant deceleration for ta"""
    a = 1.0 / (ta * (T - ta))
    if t <= 0:
        return 0.0, 0.0, 0.0
    if t >= T:
        return 1.0, 0.0, 0.0
    if t < ta:
        return 0.5 * a * t * t, a * t, a
    if t > T - ta:
        tb = T - t
        return 1.0 - 0.5 * a * tb * tb, a * tb, -a
    return 0.5 * a * ta * ta + a * ta * (t - ta), a * ta, 0.0


def circle(t, qn):
    p, pd, pdd = bang_coast_bang(t, 9.5, 2.0)
    ang = 2 * math.pi * p
    w = 2 * math.pi * pd
    al = 2 * math.pi * pdd
    cs, sn = math.cos(ang), math.sin(ang)
    return {
        'pos': np.array([5 * cs, 5 * sn, 2.5 * p]),
        'vel': np.array([-5 * w * sn, 5 * w * cs, 2.5 * pd]),
        'acc': np.array([-5 * (w * w * cs + al * sn), 5 * (al * cs - w * w * sn), 2.5 * pdd]),
        'yaw': 0.0,
        'yawdot': 0.0,
    }


_r = math.sqrt(2)
_corners = np.array([[0, 0, 0], [0.25, _r, _r], [0.5, 0, 2 * _r], [0.75, -_r, _r], [1, 0, 0]])


def diamond(t, qn):
    leg_time = 2.4
    j = 3 if t >= 3 * leg_time else max(0, int(t // leg_time))
    p, pd, pdd = bang_coast_bang(t - j * leg_time, leg_time, 0.7)
    step = _corners[j + 1] - _corners[j]
    return {'pos': _corners[j] + p * step, 'vel': pd * step, 'acc': pdd * step, 'yaw': 0.0, 'yawdot': 0.0}
