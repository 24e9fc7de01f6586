# circle.m and diamond.m in one file
from numpy import *


def cubic_coeffs(T):
    # a0 + a1 t + a2 t^2 + a3 t^3 from 0 to 1 with zero end velocities
    A = array([[1, 0, 0, 0],
               [0, 1, 0, 0],
               [1, T, T**2, T**3],
               [0, 1, 2 * T, 3 * T**2]])
    b = array([0, 0, 1, 0])
    return linalg.solve(A, b)


def cubic_eval(a, tt):
    s = a[0] + a[1] * tt + a[2] * tt**2 + a[3] * tt**3
    sd = a[1] + 2 * a[2] * tt + 3 * a[3] * tt**2
    sdd = 2 * a[2] + 6 * a[3] * tt
    return s, sd, sdd


T_circ = 10.0
a_circ = cubic_coeffs(T_circ)


def circle(t, qn):
    if t >= T_circ:
        s, sd, sdd = 1.0, 0.0, 0.0
    else:
        s, sd, sdd = cubic_eval(a_circ, t)
    theta = 2 * pi * s
    x = 5 * cos(theta)
    y = 5 * sin(theta)
    z = 2.5 * s
    xd = -5 * sin(theta) * 2 * pi * sd
    yd = 5 * cos(theta) * 2 * pi * sd
    zd = 2.5 * sd
    xdd = -5 * cos(theta) * (2 * pi * sd)**2 - 5 * sin(theta) * 2 * pi * sdd
    ydd = -5 * sin(theta) * (2 * pi * sd)**2 + 5 * cos(theta) * 2 * pi * sdd
    zdd = 2.5 * sdd
    desired_state = {}
    desired_state['pos'] = array([x, y, z])
    desired_state['vel'] = array([xd, yd, zd])
    desired_state['acc'] = array([xdd, ydd, zdd])
    desired_state['yaw'] = 0
    desired_state['yawdot'] = 0
    return desired_state


T_seg = 2.5
a_seg = cubic_coeffs(T_seg)
waypts = array([[0, 0, 0],
                [1 / 4, sqrt(2), sqrt(2)],
                [1 / 2, 0, 2 * sqrt(2)],
                [3 / 4, -sqrt(2), sqrt(2)],
                [1, 0, 0]])


def diamond(t, qn):
    desired_state = {'yaw': 0, 'yawdot': 0}
    if t >= 4 * T_seg:
        desired_state['pos'] = waypts[4, :]
        desired_state['vel'] = zeros(3)
        desired_state['acc'] = zeros(3)
        return desired_state
    i = int(floor(t / T_seg))
    s, sd, sdd = cubic_eval(a_seg, t - i * T_seg)
    d = waypts[i + 1, :] - waypts[i, :]
    desired_state['pos'] = waypts[i, :] + s * d
    desired_state['vel'] = sd * d
    desired_state['acc'] = sdd * d
    return desired_state
