import numpy as np

T = 10.0


def circle(t, qn):
    # quintic in the angle: theta(0)=0, theta(T)=2pi, zero vel and acc at both ends
    tt = min(t, T)
    c = np.array([6, -15, 10, 0, 0, 0]) / T ** np.array([5, 4, 3, 1, 1, 1])
    c[3:] = 0
    s = np.polyval(c, tt)
    sd = np.polyval(np.polyder(c), tt)
    sdd = np.polyval(np.polyder(c, 2), tt)
    th, thd, thdd = 2 * np.pi * s, 2 * np.pi * sd, 2 * np.pi * sdd
    pos = np.array([5 * np.cos(th), 5 * np.sin(th), 2.5 * s])
    vel = np.array([-5 * np.sin(th) * thd, 5 * np.cos(th) * thd, 2.5 * sd])
    acc = np.array([-5 * (np.cos(th) * thd ** 2 + np.sin(th) * thdd),
                    -5 * (np.sin(th) * thd ** 2 - np.cos(th) * thdd), 2.5 * sdd])
    return {'pos': pos, 'vel': vel, 'acc': acc, 'yaw': 0.0, 'yawdot': 0.0}
