"""The measure of the child's scratch on the host's disk: scratch_cap, in every layer set.

A container's grader cannot mount a size-limited tmpfs, so that the cap means the same
everywhere the scratch is a directory of the run's staging in every layer set (bubblewrap
binds it in), and the grader measures it while it waits for the child
(grader/sandbox/child.py ends the run past the cap).
"""
from __future__ import annotations

import ctypes
import os
import struct

_libc = ctypes.CDLL(None, use_errno=True)


class ScratchWatch:
    """What a child without a size-limited tmpfs keeps on the host's disk: its scratch
    directory (blocks actually used, each inode once) and the deleted files it still
    holds open. Reading another uid's /proc/PID/fd needs CAP_SYS_PTRACE, which Docker
    does not give; without it only the scratch is measured (policy.py says what escapes).

    The grader measures when inotify says the scratch changed (at most every
    interval_s), and every BACKSTOP_S in any case (writes below a directory created
    faster than its watch was added, or into a deleted file, raise no event): a child
    that writes nothing costs the grader no wake-up beyond the backstop's.
    """

    BACKSTOP_S = 0.25
    _IN_MODIFY, _IN_CREATE, _IN_MOVED_TO, _IN_ISDIR = 0x2, 0x100, 0x80, 0x40000000
    # the child names the directories: never follow one of its links out of the scratch
    _IN_ONLYDIR, _IN_DONT_FOLLOW = 0x01000000, 0x02000000
    _IN_NONBLOCK, _IN_CLOEXEC = 0o4000, 0o2000000

    def __init__(self, root: str, pid: int, cap_bytes: int, max_entries: int, interval_s: float):
        self.root, self.pid, self.cap_bytes, self.max_entries = root, pid, cap_bytes, max_entries
        self.interval_s = interval_s  # s between measures while the scratch changes
        self.next_check = 0.0         # time.monotonic() of the earliest next measure
        self.next_backstop = 0.0
        self.dirty = True
        self.see_fds = True
        self._paths = {}  # inotify watch descriptor -> the directory it watches
        self.fd = _libc.inotify_init1(self._IN_NONBLOCK | self._IN_CLOEXEC)
        if self.fd < 0:
            self.fd = None  # no inotify: measured every interval_s instead
        else:
            self._watch(root)

    def _watch(self, path: str) -> None:
        wd = _libc.inotify_add_watch(self.fd, os.fsencode(path),
                                     self._IN_MODIFY | self._IN_CREATE | self._IN_MOVED_TO
                                     | self._IN_ONLYDIR | self._IN_DONT_FOLLOW)
        if wd >= 0:
            self._paths[wd] = path

    def read_events(self) -> None:
        """Drain inotify's events; watch each directory created in the scratch."""
        try:
            data = os.read(self.fd, 1 << 16)
        except BlockingIOError:
            return
        self.dirty = True
        at = 0
        while at + 16 <= len(data):
            wd, mask, _cookie, size = struct.unpack_from("iIII", data, at)
            name = data[at + 16:at + 16 + size].split(b"\0", 1)[0]
            at += 16 + size
            parent = self._paths.get(wd)
            if parent and mask & self._IN_ISDIR and mask & (self._IN_CREATE | self._IN_MOVED_TO) \
                    and len(self._paths) < self.max_entries:
                self._watch(os.path.join(parent, os.fsdecode(name)))

    def due(self, now: float) -> bool:
        return now >= self.next_backstop or (self.fd is None or self.dirty) and now >= self.next_check

    def wait_s(self, now: float) -> float:
        """How long the grader may sleep before the next measure is due, s."""
        soon = self.next_backstop
        if self.fd is None or self.dirty:
            soon = min(soon, self.next_check)
        return max(0.0, soon - now)

    def close(self) -> None:
        if self.fd is not None:
            os.close(self.fd)
            self.fd = None

    def over(self, now: float) -> str:
        """"" while within the cap, else what is over it (a phrase for the sentence)."""
        self.next_check = now + self.interval_s
        self.next_backstop = now + self.BACKSTOP_S
        self.dirty = False
        seen, used, entries, todo = set(), 0, 0, [self.root]
        while todo:
            try:
                it = os.scandir(todo.pop())
            except OSError:
                continue
            with it:
                for entry in it:
                    entries += 1
                    if entries > self.max_entries:
                        return f"more than {self.max_entries} files"
                    try:
                        st = entry.stat(follow_symlinks=False)
                    except OSError:
                        continue
                    if (st.st_dev, st.st_ino) not in seen:
                        seen.add((st.st_dev, st.st_ino))
                        used += st.st_blocks * 512
                    if entry.is_dir(follow_symlinks=False):
                        todo.append(entry.path)
        used += self._deleted_open_files(seen)
        if used > self.cap_bytes:
            return f"{used / (1 << 20):.0f} MiB"
        return ""

    def _deleted_open_files(self, seen: set) -> int:
        if not self.see_fds:
            return 0
        fd_dir = f"/proc/{self.pid}/fd"
        try:
            fds = os.listdir(fd_dir)
        except PermissionError:
            self.see_fds = False
            return 0
        except OSError:
            return 0
        used = 0
        for fd in fds:
            try:
                if not os.readlink(f"{fd_dir}/{fd}").endswith(" (deleted)"):
                    continue
                st = os.stat(f"{fd_dir}/{fd}")
            except OSError:
                continue
            if (st.st_dev, st.st_ino) not in seen:
                seen.add((st.st_dev, st.st_ino))
                used += st.st_blocks * 512
        return used
