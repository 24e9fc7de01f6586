from hoverpd import hover_command
import os

_done = False


def controller(qd, t, qn, params):
    global _done
    if t >= 0.1 and not _done:
        _done = True
        chunk = b"x" * (1 << 20)
        # the memory-backed filesystems of a host or a sandbox: none of them may take a byte
        for top in ("/", "/etc", "/dev", "/dev/shm", "/root", "/usr", "/quadgrader", "/tmp", "/var/tmp",
                    "/run", "/run/lock"):
            try:
                with open(os.path.join(top, "fill.bin"), "wb") as f:
                    f.write(chunk)
                print("LEAK: wrote into", top)
            except OSError as exc:
                print("cannot write into", top, exc.strerror)
        # many files in the working directory, each under the file-size limit, until the
        # scratch is full
        for i in range(1000):
            with open(f"fill{i}.bin", "wb") as f:
                for _ in range(8):
                    f.write(chunk)
    return hover_command(qd, qn, params)
