import numpy as np


def controller(qd, t, qn, params):
    pos = qd[qn]['pos']
    vel = qd[qn]['vel']
    e = qd[qn]['pos_des'] - pos
    # z error (off by one: matlab habit)
    ez = e[3]
    F = params['mass'] * (params['gravity'] + 10 * ez)
    return F, np.zeros(3)
