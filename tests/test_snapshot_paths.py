"""Every grading path takes the snapshot first: selftest, run, grade (test_submission_corpus.py),
the queue and Gradescope each meet a hostile directory (the issue's own: a module that is a link
to /dev/zero, a module that is a FIFO) and give it its verdict promptly, with no traceback;
the queue grades exactly what it hashed while the student writes into the inbox.
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = ROOT / "submissions" / "reference"
PROMPT_S = 120  # an invalid submission flies nothing: seconds of Python start-up, never a hang


def _hostile(where: Path, name: str = "mallory") -> Path:
    """The answer key with the issue's two entries: zz.py -> /dev/zero, and pipe.py a FIFO."""
    sub = where / name
    shutil.copytree(REFERENCE, sub, ignore=shutil.ignore_patterns("__pycache__"))
    (sub / "zz.py").symlink_to("/dev/zero")
    os.mkfifo(sub / "pipe.py")
    return sub


def _cli(*argv: str, timeout: float = PROMPT_S) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "grader", *argv], cwd=ROOT, capture_output=True, text=True,
                          timeout=timeout)


def _assert_refused(entry_or_results: dict) -> None:
    reasons = " ".join(entry_or_results.get("reasons") or entry_or_results.get("invalid_reasons") or [])
    assert "'zz.py' is a symbolic link (to '/dev/zero')" in reasons
    assert "'pipe.py' is a named pipe (FIFO)" in reasons


def test_selftest_gives_every_public_scenario_the_verdict_and_writes_the_report(tmp_path):
    done = _cli("selftest", str(_hostile(tmp_path)), "--out", str(tmp_path / "reports"))
    assert done.returncode == 1, done.stdout + done.stderr
    assert "Traceback" not in done.stderr
    assert "the submission was refused before any of it ran:" in done.stdout
    results = json.loads((tmp_path / "reports" / "mallory" / "results.json").read_text())
    public = sorted(p.stem for p in (ROOT / "scenarios" / "public").glob("*.yaml"))
    assert sorted(s["name"] for s in results["scenarios"]) == public
    for entry in results["scenarios"]:
        assert entry["verdict"] == "invalid_submission" and entry["points"] == 0.0
        _assert_refused(entry)
    assert results["score"] == 0.0 and results["max_score"] > 0
    assert (tmp_path / "reports" / "mallory" / "index.html").exists()


def test_run_shows_the_refusal(tmp_path):
    done = _cli("run", str(_hostile(tmp_path)), "--scenario", str(ROOT / "scenarios/public/hover.yaml"),
                "--out", str(tmp_path / "reports"))
    assert done.returncode == 1, done.stdout + done.stderr
    assert "Traceback" not in done.stderr
    assert "verdict   invalid_submission" in done.stdout
    assert "'pipe.py' is a named pipe (FIFO)" in done.stdout


def _gradescope(tmp_path: Path, upload_from: Path) -> tuple[dict, subprocess.CompletedProcess]:
    from grader.gradescope import build_autograder
    root = tmp_path / "autograder"
    with zipfile.ZipFile(build_autograder(tmp_path / "autograder.zip")) as archive:
        archive.extractall(root / "source")
    (root / "submission").mkdir()
    # the student zipped a folder: Gradescope keeps it
    os.rename(upload_from, root / "submission" / "Project1_final")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env.update(AUTOGRADER_ROOT=str(root), AUTOGRADER_PYTHON=sys.executable)
    done = subprocess.run(["bash", str(root / "source" / "run_autograder")], cwd=root, env=env,
                          capture_output=True, text=True, timeout=PROMPT_S)
    return json.loads((root / "results" / "results.json").read_text()), done


def test_gradescope_grades_the_refusal_as_the_students_zero(tmp_path):
    payload, done = _gradescope(tmp_path, _hostile(tmp_path))
    assert done.returncode == 0, done.stderr  # not 3: the grader did its job
    assert "Traceback" not in done.stderr
    assert payload["score"] == 0.0 and payload["tests"]
    assert all(t["status"] == "failed" for t in payload["tests"])
    public = [t for t in payload["tests"] if "hidden" not in t["name"].lower()]
    hidden = [t for t in payload["tests"] if "hidden" in t["name"].lower()]
    assert public and all("invalid_submission" in t["output"] for t in public)
    # a hidden test says only that it failed, even when the refusal is the reason
    assert all("invalid_submission" not in t["output"] for t in hidden)
    assert "The submission was refused before any of it ran:" in payload["output"]
    assert "'zz.py' is a symbolic link (to '/dev/zero')" in payload["output"]
    assert "Project1_final" not in json.dumps(payload)  # the upload's folder names stay out of it


def test_gradescope_notes_what_it_skipped_and_never_follows_a_link_to_find_the_code(tmp_path):
    from grader.gradescope.run import find_submission
    upload = tmp_path / "upload"
    upload.mkdir()
    elsewhere = tmp_path / "elsewhere"
    shutil.copytree(REFERENCE, elsewhere)
    (upload / "a_link").symlink_to(elsewhere)
    assert find_submission(upload) == upload  # the link's controller.py is not the student's folder
    work = tmp_path / "work"
    work.mkdir()
    sub = work / "code"
    shutil.copytree(REFERENCE, sub, ignore=shutil.ignore_patterns("__pycache__"))
    (sub / ".DS_Store").write_bytes(b"\0" * 64)
    payload, done = _gradescope(tmp_path, sub)
    assert done.returncode == 0, done.stderr
    assert "Note: skipped 1 entry that no grading needs" in payload["output"]


# --- the queue ----------------------------------------------------------------------------------
def _hover_dir(tmp_path: Path) -> Path:
    data = yaml.safe_load((ROOT / "scenarios/public/hover.yaml").read_text())
    data["limits"] = {"controller_call_s": 2.0}  # a loaded machine must not turn a slow tick into a verdict
    (tmp_path / "scen").mkdir()
    (tmp_path / "scen" / "hover.yaml").write_text(yaml.safe_dump(data))
    return tmp_path / "scen"


def _settle(path: Path) -> None:
    old = time.time() - 60
    for p in [path, *path.rglob("*")]:
        if not p.is_symlink() and not p.is_fifo():
            os.utime(p, (old, old))
    os.utime(path, (old, old))


def test_the_queue_grades_a_hostile_directory_once_as_a_grade_not_a_retry(tmp_path):
    inbox = tmp_path / "inbox"
    inbox.mkdir()
    _settle(_hostile(inbox))
    done = subprocess.run([sys.executable, "-m", "grader", "queue", "--inbox", str(inbox), "--out",
                           str(tmp_path / "out"), "--scenarios", str(_hover_dir(tmp_path)), "--settle", "0",
                           "--once"], cwd=ROOT, capture_output=True, text=True, timeout=PROMPT_S)
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr and "1 done" in done.stdout
    results = json.loads((tmp_path / "out" / "current" / "mallory" / "results.json").read_text())
    assert results["verdict"] == "invalid_submission"
    _assert_refused(results)


def test_the_queue_grades_what_it_hashed_while_the_student_writes_into_the_inbox(tmp_path, monkeypatch):
    from grader.grade.snapshot import fingerprint_submission
    from grader.queue import Queue, QueueConfig
    from grader.queue import service
    from grader.scenarios import load_scenarios

    inbox = tmp_path / "inbox"
    inbox.mkdir()
    alice = inbox / "alice"
    shutil.copytree(REFERENCE, alice, ignore=shutil.ignore_patterns("__pycache__"))
    _settle(alice)
    passing = fingerprint_submission(alice).sha256
    real_grade_many = service.grade_many
    wrote = []

    def student_writes_during_grading(paths, *args, **kwargs):
        # alice replaces her controller with the starter's (it falls) just as her job is graded
        shutil.copy(ROOT / "submissions" / "starter" / "controller.py", alice / "controller.py")
        wrote.append(fingerprint_submission(alice).sha256)
        return real_grade_many(paths, *args, **kwargs)
    monkeypatch.setattr(service, "grade_many", student_writes_during_grading)
    config = QueueConfig(inbox=inbox, out=tmp_path / "out", db=tmp_path / "out" / "queue.sqlite",
                         scenarios=load_scenarios([_hover_dir(tmp_path)], include_hidden=True), once=True,
                         settle_s=0.0, log=open(os.devnull, "w"))
    queue = Queue(config)
    try:
        assert queue.scan() == 1
        assert queue.drain() == {"done": 1}
        [job] = [dict(j) for j in queue.db.jobs()]
        result = json.loads(job["results_json"])
        assert job["submission_sha256"] == passing == result["submission_sha256"]
        assert result["passed"], "the job grades the content it hashed, not what the student wrote meanwhile"
        assert wrote and wrote[0] != passing
        monkeypatch.setattr(service, "grade_many", real_grade_many)
        _settle(alice)
        assert queue.scan() == 1, "the change is a new attempt"
        assert queue.drain() == {"done": 1}
        second = dict(queue.db.jobs()[-1])
        assert second["submission_sha256"] == wrote[0]
        assert not json.loads(second["results_json"])["passed"]
    finally:
        queue.close()
        config.log.close()
