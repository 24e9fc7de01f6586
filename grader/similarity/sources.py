"""Which files of a submission (or of the starter) are compared, and how each is read as text.

Only source files count: ``.py`` and ``.m``, in any folder, whatever their names (a student's
``controller_v2.m`` is compared like their ``controller.m``). Each is read as UTF-8; what is
not (a Matlab file saved in Windows-1252, say) is read with the undecodable bytes shown as
U+FFFD, which changes nothing compared (those bytes sit in comments and strings) and is said
in a note. A file that is not text (it holds NUL bytes) or is larger than any hand-written
controller is left out, and a note names it and says why.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from .tokens import LANGUAGE_OF_SUFFIX

MAX_SOURCE_BYTES = 256 * 1024  # a long hand-written controller is some 10 kB; more is data or generated


@dataclass(frozen=True)
class SourceText:
    """One source file read for comparison.

    path: relative to the submission, with /; language: "python" or "matlab";
    text: its content, line ends made \\n (region offsets count characters of this text);
    note: a sentence about how it was read, or None.
    """

    path: str
    language: str
    text: str
    note: str | None = None


def source_paths(root: Path) -> list[Path]:
    """Every .py and .m file under root, sorted by relative path (so the order never varies)."""
    root = Path(root)
    return sorted((p for p in root.rglob("*") if p.suffix in LANGUAGE_OF_SUFFIX and p.is_file()),
                  key=lambda p: p.relative_to(root).as_posix())


def read_source(path: Path, relative: str) -> SourceText | str:
    """The file at ``path`` (named ``relative`` in notes) as SourceText, or, when it is left
    out, the sentence that says why and what to do."""
    language = LANGUAGE_OF_SUFFIX[Path(path).suffix]
    try:
        size = Path(path).stat().st_size
        if size > MAX_SOURCE_BYTES:
            return (f"{relative}: not compared: {size:,} bytes, more than the {MAX_SOURCE_BYTES:,} of any "
                    "hand-written source file (generated code or data? keep it out of the submission)")
        data = Path(path).read_bytes()
    except OSError as exc:
        return f"{relative}: not compared: it could not be read ({exc.strerror or exc})"
    if b"\0" in data:
        return f"{relative}: not compared: it is not text (it holds NUL bytes); is it a {Path(path).suffix} file?"
    note = None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        text = data.decode("utf-8", "replace")
        note = (f"{relative}: not UTF-8 (byte {exc.start}); read with what is not shown as "
                "\N{REPLACEMENT CHARACTER}, which changes no figure; save it as UTF-8 to see those characters")
    if text.startswith("\ufeff"):
        text = text[1:]
    return SourceText(relative, language, text.replace("\r\n", "\n").replace("\r", "\n"), note)
