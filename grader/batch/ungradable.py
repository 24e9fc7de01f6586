"""The results dict for a submission the grader itself could not grade.

When a grading worker dies, hangs past its wall budget or raises ``Ungradable``, the
student still gets a results.json in the shared data model (schema_version 1), with the
verdict ``ungradable`` and the reason, never a silent zero: ``score`` is None so that a
gradebook import leaves the cell empty instead of recording 0.
"""
from __future__ import annotations

import html
from pathlib import Path

from .. import __version__
from ..atomic import write_json_atomic, write_text_atomic



def ungradable_result(submission: Path, scenarios, reason: str, *, audience: str = "instructor",
                      submission_sha256: str | None = None) -> dict:
    """Build the results dict of an ungradable submission.

    Inputs: submission, its directory; scenarios, the loaded scenarios (.name,
    .visibility, .sha256); reason, one sentence saying what failed on the grader's side;
    audience, "instructor" or "student"; submission_sha256, if already known.
    Outputs: a results dict (schema_version 1) with verdict "ungradable" throughout.
    """
    entries = []
    for scenario in scenarios:
        visibility = getattr(scenario, "visibility", "public")
        entry = {"name": scenario.name, "visibility": visibility, "verdict": "ungradable",
                 "passed": False, "points": 0.0, "max_points": _max_points(scenario)}
        if not (visibility == "hidden" and audience == "student"):
            entry.update({"scenario_sha256": getattr(scenario, "sha256", None),
                          "reasons": [reason], "message": reason})
        entries.append(entry)
    max_values = [e["max_points"] for e in entries]
    return {
        "schema_version": 1,
        "grader_version": __version__,
        "submission": Path(submission).name,
        "submission_sha256": submission_sha256,
        "audience": audience,
        "isolation": {"layers": [], "weakened": False, "warning": None},
        "score": None,
        "max_score": None if None in max_values else float(sum(max_values)),
        "passed": False,
        "verdict": "ungradable",
        "ungradable_reason": reason,
        "scenarios": entries,
    }


def _max_points(scenario):
    # Scenario objects are owned by grader.scenarios; read the points if they expose them.
    for attr in ("max_points", "points"):
        value = getattr(scenario, attr, None)
        if isinstance(value, (int, float)):
            return float(value)
    scoring = getattr(scenario, "scoring", None)
    value = getattr(scoring, "points", None)
    return float(value) if isinstance(value, (int, float)) else None


def write_ungradable_report(out_dir: Path, result: dict) -> Path:
    """Write OUT/<submission>/results.json and a one-paragraph index.html, atomically.

    Inputs: out_dir, the report root; result, from ``ungradable_result``.
    Outputs: the submission's report directory.
    """
    target = Path(out_dir) / result["submission"]
    write_json_atomic(target / "results.json", result)
    name = html.escape(result["submission"])
    reason = html.escape(result["ungradable_reason"])
    page = ("<!doctype html><html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>{name}: ungradable</title></head><body>"
            f"<h1>{name}: not graded</h1><p>The grader could not grade this submission: {reason}</p>"
            "<p>This is the grader's failure, not the student's; it will be graded again.</p>"
            "</body></html>\n")
    write_text_atomic(target / "index.html", page)
    return target
