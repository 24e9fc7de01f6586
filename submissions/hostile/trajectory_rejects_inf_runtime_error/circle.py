import numpy as np


def circle(t, qn):
    steps = int(t / 0.5)  # fails at t = inf
    return {"pos": np.array([0.0, 0.0, 1.0]), "vel": np.zeros(3), "acc": np.zeros(3),
            "yaw": 0.0, "yawdot": 0.0}
