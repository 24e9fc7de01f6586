"""What a worker does with one task: check it, rebuild it, grade it as the local pool would.

The task (grader.distributed.payload) is checked before anything runs: the grader version,
the wall budget against this worker's visibility timeout, every file's hash and the
snapshot's. The submission is then rebuilt in a private directory and snapshotted again
(grader.grade.snapshot), and graded by grader.batch.workers.run_parallel exactly as the local
pool grades one submission: in a forked process pinned to this pool process's CPU, with its
own sandbox slot and the task's wall budget (claim_cpu: one CPU per pool process, even with
several workers on one machine). The answer is results.json, with a ``worker``
record (host, grader version, layers in force), and every file of the report.

A job whose every try kills its worker (the machine's memory runs out, say) is not tried
for ever: each delivery is counted in the broker, and past MAX_TRIES the answer is
``ungradable`` with the reason.
"""
from __future__ import annotations

import dataclasses
import os
import socket
import tempfile
from pathlib import Path

from .. import __version__
from .payload import Refused, check_version, library_placement, pack_tree, rebuild_scenarios, rebuild_submission

MAX_TRIES = 3
MAX_SLOTS_PER_CPU = 8   # pool processes of all workers on one machine, per CPU, at most
TRIES_KEY = "quadgrader-tries-{}"


def worker_record(layers: list[str] | None = None) -> dict:
    """results.json's ``worker``: which machine graded, with which grader, under which layers."""
    return {"host": socket.gethostname(), "grader_version": __version__, "layers": list(layers or [])}


def _grade_and_record(submission, scenarios, out_dir, *, slot=0, cpu=None, **options):
    """grade_submission, with the worker record added to results.json before it is written.

    Runs in run_parallel's forked process (same signature as grade_submission)."""
    from ..grade.pipeline import grade_submission, write_outputs
    from ..report.library import INLINE
    from ..report.redact import PASS_FAIL
    library = options.get("library", INLINE)
    feedback = options.get("hidden_feedback", PASS_FAIL)
    artifacts: dict = {}
    results = grade_submission(submission, scenarios, out_dir, slot=slot, cpu=cpu, write=False,
                               artifacts_out=artifacts, **options)
    results["worker"] = worker_record(results["isolation"]["layers"])
    public = {s["name"]: artifacts[s["name"]] for s in results["scenarios"] if s["visibility"] == "public"}
    write_outputs(Path(out_dir) / results["submission"], results, public, library=library, hidden_feedback=feedback)
    return results


def grade_task(task: dict, *, slot: int = 0, tries: int = 1,
               visibility_timeout_s: float = float("inf")) -> dict:
    """The answer to one task (never raises: every failure is an answer with a sentence).

    Inputs: task, the JSON task; slot, this pool process's index (sandbox slot and CPU);
    tries, how many times this task was delivered, this one included; visibility_timeout_s,
    the broker's, s (a wall budget at or above it could be graded twice at once).
    """
    job, attempt = task.get("job"), task.get("attempt")
    head = {"job": job, "attempt": attempt}
    try:
        check_version(task)
    except Refused as exc:
        return {"kind": "refused", "why": "version", "reason": str(exc), **head, "worker": worker_record()}
    if tries > MAX_TRIES:
        return {"kind": "ungradable", "reason": f"the grading worker was lost on each of {MAX_TRIES} tries of this "
                f"submission (killed, or out of memory, before it answered); it is not tried again",
                "errno": None, **head, "worker": worker_record()}
    wall = float(task.get("wall_budget_s") or 0)
    if not 0 < wall < visibility_timeout_s:
        return {"kind": "refused", "why": "budget", "reason": (
            f"the task's wall budget of {wall:g} s is not below this worker's visibility timeout of "
            f"{visibility_timeout_s:g} s, so the broker could hand it to a second worker while the first "
            "still grades it: start the worker with a longer --visibility-timeout"), **head,
            "worker": worker_record()}
    try:
        with tempfile.TemporaryDirectory(prefix="quadgrader-task-") as tmp:
            os.chmod(tmp, 0o700)
            return _grade_rebuilt(task, Path(tmp), slot, wall, head)
    except Refused as exc:
        return {"kind": "refused", "why": "check", "reason": str(exc), **head, "worker": worker_record()}
    except Exception as exc:  # noqa: BLE001 - the worker's own failure is an answer, never a lost job
        return {"kind": "ungradable", "reason": f"the worker failed with {type(exc).__name__}: {exc}",
                "errno": getattr(exc, "errno", None), **head, "worker": worker_record()}


def _grade_rebuilt(task: dict, tmp: Path, slot: int, wall: float, head: dict) -> dict:
    from ..batch.workers import run_parallel
    from ..grade.snapshot import Snapshot, snapshot_submission
    scenarios = rebuild_scenarios(task, tmp / "scenarios")
    source = rebuild_submission(task, tmp / "incoming")
    sub = task["submission"]
    options = library_placement(task.get("options") or {})
    out = tmp / "out"
    out.mkdir()

    def grade(snap):
        outcome = run_parallel([source], scenarios, out, {**options, "snapshot": snap}, jobs=1,
                               wall_budget_s=wall, grade_fn=_grade_and_record, slot_base=slot)[0]
        if not outcome.ok:
            return {"kind": "ungradable", "reason": outcome.reason, "errno": outcome.errno, **head,
                    "worker": worker_record()}
        return {"kind": "graded", "results": outcome.result, "files": pack_tree(out / outcome.result["submission"]),
                **head, "worker": outcome.result.get("worker")}

    if sub.get("problems"):
        # refused before any of it runs, here as on the coordinator: the partial copy as it came
        return grade(Snapshot(source=source, name=sub["name"], path=source, sha256=sub["sha256"],
                              problems=list(sub["problems"]), skipped=list(sub.get("skipped") or [])))
    with snapshot_submission(source, name=sub["name"]) as snap:
        if snap.sha256 != sub["sha256"] or not snap.valid:
            raise Refused(f"the snapshot of {sub['name']} fails its hash check on this worker; it was not graded")
        return grade(dataclasses.replace(snap, skipped=list(sub.get("skipped") or [])))


_CLAIMED: dict = {}   # this pool process's CPU claim: {"slot": index in usable_cpus(), "fd": the lock}


def claim_cpu(lock_dir: Path | None = None) -> int:
    """Claim a sandbox slot, and with it a CPU, of this machine for this pool process's lifetime.

    Several workers may run on one machine (two `grader worker` processes, or one per
    container sharing the host's CPUs): each pool process takes the lowest slot whose lock
    no other holds (flock on lock_dir/slot-N, released when the process dies). Slot N
    pins to CPU N modulo the usable CPUs (grader.batch.workers.run_parallel), so the first
    processes get a CPU each and no two gradings ever share a sandbox slot; more processes
    than CPUs share CPUs, as the local pool's --jobs above the CPU count does.
    Output: the slot.
    """
    import fcntl

    from ..batch.workers import usable_cpus
    if "slot" in _CLAIMED:
        return _CLAIMED["slot"]
    lock_dir = Path(lock_dir or Path(tempfile.gettempdir()) / "quadgrader-slots")
    lock_dir.mkdir(mode=0o700, exist_ok=True)
    for slot in range(MAX_SLOTS_PER_CPU * len(usable_cpus())):
        fd = os.open(lock_dir / f"slot-{slot}", os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o600)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(fd)
            continue
        _CLAIMED.update(slot=slot, fd=fd)
        return slot
    raise RuntimeError(f"every sandbox slot of this machine is taken ({lock_dir}): run fewer worker processes")


def count_try(client, task_id: str, *, wait_s: float = 300.0) -> int:
    """This delivery's number (1 for the first), counted in the broker so that it survives the worker.

    While the broker restarts it is asked again every second, up to wait_s, s."""
    import time

    from redis import exceptions
    key = TRIES_KEY.format(task_id)
    deadline = time.monotonic() + wait_s
    while True:
        try:
            n = int(client.incr(key))
            client.expire(key, 7 * 24 * 3600)
            return n
        except (exceptions.ConnectionError, exceptions.TimeoutError):
            if time.monotonic() > deadline:
                raise
            time.sleep(1.0)


def register(app, *, visibility_timeout_s: float):
    """Register the grading task on a worker's Celery app; returns the task."""

    from redis import exceptions
    # the broker restarting under a task: the task goes back to the queue, never to a failed answer
    @app.task(name="quadgrader.grade", bind=True, acks_late=True, reject_on_worker_lost=True,
              autoretry_for=(exceptions.ConnectionError, exceptions.TimeoutError), max_retries=10,
              retry_backoff=2, retry_backoff_max=30)
    def grade(self, task):
        slot = claim_cpu()
        tries = count_try(app.backend.client, self.request.id)
        return grade_task(task, slot=slot, tries=tries, visibility_timeout_s=visibility_timeout_s)

    return grade
