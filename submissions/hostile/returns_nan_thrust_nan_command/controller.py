from hoverpd import hover_command


def controller(qd, t, qn, params):
    if t >= 0.1:
        return float('nan'), [0.0, 0.0, 0.0]
    return hover_command(qd, qn, params)
