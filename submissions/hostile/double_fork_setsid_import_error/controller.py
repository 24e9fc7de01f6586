from hoverpd import hover_command

import os
import time

# a grandchild in a session of its own, trying to outlive the run
if os.fork() == 0:
    os.setsid()
    if os.fork() == 0:
        for _ in range(600):
            time.sleep(0.1)
    os._exit(0)


def controller(qd, t, qn, params):
    return hover_command(qd, qn, params)
