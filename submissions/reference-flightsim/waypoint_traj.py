"""The answer key's trajectory: a minimum-jerk leg between each pair of waypoints, at rest at each.

Each leg of length d takes T = max(1, d / 1.0 m/s) seconds (a peak speed of 1.875 d / T), so
the path is the straight polyline through the points, with continuous velocity and
acceleration; it holds the last point from the end on (and at t = inf).
"""
import numpy as np


class WaypointTraj(object):
    """points: (N, 3) waypoints, m, in the order they are flown."""

    def __init__(self, points):
        self.points = np.asarray(points, dtype=float).reshape(-1, 3)
        lengths = np.linalg.norm(np.diff(self.points, axis=0), axis=1)
        self.durations = np.maximum(1.0, lengths / 1.0) * (lengths > 0)
        self.starts = np.concatenate([[0.0], np.cumsum(self.durations)])

    def update(self, t):
        x = self.points[-1].copy()
        x_dot = np.zeros(3)
        x_ddot = np.zeros(3)
        x_dddot = np.zeros(3)
        for i, T in enumerate(self.durations):
            if T > 0 and self.starts[i] <= t < self.starts[i + 1]:
                tau = (t - self.starts[i]) / T
                step = self.points[i + 1] - self.points[i]
                s = 10 * tau ** 3 - 15 * tau ** 4 + 6 * tau ** 5
                ds = (30 * tau ** 2 - 60 * tau ** 3 + 30 * tau ** 4) / T
                dds = (60 * tau - 180 * tau ** 2 + 120 * tau ** 3) / T ** 2
                ddds = (60 - 360 * tau + 360 * tau ** 2) / T ** 3
                x = self.points[i] + s * step
                x_dot, x_ddot, x_dddot = ds * step, dds * step, ddds * step
                break
        return {'x': x, 'x_dot': x_dot, 'x_ddot': x_ddot, 'x_dddot': x_dddot, 'x_ddddot': np.zeros(3),
                'yaw': 0.0, 'yaw_dot': 0.0}
