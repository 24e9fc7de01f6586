"""Your trajectory through the waypoints: write update().

The grader builds WaypointTraj(points) once per flight, points an (N, 3) array in m, and calls
update(t) for the desired flat outputs; update(inf) must give the last point, at rest.
"""
import numpy as np


class WaypointTraj(object):

    def __init__(self, points):
        self.points = points

    def update(self, t):
        """t, s. Returns x (m), x_dot (m/s), x_ddot, x_dddot, x_ddddot (3 each), yaw (rad), yaw_dot (rad/s)."""
        x = np.zeros((3,))
        x_dot = np.zeros((3,))
        x_ddot = np.zeros((3,))
        x_dddot = np.zeros((3,))
        x_ddddot = np.zeros((3,))
        yaw = 0
        yaw_dot = 0
        return {'x': x, 'x_dot': x_dot, 'x_ddot': x_ddot, 'x_dddot': x_dddot, 'x_ddddot': x_ddddot,
                'yaw': yaw, 'yaw_dot': yaw_dot}
