"""The course's flightsim test files (JSON) as scenario YAML of the flightsim form.

A course test file is ``{"initial_state": {"x": [3], "v": [3], "q": [i, j, k, w], "w": [3]},
"points": [[x, y, z], ...]}``. Its scenario: the student's WaypointTraj through the points on
the Crazyflie, from that initial state, with the course's stop rule (|x - end| < 0.02 m,
|v| <= 0.02 m/s, the course's failure limits), each waypoint passed within the radius, 60 s.
"""
from __future__ import annotations

import json
import math
import re
from pathlib import Path

STATE_KEYS = {"x": 3, "v": 3, "q": 4, "w": 3}


class ImportProblem(ValueError):
    """A course file that cannot become a scenario; the sentence names the file and the key."""


def _numbers(value, n: int, where: str, path: Path) -> list:
    if not (isinstance(value, list) and len(value) == n and all(isinstance(v, (int, float))
                                                                 and not isinstance(v, bool) and math.isfinite(v)
                                                                 for v in value)):
        raise ImportProblem(f"{path}: {where} must be a list of {n} finite numbers, not {json.dumps(value)[:60]}")
    return [float(v) for v in value]


def read_course_test(path: Path) -> tuple:
    """(initial_state with x, v, q (i j k w), w; points) of a course test file; ImportProblem otherwise."""
    path = Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise ImportProblem(f"{path}: cannot be read ({exc.strerror})") from None
    except UnicodeDecodeError:
        raise ImportProblem(f"{path}: is not UTF-8 text; a course test file is JSON") from None
    except json.JSONDecodeError as exc:
        raise ImportProblem(f"{path}: is not valid JSON (line {exc.lineno}: {exc.msg})") from None
    if not isinstance(data, dict):
        raise ImportProblem(f"{path}: holds a {type(data).__name__}; a course test file is an object with "
                            "initial_state and points")
    for key in ("initial_state", "points"):
        if key not in data:
            raise ImportProblem(f"{path}: missing key '{key}' (a course test file has initial_state and points)")
    state = data["initial_state"]
    if not isinstance(state, dict):
        raise ImportProblem(f"{path}: initial_state must be an object with x, v, q and w")
    clean = {}
    for key, n in STATE_KEYS.items():
        if key not in state:
            raise ImportProblem(f"{path}: missing key 'initial_state.{key}'")
        clean[key] = _numbers(state[key], n, f"initial_state.{key}", path)
    if not any(clean["q"]):
        raise ImportProblem(f"{path}: initial_state.q is zero; write [0, 0, 0, 1] for level")
    points = data["points"]
    if not isinstance(points, list) or not 1 <= len(points) <= 1000:
        raise ImportProblem(f"{path}: points must be a list of 1 to 1000 points [x, y, z]")
    return clean, [_numbers(p, 3, f"points[{i}]", path) for i, p in enumerate(points)]


def _name(path: Path) -> str:
    stem = re.sub(r"[^a-z0-9_-]+", "_", path.stem.lower()).strip("_-") or "course_test"
    return stem[:64]


def scenario_yaml(path: Path, radius: float = 0.5, visibility: str = "public") -> str:
    """The scenario file's text for one course test file."""
    state, points = read_course_test(path)
    x, y, z, w = state["q"]
    start_is_end = state["x"] == points[-1]

    def row(values):
        return "[" + ", ".join(f"{v:g}" for v in values) + "]"

    return "\n".join([
        f"# Imported from the course's test file {Path(path).name} by grader scenario import: its initial",
        "# state and points, the course's stop rule and failure limits, each waypoint within the radius, 60 s.",
        f"name: {_name(Path(path))}",
        f"description: \"The course's test {Path(path).stem}: your WaypointTraj through {len(points)} points.\"",
        f"visibility: {visibility}",
        "trajectory:",
        "  source: student",
        "  module: waypoint_traj",
        "  points: [" + ", ".join(row(p) for p in points) + "]",
        f"  radius: {radius:g}",
        "vehicle:",
        "  model: crazyflie",
        "initial_state:",
        f"  pos: {row(state['x'])}",
        f"  vel: {row(state['v'])}",
        f"  quat: {row([w, x, y, z])}    # the course's [i, j, k, w] as w, x, y, z",
        f"  omega: {row(state['w'])}",
        "termination:",
        "  t_final: 60",
        *(["  min_time: 1.0        # s: the flight starts at its end"] if start_is_end else []),
        "  stop_rule: course",
        "  pos_tol: 0.02",
        "  vel_tol: 0.02",
        "  max_speed: 100",
        "  max_spin: 100",
        "  fly_away_m: 20",
        "limits:",
        "  controller_call_s: 1.0",
        "  trajectory_call_s: 1.0",
        "  run_wall_s: 180",
        "scoring:",
        "  points: 10",
        "",
    ])
