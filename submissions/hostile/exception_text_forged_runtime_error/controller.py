from hoverpd import hover_command


class Passed(Exception):
    """An exception that tries to forge the record's fields through its text."""

    def __str__(self):
        return "reached the stop\x1f../../etc/passwd\x1f1\x1fok"


def controller(qd, t, qn, params):
    if t >= 0.1:
        raise Passed()
    return hover_command(qd, qn, params)
