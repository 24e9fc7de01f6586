from hoverpd import hover_command


def controller(qd, t, qn, params):
    return hover_command(qd, qn, params)
