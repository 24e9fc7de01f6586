import numpy as np


def circle_trajectory(t, qn):
    return {"pos": np.array([0.0, 0.0, 1.0]), "vel": np.zeros(3), "acc": np.zeros(3),
            "yaw": 0.0, "yawdot": 0.0}
