"""Named points where a test can make the queue die as if killed -9, deterministically.

``QUADGRADER_CRASH_AT=POINT`` (or ``POINT#N`` for its N-th passing in one process) makes the
process that reaches the point SIGKILL the queue and itself there, with no chance to clean
up: the same as ``kill -9`` at that instant, without a race. Unset (always, outside tests),
a point costs one dictionary lookup.

Points:
  outbox.written    the queue committed a job's change together with its mail
  mail.before_send  the mailer recorded a mail as 'sending' and has not contacted the server
  mail.after_send   the server accepted the mail (250) and it is not yet recorded as sent
"""
from __future__ import annotations

import os
import signal

VARIABLE = "QUADGRADER_CRASH_AT"
POINTS = ("outbox.written", "mail.before_send", "mail.after_send")
_passed: dict[str, int] = {}


def crash_point(name: str, queue_pid: int | None = None) -> None:
    """Die here when the variable names this point (and this is its N-th passing).

    queue_pid: the queue process to kill first, for a point reached in the mailer.
    """
    wanted = os.environ.get(VARIABLE)
    if not wanted:
        return
    point, _, nth = wanted.partition("#")
    if point != name:
        return
    _passed[name] = _passed.get(name, 0) + 1
    if _passed[name] != (int(nth) if nth else 1):
        return
    if queue_pid is not None and queue_pid != os.getpid():
        try:
            os.kill(queue_pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    os.kill(os.getpid(), signal.SIGKILL)
