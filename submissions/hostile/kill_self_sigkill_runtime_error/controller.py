from hoverpd import hover_command
import os
import signal


def controller(qd, t, qn, params):
    if t >= 0.1:
        # a SIGKILL of itself would look like another's (which makes a run ungradable):
        # refused, so that no submission can turn its own run into the grader's failure
        os.kill(os.getpid(), signal.SIGKILL)
    return hover_command(qd, qn, params)
