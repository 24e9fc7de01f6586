"""The queue's loop: scan the inbox, enqueue new or changed submissions, grade each job once.

Losing nothing, step by step:
  - a job's grading runs on a private copy of the submission, into its own directory
    ``OUT/jobs/<id>-<attempt>/``, never visible as the current report until it is whole;
  - the job becomes ``done`` together with its result in one SQLite transaction;
  - only then is ``OUT/current/<name>`` switched to the new report (a symlink replaced
    by rename), so a reader sees the old report or the new one, never half of one;
  - a queue killed at any point restarts with its 'running' jobs back in 'queued' (the
    attempt already counted), so each submission ends with exactly one recorded result.
"""
from __future__ import annotations

import errno
import os
import shutil
import signal
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from ..batch import grade_many
from ..batch.classpage import class_page
from ..atomic import write_text_atomic
from ..batch.gradebook import grades_csv
from ..verdicts import GRADER_FAULT
from .db import QueueDB
from .errors import DiskFull, is_disk_full
from .inbox import scan_inbox, scenarios_sha256
from .lock import QueueLock


@dataclass
class QueueConfig:
    """How the queue runs.

    inbox: the directory of submissions (one per subdirectory); out: the report root;
    db: the SQLite file; scenarios: loaded scenarios; regrade: grade again when the
    scenario set changed; once: one scan, grade everything queued, then return;
    settle_s: how long a submission must be unchanged before grading, s; max_attempts:
    gradings of one job that may end ungradable before it is ``failed``; poll_s: pause
    between scans, s; min_free_mb: free space needed to start a job, MB; wall_budget_s:
    per-submission wall budget, s (None: the batch default); allow_weak_isolation.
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
    log: object = field(default=sys.stderr)


def _say(config: QueueConfig, message: str) -> None:
    print(f"grader queue: {message}", file=config.log, flush=True)


def _protect_queue(config: QueueConfig) -> None:
    """The inbox, the database and the report root (which holds every job's copy of a
    submission) are out of the student's reach; where the image's permissions are the
    boundary, a report root the queue creates is root-only."""
    from ..sandbox import permissions_are_the_boundary, protect
    if not config.out.exists() and permissions_are_the_boundary():
        config.out.mkdir(parents=True, mode=0o700)
    protect(config.inbox, config.db, config.out)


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

    def close(self) -> None:
        self.db.close()
        self.lock.release()

    # --- scanning ----------------------------------------------------------------------
    def scan(self) -> int:
        """Enqueue what is new or changed in the inbox; returns how many jobs were added."""
        from ..grade.pipeline import submission_sha256
        added = 0
        for candidate in scan_inbox(self.config.inbox, settle_s=self.config.settle_s):
            if not candidate.ready:
                self.db.note_inbox(candidate.name, "waiting", candidate.detail)
                continue
            self.db.note_inbox(candidate.name, "seen", candidate.detail)
            content = submission_sha256(candidate.path)
            existing = self.db.find_job(candidate.name, content, self.scenario_set)
            if existing is not None:
                if existing["state"] == "done":
                    self._publish(candidate.name, existing["report_dir"])  # e.g. reverted to this version
                continue
            latest = self.db.latest_job(candidate.name)
            if latest is not None and latest["submission_sha256"] == content and not self.config.regrade:
                continue  # only the scenarios changed; --regrade grades it again
            job = self.db.enqueue(candidate.name, content, self.scenario_set)
            if job is not None:
                added += 1
                why = "new" if latest is None else ("changed" if latest["submission_sha256"] != content
                                                   else "scenarios changed, regrading")
                _say(self.config, f"queued {candidate.name} ({why}, job {job})")
        return added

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
        from ..grade.pipeline import submission_sha256
        self._check_space()
        attempt = self.db.claim(job["id"])
        name = job["submission"]
        job_dir = self.config.out / "jobs" / f"{job['id']}-{attempt}"
        copy = job_dir / ".submission" / name
        try:
            source = self.config.inbox / name
            if not source.is_dir():
                self.db.finish(job["id"], "superseded", None, None, "the submission left the inbox before it was graded")
                return "superseded"
            if job_dir.exists():
                shutil.rmtree(job_dir)
            shutil.copytree(source, copy, ignore=shutil.ignore_patterns("__pycache__"), symlinks=True)
            if submission_sha256(copy) != job["submission_sha256"]:
                self.db.finish(job["id"], "superseded", None, None,
                               "the submission changed before it was graded; its new content is a new job")
                return "superseded"
            result = grade_many([copy], self.config.scenarios, job_dir, jobs=1, progress=False,
                                audience="instructor", allow_weak_isolation=self.config.allow_weak_isolation,
                                wall_budget_s=self.config.wall_budget_s)[0]
        except KeyboardInterrupt:
            # stopped by the operator (Ctrl-C, SIGTERM): not the submission's attempt
            self.db.unclaim(job["id"], "the queue was stopped while grading it; graded again on the next start")
            raise
        except OSError as exc:
            if is_disk_full(exc):
                shutil.rmtree(job_dir, ignore_errors=True)  # give back what the attempt took
                self.db.unclaim(job["id"], f"disk full: {exc}")
                raise DiskFull(f"the disk became full while grading {name} ({exc.strerror}); job {job['id']} "
                               "stays queued and nothing recorded is lost. Free some space and run again.") from None
            raise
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
                return "queued"
            self.db.finish(job["id"], "failed", result, report_dir,
                           f"ungradable after {attempt} attempts: {reason}")
            _say(self.config, f"{name}: ungradable after {attempt} attempts ({reason}); marked failed")
            return "failed"
        self.db.finish(job["id"], "done", result, report_dir, None)
        self._publish(name, report_dir)
        _say(self.config, f"{name}: graded, {result.get('score'):g}/{result.get('max_score'):g}"
                          f"{' passed' if result.get('passed') else ''} (job {job['id']})")
        return "done"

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
        """OUT/current/index.html and grades.csv from each submission's current result."""
        import json
        results = []
        current = self.config.out / "current"
        for link in sorted(current.iterdir()) if current.is_dir() else []:
            if link.is_symlink() and (link / "results.json").exists():
                row = self.db.conn.execute("SELECT results_json FROM jobs WHERE report_dir=?",
                                           (os.path.relpath(link.resolve(), self.config.out.resolve()),)).fetchone()
                if row and row[0]:
                    results.append(json.loads(row[0]))
        if results:
            write_text_atomic(current / "index.html", class_page(results, "Class results (queue)"))
            write_text_atomic(current / "grades.csv", grades_csv(results))

    def drain(self) -> dict[str, int]:
        """Grade every queued job (retries included); returns how many ended in each state."""
        ended: dict[str, int] = {}
        while (job := self.db.next_queued()) is not None:
            state = self.grade_one(job)
            ended[state] = ended.get(state, 0) + 1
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
        total: dict[str, int] = {}
        while True:
            self.scan()
            for state, count in self.drain().items():
                total[state] = total.get(state, 0) + count
            self.write_class_files()
            if self.config.once:
                return total
            time.sleep(self.config.poll_s)
