"""Gradescope's results.json from a grader results dict (schema_version 1).

Gradescope's autograder specification: the top level carries ``score``,
``execution_time`` (s), ``output``, ``visibility``, ``stdout_visibility`` and ``tests``
(and optionally ``leaderboard``); each test has ``name``, ``score``, ``max_score``,
``status`` ("passed" / "failed"), ``output`` and ``visibility`` ("visible", "hidden",
"after_due_date", "after_published"). Here each scenario is one test, with its
``execution_time`` (s) too, and the leaderboard lists the completion time (s, lower is
better) of every public scenario that the submission passed.

A hidden scenario's test says only whether it passed, what its verdict word means and its
points: no reasons, metrics or output that would describe it.
"""
from __future__ import annotations

from ..report.redact import PASS_FAIL
from ..verdicts import describe

TEST_VISIBILITIES = ("visible", "hidden", "after_due_date", "after_published")
HIDDEN_CHOICES = ("hidden", "after_due_date")


def _public_output(scenario: dict) -> str:
    lines = [f"{scenario.get('verdict')}: {describe(scenario.get('verdict'))}"]
    if scenario.get("message"):
        lines.append(scenario["message"])
    lines += [f"- {reason}" for reason in scenario.get("reasons") or []]
    metrics = scenario.get("metrics") or {}
    for key, label, unit in (("completion_time_s", "completion time", "s"), ("rms_error_m", "RMS error", "m"),
                             ("max_error_m", "maximum error", "m")):
        if metrics.get(key) is not None:
            lines.append(f"{label}: {metrics[key]:.3f} {unit}")
    return "\n".join(lines)


def _hidden_output(scenario: dict, hidden_feedback: str) -> str:
    """A hidden scenario's test output: pass or fail, and its verdict word only with "verdict"."""
    outcome = "passed" if scenario.get("passed") else "failed"
    if hidden_feedback == PASS_FAIL:
        return f"{outcome}: a hidden test says only whether it passed"
    return f"{outcome} ({scenario.get('verdict')}): {describe(scenario.get('verdict'))}"


def gradescope_results(results: dict, *, hidden_visibility: str = "after_due_date",
                       execution_time_s: float = 0.0, hidden_feedback: str = PASS_FAIL) -> dict:
    """Convert a results dict to Gradescope's results.json.

    Inputs: results, from grade_submission; hidden_visibility, the Gradescope visibility
    of hidden scenarios' tests ("hidden" or "after_due_date"); execution_time_s, the
    wall time of the whole autograder run, s; hidden_feedback, what a hidden test says:
    "pass_fail" (the default, the handout's promise) or "verdict" (its verdict word too).
    Outputs: a dict ready for json.dump, per the Gradescope specification.
    """
    if hidden_visibility not in HIDDEN_CHOICES:
        raise ValueError(f"hidden visibility {hidden_visibility!r}: choose one of {', '.join(HIDDEN_CHOICES)}")
    tests, leaderboard = [], []
    for scenario in results.get("scenarios", []):
        public = scenario.get("visibility") == "public"
        run = scenario.get("run") or {}
        test = {
            "name": scenario["name"] + ("" if public else " (hidden)"),
            "score": float(scenario.get("points") or 0.0),
            "max_score": float(scenario.get("max_points") or 0.0),
            "status": "passed" if scenario.get("passed") else "failed",
            "output": _public_output(scenario) if public else _hidden_output(scenario, hidden_feedback),
            "visibility": "visible" if public else hidden_visibility,
            "execution_time": float(run.get("wall_s") or 0.0) if public else 0.0,
        }
        tests.append(test)
        time_s = (scenario.get("metrics") or {}).get("completion_time_s")
        if public and scenario.get("passed") and time_s is not None:
            leaderboard.append({"name": f"{scenario['name']} time (s)", "value": round(float(time_s), 3),
                                "order": "asc"})
    output = [f"{results.get('score', 0):g} / {results.get('max_score', 0):g} points"
              + (" - every scenario passed" if results.get("passed") else "")]
    if results.get("verdict") == "invalid_submission":
        output.append("The submission was refused before any of it ran:")
        output += [f"- {reason}" for reason in results.get("invalid_reasons") or []]
    output += [f"Note: {note}" for note in results.get("notes") or []]
    return {
        "score": float(results.get("score") or 0.0),
        "execution_time": round(float(execution_time_s), 3),
        "output": "\n".join(output),
        "visibility": "visible",
        "stdout_visibility": "hidden",
        "tests": tests,
        "leaderboard": leaderboard,
        # for the instructor (Gradescope stores it, students do not see it): how it was sandboxed
        "extra_data": {"isolation": results.get("isolation"), "submission_sha256": results.get("submission_sha256"),
                       "grader_version": results.get("grader_version")},
    }


def gradescope_failure(message: str, execution_time_s: float = 0.0) -> dict:
    """Gradescope's results.json when the grader could not grade at all (not the student's fault).

    It carries no score, neither at the top nor in a test: Gradescope's specification asks
    for one or the other, so no zero is recorded as the student's, and the output (shown
    to the student) says why and that the course staff must act.
    """
    return {
        "execution_time": round(float(execution_time_s), 3),
        "output": ("The autograder could not grade this submission; this is the grader's failure, not "
                   f"yours. Please tell the course staff. ({message})"),
        "visibility": "visible",
        "stdout_visibility": "hidden",
        "tests": [],
    }
