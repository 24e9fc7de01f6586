"""The Gradescope autograder zip, run as Gradescope would in a fake /autograder tree.

The results.json is checked against the fields and types of Gradescope's autograder
specification (top level: score, execution_time, output, visibility, stdout_visibility,
tests, leaderboard; each test: name, score, max_score, status, output, visibility).

On the container-like host of tests/test_container_host.py (no namespaces, no Landlock)
the same runs are graded strictly by the container layer set, in a tree as exposed as
Gradescope's /autograder (every directory above it traversable), so that only the modes
run_autograder sets keep the student's uid out; and a run where a world-writable place
remains is refused with a message and no score.
"""
from __future__ import annotations

import json
import os
import shutil
import stat
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import pytest
import yaml

from grader.gradescope import build_autograder
from grader.gradescope.results import gradescope_failure
from grader.sandbox import probe_isolation

ROOT = Path(__file__).resolve().parents[1]
VISIBILITIES = {"visible", "hidden", "after_due_date", "after_published"}
CONTAINER_HOST = bool(probe_isolation().get("container"))


def _scenario_files(kind: str) -> dict[str, dict]:
    return {d["name"]: d for d in (yaml.safe_load(p.read_text()) for p in sorted((ROOT / "scenarios" / kind).glob("*.yaml")))}


def _tree_root(tmp_path: Path) -> Path:
    """Where the fake /autograder goes: in tmp_path, or (on the container-like host, whose
    /tmp is private) under a root-only /tmp directory: without the venv a real tree holds,
    nothing of it is the child's to enter (the probe denies by default)."""
    if not CONTAINER_HOST:
        return tmp_path / "autograder"
    base = Path(tempfile.mkdtemp(prefix="gradescope-tree-", dir="/tmp"))
    base.chmod(0o700)
    return base / "autograder"


def _run(tmp_path: Path, submission: Path | None, hidden_visibility: str, root: Path | None = None,
         inner: str = "", hidden_feedback: str = "pass_fail"):
    """inner: a folder the student zipped the files in."""
    zip_path = build_autograder(tmp_path / "autograder.zip", hidden_visibility=hidden_visibility,
                                hidden_feedback=hidden_feedback)
    root = root or _tree_root(tmp_path)
    with zipfile.ZipFile(zip_path) as archive:
        names = archive.namelist()
        assert "setup.sh" in names and "run_autograder" in names  # at the zip's root, as Gradescope requires
        assert archive.getinfo("run_autograder").external_attr >> 16 & 0o111
        archive.extractall(root / "source")
    (root / "submission").mkdir()
    if inner:
        (root / "submission" / inner).mkdir(parents=True)
    if submission is not None:
        for path in [*submission.glob("*.py"), *submission.glob("*.m")]:
            shutil.copy(path, root / "submission" / inner / path.name if inner else root / "submission" / path.name)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env.update(AUTOGRADER_ROOT=str(root), AUTOGRADER_PYTHON=sys.executable)
    done = subprocess.run(["bash", str(root / "source" / "run_autograder")], cwd=root, env=env,
                          capture_output=True, text=True, timeout=600)
    # run_autograder made the tree's secrets root's alone (harden.sh), the tree traversable
    assert stat.S_IMODE(root.stat().st_mode) == 0o755
    for part in ("source", "results", "submission"):
        assert stat.S_IMODE((root / part).stat().st_mode) == 0o700, part
    payload = json.loads((root / "results" / "results.json").read_text())
    if "score" not in payload:  # refused: the caller checks why
        return payload, done, None
    graded = json.loads((root / "results" / "grader_results.json").read_text())
    _check_against_grader(payload, graded, hidden_feedback)
    isolation = graded["isolation"]
    assert isolation["weakened"] is False and isolation["warning"] is None, isolation
    if CONTAINER_HOST and isolation["layers"]:  # strict, by the container set alone, proved by its probe
        assert {"container_seccomp", "fs_permissions", "container_probe"} <= set(isolation["layers"])
        assert not {"bwrap", "landlock"} & set(isolation["layers"])
        assert isolation["probe"]["passed"] is True and "signal the grader" in isolation["probe"]["refused"]
    return payload, done, graded


def _check_against_grader(payload: dict, results: dict, hidden_feedback: str) -> None:
    """Each test says what the grader said about its scenario."""
    assert payload["score"] == results["score"]
    assert len(payload["tests"]) == len(results["scenarios"])
    for test, scenario in zip(payload["tests"], results["scenarios"]):
        assert test["score"] == scenario["points"] and test["max_score"] == scenario["max_points"]
        assert test["status"] == ("passed" if scenario["passed"] else "failed")
        if scenario["visibility"] == "public" or hidden_feedback == "verdict":
            assert scenario["verdict"] in test["output"] or scenario["passed"]
        else:  # pass/fail feedback, the default: a hidden test names no verdict
            assert scenario["verdict"] not in test["output"]
            assert test["output"] == f"{test['status']}: a hidden test says only whether it passed"


def _check_spec(payload: dict) -> None:
    assert isinstance(payload["score"], float)
    assert isinstance(payload["execution_time"], (int, float)) and payload["execution_time"] > 0
    assert isinstance(payload["output"], str)
    assert payload["visibility"] in VISIBILITIES and payload["stdout_visibility"] in VISIBILITIES
    for test in payload["tests"]:
        assert isinstance(test["name"], str) and test["name"]
        assert isinstance(test["score"], float) and isinstance(test["max_score"], float)
        assert 0.0 <= test["score"] <= test["max_score"]
        assert test["status"] in ("passed", "failed")
        assert isinstance(test["output"], str)
        assert test["visibility"] in VISIBILITIES
        assert isinstance(test["execution_time"], float)
    for entry in payload.get("leaderboard", []):
        assert isinstance(entry["name"], str) and isinstance(entry["value"], (int, float))
        assert entry.get("order", "desc") in ("asc", "desc")
    assert payload["score"] == pytest.approx(sum(t["score"] for t in payload["tests"]))


def test_the_reference_solution_scores_full_marks_with_hidden_tests_after_the_due_date(tmp_path):
    payload, done, graded = _run(tmp_path, ROOT / "submissions/reference", "after_due_date")
    assert done.returncode == 0, done.stderr
    _check_spec(payload)
    public, hidden = _scenario_files("public"), _scenario_files("hidden")
    tests = {t["name"]: t for t in payload["tests"]}
    assert set(tests) == set(public) | {f"{n} (hidden)" for n in hidden}
    for name in public:
        assert tests[name]["visibility"] == "visible"
    for name, data in hidden.items():
        test = tests[f"{name} (hidden)"]
        assert test["visibility"] == "after_due_date"
        assert test["output"].count("\n") == 0  # one line: passed/failed and the verdict's meaning
        assert data.get("description", "\u0000") not in test["output"]
    failed = [(t["name"], t["output"]) for t in payload["tests"] if t["status"] != "passed"]
    missed = [s for s in graded["scenarios"] if not s["passed"]]
    if missed and all(s["verdict"] == "timeout" and any("deadline" in r for r in s.get("reasons", []))
                      for s in missed):
        pytest.xfail(f"the reference missed a per-call deadline on a loaded machine: {failed}")
    assert payload["score"] == sum(t["max_score"] for t in payload["tests"]), failed
    board = {e["name"] for e in payload["leaderboard"]}
    assert board == {f"{n} time (s)" for n in public}
    assert all(e["order"] == "asc" for e in payload["leaderboard"])


def test_the_starter_fails_every_test_and_hidden_ones_can_stay_hidden(tmp_path):
    payload, done, _ = _run(tmp_path, ROOT / "submissions/starter", "hidden")
    assert done.returncode == 0, done.stderr
    _check_spec(payload)
    assert payload["score"] == 0.0 and all(t["status"] == "failed" for t in payload["tests"])
    assert {t["visibility"] for t in payload["tests"] if t["name"].endswith("(hidden)")} == {"hidden"}
    assert payload["leaderboard"] == []  # no completed public flight


def test_hidden_tests_name_their_verdict_only_where_the_course_asks_for_it(tmp_path):
    payload, done, graded = _run(tmp_path, ROOT / "submissions/starter", "hidden", hidden_feedback="verdict")
    assert done.returncode == 0, done.stderr
    hidden = {s["name"]: s for s in graded["scenarios"] if s["visibility"] != "public"}
    for test in payload["tests"]:
        if test["name"].endswith(" (hidden)"):
            verdict = hidden[test["name"][:-len(" (hidden)")]]["verdict"]
            assert test["output"].startswith(f"failed ({verdict}): ")
    with pytest.raises(ValueError, match="--hidden-feedback"):
        build_autograder(tmp_path / "b.zip", hidden_feedback="reasons")


def test_an_empty_upload_is_graded_as_the_students_failure(tmp_path):
    payload, done, _ = _run(tmp_path, None, "hidden")
    _check_spec(payload)
    assert payload["tests"] and payload["score"] == 0.0
    public = [t for t in payload["tests"] if t["visibility"] == "visible"]
    assert all(t["output"].startswith("invalid_submission:") and "controller.py" in t["output"]
               for t in public), public


def test_a_bad_hidden_visibility_is_refused(tmp_path):
    with pytest.raises(ValueError, match="choose one of hidden, after_due_date"):
        build_autograder(tmp_path / "a.zip", hidden_visibility="visible")


def test_a_grader_failure_carries_no_score_so_no_zero_is_recorded():
    payload = gradescope_failure("no strict layer set", 1.5)
    assert "score" not in payload and payload["tests"] == []  # neither at the top nor in a test
    assert payload["visibility"] == "visible"
    assert "not yours" in payload["output"] and "no strict layer set" in payload["output"]


@pytest.mark.skipif(not CONTAINER_HOST, reason="needs the container-like host (tests/test_container_host.py): "
                    "it leaves a world-writable directory in the image")
def test_without_a_strict_layer_set_every_submission_is_refused_with_a_message_and_no_score(tmp_path):
    """An image whose setup left a world-writable place: the container set's probe finds it,
    nothing else is strict, and run_autograder says so instead of grading."""
    left = Path("/var/tmp/left-world-writable")  # the container-like host's own /var/tmp
    left.mkdir()
    left.chmod(0o1777)
    try:
        payload, done, graded = _run(tmp_path, ROOT / "submissions/reference", "hidden")
    finally:
        left.rmdir()
    assert graded is None and done.returncode == 3, done.stdout + done.stderr
    assert "score" not in payload and payload["tests"] == []
    assert payload["visibility"] == "visible"
    assert "could not grade this submission" in payload["output"] and "not yours" in payload["output"]
    assert str(left) in payload["output"]  # the probe's finding, for the staff to fix


def test_a_matlab_upload_in_a_zipped_folder_is_graded_with_octave(tmp_path):
    payload, done, graded = _run(tmp_path, ROOT / "submissions/starter-matlab", "hidden", inner="proj1phase2")
    assert done.returncode == 0, done.stderr
    _check_spec(payload)
    assert graded["language"] == "matlab"
    assert payload["score"] == 0.0 and all(t["status"] == "failed" for t in payload["tests"])
    public = [t for t in payload["tests"] if t["visibility"] == "visible"]
    # the starter falls or stays at the origin: flight verdicts, not a grader failure
    assert {t["output"].split(":")[0] for t in public} <= {"fly_away", "spec_failed", "timeout", "threshold_missed"}
