"""The fixed vocabulary of verdicts, used by the simulator, the sandbox, scoring and every report.

A scenario run ends with exactly one verdict. ``ok`` is the only passing one.
"""
from __future__ import annotations

VERDICTS = {
    # the scenario passed every check and threshold
    "ok": "passed",
    # the flight itself (reference.loop)
    "complete": "reached the stop (a flight status; a scenario that then misses a threshold gets threshold_missed)",
    "threshold_missed": "reached the stop, but missed a scoring threshold (time or error)",
    "timeout": "ran out of time: the flight's time limit, or a call past its deadline",
    "over_speed": "flew faster than the speed limit",
    "over_spin": "spun faster than the body-rate limit",
    "fly_away": "left the desired path by more than the allowed distance (or fell)",
    "diverged": "the simulated state became non-finite",
    # what the student's code returned or did
    "nan_command": "the controller returned NaN or inf",
    "invalid_output": "a function returned a value of the wrong type or shape",
    "runtime_error": "a function raised an exception",
    "import_error": "a module could not be imported (missing, syntax error, or it raised)",
    "missing_function": "a module lacks the function the API requires",
    "memory_limit": "the child exceeded its memory limit",
    "output_limit": "the child printed or wrote more than its output limit",
    "cpu_limit": "the child used more CPU time than its limit",
    "crashed": "the child process died (exit, signal) or broke the protocol",
    "spec_failed": "the submitted trajectory does not meet the handout's geometry",
    # the submission's CPU-time budget for all scenarios together ran out (grader.grade.budget)
    "budget_exhausted": "the submission's time budget for all scenarios ran out before this scenario finished",
    # the student's directory itself (grader.grade.snapshot, grader.grade.layout): nothing of it ran
    "invalid_submission": "the submission directory cannot be graded as it is: it breaks the rules for "
                          "submissions (a symbolic link, a special file, too big, too many files or too "
                          "deep, a bad name, an unreadable file) or is not one submission in one "
                          "language, so none of it ran",
    # the grader's own failure: never a zero for the student
    "ungradable": "the grader could not run this scenario; not the student's fault",
}

PASSING = frozenset({"ok"})
GRADER_FAULT = frozenset({"ungradable"})


def describe(verdict: str) -> str:
    return VERDICTS.get(verdict, verdict)
