"""Progress of a long job (a batch, a submission's scenarios): a one-line bar on a terminal, plain lines otherwise.

Written to stderr so that stdout stays free for a command's own output.
"""
from __future__ import annotations

import sys
import time


class Progress:
    """Counts started and finished jobs and shows them.

    Inputs: total, the number of jobs; enabled, None to decide by whether the
    stream is a terminal (bar) or not (plain lines), False for silence; stream, where to
    write (stderr by default).
    """

    def __init__(self, total: int, enabled: bool | None = None, stream=None):
        self.stream = stream or sys.stderr
        self.total = total
        self.done = 0
        self.running = 0
        self.enabled = enabled is not False
        self.bar = bool(enabled is None and getattr(self.stream, "isatty", lambda: False)())
        self.started = time.monotonic()

    def start(self, name: str) -> None:
        self.running += 1
        if self.bar:
            self._draw(f"grading {name}")

    def finish(self, name: str, summary: str) -> None:
        self.running -= 1
        self.done += 1
        if not self.enabled:
            return
        if self.bar:
            self._draw(f"{name}: {summary}")
        else:
            print(f"[{self.done}/{self.total}] {name}: {summary}", file=self.stream, flush=True)

    def close(self) -> None:
        if self.enabled and self.bar:
            self.stream.write("\n")
            self.stream.flush()

    def _draw(self, note: str) -> None:
        width = 30
        filled = int(width * self.done / max(1, self.total))
        elapsed = time.monotonic() - self.started
        line = (f"\r[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} "
                f"({self.running} running, {elapsed:.0f} s) {note}")
        self.stream.write(line[:120].ljust(120))
        self.stream.flush()
