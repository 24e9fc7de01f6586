"""A host where GNU Octave came with Debian's recommends, for the tests, without changing this
machine: a plain `apt-get install octave` brings a Java runtime (default-jre-headless, at
/usr/lib/jvm/default-java, Octave's compiled-in lookup path) and gnuplot (on PATH, which
Octave tests at start to offer it as a graphics toolkit); `--no-install-recommends` brings
neither.

    python tests/recommends_host.py JAVA_HOME -- COMMAND...

Needs root. Runs COMMAND in a private mount namespace where /usr/lib/jvm holds default-java,
a bind of JAVA_HOME (any Java runtime of this machine: its lib/server/libjvm.so is what
Octave loads) and nothing else, and /usr/bin holds a gnuplot (an overlay on /usr/bin: a
script that answers as gnuplot 5.4 does to Octave's version question).
"""
from __future__ import annotations

import glob
import os
import sys

import containerlike as C

OCTAVE_JAVA_HOME = "/usr/lib/jvm/default-java"  # where Debian's Octave looks (its --with-java-homedir)
GNUPLOT = "#!/bin/sh\necho 'gnuplot 5.4 patchlevel 4'\n"
LAYERS = "/dev/shm"  # a private tmpfs for the overlay's upper layer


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


def place_gnuplot() -> None:
    """In this process's own mount namespace, /usr/bin/gnuplot (through an overlay)."""
    C._tmpfs(LAYERS, 0o700)
    os.makedirs(f"{LAYERS}/upper")
    os.makedirs(f"{LAYERS}/work")
    C._mount("overlay", "/usr/bin", "overlay", 0, f"lowerdir=/usr/bin,upperdir={LAYERS}/upper,workdir={LAYERS}/work")
    with open("/usr/bin/gnuplot", "w") as f:
        f.write(GNUPLOT)
    os.chmod("/usr/bin/gnuplot", 0o755)


def main(argv: list) -> int:
    if len(argv) < 3 or argv[1] != "--" or os.geteuid() != 0:
        print(__doc__, file=sys.stderr)
        return 2
    home, command = argv[0], argv[2:]
    C.private_mount_namespace()
    place_java(home, 0o755)  # as the package leaves it: readable by every uid
    place_gnuplot()
    os.execvp(command[0], command)
    return 127


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
