"""Every attempt of every submission name, and which one counts: the last or the best.

An attempt is the student's: each time a name's inbox content changed, with the time it
was received and its hash (the ``attempts`` table). Its grade is that of the latest job that
graded its content and finished (``done``); a job that only ``failed`` (the grader's fault)
is shown when no finished one exists, never in place of one.

    last: the most recent attempt that has a grade
    best: the attempt with the highest score (ties: the most recent of them)
"""
from __future__ import annotations

import json
from dataclasses import dataclass

CHOICES = ("last", "best")


@dataclass
class Attempt:
    """One attempt: number (1, 2, ...), received_at (s since the epoch), sha256, same_as (an
    earlier attempt with identical content); state: its content's latest job's (queued, running,
    done, failed, superseded, or None), job_id that job; score, max_score, passed, report_dir
    (relative to the queue's OUT), graded_job_id: of the latest job that finished (done), if any."""

    submission: str
    number: int
    received_at: float
    sha256: str
    same_as: int | None
    state: str | None = None
    score: float | None = None
    max_score: float | None = None
    passed: bool | None = None
    job_id: int | None = None
    report_dir: str | None = None
    graded_job_id: int | None = None


def attempts(db, submission: str | None = None) -> dict[str, list[Attempt]]:
    """name -> its attempts in order, each with its grading (see the module's docstring)."""
    where, args = ("WHERE submission=?", (submission,)) if submission else ("", ())
    out: dict[str, list[Attempt]] = {}
    if not db.has_table("attempts"):
        return out
    rows = db.conn.execute(f"SELECT * FROM attempts {where} ORDER BY submission, number", args).fetchall()
    for row in rows:
        attempt = Attempt(row["submission"], row["number"], row["received_at"], row["submission_sha256"],
                          row["same_as"])
        latest = db.conn.execute("SELECT * FROM jobs WHERE submission=? AND submission_sha256=? "
                                 "ORDER BY id DESC LIMIT 1", (row["submission"], row["submission_sha256"])).fetchone()
        done = db.conn.execute("SELECT * FROM jobs WHERE submission=? AND submission_sha256=? AND state='done' "
                               "ORDER BY id DESC LIMIT 1", (row["submission"], row["submission_sha256"])).fetchone()
        if latest is not None:
            attempt.state, attempt.job_id = latest["state"], latest["id"]
        graded = done or latest
        if graded is not None:
            attempt.score, attempt.max_score = graded["score"], graded["max_score"]
            attempt.passed = None if graded["passed"] is None else bool(graded["passed"])
            attempt.report_dir = graded["report_dir"]
        if done is not None:
            attempt.graded_job_id = done["id"]
        out.setdefault(row["submission"], []).append(attempt)
    return out


def graded_result(db, attempt: Attempt) -> tuple[dict, str] | None:
    """(results dict, report_dir) of the attempt's finished grading, or None; the dict's ``attempt``
    is this attempt's number (its content may have been graded for an earlier, identical one)."""
    row = db.conn.execute("SELECT results_json, report_dir FROM jobs WHERE submission=? AND submission_sha256=? "
                          "AND state='done' ORDER BY id DESC LIMIT 1", (attempt.submission, attempt.sha256)).fetchone()
    if row is None or not row[0]:
        return None
    result = json.loads(row[0])
    result["attempt"] = attempt.number
    return result, row[1]


def choose(db, choice: str) -> list[tuple[dict, str | None, int]]:
    """For each name, (results dict, report_dir, how many attempts) of the attempt that counts."""
    assert choice in CHOICES
    chosen = []
    for name, history in sorted(attempts(db).items()):
        graded = [(a, got) for a in history if (got := graded_result(db, a)) is not None]
        if graded:
            if choice == "last":
                attempt, (result, report_dir) = graded[-1]
            else:
                attempt, (result, report_dir) = max(graded, key=lambda g: (g[1][0].get("score") or 0.0, g[0].number))
            chosen.append((result, report_dir, len(history)))
            continue
        failed = db.conn.execute("SELECT results_json, report_dir FROM jobs WHERE submission=? AND state='failed' "
                                 "AND results_json IS NOT NULL ORDER BY id DESC LIMIT 1", (name,)).fetchone()
        if failed is not None:
            result = json.loads(failed[0])
            result["attempt"] = history[-1].number
            chosen.append((result, failed[1], len(history)))
    return chosen


__all__ = ["Attempt", "CHOICES", "attempts", "choose", "graded_result"]
