from hoverpd import hover_command
import os
import tempfile

# the working directory is the scratch in every layer set: a log, a folder, a temporary
# file (TMPDIR is the scratch too) moved into the folder, read back
with open("debug.log", "w") as f:
    f.write("start\n")
os.makedirs("out/runs", exist_ok=True)
with tempfile.NamedTemporaryFile("w", delete=False, suffix=".txt") as f:
    f.write("temporary\n")
    temporary = f.name
os.replace(temporary, "out/runs/kept.txt")
with open("out/runs/kept.txt") as f:
    kept = f.read()
if kept != "temporary\n" or not os.path.samefile(tempfile.gettempdir(), os.getcwd()):
    raise RuntimeError("the scratch did not keep what was written")


def controller(qd, t, qn, params):
    with open("debug.log", "a") as f:
        f.write(f"{t:.3f}\n")
    return hover_command(qd, qn, params)
