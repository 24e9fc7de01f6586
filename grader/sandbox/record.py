"""The run record: what one sandboxed scenario run used and why it stopped."""
from __future__ import annotations

import statistics
from dataclasses import asdict, dataclass, field

# why a run stopped (record["stopped_by"])
STOP_REASONS = ("finished", "deadline", "cpu_limit", "memory_limit", "output_limit",
                "protocol", "crashed", "student_error", "grader")


@dataclass
class RunRecord:
    """cpu_s, s; wall_s, s; max_rss_mb, MiB; call times in ms; output in bytes."""

    isolation: list = field(default_factory=list)
    weakened: bool = False
    uid: int | None = None
    cpu: int | None = None
    cpu_s: float = 0.0
    wall_s: float = 0.0
    start_s: float = 0.0
    max_rss_mb: float = 0.0
    exit_code: int | None = None
    signal: str | None = None
    stopped_by: str = "finished"
    calls: int = 0
    call_ms_median: float = 0.0
    call_ms_max: float = 0.0
    stdout_bytes: int = 0
    stderr_bytes: int = 0
    survivors: int = 0
    queued_credit_s: float = 0.0  # late replies forgiven: time the machine kept child or grader waiting for a CPU
    disk_credit_s: float = 0.0  # late replies forgiven: time the child spent blocked on the disk
    probe: dict | None = None  # the startup probe's result, where the layer set rests on one (container)

    def set_calls(self, durations_s: list) -> None:
        self.calls = len(durations_s)
        if durations_s:
            self.call_ms_median = 1e3 * statistics.median(durations_s)
            self.call_ms_max = 1e3 * max(durations_s)

    def as_dict(self) -> dict:
        return asdict(self)
