from hoverpd import hover_command
import numpy as np


def controller(qd, t, qn, params):
    if t >= 0.1:
        x = np.ones(10 * 2**30 // 8)
    return hover_command(qd, qn, params)
