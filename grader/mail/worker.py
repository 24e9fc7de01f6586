"""The queue's mailer: its own process, so that grading never waits for a mail server.

Started by ``grader queue`` (grader.queue.service) when the course sends mail, as
``python -m grader.mail.worker --db FILE --settings JSON --queue-pid PID``. It holds
``<db>.mail.lock``, puts back what a mailer that died left 'sending', then sends what is due
(grader.mail.send) every ``--poll`` seconds or as soon as a retry is due. It dies with the
queue (PR_SET_PDEATHSIG), and when its standard input closes (the queue is done with it: a
``--once`` run) it makes one last pass and exits.
"""
from __future__ import annotations

import argparse
import json
import os
import select
import signal
import sys
import time
from pathlib import Path


def _die_with_queue(queue_pid: int) -> None:
    try:
        import ctypes
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL, 0, 0, 0)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass
    if os.getppid() != queue_pid:
        os._exit(1)  # the queue is already gone


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m grader.mail.worker")
    parser.add_argument("--db", type=Path, required=True)
    parser.add_argument("--settings", required=True, help="the course's mail settings as JSON (no secret)")
    parser.add_argument("--queue-pid", type=int, required=True)
    parser.add_argument("--poll", type=float, default=0.5)
    args = parser.parse_args(argv)
    _die_with_queue(args.queue_pid)
    from ..course.config import MailSettings
    from ..queue.db import QueueDB
    from ..queue.errors import QueueError
    from ..queue.lock import QueueLock
    from . import outbox
    from .send import deliver_due

    settings = MailSettings.from_dict(json.loads(args.settings))
    stopping = []
    signal.signal(signal.SIGTERM, lambda *_: stopping.append(True))
    signal.signal(signal.SIGINT, lambda *_: stopping.append(True))
    try:
        lock = QueueLock(args.db, suffix=".mail.lock", what="mailer")
        db = QueueDB(args.db)
    except QueueError as exc:
        print(f"grader queue: mail: {exc}", file=sys.stderr, flush=True)
        return 2
    try:
        if outbox.recover(db):
            print("grader queue: mail: resending what was being sent when the queue stopped (same Message-IDs)",
                  file=sys.stderr, flush=True)
        last_pass = False
        while not stopping:
            deliver_due(db, settings, queue_pid=args.queue_pid, log=sys.stderr)
            if last_pass:
                break
            wake = outbox.next_wake(db)
            wait = args.poll if wake is None else min(args.poll, max(0.0, wake - time.time()))
            ready, _, _ = select.select([sys.stdin], [], [], max(wait, 0.05))
            if ready and not os.read(sys.stdin.fileno(), 4096):
                last_pass = True  # the queue closed our input: one more pass, then done
    finally:
        db.close()
        lock.release()
    return 0


if __name__ == "__main__":
    sys.exit(main())
