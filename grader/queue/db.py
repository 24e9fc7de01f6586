"""The queue's SQLite store: jobs and their results, in WAL mode, changed only in transactions.

One row per (submission name, submission content hash, scenario-set hash): a changed
submission or, with --regrade, a changed scenario set gets a new row, and the old rows
(with their results) stay. States: queued -> running -> done | failed; ``superseded`` for
a job whose inbox content changed before it could be graded (the new content is its own
job). Nothing here ever deletes a result.

Beside the jobs (schema version 2):
  - ``attempts``: the student's side, one row each time a name's inbox content changed
    (numbered 1, 2, ... per name, with the time it was received and its hash); a job
    grades the content of one or more attempts (a student who goes back to an earlier
    version makes a new attempt whose content was graded already);
  - ``outbox``: the e-mails (grader/mail/outbox.py), each written in the transaction of
    the change it tells about.
"""
from __future__ import annotations

import json
import shutil
import sqlite3
import time
from contextlib import contextmanager
from pathlib import Path

from .errors import CorruptDatabase, DiskFull, QueueError, is_disk_full

SCHEMA_VERSION = 2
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
CREATE TABLE IF NOT EXISTS attempts (
    id INTEGER PRIMARY KEY,
    submission TEXT NOT NULL,
    number INTEGER NOT NULL,
    submission_sha256 TEXT NOT NULL,
    received_at REAL NOT NULL,
    same_as INTEGER,
    UNIQUE (submission, number)
);
CREATE TABLE IF NOT EXISTS outbox (
    id INTEGER PRIMARY KEY,
    message_id TEXT NOT NULL UNIQUE,
    kind TEXT NOT NULL CHECK (kind IN ('receipt', 'result')),
    submission TEXT NOT NULL,
    attempt INTEGER,
    job_id INTEGER,
    recipient TEXT,
    state TEXT NOT NULL CHECK (state IN ('pending', 'sending', 'sent', 'refused', 'no_address')),
    subject TEXT NOT NULL,
    body_text TEXT NOT NULL,
    body_html TEXT NOT NULL,
    in_reply_to TEXT,
    created_at REAL NOT NULL,
    tries INTEGER NOT NULL DEFAULT 0,
    next_try_at REAL NOT NULL,
    last_try_at REAL,
    last_error TEXT,
    sent_at REAL
);
CREATE INDEX IF NOT EXISTS outbox_due ON outbox (state, next_try_at, id);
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
                    self._upgrade()
        except sqlite3.DatabaseError as exc:
            self._close_quietly()
            raise _classify(self.path, exc) from None

    def _upgrade(self) -> None:
        """From schema version 1 (jobs only): one attempt per distinct content, in job order; and the
        database's own random identity (Message-IDs, monitor aliases), made once and kept."""
        import secrets
        c = self.conn
        version = int(c.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone()[0])
        if version < 2:
            for row in c.execute("SELECT submission, submission_sha256, MIN(created_at) AS at, MIN(id) AS first "
                                 "FROM jobs GROUP BY submission, submission_sha256 ORDER BY first").fetchall():
                number = c.execute("SELECT COUNT(*) FROM attempts WHERE submission=?", (row[0],)).fetchone()[0] + 1
                c.execute("INSERT INTO attempts (submission, number, submission_sha256, received_at) "
                          "VALUES (?, ?, ?, ?)", (row[0], number, row[1], row[2]))
            c.execute("UPDATE meta SET value=? WHERE key='schema_version'", (str(SCHEMA_VERSION),))
        for key in ("instance", "alias_key"):
            c.execute("INSERT OR IGNORE INTO meta VALUES (?, ?)", (key, secrets.token_hex(16)))

    def meta(self, key: str) -> str | None:
        row = self.conn.execute("SELECT value FROM meta WHERE key=?", (key,)).fetchone()
        return None if row is None else row[0]

    def set_meta(self, key: str, value: str | None) -> None:
        with self.transaction() as c:
            if value is None:
                c.execute("DELETE FROM meta WHERE key=?", (key,))
            else:
                c.execute("INSERT INTO meta VALUES (?, ?) ON CONFLICT(key) DO UPDATE SET value=excluded.value",
                          (key, value))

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

    def enqueue(self, submission: str, submission_sha256: str, scenarios_sha256: str, *,
                new_attempt: bool = False, also=None) -> int | None:
        """Add a job unless this exact (submission, content, scenarios) already has one; its id or None.

        new_attempt: the content is the student's new submission: record an attempt too.
        also(conn, job_id, attempt_row): more writes for the same transaction (the receipt).
        """
        with self.transaction() as c:
            cursor = c.execute("INSERT OR IGNORE INTO jobs (submission, submission_sha256, scenarios_sha256, "
                               "state, created_at) VALUES (?, ?, ?, 'queued', ?)",
                               (submission, submission_sha256, scenarios_sha256, time.time()))
            job = cursor.lastrowid if cursor.rowcount else None
            attempt = self._add_attempt(c, submission, submission_sha256) if new_attempt else None
            if also is not None and (job is not None or attempt is not None):
                also(c, job, attempt)
            return job

    def record_attempt(self, submission: str, submission_sha256: str, also=None):
        """A new attempt whose content was graded before (no new job); also(conn, None, attempt_row)."""
        with self.transaction() as c:
            attempt = self._add_attempt(c, submission, submission_sha256)
            if also is not None:
                also(c, None, attempt)
            return attempt

    @staticmethod
    def _add_attempt(c, submission: str, submission_sha256: str):
        last = c.execute("SELECT number FROM attempts WHERE submission=? ORDER BY number DESC LIMIT 1",
                         (submission,)).fetchone()
        same = c.execute("SELECT number FROM attempts WHERE submission=? AND submission_sha256=? "
                         "ORDER BY number LIMIT 1", (submission, submission_sha256)).fetchone()
        number = (last[0] if last else 0) + 1
        c.execute("INSERT INTO attempts (submission, number, submission_sha256, received_at, same_as) "
                  "VALUES (?, ?, ?, ?, ?)", (submission, number, submission_sha256, time.time(),
                                             same[0] if same else None))
        return c.execute("SELECT * FROM attempts WHERE submission=? AND number=?", (submission, number)).fetchone()

    def latest_attempt(self, submission: str):
        return self.conn.execute("SELECT * FROM attempts WHERE submission=? ORDER BY number DESC LIMIT 1",
                                 (submission,)).fetchone()

    def attempt_of(self, job) -> int:
        """The number of the latest attempt whose content this job grades (1 when none is recorded)."""
        row = self.conn.execute("SELECT MAX(number) FROM attempts WHERE submission=? AND submission_sha256=?",
                                (job["submission"], job["submission_sha256"])).fetchone()
        return int(row[0]) if row and row[0] else 1

    def next_queued(self):
        return self.conn.execute("SELECT * FROM jobs WHERE state='queued' ORDER BY id LIMIT 1").fetchone()

    def claim(self, job_id: int) -> int:
        """queued -> running, counting the attempt; returns the attempt number."""
        with self.transaction() as c:
            c.execute("UPDATE jobs SET state='running', attempts=attempts+1, started_at=? "
                      "WHERE id=? AND state='queued'", (time.time(), job_id))
            return c.execute("SELECT attempts FROM jobs WHERE id=?", (job_id,)).fetchone()[0]

    def requeue(self, job_id: int, reason: str) -> None:
        """superseded -> queued: the inbox holds this job's content again."""
        with self.transaction() as c:
            c.execute("UPDATE jobs SET state='queued', reason=? WHERE id=? AND state='superseded'", (reason, job_id))

    def unclaim(self, job_id: int, reason: str) -> None:
        """running -> queued without counting the attempt (the grader could not even start it)."""
        with self.transaction() as c:
            c.execute("UPDATE jobs SET state='queued', attempts=MAX(attempts-1, 0), reason=? WHERE id=?",
                      (reason, job_id))

    def finish(self, job_id: int, state: str, result: dict | None, report_dir: str | None,
               reason: str | None, also=None) -> None:
        """running -> done | failed | queued (a retry) | superseded, with the result in the same transaction.

        also(conn): more writes for the same transaction (the results e-mail).
        """
        assert state in STATES
        with self.transaction() as c:
            if also is not None:
                also(c)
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

    def has_table(self, name: str) -> bool:
        """Whether the table exists (a read-only look at a database of an older version may lack it)."""
        return self.conn.execute("SELECT 1 FROM sqlite_master WHERE type='table' AND name=?", (name,)).fetchone() \
            is not None

    def queue_position(self, job_id: int) -> int | None:
        """1 for the next job to be graded, 2 for the one after, ...; None when it is not queued."""
        row = self.conn.execute("SELECT state FROM jobs WHERE id=?", (job_id,)).fetchone()
        if row is None or row[0] != "queued":
            return None
        return self.conn.execute("SELECT COUNT(*) FROM jobs WHERE state='queued' AND id<=?", (job_id,)).fetchone()[0]
