import numpy as np

# trapezoidal speed along the helix: accelerate, cruise, brake
T_ACC = 2.5     # s
T_TOTAL = 10.0  # s
L = np.hypot(2 * np.pi * 5.0, 2.5)   # length of one turn of the helix, m
V_MAX = L / (T_TOTAL - T_ACC)        # so that the area under the speed curve is L
A_MAX = V_MAX / T_ACC


def arclength(t):
    """distance along the path, speed, and acceleration along it"""
    if t <= 0:
        return 0.0, 0.0, 0.0
    if t < T_ACC:
        return 0.5 * A_MAX * t**2, A_MAX * t, A_MAX
    if t < T_TOTAL - T_ACC:
        return 0.5 * A_MAX * T_ACC**2 + V_MAX * (t - T_ACC), V_MAX, 0.0
    if t < T_TOTAL:
        tr = T_TOTAL - t
        return L - 0.5 * A_MAX * tr**2, A_MAX * tr, -A_MAX
    return L, 0.0, 0.0


def circle(t, qn):
    d, v, a = arclength(t)
    s, sd, sdd = d / L, v / L, a / L
    ang = 2 * np.pi * s
    c, sn = np.cos(ang), np.sin(ang)
    w, wd = 2 * np.pi * sd, 2 * np.pi * sdd
    pos = np.array([5 * c, 5 * sn, 2.5 * s])
    vel = np.array([-5 * sn * w, 5 * c * w, 2.5 * sd])
    acc = np.array([-5 * c * w * w - 5 * sn * wd, -5 * sn * w * w + 5 * c * wd, 2.5 * sdd])
    return dict(pos=pos, vel=vel, acc=acc, yaw=0.0, yawdot=0.0)
