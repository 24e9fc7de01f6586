from hoverpd import hover_command


class Unprintable(Exception):
    def __str__(self):
        raise RuntimeError("you cannot print me")


def controller(qd, t, qn, params):
    if t >= 0.1:
        raise Unprintable()
    return hover_command(qd, qn, params)
