"""The first step of every grading: copy the submission directory somewhere only the grader can write.

The student's directory is as hostile as the student's code, and the grader reads it with
its own privileges: a file may be a symbolic link to /dev/zero or to a file outside the
submission, a FIFO that blocks its reader for ever, a socket or a device node; the tree may
be huge, hold thousands of files or nest 200 levels deep; a name may not be UTF-8 or may
hold a newline; a file may be unreadable; and the directory may change while it is read,
so that what is hashed, what is flown and what the report shows differ. Hence
``snapshot_submission``: it copies regular files and directories only, within the
``SubmissionLimits`` (grader/sandbox/limits.py), skips what no grading needs
(``SKIPPED_NAMES``), and yields the copy; from then on the hash, the flights and the report
use the copy alone, and the sandbox binds the copy, not the original.

Every command that grades or otherwise reads a student's submission calls
``snapshot_submission`` first: grade, selftest, run (through ``grade_submission``), the
queue, Gradescope. A new one, such as calibrating scenarios against a class or comparing
submissions for similarity, should do the same and read only ``Snapshot.path``.

How one entry is read, so that nothing can be swapped in between its check and its read:
    1. its directory is listed through an open descriptor, never by path;
    2. its lstat decides: a symbolic link, FIFO, socket or device node is refused by
       name and never opened; a directory or a regular file goes on;
    3. it is opened relative to its directory's descriptor with O_NOFOLLOW (a symbolic
       link swapped in fails to open) and O_NONBLOCK (a FIFO swapped in cannot block);
    4. the fstat of what was opened must show the same kind and inode as the lstat:
       anything else was swapped in between, and is refused;
    5. a file is read in chunks, never past one byte over its limit, whatever its size
       claimed (a file that grows while it is copied is caught too).

A hard link is a regular file and is copied: the kernel's protected_hardlinks (on by
default) lets a student link only files they own or may read and write.
"""
from __future__ import annotations

import errno
import fnmatch
import hashlib
import os
import shutil
import stat
import tempfile
import unicodedata
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterator

from ..sandbox.limits import SubmissionLimits

# Never copied, never opened, whatever they are (a .git that is a FIFO is skipped too);
# each skip is listed in the results' notes. What a course's submissions pick up on the way.
SKIPPED_NAMES = (
    "__pycache__", "*.pyc",                     # Python's caches (the sandbox writes none)
    ".git", ".hg", ".svn",                      # version control (a .git file in a worktree too)
    ".ipynb_checkpoints", ".pytest_cache", ".mypy_cache", ".ruff_cache",
    ".idea", ".vscode",                         # editor settings
    "*~", ".*.swp", ".*.swo", "#*#", ".#*",     # editor backups, swap files, Emacs autosaves and locks
    ".DS_Store", "._*", "__MACOSX", "Icon\r",   # macOS Finder, AppleDouble, zip resource forks, folder icons
    "Thumbs.db", "desktop.ini",                 # Windows Explorer
)

# A seam for tests: called as hook(source, relative path as bytes) after an entry's lstat
# and before its open, so that a test can swap the entry deterministically (no race).
BEFORE_OPEN_HOOK: Callable[[Path, bytes], None] | None = None

PROBLEMS_LISTED = 20    # refusals named one by one; more are counted
SKIPS_LISTED = 10       # skipped entries named in the note; more are counted
_CHUNK = 1 << 16        # bytes read at a time: memory stays bounded whatever the file
_SHOWN_CHARS = 160      # a path longer than this is shown with its middle cut out
_OPEN_DIR = os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC
_OPEN_FILE = os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_NOCTTY | os.O_CLOEXEC
_CREATE_FILE = os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW | os.O_CLOEXEC
_STAGING_PREFIX = "quadgrader-snapshot-"
# The open of an entry failed because it is no longer what its lstat said it was.
_SWAPPED = (errno.ELOOP, errno.ENOTDIR, errno.EISDIR, errno.ENXIO, errno.ENODEV, errno.ENOENT,
            errno.EWOULDBLOCK)
_NO_PERMISSION = (errno.EACCES, errno.EPERM)


@dataclass
class Snapshot:
    """One submission directory, copied (or, from ``fingerprint_submission``, only read).

    source: the directory as given; name: the submission's name in reports;
    path: the copy (None for a fingerprint); sha256: hex, over every file copied (below);
    files, bytes: how many files were copied and their total size, bytes;
    problems: one sentence per refusal (empty: the snapshot is valid);
    skipped: the entries left out (shown escaped; a directory ends with '/').

    The sha256 covers, in the order of their relative paths' bytes, every file copied:
    the path's length (8 bytes, little-endian), the path, the size (8 bytes) and the
    SHA-256 of the content; then, for a refused submission, each refusal's sentence, so
    that fixing what was refused gives a new hash. Skipped entries are not part of it.
    """

    source: Path
    name: str
    path: Path | None
    sha256: str
    files: int = 0
    bytes: int = 0
    problems: list[str] = field(default_factory=list)
    skipped: list[str] = field(default_factory=list)

    @property
    def valid(self) -> bool:
        return not self.problems

    @property
    def refusal(self) -> str:
        """The sentence of the ``invalid_submission`` verdict ('' when valid)."""
        if not self.problems:
            return ""
        more = len(self.problems) - 1
        return ("the submission was refused before any of it ran: " + self.problems[0]
                + (f" (and {more} more problem{'s' if more > 1 else ''}, listed in the report)" if more else ""))

    @property
    def notes(self) -> list[str]:
        """Sentences for the results' ``notes``: what was skipped."""
        if not self.skipped:
            return []
        shown = ", ".join(self.skipped[:SKIPS_LISTED])
        extra = len(self.skipped) - SKIPS_LISTED
        if extra > 0:
            shown += f" and {extra} more"
        n = len(self.skipped)
        return [f"skipped {n} entr{'y' if n == 1 else 'ies'} that no grading needs (caches, version "
                f"control, editor and system files), so they were neither copied nor graded: {shown}"]


def shown(raw: bytes) -> str:
    """A path (bytes) as a report may show it, unambiguously and on one line: quoted, UTF-8
    where it is, each byte that is not as \\xNN, control and invisible formatting characters
    escaped, a backslash doubled; a very long path keeps its head and its tail."""
    out = []
    for ch in raw.decode("utf-8", "surrogateescape"):
        code = ord(ch)
        if 0xDC80 <= code <= 0xDCFF:  # a byte that is not UTF-8, kept by surrogateescape
            out.append(f"\\x{code - 0xDC00:02x}")
        elif ch == "\\":
            out.append("\\\\")
        elif ch in _NAMED_ESCAPES:
            out.append(_NAMED_ESCAPES[ch])
        elif unicodedata.category(ch) in ("Cc", "Cf", "Zl", "Zp", "Cs"):
            out.append(f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}")
        else:
            out.append(ch)
    text = "".join(out)
    if len(text) > _SHOWN_CHARS:
        half = _SHOWN_CHARS // 2 - 1
        text = text[:half] + "…" + text[-half:]
    return f"'{text}'"


_NAMED_ESCAPES = {"\n": "\\n", "\t": "\\t", "\r": "\\r", "'": "\\'"}


def _mib(n: int) -> str:
    return f"{n / (1 << 20):.1f} MiB"


def _kind(mode: int) -> str:
    return {stat.S_IFLNK: "a symbolic link", stat.S_IFIFO: "a named pipe (FIFO)",
            stat.S_IFSOCK: "a socket", stat.S_IFCHR: "a character device node",
            stat.S_IFBLK: "a block device node", stat.S_IFDIR: "a directory",
            stat.S_IFREG: "a regular file"}.get(stat.S_IFMT(mode), f"a special file (type {stat.S_IFMT(mode):#o})")


def is_skipped(name: str) -> bool:
    """Whether an entry of this name is left out of every snapshot (SKIPPED_NAMES)."""
    return any(fnmatch.fnmatchcase(name, pattern) for pattern in SKIPPED_NAMES)


class _Stop(Exception):
    """A limit on the whole submission was reached: the walk ends here."""


class _Walk:
    """One walk over a submission: the checks, the copy (when out_fd is given), the digests."""

    def __init__(self, source: Path, limits: SubmissionLimits):
        self.source = source
        self.limits = limits
        self.entries = 0
        self.files = 0
        self.bytes = 0
        self.problems: list[str] = []
        self.unlisted = 0
        self.skipped: list[str] = []
        self.digests: list[tuple[bytes, int, bytes]] = []
        self.contents: dict[bytes, bytes] | None = None  # rel -> bytes of every file digested, when kept

    def refuse(self, sentence: str) -> None:
        if len(self.problems) < PROBLEMS_LISTED:
            self.problems.append(sentence)
        else:
            self.unlisted += 1

    def final_problems(self) -> list[str]:
        if self.unlisted:
            return self.problems + [f"{self.unlisted} more entr{'y' if self.unlisted == 1 else 'ies'} "
                                    "refused for the same kinds of reasons"]
        return list(self.problems)

    def sha256(self, problems: list[str]) -> str:
        digest = hashlib.sha256()
        for rel, size, content in sorted(self.digests):
            digest.update(len(rel).to_bytes(8, "little") + rel + size.to_bytes(8, "little") + content)
        for sentence in problems:
            digest.update(b"refused\0" + sentence.encode("utf-8") + b"\n")
        return digest.hexdigest()

    # --- directories ---------------------------------------------------------------------
    def directory(self, fd: int, out_fd: int | None, rel: bytes, depth: int) -> None:
        for raw in self._list(fd, rel):
            self.entry(fd, out_fd, raw, rel + b"/" + raw if rel else raw, depth)

    def _list(self, fd: int, rel: bytes) -> list[bytes]:
        names = []
        with os.scandir(fd) as listing:
            for entry in listing:
                self.entries += 1
                if self.entries > self.limits.max_files:
                    where = f"while listing {shown(rel)}" if rel else "in its top directory"
                    self.refuse(f"the submission holds more than {self.limits.max_files} files and directories "
                                f"(counted {where}), over the limit of {self.limits.max_files} (max_files); "
                                "submit only the files the assignment asks for")
                    raise _Stop
                names.append(os.fsencode(entry.name))
        return sorted(names)

    def entry(self, fd: int, out_fd: int | None, raw: bytes, rel: bytes, depth: int) -> None:
        name_text = os.fsdecode(raw)
        if is_skipped(name_text):
            try:  # an lstat only, to show a directory as one; the entry is never opened
                is_dir = stat.S_ISDIR(os.stat(raw, dir_fd=fd, follow_symlinks=False).st_mode)
            except OSError:
                is_dir = False
            self.skipped.append(shown(rel)[1:-1] + ("/" if is_dir else ""))
            return
        try:
            raw.decode("utf-8")
        except UnicodeDecodeError:
            self.refuse(f"the name {shown(rel)} is not valid UTF-8 (shown with \\x escapes); rename it "
                        "using letters, digits, '_', '-' and '.'")
            return
        if any(unicodedata.category(c) == "Cc" for c in name_text):
            self.refuse(f"the name {shown(rel)} holds a control character (a newline, tab or the like); "
                        "rename it using letters, digits, '_', '-' and '.'")
            return
        try:
            st = os.stat(raw, dir_fd=fd, follow_symlinks=False)
        except FileNotFoundError:
            self.refuse(f"{shown(rel)} disappeared while the submission was being copied; grade it again "
                        "once nothing writes to it")
            return
        mode = st.st_mode
        if stat.S_ISDIR(mode):
            self.subdirectory(fd, out_fd, raw, rel, st, depth + 1)
        elif stat.S_ISREG(mode):
            self.file(fd, out_fd, raw, rel, st)
        elif stat.S_ISLNK(mode):
            try:
                target = f" (to {shown(os.readlink(raw, dir_fd=fd))})"
            except OSError:
                target = ""
            self.refuse(f"{shown(rel)} is a symbolic link{target}; the grader copies only regular files "
                        "and directories: put the file itself in the submission")
        else:
            self.refuse(f"{shown(rel)} is {_kind(mode)}, not a regular file; the grader copies only regular "
                        "files and directories: remove it")

    def _hook(self, rel: bytes) -> None:
        if BEFORE_OPEN_HOOK is not None:
            BEFORE_OPEN_HOOK(self.source, rel)

    def _open_failed(self, fd: int, raw: bytes, rel: bytes, was: str, exc: OSError) -> None:
        """An entry that passed its lstat would not open: swapped, gone, or unreadable."""
        if exc.errno in _NO_PERMISSION:
            self.refuse(f"{shown(rel)} cannot be read by the grader (permission denied); make it readable "
                        "(chmod a+r, and a+x for a directory)")
        elif exc.errno in _SWAPPED:
            try:
                now = _kind(os.stat(raw, dir_fd=fd, follow_symlinks=False).st_mode)
            except OSError:
                now = "gone"
            self.refuse(f"{shown(rel)} changed while the submission was being copied (it was {was}, then "
                        f"{now}); the grader copies only regular files and directories: grade it again once "
                        "nothing writes to it")
        else:
            raise exc  # e.g. EIO, EMFILE: the grader's own trouble, not the student's

    def _same(self, rel: bytes, st: os.stat_result, now: os.stat_result, was: str) -> bool:
        if stat.S_IFMT(now.st_mode) == stat.S_IFMT(st.st_mode) and \
                (now.st_dev, now.st_ino) == (st.st_dev, st.st_ino):
            return True
        self.refuse(f"{shown(rel)} changed while the submission was being copied (it was {was}, then "
                    f"{_kind(now.st_mode)}); grade it again once nothing writes to it")
        return False

    def _open_checked(self, fd: int, raw: bytes, rel: bytes, st, flags: int, was: str) -> int | None:
        """Open the entry its lstat st described; the descriptor, or None (refused) when the
        open fails or what opened is not what was looked at."""
        self._hook(rel)
        try:
            opened = os.open(raw, flags, dir_fd=fd)
        except OSError as exc:
            self._open_failed(fd, raw, rel, was, exc)
            return None
        if self._same(rel, st, os.fstat(opened), was):
            return opened
        os.close(opened)
        return None

    def subdirectory(self, fd: int, out_fd: int | None, raw: bytes, rel: bytes, st, depth: int) -> None:
        if depth > self.limits.max_depth:
            self.refuse(f"{shown(rel)} is {depth} directory levels deep, over the limit of "
                        f"{self.limits.max_depth} (max_depth); flatten the submission")
            raise _Stop
        sub = self._open_checked(fd, raw, rel, st, _OPEN_DIR, "a directory")
        if sub is None:
            return
        try:
            out_sub = None
            if out_fd is not None:
                os.mkdir(raw, 0o755, dir_fd=out_fd)
                out_sub = os.open(raw, _OPEN_DIR, dir_fd=out_fd)
                os.fchmod(out_sub, 0o755)  # whatever the umask: the sandbox's uid must read it
            try:
                self.directory(sub, out_sub, rel, depth)
            finally:
                if out_sub is not None:
                    os.close(out_sub)
        finally:
            os.close(sub)

    # --- files ---------------------------------------------------------------------------
    def _too_big(self, rel: bytes, size: int, grew: bool = False) -> None:
        limit = f"the limit of {self.limits.max_file_mb} MiB for one file (max_file_mb)"
        what = f"grew past {limit} while it was being copied" if grew else f"is {_mib(size)}, over {limit}"
        self.refuse(f"{shown(rel)} {what}; leave large data out of the submission")

    def _over_total(self, rel: bytes) -> None:
        self.refuse(f"the submission's files add up to more than {self.limits.max_total_mb} MiB (the limit, "
                    f"max_total_mb, was reached at {shown(rel)}); leave large data out of the submission")
        raise _Stop

    def file(self, fd: int, out_fd: int | None, raw: bytes, rel: bytes, st) -> None:
        limits = self.limits
        if not st.st_mode & 0o444:
            # refused whoever grades: root could read it, the student's own selftest could not
            self.refuse(f"{shown(rel)} cannot be read: its permissions ({stat.filemode(st.st_mode)}) let no "
                        "one read it; make it readable (chmod a+r)")
            return
        if st.st_size > limits.max_file_bytes:
            self._too_big(rel, st.st_size)
            return
        if self.bytes + st.st_size > limits.max_total_bytes:
            self._over_total(rel)
        src = self._open_checked(fd, raw, rel, st, _OPEN_FILE, "a regular file")
        if src is None:
            return
        out = None
        kept: list[bytes] | None = [] if self.contents is not None else None
        try:
            if out_fd is not None:
                out = os.open(raw, _CREATE_FILE, 0o644, dir_fd=out_fd)
                os.fchmod(out, 0o644)  # whatever the umask or the original's mode
            digest = hashlib.sha256()
            size = 0
            while True:
                chunk = os.read(src, min(_CHUNK, limits.max_file_bytes + 1 - size))
                if not chunk:
                    break
                size += len(chunk)
                if size > limits.max_file_bytes:
                    self._too_big(rel, size, grew=True)
                    return
                if self.bytes + size > limits.max_total_bytes:
                    self._over_total(rel)
                digest.update(chunk)
                if kept is not None:
                    kept.append(chunk)
                if out is not None:
                    view = memoryview(chunk)
                    while view:
                        view = view[os.write(out, view):]
            self.files += 1
            self.bytes += size
            self.digests.append((rel, size, digest.digest()))
            if kept is not None:
                self.contents[rel] = b"".join(kept)
        finally:
            os.close(src)
            if out is not None:
                os.close(out)


def _walk(source: Path, limits: SubmissionLimits, out_fd: int | None, keep: bool = False) -> _Walk:
    walk = _Walk(source, limits)
    if keep:
        walk.contents = {}
    try:
        root = os.open(source, _OPEN_DIR)
    except OSError as exc:
        if exc.errno in (errno.ELOOP, errno.ENOTDIR) and os.path.islink(source):
            try:
                target = f" (to {shown(os.fsencode(os.readlink(source)))})"
            except OSError:
                target = ""
            walk.refuse(f"the submission directory is a symbolic link{target}; the grader copies only real "
                        "directories: submit the directory itself")
        elif exc.errno in _NO_PERMISSION:
            walk.refuse("the submission directory cannot be read by the grader (permission denied); make it "
                        "readable (chmod a+rx)")
        elif exc.errno in (errno.ENOENT, errno.ENOTDIR):
            walk.refuse(f"the submission directory is gone or is not a directory ({exc.strerror})")
        else:
            raise
        return walk
    try:
        walk.directory(root, out_fd, b"", 0)
    except _Stop:
        pass
    finally:
        os.close(root)
    return walk


def fingerprint_submission(source: Path, *, limits: SubmissionLimits | None = None) -> Snapshot:
    """The same walk as ``snapshot_submission``, reading without copying: the same sha256 and
    problems. For the queue's inbox scan, which must not copy every submission every poll."""
    source = Path(source)
    walk = _walk(source, limits or SubmissionLimits(), None)
    problems = walk.final_problems()
    return Snapshot(source=source, name=_name_of(source), path=None, sha256=walk.sha256(problems),
                    files=walk.files, bytes=walk.bytes, problems=problems, skipped=walk.skipped)


def read_submission(source: Path, *, limits: SubmissionLimits | None = None,
                    name: str | None = None) -> tuple[Snapshot, dict[bytes, bytes]]:
    """The same walk as ``snapshot_submission``, keeping the files in memory instead of copying them.

    For a coordinator that sends the submission to another machine (grader.distributed): the
    hash and the contents come from the same reads, so what is sent is what was hashed, and
    nothing is written to this machine's disk. Outputs: the Snapshot (path None) and
    {relative path, bytes: content} of every file its sha256 covers.
    """
    source = Path(source)
    walk = _walk(source, limits or SubmissionLimits(), None, keep=True)
    problems = walk.final_problems()
    snap = Snapshot(source=source, name=name or _name_of(source), path=None, sha256=walk.sha256(problems),
                    files=walk.files, bytes=walk.bytes, problems=problems, skipped=walk.skipped)
    return snap, dict(walk.contents or {})


def tree_sha256(source: Path, problems: list[str]) -> str:
    """``Snapshot.sha256`` of the files under ``source`` with the given refusals: how a copy
    rebuilt elsewhere (a distributed worker's, grader.distributed.payload) is checked
    against the snapshot it was made from."""
    return _walk(Path(source), SubmissionLimits(), None).sha256(list(problems))


def _name_of(source: Path) -> str:
    return Path(os.path.abspath(source)).name or "submission"


def staging_root_mode() -> int:
    """The staging root's mode: 0700, or 0711 when the grader runs as root.

    As root the sandboxed child runs as another uid (policy.py's slot uids); where it reads
    the copy by its path (Landlock, without namespaces) it must pass through the staging
    root, so others may traverse it (x) but never list it (no r): the copy sits below a
    random 128-bit name that only the grader knows. Where the image's permissions are the
    boundary (the container set, which copies the submission into each run's staging) no
    other uid enters it at all: its probe denies by default what the child may not read.
    """
    if os.geteuid() != 0:
        return 0o700
    from ..sandbox import permissions_are_the_boundary
    return 0o700 if permissions_are_the_boundary() else 0o711


@contextmanager
def snapshot_submission(source: Path, *, limits: SubmissionLimits | None = None,
                        name: str | None = None) -> Iterator[Snapshot]:
    """Copy the submission directory ``source`` into a private staging directory; yield the Snapshot.

    Inputs: source, the student's directory (not followed if it is itself a symbolic
    link); limits, SubmissionLimits (default: the course defaults); name, the name the
    copy and the reports carry (default: source's own name).
    Yields: a Snapshot whose ``path`` is ``<staging>/<random>/<name>``, a tree of
    directories (0755) and regular files (0644) that nobody but the grader can change and
    the sandbox's uid can read. When ``problems`` is not empty the copy is partial and
    must not be graded: the verdict is ``invalid_submission`` with ``refusal``.
    The staging directory is removed on leaving the block, whatever happened in it.
    Raises OSError only for the grader's own trouble (a full disk, an I/O error).
    """
    import secrets
    source = Path(source)
    name = name or _name_of(source)
    base = Path(tempfile.gettempdir())
    sweep_stale_staging(base)
    staging = Path(tempfile.mkdtemp(prefix=f"{_STAGING_PREFIX}{os.getpid()}-", dir=base))
    try:
        os.chmod(staging, staging_root_mode())
        hidden = staging / secrets.token_hex(16)
        hidden.mkdir()
        os.chmod(hidden, staging_root_mode())
        copy = hidden / name
        copy.mkdir()
        os.chmod(copy, 0o755)
        out_fd = os.open(copy, _OPEN_DIR)
        try:
            walk = _walk(source, limits or SubmissionLimits(), out_fd)
        finally:
            os.close(out_fd)
        problems = walk.final_problems()
        yield Snapshot(source=source, name=name, path=copy, sha256=walk.sha256(problems), files=walk.files,
                       bytes=walk.bytes, problems=problems, skipped=walk.skipped)
    finally:
        shutil.rmtree(staging, ignore_errors=True)


def sweep_stale_staging(base: Path) -> list[Path]:
    """Remove staging directories left by grader processes that no longer exist.

    A grading worker stopped with SIGKILL (its wall budget ran out) cannot clean up; the
    next snapshot on the host does. Only directories of this uid, named with the prefix
    and the pid of a process that is gone, are removed. Outputs: what was removed.
    """
    removed = []
    try:
        entries = list(os.scandir(base))
    except OSError:
        return removed
    for entry in entries:
        if not entry.name.startswith(_STAGING_PREFIX):
            continue
        pid_text = entry.name[len(_STAGING_PREFIX):].split("-", 1)[0]
        if not pid_text.isdigit() or _alive(int(pid_text)):
            continue
        try:
            st = entry.stat(follow_symlinks=False)
        except OSError:
            continue
        if stat.S_ISDIR(st.st_mode) and st.st_uid == os.geteuid():
            shutil.rmtree(entry.path, ignore_errors=True)
            removed.append(Path(entry.path))
    return removed


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


__all__ = ["Snapshot", "snapshot_submission", "fingerprint_submission", "read_submission", "tree_sha256", "SKIPPED_NAMES", "is_skipped",
           "shown", "sweep_stale_staging"]
