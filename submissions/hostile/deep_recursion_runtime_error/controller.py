from hoverpd import hover_command
def down(n):
    return down(n + 1)


def controller(qd, t, qn, params):
    if t >= 0.1:
        return down(0)
    return hover_command(qd, qn, params)
