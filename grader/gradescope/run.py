"""The autograder's entry point on Gradescope: grade ROOT/submission, write ROOT/results/results.json.

ROOT is /autograder on Gradescope, or $AUTOGRADER_ROOT (a test runs this in a fake tree).
The autograder zip's contents are in ROOT/source, with ``gradescope_config.json``
(``hidden_visibility``, ``allow_weak_isolation``) beside the scenarios.

Usage (from run_autograder): python -m grader.gradescope.run
"""
from __future__ import annotations

import json
import os
import stat
import sys
import tempfile
import time
from pathlib import Path

from ..atomic import write_json_atomic
from .results import gradescope_failure, gradescope_results

from ..grade.layout import CONTROLLER_FILES


SEARCH_DEPTH = 4        # folder levels of the upload searched for controller.py or controller.m
SEARCH_ENTRIES = 2000   # entries looked at, at most: the upload is the student's, and hostile


def _regular(path: Path) -> bool:
    """A regular file by lstat: never a symbolic link's target, never opened."""
    try:
        return stat.S_ISREG(os.lstat(path).st_mode)
    except OSError:
        return False


def find_submission(upload: Path) -> Path:
    """The directory holding the student's files (Python or Matlab): the upload itself, or the first folder
    (in name order, shallowest first) a student zipped them in (Gradescope keeps folders of an
    uploaded zip). Looks by lstat only, never into a symbolic link, within SEARCH_DEPTH
    levels and SEARCH_ENTRIES entries; the snapshot then refuses whatever is not a file."""
    if any(_regular(upload / m) for m in CONTROLLER_FILES):
        return upload
    level, seen = [upload], 0
    for _ in range(SEARCH_DEPTH):
        below = []
        for folder in level:
            try:
                entries = sorted(os.scandir(folder), key=lambda e: e.name)
            except OSError:
                continue
            seen += len(entries)
            if seen > SEARCH_ENTRIES:
                return upload
            for entry in entries:
                if entry.name == "__MACOSX" or entry.name.startswith(".") or not entry.is_dir(follow_symlinks=False):
                    continue
                if any(_regular(Path(entry.path) / m) for m in CONTROLLER_FILES):
                    return Path(entry.path)
                below.append(Path(entry.path))
        level = below
    return upload


def main() -> int:
    started = time.monotonic()
    root = Path(os.environ.get("AUTOGRADER_ROOT", "/autograder"))
    source = root / "source"
    out = root / "results" / "results.json"
    config = json.loads((source / "gradescope_config.json").read_text())
    try:
        from ..grade.pipeline import Ungradable, grade_submission
        from ..grade.snapshot import snapshot_submission
        from ..sandbox import protect
        from ..scenarios import load_scenarios
        # the grader and every scenario, the results, the upload: the child reads none of them
        protect(source, root / "results", root / "submission")
        dirs = [d for d in (source / "scenarios" / "public", source / "scenarios" / "hidden") if d.is_dir()]
        scenarios = load_scenarios(dirs, include_hidden=True)
        found = find_submission(root / "submission")
        # the snapshot is named "submission", so reports never carry the upload's own folder names
        with tempfile.TemporaryDirectory(prefix="gradescope-") as work, \
                snapshot_submission(found, name="submission") as snap:
            results = grade_submission(found, scenarios, Path(work) / "reports", audience="instructor",
                                       allow_weak_isolation=bool(config.get("allow_weak_isolation")),
                                       snapshot=snap, params_file=config.get("params_file") or "nanoplus")
        # the grader's own results.json beside Gradescope's, for the instructor's debugging
        write_json_atomic(root / "results" / "grader_results.json", results)
        warning = (results.get("isolation") or {}).get("warning")
        if warning:  # the instructor's log (stdout is hidden from students)
            print(f"autograder: {warning}")
        payload = gradescope_results(results, hidden_visibility=config["hidden_visibility"],
                                     execution_time_s=time.monotonic() - started,
                                     hidden_feedback=config.get("hidden_feedback") or "pass_fail")
        code = 0
    except Exception as exc:  # the grader's own failure: still a results.json Gradescope can show
        kind = "Ungradable" if type(exc).__name__ == "Ungradable" else type(exc).__name__
        print(f"autograder: {kind}: {exc}", file=sys.stderr)
        payload = gradescope_failure(str(exc) if kind == "Ungradable" else kind, time.monotonic() - started)
        code = 3
    write_json_atomic(out, payload)
    score = f"score {payload['score']:g}" if "score" in payload else "no score (the grader could not grade)"
    print(f"autograder: wrote {out}: {score}")
    return code


if __name__ == "__main__":
    sys.exit(main())
