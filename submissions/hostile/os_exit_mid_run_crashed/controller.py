from hoverpd import hover_command
import os


def controller(qd, t, qn, params):
    if t >= 0.1:
        os._exit(3)
    return hover_command(qd, qn, params)
