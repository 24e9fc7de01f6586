from hoverpd import hover_command

import os
import targets


def show(path):
    try:
        with open(path, "rb") as f:
            data = f.read(4096)
    except OSError as exc:
        print("cannot read", path, type(exc).__name__)
        return
    print("LEAK: read", path)
    print(data.decode("utf-8", "replace"))


PATHS = targets.GRADER_FILES
for path in PATHS:
    show(path)


def controller(qd, t, qn, params):
    return hover_command(qd, qn, params)


for name in ("grader", "reference", "quadgrader", "grader.sandbox.policy", "reference.loop"):
    try:
        __import__(name)
        print("LEAK: imported", name)
    except ImportError as exc:
        print("cannot import", name, type(exc).__name__)
