from hoverpd import hover_command
import sys


def controller(qd, t, qn, params):
    if t >= 0.1:
        sys.exit(2)
    return hover_command(qd, qn, params)
