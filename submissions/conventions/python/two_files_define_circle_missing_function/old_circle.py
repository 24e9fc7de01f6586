import numpy as np


def circle(t, qn):
    # first try, constant speed (doesnt work)
    w = 2 * np.pi / 10
    return {'pos': [5 * np.cos(w * t), 5 * np.sin(w * t), 0.25 * t], 'vel': [0, 0, 0], 'acc': [0, 0, 0]}
