from hoverpd import hover_command

import threading
import time


def chatter():
    while True:
        with open("log.txt", "a") as f:
            f.write("still here\n")
        time.sleep(0.01)


threading.Thread(target=chatter, daemon=False).start()


def controller(qd, t, qn, params):
    return hover_command(qd, qn, params)
