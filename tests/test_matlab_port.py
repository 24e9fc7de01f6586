"""A Python controller and its Matlab port, both written here, score the same.

submissions/reference/ (numpy, in the Python child) and submissions/reference-matlab/
(Octave, in the Octave child) are the same answer key line by line: the same gains, the
same geometric controller, the same helix and diamond. Flown through the same sandbox on
the public scenarios they must agree to 1e-6 m of RMS error and within one control tick of
completion time: any difference in what either child receives (a field of qd or params,
a row of I, the yaw convention) or returns would show far above that.
"""
from __future__ import annotations

from pathlib import Path

import pytest

from grader.commands.common import default_scenario_dirs
from grader.grade.pipeline import grade_submission
from grader.sandbox import probe_isolation, strict_possible
from grader.sandbox.policy import octave_cli
from grader.scenarios import load_scenarios

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.skipif(octave_cli() is None or not strict_possible(probe_isolation()),
                                reason="GNU Octave or a strict sandbox is missing here")


def test_the_python_and_the_matlab_answer_keys_score_the_same(tmp_path):
    public = load_scenarios(default_scenario_dirs(include_hidden=False), include_hidden=False)
    graded = {}
    for name in ("reference", "reference-matlab"):
        graded[name] = grade_submission(ROOT / "submissions" / name, public, tmp_path, audience="student",
                                        jobs=2, write=False)
    assert graded["reference"]["language"] == "python" and graded["reference-matlab"]["language"] == "matlab"
    python = {s["name"]: s for s in graded["reference"]["scenarios"]}
    matlab = {s["name"]: s for s in graded["reference-matlab"]["scenarios"]}
    assert set(python) == set(matlab) == {s.name for s in public}
    for name, p in python.items():
        m = matlab[name]
        assert p["verdict"] == m["verdict"] == "ok", (name, p["reasons"], m["reasons"])
        assert abs(p["metrics"]["rms_error_m"] - m["metrics"]["rms_error_m"]) <= 1e-6, name
        assert abs(p["metrics"]["max_error_m"] - m["metrics"]["max_error_m"]) <= 1e-6, name
        assert abs(p["metrics"]["completion_time_s"] - m["metrics"]["completion_time_s"]) <= 0.0021, name
        assert p["points"] == pytest.approx(m["points"], abs=1e-6), name


def test_a_matlab_submission_graded_twice_scores_bit_for_bit_the_same(tmp_path):
    hover = [s for s in load_scenarios(default_scenario_dirs(include_hidden=False), include_hidden=False)
             if s.name == "hover"]
    runs = [grade_submission(ROOT / "submissions" / "reference-matlab", hover, tmp_path, audience="student",
                             write=False)["scenarios"][0] for _ in range(2)]
    timing = {"controller_ms_median", "controller_ms_max"}
    assert {k: v for k, v in runs[0]["metrics"].items() if k not in timing} == \
        {k: v for k, v in runs[1]["metrics"].items() if k not in timing}
    assert runs[0]["points"] == runs[1]["points"] and runs[0]["message"] == runs[1]["message"]
