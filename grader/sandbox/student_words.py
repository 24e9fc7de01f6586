"""The student's own words in a verdict sentence: decoded, cleaned, checked and capped.

A TEXT record from the child (grader/sandbox/protocol.py) carries what only the
child can know: an exception's type and text, and where in the submission it was
raised. It comes from the student's process, so every field is untrusted: it is
decoded with replacement, stripped of control characters, matched against what
such a field can look like and cut to a length a sentence can carry. A field that
fails its check is left out, never passed on.
"""
from __future__ import annotations

import re
import unicodedata

from . import protocol as P

MESSAGE_CHARS = 200   # an exception's text in a sentence; the whole of it is in the student's output
VALUE_CHARS = 120     # a parameter value the student set (a 3x3 matrix fits)
_TYPE = re.compile(r"[A-Za-z_][A-Za-z0-9_.:-]{0,79}")  # Python class names, Octave identifiers (Octave:undefined-function)
# a file of the submission: relative, no parent steps, ending in a source suffix
_FILE = re.compile(r"(?!/)(?!.*(?:^|/)\.\.(?:/|$))[\w .+/-]{1,160}\.(?:py|m)")
_LINE = re.compile(r"[1-9][0-9]{0,6}")


def clean(text: str, cap: int) -> str:
    """text on one line: control and format characters become spaces, runs of space one, cut to cap."""
    out = "".join(" " if unicodedata.category(c) in ("Cc", "Cf", "Zl", "Zp") else c for c in text)
    out = " ".join(out.split())
    if len(out) > cap:
        out = out[:cap - 1].rstrip() + "\u2026"
    return out


def exception_record(records: list) -> dict | None:
    """The checked fields of the first exception record, or None: type, message, file, line."""
    for kind, data in records:
        if kind != P.TEXT_EXCEPTION:
            continue
        fields = (P.text_fields(data) + ["", "", "", ""])[:4]
        type_, message, file_, line = (clean(f, 400) for f in fields)
        return {
            "type": type_ if _TYPE.fullmatch(type_) else "",
            "message": clean(message, MESSAGE_CHARS),
            "file": file_ if _FILE.fullmatch(file_) else "",
            "line": int(line) if _LINE.fullmatch(line) else None,
        }
    return None


def where(record: dict | None) -> str:
    """' (controller.py line 29)', ' (controller.py)' or '' from an exception record."""
    if not record or not record["file"]:
        return ""
    return f" ({record['file']} line {record['line']})" if record["line"] else f" ({record['file']})"


def exception_words(record: dict | None, fallback_type: str) -> str:
    """'TypeError: its text (controller.py line 29)'; the numbers' class when the record has none."""
    if record is None:
        return fallback_type
    type_ = fallback_type if fallback_type not in ("", "an exception of its own class") else (
        record["type"] or fallback_type)
    words = f"{type_}: {record['message']}" if record["message"] else type_
    return words + where(record)


def param_records(records: list, known: set) -> list:
    """(name, value text) for each TEXT_PARAM record whose name is a known physical parameter."""
    out = []
    for kind, data in records:
        if kind != P.TEXT_PARAM:
            continue
        fields = (P.text_fields(data) + ["", ""])[:2]
        name, value = clean(fields[0], 40), clean(fields[1], VALUE_CHARS)
        if name in known and (name, value) not in out:
            out.append((name, value))
    return out


def note_records(records: list, known: set) -> list:
    """(kind, words) for each TEXT_NOTE record of a known kind; words cleaned and capped."""
    out = []
    for kind, data in records:
        if kind != P.TEXT_NOTE:
            continue
        fields = P.text_fields(data)
        note = clean(fields[0], 40)
        words = clean(" ".join(fields[1:]), MESSAGE_CHARS)
        if note in known and (note, words) not in out:
            out.append((note, words))
    return out
