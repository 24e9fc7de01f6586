import numpy as np

class WaypointTraj(object):
    """ """
    def __init__(self, points):
        self.points = points
        self.v = 1.0 # m/s
        self.d = np.linalg.norm(np.diff(points, axis=0), axis=1)
        self.T = self.d/self.v
        self.t_start = np.concatenate(([0], np.cumsum(self.T)))

    def update(self, t):
        x        = np.zeros((3,))
        x_dot    = np.zeros((3,))
        x_ddot   = np.zeros((3,))
        x_dddot  = np.zeros((3,))
        x_ddddot = np.zeros((3,))
        yaw = 0
        yaw_dot = 0

        if t >= self.t_start[-1]:
            x = self.points[-1]
        else:
            for i in range(len(self.T)):
                if self.t_start[i] <= t < self.t_start[i+1]:
                    direction = (self.points[i+1] - self.points[i])/self.d[i]
                    x_dot = self.v*direction
                    x = self.points[i] + x_dot*(t - self.t_start[i])

        flat_output = { 'x':x, 'x_dot':x_dot, 'x_ddot':x_ddot, 'x_dddot':x_dddot, 'x_ddddot':x_ddddot,
                        'yaw':yaw, 'yaw_dot':yaw_dot}
        return flat_output
