"""The submission queue: an inbox directory graded once per content, recorded in SQLite."""
from __future__ import annotations

from .db import QueueDB
from .errors import CorruptDatabase, DiskFull, QueueBusy, QueueError
from .inbox import scan_inbox, scenarios_sha256
from .service import Queue, QueueConfig

__all__ = ["Queue", "QueueConfig", "QueueDB", "QueueError", "CorruptDatabase", "DiskFull", "QueueBusy",
           "scan_inbox", "scenarios_sha256"]
