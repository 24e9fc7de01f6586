import numpy as np

def controller(qd, t, qn, params)
    return 0.0, [0, 0, 0]
