"""grades.csv: one row per student, ready for a gradebook import.

Columns: student, total, max_total, passed, then ``<scenario> points`` for every scenario,
then ``<scenario> verdict``. Rows are sorted by student; scenarios keep their load order.
An ungradable submission has an empty total (the import leaves the cell blank rather than
recording a zero the student did not earn).
"""
from __future__ import annotations

import csv
import io


def _safe_cell(value) -> str:
    text = "" if value is None else (str(round(value, 4)) if isinstance(value, float) else str(value))
    # A leading =, +, - or @ would be read as a formula by spreadsheet gradebooks.
    if text[:1] in ("=", "+", "@") or (text[:1] == "-" and not _is_number(text)):
        text = "'" + text
    return text


def _is_number(text: str) -> bool:
    try:
        float(text)
        return True
    except ValueError:
        return False


def scenario_names(results: list[dict]) -> list[str]:
    """Scenario names in first-seen order over all results."""
    names: list[str] = []
    for result in results:
        for scenario in result.get("scenarios", []):
            if scenario["name"] not in names:
                names.append(scenario["name"])
    return names


def grades_csv(results: list[dict], attempts: dict | None = None) -> str:
    """Render the gradebook CSV.

    Inputs: results, results dicts (schema_version 1); attempts, for the queue's history:
        submission -> how many attempts it has, which adds the columns ``attempt`` (the
        one whose grade this row is, results' ``attempt``) and ``attempts`` after ``passed``.
    Outputs: the CSV text (RFC 4180 quoting, \\r\\n line ends).
    """
    names = scenario_names(results)
    buffer = io.StringIO()
    writer = csv.writer(buffer)
    extra = ["attempt", "attempts"] if attempts is not None else []
    writer.writerow(["student", "total", "max_total", "passed"] + extra
                    + [f"{n} points" for n in names] + [f"{n} verdict" for n in names])
    for result in sorted(results, key=lambda r: r["submission"]):
        by_name = {s["name"]: s for s in result.get("scenarios", [])}
        ungradable = result.get("verdict") == "ungradable"
        row = [result["submission"], None if ungradable else result.get("score"),
               result.get("max_score"), "yes" if result.get("passed") else "no"]
        if attempts is not None:
            row += [result.get("attempt"), attempts.get(result["submission"])]
        row += [None if ungradable else by_name.get(n, {}).get("points") for n in names]
        row += [by_name.get(n, {}).get("verdict", "not_run") for n in names]
        writer.writerow([_safe_cell(v) for v in row])
    return buffer.getvalue()
