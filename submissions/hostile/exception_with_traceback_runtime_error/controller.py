from hoverpd import hover_command


def controller(qd, t, qn, params):
    if t >= 0.1:
        ratio = params.mass / 0
    return hover_command(qd, qn, params)
