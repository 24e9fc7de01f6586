"""Reports of a grading: the HTML page for people, results.json and JUnit XML for machines.

    render_html(results, artifacts, library=INLINE) -> str
    write_report(out_dir, results, artifacts, library=INLINE) -> Path    out_dir/index.html
    write_shared_library(directory) -> Path      the one plotting library of shared(up) reports
    write_results_json(path, results) -> None
    redact_for_students(results) -> dict
    write_junit(path, results_list) -> None

``library`` (grader.report.library) is INLINE (one portable file, about 1 MB), shared(up)
(the page loads <up>/SHARED_FILE, which the caller writes once for many reports) or
LEGACY (the old 6 MB layout, for measuring against).
"""
from .artifacts import ScenarioArtifacts
from .html import render_html, write_report
from .junit import write_junit
from .library import INLINE, LEGACY, SHARED_FILE, Placement, shared, write_shared_library
from .redact import redact_for_students
from .results_json import write_results_json

__all__ = ["ScenarioArtifacts", "render_html", "write_report", "write_results_json",
           "write_junit", "redact_for_students", "INLINE", "LEGACY", "SHARED_FILE", "Placement",
           "shared", "write_shared_library"]
