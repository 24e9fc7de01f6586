"""The trusted start of an Octave child on hosts without namespaces: confine, then become octave-cli.

Octave has no way to apply Landlock or seccomp to itself, and once it runs, the
student's files are on its path. So this small Python program applies both layers
to its own process (they survive exec and can never be lifted), then executes
octave-cli in place of itself: the pid, the rlimits, the uid, the session and the
protocol descriptors stay the same, and no Octave code runs unconfined.

    python -s -S -B -P octave_launch.py OCTAVE_CLI FLAGS... START READ_FD WRITE_FD SUBMISSION SPECS... CONFINE

CONFINE is the JSON spec written by the grader (policy.py): read, write and execute
paths for Landlock, whether to apply each layer, and ``script``, the path of the
Octave start script (the argument before READ_FD, so this file can find the reply
descriptor to report a failure on). Everything before CONFINE is the Octave command
line, passed on unchanged.

The exec: octave-cli is opened before confinement and executed through that
descriptor (execveat with AT_EMPTY_PATH), the only exec the seccomp variant allows;
Landlock leaves the execute right to octave-cli and its ELF loader alone.
Standalone: standard library, ``confine.py`` and ``protocol.py`` beside it.
"""
import json
import os
import sys
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if p not in ("", HERE)]
sys.path.insert(0, HERE)
import confine  # noqa: E402  (a sibling file, on purpose)
import protocol as P  # noqa: E402


def main(argv):
    spec = json.loads(argv[-1])
    command = argv[1:-1]
    write_fd = int(command[command.index(spec["script"]) + 2])
    try:
        fd = os.open(command[0], os.O_RDONLY | os.O_CLOEXEC)
        if spec.get("landlock"):
            confine.apply_landlock(spec["read"], spec["write"], spec["execute"])
        if spec.get("seccomp"):
            confine.apply_seccomp(exec_fd=fd)
        os.execve(fd, command, dict(os.environ))  # fexecve: execveat(fd, "", ..., AT_EMPTY_PATH)
    except OSError:
        traceback.print_exc()
        os.write(write_fd, P.encode(0, P.ERROR, P.ERR_CONFINE))
        return 1
    return 1  # not reached: execve does not return


if __name__ == "__main__":
    sys.exit(main(sys.argv))
