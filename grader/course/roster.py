"""The roster: a CSV file that maps each submission name to the student's e-mail address.

    submission,email,name
    alice,alice@seas.upenn.edu,Alice Liddell
    bob,bob@seas.upenn.edu

The first line names the columns (``submission`` and ``email`` required, ``name`` optional,
in any order; other columns are ignored, so a registrar's export can be used as it is once
its columns are named). Blank lines and lines starting with ``#`` are skipped. A line that
is wrong (too many or too few fields, an empty name, an address that is not one, a name
listed twice) is reported as ``FILE:LINE: what is wrong; how to fix it`` and left out; every
other line is used, so one typo never holds up the rest of the class.
"""
from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field
from email.errors import HeaderParseError
from email.headerregistry import Address
from email.utils import formataddr
from pathlib import Path

REQUIRED = ("submission", "email")


class RosterError(Exception):
    """The roster file as a whole cannot be used (unreadable, or no header naming the columns)."""


@dataclass(frozen=True)
class Student:
    """One roster line. submission: the inbox directory's name; email: the address; name: for the greeting."""

    submission: str
    email: str
    name: str
    line: int

    @property
    def recipient(self) -> str:
        """'Alice Liddell <alice@example.edu>', or the bare address without a name."""
        return formataddr((self.name, self.email)) if self.name else self.email


@dataclass
class Roster:
    """The students by submission name, and one sentence per line that was left out."""

    path: Path
    students: dict[str, Student] = field(default_factory=dict)
    problems: list[str] = field(default_factory=list)

    def get(self, submission: str) -> Student | None:
        return self.students.get(submission)


def check_address(text: str) -> str | None:
    """None when text is one plain e-mail address (local@domain), else what is wrong with it."""
    if not text:
        return "the e-mail address is empty"
    if any(c.isspace() for c in text) or "<" in text or "," in text:
        return f"{text!r} is not one plain address (no spaces, names or commas)"
    try:
        address = Address(addr_spec=text)
    except (HeaderParseError, ValueError, IndexError) as exc:
        return f"{text!r} is not an e-mail address ({exc})"
    if not address.username or not address.domain or address.addr_spec != text:
        return f"{text!r} is not an e-mail address (it needs the form name@domain)"
    return None


def read_roster(path: Path) -> Roster:
    """Read the roster CSV (UTF-8, a spreadsheet's byte-order mark allowed).

    Raises RosterError when the file cannot be read or its header lacks a required column.
    """
    path = Path(path)
    try:
        text = path.read_bytes().decode("utf-8-sig")
    except OSError as exc:
        raise RosterError(f"{path}: cannot read the roster ({exc.strerror or exc}); check the path "
                          "the course file gives under 'roster'") from None
    except UnicodeDecodeError as exc:
        raise RosterError(f"{path}: not UTF-8 text (byte {exc.start}); save the roster as UTF-8 CSV") from None
    roster = Roster(path)
    header: dict[str, int] | None = None
    width = 0
    for number, fields in _lines(text):
        if header is None:
            header, width = _header(path, number, fields)
            continue
        where = f"{path}:{number}"
        if len(fields) != width:
            roster.problems.append(f"{where}: has {len(fields)} field(s) but the header names {width}; "
                                   "write one line per student as submission,email"
                                   + (" (quote a field that holds a comma)" if len(fields) > width else ""))
            continue
        name = fields[header["submission"]].strip()
        email = fields[header["email"]].strip()
        full_name = fields[header["name"]].strip() if "name" in header else ""
        if not name or "/" in name or name.startswith("."):
            roster.problems.append(f"{where}: submission {name!r} cannot be the name of an inbox directory; "
                                   "write the student's submission name, e.g. alice")
            continue
        wrong = check_address(email)
        if wrong:
            roster.problems.append(f"{where}: {wrong}; write the student's address, e.g. alice@example.edu")
            continue
        first = roster.students.get(name)
        if first is not None:
            roster.problems.append(f"{where}: submission {name!r} is listed again (first on line {first.line}, "
                                   "which is used); keep one line per submission")
            continue
        roster.students[name] = Student(name, email, full_name, number)
    if header is None:
        raise RosterError(f"{path}:1: the roster is empty; its first line names the columns "
                          "(submission,email), then one line per student")
    return roster


def _lines(text: str):
    """(line number, fields) for every line that is not blank or a comment."""
    reader = csv.reader(io.StringIO(text), skipinitialspace=True)
    while True:
        try:
            fields = next(reader)
        except StopIteration:
            return
        except csv.Error as exc:
            raise RosterError(f"line {reader.line_num}: {exc}; check the quotes on that line") from None
        if not fields or all(not f.strip() for f in fields) or fields[0].lstrip().startswith("#"):
            continue
        yield reader.line_num, fields


def _header(path: Path, number: int, fields: list[str]) -> tuple[dict[str, int], int]:
    names = [f.strip().lower() for f in fields]
    if len(names) == 1 and (";" in names[0] or "\t" in names[0]):
        raise RosterError(f"{path}:{number}: the columns are separated by "
                          f"{'semicolons' if ';' in names[0] else 'tabs'}; save the roster with commas "
                          "(CSV, comma-separated)")
    missing = [c for c in REQUIRED if c not in names]
    if missing:
        raise RosterError(f"{path}:{number}: the first line must name the columns, and it lacks "
                          f"{' and '.join(repr(m) for m in missing)} (it reads {','.join(fields)!r}); "
                          "write a first line such as: submission,email,name")
    return {name: names.index(name) for name in names if name in ("submission", "email", "name")}, len(names)


__all__ = ["Roster", "RosterError", "Student", "check_address", "read_roster"]
