"""The course's e-mails end to end: grader queue --course against a real SMTP server on loopback.

Receipts and results reach the students on the roster, with hidden scenarios as pass or fail
only; a submission not on the roster is graded and gets no mail; the queue killed between
writing a mail and sending it, and between sending it and recording it, loses nothing and
sends each mail once (the second window: the same message again, same Message-ID and bytes);
a server that answers 4xx, 5xx or is down at first; a missing password variable.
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
from service_scenarios import write_hover_pair
import yaml

from smtp_server import SmtpServer, free_port

# the loopback server takes a password without TLS on purpose (aiosmtpd warns about it)
pytestmark = pytest.mark.filterwarnings("ignore:Requiring AUTH while not requiring TLS")
ROOT = Path(__file__).resolve().parents[1]
SECRET = "SECRET-HIDDEN-DESCRIPTION-7731"


def _scenarios(tmp_path: Path) -> None:
    write_hover_pair(tmp_path, SECRET)


def _course(tmp_path: Path, port: int, **smtp) -> Path:
    course = {
        "name": "MEAM 620 test", "scenarios": ["scen/public", "scen/hidden"], "roster": "roster.csv",
        "timezone": "America/New_York",
        "monitor": {"page": "web/index.html", "url": "http://127.0.0.1/monitor/"},
        "mail": {"from": "MEAM 620 <meam620@example.edu>", "subject_tag": "[MEAM 620]",
                 "smtp": {"host": "127.0.0.1", "port": port, "security": "none", "timeout_s": 5, **smtp},
                 "retry": {"first_s": 0.3, "max_s": 1.0}},
    }
    (tmp_path / "course.yaml").write_text(yaml.safe_dump(course))
    return tmp_path / "course.yaml"


ROSTER = "submission,email,name\nalice,alice@example.edu,Alice Liddell\nbob;bob@example.edu\nbob,bob@example.edu,\n"


def _submit(tmp_path: Path, name: str, kind: str) -> None:
    target = tmp_path / "inbox" / name
    if target.exists():
        shutil.rmtree(target)
    shutil.copytree(ROOT / "submissions" / kind, target, ignore=shutil.ignore_patterns("__pycache__"))
    old = time.time() - 60
    for path in [target, *target.rglob("*")]:
        os.utime(path, (old, old))


@pytest.fixture()
def course(tmp_path):
    _scenarios(tmp_path)
    (tmp_path / "roster.csv").write_text(ROSTER)
    (tmp_path / "inbox").mkdir()
    _submit(tmp_path, "alice", "reference")
    _submit(tmp_path, "bob", "starter")
    _submit(tmp_path, "eve", "reference")  # not on the roster
    return tmp_path


def _queue(tmp_path: Path, *extra, env_extra=None, wait=True):
    env = dict(os.environ)
    env.pop("QUADGRADER_CRASH_AT", None)
    env.update(env_extra or {})
    argv = [sys.executable, "-m", "grader", "queue", "--course", str(tmp_path / "course.yaml"), "--inbox",
            str(tmp_path / "inbox"), "--out", str(tmp_path / "out"), "--settle", "0", *extra]
    if not wait:
        return subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, cwd=ROOT)
    return subprocess.run(argv, capture_output=True, text=True, timeout=600, env=env, cwd=ROOT)


def _status(tmp_path: Path) -> str:
    done = subprocess.run([sys.executable, "-m", "grader", "status", "--db", str(tmp_path / "out/queue.sqlite")],
                          capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    return done.stdout


def _rows(tmp_path: Path, table: str) -> list[dict]:
    conn = sqlite3.connect(f"file:{tmp_path / 'out/queue.sqlite'}?mode=ro", uri=True)
    conn.row_factory = sqlite3.Row
    try:
        return [dict(r) for r in conn.execute(f"SELECT * FROM {table} ORDER BY id")]
    finally:
        conn.close()


def _by_subject(server) -> dict:
    out = {}
    for rcpt, msg, raw in server.messages():
        out.setdefault(str(msg["Subject"]), []).append((rcpt, msg, raw))
    return out


def _text(msg) -> str:
    return msg.get_body(("plain",)).get_content()


def _html(msg) -> str:
    return msg.get_body(("html",)).get_content()


def test_receipts_and_results_reach_the_roster_and_say_nothing_of_hidden_inputs(course):
    with SmtpServer() as server:
        _course(course, server.port)
        done = _queue(course, "--once")
        assert done.returncode == 0, done.stderr
        assert "roster.csv:3: has 1 field(s) but the header names 3" in done.stderr
        assert "queued eve (new, job 3); not on the roster: graded, no e-mail" in done.stderr
    jobs = {j["submission"]: j for j in _rows(course, "jobs")}
    assert {n: (j["state"], j["score"]) for n, j in jobs.items()} == \
        {"alice": ("done", 20.0), "bob": ("done", 0.0), "eve": ("done", 20.0)}
    mails = _by_subject(server)
    assert sorted(mails) == ["[MEAM 620] Received: alice, attempt 1", "[MEAM 620] Received: bob, attempt 1",
                             "[MEAM 620] Results: alice, attempt 1: 20/20 passed",
                             "[MEAM 620] Results: bob, attempt 1: 0/20"]
    assert all(len(copies) == 1 for copies in mails.values())
    (rcpt, receipt, _), = mails["[MEAM 620] Received: alice, attempt 1"]
    assert rcpt == ["alice@example.edu"] and str(receipt["To"]) == "Alice Liddell <alice@example.edu>"
    assert str(receipt["From"]) == "MEAM 620 <meam620@example.edu>"
    assert receipt["Auto-Submitted"] == "auto-generated"
    text = _text(receipt)
    assert f"Content hash (SHA-256): {jobs['alice']['submission_sha256']}" in text
    assert "was received at 20" in text and ("EST" in text or "EDT" in text)
    assert "Monitor page: http://127.0.0.1/monitor/ (your submission appears there as " in text
    assert jobs["alice"]["submission_sha256"] in _html(receipt)
    (_, result, _), = mails["[MEAM 620] Results: alice, attempt 1: 20/20 passed"]
    assert result["In-Reply-To"] == receipt["Message-ID"]
    (_, bob_result, _), = mails["[MEAM 620] Results: bob, attempt 1: 0/20"]
    bob = _text(bob_result)
    assert "Total: 0 of 20 points; not every test passed." in bob
    lines = bob.splitlines()
    public = lines.index(next(line for line in lines if line.startswith("FAIL  hover  0/10 points")))
    assert lines[public + 1].strip().startswith("fly_away:")  # the public scenario's verdict and sentence
    hidden = lines.index("FAIL  hover_hidden (hidden test: pass or fail only)")
    assert not lines[hidden + 1].startswith(" ")  # no detail line follows a hidden scenario
    for _, msg, raw in server.messages():
        for body in (_text(msg), _html(msg), raw.decode(errors="replace")):
            assert SECRET not in body
        hidden_part = _text(msg).split("hover_hidden", 1)[-1].split("\n", 1)[0]
        assert "fly_away" not in hidden_part and "ok" not in hidden_part.replace("pass or fail only", "")
    ids = [str(m["Message-ID"]) for _, m, _ in server.messages()]
    assert len(set(ids)) == 4 and all(i.startswith("<quadgrader.") and i.endswith("@example.edu>") for i in ids)
    status = _status(course)
    assert "mail: sent: 4  not on the roster: 2" in status
    assert "not sent: receipt for eve (attempt 1): eve is not on the roster" in status
    assert "roster: " in status and "roster.csv:3:" in status
    monitor = (course / "web/index.html").read_text()
    assert "(not on the roster)" in monitor and SECRET not in monitor

    # eve is added to the roster (and bob's broken line removed): her mails, kept, now go out
    (course / "roster.csv").write_text(ROSTER.replace("bob;bob@example.edu\n", "") + "eve,eve@example.edu,Eve\n")
    with SmtpServer(port=server.port) as again:
        done = _queue(course, "--once")
        assert done.returncode == 0, done.stderr
    assert sorted(str(m["Subject"]) for _, m, _ in again.messages()) == \
        ["[MEAM 620] Received: eve, attempt 1", "[MEAM 620] Results: eve, attempt 1: 20/20 passed"]
    assert "roster: " not in _status(course)


@pytest.mark.parametrize("point, copies_of_first", [("outbox.written", 1), ("mail.before_send", 1),
                                                     ("mail.after_send", 2)])
def test_killed_around_a_mail_nothing_is_lost_and_each_mail_goes_once(course, point, copies_of_first):
    with SmtpServer() as server:
        _course(course, server.port)
        crashed = _queue(course, "--once", env_extra={"QUADGRADER_CRASH_AT": point})
        assert crashed.returncode == -signal.SIGKILL, crashed.stderr
        outbox = _rows(course, "outbox")
        assert outbox, "the first mail was written before the kill"
        if point == "outbox.written":  # the mailer may have claimed it in the instant before the kill
            assert [r["state"] for r in outbox] in (["pending"], ["sending"]) and server.messages() == []
        if point == "mail.before_send":
            assert outbox[0]["state"] == "sending" and server.messages() == []
        if point == "mail.after_send":
            assert outbox[0]["state"] == "sending" and len(server.messages()) == 1
        done = _queue(course, "--once")
        assert done.returncode == 0, done.stderr
    assert {j["submission"]: j["state"] for j in _rows(course, "jobs")} == \
        {"alice": "done", "bob": "done", "eve": "done"}
    assert [r["state"] for r in _rows(course, "outbox")].count("sent") == 4
    copies: dict = {}
    for _, msg, raw in server.messages():
        copies.setdefault(str(msg["Message-ID"]), []).append(raw)
    assert len(copies) == 4
    first = _rows(course, "outbox")[0]["message_id"]
    assert len(copies[first]) == copies_of_first
    assert all(len(c) == 1 for mid, c in copies.items() if mid != first)
    assert len(set(copies[first])) == 1  # a second copy is the same message, byte for byte


def test_a_4xx_is_tried_again_and_a_5xx_is_refused_for_good_without_touching_a_grade(course):
    with SmtpServer(refuse={"data": ["451 4.3.0 mailbox busy, try later"] * 3}) as server:
        _course(course, server.port)
        assert _queue(course, "--once").returncode == 0
        for _ in range(10):  # what is still waiting goes on a later run, once its wait is over
            if len(server.messages()) == 4:
                break
            time.sleep(1.0)
            assert _queue(course, "--once").returncode == 0
    assert len(server.messages()) == 4
    first = _rows(course, "outbox")[0]
    assert first["state"] == "sent" and first["tries"] >= 2
    assert {j["state"] for j in _rows(course, "jobs")} == {"done"}

    shutil.rmtree(course / "out")
    with SmtpServer(refuse={"rcpt": "550 5.1.1 no such user here"}) as server:
        _course(course, server.port)
        done = _queue(course, "--once")
        assert done.returncode == 0, done.stderr
    assert server.messages() == []
    states = [(r["state"], r["tries"]) for r in _rows(course, "outbox") if r["recipient"]]
    assert states == [("refused", 1)] * 4
    assert {j["state"] for j in _rows(course, "jobs")} == {"done"}
    status = _status(course)
    assert "refused:  receipt for alice (attempt 1) to Alice Liddell <alice@example.edu>: the server refused " \
           "the recipient: 550 5.1.1 no such user here" in status
    # the roster gets bob's right address: his refused mails are sent to it
    (course / "roster.csv").write_text(ROSTER.replace("bob,bob@example.edu,", "bob,robert@example.edu,"))
    with SmtpServer(port=server.port) as fixed:
        assert _queue(course, "--once").returncode == 0
    assert sorted((r[0], str(m["Subject"])) for r, m, _ in fixed.messages()) == \
        [("robert@example.edu", "[MEAM 620] Received: bob, attempt 1"),
         ("robert@example.edu", "[MEAM 620] Results: bob, attempt 1: 0/20")]


def test_a_server_down_at_first_gets_every_mail_once_it_is_up_and_grading_never_waits(course):
    port = free_port()
    _course(course, port)
    queue = _queue(course, "--poll", "0.2", wait=False)
    server = SmtpServer(port=port)
    try:
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline:
            time.sleep(0.3)
            try:
                if [j["state"] for j in _rows(course, "jobs")] == ["done"] * 3:
                    break
            except sqlite3.Error:
                continue
        assert [j["state"] for j in _rows(course, "jobs")] == ["done"] * 3  # graded with no mail server
        assert "cannot reach the server" in _status(course)
        server.start()
        deadline = time.monotonic() + 60
        while len(server.messages()) < 4 and time.monotonic() < deadline:
            time.sleep(0.2)
        assert len(server.messages()) == 4
    finally:
        queue.send_signal(signal.SIGTERM)
        queue.communicate(timeout=60)
        server.stop()
    assert "mail: sent: 4" in _status(course)


def test_a_missing_password_variable_holds_the_mail_and_grades_anyway(course):
    with SmtpServer(password="s3cret-for-tests") as server:
        _course(course, server.port, username="meam620", password_env="QG_TEST_SMTP_PASSWORD")
        done = _queue(course, "--once")
        assert done.returncode == 0, done.stderr
        assert "mail is held: the environment variable QG_TEST_SMTP_PASSWORD" in done.stderr
        assert "course.yaml:" in done.stderr and "is not set" in done.stderr
        assert {j["state"] for j in _rows(course, "jobs")} == {"done"} and server.messages() == []
        assert "mail is held" in _status(course)
        done = _queue(course, "--once", env_extra={"QG_TEST_SMTP_PASSWORD": "s3cret-for-tests"})
        assert done.returncode == 0, done.stderr
    assert len(server.messages()) == 4
    assert "s3cret" not in (course / "course.yaml").read_text()
    assert all("s3cret" not in json.dumps(r) for r in _rows(course, "outbox"))
