"""The autograder's entry point on Gradescope: grade ROOT/submission, write ROOT/results/results.json.

ROOT is /autograder on Gradescope, or $AUTOGRADER_ROOT (a test runs this in a fake tree).
The autograder zip's contents are in ROOT/source, with ``gradescope_config.json``
(``hidden_visibility``, ``allow_weak_isolation``) beside the scenarios.

Usage (from run_autograder): python -m grader.gradescope.run
"""
from __future__ import annotations

import json
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

from ..atomic import write_json_atomic
from .results import gradescope_failure, gradescope_results

def find_submission(upload: Path) -> Path:
    """The directory holding the student's files (Python or Matlab): the upload itself, or
    the one folder a student zipped them in (Gradescope keeps folders of an uploaded zip)."""
    from ..grade.layout import CONTROLLER_FILES, has_controller
    if has_controller(upload):
        return upload
    inner = sorted(p for name in CONTROLLER_FILES for p in upload.rglob(name) if "__MACOSX" not in p.parts)
    return inner[0].parent if inner else upload


def main() -> int:
    started = time.monotonic()
    root = Path(os.environ.get("AUTOGRADER_ROOT", "/autograder"))
    source = root / "source"
    out = root / "results" / "results.json"
    config = json.loads((source / "gradescope_config.json").read_text())
    try:
        from ..grade.pipeline import Ungradable, grade_submission
        from ..scenarios import load_scenarios
        dirs = [d for d in (source / "scenarios" / "public", source / "scenarios" / "hidden") if d.is_dir()]
        scenarios = load_scenarios(dirs, include_hidden=True)
        with tempfile.TemporaryDirectory(prefix="gradescope-") as work:
            # a copy named "submission", so reports never carry the upload's own folder names
            submission = Path(work) / "submission"
            shutil.copytree(find_submission(root / "submission"), submission,
                            ignore=shutil.ignore_patterns("__pycache__", "__MACOSX"))
            results = grade_submission(submission, scenarios, Path(work) / "reports", audience="instructor",
                                       allow_weak_isolation=bool(config.get("allow_weak_isolation")))
        # the grader's own results.json beside Gradescope's, for the instructor's debugging
        write_json_atomic(root / "results" / "grader_results.json", results)
        warning = (results.get("isolation") or {}).get("warning")
        if warning:  # the instructor's log (stdout is hidden from students)
            print(f"autograder: {warning}")
        payload = gradescope_results(results, hidden_visibility=config["hidden_visibility"],
                                     execution_time_s=time.monotonic() - started)
        code = 0
    except Exception as exc:  # the grader's own failure: still a results.json Gradescope can show
        kind = "Ungradable" if type(exc).__name__ == "Ungradable" else type(exc).__name__
        print(f"autograder: {kind}: {exc}", file=sys.stderr)
        payload = gradescope_failure(str(exc) if kind == "Ungradable" else kind, time.monotonic() - started)
        code = 3
    write_json_atomic(out, payload)
    print(f"autograder: wrote {out}: score {payload['score']:g}")
    return code


if __name__ == "__main__":
    sys.exit(main())
