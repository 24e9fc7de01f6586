"""``grader status``: what the submission queue holds: queued, running, done, failed."""
from __future__ import annotations

import json
import os
import sys
from pathlib import Path

from .common import EXIT_OK


def register(sub) -> None:
    p = sub.add_parser("status", help="show the submission queue: queued, running, done, failed")
    p.add_argument("--db", type=Path, default=Path("reports/queue/queue.sqlite"), metavar="FILE",
                   help="the queue's SQLite file (default: reports/queue/queue.sqlite)")
    p.add_argument("--all", action="store_true", help="list every job, not only each submission's latest")
    p.set_defaults(func=run)


def _queue_holder(db: Path) -> int | None:
    """The pid of the live queue process working on db, or None (read from its lock file)."""
    try:
        pid = int(Path(str(db) + ".lock").read_text().strip())
        os.kill(pid, 0)
        return pid
    except (OSError, ValueError):
        return None


def _num(value) -> str:
    return "-" if value is None else f"{value:g}"


def run(args) -> int:
    from ..queue import QueueDB, QueueError
    try:
        db = QueueDB(args.db, readonly=True)
    except QueueError as exc:
        print(f"grader status: {exc}", file=sys.stderr)
        return exc.exit_code
    try:
        counts = db.counts()
        jobs = db.jobs()
        notes = db.inbox_notes()
        from ..queue.history import attempts
        history = attempts(db)
        from ..mail.outbox import summary
        mail = summary(db)
        roster_problems = json.loads(db.meta("roster_problems") or "[]") if db.has_table("meta") else []
    finally:
        db.close()
    print("  ".join(f"{state}: {counts[state]}" for state in ("queued", "running", "done", "failed"))
          + (f"  superseded: {counts['superseded']}" if counts["superseded"] else ""))
    holder = _queue_holder(args.db)
    if counts["running"] and holder is None:
        print("no queue process is running: the 'running' jobs were interrupted and are graded again "
              "when grader queue next starts")
    latest = {}
    for job in jobs:
        latest[job["submission"]] = job
    shown = jobs if args.all else [latest[name] for name in sorted(latest)]
    if shown:
        print(f"{'job':>5}  {'submission':<24} {'state':<10} {'tries':>5} {'score':>12}  note")
    for job in shown:
        score = f"{_num(job['score'])}/{_num(job['max_score'])}" if job["state"] in ("done", "failed") else ""
        note = job["reason"] or (job["report_dir"] or "")
        print(f"{job['id']:>5}  {job['submission']:<24} {job['state']:<10} {job['attempts']:>5} {score:>12}  {note}")
    waiting = [n for n in notes if n["status"] == "waiting"]
    for note in waiting:
        print(f"    -  {note['submission']:<24} {'waiting':<10} {'':>5} {'':>12}  {note['detail']}")
    if history:
        line = ", ".join(f"{name} {len(h)}" for name, h in sorted(history.items()) if len(h) > 1)
        if line:
            print(f"attempts (more than one): {line}")
    _print_mail(mail)
    for problem in roster_problems:
        print(f"roster: {problem}")
    return EXIT_OK


def _when(t) -> str:
    import time
    return "-" if t is None else time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(t))


def _print_mail(mail: dict) -> None:
    """The outbox: counts, then one line per mail not sent (waiting, refused, without address)."""
    counts = mail["counts"]
    if not counts:
        return
    order = ("sent", "pending", "sending", "refused", "no_address")
    words = {"pending": "waiting", "no_address": "not on the roster"}
    print("mail: " + "  ".join(f"{words.get(k, k)}: {counts.get(k, 0)}" for k in order if counts.get(k)))
    for row in mail["rows"]:
        what = f"{row['kind']} for {row['submission']} (attempt {row['attempt']})"
        if row["state"] == "no_address":
            print(f"  not sent: {what}: {row['submission']} is not on the roster (or its line is wrong); "
                  "it goes out if the roster gains it")
        elif row["state"] == "refused":
            print(f"  refused:  {what} to {row['recipient']}: {row['last_error']}; fix the roster line to send it again")
        else:
            error = f": {row['last_error']}" if row["last_error"] else ""
            print(f"  waiting:  {what} to {row['recipient']}, {row['tries']} tries, next at "
                  f"{_when(row['next_try_at'])}{error}")
