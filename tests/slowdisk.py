"""A busy disk for the tests: the grader's staging (TMPDIR) on a filesystem whose every write
waits for a slow device.

    python tests/slowdisk.py DEVICE MOUNTPOINT -- COMMAND...

Needs root. Runs COMMAND in a private mount namespace where DEVICE (a loop device holding an
ext4 filesystem, which tests/test_busy_disk.py throttles with the block layer's own limit)
is mounted at MOUNTPOINT with `sync`, so that every write the sandboxed child makes in its
scratch blocks until the device took it, and TMPDIR names MOUNTPOINT.
"""
from __future__ import annotations

import os
import sys

import containerlike as C

_MS_SYNCHRONOUS = 16


def main(argv: list) -> int:
    if len(argv) < 4 or argv[2] != "--" or os.geteuid() != 0:
        print(__doc__, file=sys.stderr)
        return 2
    device, mountpoint, command = argv[0], argv[1], argv[3:]
    C.private_mount_namespace()
    C._mount(device, mountpoint, "ext4", _MS_SYNCHRONOUS)
    os.execvpe(command[0], command, dict(os.environ, TMPDIR=mountpoint))
    return 127


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
