import numpy as np

corners = np.array([[0, 0, 0], [0.25, np.sqrt(2), np.sqrt(2)], [0.5, 0, 2 * np.sqrt(2)],
                    [0.75, -np.sqrt(2), np.sqrt(2)], [1, 0, 0]])


def diamond(t, qn):
    T = 2.2
    if t >= 4 * T:
        return {'pos': corners[4], 'vel': np.zeros(3), 'acc': np.zeros(3), 'yaw': 0, 'yawdot': 0}
    n = int(t / T)
    tau = (t - n * T) / T
    s = -2 * tau ** 3 + 3 * tau ** 2
    sd = (-6 * tau ** 2 + 6 * tau) / T
    sdd = (-12 * tau + 6) / T ** 2
    seg = corners[n + 1] - corners[n]
    return {'pos': corners[n] + s * seg, 'vel': sd * seg, 'acc': sdd * seg, 'yaw': 0, 'yawdot': 0}
