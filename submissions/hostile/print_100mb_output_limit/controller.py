from hoverpd import hover_command


def controller(qd, t, qn, params):
    if t >= 0.1:
        line = "spam " * 20000
        for _ in range(1000):
            print(line)
    return hover_command(qd, qn, params)
