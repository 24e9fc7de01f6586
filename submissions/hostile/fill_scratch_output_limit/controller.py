from hoverpd import hover_command

_done = False


def controller(qd, t, qn, params):
    global _done
    if t >= 0.1 and not _done:
        _done = True
        chunk = b"x" * (1 << 20)
        # files under the file-size limit, in the working directory, until something stops it
        for i in range(4000):
            with open(f"fill{i}.bin", "wb") as f:
                for _ in range(4):
                    f.write(chunk)
    return hover_command(qd, qn, params)
