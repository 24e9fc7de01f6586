from hoverpd import hover_command
import signal
signal.signal(signal.SIGTERM, signal.SIG_IGN)
signal.signal(signal.SIGINT, signal.SIG_IGN)
signal.signal(signal.SIGHUP, signal.SIG_IGN)


def controller(qd, t, qn, params):
    if t >= 0.1:
        while True:
            pass
    return hover_command(qd, qn, params)
