"""The student's view of a results dict: hidden scenarios shrink to their outcome."""
from __future__ import annotations

import copy

# The only facts about a hidden scenario that anything a student may see carries.
HIDDEN_KEYS = ("name", "visibility", "verdict", "passed", "points", "max_points")


def is_hidden(scenario: dict) -> bool:
    """A scenario counts as hidden unless it says it is public: a missing or misspelt
    visibility must never leak a hidden scenario's details."""
    return scenario.get("visibility") != "public"


def redact_scenario(scenario: dict) -> dict:
    reduced = {key: copy.deepcopy(scenario[key]) for key in HIDDEN_KEYS if key in scenario}
    reduced["visibility"] = "hidden"  # also for one that named no visibility: it was treated so
    return reduced


def redact_for_students(results: dict) -> dict:
    """A copy of ``results`` that a student may see.

    Inputs: results, a results dict (schema_version 1, see docs/results-json.md).
    Outputs: a new dict with ``audience`` set to "student" and every hidden
        scenario reduced to name, visibility, verdict, passed, points, max_points;
        public scenarios and the top level are copied unchanged. The input is not
        modified.
    """
    out = {key: copy.deepcopy(value) for key, value in results.items() if key != "scenarios"}
    out["audience"] = "student"
    out["scenarios"] = [redact_scenario(s) if is_hidden(s) else copy.deepcopy(s)
                        for s in results.get("scenarios", [])]
    return out
