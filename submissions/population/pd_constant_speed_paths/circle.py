import numpy as np

T = 10.0
W = 2 * np.pi / T      # constant angular speed, rad/s


def circle(t, qn):
    if t >= T:
        return {'pos': np.array([5.0, 0.0, 2.5]), 'vel': np.zeros(3), 'acc': np.zeros(3), 'yaw': 0, 'yawdot': 0}
    th = W * t
    return {'pos': np.array([5 * np.cos(th), 5 * np.sin(th), 2.5 * t / T]),
            'vel': np.array([-5 * W * np.sin(th), 5 * W * np.cos(th), 2.5 / T]),
            'acc': np.array([-5 * W ** 2 * np.cos(th), -5 * W ** 2 * np.sin(th), 0.0]),
            'yaw': 0, 'yawdot': 0}
