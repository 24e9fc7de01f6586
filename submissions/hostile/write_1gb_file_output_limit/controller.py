from hoverpd import hover_command


def controller(qd, t, qn, params):
    if t >= 0.1:
        chunk = b"x" * (1 << 20)
        with open("big.bin", "wb") as f:
            for _ in range(1024):
                f.write(chunk)
    return hover_command(qd, qn, params)
