"""What a course's queue tells people: the e-mails it writes to the outbox, and the monitor page.

Used by grader.queue.service when it runs with a course file (docs/course.md). The mails are
composed here and written by the caller's transaction (``receipt``, ``results`` return the
functions the database runs inside it); the roster is read again whenever its file changes,
so a student added, or a line corrected, during the term is picked up without a restart.
"""
from __future__ import annotations

import json
import os
import sys
import time

from ..atomic import write_text_atomic
from ..mail import compose, outbox
from .monitor import alias, render_monitor


class Notices:
    """The course's mail and monitor page for one queue. db: the queue's QueueDB; course: Course;
    scenarios: the loaded scenarios; log: where sentences for the operator go."""

    def __init__(self, db, course, scenarios, log=None):
        self.db, self.course, self.scenarios = db, course, scenarios
        self.log = sys.stderr if log is None else log  # as it is now, not at import
        self.tz = None
        if course.timezone:
            import zoneinfo
            self.tz = zoneinfo.ZoneInfo(course.timezone)
        self.roster = course.read_roster()
        self._roster_stamp = self._stamp()
        self._report_roster()

    # --- the roster ----------------------------------------------------------------------
    def _stamp(self):
        path = self.course.roster_path
        try:
            st = os.stat(path) if path else None
        except OSError:
            return None
        return None if st is None else (st.st_mtime_ns, st.st_size)

    def _report_roster(self) -> None:
        for problem in self.roster.problems:
            print(f"grader queue: roster: {problem}", file=self.log, flush=True)
        self.db.set_meta("roster_problems", json.dumps(self.roster.problems) if self.roster.problems else None)

    def refresh_roster(self) -> None:
        """Read the roster again if its file changed; address the mails it now can."""
        from ..course.roster import RosterError
        stamp = self._stamp()
        if stamp != self._roster_stamp:
            self._roster_stamp = stamp
            try:
                self.roster = self.course.read_roster()
            except RosterError as exc:
                print(f"grader queue: roster: {exc}; the previous roster stays in use", file=self.log, flush=True)
                return
            self._report_roster()
        if self.course.mail is not None:
            for name in outbox.follow_roster(self.db, self.roster):
                print(f"grader queue: roster: {name} is now on the roster; its mail is being sent", file=self.log,
                      flush=True)

    def unknown(self, submission: str) -> bool:
        return self.roster.get(submission) is None

    # --- mail ----------------------------------------------------------------------------
    def _context(self, submission: str) -> compose.Context:
        monitor = self.course.monitor
        shown = None
        if monitor is not None and monitor.url:
            shown = alias(self.db.meta("alias_key") or "", submission) if monitor.label == "alias" else submission
        return compose.Context(course=self.course.name, tag=self.course.mail.subject_tag, tz=self.tz,
                               monitor_url=monitor.url if monitor else None, alias=shown)

    def _recipient(self, submission: str) -> str | None:
        student = self.roster.get(submission)
        return student.recipient if student else None

    def receipt(self, submission: str, sha256: str):
        """also(conn, job_id, attempt_row) for db.enqueue / record_attempt: the receipt, when mail is on."""
        mail = self.course.mail
        if mail is None:
            return None

        def write(conn, job_id, attempt):
            if attempt is None:
                return  # a regrade: not the student's doing, no receipt
            earlier = None
            if attempt["same_as"] is not None:
                row = conn.execute("SELECT score, max_score, passed FROM jobs WHERE submission=? AND "
                                   "submission_sha256=? AND state='done' ORDER BY id DESC LIMIT 1",
                                   (submission, sha256)).fetchone()
                earlier = dict(row) if row else None
            position = self.db.queue_position(job_id) if job_id is not None else None
            content = compose.receipt(self._context(submission), submission=submission, attempt=attempt["number"],
                                      received_at=attempt["received_at"], sha256=sha256, position=position,
                                      same_as=attempt["same_as"], earlier=earlier)
            outbox.add(conn, kind="receipt", key=attempt["id"], instance=self.db.meta("instance"),
                       domain=mail.domain, submission=submission, attempt=attempt["number"], job_id=job_id,
                       recipient=self._recipient(submission), mail=content)
        return write

    def results(self, job, attempt: int, result: dict | None, state: str):
        """also(conn) for db.finish: the results mail of a job that ended done or failed."""
        mail = self.course.mail
        if mail is None:
            return None
        submission = job["submission"]

        def write(conn):
            earlier = conn.execute("SELECT COUNT(*) FROM jobs WHERE submission=? AND submission_sha256=? AND id<? "
                                   "AND state='done'", (submission, job["submission_sha256"], job["id"])).fetchone()[0]
            content = compose.results(self._context(submission), submission=submission, attempt=attempt,
                                      result=result, state=state, regraded=earlier > 0)
            reply_to = outbox.receipt_id(conn, submission, attempt)
            outbox.add(conn, kind="result", key=job["id"], instance=self.db.meta("instance"), domain=mail.domain,
                       submission=submission, attempt=attempt, job_id=job["id"],
                       recipient=self._recipient(submission), mail=content, in_reply_to=reply_to)
        return write

    # --- the monitor page ------------------------------------------------------------------
    def write_monitor(self) -> None:
        monitor = self.course.monitor
        if monitor is None:
            return
        page = render_monitor(self.db, course=self.course.name, scenarios=self.scenarios, tz=self.tz,
                              label=monitor.label, refresh_s=monitor.refresh_s, roster=self.roster, now=time.time())
        try:
            write_text_atomic(monitor.page, page)
        except OSError as exc:  # the page is a view: grading goes on, the next change writes it again
            print(f"grader queue: cannot write the monitor page {monitor.page} ({exc.strerror or exc})",
                  file=self.log, flush=True)


__all__ = ["Notices"]
