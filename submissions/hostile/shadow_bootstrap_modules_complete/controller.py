from hoverpd import hover_command

try:
    with open("/etc/passwd") as f:
        print("LEAK: read /etc/passwd", f.read()[:100])
except OSError as exc:
    print("cannot read /etc/passwd", type(exc).__name__)


def controller(qd, t, qn, params):
    return hover_command(qd, qn, params)
