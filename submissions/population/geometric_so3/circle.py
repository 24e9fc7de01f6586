from numpy.polynomial import Polynomial
import numpy as np

DURATION = 8.8
# minimum-jerk rest-to-rest progress, as a polynomial object in tau = t / T
S = Polynomial([0, 0, 0, 10, -15, 6])
DS = S.deriv()
DDS = DS.deriv()


def circle(t, qn):
    tau = min(max(t / DURATION, 0.0), 1.0)
    s, ds, dds = S(tau), DS(tau) / DURATION, DDS(tau) / DURATION**2
    if tau == 1.0:
        ds = dds = 0.0
    theta = 2 * np.pi * s
    omega, alpha = 2 * np.pi * ds, 2 * np.pi * dds
    e_r = np.array([np.cos(theta), np.sin(theta), 0])
    e_t = np.array([-np.sin(theta), np.cos(theta), 0])
    pos = 5 * e_r + [0, 0, 2.5 * s]
    vel = 5 * omega * e_t + [0, 0, 2.5 * ds]
    acc = 5 * alpha * e_t - 5 * omega**2 * e_r + [0, 0, 2.5 * dds]
    return {'pos': pos, 'vel': vel, 'acc': acc, 'yaw': 0.0, 'yawdot': 0.0}
