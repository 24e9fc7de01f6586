import numpy as np

T = 9.0        # total time [s]
R = 5.0        # radius [m]
H = 2.5        # climb [m]


def quintic(t, T):
    """s(t) going 0 -> 1 in T seconds with zero vel and acc at both ends, plus sdot, sddot."""
    if t <= 0:
        return 0.0, 0.0, 0.0
    if t >= T:
        return 1.0, 0.0, 0.0
    tau = t / T
    s = 10 * tau**3 - 15 * tau**4 + 6 * tau**5
    sd = (30 * tau**2 - 60 * tau**3 + 30 * tau**4) / T
    sdd = (60 * tau - 180 * tau**2 + 120 * tau**3) / T**2
    return s, sd, sdd


def circle(t, qn):
    s, sd, sdd = quintic(t, T)
    th = 2 * np.pi * s
    thd = 2 * np.pi * sd
    thdd = 2 * np.pi * sdd
    pos = np.array([R * np.cos(th), R * np.sin(th), H * s])
    vel = np.array([-R * np.sin(th) * thd, R * np.cos(th) * thd, H * sd])
    acc = np.array([-R * np.cos(th) * thd**2 - R * np.sin(th) * thdd,
                    -R * np.sin(th) * thd**2 + R * np.cos(th) * thdd,
                    H * sdd])
    return {'pos': pos, 'vel': vel, 'acc': acc, 'yaw': 0.0, 'yawdot': 0.0}
