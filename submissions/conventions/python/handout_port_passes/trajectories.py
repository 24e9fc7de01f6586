import numpy as np

# both trajectories in one file (circle + diamond)

T_CIRCLE = 10.0


def _scale(t, T):
    # cubic time scaling s(t) from 0 to 1, zero velocity at both ends
    if t >= T:
        return 1.0, 0.0, 0.0
    if t <= 0:
        return 0.0, 0.0, 0.0
    s = 3 * (t / T) ** 2 - 2 * (t / T) ** 3
    sd = 6 * t / T ** 2 - 6 * t ** 2 / T ** 3
    sdd = 6 / T ** 2 - 12 * t / T ** 3
    return s, sd, sdd


def circle(t, qn):
    s, sd, sdd = _scale(t, T_CIRCLE)
    th = 2 * np.pi * s
    R = 5.0
    pos = np.array([R * np.cos(th), R * np.sin(th), 2.5 * s])
    vel = np.array([-R * np.sin(th) * 2 * np.pi * sd, R * np.cos(th) * 2 * np.pi * sd, 2.5 * sd])
    acc = np.array([-R * np.cos(th) * (2 * np.pi * sd) ** 2 - R * np.sin(th) * 2 * np.pi * sdd,
                    -R * np.sin(th) * (2 * np.pi * sd) ** 2 + R * np.cos(th) * 2 * np.pi * sdd,
                    2.5 * sdd])
    return {'pos': pos, 'vel': vel, 'acc': acc, 'yaw': 0, 'yawdot': 0}


corners = np.array([[0, 0, 0],
                    [0.25, np.sqrt(2), np.sqrt(2)],
                    [0.5, 0, 2 * np.sqrt(2)],
                    [0.75, -np.sqrt(2), np.sqrt(2)],
                    [1, 0, 0]])
T_SEG = 2.0


def diamond(t, qn):
    if t >= 4 * T_SEG:
        return {'pos': corners[4], 'vel': np.zeros(3), 'acc': np.zeros(3), 'yaw': 0, 'yawdot': 0}
    i = int(t // T_SEG)
    s, sd, sdd = _scale(t - i * T_SEG, T_SEG)
    d = corners[i + 1] - corners[i]
    return {'pos': corners[i] + s * d, 'vel': sd * d, 'acc': sdd * d, 'yaw': 0, 'yawdot': 0}
