"""The student's view of a results dict: hidden scenarios shrink to their outcome."""
from __future__ import annotations

import copy

# The only facts about a hidden scenario that anything a student may see carries.
HIDDEN_KEYS = ("name", "visibility", "verdict", "passed", "points", "max_points")

# What a student is told of a hidden scenario. pass_fail (the default) is the handout's promise:
# the results "will only tell you whether you passed or failed tests; it will not tell you
# what the test inputs were or why your code failed" (a verdict word, with unlimited attempts,
# is several bits about a hidden trajectory per try); verdict keeps the verdict word too.
PASS_FAIL, VERDICT = "pass_fail", "verdict"
HIDDEN_FEEDBACK = (PASS_FAIL, VERDICT)
_KEPT = {PASS_FAIL: tuple(k for k in HIDDEN_KEYS if k != "verdict"), VERDICT: HIDDEN_KEYS}


def is_hidden(scenario: dict) -> bool:
    """A scenario counts as hidden unless it says it is public: a missing or misspelt
    visibility must never leak a hidden scenario's details."""
    return scenario.get("visibility") != "public"


def redact_scenario(scenario: dict, hidden_feedback: str = PASS_FAIL) -> dict:
    reduced = {key: copy.deepcopy(scenario[key]) for key in _KEPT[hidden_feedback] if key in scenario}
    reduced["visibility"] = "hidden"  # also for one that named no visibility: it was treated so
    return reduced


def redact_for_students(results: dict, hidden_feedback: str = PASS_FAIL) -> dict:
    """A copy of ``results`` that a student may see.

    Inputs: results, a results dict (schema_version 1, see docs/results-json.md);
        hidden_feedback, "pass_fail" (the default) or "verdict".
    Outputs: a new dict with ``audience`` set to "student", ``hidden_feedback`` to the
        setting, and every hidden scenario reduced to name, visibility, passed, points,
        max_points (and verdict, with "verdict"); public scenarios and the rest of the top
        level are copied unchanged. The input is not modified.
    """
    if hidden_feedback not in HIDDEN_FEEDBACK:
        raise ValueError(f"hidden_feedback must be one of {HIDDEN_FEEDBACK}, not {hidden_feedback!r}")
    out = {key: copy.deepcopy(value) for key, value in results.items() if key != "scenarios"}
    out["audience"] = "student"
    out["hidden_feedback"] = hidden_feedback
    out["scenarios"] = [redact_scenario(s, hidden_feedback) if is_hidden(s) else copy.deepcopy(s)
                        for s in results.get("scenarios", [])]
    return out
