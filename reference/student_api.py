"""The student-facing interface: what a submission's functions receive and must return.

This module stands alone (standard library and numpy only) because the sandboxed
child loads it as a single file, without the rest of quadgrader.

Student API (the Python form of the handout's Matlab interface):

    circle(t, qn) / diamond(t, qn) -> desired state, a dict with
        pos, m (3,); vel, m/s (3,); acc, m/s^2 (3,); yaw, rad; yawdot, rad/s.
        They must accept t = inf, which asks for the stop point.
    controller(qd, t, qn, params) -> (F, M, trpy, drpy), (F, M), or (F, M, ...)
        F, total thrust, N; M, body moment, N m (3,). Outputs after M are ignored.
        qd[qn] has pos, m; vel, m/s; euler (roll, pitch, yaw), rad; omega, body
        rates, rad/s; quat (w, x, y, z); rot, body-to-world matrix (3x3); and the
        desired pos_des, vel_des, acc_des, yaw_des, yawdot_des. The one
        quadrotor's fields read as qd[qn].pos, qd[qn]['pos'], qd['pos'] and qd.pos
        alike: students' ports of the course's Matlab use all four.
        params has mass, gravity (and the course's name grav), I, invI,
        arm_length, minF, maxF, maxangle, kF, kM, km, gamma, rotor_speed_min,
        rotor_speed_max, read as params['mass'] or params.mass; plus the extra
        fields (gains) of the student's nanoplus(), if the submission has one.

Array layouts shared by both sides of the sandbox:
    state (13,): pos(3), vel(3), quat w x y z (4), omega(3)
    desired (11,): pos(3), vel(3), acc(3), yaw, yawdot
"""
from __future__ import annotations

import math
import os

import numpy as np

STATE_SIZE = 13
DESIRED_SIZE = 11
QN = 0  # the one quadrotor's index in qd; the Matlab original is 1-based


class Struct(dict):
    """A dict whose keys read as attributes too: ``qd[qn].pos`` and ``qd[qn]['pos']``."""

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(f"no field {name!r}; fields are: {', '.join(self)}") from None

    def __setattr__(self, name, value):
        self[name] = value


class QuadList(list):
    """``qd``: a list whose item qn is the quadrotor, and whose own keys and attributes
    are that quadrotor's fields, so ``qd[qn]['pos']``, ``qd[qn].pos``, ``qd['pos']``
    and ``qd.pos`` all read the same array (there is one quadrotor)."""

    __slots__ = ()

    def __getitem__(self, key):
        if type(key) is str:
            return list.__getitem__(self, -1)[key]
        return list.__getitem__(self, key)

    def __getattr__(self, name):
        try:
            return list.__getitem__(self, -1)[name]
        except (KeyError, IndexError):
            raise AttributeError(f"qd has no field {name!r}") from None


class StudentOutputError(Exception):
    """A student's function returned something unusable.

    ``non_finite`` tells a NaN/inf apart from a malformed value (wrong type or shape).
    """

    def __init__(self, message: str, non_finite: bool = False):
        super().__init__(message)
        self.non_finite = non_finite


# the course's names for fields the grader calls otherwise (nanoplus.m says grav)
PARAM_ALIASES = {"grav": "gravity"}


def make_params(params: dict) -> Struct:
    """params as the controller sees it: matrices as arrays, and the course's aliases."""
    s = Struct()
    for k, v in params.items():
        s[k] = np.array(v, dtype=float) if isinstance(v, (list, tuple)) else v
    for alias, name in PARAM_ALIASES.items():
        if name in s:
            s[alias] = s[name]
    return s


def value_text(value) -> str:
    """A number, vector or matrix on one line: 0.085, [7, 7, 10], [[0.00025, 0], [0, 0.000232]]."""
    arr = np.asarray(value, dtype=float)
    if arr.size == 1:
        return f"{float(arr.reshape(-1)[0]):.6g}"

    def nested(a):
        return "[" + ", ".join(nested(x) if np.ndim(x) else f"{float(x):.4g}" for x in a) + "]"
    return nested(arr)


def merge_student_params(params: Struct, extra) -> tuple:
    """params with the fields of a student's nanoplus() added: (merged Struct, differing).

    Inputs:
        params: make_params(...) of the grader's vehicle
        extra: what nanoplus() returned: a dict (or an object, whose attributes count)
    Outputs: a new Struct holding every field of params unchanged (the grader's
        vehicle is the truth) plus each field of extra that params lacks (gains,
        flags: any value); differing, (name, value text) for each field both define
        whose value extra sets differently (relative difference above 1e-6, or not
        a number of the right shape).
    Raises StudentOutputError when extra is neither a dict nor an object with attributes.
    """
    if isinstance(extra, dict):
        items = list(extra.items())
    elif hasattr(extra, "__dict__") and not isinstance(extra, type) and not callable(extra):
        items = list(vars(extra).items())
    else:
        raise StudentOutputError(f"returned {_describe(extra)}; expected a dict of parameters")
    merged = Struct(params)
    differing = []
    for key, value in items:
        if not isinstance(key, str):
            continue
        if key not in params:
            merged[key] = value
            continue
        mine = np.asarray(params[key], dtype=float)
        try:
            theirs = np.asarray(value, dtype=float)
            same = theirs.shape == mine.shape or theirs.size == mine.size == 1
            same = same and bool(np.allclose(theirs.reshape(mine.shape), mine, rtol=1e-6, atol=1e-12))
            shown = value_text(theirs)
        except Exception:  # noqa: BLE001 - a student's value may be anything
            same, shown = False, _describe(value)
        if not same:
            differing.append((key, shown))
    return merged, differing


def make_qd(t: float, state, euler, desired, qn: int = QN) -> list:
    """The ``qd`` list the controller receives (a QuadList), qd[qn] filled in.

    Every array field is a float64 slice of one array built per tick: one
    conversion from Python floats instead of eleven, which is most of the cost
    at this size (the slices do not overlap, so writing into one field never
    changes another).
    """
    # the loop hands lists of floats; anything else (an array, say) is made one first
    s = state if type(state) is list else list(map(float, state))
    d = desired if type(desired) is list else (desired.tolist() if type(desired) is np.ndarray
                                               else list(map(float, desired)))
    w, x, y, z = s[6], s[7], s[8], s[9]
    a = np.array(s[:13] + list(euler) + [
        1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
        2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
        2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)] + d[:9], dtype=float)
    quad = Struct(
        pos=a[0:3], vel=a[3:6], quat=a[6:10], omega=a[10:13], euler=a[13:16],
        rot=a[16:25].reshape(3, 3),
        pos_des=a[25:28], vel_des=a[28:31], acc_des=a[31:34],
        yaw_des=d[9], yawdot_des=d[10],
    )
    qd = QuadList(Struct() for _ in range(qn))
    qd.append(quad)
    return qd


def _describe(value) -> str:
    try:
        text = repr(value)
    except Exception:  # noqa: BLE001 - a student's __repr__ may raise
        text = f"a {type(value).__name__} object"
    return text if len(text) <= 60 else text[:57] + "..."


_FLOATS = (float, np.float64)


def _vector(value, size: int, what: str) -> list:
    if isinstance(value, (str, bytes)) or value is None:
        raise StudentOutputError(f"{what} is {_describe(value)}, not {size} numbers")
    try:
        arr = np.asarray(value, dtype=float)
    except Exception:  # noqa: BLE001 - converting runs the student's __float__, which may raise anything (or an int overflows)
        raise StudentOutputError(f"{what} is {_describe(value)}, not {size} numbers") from None
    if arr.size != size or (arr.ndim > 1 and max(arr.shape) != size):
        raise StudentOutputError(f"{what} has shape {arr.shape}, expected {size} numbers")
    out = [float(v) for v in arr.reshape(-1)]
    bad = [v for v in out if not math.isfinite(v)]
    if bad:
        raise StudentOutputError(f"{what} contains {bad[0]!r}", non_finite=True)
    return out


def _scalar(value, what: str) -> float:
    if type(value) in _FLOATS and math.isfinite(value):
        return float(value)  # the common case, without an array; anything else is checked below
    return _vector(value, 1, what)[0]


def _three(value, what: str) -> list:
    """_vector(value, 3, what) at the cost of a method call when value is what most trajectories
    return, a float64 array of shape (3,) of finite numbers (the same floats as the checked way)."""
    if type(value) is np.ndarray and value.dtype == np.float64 and value.shape == (3,):
        out = value.tolist()
        if math.isfinite(out[0]) and math.isfinite(out[1]) and math.isfinite(out[2]):
            return out
    return _vector(value, 3, what)


def _plain_command(ret):
    """(F, M) when ret is the common well-formed return, else None.

    Only exact built-in types qualify (a tuple of a float and three floats in a
    tuple, a list or a float64 array of shape (3,)), so no student code runs here;
    anything else, a NaN included, goes the checked way and gets its usual error.
    """
    if type(ret) is not tuple or len(ret) < 2:
        return None
    F, M = ret[0], ret[1]
    if type(F) not in _FLOATS:
        return None
    if type(M) in (tuple, list):
        if len(M) != 3 or type(M[0]) not in _FLOATS or type(M[1]) not in _FLOATS \
                or type(M[2]) not in _FLOATS:
            return None
        M = [float(M[0]), float(M[1]), float(M[2])]
    elif type(M) is np.ndarray and M.dtype == np.float64 and M.shape == (3,):
        M = M.tolist()
    else:
        return None
    F = float(F)
    if not (math.isfinite(F) and math.isfinite(M[0]) and math.isfinite(M[1]) and math.isfinite(M[2])):
        return None
    return F, M


def command_from_student(ret) -> tuple:
    """Check a controller's return; gives (F, [Mx, My, Mz]) as floats."""
    plain = _plain_command(ret)
    if plain is not None:
        return plain
    if isinstance(ret, (tuple, list)) and type(ret) not in (tuple, list):
        try:  # a subclass's own __len__, __iter__ or __getitem__ may raise anything
            ret = tuple(ret)
        except Exception:  # noqa: BLE001
            raise StudentOutputError(f"returned a {type(ret).__name__} that cannot be read "
                                     "as (F, M)") from None
    if not isinstance(ret, (tuple, list)) or len(ret) < 2:
        raise StudentOutputError(
            f"returned {_describe(ret)}; expected (F, M) or (F, M, trpy, drpy)")
    F = _scalar(ret[0], "thrust F")
    M = _vector(ret[1], 3, "moment M")
    return F, M


def desired_from_student(ret) -> list:
    """Check a trajectory's return (a dict); gives the 11 floats of the desired layout."""
    if not isinstance(ret, dict):
        raise StudentOutputError(f"returned {_describe(ret)}; expected a dict with pos, vel, acc, yaw, yawdot")
    if type(ret) is not dict:
        try:  # a subclass's own __getitem__, __contains__ or keys may raise anything
            ret = dict(ret)
        except Exception:  # noqa: BLE001
            raise StudentOutputError(f"returned a {type(ret).__name__} that cannot be read "
                                     "as a dict") from None
    missing = [k for k in ("pos", "vel", "acc") if k not in ret]
    if missing:
        raise StudentOutputError(f"returned a dict without {', '.join(missing)}")
    out = _three(ret["pos"], "pos") + _three(ret["vel"], "vel") + _three(ret["acc"], "acc")
    out.append(_scalar(ret.get("yaw", 0.0), "yaw"))
    out.append(_scalar(ret.get("yawdot", 0.0), "yawdot"))
    return out


def innermost_frame(exc: BaseException, root: str | None):
    """(file, line) of the deepest frame of exc inside root, the submission's directory
    (file relative to it), or of all frames when root is None (file's base name); None
    when no frame qualifies. A SyntaxError's frame is the parser's, so its own file and
    line stand for it."""
    if isinstance(exc, SyntaxError) and exc.filename:
        candidates = [(exc.filename, exc.lineno)]
    else:
        candidates = []
        tb = exc.__traceback__
        while tb is not None:
            candidates.append((tb.tb_frame.f_code.co_filename, tb.tb_lineno))
            tb = tb.tb_next
    found = None
    for filename, line in candidates:
        path = os.path.abspath(str(filename))
        if root is None:
            found = (os.path.basename(path), line)
        elif path.startswith(root + os.sep):
            found = (path[len(root) + 1:], line)
    return found
