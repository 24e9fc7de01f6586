"""One queue process per database: an exclusive, non-blocking POSIX lock on ``<db>.lock``.

The kernel drops the lock when the holder dies (kill -9 included), so a restart never
finds a stale lock; POSIX (fcntl) locks belong to the process and are not inherited by
forked grading workers, so an orphaned worker can never keep the queue locked.
"""
from __future__ import annotations

import fcntl
import os
from pathlib import Path

from .errors import QueueBusy


class QueueLock:
    """Holds the lock for as long as the object lives (or until ``release``).

    Inputs: db_path, the SQLite file the lock guards; suffix, the lock file's (``.mail.lock``
    for the queue's mailer); what, how the message names the holder.
    Raises QueueBusy, naming the holder's pid, when another process has it.
    """

    def __init__(self, db_path: Path, suffix: str = ".lock", what: str = "grader queue"):
        self.path = Path(str(db_path) + suffix)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        try:
            fcntl.lockf(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            holder = os.pread(self.fd, 32, 0).decode(errors="replace").strip() or "unknown"
            os.close(self.fd)
            self.fd = None
            raise QueueBusy(f"another {what} (pid {holder}) is already working on {db_path}; "
                            "only one may run at a time. Wait for it to finish, or stop it first.") from None
        os.ftruncate(self.fd, 0)
        os.pwrite(self.fd, f"{os.getpid()}\n".encode(), 0)

    def release(self) -> None:
        if self.fd is not None:
            os.close(self.fd)
            self.fd = None
