import numpy as np

SEG_T = 2.5      # s per side
RAMP = 0.8       # s to speed up / slow down on each side
R2 = 2 ** 0.5
pts = [np.array([0.0, 0.0, 0.0]), np.array([0.25, R2, R2]), np.array([0.5, 0.0, 2 * R2]),
       np.array([0.75, -R2, R2]), np.array([1.0, 0.0, 0.0])]


def trapezoid(tau):
    """fraction of the side done, and its rate and acceleration (trapezoid in speed)"""
    vmax = 1.0 / (SEG_T - RAMP)
    amax = vmax / RAMP
    if tau < RAMP:
        return 0.5 * amax * tau * tau, amax * tau, amax
    if tau < SEG_T - RAMP:
        return 0.5 * amax * RAMP**2 + vmax * (tau - RAMP), vmax, 0.0
    rest = SEG_T - tau
    return 1.0 - 0.5 * amax * rest * rest, amax * rest, -amax


def diamond(t, qn):
    if t >= 4 * SEG_T:
        return dict(pos=pts[-1], vel=np.zeros(3), acc=np.zeros(3), yaw=0.0, yawdot=0.0)
    side = int(t / SEG_T)
    f, fd, fdd = trapezoid(t - side * SEG_T)
    delta = pts[side + 1] - pts[side]
    return dict(pos=pts[side] + f * delta, vel=fd * delta, acc=fdd * delta, yaw=0.0, yawdot=0.0)
