"""The student's README: the handout asks for "a README file detailing anything we should be
aware of". It is found in the snapshot by name, read as text and capped, and shown escaped in
the report and linked from the class page; never run, never rendered as HTML or Markdown.
"""
from __future__ import annotations

import re
from pathlib import Path

MAX_BYTES = 20_000  # what a report shows of it; more is cut, and the report says so
_NAME = re.compile(r"readme(\.(md|markdown|txt|rst|text))?", re.I)
# every control character but tab and newline: a README is text to read, never to drive a terminal
_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f\x80-\x9f]")


def find_readme(directory: Path) -> Path | None:
    """The top-level README of a submission: README, README.md, readme.txt and the like, any case;
    of several, the first by name (README before README.md before README.txt)."""
    try:
        names = sorted(p.name for p in Path(directory).iterdir() if p.is_file() and _NAME.fullmatch(p.name))
    except OSError:
        return None
    return Path(directory) / min(names, key=lambda n: (len(n), n)) if names else None


def read_readme(directory: Path) -> dict | None:
    """{"file", "text", "bytes", "truncated"} of the submission's README, or None without one.

    text: at most MAX_BYTES of it, decoded as UTF-8 (what is not becomes U+FFFD), line ends
    made \\n, control characters other than tab and newline removed.
    """
    path = find_readme(directory)
    if path is None:
        return None
    try:
        size = path.stat().st_size
        with open(path, "rb") as f:
            data = f.read(MAX_BYTES)
    except OSError:
        return None
    text = data.decode("utf-8", "replace").replace("\r\n", "\n").replace("\r", "\n")
    return {"file": path.name, "text": _CONTROL.sub("", text), "bytes": size, "truncated": size > MAX_BYTES}
