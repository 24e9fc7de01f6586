"""The wire format between the grader and the sandboxed child: fixed-size float64 frames.

Every frame, in both directions, is FRAME_VALUES little-endian float64 numbers
(FRAME_BYTES bytes): a header of four numbers, then the payload.

    header: MAGIC, sequence number, kind, code
    payload (PAYLOAD_VALUES numbers), by kind:
        TICK   (parent -> child): t (s), has_desired (0/1), state (13), euler (3, rad),
                                  desired (11) or zeros
        SAMPLE (parent -> child): t (s); asks for the trajectory's desired state at t
        BYE    (parent -> child): nothing; the child exits 0
        READY  (child -> parent): nothing; the student's modules imported and checked
        REPLY  (child -> parent): to TICK: F (N), M (3, N m), desired (11);
                                  to SAMPLE: desired (11)
        ERROR  (child -> parent): code in the header (an ERR_* number), payload:
                                  field, problem, value, exception index, line number, module index
        TEXT   (child -> parent): a part of a text record (code: its TEXT_* kind) that
                                  explains the frame that follows it: the student's own
                                  words (an exception's type and text, the file and line)
                                  or a note (a parameter the student's nanoplus set)

The verdict is decided by numbers alone: the parent looks each code up in its own
tables and writes every sentence itself, so a child that lies can only choose among
the parent's sentences. A TEXT record adds the student's words to that sentence;
it is bytes packed six to a number, capped in size, and the parent decodes it as
UTF-8, strips control characters, checks each field against a pattern and quotes
it, so it can describe a failure but never change one. Nothing here is ever
unpickled or evaluated.

This file is imported by the child's bootstrap as a single file as well as by the
grader, so it depends on the standard library only. The Octave child speaks the same
frames from ``octave/bootstrap.m``, whose constants a test checks against these.
"""
from __future__ import annotations

import math
import struct

MAGIC = 2718.28125  # exactly representable; a frame not starting with it is garbage
HEADER_VALUES = 4
PAYLOAD_VALUES = 32
FRAME_VALUES = HEADER_VALUES + PAYLOAD_VALUES
FRAME_BYTES = 8 * FRAME_VALUES
_FORMAT = "<%dd" % FRAME_VALUES
_STRUCT = struct.Struct(_FORMAT)
_ZEROS = (0.0,) * FRAME_VALUES

# kinds
TICK, SAMPLE, BYE = 1, 2, 3
READY, REPLY, ERROR = 10, 11, 12
KIND_NAMES = {TICK: "tick", SAMPLE: "sample", BYE: "bye", READY: "ready", REPLY: "reply", ERROR: "error"}

# error codes sent by the child in an ERROR frame
ERR_EXCEPTION = 1        # the student's function raised
ERR_INVALID_OUTPUT = 2   # it returned something of the wrong type or shape
ERR_NON_FINITE = 3       # it returned NaN or inf
ERR_MEMORY = 4           # MemoryError (the address-space limit)
ERR_OUTPUT_LIMIT = 5     # a file write hit the file-size limit or the scratch was full
ERR_IMPORT = 6           # importing a module failed
ERR_MISSING_FUNCTION = 7 # a module lacks the API function
ERR_BAD_REQUEST = 8      # the child received a frame it could not parse
ERR_CONFINE = 9          # the bootstrap could not apply Landlock or seccomp (a grader-side failure)
ERR_SETUP = 10           # the student's nanoplus() raised or returned something unusable
ERROR_CODES = (ERR_EXCEPTION, ERR_INVALID_OUTPUT, ERR_NON_FINITE, ERR_MEMORY, ERR_OUTPUT_LIMIT,
               ERR_IMPORT, ERR_MISSING_FUNCTION, ERR_BAD_REQUEST, ERR_CONFINE, ERR_SETUP)

# error payload slots
E_FIELD, E_PROBLEM, E_VALUE, E_EXC, E_LINE, E_MODULE = range(6)

# fields of a return value (E_FIELD); names as the parent writes them
FIELD_NAMES = {0: "return value", 1: "thrust F", 2: "moment M", 3: "pos", 4: "vel", 5: "acc",
               6: "yaw", 7: "yawdot",
               # the flightsim form's dict keys (reference/flightsim_api.py)
               8: "cmd_motor_speeds", 9: "x", 10: "x_dot", 11: "x_ddot", 12: "x_dddot", 13: "x_ddddot",
               14: "yaw_dot"}
FIELD_SIZES = {1: 1, 2: 3, 3: 3, 4: 3, 5: 3, 6: 1, 7: 1, 8: 4, 9: 3, 10: 3, 11: 3, 12: 3, 13: 3, 14: 1}
FLIGHTSIM_FIELDS = {name: number for number, name in FIELD_NAMES.items() if number >= 8 or number == 6}
# problems (E_PROBLEM). For the Octave child, E_VALUE adds a number where one helps the
# sentence: with P_WRONG_SIZE how many elements there were, with P_NOT_TUPLE (a controller
# declaring too few outputs) and P_NOT_DICT (a trajectory declaring none) how many outputs
# the function declares.
P_NOT_NUMBERS, P_WRONG_SIZE, P_NOT_TUPLE, P_NOT_DICT, P_MISSING_KEY = 1, 2, 3, 4, 5
P_COMPLEX = 6  # complex numbers (Octave's sqrt, acos, asin of a value out of range give them)
# modules (E_MODULE)
MODULE_CONTROLLER, MODULE_TRAJECTORY, MODULE_NANOPLUS = 0, 1, 2

# Built-in exception classes by index, so the parent can name the class without
# reading text from the child. A class not in the list is sent as -1.
EXCEPTION_NAMES = (
    "Exception", "ArithmeticError", "AssertionError", "AttributeError", "BufferError",
    "EOFError", "FloatingPointError", "ImportError", "IndexError", "KeyError", "LookupError",
    "MemoryError", "ModuleNotFoundError", "NameError", "NotImplementedError", "OSError",
    "OverflowError", "RecursionError", "ReferenceError", "RuntimeError", "StopIteration",
    "SyntaxError", "IndentationError", "TabError", "SystemError", "TypeError",
    "UnboundLocalError", "UnicodeError", "UnicodeDecodeError", "UnicodeEncodeError",
    "ValueError", "ZeroDivisionError", "FileNotFoundError", "PermissionError",
    "TimeoutError", "ConnectionError", "ConnectionRefusedError", "BlockingIOError",
    "IsADirectoryError", "NotADirectoryError", "LinAlgError",
)

# TICK payload layout
T_TIME, T_HAS_DESIRED, T_STATE, T_EULER, T_DESIRED = 0, 1, 2, 15, 18
STATE_SIZE, EULER_SIZE, DESIRED_SIZE = 13, 3, 11
# REPLY payload layout (tick): F, M(3), desired(11)
R_F, R_M, R_DESIRED = 0, 1, 4


class FrameError(Exception):
    """A frame that is not a well-formed frame of this protocol (wrong length or magic)."""


def encode(seq: int, kind: int, code: int = 0, payload=()) -> bytes:
    """One frame as bytes. payload: up to PAYLOAD_VALUES numbers; the rest is zero."""
    if hasattr(payload, "tolist"):
        payload = payload.tolist()  # a numpy array: its floats, without a Python loop
    n = len(payload)
    if n > PAYLOAD_VALUES:
        raise ValueError(f"payload of {n} values; a frame holds {PAYLOAD_VALUES}")
    # struct checks that every value is a number (a string or None raises struct.error)
    return _STRUCT.pack(MAGIC, seq, kind, code, *payload, *_ZEROS[:PAYLOAD_VALUES - n])


def decode(data: bytes) -> tuple:
    """(seq, kind, code, payload tuple) from exactly one frame's bytes; FrameError otherwise.

    The header numbers must be small exact integers; payload values are returned as
    sent (they may be non-finite: the caller checks them against what it expects).
    """
    if len(data) != FRAME_BYTES:
        raise FrameError(f"a frame of {len(data)} bytes (expected {FRAME_BYTES})")
    values = _STRUCT.unpack(data)
    if values[0] != MAGIC:
        raise FrameError("a frame without the protocol's marker")
    seq, kind, code = values[1], values[2], values[3]
    try:
        header = int(seq), int(kind), int(code)
    except (ValueError, OverflowError):  # NaN or inf
        raise FrameError("a frame with a malformed header") from None
    if (header[0] != seq or header[1] != kind or header[2] != code
            or not (0 <= header[0] < 2 ** 53 and 0 <= header[1] < 256 and 0 <= header[2] < 256)):
        raise FrameError("a frame with a malformed header")
    return header[0], header[1], header[2], values[HEADER_VALUES:]


# The vehicle parameters the controller receives, sent once in a PARAMS frame:
# (key, shape) in payload order; a shape () is a scalar, (3, 3) a matrix.
PARAMS = 4
KIND_NAMES[PARAMS] = "params"
PARAM_LAYOUT = (
    ("mass", ()), ("gravity", ()), ("I", (3, 3)), ("invI", (3, 3)), ("arm_length", ()),
    ("minF", ()), ("maxF", ()), ("maxangle", ()), ("kF", ()), ("kM", ()), ("km", ()),
    ("gamma", ()), ("rotor_speed_min", ()), ("rotor_speed_max", ()),
)


def params_to_values(params: dict) -> list:
    """The payload of a PARAMS frame from ``VehicleParams.student_params()`` (SI units)."""
    if set(params) != {k for k, _ in PARAM_LAYOUT}:
        raise ValueError(f"student params have keys {sorted(params)}; "
                         f"the protocol carries {[k for k, _ in PARAM_LAYOUT]}")
    out = []
    for key, shape in PARAM_LAYOUT:
        value = params[key]
        if shape:
            out.extend(float(x) for row in value for x in row)
        else:
            out.append(float(value))
    return out


def params_from_values(values) -> dict:
    """The inverse of params_to_values: scalars as floats, matrices as lists of rows."""
    out, i = {}, 0
    for key, shape in PARAM_LAYOUT:
        if shape:
            rows, cols = shape
            out[key] = [list(values[i + r * cols:i + (r + 1) * cols]) for r in range(rows)]
            i += rows * cols
        else:
            out[key] = values[i]
            i += 1
    return out


# The flightsim form's waypoints (parent -> child, after PARAMS, only for a scenario whose
# trajectory is the student's WaypointTraj): payload n (all points), first (this frame's first
# index), then up to POINTS_PER_FRAME points of 3 numbers, m.
POINTS = 5
KIND_NAMES[POINTS] = "points"
POINTS_PER_FRAME = (PAYLOAD_VALUES - 2) // 3
MAX_POINTS = 1000


def encode_points(points) -> list:
    """The POINTS frames (bytes) of an (N, 3) list of waypoints, N from 1 to MAX_POINTS."""
    rows = [[float(v) for v in p] for p in points]
    if not 1 <= len(rows) <= MAX_POINTS or any(len(r) != 3 for r in rows):
        raise ValueError(f"waypoints must be 1 to {MAX_POINTS} points of 3 numbers")
    frames = []
    for first in range(0, len(rows), POINTS_PER_FRAME):
        chunk = rows[first:first + POINTS_PER_FRAME]
        frames.append(encode(0, POINTS, 0, [float(len(rows)), float(first), *[v for r in chunk for v in r]]))
    return frames


def points_part(values) -> tuple:
    """(n, first, rows) of one POINTS frame's payload; FrameError when malformed."""
    n, first = values[0], values[1]
    if not (1 <= n <= MAX_POINTS and n == int(n) and 0 <= first < n and first == int(first)):
        raise FrameError("a points frame with a malformed count")
    n, first = int(n), int(first)
    k = min(POINTS_PER_FRAME, n - first)
    rows = [list(values[2 + 3 * i:5 + 3 * i]) for i in range(k)]
    return n, first, rows


# ----- text records ---------------------------------------------------------------------
TEXT = 13
KIND_NAMES[TEXT] = "text"
TEXT_EXCEPTION = 1   # fields: exception type, its message, file in the submission, line
TEXT_PARAM = 2       # fields: a physical parameter's name, the value the student's nanoplus set
TEXT_NOTE = 3        # fields: a note's kind, then its words (e.g. "graphics", "figure")
TEXT_KINDS = (TEXT_EXCEPTION, TEXT_PARAM, TEXT_NOTE)
TEXT_SEPARATOR = "\x1f"          # between the fields of a record (ASCII unit separator)
TEXT_BYTES_PER_VALUE = 6         # 48 bits: every such integer is an exact float64
TEXT_BYTES_PER_FRAME = TEXT_BYTES_PER_VALUE * (PAYLOAD_VALUES - 1)  # value 0 is the byte count
TEXT_MAX_BYTES = 4 * TEXT_BYTES_PER_FRAME  # per record: more is cut by the sender, refused by the parent


def encode_text(seq: int, kind: int, fields) -> list:
    """The TEXT frames of one record: fields joined by TEXT_SEPARATOR, UTF-8, cut to TEXT_MAX_BYTES.

    A record is one or more frames of the same kind; a frame holding fewer than
    TEXT_BYTES_PER_FRAME bytes ends it (so a record of an exact multiple ends with
    an empty frame).
    """
    # a separator inside a field (a student's exception text) would shift the fields after it
    joined = TEXT_SEPARATOR.join(str(f).replace(TEXT_SEPARATOR, " ") for f in fields)
    data = joined.encode("utf-8", "replace")[:TEXT_MAX_BYTES]
    frames = []
    for start in range(0, len(data) + 1, TEXT_BYTES_PER_FRAME):
        part = data[start:start + TEXT_BYTES_PER_FRAME]
        padded = part + bytes(-len(part) % TEXT_BYTES_PER_VALUE)
        values = [float(len(part))] + [
            float(int.from_bytes(padded[i:i + TEXT_BYTES_PER_VALUE], "little"))
            for i in range(0, len(padded), TEXT_BYTES_PER_VALUE)]
        frames.append(encode(seq, TEXT, kind, values))
    return frames


def text_part(values) -> tuple:
    """(bytes of one TEXT frame's payload, whether the record ends with it); FrameError if malformed."""
    count = values[0]
    if not (0 <= count <= TEXT_BYTES_PER_FRAME and count == int(count)):
        raise FrameError("a text frame with a malformed byte count")
    count = int(count)
    out = bytearray()
    for v in values[1:1 + -(-count // TEXT_BYTES_PER_VALUE)]:
        if not (0 <= v < 2 ** 48 and v == int(v)):
            raise FrameError("a text frame with a value that is not six bytes")
        out += int(v).to_bytes(TEXT_BYTES_PER_VALUE, "little")
    return bytes(out[:count]), count < TEXT_BYTES_PER_FRAME


def text_fields(data: bytes) -> list:
    """A record's fields as text (undecodable bytes replaced; the caller still sanitises them)."""
    return data.decode("utf-8", "replace").split(TEXT_SEPARATOR)
