"""Run one grading per worker process, at most ``jobs`` at a time, each pinned to one CPU.

The parent of the workers is the only place that can be sure a grading ends: it holds
every worker's wall budget and kills the worker's whole process group when the budget
runs out, so one student's hang or crash never stalls the others. A worker that dies
without answering, or that runs out of time, becomes an ``ungradable`` outcome with the
reason; it never takes the batch down.
"""
from __future__ import annotations

import multiprocessing
import multiprocessing.connection
import os
import signal
import threading
import time
import traceback
from collections import deque
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Callable


@dataclass(frozen=True)
class Outcome:
    """How one submission's grading ended.

    index: its position in the input list; ok: True when grade_submission returned;
    result: the results dict (when ok); reason: one sentence (when not ok);
    errno: the OSError number behind a grader failure, if any (e.g. ENOSPC);
    wall_s: seconds from start to end, s.
    """

    index: int
    ok: bool
    result: dict | None
    reason: str | None
    errno: int | None
    wall_s: float


def usable_cpus() -> list[int]:
    """The CPUs this process may run on, sorted (falls back to 0..cpu_count-1)."""
    try:
        return sorted(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return list(range(os.cpu_count() or 1))


def _die_with_parent(parent_pid: int) -> None:
    # A worker must not outlive a parent killed with -9: it would go on writing reports
    # (and, in the queue, race the restarted queue's grading of the same job).
    try:
        import ctypes
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGKILL, 0, 0, 0)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass
    if os.getppid() != parent_pid:
        os._exit(1)


# Ctrl-C and SIGTERM stop the parent with KeyboardInterrupt (the queue's handler); one that
# lands while a worker is being forked would leave that worker unknown to the cleanup, and
# multiprocessing's exit then waits for its whole grading. They wait out the fork instead.
_STOPS = {signal.SIGINT, signal.SIGTERM}


@contextmanager
def _stops_held():
    """A stop (SIGTERM, SIGINT) that comes inside the block takes effect at its end.

    The mask alone is not enough: it is this thread's, and a process with other threads
    (the queue's mailer, a test runner's) takes the signal on one of those, after which
    Python runs the handler in the main thread at once. So the main thread's handlers
    are swapped for a recorder too, and a stop recorded is raised again at the end. The
    mask stays: a worker forked inside the block starts with the stops blocked, and
    unblocks them once it has its own handlers."""
    came = []
    saved = {}
    if threading.current_thread() is threading.main_thread():
        for signum in _STOPS:
            saved[signum] = signal.signal(signum, lambda number, _frame: came.append(number))
    held = signal.pthread_sigmask(signal.SIG_BLOCK, _STOPS)
    try:
        yield
    finally:
        for signum, handler in saved.items():
            signal.signal(signum, handler)
        signal.pthread_sigmask(signal.SIG_SETMASK, held)  # a stop that came meanwhile is raised here
        for signum in dict.fromkeys(came):  # or here, where another thread took it
            signal.raise_signal(signum)


def _worker(conn, grade_fn, submission: Path, scenarios, out_dir: Path, options: dict, slot: int,
            cpu: int | None, parent_pid: int):
    for signum in _STOPS:  # not the parent's recorder (_stops_held): a stop ends this worker
        signal.signal(signum, signal.SIG_DFL)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, _STOPS)  # forked while the parent held them
    _die_with_parent(parent_pid)
    # Own process group, so the parent can kill this worker and its sandbox children at once.
    os.setpgid(0, 0)
    if cpu is not None:
        try:
            os.sched_setaffinity(0, {cpu})
        except OSError:
            pass
    try:
        if grade_fn is None:
            from ..grade.pipeline import grade_submission as grade_fn
        result = grade_fn(submission, scenarios, out_dir, slot=slot, cpu=cpu, **options)
        conn.send(("ok", result, None))
    except Exception as exc:  # every failure here is the grader's own, reported as a sentence
        errno = getattr(exc, "errno", None)
        kind = "Ungradable" if type(exc).__name__ == "Ungradable" else type(exc).__name__
        message = str(exc) or kind
        if kind != "Ungradable":
            # where it failed, in one line; the whole traceback only on request
            frame = traceback.extract_tb(exc.__traceback__)[-1] if exc.__traceback__ else None
            where = f" (at {Path(frame.filename).name}:{frame.lineno})" if frame else ""
            message = f"the grader failed with {kind}: {message}{where}"
            if os.environ.get("GRADER_DEBUG"):
                traceback.print_exc()
        conn.send(("error", message, errno))
    finally:
        conn.close()


@dataclass
class _Running:
    index: int
    process: multiprocessing.process.BaseProcess
    conn: multiprocessing.connection.Connection
    slot: int
    started: float
    deadline: float


def run_parallel(submissions: list[Path], scenarios, out_dir: Path, options: dict, *, jobs: int,
                 wall_budget_s: float, grade_fn: Callable | None = None, on_start: Callable[[int], None] | None = None,
                 on_done: Callable[[Outcome], None] | None = None, pin: bool = True,
                 slot_base: int = 0) -> list[Outcome]:
    """Grade every submission in its own worker process.

    Inputs: submissions, directories; scenarios, loaded scenarios; out_dir, the report
    root; options, keyword arguments for grade_submission (audience,
    allow_weak_isolation); jobs, how many workers at once (>= 1); wall_budget_s, the
    wall time one submission may take before its worker is killed, s; grade_fn, the
    function a worker calls (default grader.grade.pipeline.grade_submission; same
    signature); on_start/on_done, progress callbacks; pin, whether each worker is pinned
    to one CPU (False when a worker spreads its scenarios over several itself); slot_base,
    the first sandbox slot (and CPU) to use, for a caller that is itself one of several
    pool processes (a distributed worker, grader.distributed.worker).
    Outputs: one Outcome per submission, in input order.
    """
    cpus = usable_cpus()
    context = multiprocessing.get_context("fork")
    pending = deque(range(len(submissions)))
    free_slots = deque(range(slot_base, slot_base + jobs))
    running: dict[int, _Running] = {}
    outcomes: list[Outcome | None] = [None] * len(submissions)

    def finish(run: _Running, outcome: Outcome) -> None:
        run.conn.close()
        run.process.join(timeout=2)
        _kill(run.process)  # sandbox children left in the worker's group go with it
        run.process.join(timeout=5)
        del running[run.slot]
        free_slots.append(run.slot)
        outcomes[run.index] = outcome
        if on_done:
            on_done(outcome)

    try:
        while pending or running:
            while pending and free_slots:
                slot = free_slots.popleft()
                index = pending.popleft()
                receiver, sender = context.Pipe(duplex=False)
                cpu = cpus[slot % len(cpus)] if pin else None
                process = context.Process(
                    target=_worker, name=f"grader-worker-{slot}",
                    args=(sender, grade_fn, Path(submissions[index]), scenarios, Path(out_dir), options, slot, cpu, os.getpid()))
                with _stops_held():  # started and known to the cleanup below, or neither
                    process.start()
                    now = time.monotonic()
                    running[slot] = _Running(index, process, receiver, slot, now, now + wall_budget_s)
                sender.close()
                if on_start:
                    on_start(index)
            now = time.monotonic()
            timeout = max(0.0, min(r.deadline for r in running.values()) - now)
            waitables = [r.conn for r in running.values()] + [r.process.sentinel for r in running.values()]
            ready = set(multiprocessing.connection.wait(waitables, timeout=timeout))
            now = time.monotonic()
            for run in list(running.values()):
                if run.conn in ready or run.process.sentinel in ready:
                    finish(run, _collect(run, now))
                elif now >= run.deadline:
                    _kill(run.process)
                    finish(run, Outcome(run.index, False, None,
                                        f"grading took longer than its wall budget of {wall_budget_s:g} s "
                                        "and was stopped", None, now - run.started))
    finally:
        for run in list(running.values()):  # interrupted: leave no worker behind
            _kill(run.process)
            run.process.join(timeout=5)
    return outcomes  # type: ignore[return-value]


def _collect(run: _Running, now: float) -> Outcome:
    try:
        if run.conn.poll():
            kind, payload, errno = run.conn.recv()
            if kind == "ok":
                return Outcome(run.index, True, payload, None, None, now - run.started)
            return Outcome(run.index, False, None, payload, errno, now - run.started)
    except (EOFError, OSError):
        pass
    run.process.join(timeout=5)
    code = run.process.exitcode
    how = f"was killed by signal {-code}" if code is not None and code < 0 else f"exited with code {code}"
    return Outcome(run.index, False, None, f"the grading worker {how} before reporting a result",
                   None, now - run.started)


def _kill(process) -> None:
    if process.pid is None:
        return
    try:
        os.killpg(process.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    try:
        process.kill()
    except (ProcessLookupError, AttributeError, ValueError):
        pass
