"""A markdown summary of a results.json, for a CI job summary ($GITHUB_STEP_SUMMARY).

Independent of grader.report: it reads only the shared data model (schema_version 1),
so a CI job can run it on any results.json. A hidden scenario shows only its name,
verdict and points.

Usage: python -m grader.summary REPORTS/NAME/results.json [...] >> "$GITHUB_STEP_SUMMARY"
"""
from __future__ import annotations

import json
import sys
from pathlib import Path


def _cell(text) -> str:
    # A pipe or a newline would break the markdown table.
    return str(text).replace("|", "\\|").replace("\n", " ")


def _num(value, unit: str = "") -> str:
    return "-" if value is None else f"{round(value, 3):g}{unit}"


def markdown_summary(results: dict) -> str:
    """Render one submission's results as markdown.

    Inputs: results, a results dict (schema_version 1).
    Outputs: markdown text: a headline, a table (scenario, verdict, points, completion
    time s, RMS error m) and the reasons of each failed public scenario.
    """
    lines = []
    mark = "PASSED" if results.get("passed") else "FAILED"
    lines.append(f"## {_cell(results.get('submission', '?'))}: {_num(results.get('score'))} / "
                 f"{_num(results.get('max_score'))} points, {mark}")
    warning = (results.get("isolation") or {}).get("warning")
    if warning:
        lines += ["", f"> {_cell(warning)}"]
    lines += ["", "| scenario | verdict | points | completion time | RMS error |", "|---|---|---|---|---|"]
    for s in results.get("scenarios", []):
        metrics = s.get("metrics") or {}
        public = s.get("visibility") != "hidden"
        status = ("pass" if s.get("passed") else "FAIL")
        time_s = _num(metrics.get("completion_time_s"), " s") if public else "(hidden)"
        rms = _num(metrics.get("rms_error_m"), " m") if public else "(hidden)"
        lines.append(f"| {_cell(s['name'])} | {status}: {_cell(s.get('verdict'))} | "
                     f"{_num(s.get('points'))} / {_num(s.get('max_points'))} | {time_s} | {rms} |")
    failed = [s for s in results.get("scenarios", []) if not s.get("passed") and s.get("visibility") != "hidden"]
    for s in failed:
        reasons = s.get("reasons") or [s.get("message") or s.get("verdict")]
        lines += ["", f"**{_cell(s['name'])}**:"] + [f"- {_cell(r)}" for r in reasons[:10]]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    paths = [Path(p) for p in (sys.argv[1:] if argv is None else argv)]
    if not paths:
        print("usage: python -m grader.summary RESULTS.json [...]", file=sys.stderr)
        return 2
    status = 0
    for path in paths:
        try:
            results = json.loads(path.read_text())
        except FileNotFoundError:
            print(f"## {path}: no results\n\nThe grader wrote no {path}; see the job log.\n")
            status = 1
            continue
        except (OSError, json.JSONDecodeError) as exc:
            print(f"grader.summary: {path}: not a readable results.json ({exc})", file=sys.stderr)
            return 2
        print(markdown_summary(results))
    return status


if __name__ == "__main__":
    sys.exit(main())
