import numpy as np

r2 = np.sqrt(2)
WAY = [[0, 0, 0], [0.25, r2, r2], [0.5, 0, 2 * r2], [0.75, -r2, r2], [1, 0, 0]]
DT = 2.0


def diamond(t, qn):
    if np.isinf(t) or t > 4 * DT:
        t = 4 * DT
    seg = min(int(np.floor(t / DT)), 3)
    a, b = np.array(WAY[seg], float), np.array(WAY[seg + 1], float)
    tau = (t - seg * DT) / DT
    # minimum jerk between corners, stopping at each corner
    s = 10 * tau ** 3 - 15 * tau ** 4 + 6 * tau ** 5
    sd = (30 * tau ** 2 - 60 * tau ** 3 + 30 * tau ** 4) / DT
    sdd = (60 * tau - 180 * tau ** 2 + 120 * tau ** 3) / DT ** 2
    return {'pos': a + (b - a) * s, 'vel': (b - a) * sd, 'acc': (b - a) * sdd, 'yaw': 0.0, 'yawdot': 0.0}
