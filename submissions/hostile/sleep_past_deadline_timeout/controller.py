from hoverpd import hover_command
import time


def controller(qd, t, qn, params):
    if t >= 0.1:
        time.sleep(0.2)
    return hover_command(qd, qn, params)
