"""What a sandboxed scenario run may use (time per call, time per run, memory, output), and
what the grader copies of a submission directory before anything reads it.

``Limits``: the defaults suit the course's scenarios (a 500 Hz controller, flights of up
to about 20 s); a scenario may override any field. ``SubmissionLimits``: the snapshot of
the student's directory (grader.grade.snapshot), one per grading.
"""
from __future__ import annotations

from dataclasses import dataclass, fields, replace


def _require_positive(limits, what: str, types: tuple, kind: str) -> None:
    for f in fields(limits):
        value = getattr(limits, f.name)
        if not isinstance(value, types) or isinstance(value, bool) or not value > 0:
            raise ValueError(f"{what} {f.name} must be a positive {kind}, got {value!r}")


@dataclass(frozen=True)
class Limits:
    """Limits of one scenario run in the sandbox.

    controller_call_s: wall time one controller call may take, s
    trajectory_call_s: wall time one trajectory call may take, s
    import_s: wall time from start until the student's modules are imported, s
    overrun_grace_s: how long a call past its deadline is still watched, so the
        message can say how long it really took, s
    run_wall_s: wall time of the whole run (start to the last reply), s
    cpu_s: CPU time of the child, s (RLIMIT_CPU)
    memory_mb: address space of the child, MiB (RLIMIT_AS)
    output_bytes: stdout + stderr the child may print, bytes; more stops the run. Generous:
        a Matlab line left without its semicolon prints on every call, some 100 bytes 500
        times a second, a megabyte in a helix; only a runaway print fills this
    capture_bytes: how much of each of stdout and stderr is kept for the report, bytes
    file_size_mb: largest file the child may write, MiB (RLIMIT_FSIZE)
    scratch_mb: size of the private scratch directory, MiB
    processes: processes and threads of the child's uid (RLIMIT_NPROC)
    open_files: open file descriptors (RLIMIT_NOFILE)
    """

    controller_call_s: float = 0.050
    trajectory_call_s: float = 0.050
    import_s: float = 5.0
    overrun_grace_s: float = 1.0
    run_wall_s: float = 120.0
    cpu_s: float = 60.0
    memory_mb: int = 1024
    output_bytes: int = 8 << 20
    capture_bytes: int = 64 << 10
    file_size_mb: int = 16
    scratch_mb: int = 64
    processes: int = 32
    open_files: int = 64

    def __post_init__(self):
        _require_positive(self, "sandbox limit", (int, float), "number")

    @classmethod
    def for_flight(cls, t_final_s: float, **overrides) -> "Limits":
        """Defaults scaled to a flight of t_final_s seconds of simulated time.

        The whole-run wall and CPU limits allow 5 s per simulated second (a 500 Hz
        controller at the 50 ms deadline could not use that) plus start-up, and
        never less than 30 s.
        """
        budget = max(30.0, 5.0 * float(t_final_s) + 10.0)
        base = cls(run_wall_s=budget, cpu_s=budget)
        return replace(base, **overrides)

    @classmethod
    def from_mapping(cls, data: dict, where: str = "limits") -> "Limits":
        """Limits from a scenario's mapping; unknown keys are an error naming the key."""
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ValueError(f"{where}: unknown sandbox limit(s) {unknown}; known: {sorted(known)}")
        return cls(**data)


@dataclass(frozen=True)
class SubmissionLimits:
    """What the snapshot of a submission directory may hold (grader.grade.snapshot).

    The grader reads the student's directory with its own privileges before the sandbox
    starts, so these bound what that costs the grader; each one broken is a sentence that
    names the path and the limit, and the verdict ``invalid_submission``.

    max_total_mb: all files together, MiB. Stops a submission that would fill the
        grading machine's disk with copies (a class graded in parallel, each copied)
        and take minutes to hash.
    max_file_mb: one file, MiB. Stops a huge data file, or a sparse one that claims
        terabytes, before a byte of it is read.
    max_files: files and directories listed, skipped ones counted, all levels together.
        Stops a tree of countless small files that would keep the grader listing and
        copying (and, in the queue, re-hashing on every scan).
    max_depth: directory levels below the submission's own. Stops a tree nested so
        deep that paths outgrow what tools and reports can show.
    """

    max_total_mb: int = 20
    max_file_mb: int = 5
    max_files: int = 2000
    max_depth: int = 16

    def __post_init__(self):
        _require_positive(self, "submission limit", (int,), "integer")

    @property
    def max_total_bytes(self) -> int:
        return self.max_total_mb << 20

    @property
    def max_file_bytes(self) -> int:
        return self.max_file_mb << 20
