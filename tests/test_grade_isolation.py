"""Instructor grading refuses to run without filesystem and network isolation, unless told to;
then every report says so on its first line. Student self-testing falls back with a warning."""
from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

import grader.sandbox as sandbox
from grader.grade.pipeline import Ungradable, grade_submission
from grader.scenarios import load_scenario

ROOT = Path(__file__).resolve().parents[1]
HOVER = ROOT / "scenarios" / "public" / "hover.yaml"
NOTHING = {"bwrap": False, "bwrap_error": "pretending: no user namespaces", "landlock": False,
           "landlock_abi": 0, "seccomp": False, "rlimits": True, "uid_drop": False, "cpu_pin": True}


@pytest.fixture
def no_isolation(monkeypatch):
    monkeypatch.setattr(sandbox, "probe_isolation", lambda: dict(NOTHING))


def test_instructor_grading_refuses_without_isolation(no_isolation, tmp_path):
    with pytest.raises(Ungradable, match="refuses to run.*--allow-weak-isolation"):
        grade_submission(ROOT / "submissions" / "reference", [load_scenario(HOVER)], tmp_path)
    assert not any(tmp_path.iterdir()), "nothing may be written when grading is refused"


@pytest.mark.parametrize("how", ["flag", "student"])
def test_weakened_isolation_is_the_reports_first_line(no_isolation, tmp_path, how):
    kwargs = {"allow_weak_isolation": True} if how == "flag" else {"audience": "student"}
    with pytest.warns(RuntimeWarning, match="WEAK"):  # the console says so too
        results = grade_submission(ROOT / "submissions" / "reference", [load_scenario(HOVER)], tmp_path,
                                   **kwargs)
    assert results["isolation"]["weakened"] is True
    assert "bwrap" not in results["isolation"]["layers"]
    warning = results["isolation"]["warning"]
    assert warning and "weakened isolation" in warning
    written = json.loads((tmp_path / "reference" / "results.json").read_text())
    assert written["isolation"]["warning"] == warning
    page = (tmp_path / "reference" / "index.html").read_text()
    body = re.sub(r"<(script|style|head)\b.*?</\1>", "", page, flags=re.S)
    first_text = re.sub(r"<[^>]+>", " ", body).split()
    assert " ".join(first_text[:4]) == " ".join(warning.split()[:4]), first_text[:12]


def test_with_isolation_there_is_no_warning(tmp_path):
    if not sandbox.strict_possible(sandbox.probe_isolation()):
        pytest.skip("this host has no strict isolation")
    results = grade_submission(ROOT / "submissions" / "reference", [load_scenario(HOVER)], tmp_path)
    assert results["isolation"]["weakened"] is False and results["isolation"]["warning"] is None
    assert {"fs_readonly", "net_none"} <= set(results["isolation"]["layers"]) or \
        {"landlock", "seccomp"} <= set(results["isolation"]["layers"])


def test_a_failure_of_the_grader_itself_is_ungradable_not_a_traceback(monkeypatch, tmp_path):
    from grader.sandbox import remote_pilot

    def broken(self, *args, **kwargs):
        raise BrokenPipeError(32, "Broken pipe")
    monkeypatch.setattr(remote_pilot.RemotePilot, "tick", broken)
    results = grade_submission(ROOT / "submissions" / "reference", [load_scenario(HOVER)], tmp_path)
    [entry] = results["scenarios"]
    assert entry["verdict"] == "ungradable" and entry["points"] is None
    assert "Broken pipe" in " ".join(entry["reasons"])
    assert "not the student's fault" in " ".join(entry["reasons"])


def test_a_full_disk_stops_the_grading_for_the_caller_to_keep_the_job(monkeypatch, tmp_path):
    import errno

    from grader.sandbox import remote_pilot

    def full(self, *args, **kwargs):
        raise OSError(errno.ENOSPC, "No space left on device")
    monkeypatch.setattr(remote_pilot.RemotePilot, "tick", full)
    with pytest.raises(OSError, match="No space left"):
        grade_submission(ROOT / "submissions" / "reference", [load_scenario(HOVER)], tmp_path)
