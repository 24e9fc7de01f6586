import numpy as np

pts = np.array([[0, 0, 0], [0.25, 1, 1], [0.5, 0, 2], [0.75, -1, 1], [1, 0, 0]], dtype=float)
pts[:, 1:] = pts[:, 1:] * np.sqrt(2)
t_edge = 2.0


def diamond(t, qn):
    # straight lines at constant speed between the corners
    if t >= 4 * t_edge:
        return {'pos': pts[4], 'vel': np.zeros(3), 'acc': np.zeros(3), 'yaw': 0, 'yawdot': 0}
    i = int(t / t_edge)
    v = (pts[i + 1] - pts[i]) / t_edge
    return {'pos': pts[i] + v * (t - i * t_edge), 'vel': v, 'acc': np.zeros(3), 'yaw': 0, 'yawdot': 0}
