"""A host with Java where Octave looks for it, for the tests: what Debian's default-jre-headless
makes (a plain `apt-get install octave` brings it), without changing this machine.

    python tests/javahost.py JAVA_HOME -- COMMAND...

Needs root. Runs COMMAND in a private mount namespace whose /usr/lib/jvm holds
default-java, a bind of JAVA_HOME (any Java runtime of this machine: its lib/server/libjvm.so
is what Octave loads), and nothing else: Octave then finds a Java virtual machine at
/usr/lib/jvm/default-java/lib/server/libjvm.so, its compiled-in default.
"""
from __future__ import annotations

import glob
import os
import sys

import containerlike as C

OCTAVE_JAVA_HOME = "/usr/lib/jvm/default-java"  # where Debian's Octave looks (its --with-java-homedir)


def java_homes() -> list:
    """Java runtimes of this machine that Octave could load: a home with lib/server/libjvm.so."""
    return sorted({os.path.realpath(os.path.dirname(os.path.dirname(os.path.dirname(lib))))
                   for lib in glob.glob("/usr/lib/jvm/*/lib/server/libjvm.so")})


def place_java(home: str, mode: int) -> None:
    """In this process's own mount namespace, /usr/lib/jvm becomes a tmpfs of mode holding
    default-java, a bind of home (kept open across the cover, which may hide it)."""
    fd = C._keep(home)
    C._tmpfs("/usr/lib/jvm", mode, "1m")
    os.mkdir(OCTAVE_JAVA_HOME, 0o755)
    C._bind(fd, OCTAVE_JAVA_HOME, readonly=True)
    os.close(fd)


def main(argv: list) -> int:
    if len(argv) < 3 or argv[1] != "--" or os.geteuid() != 0:
        print(__doc__, file=sys.stderr)
        return 2
    home, command = argv[0], argv[2:]
    C.private_mount_namespace()
    place_java(home, 0o755)  # as the package leaves it: readable by every uid
    os.execvp(command[0], command)
    return 127


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
