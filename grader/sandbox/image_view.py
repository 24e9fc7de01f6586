"""What the container set's child may read of an image: deny by default (policy.py, "probe").

Standalone (standard library only): the startup probe's child loads it beside
container_probe.py to walk the image as the slot uid, and grader/sandbox/harden.py applies
it to an image (grader/gradescope/harden.sh).

A path is, by the most specific root above it (an allowed root inside a denied one wins
there, as numpy inside a package directory):
    allowed   the system's own trees and the runtime the child needs: may be read;
    ancestor  above an allowed root (/, the venv numpy lives in), or a passage (the
              directory the runs' stagings are made in): may be entered and listed, and
              what else it holds is judged on its own;
    denied    everything else: no file of it may be readable, and no directory of it may be
              entered or listed, unless it is empty.
"""
from __future__ import annotations

import os
import stat

ALLOWED, ANCESTOR, DENIED = "allowed", "ancestor", "denied"
_REPORTED = "reported"  # the walk's own: denied, below a directory it named already


def _under(path: str, root: str) -> bool:
    return path == root or path.startswith(root.rstrip("/") + "/")


class ImageView:
    """allowed, denied: absolute real paths (roots of trees); passages: directories the
    child must be able to enter though nothing allowed lies below them yet."""

    def __init__(self, allowed, denied, passages=()):
        self.allowed = sorted(set(allowed))
        self.denied = sorted(set(denied))
        self.passages = sorted(set(passages))

    def kind(self, path: str) -> str:
        """ALLOWED, ANCESTOR or DENIED: the longest root above path decides (denied on a tie)."""
        best = (-1, 0, DENIED)
        for root in self.allowed:
            if _under(path, root):
                best = max(best, (len(root), 0, ALLOWED))
        for root in self.denied:
            if _under(path, root):
                best = max(best, (len(root), 1, DENIED))
        if best[2] == DENIED and (path in self.passages or any(_under(root, path) and root != path
                                                               for root in (*self.allowed, *self.passages))):
            return ANCESTOR
        return best[2]


def exposures(view: ImageView, skip=(), most: int = 3_000_000, by_name=()) -> tuple:
    """Walk the whole filesystem with this process's rights. Outputs: (exposed, writable,
    entries, complete): exposed lists ("file" | "directory", path) for each denied file this
    uid can read and each denied directory it can enter or list (what lies below one is not
    named again); writable lists (kind, path) of every place it could write, wherever it
    is; complete is False when the walk stopped at most entries. by_name: entries of
    directories this uid may enter but not list (root lists them for it: they are
    reachable by name all the same)."""
    skip = set(skip)
    exposed, writable = [], []
    stack = [("/", None)]  # (directory, the kind all below it share, or None: judge each)
    if os.access("/", os.W_OK):
        writable.append(("directory", "/"))

    def shared_below(path: str, kind: str, reported: bool):
        """The kind every entry below directory path shares, when nothing else lies below it
        (REPORTED: denied, and named already as the directory that holds it)."""
        if kind == DENIED:
            return _REPORTED if reported else DENIED
        if kind == ALLOWED and not any(_under(d, path) and d != path for d in view.denied):
            return ALLOWED
        return None

    def visit(path: str, is_dir: bool, shared) -> None:
        if path in skip:
            return
        kind = view.kind(path) if shared is None else shared
        if is_dir:
            if os.access(path, os.W_OK):
                writable.append(("directory", path))
            named = kind == DENIED and _reachable(path)
            if named:
                exposed.append(("directory", path))
            stack.append((path, shared_below(path, DENIED if kind == _REPORTED else kind,
                                             named or kind == _REPORTED)))
            return
        st = None
        if kind == DENIED and os.access(path, os.R_OK):
            # the directory entry's type can be that of a file mounted over (as a container
            # binds /dev nodes or /etc/hosts): lstat sees the mounted one
            st = os.lstat(path)
            if stat.S_ISREG(st.st_mode) and st.st_size:  # (an empty file has nothing to read)
                exposed.append(("file", path))
        if not os.access(path, os.W_OK):
            return
        mode = (st or os.lstat(path)).st_mode
        if not stat.S_ISCHR(mode):
            writable.append(("file" if stat.S_ISREG(mode) else "socket" if stat.S_ISSOCK(mode)
                             else "pipe" if stat.S_ISFIFO(mode) else "block device", path))

    entries = 0
    for path in by_name:
        entries += 1
        try:
            st = os.lstat(path)
            if not stat.S_ISLNK(st.st_mode):
                visit(path, stat.S_ISDIR(st.st_mode), None)
        except OSError:
            continue
    while stack:
        top, shared = stack.pop()
        try:
            it = os.scandir(top)
        except OSError:
            continue  # not listable by this uid: what lies below comes by name, if at all
        with it:
            for entry in it:
                entries += 1
                if entries > most:
                    return _outermost(exposed), writable, entries, False
                try:
                    if entry.is_symlink():
                        continue  # a link is judged where it leads
                    if shared is not ALLOWED or entry.path in skip:
                        visit(entry.path, entry.is_dir(), shared)
                    elif entry.is_dir():  # the bulk of an image: only its write rights to check
                        if os.access(entry.path, os.W_OK):
                            writable.append(("directory", entry.path))
                        stack.append((entry.path, ALLOWED))
                    elif os.access(entry.path, os.W_OK):
                        visit(entry.path, False, ALLOWED)
                except OSError:
                    continue
    return _outermost(exposed), writable, entries, True


def _reachable(directory: str) -> bool:
    """Whether this uid can list directory and finds something, or can enter it (and so
    open what it holds by name; whether that is nothing, only root can tell)."""
    if os.access(directory, os.R_OK):
        try:
            return bool(os.listdir(directory))
        except OSError:
            pass
    return os.access(directory, os.X_OK)


def _outermost(exposed: list) -> list:
    """Each exposed path once: nothing below an exposed directory."""
    out, tops = [], []
    for kind, path in sorted(exposed, key=lambda e: e[1]):
        if any(_under(path, t) for t in tops):
            continue
        if kind == "directory":
            tops.append(path)
        out.append((kind, path))
    return out


def harden(view: ImageView, tops, act=os.chmod, skip=()) -> list:
    """Take every other uid's rights from what the child may not read below tops, and give
    it passage through the ancestors of what it may: the image then passes the probe's
    walk as far as modes go (ACLs and group rights are the image's own business). Allowed
    trees are walked only where a denied one lies below them. act(path, mode) applies a
    change (os.chmod, or a recorder for a dry run). Outputs: the (path, mode) changes."""
    changes, skip, stack = [], set(skip), list(tops)
    while stack:
        path = stack.pop()
        try:
            st = os.lstat(path)
        except OSError:
            continue
        if stat.S_ISLNK(st.st_mode) or path in skip:
            continue
        mode, kind = stat.S_IMODE(st.st_mode), view.kind(path)
        new = mode
        if kind == DENIED and (stat.S_ISDIR(st.st_mode) or stat.S_ISREG(st.st_mode)):
            new = mode & ~0o007  # and nothing below it is reachable any more
        elif kind == ANCESTOR and stat.S_ISDIR(st.st_mode):
            new = mode | 0o001  # the way to the runtime
        if new != mode:
            act(path, new)
            changes.append((path, new))
        if kind == DENIED or not stat.S_ISDIR(st.st_mode):
            continue
        if kind == ALLOWED and not any(_under(d, path) and d != path for d in view.denied):
            continue
        try:
            stack.extend(os.path.join(path, name) for name in sorted(os.listdir(path)))
        except OSError:
            continue
    return changes
