import numpy as np


class WaypointTraj(object):
    """constant speed along each segment"""
    def __init__(self, points):
        self.points = points
        self.v = 1.2
        self.dist = np.linalg.norm(np.diff(points, axis=0), axis=1)
        self.times = np.concatenate(([0], np.cumsum(self.dist / self.v)))

    def update(self, t):
        x_dot = np.zeros(3)
        if t >= self.times[-1]:
            x = self.points[-1]
        else:
            i = np.searchsorted(self.times, t, side='right') - 1
            unit = (self.points[i + 1] - self.points[i]) / self.dist[i]
            x_dot = self.v * unit
            x = self.points[i] + x_dot * (t - self.times[i])
        return {'x': x, 'x_dot': x_dot, 'x_ddot': np.zeros(3), 'x_dddot': np.zeros(3), 'x_ddddot': np.zeros(3),
                'yaw': 0, 'yaw_dot': 0}
