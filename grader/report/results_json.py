"""results.json: the machine-readable outcome of grading one submission (docs/results-json.md)."""
from __future__ import annotations

import json
import math
from pathlib import Path

from ..atomic import write_bytes_atomic as write_atomic
from .redact import HIDDEN_KEYS, is_hidden

SCHEMA_VERSION = 1

REQUIRED_TOP = ("schema_version", "grader_version", "submission", "submission_sha256",
                "score", "max_score", "passed", "scenarios")
REQUIRED_SCENARIO = ("name", "visibility", "scenario_sha256", "verdict", "passed", "points",
                     "max_points", "reasons", "metrics", "run")
REQUIRED_METRICS = ("completion_time_s", "rms_error_m", "max_error_m", "path_error_m")
REQUIRED_RUN = ("cpu_s", "wall_s", "max_rss_mb", "isolation")


class ResultsError(ValueError):
    """A results dict that does not follow the documented format."""


def results_problems(results: dict) -> list[str]:
    """Every way ``results`` departs from schema_version 1, as sentences naming the field.

    A hidden scenario may be reduced to name, visibility, passed, points, max_points (and
    verdict, unless the feedback is pass/fail); in a results dict whose audience is
    "student" it must be.
    """
    if not isinstance(results, dict):
        return [f"results must be a dict, got {type(results).__name__}"]
    problems = [f"missing top-level field {key!r}" for key in REQUIRED_TOP if key not in results]
    if results.get("schema_version", SCHEMA_VERSION) != SCHEMA_VERSION:
        problems.append(f"schema_version is {results['schema_version']!r}; this writer knows {SCHEMA_VERSION}")
    scenarios = results.get("scenarios", [])
    if not isinstance(scenarios, list):
        return problems + ["field 'scenarios' must be a list"]
    for i, s in enumerate(scenarios):
        where = f"scenarios[{i}] ({s.get('name', '?')!r})" if isinstance(s, dict) else f"scenarios[{i}]"
        if not isinstance(s, dict):
            problems.append(f"{where} must be a dict")
            continue
        reduced = is_hidden(s) and set(s) <= set(HIDDEN_KEYS)
        required = [k for k in HIDDEN_KEYS if k != "verdict"] if reduced else REQUIRED_SCENARIO
        problems += [f"{where} lacks field {key!r}" for key in required if key not in s]
        if is_hidden(s) and results.get("audience") == "student" and not reduced:
            extra = sorted(set(s) - set(HIDDEN_KEYS))
            problems.append(f"{where} is hidden in a student's results but carries {extra}; "
                            "pass the results through redact_for_students first")
        if reduced:
            continue
        for group, keys in (("metrics", REQUIRED_METRICS), ("run", REQUIRED_RUN)):
            value = s.get(group)
            if isinstance(value, dict):
                problems += [f"{where}.{group} lacks field {key!r}" for key in keys if key not in value]
            elif group in s:
                problems.append(f"{where}.{group} must be a dict")
    return problems


def _plain(value, where: str):
    """JSON-ready copy: numpy scalars and arrays become numbers and lists, tuples lists,
    non-finite floats null (JSON has no NaN; null reads as 'no value')."""
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, int):
        return int(value)
    if isinstance(value, float):
        return float(value) if math.isfinite(value) else None
    if isinstance(value, dict):
        out = {}
        for k, v in value.items():
            if not isinstance(k, str):
                raise ResultsError(f"{where}: key {k!r} is not a string")
            out[k] = _plain(v, f"{where}.{k}")
        return out
    if isinstance(value, (list, tuple)):
        return [_plain(v, f"{where}[{i}]") for i, v in enumerate(value)]
    if hasattr(value, "tolist"):  # numpy scalar or array
        return _plain(value.tolist(), where)
    raise ResultsError(f"{where}: {type(value).__name__} cannot be written to JSON")


def results_json_bytes(results: dict) -> bytes:
    """The exact bytes of results.json for ``results``: UTF-8, keys sorted, two-space
    indent, floats in Python's shortest round-trip form, a final newline. The same
    dict always gives the same bytes."""
    problems = results_problems(results)
    if problems:
        raise ResultsError("results do not follow results.json schema_version 1: " + "; ".join(problems))
    text = json.dumps(_plain(results, "results"), sort_keys=True, indent=2, ensure_ascii=False,
                      allow_nan=False)
    return (text + "\n").encode("utf-8")


def write_results_json(path: Path, results: dict) -> None:
    """Write ``results`` to ``path`` atomically (temporary file, then os.replace).

    Inputs: path, file to write; results, a results dict (docs/results-json.md).
    Raises ResultsError, naming the field, when a required field is missing or a
    student's results still carry a hidden scenario's details.
    """
    write_atomic(Path(path), results_json_bytes(results))
