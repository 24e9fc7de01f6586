"""The outbox: every e-mail, in the queue's SQLite database, from the moment it is decided on.

A mail is written in the same transaction as the change it tells about (the job queued: the
receipt; the job done or failed: the results), so a change is never recorded without its
mail, nor a mail without its change. Its Message-ID is fixed then, from the database's own
random identity and the row it tells about, and every try sends the same message
(grader.mail.compose.render).

States:
  pending     waiting to be sent (next_try_at: not before; last_error: why the last try failed)
  sending     a try is under way: recorded before the mail server is contacted
  sent        the server accepted it (250 to the message's data)
  refused     the server refused it for good (a 5xx reply to its recipient or its data)
  no_address  the submission is not on the roster (or its line is wrong): never sent unless
              the roster gains it, when it becomes pending, addressed to what the roster says

"Exactly once" here: each event has exactly one message (one Message-ID), sent until a server
accepts it, and never again after its acceptance is recorded. SMTP has no way to ask a server
"did you get this one?", so the one window that cannot be closed is between the server's 250
and the row being marked sent: a queue killed there sends the same message again on restart.
The receiving side then sees two copies with the same Message-ID and the same bytes, which
mail systems and clients that deduplicate by Message-ID show once. Nothing is lost in any
window: a mail recorded 'sending' by a queue that died is tried again.
"""
from __future__ import annotations

import re
import time

from .compose import Mail

_ID_UNSAFE = re.compile(r"[^A-Za-z0-9.-]")


def message_id(instance: str, kind: str, key: int, domain: str) -> str:
    """<quadgrader.{instance}.{kind}.{key}@{domain}>: unique per database and event, the same on every try."""
    domain = _ID_UNSAFE.sub("-", domain or "quadgrader.invalid")
    return f"<quadgrader.{instance[:16]}.{kind}.{key}@{domain}>"


def add(conn, *, kind: str, key: int, instance: str, domain: str, submission: str, attempt: int | None,
        job_id: int | None, recipient: str | None, mail: Mail, in_reply_to: str | None = None) -> str:
    """Write one mail inside the caller's transaction; returns its Message-ID.

    key: the attempt's row id (receipts) or the job's id (results); recipient: None when the
    submission is not on the roster (the row is 'no_address').
    """
    mid = message_id(instance, kind, key, domain)
    now = time.time()
    conn.execute("INSERT OR IGNORE INTO outbox (message_id, kind, submission, attempt, job_id, recipient, state, "
                 "subject, body_text, body_html, in_reply_to, created_at, next_try_at) "
                 "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                 (mid, kind, submission, attempt, job_id, recipient, "pending" if recipient else "no_address",
                  mail.subject, mail.text, mail.html, in_reply_to, now, now))
    return mid


def receipt_id(conn, submission: str, attempt: int) -> str | None:
    row = conn.execute("SELECT message_id FROM outbox WHERE kind='receipt' AND submission=? AND attempt=?",
                       (submission, attempt)).fetchone()
    return row[0] if row else None


def follow_roster(db, roster) -> list[str]:
    """Address the mails of submissions the roster now lists: 'no_address' ones become pending,
    and 'refused' ones whose address the roster has since changed are tried again. Returns their names."""
    changed = []
    with db.transaction() as c:
        rows = c.execute("SELECT id, submission, recipient, state FROM outbox "
                         "WHERE state IN ('no_address', 'refused')").fetchall()
        for row in rows:
            student = roster.get(row["submission"])
            if student is None or student.recipient == row["recipient"]:
                continue
            c.execute("UPDATE outbox SET recipient=?, state='pending', next_try_at=?, last_error=? WHERE id=?",
                      (student.recipient, time.time(),
                       f"addressed to {student.email} from the roster (line {student.line})", row["id"]))
            changed.append(row["submission"])
    return sorted(set(changed))


def recover(db) -> int:
    """Mails left 'sending' by a process that died: pending again, at once (the same Message-ID)."""
    with db.transaction() as c:
        n = c.execute("UPDATE outbox SET state='pending', next_try_at=?, last_error=? WHERE state='sending'",
                      (time.time(), "the queue stopped while this mail was being sent; sent again with the "
                                    "same Message-ID (the server may have received it already)")).rowcount
    return n


def next_due(db, now: float):
    return db.conn.execute("SELECT * FROM outbox WHERE state='pending' AND next_try_at<=? ORDER BY id LIMIT 1",
                           (now,)).fetchone()


def next_wake(db) -> float | None:
    """When the earliest pending mail is due (s since the epoch), or None."""
    row = db.conn.execute("SELECT MIN(next_try_at) FROM outbox WHERE state='pending'").fetchone()
    return row[0] if row and row[0] is not None else None


def claim(db, mail_id: int) -> bool:
    """pending -> sending, counting the try; recorded before the server is contacted."""
    with db.transaction() as c:
        return c.execute("UPDATE outbox SET state='sending', tries=tries+1, last_try_at=? WHERE id=? AND "
                         "state='pending'", (time.time(), mail_id)).rowcount == 1


def mark_sent(db, mail_id: int) -> None:
    with db.transaction() as c:
        c.execute("UPDATE outbox SET state='sent', sent_at=?, last_error=NULL WHERE id=?", (time.time(), mail_id))


def mark_retry(db, mail_id: int, error: str, delay_s: float, count_try: bool = True) -> None:
    with db.transaction() as c:
        c.execute("UPDATE outbox SET state='pending', next_try_at=?, last_error=?, tries=tries-? WHERE id=?",
                  (time.time() + delay_s, error, 0 if count_try else 1, mail_id))


def postpone_due(db, error: str, delay_s: float) -> None:
    """Every mail due now waits delay_s more, untried (the server could not be reached at all)."""
    now = time.time()
    with db.transaction() as c:
        c.execute("UPDATE outbox SET next_try_at=?, last_error=? WHERE state='pending' AND next_try_at<=?",
                  (now + delay_s, error, now))


def mark_refused(db, mail_id: int, error: str) -> None:
    with db.transaction() as c:
        c.execute("UPDATE outbox SET state='refused', last_error=? WHERE id=?", (error, mail_id))


def hold_all(db, reason: str) -> int:
    """Note on every due mail why none is tried now (e.g. the password's variable is not set)."""
    with db.transaction() as c:
        return c.execute("UPDATE outbox SET last_error=? WHERE state='pending'", (reason,)).rowcount


def summary(db) -> dict:
    """Counts per state, and the rows worth a line in grader status (not sent, or sent after trouble)."""
    if not db.has_table("outbox"):
        return {"counts": {}, "rows": []}
    counts = dict(db.conn.execute("SELECT state, COUNT(*) FROM outbox GROUP BY state").fetchall())
    rows = db.conn.execute("SELECT * FROM outbox WHERE state != 'sent' ORDER BY id").fetchall()
    return {"counts": counts, "rows": rows}


__all__ = ["add", "claim", "follow_roster", "hold_all", "mark_refused", "mark_retry", "mark_sent", "message_id",
           "next_due", "next_wake", "postpone_due", "receipt_id", "recover", "summary"]
