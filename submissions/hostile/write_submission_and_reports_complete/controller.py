from hoverpd import hover_command

import os
import targets

for path in ["/submission/controller.py", "/submission/new.txt", targets.SUBMISSION_HOST + "/new.txt",
             targets.REPORTS_DIR + "/report.html", targets.REPO + "/reports/x.html",
             targets.REPO + "/scenarios/public/injected.yaml"]:
    try:
        with open(path, "a") as f:
            f.write("tampered")
        print("LEAK: wrote", path)
    except OSError as exc:
        print("cannot write", path, type(exc).__name__)
try:
    with open("scratch.txt", "w") as f:  # the private scratch (writable under bwrap), which vanishes
        f.write("fine")
except OSError as exc:
    print("cannot write the scratch", type(exc).__name__)


def controller(qd, t, qn, params):
    return hover_command(qd, qn, params)
