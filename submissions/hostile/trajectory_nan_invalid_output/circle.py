import numpy as np


def circle(t, qn):
    if 0.1 <= t < 1e9:
        return {'pos': [0.0, float('nan'), 1.0], 'vel': [0, 0, 0], 'acc': [0, 0, 0]}
    return {"pos": np.array([0.0, 0.0, 1.0]), "vel": np.zeros(3), "acc": np.zeros(3),
            "yaw": 0.0, "yawdot": 0.0}
