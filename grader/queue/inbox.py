"""Reading the inbox: which subdirectories are whole submissions ready to grade.

A submission still being copied must not be graded half-way. It is recognised by:
  - a marker file ``.incomplete`` (or ``.copying``) inside it, which an upload tool
    creates first and removes last; or
  - a file changed less than ``settle_s`` seconds ago (the copy is still writing).
Such a submission is noted as ``waiting`` and looked at again on the next scan. Once it
is stable it is graded as it is: missing modules are the student's fault and become a
grade (import_error), and if the rest arrives later, the changed content is a new job.
"""
from __future__ import annotations

import hashlib
import os
import time
from dataclasses import dataclass
from pathlib import Path

from ..grade.layout import api_files_missing

MARKERS = (".incomplete", ".copying")


@dataclass(frozen=True)
class Candidate:
    """One inbox subdirectory. ready: gradable now; detail: why not, or what is odd about it."""

    name: str
    path: Path
    ready: bool
    detail: str | None


def newest_change(path: Path) -> float:
    """The latest mtime (s since the epoch) of the directory or anything below it."""
    newest = path.stat().st_mtime
    for root, dirs, files in os.walk(path):
        dirs[:] = [d for d in dirs if d != "__pycache__"]
        for name in dirs + files:
            try:
                newest = max(newest, os.lstat(os.path.join(root, name)).st_mtime)
            except FileNotFoundError:  # removed while we looked: still changing
                return time.time()
    return newest


def scan_inbox(inbox: Path, *, settle_s: float, now: float | None = None) -> list[Candidate]:
    """Every subdirectory of the inbox, sorted by name, with its readiness.

    Inputs: inbox, the directory; settle_s, how long (s) a submission must be unchanged;
    now, the current time (s since the epoch; default time.time()).
    Outputs: the candidates (names starting with "." are ignored).
    """
    now = time.time() if now is None else now
    found = []
    for path in sorted(Path(inbox).iterdir()):
        if path.name.startswith("."):
            continue
        if path.is_symlink():
            # never walked (it may point anywhere); graded at once, and its snapshot refuses it
            found.append(Candidate(path.name, path, True, "a symbolic link, not a directory: refused when graded"))
            continue
        if not path.is_dir():
            continue
        marker = next((m for m in MARKERS if (path / m).exists()), None)
        if marker:
            found.append(Candidate(path.name, path, False, f"still being copied (marker file {marker})"))
            continue
        age = now - newest_change(path)
        if age < settle_s:
            found.append(Candidate(path.name, path, False,
                                   f"changed {max(age, 0):.1f} s ago; waiting until it is unchanged for {settle_s:g} s"))
            continue
        missing = api_files_missing(path)
        detail = f"missing {', '.join(missing)}: graded as submitted" if missing else None
        found.append(Candidate(path.name, path, True, detail))
    return found


def scenarios_sha256(scenarios) -> str:
    """One hash for a scenario set: over the sorted (name, file sha256) pairs."""
    digest = hashlib.sha256()
    for name, sha in sorted((s.name, s.sha256) for s in scenarios):
        digest.update(f"{name}\0{sha}\n".encode())
    return digest.hexdigest()
