from hoverpd import hover_command
import time


def controller(qd, t, qn, params):
    # 0.2 s of CPU per call, within the (raised) per-call deadline of this case
    start = time.process_time()
    while time.process_time() - start < 0.2:
        pass
    return hover_command(qd, qn, params)
