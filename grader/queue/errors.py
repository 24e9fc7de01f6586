"""The queue's own failures, each with a sentence a person can act on."""
from __future__ import annotations

import errno
import sqlite3


class QueueError(Exception):
    """A failure that stops the queue with a clear message and an exit code."""

    exit_code = 3


class CorruptDatabase(QueueError):
    """The --db file is not a readable SQLite database; it is left exactly as it is."""

    exit_code = 2


class QueueBusy(QueueError):
    """Another queue process holds the database's lock."""

    exit_code = 2


class BrokerStopped(QueueError):
    """The broker cannot be used, or its workers refuse the queue's tasks (another grader version);
    the job being dispatched stays queued, with the sentence as its note in ``grader status``."""

    exit_code = 2


class DiskFull(QueueError):
    """No space left to record or write; the job being worked on stays queued."""

    exit_code = 3


def is_disk_full(exc: BaseException) -> bool:
    """True for ENOSPC/EDQUOT and for SQLite's 'database or disk is full'."""
    if isinstance(exc, OSError) and exc.errno in (errno.ENOSPC, errno.EDQUOT):
        return True
    return isinstance(exc, sqlite3.OperationalError) and "full" in str(exc).lower()
