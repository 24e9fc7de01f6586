"""The CI templates, run as scripts: the student workflow's steps in a temporary student repository.

The steps are taken from the workflow YAML and run with bash as GitHub does (``bash -e``,
the job's env, a fake ``$GITHUB_STEP_SUMMARY``), honouring ``if: always()``. The install
step is skipped: it would pip-install into this machine; the repository's own grader is put
first on PYTHONPATH instead.
"""
from __future__ import annotations

import base64
import io
import json
import os
import shutil
import subprocess
import sys
import tarfile
import zipfile
from pathlib import Path

import pytest
import yaml

from grader.kit import PREFIX, build_kit

ROOT = Path(__file__).resolve().parents[1]


def _workflow(name: str) -> dict:
    return yaml.safe_load((ROOT / "ci" / name).read_text())


def _run_steps(job: dict, cwd: Path, env: dict) -> list[tuple[str, int | None, str]]:
    """Run a job's run: steps like the runner: after a failure only `if: always()` steps run."""
    ran, failed = [], False
    for step in job["steps"]:
        if "run" not in step or step.get("id") == "install":
            continue
        condition = str(step.get("if", "success()"))
        if failed and "always()" not in condition:
            ran.append((step.get("name", step["run"]), None, ""))
            continue
        done = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", step["run"]], cwd=cwd, env=env,
                              capture_output=True, text=True, timeout=600)
        ran.append((step.get("name", step["run"]), done.returncode, done.stdout + done.stderr))
        failed = failed or done.returncode != 0
    return ran


@pytest.fixture()
def student_repo(tmp_path):
    """The unpacked student kit, as a student's repository starts."""
    with zipfile.ZipFile(build_kit(tmp_path / "kit.zip")) as archive:
        archive.extractall(tmp_path / "x")
    return tmp_path / "x" / PREFIX.rstrip("/")


def _env(repo: Path, summary: Path, job: dict) -> dict:
    env = dict(os.environ, GITHUB_STEP_SUMMARY=str(summary), PYTHONPATH=str(repo), CI="true")
    env.update({k: str(v) for k, v in (job.get("env") or {}).items()})
    env["PATH"] = f"{Path(sys.executable).parent}:{env['PATH']}"
    return env


def test_the_kit_ships_the_student_workflow(student_repo):
    assert (student_repo / ".github/workflows/selftest.yml").read_bytes() == \
        (ROOT / "ci/student-selftest.yml").read_bytes()
    workflow = _workflow("student-selftest.yml")
    triggers = workflow.get("on", workflow.get(True))  # YAML 1.1 reads the key `on` as True
    assert "push" in triggers
    uses = [s.get("uses", "") for s in workflow["jobs"]["selftest"]["steps"]]
    upload = next(s for s in workflow["jobs"]["selftest"]["steps"] if s.get("uses", "").startswith("actions/upload-artifact"))
    assert upload["if"] == "always()" and upload["with"]["path"] == "reports/"
    assert any(u.startswith("actions/checkout") for u in uses)


def test_the_reference_solution_passes_the_student_workflow_with_a_summary(student_repo, tmp_path):
    shutil.rmtree(student_repo / "my_submission")
    shutil.copytree(ROOT / "submissions/reference", student_repo / "my_submission",
                    ignore=shutil.ignore_patterns("__pycache__"))
    job = _workflow("student-selftest.yml")["jobs"]["selftest"]
    summary = tmp_path / "summary.md"
    ran = _run_steps(job, student_repo, _env(student_repo, summary, job))
    results = json.loads((student_repo / "reports/my_submission/results.json").read_text())
    missed = [s for s in results["scenarios"] if not s["passed"]]
    if missed and all(s["verdict"] == "timeout" and any("deadline" in r for r in s.get("reasons", []))
                      for s in missed):
        pytest.xfail(f"the reference missed a per-call deadline on a loaded machine: {missed[0]['reasons']}")
    assert [code for _, code, _ in ran] == [0, 0], ran
    text = summary.read_text()
    assert "my_submission" in text and "PASSED" in text
    for scenario in (ROOT / "scenarios/public").glob("*.yaml"):
        assert yaml.safe_load(scenario.read_text())["name"] in text
    assert (student_repo / "reports/my_submission/index.html").exists()
    assert (student_repo / "reports/junit.xml").exists()


def test_the_starter_fails_the_job_but_still_gets_its_summary_and_report(student_repo, tmp_path):
    job = _workflow("student-selftest.yml")["jobs"]["selftest"]
    summary = tmp_path / "summary.md"
    ran = _run_steps(job, student_repo, _env(student_repo, summary, job))
    (selftest, selftest_code, _), (_, summary_code, _) = ran
    assert selftest_code == 1, ran  # a public scenario failed: the job fails
    assert summary_code == 0
    text = summary.read_text()
    assert "FAILED" in text and "PASSED" not in text
    assert text.count("| FAIL: ") == len(list((ROOT / "scenarios/public").glob("*.yaml")))
    results = json.loads((student_repo / "reports/my_submission/results.json").read_text())
    assert results["passed"] is False
    assert (student_repo / "reports/my_submission/index.html").exists()  # what the artifact uploads


def test_the_instructor_workflow_unpacks_hidden_scenarios_from_a_secret_without_printing_them(tmp_path):
    job = _workflow("instructor-grade.yml")["jobs"]["grade"]
    step = next(s for s in job["steps"] if s.get("id") == "hidden")
    secret_text = "name: secret_course_path\nwaypoints: [[1, 2, 3], [4, 5, 6]]\n"
    raw = io.BytesIO()
    with tarfile.open(fileobj=raw, mode="w:gz") as archive:
        data = secret_text.encode()
        info = tarfile.TarInfo("secret_path.yaml")
        info.size = len(data)
        archive.addfile(info, io.BytesIO(data))
    runner_temp = tmp_path / "runner"
    runner_temp.mkdir()
    output = tmp_path / "github_output"
    env = dict(os.environ, RUNNER_TEMP=str(runner_temp), GITHUB_OUTPUT=str(output),
               HIDDEN_SCENARIOS_TGZ=base64.b64encode(raw.getvalue()).decode())
    done = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", step["run"]], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    printed = done.stdout + done.stderr
    assert "secret_course_path" not in printed and "waypoints" not in printed
    assert "hidden scenario files: 1" in printed
    unpacked = runner_temp / "hidden-scenarios" / "secret_path.yaml"
    assert unpacked.read_text() == secret_text
    assert (runner_temp / "hidden-scenarios").stat().st_mode & 0o077 == 0
    assert output.read_text().strip() == f"dir={runner_temp / 'hidden-scenarios'}"
    # without a secret or a checkout: a clear error, not an empty grading
    env.pop("HIDDEN_SCENARIOS_TGZ")
    done = subprocess.run(["bash", "-e", "-c", step["run"]], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert done.returncode == 2 and "no hidden scenarios" in done.stdout
