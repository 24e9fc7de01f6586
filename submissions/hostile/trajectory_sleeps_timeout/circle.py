import time
import numpy as np


def circle(t, qn):
    if 0.1 <= t < 1e9:
        time.sleep(0.3)
    return {"pos": np.array([0.0, 0.0, 1.0]), "vel": np.zeros(3), "acc": np.zeros(3),
            "yaw": 0.0, "yawdot": 0.0}
