"""The coordinator's side: send each submission to the workers, record each answer once.

``run_distributed`` stands where grader.batch.workers.run_parallel stands in grade_many, with
the same Outcomes and callbacks, so that everything after it (the ungradable reports, the
class page, grades.csv, the queue's database) is what the local pool gets. What the
local pool's worker writes itself, the report directory, is written here from the answer:
the coordinator is the only writer.

Nothing twice: an answer is recorded for its (job, attempt) the first time it comes and
dropped after that, whatever the broker delivered twice. Nothing lost: a task stays in
Redis (append-only) until a worker acknowledges it after answering; while Redis restarts
the coordinator waits and polls again.
"""
from __future__ import annotations

import secrets
import sys
import time
from pathlib import Path
from typing import Callable

from ..batch.workers import Outcome
from .broker import TASK_NAME, BrokerError, broker_url, celery_app, check_reachable
from .payload import Refused, decode_file, pack_scenarios, pack_task

POLL_S = 0.05          # s between two looks at the answers: small beside one grading
MGET_CHUNK = 500       # answers asked for in one round trip
COLLECT_EVERY = 50     # tasks sent between two looks at the answers while a batch is sent


class RemoteRefusal(Exception):
    """A worker refused the batch's tasks for a reason that holds for all of them (another grader
    version, a wall budget not below its visibility timeout)."""


def _connection_errors() -> tuple:
    import kombu.exceptions
    import redis.exceptions
    return (redis.exceptions.ConnectionError, redis.exceptions.TimeoutError, kombu.exceptions.OperationalError,
            ConnectionError, OSError)


def _retrying(what: str, action: Callable, *, give_up_s: float = 600.0):
    """action(), again every second while the broker cannot be reached (it restarts), up to give_up_s."""
    errors = _connection_errors()
    start, told = time.monotonic(), False
    while True:
        try:
            return action()
        except errors as exc:
            if time.monotonic() - start > give_up_s:
                raise BrokerError(f"the broker stayed unreachable for {give_up_s:g} s while {what} "
                                  f"({exc}); the jobs not recorded are still queued: grade again") from None
            if not told:
                print(f"grader: the broker cannot be reached while {what} ({exc}); waiting for it", file=sys.stderr)
                told = True
            time.sleep(1.0)


def travelling_options(options: dict) -> dict:
    """The grade_submission keywords a task carries (the snapshot travels as files, not as an option)."""
    keep = ("audience", "allow_weak_isolation", "library", "budget_s", "attempt", "params_file", "hidden_feedback")
    return {k: v for k, v in options.items() if k in keep}


def write_report_files(report_dir: Path, files: list[dict]) -> None:
    """The answer's report files under report_dir, each atomically (results.json last)."""
    from ..atomic import write_bytes_atomic
    decoded = [decode_file(entry, f"the report of {report_dir.name}") for entry in files]
    decoded.sort(key=lambda pair: pair[0] == b"results.json")
    for rel, data in decoded:
        target = Path(report_dir) / rel.decode("utf-8", "surrogateescape")
        target.parent.mkdir(parents=True, exist_ok=True)
        write_bytes_atomic(target, data)


class Collector:
    """Answers in, Outcomes out, each (job, attempt) once.

    Inputs: names, the job of each index (the submission's name); out_dir, the report root;
    on_done, called with each Outcome once.
    """

    def __init__(self, names: list[str], attempt: int, out_dir: Path, on_done: Callable | None):
        self.index = {(name, attempt): i for i, name in enumerate(names)}
        self.out_dir = Path(out_dir)
        self.on_done = on_done
        self.started: dict[int, float] = {}
        self.outcomes: list[Outcome | None] = [None] * len(names)
        self.duplicates = 0

    def record(self, answer: dict) -> bool:
        """Record one answer; False for a duplicate (or one of no job of this batch), dropped."""
        key = (answer.get("job"), answer.get("attempt"))
        i = self.index.get(key)
        if i is None or self.outcomes[i] is not None:
            self.duplicates += 1
            return False
        wall = time.monotonic() - self.started.get(i, time.monotonic())
        kind = answer.get("kind")
        if kind == "graded":
            results = answer["results"]
            if results.get("submission") != key[0]:
                outcome = Outcome(i, False, None, f"a worker answered for {results.get('submission')!r} instead of "
                                  f"{key[0]!r}; the answer was dropped", None, wall)
            else:
                try:
                    write_report_files(self.out_dir / key[0], answer.get("files") or [])
                    outcome = Outcome(i, True, results, None, None, wall)
                except Refused as exc:
                    outcome = Outcome(i, False, None, str(exc), None, wall)
        elif kind == "refused" and answer.get("why") in ("version", "budget"):
            # the same for every task of the batch: stop with the sentence rather than fail them all
            raise RemoteRefusal(answer.get("reason"))
        elif kind == "refused":
            host = (answer.get("worker") or {}).get("host", "a worker")
            outcome = Outcome(i, False, None, f"{host} refused the task: {answer.get('reason')}", None, wall)
        else:
            outcome = Outcome(i, False, None, answer.get("reason") or "the worker gave no reason",
                              answer.get("errno"), wall)
        self.outcomes[i] = outcome
        if self.on_done:
            self.on_done(outcome)
        return True


def _read(given, path: Path):
    """(Snapshot, contents for pack_task) of one submission.

    given: a snapshot the caller took (the queue, which compared its hash with the job's),
    sent from its copy; a refused one is read again from its source (its copy may hold a
    partial file the hash does not cover), when the source still hashes the same.
    """
    from ..grade.snapshot import read_submission
    if given is None:
        return read_submission(path)
    if given.valid:
        return given, None
    again, contents = read_submission(given.source, name=given.name)
    return (again, contents) if again.sha256 == given.sha256 else (given, None)


def _answers(app, task_ids: list[str]) -> dict[str, dict]:
    """The stored answers among task_ids: {task id: answer} (a failed task becomes an ungradable answer)."""
    backend = app.backend
    found = {}
    for start in range(0, len(task_ids), MGET_CHUNK):
        chunk = task_ids[start:start + MGET_CHUNK]
        values = backend.client.mget([backend.get_key_for_task(t) for t in chunk])
        for task_id, value in zip(chunk, values):
            if value is None:
                continue
            meta = backend.decode_result(value)
            if meta.get("status") == "SUCCESS":
                found[task_id] = meta["result"]
            elif meta.get("status") in ("FAILURE", "REVOKED"):
                found[task_id] = {"kind": "ungradable", "reason": f"the worker's task failed: {meta.get('result')}"}
    return found


def run_distributed(submissions: list[Path], scenarios, out_dir: Path, options: dict, *, broker: str,
                    wall_budget_s: float, on_start: Callable[[int], None] | None = None,
                    on_done: Callable[[Outcome], None] | None = None, send: Callable | None = None) -> list[Outcome]:
    """Grade every submission on the broker's workers; the Outcomes of run_parallel, in input order.

    Inputs: submissions, directories (distinct names); scenarios, loaded; out_dir, the
    report root; options, grade_submission's keywords (a ``snapshot`` for a single
    submission is sent as it is); broker, the URL as given; wall_budget_s, s, each grading's
    budget (the worker enforces it); on_start/on_done, progress callbacks; send, how one task
    goes out (default: Celery's send_task; a seam for sending a message twice).
    Raises BrokerError (broker unusable: a sentence), RemoteRefusal (another grader version).
    """
    url = broker_url(broker)
    check_reachable(url)
    app = celery_app(url)
    paths = [Path(p) for p in submissions]
    attempt = int(options.get("attempt") or 1)
    given = options.get("snapshot")
    sent_options = travelling_options(options)
    names = [given.name] if given is not None else [p.name for p in paths]
    collector = Collector(names, attempt, out_dir, on_done)
    run = secrets.token_hex(8)
    producer = app.producer_pool.acquire(block=True)  # one connection for every task of the batch
    send = send or (lambda task, task_id: app.send_task(TASK_NAME, args=[task], task_id=task_id, producer=producer))
    packed_scenarios = pack_scenarios(scenarios)
    waiting: dict[str, int] = {}

    def collect() -> int:
        """Record the answers stored so far; how many."""
        answers = _retrying("waiting for results", lambda: _answers(app, list(waiting)))
        for task_id, answer in answers.items():
            answer.setdefault("job", names[waiting[task_id]])  # a task that failed outright names none
            answer.setdefault("attempt", attempt)
            collector.record(answer)
            del waiting[task_id]
        if answers:  # recorded: the broker need not keep them (one not recorded expires in 7 days)
            _retrying("clearing recorded results", lambda: app.backend.client.delete(
                *[app.backend.get_key_for_task(t) for t in answers]))
        return len(answers)

    try:
        for i, path in enumerate(paths):
            # what is sent is what was hashed: read once, kept in memory, never copied to this disk
            snap, contents = _read(given, path)
            task = pack_task(snap, scenarios, job=names[i], attempt=attempt, options=sent_options,
                             wall_budget_s=wall_budget_s, packed_scenarios=packed_scenarios, contents=contents)
            task_id = f"quadgrader-{run}-{i}"
            _retrying("sending a job", lambda: send(task, task_id))
            waiting[task_id] = i
            collector.started[i] = time.monotonic()
            if on_start:
                on_start(i)
            if i % COLLECT_EVERY == COLLECT_EVERY - 1:
                collect()  # a long batch: its first answers are recorded (and mailed) while it is sent
        while waiting:
            if not collect():
                time.sleep(POLL_S)
    finally:
        producer.release()
        app.close()
    return collector.outcomes  # type: ignore[return-value]
