"""The queue's SQLite store and lock: transitions, recovery after a kill, corrupt files, two queues."""
from __future__ import annotations

import os
import subprocess
import sys
import time

import pytest

from grader.queue import CorruptDatabase, QueueBusy, QueueDB, scan_inbox
from grader.queue.lock import QueueLock


def test_a_job_is_enqueued_once_per_content_and_scenario_set(tmp_path):
    db = QueueDB(tmp_path / "q.sqlite")
    first = db.enqueue("alice", "a" * 64, "s" * 64)
    assert first is not None
    assert db.enqueue("alice", "a" * 64, "s" * 64) is None
    assert db.enqueue("alice", "b" * 64, "s" * 64) is not None  # changed content: a new job
    assert db.enqueue("alice", "a" * 64, "t" * 64) is not None  # new scenario set: a new job
    assert db.counts()["queued"] == 3
    assert db.conn.execute("PRAGMA journal_mode").fetchone()[0] == "wal"


def test_running_jobs_of_a_dead_queue_are_requeued_then_failed_past_the_bound(tmp_path):
    db = QueueDB(tmp_path / "q.sqlite")
    job = db.enqueue("alice", "a" * 64, "s" * 64)
    for attempt in (1, 2):
        assert db.claim(job) == attempt
        assert db.recover_interrupted(max_attempts=3) == [job]
        assert db.counts()["queued"] == 1
    assert db.claim(job) == 3
    db.recover_interrupted(max_attempts=3)
    row = db.jobs()[0]
    assert row["state"] == "failed" and "stopped 3 times" in row["reason"]


def test_a_result_is_recorded_with_its_state_in_one_step(tmp_path):
    db = QueueDB(tmp_path / "q.sqlite")
    job = db.enqueue("alice", "a" * 64, "s" * 64)
    db.claim(job)
    db.finish(job, "done", {"score": 42.5, "max_score": 50.0, "passed": False}, "jobs/1-1/alice", None)
    db.close()
    row = QueueDB(tmp_path / "q.sqlite", readonly=True).jobs()[0]
    assert (row["state"], row["score"], row["max_score"], row["passed"]) == ("done", 42.5, 50.0, 0)


@pytest.mark.parametrize("content", [b"this is not a database at all, just text" * 50,
                                     b"SQLite format 3\x00" + b"\xff" * 4080])
def test_a_corrupt_database_is_reported_and_left_untouched(tmp_path, content):
    path = tmp_path / "q.sqlite"
    path.write_bytes(content)
    with pytest.raises(CorruptDatabase, match="left untouched"):
        QueueDB(path)
    assert path.read_bytes() == content
    assert not (tmp_path / "q.sqlite-wal").exists()


def test_a_second_queue_on_the_same_database_is_refused_with_the_holders_pid(tmp_path):
    db = tmp_path / "q.sqlite"
    # the holder is another process, as when two queues are started at once
    holder = subprocess.Popen([sys.executable, "-c",
                               "import sys, time; from grader.queue.lock import QueueLock; "
                               f"l = QueueLock({str(db)!r}); print('locked', flush=True); time.sleep(30)"],
                              stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "locked"
        with pytest.raises(QueueBusy, match=f"pid {holder.pid}"):
            QueueLock(db)
    finally:
        holder.kill()
        holder.wait()
    QueueLock(db).release()  # the kernel dropped the dead holder's lock


def test_inbox_waits_for_a_marker_and_for_recent_changes(tmp_path):
    for name in ("done", "copying", "fresh", "partial"):
        (tmp_path / name).mkdir()
    for module in ("controller.py", "circle.py", "diamond.py"):
        (tmp_path / "done" / module).write_text("x = 1\n")
    (tmp_path / "copying" / ".incomplete").write_text("")
    (tmp_path / "partial" / "controller.py").write_text("x = 1\n")
    old = time.time() - 100
    for path in [p for p in tmp_path.rglob("*")] + [tmp_path / n for n in ("done", "copying", "partial")]:
        os.utime(path, (old, old))
    (tmp_path / "fresh" / "controller.py").write_text("x = 1\n")
    found = {c.name: c for c in scan_inbox(tmp_path, settle_s=5)}
    assert found["done"].ready and found["done"].detail is None
    assert not found["copying"].ready and ".incomplete" in found["copying"].detail
    assert not found["fresh"].ready and "waiting" in found["fresh"].detail
    assert found["partial"].ready and "missing circle.py, diamond.py" in found["partial"].detail
