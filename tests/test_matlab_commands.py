"""The command line with Matlab submissions: simulate, run, validate and a mixed class."""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from grader.sandbox import probe_isolation, strict_possible
from grader.sandbox.policy import octave_cli

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.skipif(octave_cli() is None or not strict_possible(probe_isolation()),
                                reason="GNU Octave or a strict sandbox is missing here")


def _grader(*args, timeout=600):
    return subprocess.run([sys.executable, "-m", "grader", *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=timeout)


def test_simulate_flies_a_matlab_starter_in_the_sandbox_as_python_flies_its_own(tmp_path):
    matlab = _grader("simulate", "submissions/starter-matlab", "--trajectory", "ref:line")
    python = _grader("simulate", "submissions/starter", "--trajectory", "ref:line")
    assert matlab.returncode == python.returncode == 1, matlab.stderr
    assert "they fly in the sandbox (strict isolation on this machine)" in matlab.stdout
    assert "sandbox layers: " in matlab.stdout and "Traceback" not in matlab.stderr
    status = [line for line in matlab.stdout.splitlines() if line.strip().startswith("status")]
    assert status == [line for line in python.stdout.splitlines() if line.strip().startswith("status")]
    # perfect motors (simulate's default, as the scenarios'): the rotors drop to their minimum at
    # once, so the fall starts at the first tick rather than 50 ms of motor lag later
    assert "fell: 5.01 m below its desired position at t = 1.028 s" in status[0]


def test_run_in_process_and_validate_take_a_matlab_answer_key_through_the_sandbox(tmp_path):
    run = _grader("run", "submissions/reference-matlab", "--scenario", "scenarios/public/hover.yaml",
                  "--in-process", "--out", str(tmp_path))
    assert run.returncode == 0, run.stdout + run.stderr
    assert "verdict   ok  PASSED" in run.stdout
    record = json.loads(run.stdout.split("run       ", 1)[1].splitlines()[0])
    assert "in_process" not in record["isolation"] and record["calls"] > 500
    validate = _grader("validate", "scenarios/public/hover.yaml", "--answer-key", "submissions/reference-matlab")
    assert validate.returncode == 0 and validate.stdout.startswith("ok   "), validate.stdout + validate.stderr


def test_a_class_of_python_and_matlab_submissions_is_graded_together(tmp_path):
    klass = tmp_path / "class"
    for name, source in (("ana", "starter"), ("ben", "starter-matlab"), ("cy", "reference-matlab")):
        shutil.copytree(ROOT / "submissions" / source, klass / name)
    done = _grader("grade", str(klass), "--scenarios", "scenarios/public/hover.yaml", "--out",
                   str(tmp_path / "out"), "--jobs", "2")
    assert done.returncode == 1, done.stdout + done.stderr  # two starters fail
    languages = {n: json.loads((tmp_path / "out" / n / "results.json").read_text())["language"]
                 for n in ("ana", "ben", "cy")}
    assert languages == {"ana": "python", "ben": "matlab", "cy": "matlab"}
    grades = (tmp_path / "out" / "grades.csv").read_text()
    assert "cy,10.0" in grades and "ben,0.0" in grades
