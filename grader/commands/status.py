"""``grader status``: what the submission queue holds: queued, running, done, failed."""
from __future__ import annotations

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
    return EXIT_OK
