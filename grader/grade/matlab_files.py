"""What a Matlab file of a submission is, read as text (nothing of it is run here).

``read_m_file(path)`` tells a function file (and the name its first line gives the
function) from a script, an empty file and a file that is not text at all; the
sentences that say what to change are built from its answer (grader/grade/layout.py).
Syntax errors are for Octave to find, inside the sandbox.

``forbidden(submission)`` lists the files a Matlab submission may not hold, each with
its sentence: compiled code, which would run outside Octave's interpreter, and files
through which Octave itself would run or replace code before the grader's bootstrap
could (builtin.m, PKG_ADD, overloads of Octave's built-in classes).
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

SCAN_BYTES = 1 << 20  # of each file: a function line further down than 1 MiB is not looked for

# What each API function's first line should be, for sentences that say what to write.
SIGNATURES = {
    "controller": "function [F, M, trpy, drpy] = controller(qd, t, qn, params)",
    "circle": "function desired_state = circle(t, qn)",
    "diamond": "function desired_state = diamond(t, qn)",
    "nanoplus": "function params = nanoplus()",
}

_BINARY_KINDS = (
    (b"PK\x03\x04", "a zip archive (a Live Script .mlx, or a Word document?)"),
    (b"%PDF", "a PDF document"),
    (b"MATLAB 5.0 MAT-file", "a MAT data file"),
    (b"\x7fELF", "a compiled program"),
    (b"{\\rtf", "a rich-text document"),
    (b"\xd0\xcf\x11\xe0", "an old Word document"),
)
_BLOCK_COMMENT = re.compile(r"^[ \t]*[%#]\{[ \t]*$.*?^[ \t]*[%#]\}[ \t]*$", re.M | re.S)
_LINE_COMMENT = re.compile(r"[%#].*$", re.M)
_CONTINUATION = re.compile(r"(\.\.\.[^\n]*|\\[ \t]*)\n")  # Matlab's ..., Octave's trailing backslash
_FUNCTION_LINE = re.compile(r"function\b\s*(?:(?:\[[^\]]*\]|[A-Za-z]\w*)\s*=\s*)?([A-Za-z]\w*)")
_BUILTIN_CLASSES = {"double", "single", "char", "logical", "cell", "struct", "function_handle",
                    "int8", "int16", "int32", "int64", "uint8", "uint16", "uint32", "uint64"}
_COMPILED = re.compile(r"\.(mex\w*|oct)$", re.I)


@dataclass(frozen=True)
class MFile:
    """kind: "function", "script", "empty" or "binary"; name: the function's name as its
    first line gives it (kind "function"); what: for "binary", what the bytes look like."""

    kind: str
    name: str = ""
    what: str = ""


def _code(data: bytes) -> tuple[str, str]:
    """(the code without comments, its continuations joined; its first line) of a file's bytes."""
    text = data.decode("utf-8", "replace").replace("\r\n", "\n").replace("\r", "\n")
    code = _CONTINUATION.sub(" ", _LINE_COMMENT.sub("", _BLOCK_COMMENT.sub("", text)))
    return code, next((line.strip() for line in code.split("\n") if line.strip()), "")


def _read(path: Path) -> bytes:
    with open(path, "rb") as f:
        return f.read(SCAN_BYTES)


def read_m_file(path: Path) -> MFile:
    """What the .m file at path is. OSError when it cannot be read."""
    data = _read(path)
    for magic, what in _BINARY_KINDS:
        if data.startswith(magic):
            return MFile("binary", what=what)
    controls = sum(1 for b in data if b < 9 or 13 < b < 32 and b != 27)
    if b"\0" in data or controls > max(4, len(data) // 100):
        return MFile("binary", what="binary data")
    code, first = _code(data)
    if not first:
        return MFile("empty")
    found = _FUNCTION_LINE.match(first)
    if found is None:
        return MFile("script")
    return MFile("function", name=found.group(1))


def signature(role: str, name: str | None = None) -> str:
    """The first line an API file should have; name: the file's own name where the course calls
    it otherwise (a parameters file drone250x.m for the nanoplus role)."""
    line = SIGNATURES.get(role, f"function ... = {role}(...)")
    return line if name is None or name == role else line.replace(f" {role}(", f" {name}(")


def problem_sentence(name: str, path: Path, found: MFile, role: str | None = None) -> str | None:
    """The sentence for an API file that is no function file, or None when it is one."""
    signature_line = signature(role or name, name)
    if found.kind == "binary":
        return (f"{path.name} is not a text file (it looks like {found.what}): save the Matlab code "
                f"as plain text, starting with the line {signature_line}")
    if found.kind == "empty":
        return f"{path.name} is empty: write the function in it, starting with the line {signature_line}"
    if found.kind == "script":
        return (f"{path.name} is a script, not a function, so the grader cannot call it with arguments: "
                f"make its first line {signature_line}")
    return None


def name_note(name: str, path: Path, found: MFile) -> str | None:
    """The note for a function whose first line names it otherwise than its file."""
    if found.kind != "function" or found.name == name:
        return None
    return (f"{path.name} defines function {found.name}; Matlab, and the grader, call it by its file name, "
            f"{name} (rename the function to {name} to match)")


_NO_INPUT_FUNCTION = re.compile(r"function\b\s*(?:(\[[^\]]*\]|[A-Za-z]\w*)\s*=\s*)?([A-Za-z]\w*)\s*(?:\(\s*\))?\s*$")
_SETS_VEHICLE_FIELD = re.compile(r"^[ \t]*([A-Za-z]\w*)\.(mass|grav|gravity|I|arm_length|maxF|minF)\s*=", re.M)


def parameters_function(path: Path) -> str | None:
    """The function name when the .m file at path is a parameters file: a function of no input
    whose output gets the vehicle's fields (params.mass = ...), as the course's nanoplus.m is;
    else None. OSError when it cannot be read."""
    if read_m_file(path).kind != "function":
        return None
    code, first = _code(_read(path))
    found = _NO_INPUT_FUNCTION.match(first)
    if found is None or not _SETS_VEHICLE_FIELD.search(code):
        return None
    return found.group(2)


_SIGNATURE_LINE = re.compile(r"function\b\s*(?:(\[[^\]]*\]|[A-Za-z]\w*)\s*=\s*)?([A-Za-z]\w*)\s*(?:\(([^)]*)\))?")
# how many inputs each API function is called with, and the names the handout gives them
CALLED_WITH = {"controller": ("qd", "t", "qn", "params"), "circle": ("t", "qn"), "diamond": ("t", "qn")}


def signature_of(path: Path) -> tuple[str, tuple, tuple] | None:
    """(name, outputs, inputs) of the first function line of a .m file, or None when it has none.
    OSError when it cannot be read."""
    _, first = _code(_read(path))
    found = _SIGNATURE_LINE.match(first)
    if found is None:
        return None
    outputs = tuple(w for w in re.split(r"[\s,\[\]]+", found.group(1) or "") if w)
    inputs = tuple(w.strip() for w in (found.group(3) or "").split(",") if w.strip())
    return found.group(2), outputs, inputs


def fields_set(path: Path) -> set[str]:
    """The fields a parameters file sets on its output (params.k = ... gives "k")."""
    try:
        code, _ = _code(_read(path))
    except OSError:
        return set()
    return set(re.findall(r"(?:^|[;,])[ \t]*[A-Za-z]\w*\.([A-Za-z]\w*)\s*(?:\([^)]*\))?\s*=(?!=)", code, re.M))


def forbidden(submission: Path) -> list[str]:
    """Sentences for the files a Matlab submission may not hold (empty when there are none)."""
    out = []
    root = Path(submission)
    for path in sorted(root.rglob("*")):
        rel = path.relative_to(root).as_posix()
        if path.is_file() and _COMPILED.search(path.name):
            out.append(f"{rel} is compiled code, which the grader does not run: submit the .m source instead")
    for name in ("builtin.m", "PKG_ADD", "PKG_DEL"):
        if (root / name).exists():
            why = ("replaces Octave's builtin(), which the grader itself calls" if name == "builtin.m"
                   else "is run by Octave itself when the folder joins its path; Matlab has no such file")
            out.append(f"{name} {why}: rename or remove it")
    for path in sorted(root.glob("@*")):
        if path.is_dir() and path.name[1:] in _BUILTIN_CLASSES:
            out.append(f"{path.name}/ overloads Octave's built-in class {path.name[1:]}, which the grader's "
                       "own code uses: remove it")
    return out
