"""Class-scale grading: many submissions in parallel, a class page and a gradebook CSV.

``grade_many`` is the whole multi-submission behaviour of ``grader grade``: it runs
``grader.grade.pipeline.grade_submission`` once per submission in worker processes, at
most ``jobs`` at a time, each pinned to its own CPU with its own sandbox slot, and writes,
when there is more than one submission, OUT/index.html (the class page), OUT/grades.csv
and the reports' one shared plotting library (grader.report.library.SHARED_FILE) beside
the per-student reports; a single submission's report carries its library inline.
"""
from __future__ import annotations

import os
from pathlib import Path

from ..grade.layout import WHAT_A_SUBMISSION_IS
from ..report.library import INLINE, Placement, shared, write_shared_library

from .classpage import class_page
from ..atomic import write_text_atomic
from .gradebook import grades_csv
from ..progress import Progress
from .ungradable import ungradable_result, write_ungradable_report
from .workers import Outcome, run_parallel

__all__ = ["grade_many", "BatchInputError", "default_wall_budget_s", "Outcome"]


class BatchInputError(ValueError):
    """The list of submissions cannot be graded as given (the message says why and how to fix it)."""


def default_wall_budget_s(scenarios) -> float:
    """Wall time one submission may take before its worker is stopped, s.

    Generous on purpose (the sandbox enforces the tight per-run limits); this budget only
    guarantees that a grading that hangs for any reason cannot stall the batch.
    Inputs: scenarios, the loaded scenarios. Output: seconds.
    """
    return 120.0 + 60.0 * len(scenarios)


def _check_submissions(submissions: list[Path]) -> list[Path]:
    paths = [Path(p) for p in submissions]
    if not paths:
        raise BatchInputError("no submission to grade: name one or more submission directories")
    seen: dict[str, Path] = {}
    for path in paths:
        if not path.is_dir():
            raise BatchInputError(f"{path}: not a directory; a submission is {WHAT_A_SUBMISSION_IS}")
        if path.name in seen:
            raise BatchInputError(f"{seen[path.name]} and {path} have the same name {path.name!r}; their "
                                  "reports would overwrite each other (rename one of them)")
        seen[path.name] = path
    return paths


def shared_library_dir(out_dir: Path, placement: Placement) -> Path:
    """The directory a shared placement names, from a report in out_dir/<name>/."""
    return Path(os.path.normpath(Path(out_dir) / "_" / placement.up))


def _summary(result: dict) -> str:
    if result.get("verdict") == "ungradable":
        return f"ungradable ({result.get('ungradable_reason')})"
    failed = [s["name"] for s in result.get("scenarios", []) if not s.get("passed")]
    score = f"{result.get('score', 0):g}/{result.get('max_score', 0):g}"
    return score + (f", failed: {', '.join(failed)}" if failed else ", all passed")


def grade_many(submissions: list[Path], scenarios, out_dir: Path, *, jobs: int | None = None,
               audience: str = "instructor", allow_weak_isolation: bool = False,
               progress: bool | None = None, wall_budget_s: float | None = None,
               grade_fn=None, snapshot=None, library: Placement | None = None,
               budget_s: float | None = None, attempt: int | None = None,
               params_file: str | None = None, hidden_feedback: str | None = None,
               class_outputs: bool = True, broker: str | None = None) -> list[dict]:
    """Grade many submissions in parallel.

    Inputs:
        submissions: submission directories (distinct names).
        scenarios: loaded scenarios (grader.scenarios.load_scenarios).
        out_dir: the report root; each student's report goes to out_dir/<name>/.
        jobs: worker processes at once; default os.cpu_count(), never more than the
            number of submissions.
        audience, allow_weak_isolation: passed to grade_submission.
        progress: None = a bar on a terminal, plain lines otherwise; False = silent.
        wall_budget_s: per-submission wall budget, s (default ``default_wall_budget_s``).
        grade_fn: what a worker calls instead of grade_submission (same signature); for
            supervising something other than the pipeline, e.g. in the batch's own tests.
        snapshot: for one submission only, its snapshot already taken (grader.grade.snapshot),
            graded as it is (the queue compares its hash with the job's first).
        library: where the reports find their plotting library; default: one shared copy
            in out_dir for several submissions (shared("..")), inline for one. A shared
            placement's file is written here, relative to out_dir/<name>/.
        budget_s: each submission's CPU budget for all its scenarios, s (grader.grade.budget).
        attempt: for one submission only, which of the student's attempts it is (the queue's count).
        params_file: the course's parameters file (grade_submission's), None for nanoplus.
        hidden_feedback: what each submission's files tell of a hidden scenario (grade_submission's).
        class_outputs: write the class page and grades.csv (the instructor's) for several submissions.
        broker: a Redis URL: each submission is graded by the ``grader worker`` processes on that
            broker instead of the local pool (grader.distributed; docs/distributed.md); None
            (the default) grades here. Raises grader.distributed.broker.BrokerError when the
            broker cannot be used, grader.distributed.coordinator.RemoteRefusal when a worker
            runs another grader version.
    Outputs: the results dicts, in input order; a submission the grader could not grade
        (worker died, budget exceeded, Ungradable raised) has verdict "ungradable" and a
        reason, and its report directory holds that results.json.
    Raises BatchInputError for an unusable list of submissions.
    """
    paths = _check_submissions(submissions)
    if snapshot is not None and len(paths) != 1:
        raise BatchInputError("a snapshot can be handed over for one submission only")
    requested = max(1, jobs or os.cpu_count() or 1)
    jobs = min(requested, len(paths))
    budget = default_wall_budget_s(scenarios) if wall_budget_s is None else float(wall_budget_s)
    out_dir = Path(out_dir)
    if broker is not None:  # before anything is written: a broker that cannot be used is a sentence
        from ..distributed.broker import broker_url, check_reachable
        check_reachable(broker_url(broker))
    if grade_fn is None and broker is None:
        from ..grade.pipeline import protect_grading
        from ..sandbox import probe_isolation
        protect_grading(paths, scenarios, out_dir)
        probe_isolation()  # once, here: every worker forked below inherits the result
    out_dir.mkdir(parents=True, exist_ok=True)
    options = {"audience": audience, "allow_weak_isolation": allow_weak_isolation}
    if snapshot is not None:
        options["snapshot"] = snapshot
    if budget_s is not None:
        options["budget_s"] = budget_s
    if attempt is not None:
        options["attempt"] = attempt
    if params_file is not None:
        options["params_file"] = params_file
    if hidden_feedback is not None:
        options["hidden_feedback"] = hidden_feedback
    # fewer submissions than CPUs (one student, say): each spreads its scenarios over the
    # spare CPUs, one pinned scenario worker per CPU, instead of leaving them idle
    spread = grade_fn is None and broker is None and requested // jobs > 1
    if spread:
        options["jobs"] = requested // jobs
    placement = library or (shared("..") if len(paths) > 1 else INLINE)
    if grade_fn is None:
        options["library"] = placement
        if placement.kind == "shared":
            # before any report that needs it: a report is never visible without its library
            write_shared_library(shared_library_dir(out_dir, placement))
    bar = Progress(len(paths), progress)
    results: list[dict | None] = [None] * len(paths)

    def done(outcome: Outcome) -> None:
        if outcome.ok:
            result = outcome.result
        else:
            result = ungradable_result(paths[outcome.index], scenarios, outcome.reason, audience=audience,
                                       submission_sha256=snapshot.sha256 if snapshot is not None else None)
            if outcome.errno is not None:
                result["ungradable_errno"] = outcome.errno
            result["attempt"] = attempt or 1
            try:
                write_ungradable_report(out_dir, result)
            except OSError as exc:  # e.g. the disk is full: the result is still returned
                result["ungradable_reason"] += f" (and its report could not be written: {exc.strerror})"
        results[outcome.index] = result
        bar.finish(paths[outcome.index].name, _summary(result))

    try:
        if broker is not None:
            from ..distributed.coordinator import run_distributed
            run_distributed(paths, scenarios, out_dir, options, broker=broker, wall_budget_s=budget,
                            on_start=lambda i: bar.start(paths[i].name), on_done=done)
        else:
            run_parallel(paths, scenarios, out_dir, options, jobs=jobs, wall_budget_s=budget, grade_fn=grade_fn,
                         on_start=lambda i: bar.start(paths[i].name), on_done=done, pin=not spread)
    finally:
        bar.close()
    if len(paths) > 1 and class_outputs:
        final = [r for r in results if r is not None]
        write_text_atomic(out_dir / "index.html", class_page(final))
        write_text_atomic(out_dir / "grades.csv", grades_csv(final))
    return results  # type: ignore[return-value]
