"""The grade, selftest and run commands end to end, through the real sandbox."""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = ROOT / "submissions" / "reference"
STARTER = ROOT / "submissions" / "starter"

TIMING_RUN_KEYS = {"cpu_s", "wall_s", "max_rss_mb", "call_ms_median", "call_ms_max"}
TIMING_METRIC_KEYS = {"controller_ms_median", "controller_ms_max"}


def grader(*args, cwd=ROOT, timeout=600):
    return subprocess.run([sys.executable, "-m", "grader", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=timeout)


def without_timing(results: dict) -> dict:
    out = json.loads(json.dumps(results))
    for s in out["scenarios"]:
        for k in TIMING_RUN_KEYS:
            s.get("run", {}).pop(k, None)
        for k in TIMING_METRIC_KEYS:
            (s.get("metrics") or {}).pop(k, None)
    return out


@pytest.fixture(scope="module")
def graded_twice(tmp_path_factory):
    outs = []
    for i in range(2):
        out = tmp_path_factory.mktemp(f"grade{i}")
        proc = grader("grade", REFERENCE, "--out", out, "--jobs", "1")
        assert proc.returncode == 0, proc.stdout + proc.stderr
        outs.append(out)
    return outs


def test_grade_answer_key_passes_every_scenario_and_writes_both_files(graded_twice):
    out = graded_twice[0]
    results = json.loads((out / "reference" / "results.json").read_text())
    assert (out / "reference" / "index.html").stat().st_size > 10_000
    assert results["passed"] is True
    assert results["score"] == results["max_score"] > 0
    names = {s["name"]: s for s in results["scenarios"]}
    assert {"public", "hidden"} == {s["visibility"] for s in names.values()}
    for s in results["scenarios"]:
        assert s["verdict"] == "ok", s


def test_one_submissions_report_is_one_portable_file(graded_twice):
    out = graded_twice[0]
    page = (out / "reference" / "index.html").read_text()
    assert 'id="plotting-library"' in page and "'self'" not in page  # the library inside, nothing to load
    assert not list(out.rglob("*.js"))
    assert (out / "reference" / "index.html").stat().st_size <= 1_500_000


def test_grading_twice_gives_identical_results_but_for_timing(graded_twice):
    a, b = (json.loads((out / "reference" / "results.json").read_text()) for out in graded_twice)
    assert without_timing(a) == without_timing(b)


def test_hidden_scenarios_carry_only_name_verdict_and_points(graded_twice):
    results = json.loads((graded_twice[0] / "reference" / "results.json").read_text())
    hidden = [s for s in results["scenarios"] if s["visibility"] == "hidden"]
    assert len(hidden) >= 3
    for s in hidden:
        assert set(s) <= {"name", "visibility", "verdict", "passed", "points", "max_points"}


def test_starter_fails_every_scenario_because_it_falls(tmp_path):
    proc = grader("grade", STARTER, "--out", tmp_path, "--jobs", "1")
    assert proc.returncode == 1, proc.stdout + proc.stderr
    results = json.loads((tmp_path / "starter" / "results.json").read_text())
    assert results["passed"] is False and results["score"] == 0
    for s in results["scenarios"]:
        assert not s["passed"]
        if s["visibility"] == "public":
            assert any("fell" in r for r in s["reasons"]) or "fell" in s["message"], s
        else:  # the instructor's own reports name a hidden scenario's verdict
            assert s["verdict"] == "fly_away"


def test_grade_for_the_student_tells_a_hidden_scenario_pass_or_fail_only(tmp_path):
    klass = tmp_path / "class"
    for name in ("ann", "ben"):
        shutil.copytree(STARTER, klass / name)
    out = tmp_path / "out"
    proc = grader("grade", klass, "--out", out, "--audience", "student", "--junit", tmp_path / "j.xml")
    assert proc.returncode == 1, proc.stdout + proc.stderr
    for name in ("ann", "ben"):
        results = json.loads((out / name / "results.json").read_text())
        assert (results["audience"], results["hidden_feedback"]) == ("student", "pass_fail")
        hidden = [s for s in results["scenarios"] if s["visibility"] == "hidden"]
        assert hidden and all(set(s) == {"name", "visibility", "passed", "points", "max_points"} for s in hidden)
        page = (out / name / "index.html").read_text()
        assert all(s["name"] in page for s in hidden)
    # the student's view: the terminal and JUnit name no hidden verdict, and no class page is written
    hidden_lines = [line for line in proc.stdout.splitlines() if "(hidden)" in line]
    assert hidden_lines and not any("fly_away" in line for line in hidden_lines)
    assert "fly_away" not in "".join(line for line in (tmp_path / "j.xml").read_text().splitlines()
                                     if "hidden scenario" in line)
    assert not (out / "index.html").exists() and not (out / "grades.csv").exists()
    verdict = grader("grade", klass / "ann", "--out", tmp_path / "v", "--audience", "student",
                     "--hidden-feedback", "verdict", "--scenarios", ROOT / "scenarios" / "hidden" / "payload.yaml")
    told = json.loads((tmp_path / "v" / "ann" / "results.json").read_text())
    assert told["hidden_feedback"] == "verdict" and told["scenarios"][0]["verdict"] == "fly_away", verdict.stderr


AUDIT_WRAPPER = textwrap.dedent("""
    import os, sys
    log = open(sys.argv[1], "w")
    def hook(event, args):
        if event in ("open", "os.listdir", "os.scandir", "os.walk") and args:
            path = args[0]
            if isinstance(path, (str, bytes, os.PathLike)):
                log.write(os.fsdecode(path) + "\\n"); log.flush()
    sys.addaudithook(hook)
    from grader.cli import main
    sys.exit(main(sys.argv[2:]))
""")


def test_selftest_never_opens_the_hidden_scenarios(tmp_path):
    wrapper = tmp_path / "audited.py"
    wrapper.write_text(AUDIT_WRAPPER)
    log = tmp_path / "opened.txt"
    proc = subprocess.run([sys.executable, str(wrapper), str(log), "selftest", str(REFERENCE),
                           "--out", str(tmp_path / "out")], cwd=ROOT, capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    opened = log.read_text().splitlines()
    assert any("scenarios/public" in p for p in opened), "the audit hook saw nothing: the test is blind"
    assert not [p for p in opened if "hidden" in p]
    results = json.loads((tmp_path / "out" / "reference" / "results.json").read_text())
    assert {s["visibility"] for s in results["scenarios"]} == {"public"}


def test_selftest_refuses_a_hidden_scenario_given_by_path(tmp_path):
    hidden = sorted((ROOT / "scenarios" / "hidden").glob("*.yaml"))[0]
    proc = grader("selftest", REFERENCE, "--scenarios", hidden, "--out", tmp_path)
    assert proc.returncode == 2
    assert "hidden" in proc.stderr


def test_grade_rejects_a_directory_that_is_not_a_submission(tmp_path):
    proc = grader("grade", tmp_path / "nope", "--out", tmp_path)
    assert proc.returncode == 2
    assert "not a directory" in proc.stderr


def test_grade_budget_spends_cpu_time_in_order_and_exhausts_what_is_left(tmp_path):
    # far below one flight's CPU time: the first scenario runs out, and every one after it
    proc = grader("grade", REFERENCE, "--scenarios", ROOT / "scenarios/public", "--out", tmp_path,
                  "--budget", "0.05")
    assert proc.returncode == 1, proc.stdout + proc.stderr
    results = json.loads((tmp_path / "reference/results.json").read_text())
    names = [s["name"] for s in results["scenarios"]]
    assert results["budget"]["limit_s"] == 0.05 and results["budget"]["exhausted"] == names
    assert {s["verdict"] for s in results["scenarios"]} == {"budget_exhausted"}
    assert results["score"] == 0.0
    assert results["scenarios"][0]["reasons"][0].startswith(
        "the submission's budget of 0.05 s of CPU time for all its scenarios ran out during this scenario")
    assert "budget_exhausted" in proc.stdout


@pytest.mark.parametrize("given, says", [("0", "a budget is a positive number of seconds"),
                                         ("-5", "a budget is a positive number of seconds"),
                                         ("inf", "a budget is a positive number of seconds"),
                                         ("ten", "'ten' is not a number of seconds")])
def test_grade_budget_that_is_not_a_positive_time_is_a_usage_error(tmp_path, given, says):
    proc = grader("grade", REFERENCE, "--out", tmp_path, f"--budget={given}")
    assert proc.returncode == 2 and says in proc.stderr and "--budget" in proc.stderr, proc.stderr
    assert "Traceback" not in proc.stderr and not (tmp_path / "reference").exists()


def test_grade_reports_a_broken_scenario_file_with_exit_2(tmp_path):
    bad = tmp_path / "broken.yaml"
    bad.write_text("name: broken\nvisibility: public\ntrajectory: [\n")
    proc = grader("grade", REFERENCE, "--scenarios", bad, "--out", tmp_path)
    assert proc.returncode == 2
    assert "broken.yaml" in proc.stderr
    assert "Traceback" not in proc.stderr


def test_run_command_prints_the_flight(tmp_path):
    scenario = ROOT / "scenarios" / "public" / "hover.yaml"
    proc = grader("run", REFERENCE, "--scenario", scenario, "--out", tmp_path)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "verdict   ok" in proc.stdout
    assert "came to rest" in proc.stdout


def test_two_submissions_with_one_name_are_a_usage_error(tmp_path):
    for parent in ("a", "b"):
        shutil.copytree(STARTER, tmp_path / parent / "alice")
    proc = grader("grade", tmp_path / "a" / "alice", tmp_path / "b" / "alice", "--out", tmp_path / "out")
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert "same name" in proc.stderr and "Traceback" not in proc.stderr


def test_run_command_shows_the_students_output(tmp_path):
    chatty = tmp_path / "chatty"
    shutil.copytree(REFERENCE, chatty)
    code = (chatty / "controller.py").read_text()
    (chatty / "controller.py").write_text("print('hello from the student at import')\n" + code)
    proc = grader("run", chatty, "--scenario", ROOT / "scenarios" / "public" / "hover.yaml", "--out", tmp_path)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "stdout of the student's code:" in proc.stdout
    assert "  | hello from the student at import" in proc.stdout
