# old version from the 2014 handout, kept just in case
def controller(qd, t, qn, params):
    return 0.0, [0.0, 0.0, 0.0]
