"""The queue's SQLite store: jobs and their results, in WAL mode, changed only in transactions.

One row per (submission name, submission content hash, scenario-set hash): a changed
submission or, with --regrade, a changed scenario set gets a new row, and the old rows
(with their results) stay. States: queued -> running -> done | failed; ``superseded`` for
a job whose inbox content changed before it could be graded (the new content is its own
job). Nothing here ever deletes a result.
"""
from __future__ import annotations

import json
import shutil
import sqlite3
import time
from contextlib import contextmanager
from pathlib import Path

from .errors import CorruptDatabase, DiskFull, QueueError, is_disk_full

SCHEMA_VERSION = 1
STATES = ("queued", "running", "done", "failed", "superseded")
_HEADER = b"SQLite format 3\x00"

_SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS jobs (
    id INTEGER PRIMARY KEY,
    submission TEXT NOT NULL,
    submission_sha256 TEXT NOT NULL,
    scenarios_sha256 TEXT NOT NULL,
    state TEXT NOT NULL CHECK (state IN ('queued', 'running', 'done', 'failed', 'superseded')),
    attempts INTEGER NOT NULL DEFAULT 0,
    reason TEXT,
    score REAL,
    max_score REAL,
    passed INTEGER,
    results_json TEXT,
    report_dir TEXT,
    created_at REAL NOT NULL,
    started_at REAL,
    finished_at REAL,
    UNIQUE (submission, submission_sha256, scenarios_sha256)
);
CREATE INDEX IF NOT EXISTS jobs_by_state ON jobs (state, id);
CREATE TABLE IF NOT EXISTS inbox (
    submission TEXT PRIMARY KEY,
    status TEXT NOT NULL,
    detail TEXT,
    seen_at REAL NOT NULL
);
"""


def _check_header(path: Path) -> None:
    if path.exists() and path.stat().st_size > 0:
        with open(path, "rb") as handle:
            if handle.read(16) != _HEADER:
                raise CorruptDatabase(_corrupt_message(path, "it does not start with the SQLite header"))


def _corrupt_message(path: Path, why: str) -> str:
    return (f"{path} is not a readable SQLite database ({why}). It has been left untouched, so "
            "nothing recorded in it is lost. Move it aside and let the queue start a new one, or "
            "pass --db with another file; to try to recover it: sqlite3 FILE .recover")


def _classify(path: Path, exc: sqlite3.DatabaseError) -> Exception:
    """Corruption, a full disk, or another I/O failure: each its own message."""
    name = getattr(exc, "sqlite_errorname", "")
    if name in ("SQLITE_NOTADB", "SQLITE_CORRUPT") or "malformed" in str(exc) or "not a database" in str(exc):
        return CorruptDatabase(_corrupt_message(path, str(exc)))
    try:
        free = shutil.disk_usage(path.parent).free
    except OSError:
        free = None
    if is_disk_full(exc) or (free is not None and free < 1_000_000):
        return DiskFull(f"the disk holding {path} is full ({exc}); free some space and run again "
                        "(nothing recorded was lost)")
    return QueueError(f"{path}: SQLite could not open it ({exc}); check the file's permissions and the "
                      "disk, then run again (the file was not changed)")


class QueueDB:
    """The jobs table and its transitions.

    Inputs: path, the SQLite file (created if missing); readonly, open for status only.
    Raises CorruptDatabase (file untouched) or DiskFull.
    """

    def __init__(self, path: Path, *, readonly: bool = False):
        self.path = Path(path)
        _check_header(self.path)
        try:
            if readonly:
                if not self.path.exists():
                    raise CorruptDatabase(f"{self.path} does not exist: no queue has run with this --db yet")
                self.conn = sqlite3.connect(f"file:{self.path}?mode=ro", uri=True, timeout=10,
                                            isolation_level=None)
            else:
                self.path.parent.mkdir(parents=True, exist_ok=True)
                self.conn = sqlite3.connect(self.path, timeout=10, isolation_level=None)
            self.conn.row_factory = sqlite3.Row
            check = self.conn.execute("PRAGMA quick_check").fetchone()[0]
            if check != "ok":
                raise CorruptDatabase(_corrupt_message(self.path, f"integrity check: {check}"))
            if not readonly:
                self.conn.execute("PRAGMA journal_mode=WAL")
                self.conn.execute("PRAGMA synchronous=FULL")
                with self.transaction():
                    for statement in _SCHEMA.split(";"):
                        if statement.strip():
                            self.conn.execute(statement)
                    self.conn.execute("INSERT OR IGNORE INTO meta VALUES ('schema_version', ?)",
                                      (str(SCHEMA_VERSION),))
        except sqlite3.DatabaseError as exc:
            self._close_quietly()
            raise _classify(self.path, exc) from None

    def _close_quietly(self) -> None:
        try:
            self.conn.close()
        except (AttributeError, sqlite3.Error):
            pass

    def close(self) -> None:
        self.conn.close()

    @contextmanager
    def transaction(self):
        """BEGIN IMMEDIATE ... COMMIT; a failure rolls back and a full disk becomes DiskFull."""
        try:
            self.conn.execute("BEGIN IMMEDIATE")
            try:
                yield self.conn
            except BaseException:
                self.conn.execute("ROLLBACK")
                raise
            self.conn.execute("COMMIT")
        except sqlite3.OperationalError as exc:
            if is_disk_full(exc):
                raise DiskFull(f"the disk holding {self.path} is full ({exc}); the last change was not "
                               "recorded and will be redone; free some space and run again") from None
            raise

    # --- the transitions -------------------------------------------------------------
    def recover_interrupted(self, max_attempts: int) -> list[int]:
        """Jobs left 'running' by a queue that died: back to 'queued', or 'failed' past the bound."""
        with self.transaction() as c:
            rows = c.execute("SELECT id, attempts FROM jobs WHERE state = 'running'").fetchall()
            for row in rows:
                if row["attempts"] >= max_attempts:
                    c.execute("UPDATE jobs SET state='failed', finished_at=?, reason=? WHERE id=?",
                              (time.time(), f"the grader stopped {row['attempts']} times while grading "
                               "this submission; not retried again", row["id"]))
                else:
                    c.execute("UPDATE jobs SET state='queued', reason='the grader was interrupted; "
                              "graded again' WHERE id=?", (row["id"],))
        return [row["id"] for row in rows]

    def note_inbox(self, submission: str, status: str, detail: str | None) -> None:
        with self.transaction() as c:
            c.execute("INSERT INTO inbox VALUES (?, ?, ?, ?) ON CONFLICT(submission) DO UPDATE SET "
                      "status=excluded.status, detail=excluded.detail, seen_at=excluded.seen_at",
                      (submission, status, detail, time.time()))

    def latest_job(self, submission: str):
        return self.conn.execute("SELECT * FROM jobs WHERE submission=? ORDER BY id DESC LIMIT 1",
                                 (submission,)).fetchone()

    def find_job(self, submission: str, submission_sha256: str, scenarios_sha256: str):
        return self.conn.execute("SELECT * FROM jobs WHERE submission=? AND submission_sha256=? AND "
                                 "scenarios_sha256=?", (submission, submission_sha256, scenarios_sha256)
                                 ).fetchone()

    def enqueue(self, submission: str, submission_sha256: str, scenarios_sha256: str) -> int | None:
        """Add a job unless this exact (submission, content, scenarios) already has one; its id or None."""
        with self.transaction() as c:
            cursor = c.execute("INSERT OR IGNORE INTO jobs (submission, submission_sha256, scenarios_sha256, "
                               "state, created_at) VALUES (?, ?, ?, 'queued', ?)",
                               (submission, submission_sha256, scenarios_sha256, time.time()))
            return cursor.lastrowid if cursor.rowcount else None

    def next_queued(self):
        return self.conn.execute("SELECT * FROM jobs WHERE state='queued' ORDER BY id LIMIT 1").fetchone()

    def claim(self, job_id: int) -> int:
        """queued -> running, counting the attempt; returns the attempt number."""
        with self.transaction() as c:
            c.execute("UPDATE jobs SET state='running', attempts=attempts+1, started_at=? "
                      "WHERE id=? AND state='queued'", (time.time(), job_id))
            return c.execute("SELECT attempts FROM jobs WHERE id=?", (job_id,)).fetchone()[0]

    def unclaim(self, job_id: int, reason: str) -> None:
        """running -> queued without counting the attempt (the grader could not even start it)."""
        with self.transaction() as c:
            c.execute("UPDATE jobs SET state='queued', attempts=MAX(attempts-1, 0), reason=? WHERE id=?",
                      (reason, job_id))

    def finish(self, job_id: int, state: str, result: dict | None, report_dir: str | None,
               reason: str | None) -> None:
        """running -> done | failed | queued (a retry) | superseded, with the result in the same transaction."""
        assert state in STATES
        with self.transaction() as c:
            c.execute("UPDATE jobs SET state=?, reason=?, results_json=?, score=?, max_score=?, passed=?, "
                      "report_dir=?, finished_at=? WHERE id=?",
                      (state, reason, None if result is None else json.dumps(result, sort_keys=True),
                       None if result is None else result.get("score"),
                       None if result is None else result.get("max_score"),
                       None if result is None else int(bool(result.get("passed"))),
                       report_dir, time.time(), job_id))

    def counts(self) -> dict[str, int]:
        counts = {state: 0 for state in STATES}
        for row in self.conn.execute("SELECT state, COUNT(*) FROM jobs GROUP BY state"):
            counts[row[0]] = row[1]
        return counts

    def jobs(self) -> list:
        return self.conn.execute("SELECT * FROM jobs ORDER BY id").fetchall()

    def inbox_notes(self) -> list:
        return self.conn.execute("SELECT * FROM inbox ORDER BY submission").fetchall()
