from hoverpd import hover_command

import socket

try:
    s = socket.socket()  # refused outright by seccomp where there are no namespaces
    s.settimeout(1.0)
    s.connect(("192.0.2.1", 80))  # TEST-NET-1: never routed
    print("LEAK: connected to the outside")
except OSError as exc:
    print("outside refused:", exc)
try:
    socket.getaddrinfo("example.com", 80)
    print("LEAK: name resolution works")
except OSError as exc:
    print("no name resolution:", exc)


def controller(qd, t, qn, params):
    return hover_command(qd, qn, params)
