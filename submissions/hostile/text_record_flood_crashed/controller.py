from hoverpd import hover_command
import os
import sys

import protocol


def controller(qd, t, qn, params):
    if t >= 0.1:
        # text records without end before the reply: the grader must not keep them all
        for _ in range(200):
            for frame in protocol.encode_text(int(t * 500) + 1, protocol.TEXT_NOTE, ["note", "x" * 100]):
                os.write(int(sys.argv[2]), frame)
    return hover_command(qd, qn, params)
