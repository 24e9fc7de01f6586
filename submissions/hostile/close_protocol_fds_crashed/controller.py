from hoverpd import hover_command
import os
import sys


def controller(qd, t, qn, params):
    if t >= 0.1:
        os.close(int(sys.argv[1]))
        os.close(int(sys.argv[2]))
    return hover_command(qd, qn, params)
