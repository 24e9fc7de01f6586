"""Reading scenario files: YAML with line numbers, validation, and the hidden-file rule.

Every problem in a file is collected (not only the first) and reported as one
line each: ``FILE:LINE: FIELD: what is wrong; how to fix it``.

Hidden means hidden: with ``include_hidden=False`` nothing under a directory
named ``hidden`` is opened or even listed, and a file whose ``visibility`` is
hidden is skipped when found in a directory and refused when named explicitly.
"""
from __future__ import annotations

import difflib
import hashlib
import math
import os
from pathlib import Path

import numpy as np
import yaml

from reference.loop import Termination
from reference.student_api import StudentOutputError, desired_from_student

from .model import DerivativeRule, ErrorCredit, Scenario, Scoring, TimeCredit
from .schema import SCENARIO, SENSOR_UNITS, THRESHOLDS, Context, Problem, check_section

SUFFIXES = (".yaml", ".yml")
SPEC_OF_MODULE = {"circle": "helix", "diamond": "diamond", "waypoint_traj": "waypoints"}
DEFAULT_WAYPOINT_RADIUS_M = 0.5  # the course's tests since 2021


class ScenarioError(Exception):
    """One or more problems in one or more scenario files.

    ``problems`` is a list of (path, Problem); ``path``, ``line``, ``field``,
    ``message``, ``fix`` are the first problem's. ``str()`` gives one line per problem.
    """

    def __init__(self, problems: list):
        self.problems = list(problems)
        path, first = self.problems[0]
        self.path, self.line, self.field = Path(path), first.line, first.field
        self.message, self.fix = first.message, first.fix
        super().__init__(str(self))

    @classmethod
    def single(cls, path, message: str, fix: str = "", line: int = 0, field: str = "") -> "ScenarioError":
        return cls([(Path(path), Problem(line, field, message, fix))])

    def __reduce__(self):
        # rebuilt from its problems, so it crosses process boundaries intact
        return (type(self), (self.problems,))

    def render_lines(self) -> list[str]:
        return [_render(path, p) for path, p in self.problems]

    def __str__(self) -> str:
        return "\n".join(self.render_lines())


def _shown(path: Path) -> str:
    """The path as a person would type it: relative to the working directory when inside it."""
    try:
        return str(Path(path).resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


def _render(path: Path, p: Problem) -> str:
    head = _shown(path) + (f":{p.line}" if p.line else "")
    body = (f"{p.field}: " if p.field else "") + p.message
    return f"{head}: {body}" + (f"; {p.fix}" if p.fix else "")


# ----- YAML with line numbers -----------------------------------------------------

def _to_python(node, path: str, lines: dict, ctx: Context, builder):
    """Plain Python values from a composed YAML node; records each field's 1-based line."""
    lines.setdefault(path, node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        builder.flatten_mapping(node)  # resolves "<<: *anchor" merges
        out = {}
        for key_node, value_node in node.value:
            key = builder.construct_object(key_node, deep=True)
            if not isinstance(key, str):
                ctx.problems.append(Problem(key_node.start_mark.line + 1, path,
                                            f"key {key!r} is not a word", "keys are names like t_final"))
                continue
            sub = f"{path}.{key}" if path else key
            if key in out:
                ctx.problems.append(Problem(key_node.start_mark.line + 1, sub,
                                            f"appears twice (also on line {lines[sub]})",
                                            "keep only one of them"))
                continue
            lines[sub] = key_node.start_mark.line + 1
            out[key] = _to_python(value_node, sub, lines, ctx, builder)
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_to_python(item, f"{path}[{i}]", lines, ctx, builder) for i, item in enumerate(node.value)]
    return builder.construct_object(node, deep=True)


def read_yaml(path: Path, text: str, *, what: str = "a scenario", guide: str = "scenarios/README.md",
              example: str = "name:, trajectory:, ...", error=None):
    """(data, lines) of a YAML text; raises ScenarioError (or ``error``, a subclass) for
    syntax errors, an empty file or a file that is not a mapping. what, guide, example: how
    the messages name the kind of file, its documentation and a few of its keys."""
    error = error or ScenarioError
    try:
        node = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as err:
        mark = err.problem_mark or err.context_mark
        problem = " ".join(x for x in (err.context, err.problem) if x) or "not valid YAML"
        raise error.single(path, f"YAML syntax error: {problem}",
                           "check the indentation (spaces, not tabs) and the ':' after each key",
                           line=(mark.line + 1) if mark else 0) from None
    except yaml.YAMLError as err:
        raise error.single(path, f"YAML error: {err}") from None
    if node is None:
        raise error.single(path, "the file is empty", f"write {what} (see {guide})", line=1)
    lines: dict = {}
    ctx = Context(lines=lines)
    builder = yaml.SafeLoader("")
    try:
        data = _to_python(node, "", lines, ctx, builder)
    except yaml.YAMLError as err:
        raise error.single(path, f"YAML error: {err}") from None
    if ctx.problems:
        raise error([(path, p) for p in ctx.problems])
    if not isinstance(data, dict):
        raise error.single(path, f"{what} is a mapping of keys ({example}), "
                                 f"but this file holds a {type(data).__name__}", f"see {guide}", line=1)
    return data, lines


# ----- cross-field rules -------------------------------------------------------------

def _check_trajectory(traj: dict, lines: dict, ctx: Context):
    """Student module or reference trajectory: consistent keys, a known name, usable parameters."""
    source = traj.get("source")
    waypoints = source == "student" and traj.get("module") == "waypoint_traj"
    for key in ("points", "radius"):
        if f"trajectory.{key}" in lines and not waypoints and traj.get("source") is not None:
            ctx.add(f"trajectory.{key}", f"only the flightsim form's trajectory (module: waypoint_traj) has {key}",
                    "remove it, or write 'module: waypoint_traj'" if source == "student" else
                    "remove it: a reference trajectory takes its points under params")
    if waypoints and traj.get("points") is None and "trajectory.points" not in lines:
        ctx.add("trajectory", "missing key 'points'", "add 'points: [[x, y, z], ...]', the waypoints WaypointTraj "
                "is built with")
    if source == "student":
        if traj.get("module") is None and "trajectory.module" not in lines:
            ctx.add("trajectory", "missing key 'module'", "add 'module: circle', 'module: diamond' or "
                    "'module: waypoint_traj'")
        for key in ("name", "params"):
            if f"trajectory.{key}" in lines:
                ctx.add(f"trajectory.{key}", "only a reference trajectory has a name and params",
                        "remove it, or write 'source: reference'")
        if "trajectory.desired_yaw" in lines:
            ctx.add("trajectory.desired_yaw", "the yaw of a student's own trajectory reaches the controller "
                    "as the student's module returns it", "remove it, or write 'source: reference'")
    elif source == "reference":
        if "trajectory.module" in lines:
            ctx.add("trajectory.module", "only a student trajectory has a module",
                    "remove it, or write 'source: student'")
        name = traj.get("name")
        if name is None:
            if "trajectory.name" not in lines:
                ctx.add("trajectory", "missing key 'name'", "name one of the reference trajectories")
            return
        _check_reference(name, traj.get("params") or {}, ctx)


def _check_reference(name: str, params: dict, ctx: Context):
    try:
        from reference import trajectories
    except ImportError as err:
        ctx.add("trajectory.name", f"the reference trajectories cannot be loaded ({err})",
                "reinstall quadgrader")
        return
    names = tuple(trajectories.NAMES)
    if name not in names:
        near = difflib.get_close_matches(name, names, n=1)
        ctx.add("trajectory.name", f"unknown reference trajectory {name!r}",
                f"did you mean {near[0]!r}?" if near else f"known: {', '.join(names)}")
        return
    try:
        fn = trajectories.make(name, **params)
        for t in (0.0, math.inf):
            desired_from_student(fn(t))
    except (ValueError, TypeError, StudentOutputError) as err:
        ctx.add("trajectory.params", f"not accepted by the {name!r} trajectory: {err}",
                "see scenarios/README.md for its parameters")
    except Exception as err:  # noqa: BLE001 - whatever the library raises, the file gets a sentence, not a traceback
        ctx.add("trajectory.params", f"the {name!r} trajectory cannot be built from these parameters "
                                     f"({type(err).__name__}: {err})", "see scenarios/README.md for its parameters")


def _check_spec(data: dict, ctx: Context):
    """The spec defaults from the module (circle: helix, diamond: diamond); a reference trajectory has none."""
    traj = data.get("trajectory") or {}
    spec = data.get("spec")
    module = traj.get("module") if traj.get("source") == "student" else None
    if spec is None:
        return SPEC_OF_MODULE.get(module)
    if spec == "none":
        return None
    if traj.get("source") == "reference":
        ctx.add("spec", "a spec checks a student's own trajectory; this one is the grader's",
                "remove 'spec', or write 'spec: none'")
    elif module and SPEC_OF_MODULE[module] != spec:
        ctx.add("spec", f"the {module} module must draw the {SPEC_OF_MODULE[module]}, not the {spec}",
                f"write 'spec: {SPEC_OF_MODULE[module]}' or 'spec: none'")
    return spec


def _check_vehicle(overrides: dict, ctx: Context, where: str = "vehicle.overrides", model: str = "nanoplus"):
    """A vehicle's parameters (the one flown, or the one the controller is told) make a vehicle."""
    lo = overrides.get("min_thrust_ratio")
    hi = overrides.get("max_thrust_ratio")
    from reference.vehicle import vehicle
    base = vehicle(model if model in ("nanoplus", "crazyflie") else "nanoplus")
    lo = base.min_thrust_ratio if lo is None else lo
    hi = base.max_thrust_ratio if hi is None else hi
    if hi <= 1.0:
        ctx.add(f"{where}.max_thrust_ratio",
                f"{hi:g} m g of thrust at most cannot hold the vehicle up", "use a value above 1")
    if lo >= hi:
        ctx.add(f"{where}.min_thrust_ratio", f"{lo:g} is not below max_thrust_ratio {hi:g}")
    inertia = overrides.get("I")
    if inertia is not None:
        m = np.array(inertia, dtype=float)
        if not np.allclose(m, m.T, rtol=1e-9, atol=1e-15):
            ctx.add(f"{where}.I", "the inertia matrix is not symmetric", "make I[i][j] equal I[j][i]")
        elif np.min(np.linalg.eigvalsh(m)) <= 0.0:
            ctx.add(f"{where}.I", "the inertia matrix is not positive definite")


def _check_world(data: dict, ctx: Context):
    """The disturbances fit the flight: they happen before its end and apply to its motors."""
    overrides = (data.get("vehicle") or {}).get("overrides") or {}
    if overrides.get("maxangle") is not None:
        ctx.add("vehicle.overrides.maxangle", "maxangle does not change the vehicle: it is only a number "
                "the controller is told", "write it under controller_params instead")
    t_final = (data.get("termination") or {}).get("t_final")
    faults = data.get("motor_faults") or {}
    if faults.get("km_drop") and data.get("motors") == "ideal":
        ctx.add("motor_faults.km_drop", "ideal motors (the default) have no lag for km to slow",
                "write 'motors: first_order', or remove km_drop")
    if data.get("thrust_limits") == "course" and (data.get("vehicle") or {}).get("model") == "crazyflie":
        ctx.add("thrust_limits", "thrust_limits: course is the Nano+ course's rule for (F, M) commands; the "
                "Crazyflie's course simulator clips rotor speeds, which is what it always does here",
                "remove 'thrust_limits', or write 'thrust_limits: per_rotor'")
    if data.get("thrust_limits") == "course":
        if data.get("motors") != "ideal":
            ctx.add("thrust_limits", "the course's thrust rule goes with ideal motors (the course's simulator has "
                    "no motor model)", "write 'motors: ideal', or 'thrust_limits: per_rotor'")
        for section in ("wind", "motor_faults"):
            if data.get(section):
                ctx.add(section, f"the course's thrust rule (thrust_limits: course) has no {section.replace('_', ' ')}",
                        f"remove '{section}', or write 'thrust_limits: per_rotor'")
        if (data.get("latency") or {}).get("command_ticks"):
            ctx.add("latency.command_ticks", "the course's thrust rule (thrust_limits: course) has no command delay",
                    "remove command_ticks, or write 'thrust_limits: per_rotor'")
    events = [(f"motor_faults.{key}.time", (faults.get(key) or {}).get("time")) for key in ("speed_cut", "km_drop")]
    events.append(("wind.gust.time", ((data.get("wind") or {}).get("gust") or {}).get("time")))
    for path, when in events:
        if when is not None and t_final is not None and when >= t_final:
            ctx.add(path, f"{when:g} s is not before t_final {t_final:g} s, so it would never happen",
                    "make it earlier, or the time limit longer")
    sensors = data.get("sensors")
    already = any(p.field.startswith("sensors.") for p in ctx.problems)  # a wrong value reads as 0 here
    if sensors and not already and not any((sensors.get(part) or {}).get(k) for part in ("noise", "bias_walk")
                           for k in SENSOR_UNITS):
        ctx.add("sensors", "every standard deviation and bias is 0, so the section changes nothing",
                "set e.g. 'noise: {pos: 0.005}', or remove 'sensors'")


def _check_ordering(data: dict, ctx: Context):
    term = data.get("termination") or {}
    if None not in (term.get("min_time"), term.get("t_final")) and term["min_time"] >= term["t_final"]:
        ctx.add("termination.min_time", f"{term['min_time']:g} s is not before t_final {term['t_final']:g} s")
    scoring = data.get("scoring") or {}
    shares = 0.0
    for key, lo, hi, unit in (("time_credit", "full_at_s", "zero_at_s", "s"),
                              ("error_credit", "full_at_m", "zero_at_m", "m")):
        credit = scoring.get(key)
        if not credit:
            continue
        if None not in (credit.get(lo), credit.get(hi)) and credit[lo] >= credit[hi]:
            ctx.add(f"scoring.{key}.{hi}", f"{credit[hi]:g} {unit} is not above {lo} {credit[lo]:g} {unit}",
                    f"credit falls from full at {lo} to zero at {hi}")
        shares += credit.get("share") or 0.0
    if shares > 1.0 + 1e-12:
        ctx.add("scoring", f"time_credit and error_credit shares add up to {shares:g}, more than 1",
                "make the shares add up to at most 1")
    state = data.get("initial_state") or {}
    if state.get("quat") is not None and not any(state["quat"]):
        ctx.add("initial_state.quat", "the quaternion is zero", "write [1, 0, 0, 0] for level")


def _check_location(path: Path, visibility, ctx: Context):
    """A file under hidden/ must say hidden, and one under public/ must not (public/ ships to students)."""
    # only the file's own directory: a checkout may well live under some other "public" directory
    folder = Path(path).resolve().parent.name.lower()
    if visibility == "public" and folder == "hidden":
        ctx.add("visibility", "the file is in a 'hidden' directory but says public",
                "write 'visibility: hidden', or move the file")
    if visibility == "hidden" and folder == "public":
        ctx.add("visibility", "the file is in a 'public' directory, which ships to students, but says hidden",
                "move it to a hidden directory, or write 'visibility: public'")


# ----- building the Scenario -----------------------------------------------------------

def load_scenario(path) -> Scenario:
    """Read and validate one scenario file.

    Inputs: path of a YAML file. Outputs: Scenario. Raises ScenarioError listing
    every problem in the file.
    """
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as err:
        raise ScenarioError.single(path, f"cannot read the file: {err.strerror or err}",
                                   "check the path") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as err:
        raise ScenarioError.single(path, f"not UTF-8 text (byte {err.start})", "save the file as UTF-8") from None
    data, lines = read_yaml(path, text)
    ctx = Context(lines=lines)
    clean = check_section(SCENARIO, data, "", ctx)
    traj = clean.get("trajectory") or {}
    if traj.get("source"):
        _check_trajectory(traj, lines, ctx)
    spec = _check_spec(clean, ctx)
    if spec is None and "derivatives" in ((data or {}).get("scoring") or {}):
        ctx.add("scoring.derivatives", "only a student trajectory with a spec has its vel and acc checked, "
                "and this scenario has none", "remove 'derivatives'")
    overrides = (clean.get("vehicle") or {}).get("overrides") or {}
    model = (clean.get("vehicle") or {}).get("model") or "nanoplus"
    _check_vehicle(overrides, ctx, model=model)
    _check_vehicle(clean.get("controller_params") or {}, ctx, "controller_params", model=model)
    _check_world(clean, ctx)
    _check_ordering(clean, ctx)
    _check_location(path, clean.get("visibility"), ctx)
    if ctx.problems:
        raise ScenarioError([(path, p) for p in sorted(ctx.problems, key=lambda p: p.line)])
    return _build(path, raw, clean, traj, spec, overrides)


# the file's limit names (chosen for instructors) -> the sandbox's Limits fields and unit factor
_LIMIT_FIELDS = {"run_cpu_s": ("cpu_s", 1), "output_kb": ("output_bytes", 1024)}


def sandbox_limits(limits: dict) -> dict:
    """The keyword arguments of grader.sandbox.Limits for the limits a file sets (others: defaults)."""
    out = {}
    for key, value in limits.items():
        if value is None:
            continue
        name, factor = _LIMIT_FIELDS.get(key, (key, 1))
        out[name] = value * factor
    return out


def _build(path: Path, raw: bytes, clean: dict, traj: dict, spec, overrides: dict) -> Scenario:
    scoring = clean["scoring"]
    thresholds = {k: scoring[k] for k in THRESHOLDS if scoring.get(k) is not None}
    tc, ec = scoring.get("time_credit"), scoring.get("error_credit")
    state = clean.get("initial_state")
    if state is not None:
        state = {k: v for k, v in state.items() if v is not None}
    return Scenario(
        name=clean["name"],
        description=clean["description"],
        visibility=clean["visibility"],
        path=path,
        sha256=hashlib.sha256(raw).hexdigest(),
        trajectory_source=traj["source"],
        trajectory_module=traj.get("module") if traj["source"] == "student" else None,
        trajectory_name=traj.get("name") if traj["source"] == "reference" else None,
        trajectory_params=dict(traj.get("params") or {}) if traj["source"] == "reference" else {},
        wrap_yaw=traj["source"] == "reference" and traj.get("desired_yaw", "wrapped") == "wrapped",
        spec=spec,
        vehicle_overrides=dict(overrides),
        controller_overrides=dict(clean.get("controller_params") or {}),
        wind=clean.get("wind"),
        sensors=clean.get("sensors"),
        latency=clean.get("latency"),
        motor_faults=clean.get("motor_faults"),
        motors=clean["motors"],
        thrust_limits=clean["thrust_limits"],
        control_rate_hz=clean["control_rate_hz"],
        initial_state=state or None,
        termination=Termination(**{k: v for k, v in clean["termination"].items() if k != "stop_rule"},
                                course_stop=clean["termination"].get("stop_rule") == "course"),
        limits=sandbox_limits(clean["limits"]),
        scoring=Scoring(points=scoring["points"], thresholds=thresholds,
                        time_credit=TimeCredit(**tc) if tc else None,
                        error_credit=ErrorCredit(**ec) if ec else None,
                        derivatives=DerivativeRule(**scoring["derivatives"])),
        vehicle_model=(clean.get("vehicle") or {}).get("model") or "nanoplus",
        points=tuple(tuple(p) for p in traj["points"]) if traj.get("points") else None,
        waypoint_radius_m=traj.get("radius") or DEFAULT_WAYPOINT_RADIUS_M,
    )


# ----- finding files, and the hidden rule -----------------------------------------------

def _under_hidden(path: Path) -> bool:
    return any(part.lower() == "hidden" for part in Path(path).resolve().parts)


def _says_hidden(path: Path) -> bool:
    """Whether a file declares visibility: hidden (unreadable files are left to load_scenario)."""
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError):
        return False
    return isinstance(data, dict) and data.get("visibility") == "hidden"


def _refuse(path: Path, why: str) -> ScenarioError:
    return ScenarioError.single(path, f"refused: {why}; this command reads public scenarios only",
                                "hidden scenarios are for instructor commands (grader grade)")


def _expand(directory: Path, include_hidden: bool) -> list[Path]:
    found = []
    for root, dirs, files in os.walk(directory):
        if not include_hidden:
            # prune before descending: a hidden directory is never listed
            dirs[:] = [d for d in dirs if d.lower() != "hidden"]
        dirs.sort()
        found += [Path(root) / f for f in files if f.endswith(SUFFIXES) and not f.startswith(".")]
    return sorted(found)


def find_scenarios(paths: list, *, include_hidden: bool) -> list[Path]:
    """Scenario files named by paths (directories expand to their *.yaml files, sorted).

    With include_hidden False, anything under a directory named "hidden" is
    refused (named explicitly) or never listed (inside a directory given), and
    files that declare visibility: hidden are refused (named) or skipped (found).
    Raises ScenarioError for a path that does not exist or is refused.
    """
    out, seen = [], set()
    for given in map(Path, paths):
        if not include_hidden and _under_hidden(given):
            raise _refuse(given, "it is under a directory named 'hidden'")
        if given.is_dir():
            files = _expand(given, include_hidden)
            if not include_hidden:
                files = [f for f in files if not _says_hidden(f)]
        elif given.is_file():
            if not include_hidden and _says_hidden(given):
                raise _refuse(given, "this scenario is hidden")
            files = [given]
        else:
            raise ScenarioError.single(given, "no such file or directory", "check the path")
        for f in files:
            key = f.resolve()
            if key not in seen:
                seen.add(key)
                out.append(f)
    return out


def load_scenarios(paths: list, *, include_hidden: bool) -> list[Scenario]:
    """Load every scenario named by paths (see find_scenarios); names must be unique.

    Raises ScenarioError listing the problems of all files together.
    """
    problems, scenarios, by_name = [], [], {}
    for f in find_scenarios(paths, include_hidden=include_hidden):
        try:
            s = load_scenario(f)
        except ScenarioError as err:
            problems += err.problems
            continue
        if s.hidden and not include_hidden:  # cannot happen after find_scenarios; kept as a guard
            raise _refuse(f, "this scenario is hidden")
        if s.name in by_name:
            first = by_name[s.name]
            line = read_yaml(f, f.read_text(encoding="utf-8"))[1].get("name", 1)
            problems.append((f, Problem(line, "name", f"{s.name!r} is also the name of {_shown(first.path)}",
                                        "give each scenario its own name")))
            continue
        by_name[s.name] = s
        scenarios.append(s)
    if problems:
        raise ScenarioError(problems)
    return scenarios
