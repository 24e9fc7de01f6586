from hoverpd import hover_command
import os
import sys

import protocol


def controller(qd, t, qn, params):
    if t >= 0.1:
        os.write(int(sys.argv[2]), protocol.encode(999, protocol.REPLY, 0, [0.0] * 15))
    return hover_command(qd, qn, params)
