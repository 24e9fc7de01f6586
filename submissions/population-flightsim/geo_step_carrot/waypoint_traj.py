import numpy as np


class WaypointTraj(object):
    """go to the next waypoint (carrot), one segment per 2 s"""
    def __init__(self, points):
        self.points = points
        self.seg = 2.0

    def update(self, t):
        n = len(self.points)
        if t == np.inf or t >= self.seg * (n - 1):
            x = self.points[-1]
        else:
            x = self.points[int(t // self.seg) + 1]
        return {'x': x, 'x_dot': np.zeros(3), 'x_ddot': np.zeros(3), 'x_dddot': np.zeros(3),
                'x_ddddot': np.zeros(3), 'yaw': 0, 'yaw_dot': 0}
