import numpy as np

T_END = 9.5


def septic(t, T):
    """minimum snap rest-to-rest profile: s, ds/dt, d2s/dt2"""
    x = min(max(t / T, 0.0), 1.0)
    s = 35 * x**4 - 84 * x**5 + 70 * x**6 - 20 * x**7
    ds = (140 * x**3 - 420 * x**4 + 420 * x**5 - 140 * x**6) / T
    dds = (420 * x**2 - 1680 * x**3 + 2100 * x**4 - 840 * x**5) / T**2
    return s, ds, dds


def circle(t, qn):
    s, ds, dds = septic(t, T_END)
    phi = 2 * np.pi * s
    dphi, ddphi = 2 * np.pi * ds, 2 * np.pi * dds
    cp, sp = np.cos(phi), np.sin(phi)
    return {
        "pos": np.array([5 * cp, 5 * sp, 2.5 * s]),
        "vel": np.array([-5 * sp * dphi, 5 * cp * dphi, 2.5 * ds]),
        "acc": np.array([-5 * cp * dphi**2 - 5 * sp * ddphi, -5 * sp * dphi**2 + 5 * cp * ddphi, 2.5 * dds]),
        "yaw": 0.0,
        "yawdot": 0.0,
    }
