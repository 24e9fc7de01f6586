"""grader queue end to end: real submissions graded from an inbox, each exactly once.

kill -9 in the middle, restarts, changes, --regrade, grader-side failures with bounded
retries, two queues at once, a half-copied submission, a corrupt database and a full disk.
The scenario is the shipped hover with a generous per-call limit (a loaded machine must
not turn a slow tick into a verdict).
"""
from __future__ import annotations

import json
import os
import shutil
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]


def _scenario(tmp_path: Path, points: float = 10.0) -> Path:
    data = yaml.safe_load((ROOT / "scenarios/public/hover.yaml").read_text())
    data["limits"] = {"controller_call_s": 2.0}
    data["scoring"]["points"] = points
    (tmp_path / "scen").mkdir(exist_ok=True)
    (tmp_path / "scen/hover.yaml").write_text(yaml.safe_dump(data))
    return tmp_path / "scen"


def _submit(inbox: Path, name: str, kind: str) -> Path:
    target = inbox / name
    if target.exists():
        shutil.rmtree(target)
    shutil.copytree(ROOT / "submissions" / kind, target, ignore=shutil.ignore_patterns("__pycache__"))
    old = time.time() - 60  # as if copied a minute ago: settled
    for path in [target, *target.rglob("*")]:
        os.utime(path, (old, old))
    return target


def _queue(tmp_path: Path, *extra: str, env=None, wait=True, settle="0"):
    argv = [sys.executable, "-m", "grader", "queue", "--inbox", str(tmp_path / "inbox"), "--out",
            str(tmp_path / "out"), "--scenarios", str(tmp_path / "scen"), "--settle", settle, *extra]
    if not wait:
        return subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    return subprocess.run(argv, capture_output=True, text=True, timeout=600, env=env)


def _status(tmp_path: Path, *extra: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "grader", "status", "--db", str(tmp_path / "out/queue.sqlite"),
                           *extra], capture_output=True, text=True, timeout=60)


def _jobs(tmp_path: Path) -> list[dict]:
    conn = sqlite3.connect(f"file:{tmp_path / 'out/queue.sqlite'}?mode=ro", uri=True)
    conn.row_factory = sqlite3.Row
    try:
        return [dict(r) for r in conn.execute("SELECT * FROM jobs ORDER BY id")]
    finally:
        conn.close()


def _current(tmp_path: Path, name: str) -> dict:
    return json.loads((tmp_path / "out/current" / name / "results.json").read_text())


@pytest.fixture()
def inbox(tmp_path):
    (tmp_path / "inbox").mkdir()
    _scenario(tmp_path)
    return tmp_path / "inbox"


def test_graded_once_then_again_only_when_the_submission_changes(tmp_path, inbox):
    _submit(inbox, "alice", "reference")
    _submit(inbox, "bob", "starter")
    done = _queue(tmp_path, "--once")
    assert done.returncode == 0, done.stderr
    assert "2 done" in done.stdout
    assert _current(tmp_path, "alice")["passed"] and not _current(tmp_path, "bob")["passed"]
    # one plotting library for every report, found from OUT/jobs/<job>/<name>/ and from
    # OUT/current/<name>/ alike (both "../..")
    from grader.report import SHARED_FILE
    page = (tmp_path / "out/current/alice/index.html").read_text()
    assert f'"src":"../../{SHARED_FILE}"' in page and 'id="plotting-library"' not in page
    assert (tmp_path / "out" / SHARED_FILE).is_file() and (tmp_path / "out/jobs" / SHARED_FILE).is_file()
    again = _queue(tmp_path, "--once")
    assert "nothing new to grade" in again.stdout and len(_jobs(tmp_path)) == 2
    old_bob = (tmp_path / "out/current/bob").resolve()
    _submit(inbox, "bob", "reference")  # bob fixed his controller
    _queue(tmp_path, "--once")
    jobs = _jobs(tmp_path)
    assert [(j["submission"], j["state"], j["passed"]) for j in jobs] == \
        [("alice", "done", 1), ("bob", "done", 0), ("bob", "done", 1)]
    assert _current(tmp_path, "bob")["passed"]
    assert (old_bob / "results.json").exists()  # the earlier result is kept
    status = _status(tmp_path)
    assert status.returncode == 0 and "queued: 0  running: 0  done: 3  failed: 0" in status.stdout
    csv_text = (tmp_path / "out/current/grades.csv").read_text()
    assert "alice,10.0" in csv_text and "bob,10.0" in csv_text


def test_kill_9_in_the_middle_then_restart_grades_everyone_exactly_once(tmp_path, inbox):
    names = [f"s{i}" for i in range(4)]
    for i, name in enumerate(names):
        _submit(inbox, name, "reference" if i % 2 == 0 else "starter")
    queue = _queue(tmp_path, "--once", wait=False)
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline:
        time.sleep(0.2)
        try:
            states = [j["state"] for j in _jobs(tmp_path)]
        except sqlite3.Error:
            continue
        if states.count("done") >= 1 and "running" in states:
            break
    queue.send_signal(signal.SIGKILL)
    queue.wait()
    interrupted = [j for j in _jobs(tmp_path) if j["state"] == "running"]
    assert interrupted, "the kill did not land in the middle of a grading"
    assert "no queue process is running" in _status(tmp_path).stdout
    # what is visible is whole: every current report has both files
    for link in (tmp_path / "out/current").iterdir() if (tmp_path / "out/current").exists() else []:
        if link.is_symlink():
            assert (link / "results.json").exists() and (link / "index.html").exists()
    done = _queue(tmp_path, "--once")
    assert done.returncode == 0, done.stderr
    assert "resuming after an interruption" in done.stderr
    jobs = _jobs(tmp_path)
    assert sorted(j["submission"] for j in jobs) == names  # one job each: nothing lost, nothing twice
    assert all(j["state"] == "done" for j in jobs)
    assert next(j for j in jobs if j["id"] == interrupted[0]["id"])["attempts"] == 2
    for i, name in enumerate(names):
        result = _current(tmp_path, name)
        assert result["passed"] == (i % 2 == 0)
        recorded = json.loads(next(j for j in jobs if j["submission"] == name)["results_json"])
        assert recorded["score"] == result["score"]


def test_regrade_after_a_scenario_change_keeps_the_previous_results(tmp_path, inbox):
    _submit(inbox, "alice", "reference")
    _queue(tmp_path, "--once")
    first = (tmp_path / "out/current/alice").resolve()
    _scenario(tmp_path, points=12.0)
    assert "nothing new to grade" in _queue(tmp_path, "--once").stdout  # no --regrade: left alone
    done = _queue(tmp_path, "--once", "--regrade")
    assert "1 done" in done.stdout, done.stderr
    jobs = _jobs(tmp_path)
    assert [(j["state"], j["max_score"]) for j in jobs] == [("done", 10.0), ("done", 12.0)]
    assert jobs[0]["scenarios_sha256"] != jobs[1]["scenarios_sha256"]
    assert json.loads((first / "results.json").read_text())["max_score"] == 10.0
    assert _current(tmp_path, "alice")["max_score"] == 12.0


def test_a_grader_side_failure_is_retried_a_bounded_number_of_times(tmp_path, inbox):
    _submit(inbox, "alice", "reference")
    # a machine without isolation (the probe finds neither bubblewrap nor Landlock and
    # seccomp): instructor grading refuses to run, the grader's fault
    wrapper = tmp_path / "no_isolation.py"
    wrapper.write_text(
        "import sys\n"
        "import grader.sandbox as sandbox\n"
        "sandbox.probe_isolation = lambda: {'bwrap': False, 'bwrap_error': 'absent', 'landlock_abi': 0,\n"
        "                                   'landlock': False, 'seccomp': False, 'rlimits': True}\n"
        "from grader.cli import main\n"
        "sys.exit(main(sys.argv[1:]))\n")
    argv = [sys.executable, str(wrapper), "queue", "--inbox", str(tmp_path / "inbox"), "--out",
            str(tmp_path / "out"), "--scenarios", str(tmp_path / "scen"), "--settle", "0",
            "--once", "--max-attempts", "2"]
    done = subprocess.run(argv, capture_output=True, text=True, timeout=600, cwd=Path(__file__).parents[1])
    assert done.returncode == 0, done.stderr
    assert "will retry" in done.stderr and "marked failed" in done.stderr
    (job,) = _jobs(tmp_path)
    assert job["state"] == "failed" and job["attempts"] == 2 and "bubblewrap" in job["reason"]
    assert "failed: 1" in _status(tmp_path).stdout


def test_a_student_failure_is_a_grade_not_a_retry(tmp_path, inbox):
    target = _submit(inbox, "mallory", "reference")
    (target / "controller.py").write_text("raise RuntimeError('not today')\n")
    old = time.time() - 60
    os.utime(target / "controller.py", (old, old))
    _queue(tmp_path, "--once")
    (job,) = _jobs(tmp_path)
    assert job["state"] == "done" and job["attempts"] == 1 and job["score"] == 0.0


def test_a_half_copied_submission_waits_until_it_is_whole(tmp_path, inbox):
    target = _submit(inbox, "dave", "reference")
    (target / ".incomplete").write_text("")
    _queue(tmp_path, "--once")
    assert _jobs(tmp_path) == []
    assert "waiting" in _status(tmp_path).stdout and ".incomplete" in _status(tmp_path).stdout
    (target / ".incomplete").unlink()
    (target / "circle.py").write_text((target / "circle.py").read_text())  # just written
    _queue(tmp_path, "--once", settle="30")
    assert _jobs(tmp_path) == []  # still inside the settle window
    old = time.time() - 60
    for path in [target, *target.rglob("*")]:
        os.utime(path, (old, old))
    _queue(tmp_path, "--once", settle="30")
    assert [j["state"] for j in _jobs(tmp_path)] == ["done"]


def test_two_queues_at_once_one_wins_the_other_is_told(tmp_path, inbox):
    first = _queue(tmp_path, "--poll", "0.2", wait=False)
    try:
        deadline = time.monotonic() + 60
        while not (tmp_path / "out/queue.sqlite.lock").exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        time.sleep(1.0)
        second = _queue(tmp_path, "--once")
        assert second.returncode == 2
        assert f"another grader queue (pid {first.pid}) is already working on" in second.stderr
    finally:
        first.send_signal(signal.SIGINT)
        first.wait(timeout=30)


def test_a_corrupt_database_is_reported_and_not_overwritten(tmp_path, inbox):
    _submit(inbox, "alice", "reference")
    (tmp_path / "out").mkdir()
    db = tmp_path / "out/queue.sqlite"
    db.write_bytes(b"\x00garbage, not a database\x00" * 100)
    before = db.read_bytes()
    done = _queue(tmp_path, "--once")
    assert done.returncode == 2 and "not a readable SQLite database" in done.stderr
    assert "Traceback" not in done.stderr
    assert db.read_bytes() == before
    assert not (tmp_path / "out/current").exists()


def test_too_little_free_space_stops_with_a_message_and_keeps_the_job_queued(tmp_path, inbox):
    _submit(inbox, "alice", "reference")
    _queue(tmp_path, "--once")
    _submit(inbox, "bob", "starter")
    done = _queue(tmp_path, "--once", "--min-free-mb", "1e12")
    assert done.returncode == 3 and "MB free" in done.stderr and "stay queued" in done.stderr
    assert [(j["submission"], j["state"], j["attempts"]) for j in _jobs(tmp_path)] == \
        [("alice", "done", 1), ("bob", "queued", 0)]
    assert _current(tmp_path, "alice")["passed"]


def _can_mount_tmpfs(path: Path) -> bool:
    path.mkdir()
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64m", "tmpfs", str(path)], capture_output=True)
    return done.returncode == 0


def test_a_disk_that_fills_up_while_grading_loses_nothing(tmp_path, inbox):
    disk = tmp_path / "disk"
    if os.geteuid() != 0 or not _can_mount_tmpfs(disk):
        pytest.skip("needs root to mount a small tmpfs as the full disk")
    try:
        out = disk / "out"
        argv = lambda *extra: [sys.executable, "-m", "grader", "queue", "--inbox", str(inbox), "--out", str(out),  # noqa: E731
                               "--scenarios", str(tmp_path / "scen"), "--settle", "0", "--min-free-mb", "0", *extra]
        _submit(inbox, "alice", "reference")
        assert subprocess.run(argv("--once"), capture_output=True, timeout=300).returncode == 0
        _submit(inbox, "bob", "starter")
        free = shutil.disk_usage(disk).free
        filler = disk / "filler"
        # leave 100 kB: room for the database's writes (about 70 kB at their peak), too little
        # for bob's report (about 150 kB: its page, results.json and the submission's copy;
        # the shared plotting library was written with alice's)
        with open(filler, "wb") as handle:
            handle.write(b"\0" * max(0, free - 100_000))
        full = subprocess.run(argv("--once"), capture_output=True, text=True, timeout=300)
        assert full.returncode == 3 and "full" in full.stderr, full.stderr
        assert "Traceback" not in full.stderr
        filler.unlink()
        conn = sqlite3.connect(out / "queue.sqlite")
        states = dict(conn.execute("SELECT submission, state FROM jobs"))
        conn.close()
        assert states == {"alice": "done", "bob": "queued"}
        assert json.loads((out / "current/alice/results.json").read_text())["passed"]
        assert subprocess.run(argv("--once"), capture_output=True, timeout=300).returncode == 0
        assert json.loads((out / "current/bob/results.json").read_text())["passed"] is False
    finally:
        subprocess.run(["umount", "-l", str(disk)], capture_output=True)


def test_sigterm_stops_the_queue_and_leaves_the_job_queued_uncounted(tmp_path, inbox):
    _submit(inbox, "alice", "reference")
    queue = _queue(tmp_path, "--poll", "0.2", wait=False)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        time.sleep(0.1)
        try:
            if [j["state"] for j in _jobs(tmp_path)] == ["running"]:
                break
        except sqlite3.Error:
            continue
    queue.send_signal(signal.SIGTERM)
    _, err = queue.communicate(timeout=60)
    assert queue.returncode == 0 and "stay queued" in err
    (job,) = _jobs(tmp_path)
    assert (job["state"], job["attempts"]) == ("queued", 0)


def test_a_matlab_submission_is_graded_and_regraded_when_a_m_file_changes(tmp_path, inbox):
    target = _submit(inbox, "carol", "starter-matlab")
    done = _queue(tmp_path, "--once")
    assert done.returncode == 0 and "1 done" in done.stdout, done.stderr
    first = _current(tmp_path, "carol")
    assert first["language"] == "matlab" and not first["passed"]
    assert "nothing new to grade" in _queue(tmp_path, "--once").stdout
    # she pastes the answer key's controller over hers: only .m files changed
    shutil.copy(ROOT / "submissions/reference-matlab/controller.m", target / "controller.m")
    old = time.time() - 60
    os.utime(target / "controller.m", (old, old))
    _queue(tmp_path, "--once")
    jobs = _jobs(tmp_path)
    assert [(j["submission"], j["state"]) for j in jobs] == [("carol", "done"), ("carol", "done")]
    assert jobs[0]["submission_sha256"] != jobs[1]["submission_sha256"]
    assert _current(tmp_path, "carol")["passed"]
