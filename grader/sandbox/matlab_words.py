"""The sentences about a Matlab submission: Octave's own words, the file, the line, the time.

A failure reads the way Matlab users read errors: where, what, when.

    diamond.m line 31: index (5,_): out of bound; value 5 out of bound 4, at t = 10.000 s

The message, file and line come from the child's TEXT record (checked and capped by
student_words); everything else, the toolbox a missing function comes from
included, is the grader's own text.
"""
from __future__ import annotations

import re

from . import protocol as P

# Functions a Matlab course's code may call that GNU Octave (with octave-control) lacks:
# the Matlab product each comes from, and what to do instead.
_SYMBOLIC = ("the Symbolic Math Toolbox", "work the expressions out by hand (or numerically) in the .m file")
_ROTATIONS = ("the Robotics System Toolbox", "write the rotation out with the handout's equation (3)")
_AEROSPACE = ("the Aerospace Toolbox", "write the rotation or quaternion arithmetic out")
_MAPPING = ("the Mapping Toolbox", "mod(angle + pi, 2*pi) - pi wraps an angle to [-pi, pi)")
_OPTIMIZATION = ("the Optimization Toolbox", "Octave's fminsearch, fminunc or fsolve may serve")
_NEWER = ("a newer Matlab than GNU Octave 7 follows", "use an older equivalent (char arrays, strfind, ...)")
TOOLBOX = {
    **{name: _SYMBOLIC for name in ("syms", "sym", "subs", "vpa", "dirac", "heaviside", "int", "solve",
                                    "simplify", "matlabFunction", "jacobian", "taylor", "limit", "symfun",
                                    "assume")},
    **{name: _ROTATIONS for name in ("eul2rotm", "rotm2eul", "quat2rotm", "rotm2quat", "eul2quat",
                                     "quat2eul", "quaternion", "axang2rotm", "rotm2axang")},
    **{name: _AEROSPACE for name in ("angle2dcm", "dcm2angle", "quatmultiply", "quat2dcm", "dcm2quat",
                                     "quatconj", "quatnormalize")},
    **{name: _MAPPING for name in ("wrapToPi", "wrapTo2Pi", "wrapTo180")},
    **{name: _OPTIMIZATION for name in ("fmincon", "quadprog", "lsqnonlin", "linprog", "lsqlin",
                                        "optimoptions")},
    **{name: ("the Signal Processing Toolbox", "filter by hand, e.g. a first-order low-pass")
       for name in ("butter", "filtfilt")},
    **{name: ("the Statistics and Machine Learning Toolbox", "randn gives normal samples")
       for name in ("normrnd", "mvnrnd", "fitlm")},
    **{name: ("the Curve Fitting Toolbox", "polyfit, spline or interp1 may serve") for name in ("fit", "csaps")},
    **{name: _NEWER for name in ("string", "strings", "contains", "join", "split", "pad", "datetime",
                                 "table", "timetable", "categorical", "histcounts", "smoothdata",
                                 "normalize", "clamp")},
}
_UNDEFINED = re.compile(r"'([A-Za-z]\w{0,62})' undefined")
# the stand-ins' identifier for what submissions do not get (octave_files.py): programs,
# Java, packages other than control; Matlab's java.lang.X syntax is Java too
UNAVAILABLE = "Octave:quadgrader-unavailable"
_JAVA_SYNTAX = "Java is not available to submissions: java.* names a Java class, and submissions get no Java virtual machine"


def when(t: float | None) -> str:
    """', at t = 1.234 s' (or the stop request); '' when no time applies."""
    if t is None:
        return ""
    return ", at the stop request (t = Inf)" if t == float("inf") else f", at t = {t:.3f} s"


def missing_function_hint(message: str) -> str:
    """For "'syms' undefined": where the function comes from, or that a file may be missing."""
    found = _UNDEFINED.search(message)
    if not found:
        return ""
    name = found.group(1)
    if name in TOOLBOX:
        product, instead = TOOLBOX[name]
        return (f" ({name} is part of {product}, which the grader's GNU Octave does not have: {instead})")
    return (f" (no function or variable {name}: if it is a helper of yours, its file {name}.m must be "
            "in the submission)")


def error_sentence(record: dict | None, fn: str, t: float | None) -> str:
    """'controller.m line 12: its message, at t = 0.100 s' from an exception record; for what
    submissions do not get, 'Java is not available to submissions (controller.m line 12):
    ..., at t = 0.100 s'."""
    message = (record or {}).get("message") or "an error without a message"
    file_ = (record or {}).get("file") or ""
    line = (record or {}).get("line")
    where = f"{file_} line {line}" if file_ and line else (file_ or f"{fn}.m")
    if file_ and file_.rsplit("/", 1)[-1] != f"{fn}.m":
        where += f" (called by {fn})"
    found = _UNDEFINED.search(message)
    if found and found.group(1) == "java":
        message = _JAVA_SYNTAX
    elif (record or {}).get("type") != UNAVAILABLE:
        return f"{where}: {message}{missing_function_hint(message)}{when(t)}"
    head, _, detail = message.partition(": ")
    return f"{head} ({where}){': ' + detail if detail else ''}{when(t)}"


def output_sentence(fn: str, values, t: float | None) -> str:
    """The sentence for an ERR_INVALID_OUTPUT frame from the Octave child."""
    field = _int(values[P.E_FIELD])
    problem = _int(values[P.E_PROBLEM])
    count = _int(values[P.E_VALUE])
    name = P.FIELD_NAMES.get(field, "a value")
    if problem == P.P_NOT_TUPLE:
        what = (f"{fn}.m declares {count} output{'s' if count != 1 else ''}, and the grader needs [F, M]: "
                f"write its first line as function [F, M, trpy, drpy] = {fn}(qd, t, qn, params)")
        return what + when(t)
    if problem == P.P_NOT_DICT:
        if count == 0:
            what = (f"{fn}.m declares no output, and the grader needs the desired state: write its first "
                    f"line as function desired_state = {fn}(t, qn)")
        else:
            what = f"{fn} returned a value that is not a struct with fields pos, vel, acc, yaw and yawdot"
        return what + when(t)
    if problem == P.P_MISSING_KEY:
        return f"{fn} returned a struct without one of the fields pos, vel, acc{when(t)}"
    expected = P.FIELD_SIZES.get(field)
    if problem == P.P_WRONG_SIZE and expected:
        return (f"{fn} returned {name} with {count} element{'s' if count != 1 else ''} "
                f"(expected {expected}){when(t)}")
    if problem == P.P_COMPLEX:
        return (f"{fn} returned {name} with complex values (sqrt, acos or asin of a value out of range "
                f"gives complex numbers in Matlab and Octave){when(t)}")
    return f"{fn} returned {name} that is not {expected or 'the right number of'} number(s){when(t)}"


def nanoplus_output_sentence(fn: str, module: str, values) -> str:
    """nanoplus.m returned no struct (or declares no output)."""
    if _int(values[P.E_VALUE]) == 0:
        return (f"{module}.m declares no output, and the grader needs the parameter struct: write its first "
                f"line as function params = {fn}()")
    return f"{fn}() in {module}.m returned a value that is not a struct of parameters (fields such as gains)"


def _int(value) -> int:
    try:
        return int(value)
    except (ValueError, OverflowError):  # NaN or inf from a child that lies
        return -1


_NOTE_SENTENCES = {
    "display": "{names} did nothing: the grader has no display, so graphics calls only cost time here",
    "pause": "{names} returned at once: the grader does not wait",
    "keyboard": "{names} returned at once: the grader has no keyboard",
}
NOTE_KINDS = frozenset(_NOTE_SENTENCES)


def note_sentences(notes: list) -> list[str]:
    """One sentence per kind from the child's (kind, name) notes, names in the order they came."""
    names: dict = {}
    for kind, name in notes:
        if kind in _NOTE_SENTENCES and name not in names.setdefault(kind, []):
            names[kind].append(name)
    out = []
    for kind, called in names.items():
        listed = called[0] if len(called) == 1 else ", ".join(called[:-1]) + " and " + called[-1]
        out.append(_NOTE_SENTENCES[kind].format(names=listed))
    return out
