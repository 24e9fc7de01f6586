from hoverpd import hover_command
import numpy as np


def controller(qd, t, qn, params):
    if t >= 0.1:
        return 1.7, np.array([np.inf, 0.0, 0.0])
    return hover_command(qd, qn, params)
