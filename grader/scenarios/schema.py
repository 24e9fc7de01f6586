"""The scenario file format as a small typed schema, and the checker that walks it.

A hand-written schema rather than JSON Schema: each rule here knows how to say
what is wrong in the words an instructor uses ("expected a number above 0, got
-0.1") and what to write instead, which generic validators cannot.

``check(rule, value, field, ctx)`` returns the cleaned value (numbers as float,
vectors as lists of float) and appends a ``Problem`` to ``ctx.problems`` for
everything wrong; it never raises for bad input.
"""
from __future__ import annotations

import copy
import difflib
import math
import re
from dataclasses import dataclass, field

from reference.loop import Termination
from reference.vehicle import VehicleParams
from reference.wind import DEFAULT_DRAG_COEFFICIENT

MISSING = object()
DEFAULT_CONTROL_RATE_HZ = 500.0  # controller calls per second unless a scenario says otherwise


@dataclass(frozen=True)
class Problem:
    """One thing wrong in a scenario file. line is 1-based (0 when unknown)."""

    line: int
    field: str
    message: str
    fix: str = ""


@dataclass
class Context:
    """What a check needs besides the value: the YAML line of each field, and where problems go."""

    lines: dict
    problems: list = field(default_factory=list)

    def line_of(self, path: str) -> int:
        # a field that is absent is reported at its nearest present parent
        while path:
            if path in self.lines:
                return self.lines[path]
            path = path.rpartition(".")[0]
        return self.lines.get("", 1)

    def add(self, path: str, message: str, fix: str = "") -> None:
        self.problems.append(Problem(self.line_of(path), path, message, fix))


# ----- rules ------------------------------------------------------------------

@dataclass(frozen=True)
class Number:
    """A real number (an integer when integer=True) within optional bounds."""

    doc: str
    default: object = MISSING
    required: bool = False
    above: float | None = None       # exclusive lower bound
    at_least: float | None = None    # inclusive lower bound
    at_most: float | None = None     # inclusive upper bound
    integer: bool = False


@dataclass(frozen=True)
class Choice:
    """One word from a fixed list."""

    doc: str
    choices: tuple
    default: object = MISSING
    required: bool = False


@dataclass(frozen=True)
class Text:
    """A string, optionally matching a pattern described by pattern_doc."""

    doc: str
    default: object = MISSING
    required: bool = False
    pattern: str | None = None
    pattern_doc: str = ""
    pattern_fix: str = ""


@dataclass(frozen=True)
class Vector:
    """A list of exactly ``size`` finite numbers, each >= at_least when given."""

    doc: str
    size: int
    default: object = MISSING
    required: bool = False
    at_least: float | None = None


@dataclass(frozen=True)
class Matrix:
    """A rows x cols list of lists of finite numbers."""

    doc: str
    rows: int
    cols: int
    default: object = MISSING
    required: bool = False


@dataclass(frozen=True)
class Section:
    """A mapping with known keys (unknown keys are errors, with the nearest known one suggested)."""

    doc: str
    fields: dict
    default: object = MISSING
    required: bool = False
    nullable: bool = False


@dataclass(frozen=True)
class PointList:
    """A list of 1 to max_points points, each a list of 3 finite numbers (m)."""

    doc: str
    max_points: int = 1000
    default: object = MISSING
    required: bool = False


@dataclass(frozen=True)
class FreeMapping:
    """A mapping of any string keys to plain YAML values (checked later, by their consumer)."""

    doc: str
    default: object = MISSING
    required: bool = False


def _kind(value) -> str:
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return f"the truth value {str(value).lower()}"
    if isinstance(value, (int, float)):
        return f"the number {value!r}"
    if isinstance(value, str):
        return f"the text {value!r}"
    if isinstance(value, list):
        return f"a list of {len(value)} item(s)"
    if isinstance(value, dict):
        return "a mapping (key: value lines)"
    return f"a {type(value).__name__}"


def _fmt(x: float) -> str:
    return f"{x:g}"


def _range_text(rule: Number) -> str:
    parts = []
    if rule.above is not None:
        parts.append(f"above {_fmt(rule.above)}")
    if rule.at_least is not None:
        parts.append(f"at least {_fmt(rule.at_least)}")
    if rule.at_most is not None:
        parts.append(f"at most {_fmt(rule.at_most)}")
    return " and ".join(parts)


# PyYAML follows YAML 1.1, which reads 1e-3 (no dot) as text; an instructor means a number
_EXPONENT_NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)[eE][-+]?\d+")


def _as_number(value):
    """value itself if it is a number, 1e-3 style text as its float, else value unchanged."""
    if isinstance(value, str) and _EXPONENT_NUMBER.fullmatch(value.strip()):
        return float(value)
    return value


def _is_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def check(rule, value, path: str, ctx: Context):
    """Validate value against rule; returns the cleaned value, or None when it is wrong."""
    if isinstance(rule, Number):
        return _check_number(rule, value, path, ctx)
    if isinstance(rule, Choice):
        if value in rule.choices and isinstance(value, str):
            return value
        words = ", ".join(rule.choices)
        near = difflib.get_close_matches(str(value), rule.choices, n=1)
        fix = f"did you mean {near[0]!r}?" if near else f"write one of: {words}"
        ctx.add(path, f"expected one of {words}, got {_kind(value)}", fix)
        return None
    if isinstance(rule, Text):
        if not isinstance(value, str):
            ctx.add(path, f"expected text, got {_kind(value)}", "put the text in quotes")
            return None
        if rule.pattern and not re.fullmatch(rule.pattern, value):
            ctx.add(path, f"{value!r} may contain only {rule.pattern_doc}", rule.pattern_fix)
            return None
        return value
    if isinstance(rule, Vector):
        return _check_vector(rule, value, path, ctx)
    if isinstance(rule, Matrix):
        return _check_matrix(rule, value, path, ctx)
    if isinstance(rule, Section):
        if value is None and rule.nullable:
            return None
        return check_section(rule, value, path, ctx)
    if isinstance(rule, PointList):
        if not isinstance(value, list) or not 1 <= len(value) <= rule.max_points:
            ctx.add(path, f"expected a list of 1 to {rule.max_points} points [x, y, z], got {_kind(value)}",
                    "write e.g. [[0, 0, 0], [1, 0, 1]]")
            return None
        rows = []
        for i, point in enumerate(value):
            row = _check_vector(Vector(doc="", size=3), point, f"{path}[{i}]", ctx)
            if row is None:
                return None
            rows.append(row)
        return rows
    if isinstance(rule, FreeMapping):
        if value is None:
            return {}
        if not isinstance(value, dict):
            ctx.add(path, f"expected a mapping (key: value lines), got {_kind(value)}")
            return None
        return value
    raise TypeError(f"unknown schema rule {rule!r}")  # a bug in the schema itself


def _check_number(rule: Number, value, path: str, ctx: Context):
    value = _as_number(value)
    if not _is_number(value):
        fix = "write a plain number without units or quotes" if isinstance(value, str) else ""
        ctx.add(path, f"expected {'an integer' if rule.integer else 'a number'}, got {_kind(value)}", fix)
        return None
    if not math.isfinite(value):
        ctx.add(path, f"expected a finite number, got {value!r}")
        return None
    if rule.integer and value != int(value):
        ctx.add(path, f"expected an integer, got {value!r}")
        return None
    bad = ((rule.above is not None and not value > rule.above)
           or (rule.at_least is not None and value < rule.at_least)
           or (rule.at_most is not None and value > rule.at_most))
    if bad:
        ctx.add(path, f"{_fmt(value)} is out of range: it must be {_range_text(rule)}")
        return None
    return int(value) if rule.integer else float(value)


def _check_vector(rule: Vector, value, path: str, ctx: Context):
    if not isinstance(value, list) or len(value) != rule.size:
        example = "[" + ", ".join(["0"] * rule.size) + "]"
        ctx.add(path, f"expected a list of {rule.size} numbers, got {_kind(value)}", f"write e.g. {example}")
        return None
    out = []
    for i, v in enumerate(value):
        v = _as_number(v)
        if not _is_number(v) or not math.isfinite(v):
            ctx.add(f"{path}[{i}]", f"expected a finite number, got {_kind(v)}")
            return None
        if rule.at_least is not None and v < rule.at_least:
            ctx.add(f"{path}[{i}]", f"{_fmt(v)} is out of range: it must be at least {_fmt(rule.at_least)}")
            return None
        out.append(float(v))
    return out


def _check_matrix(rule: Matrix, value, path: str, ctx: Context):
    shape_ok = (isinstance(value, list) and len(value) == rule.rows
                and all(isinstance(r, list) and len(r) == rule.cols for r in value))
    if not shape_ok:
        ctx.add(path, f"expected a {rule.rows}x{rule.cols} matrix (a list of {rule.rows} lists of "
                      f"{rule.cols} numbers), got {_kind(value)}")
        return None
    rows = []
    for i, r in enumerate(value):
        row = _check_vector(Vector(doc="", size=rule.cols), r, f"{path}[{i}]", ctx)
        if row is None:
            return None
        rows.append(row)
    return rows


def check_section(rule: Section, value, path: str, ctx: Context) -> dict | None:
    """A mapping: unknown keys, missing required keys and each known key's value."""
    where = f"{path}." if path else ""
    if not isinstance(value, dict):
        ctx.add(path, f"expected a mapping (key: value lines), got {_kind(value)}")
        return None
    out = {}
    for key, v in value.items():
        if key not in rule.fields:
            near = difflib.get_close_matches(str(key), list(rule.fields), n=1, cutoff=0.6)
            fix = f"did you mean {near[0]!r}?" if near else f"known keys: {', '.join(rule.fields)}"
            ctx.add(f"{where}{key}", "unknown key", fix)
    for key, sub in rule.fields.items():
        if key in value:
            out[key] = check(sub, value[key], f"{where}{key}", ctx)
        elif sub.required:
            ctx.add(path, f"missing required key {key!r}", f"add '{key}:' ({sub.doc})")
            out[key] = None
        elif isinstance(sub, Section) and isinstance(sub.default, dict):
            # an absent section still gets its keys' defaults
            out[key] = check_section(sub, dict(sub.default), f"{where}{key}", ctx)
        elif sub.default is not MISSING:
            out[key] = copy.deepcopy(sub.default)
    return out


# ----- the scenario format ------------------------------------------------------

TRAJECTORY = Section("which trajectory the quadrotor follows", {
    "source": Choice("student (the submission's own module) or reference (the grader's)",
                     ("student", "reference"), required=True),
    "module": Choice("the submission's module, for source: student: circle or diamond (the function form), "
                     "waypoint_traj (the flightsim form's WaypointTraj, built with points)",
                     ("circle", "diamond", "waypoint_traj")),
    "points": PointList("for module: waypoint_traj, the waypoints [x, y, z] in m that WaypointTraj(points) "
                        "is built with, flown in order"),
    "radius": Number("for module: waypoint_traj, how close the trajectory and the flight must pass each "
                     "waypoint, m (the course's tests: 0.5)", above=0.0, at_most=10.0),
    "name": Text("a reference trajectory's name, for source: reference"),
    "params": FreeMapping("the reference trajectory's parameters", default={}),
    "desired_yaw": Choice("for source: reference, the desired yaw the controller is given: wrapped into "
                          "(-pi, pi] like the measured yaw euler[2], or continuous as the trajectory computes "
                          "it (then a scenario whose yaw passes pi tests whether a controller wraps its yaw "
                          "error)", ("wrapped", "continuous"), default="wrapped"),
}, required=True)

_VEHICLE_UNITS = {
    "mass": "kg", "gravity": "m/s^2", "arm_length": "m", "kF": "N/rpm^2", "kM": "N m/rpm^2",
    "km": "1/s", "min_thrust_ratio": "of m g", "max_thrust_ratio": "of m g", "maxangle": "rad",
}
_VEHICLE_FIELDS = {
    **{name: Number(f"{name}, {_VEHICLE_UNITS.get(name, '')}", above=0.0)
       for name in VehicleParams.__dataclass_fields__ if name != "I"},
    "I": Matrix("inertia about the centre of mass in body axes, kg m^2", 3, 3),
}
VEHICLE_OVERRIDES = Section("vehicle parameters that differ from the handout's Nano+", _VEHICLE_FIELDS,
                            default={})

VEHICLE = Section("the vehicle", {
    "model": Choice("nanoplus (the handout's KMel Nano+, rotor speeds in rpm) or crazyflie (the course's "
                    "flightsim Crazyflie, rotor speeds in rad/s, clipped to 0..2500)", ("nanoplus", "crazyflie"),
                    default="nanoplus"),
    "overrides": VEHICLE_OVERRIDES,
}, default={"model": "nanoplus", "overrides": {}})

CONTROLLER_PARAMS = Section("what the controller's params say, where they differ from the handout's Nano+ "
                            "(default: the Nano+, whatever the vehicle flown)", _VEHICLE_FIELDS, default={})

# ----- the world's disturbances (reference.world) -------------------------------

TURBULENCE = Section("seeded turbulence on top of the wind", {
    "sigma": Number("standard deviation of the turbulent air velocity on each axis, m/s",
                    required=True, above=0.0, at_most=20.0),
    "time_scale": Number("correlation time of its Dryden spectrum (length scale / wind speed), s",
                         default=1.0, above=0.0, at_most=100.0),
    "seed": Number("a whole number: the same seed, the same air", required=True, integer=True, at_least=0.0),
})

GUST = Section("a one-off force pulse (1 - cosine shape)", {
    "time": Number("when it starts, s", required=True, at_least=0.0),
    "duration": Number("how long it lasts, s", required=True, above=0.0, at_most=60.0),
    "force": Vector("its peak force, world frame, N", 3, required=True),
})

WIND = Section("moving air and the drag it causes (absent: no air at all, no drag)", {
    "velocity": Vector("the air's velocity, world frame, m/s (a wind from +x is [-W, 0, 0])", 3,
                       default=[0.0, 0.0, 0.0]),
    "drag_coefficient": Number("c of the drag force -c |v - w| (v - w), kg/m",
                               default=DEFAULT_DRAG_COEFFICIENT, at_least=0.0, at_most=10.0),
    "turbulence": TURBULENCE,
    "gust": GUST,
}, default=None)

SENSOR_UNITS = {"pos": "m", "vel": "m/s", "euler": "rad", "omega": "rad/s"}
SENSORS = Section("noise on the state the controller sees (scoring uses the true state)", {
    "seed": Number("a whole number: the same seed, the same noise", required=True, integer=True, at_least=0.0),
    "noise": Section("standard deviation of the noise, per field (the same on each axis)", {
        name: Number(f"of {name}, {unit}", at_least=0.0) for name, unit in SENSOR_UNITS.items()
    }, default={}),
    "bias_walk": Section("a random-walk bias, per field: its intensity", {
        name: Number(f"of {name}, {unit}/sqrt(s)", at_least=0.0) for name, unit in SENSOR_UNITS.items()
    }, default={}),
}, default=None)

LATENCY = Section("delays, in control ticks", {
    "state_ticks": Number("the controller sees the state this many control ticks old", default=0,
                          integer=True, at_least=0.0, at_most=1000.0),
    "command_ticks": Number("a command takes effect this many control ticks after it was given", default=0,
                            integer=True, at_least=0.0, at_most=1000.0),
}, default=None)


def _motor_fault(doc: str, factor_doc: str) -> Section:
    return Section(doc, {
        "rotor": Number("which rotor: 1 (+b1), 2 (+b2), 3 (-b1) or 4 (-b2)", required=True, integer=True,
                        at_least=1.0, at_most=4.0),
        "factor": Number(factor_doc, required=True, above=0.0, at_most=1.0),
        "time": Number("from when, s", default=0.0, at_least=0.0),
    })


MOTOR_FAULTS = Section("motor faults, each from its time to the end of the flight", {
    "speed_cut": _motor_fault("a rotor that cannot reach its top speed",
                              "the share of its top speed it can still reach (0 to 1)"),
    "km_drop": _motor_fault("a motor that follows its command slowly", "the share of km it keeps (0 to 1)"),
}, default=None)

INITIAL_STATE = Section("where the flight starts (default: at rest at the trajectory's start)", {
    "pos": Vector("position, m", 3),
    "vel": Vector("velocity, m/s", 3),
    "quat": Vector("attitude quaternion w, x, y, z", 4),
    "omega": Vector("body rates, rad/s", 3),
    "rotor_speeds": Vector("rotor speeds, rpm", 4, at_least=0.0),
}, default=None, nullable=True)

_T = Termination()
TERMINATION = Section("when the flight ends", {
    "t_final": Number("time limit, s", default=_T.t_final, above=0.0, at_most=600.0),
    "pos_tol": Number("distance to the stop that counts as arrived, m", default=_T.pos_tol, above=0.0),
    "vel_tol": Number("speed that counts as at rest, m/s", default=_T.vel_tol, above=0.0),
    "min_time": Number("earliest completion, s", default=_T.min_time, at_least=0.0),
    "max_speed": Number("speed that ends the flight as over-speed, m/s", default=_T.max_speed, above=0.0),
    "max_spin": Number("body rate that ends the flight as over-spin, rad/s", default=_T.max_spin, above=0.0),
    "fly_away_m": Number("distance from the desired position that ends the flight, m",
                         default=_T.fly_away_m, above=0.0),
    "stop_rule": Choice("grader (at rest within pos_tol of the stop once the desired state is there too) or "
                        "course (the course's flightsim: |x - stop| < pos_tol and |v| <= vel_tol, whatever the "
                        "desired state)", ("grader", "course"), default="grader"),
}, default={})

LIMITS = Section("the sandbox's limits for the student's code (unset: the sandbox's defaults)", {
    "controller_call_s": Number("longest controller call, s", above=0.0, at_most=60.0),
    "trajectory_call_s": Number("longest trajectory call, s", above=0.0, at_most=60.0),
    "import_s": Number("longest import of the submission's modules, s", above=0.0, at_most=600.0),
    "run_wall_s": Number("wall-clock time for the whole run, s", above=0.0, at_most=3600.0),
    "run_cpu_s": Number("CPU time for the whole run, s", above=0.0, at_most=3600.0),
    "memory_mb": Number("memory of the student's process, MB", above=0.0, at_most=65536.0, integer=True),
    "output_kb": Number("what the student's code may print, kB", above=0.0, at_most=1048576.0, integer=True),
}, default={})

# threshold key -> (metric it limits, how a reason names it, unit)
THRESHOLDS = {
    "max_completion_time_s": ("completion_time_s", "completion time", "s"),
    "max_rms_error_m": ("rms_error_m", "RMS error", "m"),
    "max_peak_error_m": ("max_error_m", "largest position error", "m"),
    "max_path_error_m": ("path_error_m", "path error", "m"),
    "max_final_error_m": ("final_error_m", "final error", "m"),
    "max_peak_tilt_deg": ("peak_tilt_deg", "peak tilt", "deg"),
    "max_saturation_share": ("saturation_share", "share of ticks with a saturated rotor", ""),
}

TIME_CREDIT = Section("partial credit for speed", {
    "share": Number("share of the points that depends on the completion time (0 to 1)",
                    required=True, above=0.0, at_most=1.0),
    "full_at_s": Number("completion time that earns the whole share, s", required=True, above=0.0),
    "zero_at_s": Number("completion time that earns none of it, s", required=True, above=0.0),
})

ERROR_CREDIT = Section("partial credit for accuracy", {
    "share": Number("share of the points that depends on the RMS error (0 to 1)",
                    required=True, above=0.0, at_most=1.0),
    "full_at_m": Number("RMS error that earns the whole share, m", required=True, above=0.0),
    "zero_at_m": Number("RMS error that earns none of it, m", required=True, above=0.0),
})

# What a student trajectory whose vel or acc is not the derivative of its pos or vel costs:
# by default it is flown and scored, less this share of the points (scenarios/README.md,
# "How a scenario is scored", says why this share)
DEFAULT_DERIVATIVE_SHARE = 0.25

DERIVATIVES = Section("what a trajectory whose vel or acc is not the derivative of pos or vel costs", {
    "on_failure": Choice("penalty (flown and scored, less `share` of the points) or fail (spec_failed, "
                         "no points)", ("penalty", "fail"), default="penalty"),
    "share": Number("the share of the points a penalty costs (0 to 1)", default=DEFAULT_DERIVATIVE_SHARE,
                    above=0.0, at_most=1.0),
}, default={})

SCORING = Section("how the flight turns into points", {
    "points": Number("what the scenario is worth", default=10.0, above=0.0, at_most=1000.0),
    **{key: Number(f"the {label} must not be above this, {unit or 'a share from 0 to 1'}", above=0.0)
       for key, (_, label, unit) in THRESHOLDS.items()},
    "time_credit": TIME_CREDIT,
    "error_credit": ERROR_CREDIT,
    "derivatives": DERIVATIVES,
}, default={})

SCENARIO = Section("a scenario", {
    "name": Text("a short name", required=True, pattern=r"[a-z0-9][a-z0-9_-]{0,63}",
                 pattern_doc="lower-case letters, digits, '_' and '-' (at most 64, starting with a letter "
                             "or digit)", pattern_fix="write e.g. helix_fast"),
    "description": Text("one sentence shown in reports", default=""),
    "visibility": Choice("public (students see it) or hidden (instructors only)",
                         ("public", "hidden"), required=True),
    "trajectory": TRAJECTORY,
    "spec": Choice("the geometry a student trajectory must meet", ("helix", "diamond", "waypoints", "none")),
    "vehicle": VEHICLE,
    "controller_params": CONTROLLER_PARAMS,
    "wind": WIND,
    "sensors": SENSORS,
    "latency": LATENCY,
    "motor_faults": MOTOR_FAULTS,
    # ideal by default: the handout's "first approximation" (section 3.3), what students design
    # for; the motor lag is a condition a scenario declares (scenarios/README.md, "Motors")
    "motors": Choice("ideal (rotors at their commanded speed at once, the handout's first approximation) or "
                     "first_order (the motor lag of handout section 3.3, km = 20 1/s)",
                     ("ideal", "first_order"), default="ideal"),
    # per_rotor: every moment comes from the clamped rotors (the physics); course: the course
    # simulator's rule, the yaw moment passed through unlimited (scenarios/README.md, "Thrust limits")
    "thrust_limits": Choice("per_rotor (thrust and every moment from the clamped rotors) or course (the "
                            "course simulator's rule: the yaw moment unlimited; with ideal motors only)",
                            ("per_rotor", "course"), default="per_rotor"),
    "control_rate_hz": Number("controller calls per second, Hz", default=DEFAULT_CONTROL_RATE_HZ, above=0.0,
                              at_most=10000.0),
    "initial_state": INITIAL_STATE,
    "termination": TERMINATION,
    "limits": LIMITS,
    "scoring": SCORING,
})
