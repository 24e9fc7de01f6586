"""The queue's loop: scan the inbox, enqueue new or changed submissions, grade each job once.

Grading what was hashed: a job's content hash is its snapshot's (grader.grade.snapshot),
taken by the same walk that grading copies; the job grades that copy, and only when its
hash is still the job's. What the student writes into the inbox meanwhile changes nothing
of this job: the next scan sees a new hash and queues it as a new attempt.

Losing nothing, step by step:
  - a job's grading runs on a private snapshot of the submission, into its own directory
    ``OUT/jobs/<id>-<attempt>/``, never visible as the current report until it is whole;
  - the job becomes ``done`` together with its result in one SQLite transaction;
  - only then is ``OUT/current/<name>`` switched to the new report (a symlink replaced
    by rename), so a reader sees the old report or the new one, never half of one;
  - a queue killed at any point restarts with its 'running' jobs back in 'queued' (the
    attempt already counted), so each submission ends with exactly one recorded result.

The reports share one plotting library, written to OUT/jobs/ and OUT/ (a report is opened
both as OUT/jobs/<job>/<name>/index.html and as OUT/current/<name>/index.html, whose
"../.." are those two directories); each is written before the first report that needs it.

With a course file (docs/course.md) the queue also keeps the students informed: each new
content of a name is an attempt (grader.queue.history), whose receipt is written to the
outbox in the transaction that queues its job, and the results mail in the one that
finishes it; a separate mailer process sends them (grader.mail.worker), so no mail server
can hold up a grade. The monitor page is rewritten after every change of state, and every
grading gets the course's CPU budget (grader.grade.budget).
"""
from __future__ import annotations

import errno
import os
import shutil
import signal
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from queue import SimpleQueue

from ..batch import grade_many
from ..batch.classpage import class_page
from ..atomic import write_text_atomic
from ..batch.gradebook import grades_csv
from ..verdicts import GRADER_FAULT
from .crash import crash_point
from .db import QueueDB
from .errors import BrokerStopped, DiskFull, is_disk_full
from .inbox import scan_inbox, scenarios_sha256
from .lock import QueueLock
from ..report.library import shared, write_shared_library

REPORT_LIBRARY = shared("../..")


@dataclass
class QueueConfig:
    """How the queue runs.

    inbox: the directory of submissions (one per subdirectory); out: the report root;
    db: the SQLite file; scenarios: loaded scenarios; regrade: grade again when the
    scenario set changed; once: one scan, grade everything queued, then return;
    settle_s: how long a submission must be unchanged before grading, s; max_attempts:
    gradings of one job that may end ungradable before it is ``failed``; poll_s: pause
    between scans, s; min_free_mb: free space needed to start a job, MB; wall_budget_s:
    per-submission wall budget, s (None: the batch default); allow_weak_isolation;
    course: a grader.course.Course (mail, monitor page, roster) or None; budget_s: the CPU
    budget of one submission for all scenarios, s, or None; attempt_choice: which attempt
    the class page and grades.csv show, last or best (grader.queue.history); params_file: the
    course's parameters file (None: nanoplus); hidden_feedback: what the reports students see
    tell of a hidden scenario (grader.report.redact); broker: a Redis URL whose workers grade
    each job (grader.distributed), or None to grade on this machine; broker_jobs: how many
    jobs are out with the broker's workers at once.
    """

    inbox: Path
    out: Path
    db: Path
    scenarios: list
    regrade: bool = False
    once: bool = False
    settle_s: float = 2.0
    max_attempts: int = 3
    poll_s: float = 2.0
    min_free_mb: float = 50.0
    wall_budget_s: float | None = None
    allow_weak_isolation: bool = False
    course: object = None
    budget_s: float | None = None
    attempt_choice: str = "last"
    params_file: str | None = None
    hidden_feedback: str = "pass_fail"
    broker: str | None = None
    broker_jobs: int = 8
    log: object = field(default_factory=lambda: sys.stderr)  # as it is then, not at import


def _broker_refusals() -> tuple:
    """The broker's refusals (a sentence each), when grader.distributed can be imported at all."""
    try:
        from ..distributed.broker import BrokerError
        from ..distributed.coordinator import RemoteRefusal
    except ImportError:
        return ()
    return (BrokerError, RemoteRefusal)


def _say(config: QueueConfig, message: str) -> None:
    print(f"grader queue: {message}", file=config.log, flush=True)


def _protect_queue(config: QueueConfig) -> None:
    """The inbox, the database, the report root (which holds every job's copy of a
    submission), and a course's file and roster are out of the student's reach; where the
    image's permissions are the boundary, a report root the queue creates is root-only."""
    from ..sandbox import permissions_are_the_boundary, protect
    if not config.out.exists() and permissions_are_the_boundary():
        config.out.mkdir(parents=True, mode=0o700)
    protect(config.inbox, config.db, config.out)
    if config.course is not None:
        protect(config.course.path, config.course.roster_path)


class _Taken:
    """A claimed job on its way: the job row, its attempt (the queue's and the student's),
    where its reports go, and its snapshot while it is graded."""

    def __init__(self, job, attempt: int, student_attempt: int, job_dir: Path):
        self.job, self.attempt, self.student_attempt, self.job_dir = job, attempt, student_attempt, job_dir
        self.snapshot = self.snap = None

    def close(self) -> None:
        """Remove the snapshot (once)."""
        if self.snapshot is not None:
            snapshot, self.snapshot = self.snapshot, None
            snapshot.__exit__(None, None, None)


def _outcome(grade) -> tuple:
    """(result, None) of grade(), or (None, what it raised): raised again by _record."""
    try:
        return grade(), None
    except BaseException as exc:  # noqa: BLE001 - handed to _record, which raises it again
        return None, exc


def _is_grader_fault(result: dict) -> bool:
    return result.get("verdict") in GRADER_FAULT or any(
        s.get("verdict") in GRADER_FAULT for s in result.get("scenarios", []))


class Queue:
    """A running queue: holds the lock and the database for its lifetime."""

    def __init__(self, config: QueueConfig):
        self.config = config
        _protect_queue(config)
        self.lock = QueueLock(config.db)
        try:
            self.db = QueueDB(config.db)
        except BaseException:
            self.lock.release()
            raise
        self.scenario_set = scenarios_sha256(config.scenarios)
        self.notices = None
        self.mailer = None
        if config.course is not None:
            from .notices import Notices
            self.notices = Notices(self.db, config.course, config.scenarios, log=config.log)

    def close(self) -> None:
        self._stop_mailer()
        self.db.close()
        self.lock.release()

    # --- telling people ------------------------------------------------------------------
    def _changed(self) -> None:
        """After every change of a job's state: the monitor page is rewritten."""
        if self.notices is not None:
            self.notices.write_monitor()

    def _start_mailer(self) -> None:
        import json
        import subprocess
        mail = getattr(self.config.course, "mail", None)
        if mail is None or self.mailer is not None:
            return
        from ..mail.send import password_problem
        problem = password_problem(mail)
        if problem:
            _say(self.config, problem)
        self.mailer = subprocess.Popen(
            [sys.executable, "-m", "grader.mail.worker", "--db", str(self.config.db), "--settings",
             json.dumps(mail.to_dict()), "--queue-pid", str(os.getpid())],
            stdin=subprocess.PIPE, stdout=self.config.log if hasattr(self.config.log, "fileno") else None,
            stderr=self.config.log if hasattr(self.config.log, "fileno") else None,
            cwd=str(Path(__file__).resolve().parents[2]))

    def _stop_mailer(self, finish: bool = False) -> None:
        """finish: let it make a last pass over what is due (a --once run); else stop it now."""
        import subprocess
        if self.mailer is None:
            return
        mailer, self.mailer = self.mailer, None
        if not finish:
            mailer.terminate()
        try:
            mailer.stdin.close()
        except OSError:
            pass
        timeout = 60.0 + 4 * self.config.course.mail.smtp.timeout_s
        try:
            mailer.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            mailer.kill()
            mailer.wait()
            _say(self.config, "the mailer did not finish in time and was stopped; unsent mail stays in the outbox")

    # --- scanning ----------------------------------------------------------------------
    def scan(self) -> int:
        """Enqueue what is new or changed in the inbox; returns how many jobs were added."""
        from ..grade.snapshot import fingerprint_submission
        added = 0
        if self.notices is not None:
            self.notices.refresh_roster()
        for candidate in scan_inbox(self.config.inbox, settle_s=self.config.settle_s):
            if not candidate.ready:
                self.db.note_inbox(candidate.name, "waiting", candidate.detail)
                continue
            self.db.note_inbox(candidate.name, "seen", candidate.detail)
            content = fingerprint_submission(candidate.path).sha256
            last_attempt = self.db.latest_attempt(candidate.name)
            new_attempt = last_attempt is None or last_attempt["submission_sha256"] != content
            receipt = self.notices.receipt(candidate.name, content) if self.notices and new_attempt else None
            existing = self.db.find_job(candidate.name, content, self.scenario_set)
            if existing is not None:
                if new_attempt:  # back to an earlier version: a new attempt, already graded
                    attempt = self.db.record_attempt(candidate.name, content, also=receipt)
                    _say(self.config, f"{candidate.name}: attempt {attempt['number']} is identical to attempt "
                                      f"{attempt['same_as']}")
                    self._mail_written(receipt)
                if existing["state"] == "superseded":  # it changed, then changed back before grading
                    self.db.requeue(existing["id"], "the submission is this content again")
                    added += 1
                elif existing["state"] == "done":
                    self._publish(candidate.name, existing["report_dir"])
                if new_attempt or existing["state"] == "superseded":
                    self._changed()
                continue
            latest = self.db.latest_job(candidate.name)
            if latest is not None and latest["submission_sha256"] == content and not self.config.regrade:
                continue  # only the scenarios changed; --regrade grades it again
            job = self.db.enqueue(candidate.name, content, self.scenario_set, new_attempt=new_attempt, also=receipt)
            self._mail_written(receipt)
            if job is not None:
                added += 1
                why = "new" if latest is None else ("changed" if latest["submission_sha256"] != content
                                                   else "scenarios changed, regrading")
                flag = ("; not on the roster: graded, no e-mail" if self.notices and self.notices.unknown(candidate.name)
                        else "")
                _say(self.config, f"queued {candidate.name} ({why}, job {job}){flag}")
                self._changed()
        return added

    @staticmethod
    def _mail_written(also) -> None:
        if also is not None:
            crash_point("outbox.written")

    # --- grading -----------------------------------------------------------------------
    def _check_space(self) -> None:
        self.config.out.mkdir(parents=True, exist_ok=True)
        free_mb = shutil.disk_usage(self.config.out).free / 1e6
        if free_mb < self.config.min_free_mb:
            raise DiskFull(f"only {free_mb:.0f} MB free on the disk holding {self.config.out} (at least "
                           f"{self.config.min_free_mb:g} MB needed to grade); queued jobs stay queued and "
                           "nothing recorded is lost. Free some space and run grader queue again.")

    def grade_one(self, job) -> str:
        """Grade one queued job; returns its new state."""
        taken = self._take(job)
        if isinstance(taken, str):
            return taken
        return self._record(taken, *_outcome(lambda: self._grade(taken)))

    def _take(self, job):
        """Claim a job and take its snapshot (this thread: the database's). Outputs: its
        _Taken, or the state it ended in without grading (superseded)."""
        self._check_space()
        attempt = self.db.claim(job["id"])
        self._changed()
        taken = _Taken(job, attempt, self.db.attempt_of(job), self.config.out / "jobs" / f"{job['id']}-{attempt}")
        try:
            return self._snapshot(taken)
        except BaseException as exc:  # noqa: BLE001 - _record says what each means, and raises it again
            return self._record(taken, None, exc)

    def _snapshot(self, taken):
        """The taken job with its snapshot, or "superseded"."""
        from ..grade.snapshot import snapshot_submission
        job = taken.job
        source = self.config.inbox / job["submission"]
        if not (source.is_dir() or source.is_symlink()):  # a symlink is graded: its snapshot refuses it
            self.db.finish(job["id"], "superseded", None, None, "the submission left the inbox before it was graded")
            self._changed()
            return "superseded"
        if taken.job_dir.exists():
            shutil.rmtree(taken.job_dir)
        manager = snapshot_submission(source)
        snap = manager.__enter__()
        taken.snapshot = manager
        if snap.sha256 != job["submission_sha256"]:
            taken.close()
            self.db.finish(job["id"], "superseded", None, None,
                           "the submission changed before it was graded; its new content is a new job")
            self._changed()
            return "superseded"
        taken.snap = snap
        # one plotting library for every report: OUT/jobs/<job>/<name>/../.. is OUT/jobs,
        # and the same report seen as OUT/current/<name>/../.. finds OUT's copy
        write_shared_library(self.config.out)
        return taken

    def _grade(self, taken) -> dict:
        """The grading of a taken job: here, or by the broker's workers (any thread)."""
        return grade_many([taken.snap.path], self.config.scenarios, taken.job_dir, jobs=1, progress=False,
                          audience="instructor", allow_weak_isolation=self.config.allow_weak_isolation,
                          wall_budget_s=self._wall_budget_s(), snapshot=taken.snap,
                          budget_s=self.config.budget_s, attempt=taken.student_attempt,
                          params_file=self.config.params_file,
                          hidden_feedback=self.config.hidden_feedback,
                          library=REPORT_LIBRARY, broker=self.config.broker)[0]

    def _record(self, taken, result: dict | None, error: BaseException | None) -> str:
        """Record a graded job (this thread: the database's); returns its new state. error:
        what the grading raised instead of a result, handled as the queue always has."""
        job, attempt, job_dir = taken.job, taken.attempt, taken.job_dir
        name = job["submission"]
        taken.close()
        if error is not None:
            if isinstance(error, _broker_refusals()):
                # not the submission's attempt: it waits, with the sentence, for the broker or worker to be fixed
                shutil.rmtree(job_dir, ignore_errors=True)
                self.db.unclaim(job["id"], str(error))
                self._changed()
                raise BrokerStopped(f"{error}; job {job['id']} ({name}) stays queued") from None
            if isinstance(error, KeyboardInterrupt):
                # stopped by the operator (Ctrl-C, SIGTERM): not the submission's attempt
                self.db.unclaim(job["id"], "the queue was stopped while grading it; graded again on the next start")
                self._changed()
                raise error
            if isinstance(error, OSError) and is_disk_full(error):
                shutil.rmtree(job_dir, ignore_errors=True)  # give back what the attempt took
                self.db.unclaim(job["id"], f"disk full: {error}")
                raise DiskFull(f"the disk became full while grading {name} ({error.strerror}); job {job['id']} "
                               "stays queued and nothing recorded is lost. Free some space and run again.") from None
            raise error
        if result.get("ungradable_errno") in (errno.ENOSPC, errno.EDQUOT):
            shutil.rmtree(job_dir, ignore_errors=True)
            self.db.unclaim(job["id"], result.get("ungradable_reason"))
            raise DiskFull(f"the disk became full while grading {name}; job {job['id']} stays queued and "
                           "nothing recorded is lost. Free some space and run again.")
        report_dir = str((job_dir / name).relative_to(self.config.out))
        if _is_grader_fault(result):
            reason = result.get("ungradable_reason") or "; ".join(
                f"{s['name']}: " + " ".join(s.get("reasons") or [s["verdict"]])
                for s in result["scenarios"] if s.get("verdict") in GRADER_FAULT)
            if attempt < self.config.max_attempts:
                self.db.finish(job["id"], "queued", None, None, f"attempt {attempt} ungradable: {reason}")
                _say(self.config, f"{name}: ungradable on attempt {attempt} ({reason}); will retry")
                self._changed()
                return "queued"
            mail = self.notices.results(job, taken.student_attempt, result, "failed") if self.notices else None
            self.db.finish(job["id"], "failed", result, report_dir,
                           f"ungradable after {attempt} attempts: {reason}", also=mail)
            self._mail_written(mail)
            _say(self.config, f"{name}: ungradable after {attempt} attempts ({reason}); marked failed")
            self._changed()
            return "failed"
        mail = self.notices.results(job, taken.student_attempt, result, "done") if self.notices else None
        self.db.finish(job["id"], "done", result, report_dir, None, also=mail)
        self._mail_written(mail)
        self._publish(name, report_dir)
        self._changed()
        _say(self.config, f"{name}: graded, {result.get('score'):g}/{result.get('max_score'):g}"
                          f"{' passed' if result.get('passed') else ''} (job {job['id']})")
        return "done"

    def _wall_budget_s(self) -> float | None:
        """The worker's wall budget: with a CPU budget, room for all of it on top of the usual."""
        if self.config.wall_budget_s is not None or self.config.budget_s is None:
            return self.config.wall_budget_s
        from ..batch import default_wall_budget_s
        return default_wall_budget_s(self.config.scenarios) + 2.0 * self.config.budget_s

    def _publish(self, name: str, report_dir: str | None) -> None:
        """Point OUT/current/<name> at a finished report, atomically (symlink + rename)."""
        if not report_dir:
            return
        current = self.config.out / "current"
        current.mkdir(parents=True, exist_ok=True)
        link = current / name
        target = os.path.join("..", report_dir)
        if link.is_symlink() and os.readlink(link) == target:
            return
        temp = current / f".{name}.{os.getpid()}.tmp"
        if temp.is_symlink() or temp.exists():
            temp.unlink()
        os.symlink(target, temp)
        os.replace(temp, link)

    def write_class_files(self) -> None:
        """OUT/current/index.html and grades.csv: each submission's last or best attempt (attempt_choice)."""
        from .history import choose
        chosen = choose(self.db, self.config.attempt_choice)
        if not chosen:
            return
        current = self.config.out / "current"
        results = [c[0] for c in chosen]
        links = {r["submission"]: os.path.join("..", report_dir, "index.html") for r, report_dir, _ in chosen
                 if report_dir}
        counts = {r["submission"]: n for r, _, n in chosen}
        title = f"Class results (queue, {self.config.attempt_choice} attempt)"
        write_text_atomic(current / "index.html", class_page(results, title, links=links, attempts=counts))
        write_text_atomic(current / "grades.csv", grades_csv(results, attempts=counts))

    def drain(self) -> dict[str, int]:
        """Grade every queued job (retries included); returns how many ended in each state.

        On this machine one job at a time (each grades its scenarios on the machine's
        CPUs); with a broker up to broker_jobs at once, each waiting in a thread of its own
        for the workers' answer while this thread alone keeps the database."""
        if self.config.broker:
            return self._drain_side_by_side(self.config.broker_jobs)
        ended: dict[str, int] = {}
        while (job := self.db.next_queued()) is not None:
            state = self.grade_one(job)
            ended[state] = ended.get(state, 0) + 1
        return ended

    def _drain_side_by_side(self, most: int) -> dict[str, int]:
        ended: dict[str, int] = {}
        done: SimpleQueue = SimpleQueue()
        running: dict[int, _Taken] = {}  # job id -> its grading under way

        def grade_in_thread(taken):
            done.put((taken, *_outcome(lambda: self._grade(taken))))

        failure = None
        try:
            while True:
                while failure is None and len(running) < most and (job := self.db.next_queued()) is not None:
                    taken = self._take(job)
                    if isinstance(taken, str):
                        ended[taken] = ended.get(taken, 0) + 1
                        continue
                    running[job["id"]] = taken
                    # a daemon: a queue stopped while workers still grade exits; its jobs are queued again
                    threading.Thread(target=grade_in_thread, args=(taken,), daemon=True,
                                     name=f"job {job['id']}").start()
                if not running:
                    break
                taken, result, error = done.get()
                del running[taken.job["id"]]
                try:
                    state = self._record(taken, result, error)
                except (BrokerStopped, DiskFull) as exc:
                    failure = failure or exc  # record what the others bring back, then stop
                    continue
                ended[state] = ended.get(state, 0) + 1
        except KeyboardInterrupt:
            for taken in running.values():
                taken.close()
                self.db.unclaim(taken.job["id"], "the queue was stopped while grading it; graded again on the next start")
            self._changed()
            raise
        if failure is not None:
            raise failure
        return ended

    def run(self) -> dict[str, int]:
        """Recover, then scan and drain until stopped (or once, with ``once``).

        SIGTERM stops it like Ctrl-C: the job being graded goes back to 'queued' uncounted.
        """
        def stop(signum, frame):
            raise KeyboardInterrupt
        previous = signal.signal(signal.SIGTERM, stop)
        try:
            return self._run()
        finally:
            signal.signal(signal.SIGTERM, previous)

    def _run(self) -> dict[str, int]:
        recovered = self.db.recover_interrupted(self.config.max_attempts)
        if recovered:
            _say(self.config, f"resuming after an interruption: job(s) {', '.join(map(str, recovered))} "
                              "graded again")
        self._start_mailer()
        self._changed()
        total: dict[str, int] = {}
        while True:
            self.scan()
            for state, count in self.drain().items():
                total[state] = total.get(state, 0) + count
            self.write_class_files()
            if self.config.once:
                self._stop_mailer(finish=True)
                return total
            time.sleep(self.config.poll_s)
