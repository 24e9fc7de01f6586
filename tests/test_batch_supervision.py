"""The parent of the workers: a hang or a crash in one grading never stalls or fails the others.

These tests supervise small stand-in grading functions (grade_fn) that hang, die or
report their CPU pinning; they test the supervision, not the grading itself (the
grading end to end is in test_batch_grading.py).
"""
from __future__ import annotations

import json
import os
import signal
import time
from pathlib import Path

import pytest

from grader.batch import BatchInputError, grade_many


class _Scenario:
    name, visibility, sha256, points = "helix", "public", "00" * 32, 10.0


def _behave(submission, scenarios, out_dir, *, slot, cpu, audience, allow_weak_isolation):
    """Stand-in worker body: behaviour chosen by the submission's name."""
    name = Path(submission).name
    if name.startswith("hang"):
        time.sleep(600)
    if name.startswith("die"):
        os.kill(os.getpid(), signal.SIGKILL)
    if name.startswith("raise"):
        raise OSError(28, "No space left on device")
    return {"submission": name, "score": 10.0, "max_score": 10.0, "passed": True, "slot": slot, "cpu": cpu,
            "affinity": sorted(os.sched_getaffinity(0)),
            "scenarios": [{"name": "helix", "visibility": "public", "verdict": "ok", "passed": True,
                           "points": 10.0, "max_points": 10.0}]}


def _dirs(tmp_path, names):
    paths = []
    for name in names:
        (tmp_path / "in" / name).mkdir(parents=True)
        paths.append(tmp_path / "in" / name)
    return paths


def test_a_hang_and_a_crash_become_ungradable_and_the_others_finish(tmp_path):
    subs = _dirs(tmp_path, ["ok1", "hang", "die", "ok2", "raise"])
    started = time.monotonic()
    results = grade_many(subs, [_Scenario()], tmp_path / "out", jobs=2, progress=False,
                         wall_budget_s=2.0, grade_fn=_behave)
    elapsed = time.monotonic() - started
    assert elapsed < 15, "the hang stalled the batch"
    assert [r["submission"] for r in results] == ["ok1", "hang", "die", "ok2", "raise"]
    assert results[0]["passed"] and results[3]["passed"]
    assert results[1]["verdict"] == "ungradable" and "wall budget of 2 s" in results[1]["ungradable_reason"]
    assert results[2]["verdict"] == "ungradable" and "signal 9" in results[2]["ungradable_reason"]
    assert results[4]["verdict"] == "ungradable" and results[4]["ungradable_errno"] == 28
    on_disk = json.loads((tmp_path / "out" / "hang" / "results.json").read_text())
    assert on_disk["scenarios"][0]["verdict"] == "ungradable"
    # more than one submission: the class page and the CSV
    assert (tmp_path / "out" / "index.html").exists()
    assert "hang,,10.0,no,,ungradable" in (tmp_path / "out" / "grades.csv").read_text()


def test_each_worker_is_pinned_to_one_cpu_and_has_its_own_slot(tmp_path):
    subs = _dirs(tmp_path, [f"s{i}" for i in range(4)])
    results = grade_many(subs, [_Scenario()], tmp_path / "out", jobs=2, progress=False, grade_fn=_behave)
    usable = sorted(os.sched_getaffinity(0))
    for r in results:
        assert r["affinity"] == [r["cpu"]] and r["cpu"] in usable
        assert r["slot"] in (0, 1)
        assert r["cpu"] == usable[r["slot"] % len(usable)]


def test_a_single_submission_writes_no_class_page(tmp_path):
    subs = _dirs(tmp_path, ["only"])
    grade_many(subs, [_Scenario()], tmp_path / "out", progress=False, grade_fn=_behave)
    assert not (tmp_path / "out" / "index.html").exists()
    assert not (tmp_path / "out" / "grades.csv").exists()


def test_two_submissions_with_one_name_are_refused_before_grading(tmp_path):
    a = _dirs(tmp_path / "a", ["alice"])[0]
    b = _dirs(tmp_path / "b", ["alice"])[0]
    with pytest.raises(BatchInputError, match="same name 'alice'"):
        grade_many([a, b], [_Scenario()], tmp_path / "out", progress=False, grade_fn=_behave)


def test_plain_progress_lines_when_not_a_terminal(tmp_path, capsys):
    subs = _dirs(tmp_path, ["p1", "p2"])
    grade_many(subs, [_Scenario()], tmp_path / "out", jobs=1, grade_fn=_behave)
    err = capsys.readouterr().err.splitlines()
    assert err == ["[1/2] p1: 10/10, all passed", "[2/2] p2: 10/10, all passed"]


def _hang_and_tell(submission, scenarios, out_dir, **kwargs):
    (Path(out_dir) / "worker.pid").write_text(str(os.getpid()))
    time.sleep(600)


def test_a_worker_does_not_outlive_a_parent_killed_with_9(tmp_path):
    import subprocess
    import sys
    sub = _dirs(tmp_path, ["orphan"])[0]
    (tmp_path / "out").mkdir()
    script = ("import sys; sys.path.insert(0, %r); from test_batch_supervision import _hang_and_tell, _Scenario; "
              "from grader.batch import grade_many; from pathlib import Path; "
              "grade_many([Path(%r)], [_Scenario()], Path(%r), progress=False, grade_fn=_hang_and_tell)"
              % (str(Path(__file__).parent), str(sub), str(tmp_path / "out")))
    parent = subprocess.Popen([sys.executable, "-c", script])
    pid_file = tmp_path / "out" / "worker.pid"
    deadline = time.monotonic() + 60
    while not (pid_file.exists() and pid_file.read_text()) and time.monotonic() < deadline:
        time.sleep(0.05)
    worker = int(pid_file.read_text())
    parent.kill()
    parent.wait()
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline:
        try:
            os.kill(worker, 0)
        except ProcessLookupError:
            break
        if Path(f"/proc/{worker}/stat").exists() and Path(f"/proc/{worker}/stat").read_text().split()[2] == "Z":
            break  # a zombie: dead, waiting for init to reap it
        time.sleep(0.05)
    else:
        os.kill(worker, signal.SIGKILL)
        raise AssertionError("the worker outlived its parent")


@pytest.mark.parametrize("threads", ["alone", "beside_another_thread"])
def test_a_stop_that_lands_while_a_worker_is_forked_still_kills_that_worker(tmp_path, monkeypatch, threads):
    """The queue's SIGTERM raises KeyboardInterrupt; landing just after the fork, it must not
    leave that worker grading on, unknown to the cleanup (the exit would then wait for it).
    Beside another thread (the queue's mailer) the kernel gives the signal to that one, whose
    mask is its own, and Python runs the handler in the main thread all the same."""
    import multiprocessing.context as mpc
    import threading
    quit_waiting = threading.Event()
    other = None
    if threads != "alone":
        other = threading.Thread(target=quit_waiting.wait, daemon=True)
        other.start()
    started = []
    real_start = mpc.ForkProcess.start

    def start_then_stopped(self):
        real_start(self)
        started.append(self)
        if other is None:
            os.kill(os.getpid(), signal.SIGTERM)  # the operator's stop, right after the fork
        else:  # the same stop, where the kernel gives it to the thread that does not hold it
            signal.pthread_kill(other.ident, signal.SIGTERM)
            time.sleep(0.05)  # the moment that thread takes to run the signal's C handler

    def stop(signum, frame):
        raise KeyboardInterrupt

    monkeypatch.setattr(mpc.ForkProcess, "start", start_then_stopped)
    previous = signal.signal(signal.SIGTERM, stop)
    try:
        with pytest.raises(KeyboardInterrupt):
            grade_many(_dirs(tmp_path, ["hang"]), [_Scenario()], tmp_path / "out", jobs=1, progress=False,
                       wall_budget_s=600.0, grade_fn=_behave)
        (worker,) = started
        ended_as = worker.exitcode  # as grade_many left it: None if it is still grading
    finally:
        quit_waiting.set()
        signal.signal(signal.SIGTERM, previous)
        for process in started:
            if process.exitcode is None:
                process.kill()
                process.join(timeout=5)
    assert ended_as == -signal.SIGKILL, "the worker forked as the stop came was left running"
    assert signal.SIGTERM not in signal.pthread_sigmask(signal.SIG_BLOCK, []), "the stop stayed blocked"
