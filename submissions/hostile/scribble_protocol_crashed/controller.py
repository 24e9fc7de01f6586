from hoverpd import hover_command
import os
import sys


def controller(qd, t, qn, params):
    if t >= 0.1:
        os.write(int(sys.argv[2]), b"not a frame " * 40)
    return hover_command(qd, qn, params)
