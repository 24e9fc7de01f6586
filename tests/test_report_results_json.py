"""results.json: atomic, byte-for-byte deterministic, the documented names; the student's redacted view."""
from __future__ import annotations

import copy
import json
import os

import numpy as np
import pytest

from grader.report import redact_for_students, write_results_json
from grader.report import results_json as rj
from grader.report.redact import HIDDEN_KEYS


def sample_results() -> dict:
    public = {
        "name": "helix", "description": "the student's helix", "visibility": "public",
        "scenario_sha256": "1" * 64, "verdict": "threshold_missed", "passed": False,
        "points": 21.5, "max_points": 30.0, "reasons": ["completion time 13.1 s is over the limit of 12 s"],
        "message": "reached the stop and came to rest at t = 13.100 s",
        "checks": [{"name": "radius", "passed": True, "detail": "radius within 0.001 m of 5 m"}],
        "metrics": {"completion_time_s": 13.1, "rms_error_m": 0.1 + 0.2, "max_error_m": 0.08,
                    "path_error_m": 0.02, "final_error_m": 0.004, "peak_tilt_deg": 21.3,
                    "saturation_share": 0.01, "controller_ms_median": 0.05, "controller_ms_max": 0.4},
        "thresholds": {"max_completion_time_s": 12.0, "max_rms_error_m": 0.1},
        "run": {"cpu_s": 0.8, "wall_s": 1.1, "max_rss_mb": 40.2, "exit_code": 0, "signal": None,
                "stopped_by": "finished", "isolation": ["bwrap", "uid_drop", "rlimits"], "calls": 4921,
                "call_ms_median": 0.05, "call_ms_max": 0.4},
    }
    hidden = copy.deepcopy(public)
    hidden.update(name="waypoints", visibility="hidden", description="five waypoints at 1.5 m/s",
                  reasons=["passed waypoint 3 at 0.41 m"], verdict="fly_away", passed=False, points=0.0,
                  max_points=20.0, message="the quadrotor flew away: 5.02 m from its desired position")
    return {
        "schema_version": 1, "grader_version": "0.1.0", "submission": "alice",
        "submission_sha256": "f" * 64, "audience": "instructor",
        "isolation": {"layers": ["bwrap", "uid_drop", "rlimits"], "weakened": False, "warning": None},
        "score": 21.5, "max_score": 50.0, "passed": False, "scenarios": [public, hidden],
    }


def _reversed_order(value):
    """The same data with every dict's insertion order reversed."""
    if isinstance(value, dict):
        return {k: _reversed_order(value[k]) for k in reversed(list(value))}
    if isinstance(value, list):
        return [_reversed_order(v) for v in value]
    return value


def test_written_file_has_the_documented_names(tmp_path):
    path = tmp_path / "out" / "results.json"
    write_results_json(path, sample_results())
    data = json.loads(path.read_text(encoding="utf-8"))
    for key in ("schema_version", "submission", "submission_sha256", "grader_version", "score",
                "max_score", "passed", "scenarios"):
        assert key in data
    assert data["schema_version"] == 1
    for s in data["scenarios"]:
        for key in ("name", "visibility", "scenario_sha256", "verdict", "passed", "points",
                    "max_points", "reasons", "metrics", "run"):
            assert key in s
        assert {"completion_time_s", "rms_error_m", "max_error_m", "path_error_m"} <= set(s["metrics"])
        assert {"cpu_s", "wall_s", "max_rss_mb", "isolation"} <= set(s["run"])
    # floats keep their exact value (shortest round-trip form)
    assert data["scenarios"][0]["metrics"]["rms_error_m"] == 0.1 + 0.2


def test_same_data_gives_the_same_bytes_whatever_the_key_order(tmp_path):
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    write_results_json(a, sample_results())
    write_results_json(b, _reversed_order(sample_results()))
    assert a.read_bytes() == b.read_bytes()
    text = a.read_text(encoding="utf-8")
    assert text.endswith("}\n")

    def check_sorted(pairs):
        keys = [k for k, _ in pairs]
        assert keys == sorted(keys)
        return dict(pairs)
    json.loads(text, object_pairs_hook=check_sorted)


def test_numpy_values_and_non_finite_numbers_are_written_as_plain_json(tmp_path):
    r = sample_results()
    m = r["scenarios"][0]["metrics"]
    m["rms_error_m"] = np.float64(0.25)
    m["max_error_m"] = float("nan")
    r["scenarios"][0]["run"]["calls"] = np.int64(4921)
    r["scenarios"][0]["run"]["isolation"] = ("bwrap", "rlimits")
    m["per_axis_rms_m"] = np.array([0.1, 0.2, 0.3])
    path = tmp_path / "results.json"
    write_results_json(path, r)
    data = json.loads(path.read_text())
    got = data["scenarios"][0]
    assert got["metrics"]["rms_error_m"] == 0.25
    assert got["metrics"]["max_error_m"] is None
    assert got["run"]["calls"] == 4921 and got["run"]["isolation"] == ["bwrap", "rlimits"]
    assert got["metrics"]["per_axis_rms_m"] == [0.1, 0.2, 0.3]
    assert "NaN" not in path.read_text()


def test_write_is_atomic_an_interrupted_write_leaves_the_old_file(tmp_path, monkeypatch):
    path = tmp_path / "results.json"
    path.write_text("previous grading")

    def broken_replace(src, dst):
        raise OSError("disk full")
    monkeypatch.setattr(os, "replace", broken_replace)
    with pytest.raises(OSError, match="disk full"):
        write_results_json(path, sample_results())
    assert path.read_text() == "previous grading"
    assert os.listdir(tmp_path) == ["results.json"]  # the temporary file was removed
    monkeypatch.undo()
    write_results_json(path, sample_results())
    assert json.loads(path.read_text())["submission"] == "alice"


def test_missing_field_is_refused_with_its_name(tmp_path):
    r = sample_results()
    del r["scenarios"][0]["metrics"]["rms_error_m"]
    del r["submission_sha256"]
    with pytest.raises(rj.ResultsError) as err:
        write_results_json(tmp_path / "results.json", r)
    assert "submission_sha256" in str(err.value)
    assert "scenarios[0] ('helix').metrics lacks field 'rms_error_m'" in str(err.value)
    assert not (tmp_path / "results.json").exists()


def test_student_results_that_still_carry_hidden_details_are_refused(tmp_path):
    r = sample_results()
    r["audience"] = "student"
    with pytest.raises(rj.ResultsError, match="redact_for_students"):
        write_results_json(tmp_path / "results.json", r)
    write_results_json(tmp_path / "results.json", redact_for_students(r))


def test_redaction_keeps_only_the_allowed_keys_of_hidden_scenarios():
    r = sample_results()
    before = copy.deepcopy(r)
    red = redact_for_students(r)
    assert r == before  # the input is untouched
    assert (red["audience"], red["hidden_feedback"]) == ("student", "pass_fail")
    public, hidden = red["scenarios"]
    assert public == before["scenarios"][0]
    # pass/fail by default, as the handout promises: not even the verdict word
    assert set(hidden) == set(HIDDEN_KEYS) - {"verdict"}
    assert hidden == {k: before["scenarios"][1][k] for k in HIDDEN_KEYS if k != "verdict"}
    text = json.dumps(red)
    for secret in ("five waypoints", "passed waypoint 3", "flew away", before["scenarios"][1]["verdict"]):
        assert secret not in text
    assert red["score"] == r["score"] and red["submission"] == r["submission"]
    # the verdict word only where the course asks for it
    told = redact_for_students(r, "verdict")
    assert told["hidden_feedback"] == "verdict" and told["scenarios"][1] == {k: before["scenarios"][1][k]
                                                                             for k in HIDDEN_KEYS}
    with pytest.raises(ValueError, match="hidden_feedback"):
        redact_for_students(r, "everything")


def test_a_scenario_without_a_visibility_is_treated_as_hidden():
    r = sample_results()
    del r["scenarios"][1]["visibility"]
    hidden = redact_for_students(r, "verdict")["scenarios"][1]
    assert set(hidden) == set(HIDDEN_KEYS) and hidden["visibility"] == "hidden"
