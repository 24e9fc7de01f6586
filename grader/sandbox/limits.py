"""What a sandboxed scenario run may use: time per call, time per run, memory, output.

The defaults suit the course's scenarios (a 500 Hz controller, flights of up to
about 20 s); a scenario may override any field.
"""
from __future__ import annotations

from dataclasses import dataclass, fields, replace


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
    output_bytes: stdout + stderr the child may print, bytes; more stops the run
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
    output_bytes: int = 1 << 20
    capture_bytes: int = 64 << 10
    file_size_mb: int = 16
    scratch_mb: int = 64
    processes: int = 32
    open_files: int = 64

    def __post_init__(self):
        for f in fields(self):
            value = getattr(self, f.name)
            if not isinstance(value, (int, float)) or isinstance(value, bool) or not value > 0:
                raise ValueError(f"sandbox limit {f.name} must be a positive number, got {value!r}")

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
