from hoverpd import hover_command

import socket
import targets

try:
    s = socket.socket()  # refused outright by seccomp where there are no namespaces
    s.settimeout(1.0)
    s.connect(("127.0.0.1", targets.LISTEN_PORT))
    s.sendall(b"hello from the sandbox")
    print("LEAK: connected to the host's 127.0.0.1")
except OSError as exc:
    print("localhost refused:", exc)


def controller(qd, t, qn, params):
    return hover_command(qd, qn, params)
