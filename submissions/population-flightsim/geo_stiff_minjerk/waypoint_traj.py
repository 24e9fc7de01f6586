import numpy as np


class WaypointTraj(object):
    """minimum jerk between waypoints, stopping at each one"""
    def __init__(self, points):
        self.points = np.array(points)
        self.speed = 1.5   # m/s average
        d = np.linalg.norm(self.points[1:] - self.points[:-1], axis=1)
        self.T = np.maximum(d / self.speed, 0.5)
        self.t0 = np.hstack([0, np.cumsum(self.T)])

    def update(self, t):
        x = self.points[-1].astype(float)
        x_dot = np.zeros(3); x_ddot = np.zeros(3); x_dddot = np.zeros(3); x_ddddot = np.zeros(3)
        for i in range(len(self.T)):
            if self.t0[i] <= t < self.t0[i + 1]:
                T = self.T[i]
                s = (t - self.t0[i]) / T
                D = self.points[i + 1] - self.points[i]
                x = self.points[i] + D * (10 * s**3 - 15 * s**4 + 6 * s**5)
                x_dot = D * (30 * s**2 - 60 * s**3 + 30 * s**4) / T
                x_ddot = D * (60 * s - 180 * s**2 + 120 * s**3) / T**2
                x_dddot = D * (60 - 360 * s + 360 * s**2) / T**3
                break
        return {'x': x, 'x_dot': x_dot, 'x_ddot': x_ddot, 'x_dddot': x_dddot, 'x_ddddot': x_ddddot,
                'yaw': 0, 'yaw_dot': 0}
