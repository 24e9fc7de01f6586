"""``grader gradebook``: the class page and grades.csv from the queue's history, last or best attempt."""
from __future__ import annotations

import os
import sys
from pathlib import Path

from .common import EXIT_OK


def register(sub) -> None:
    p = sub.add_parser("gradebook", help="class page and grades.csv from the queue, with each student's last "
                                         "or best attempt")
    p.add_argument("--db", type=Path, default=Path("reports/queue/queue.sqlite"), metavar="FILE",
                   help="the queue's SQLite file (default: reports/queue/queue.sqlite)")
    p.add_argument("--attempt", choices=("last", "best"), default="last",
                   help="which attempt counts: the last graded one, or the best (ties: the later)")
    p.add_argument("--out", type=Path, metavar="DIR",
                   help="where index.html and grades.csv go (default: OUT/gradebook-<attempt> beside the database)")
    p.set_defaults(func=run)


def run(args) -> int:
    from ..atomic import write_text_atomic
    from ..batch.classpage import class_page
    from ..batch.gradebook import grades_csv
    from ..queue import QueueDB, QueueError
    from ..queue.history import choose
    try:
        db = QueueDB(args.db, readonly=True)
    except QueueError as exc:
        print(f"grader gradebook: {exc}", file=sys.stderr)
        return exc.exit_code
    try:
        chosen = choose(db, args.attempt)
    finally:
        db.close()
    reports = args.db.parent  # the queue's OUT: report_dir is relative to it
    out = args.out or reports / f"gradebook-{args.attempt}"
    results = [c[0] for c in chosen]
    links = {r["submission"]: os.path.relpath(reports / d / "index.html", out) for r, d, _ in chosen if d}
    counts = {r["submission"]: n for r, _, n in chosen}
    write_text_atomic(out / "index.html", class_page(results, f"Class results ({args.attempt} attempt)",
                                                     links=links, attempts=counts))
    write_text_atomic(out / "grades.csv", grades_csv(results, attempts=counts))
    print(f"grader gradebook: {len(results)} students, {args.attempt} attempt: {out}/index.html, {out}/grades.csv")
    return EXIT_OK
