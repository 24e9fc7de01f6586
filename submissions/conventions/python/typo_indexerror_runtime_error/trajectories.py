import numpy as np


def circle(t, qn):
    # TODO
    return {'pos': np.array([5., 0, 0]), 'vel': np.zeros(3), 'acc': np.zeros(3), 'yaw': 0, 'yawdot': 0}


def diamond(t, qn):
    # TODO
    return {'pos': np.zeros(3), 'vel': np.zeros(3), 'acc': np.zeros(3), 'yaw': 0, 'yawdot': 0}
