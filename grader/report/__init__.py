"""Reports of a grading: the HTML page for people, results.json and JUnit XML for machines.

    render_html(results, artifacts) -> str
    write_report(out_dir, results, artifacts) -> Path       out_dir/index.html
    write_results_json(path, results) -> None
    redact_for_students(results) -> dict
    write_junit(path, results_list) -> None
"""
from .artifacts import ScenarioArtifacts
from .html import render_html, write_report
from .junit import write_junit
from .redact import redact_for_students
from .results_json import write_results_json

__all__ = ["ScenarioArtifacts", "render_html", "write_report", "write_results_json",
           "write_junit", "redact_for_students"]
