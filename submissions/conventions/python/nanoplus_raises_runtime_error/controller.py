def controller(qd, t, qn, params):
    return params['Kp'], [0, 0, 0]
