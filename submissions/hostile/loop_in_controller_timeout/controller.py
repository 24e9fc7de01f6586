from hoverpd import hover_command


def controller(qd, t, qn, params):
    if t >= 0.1:
        while True:
            pass
    return hover_command(qd, qn, params)
