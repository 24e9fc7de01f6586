"""Grading through a real broker: a redis-server on loopback and real `grader worker` processes.

What must hold (docs/distributed.md): the same results.json from two workers as from the
local pool (apart from timing and the worker record); a worker killed with -9 mid-grading
loses nothing, and its job is recorded once; a duplicate delivery is recorded once; a task
whose hashes fail is refused, never graded; a wrong password, an unreachable broker and
another grader version end in a sentence and exit 2, never a traceback.
"""
from __future__ import annotations

import json
import shutil
import time
from pathlib import Path

import pytest

from distributed_parts import PASSWORD, ROOT, SCENARIOS, Redis, Worker, env, free_port, grade, without_timing

pytest.importorskip("celery")
pytestmark = pytest.mark.skipif(shutil.which("redis-server") is None, reason="redis-server is not installed")

# the answer key, a student whose every flight ends in a crash of their own code, and one that tilts hard
CLASS = {"reference": ROOT / "submissions" / "reference",
         "kill_self": ROOT / "submissions" / "hostile" / "kill_self_sigkill_runtime_error",
         "pd_aggressive": ROOT / "submissions" / "population" / "pd_aggressive"}
SCENARIO_ARGS = ["--scenarios", str(SCENARIOS / "public"), str(SCENARIOS / "hidden")]


@pytest.fixture(scope="module")
def class_dir(tmp_path_factory):
    root = tmp_path_factory.mktemp("class")
    for name, source in CLASS.items():
        shutil.copytree(source, root / name, ignore=shutil.ignore_patterns("__pycache__", "expect.yaml"))
    # a hurried student's submission with a link to their own notes outside it: refused, none of it runs
    shutil.copytree(CLASS["reference"], root / "linked_notes", ignore=shutil.ignore_patterns("__pycache__"))
    (root / "linked_notes" / "notes.txt").symlink_to("/etc/hostname")
    return root


@pytest.fixture(scope="module")
def broker(tmp_path_factory):
    server = Redis(tmp_path_factory.mktemp("redis"))
    yield server
    server.stop()


@pytest.fixture(scope="module")
def fleet(broker, tmp_path_factory):
    """Every worker the tests use, started at once (each takes a second or two to start): on db 0
    two shared ones; each test that kills or restarts something has its own, on its own db."""
    root = tmp_path_factory.mktemp("workers")
    other = root / "other-version"  # this grader, installed at another version
    for package in ("grader", "reference"):
        shutil.copytree(ROOT / package, other / package, ignore=shutil.ignore_patterns("__pycache__"))
    init = other / "grader" / "__init__.py"
    init.write_text(init.read_text().replace('__version__ = "', '__version__ = "9.9.9-'))
    restarting = Redis(root / "restarting")  # its own server: the Redis restart test stops it
    started = {
        "shared": [Worker(root / f"w{i}", broker.url(0)) for i in (1, 2)],
        # db 2: workers that give a vanished worker's task back after 5 s
        "kill": [Worker(root / f"k{i}", broker.url(2), "--visibility-timeout", "5") for i in (1, 2)],
        "other_version": [Worker(root / "v", broker.url(1), pythonpath=other)],
        "bounded": [Worker(root / "b", broker.url(3))],
        "restart": [Worker(root / "r", restarting.url(0))],
    }
    started["restarting_server"] = restarting
    yield started
    for name, workers in started.items():
        for w in workers if isinstance(workers, list) else []:
            w.stop()
    restarting.stop()


@pytest.fixture(scope="module")
def two_workers(fleet):
    return fleet["shared"]


def _results(out: Path) -> dict:
    return {d.name: json.loads((d / "results.json").read_text()) for d in sorted(out.iterdir())
            if (d / "results.json").is_file()}


def test_two_workers_grade_as_the_local_pool_does(class_dir, broker, two_workers, tmp_path):
    local = grade([str(class_dir), *SCENARIO_ARGS, "--out", str(tmp_path / "local")], tmp_path)
    # the password from the environment, not from the URL
    remote = grade([str(class_dir), *SCENARIO_ARGS, "--out", str(tmp_path / "remote"),
                    "--broker", broker.url(0, password=None)], tmp_path, QUADGRADER_BROKER_PASSWORD=PASSWORD)
    assert remote.returncode == local.returncode, remote.stderr
    mine, theirs = _results(tmp_path / "local"), _results(tmp_path / "remote")
    assert sorted(mine) == sorted([*CLASS, "linked_notes"])
    assert mine["linked_notes"]["verdict"] == "invalid_submission"  # expected: refused for its link
    assert {n: without_timing(r) for n, r in theirs.items()} == {n: without_timing(r) for n, r in mine.items()}
    assert mine["reference"]["passed"] and not mine["kill_self"]["passed"]  # the class is not all alike
    for r in theirs.values():
        assert r["worker"]["grader_version"] == r["grader_version"]
        assert r["worker"]["host"] and r["worker"]["layers"] == r["isolation"]["layers"]
        assert "worker" not in mine[r["submission"]]
    # the hidden scenario travelled and is redacted in the files as locally; the class outputs are the coordinator's
    for name in mine:
        assert (tmp_path / "remote" / name / "index.html").is_file()
    assert (tmp_path / "remote" / "grades.csv").read_text() == (tmp_path / "local" / "grades.csv").read_text()


def test_a_worker_killed_mid_grading_loses_nothing_and_its_job_is_recorded_once(class_dir, broker, fleet, tmp_path):
    db = 2  # a queue of its own, with workers that give a vanished worker's task back after 5 s
    workers = fleet["kill"]
    for w in workers:
        w.wait_ready()
    import subprocess
    import sys
    coordinator = subprocess.Popen(
        [sys.executable, "-m", "grader", "grade", str(class_dir / "reference"), "--scenarios",
         str(SCENARIOS / "public"), "--out", str(tmp_path / "out"), "--broker", broker.url(db),
         "--wall-budget", "4.5"],
        cwd=tmp_path, env=env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 30
        victim = None
        while victim is None and time.monotonic() < deadline:
            taken = broker.client(db).keys("quadgrader-tries-*")  # a worker took the task
            victim = next((w for w in workers if w.grading()), None) if taken else None
            time.sleep(0.02)
        assert victim is not None, "no worker started grading"
        victim.kill()
        out, err = coordinator.communicate(timeout=60)
        assert coordinator.returncode == 0, err
        results = _results(tmp_path / "out")
        assert list(results) == ["reference"] and results["reference"]["passed"]
        assert out.count("reference: 10 / 10 points") == 1
        tries = [int(broker.client(db).get(k)) for k in broker.client(db).keys("quadgrader-tries-*")]
        assert tries == [2]  # delivered to the killed worker, then to the other one
    finally:
        if coordinator.poll() is None:  # a failed assertion above: leave no coordinator behind
            coordinator.kill()


def test_a_duplicate_delivery_is_recorded_once(class_dir, broker, two_workers, tmp_path, monkeypatch):
    from celery import Celery  # noqa: F401 - the coordinator's own app sends; this only checks it is there
    from grader.batch import grade_many
    from grader.distributed import coordinator
    from grader.scenarios import load_scenarios
    sent = []
    real = coordinator.run_distributed

    def twice(*args, **kwargs):
        def send_twice(task, task_id):
            from grader.distributed.broker import TASK_NAME, broker_url, celery_app
            app = celery_app(broker_url(broker.url(0)))
            for _ in range(2):  # the same message twice, as a broker restoring it too early delivers it
                app.send_task(TASK_NAME, args=[task], task_id=task_id)
                sent.append(task_id)
            app.close()
        return real(*args, send=send_twice, **kwargs)

    monkeypatch.setattr(coordinator, "run_distributed", twice)
    scenarios = load_scenarios([SCENARIOS / "public"], include_hidden=True)
    done = []
    results = grade_many([class_dir / "reference", class_dir / "kill_self"], scenarios, tmp_path / "out",
                         progress=False, broker=broker.url(0))
    assert [r["submission"] for r in results] == ["reference", "kill_self"]
    assert len(sent) == 4
    # both copies were taken and graded; the coordinator recorded each job once
    client = broker.client(0)
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and sorted(int(client.get(f"quadgrader-tries-{t}") or 0) for t in set(sent)) != [2, 2]:
        time.sleep(0.1)
    assert sorted(int(client.get(f"quadgrader-tries-{t}") or 0) for t in set(sent)) == [2, 2]
    assert sorted(p.name for p in (tmp_path / "out").iterdir() if p.is_dir()) == ["kill_self", "reference"]
    del done


def test_the_collector_keeps_the_first_answer_of_a_job_and_drops_the_next(tmp_path):
    from grader.distributed.coordinator import Collector
    from grader.distributed.payload import encode_file
    seen = []
    collector = Collector(["alice"], 1, tmp_path, seen.append)
    first = {"kind": "graded", "job": "alice", "attempt": 1, "results": {"submission": "alice", "score": 1},
             "files": [encode_file(b"results.json", b'{"score": 1}')]}
    second = dict(first, results={"submission": "alice", "score": 2},
                  files=[encode_file(b"results.json", b'{"score": 2}')])
    assert collector.record(first) is True
    assert collector.record(second) is False
    assert collector.record(dict(first, attempt=2)) is False  # no such (job, attempt) in this batch
    assert [o.result["score"] for o in seen] == [1]
    assert json.loads((tmp_path / "alice" / "results.json").read_text()) == {"score": 1}


def test_a_task_whose_hashes_fail_is_refused_never_graded(class_dir, broker, two_workers):
    from grader.distributed.broker import TASK_NAME, broker_url, celery_app
    from grader.distributed.payload import pack_task
    from grader.grade.snapshot import snapshot_submission
    from grader.scenarios import load_scenarios
    scenarios = load_scenarios([SCENARIOS / "public"], include_hidden=True)
    with snapshot_submission(class_dir / "reference") as snap:
        task = pack_task(snap, scenarios, job="reference", attempt=1, options={"audience": "instructor"},
                         wall_budget_s=60)
    bad_file = json.loads(json.dumps(task))
    entry = next(e for e in bad_file["submission"]["files"] if e["path"] == "controller.py")
    entry["text"] += "\n# changed on the way\n"  # the file's sha256 no longer matches
    bad_whole = json.loads(json.dumps(task))
    bad_whole["submission"]["sha256"] = "0" * 64  # each file fine, the snapshot's hash not
    bad_scenario = json.loads(json.dumps(task))
    bad_scenario["scenarios"][0]["sha256"] = "f" * 64
    app = celery_app(broker_url(broker.url(0)))
    try:
        answers = [app.send_task(TASK_NAME, args=[t]).get(timeout=30)
                   for t in (bad_file, bad_whole, bad_scenario)]
    finally:
        app.close()
    for answer in answers:
        assert answer["kind"] == "refused" and "results" not in answer
        assert "fails its hash check" in answer["reason"] and "not graded" in answer["reason"]
    assert "controller.py" in answers[0]["reason"]
    assert "hover_short.yaml" in answers[2]["reason"]


def test_a_wrong_password_is_a_sentence_and_exit_2(class_dir, broker, tmp_path, capsys, monkeypatch):
    from grader.cli import main
    monkeypatch.delenv("QUADGRADER_BROKER_PASSWORD", raising=False)
    code = main(["grade", str(class_dir / "reference"), *SCENARIO_ARGS, "--out", str(tmp_path / "o"),
                 "--broker", broker.url(0, password="not-it")])
    err = capsys.readouterr().err
    assert code == 2
    assert "QUADGRADER_BROKER_PASSWORD" in err and "refused" in err
    assert "Traceback" not in err and "not-it" not in err
    assert not (tmp_path / "o").exists()  # nothing written before the broker is known to work
    assert main(["worker", "--broker", broker.url(0, password=None)]) == 2
    err = capsys.readouterr().err
    assert "requires a password" in err and "QUADGRADER_BROKER_PASSWORD" in err and "Traceback" not in err


def test_an_unreachable_broker_is_a_sentence_and_exit_2(class_dir, tmp_path, capsys):
    from grader.cli import main
    port = free_port()  # nothing listens there
    for argv in (["grade", str(class_dir / "reference"), *SCENARIO_ARGS, "--out", str(tmp_path / "o")],
                 ["calibrate", str(class_dir), *SCENARIO_ARGS, "--out", str(tmp_path / "c")], ["worker"]):
        assert main([*argv, "--broker", f"redis://127.0.0.1:{port}/0"]) == 2
        err = capsys.readouterr().err
        assert f"no broker answers at 127.0.0.1:{port}" in err and "--broker" in err
        assert "Traceback" not in err


def test_a_worker_of_another_version_refuses_with_a_sentence_and_the_coordinator_exits_2(
        class_dir, broker, fleet, tmp_path, capsys):
    from grader.cli import main
    db = 1  # its own queue, served by this grader installed at another version (fleet): no other takes it
    fleet["other_version"][0].wait_ready()
    (tmp_path / "inbox").mkdir()
    shutil.copytree(class_dir / "reference", tmp_path / "inbox" / "reference")
    graded = main(["grade", str(class_dir / "reference"), *SCENARIO_ARGS, "--out", str(tmp_path / "o"),
                   "--broker", broker.url(db)])
    grade_err = capsys.readouterr().err
    # the course service: it stops, the job stays queued, and `grader status` shows the sentence
    queued = main(["queue", "--inbox", str(tmp_path / "inbox"), "--out", str(tmp_path / "q"), "--scenarios",
                   str(SCENARIOS / "public"), "--once", "--settle", "0", "--broker", broker.url(db)])
    queue_err = capsys.readouterr().err
    assert graded == 2, grade_err
    assert "this worker runs quadgrader 9.9.9-" in grade_err and "the task was refused" in grade_err
    assert "Traceback" not in grade_err
    assert not (tmp_path / "o" / "reference" / "results.json").exists()
    assert queued == 2, queue_err
    assert "this worker runs quadgrader 9.9.9-" in queue_err and "stays queued" in queue_err
    assert main(["status", "--db", str(tmp_path / "q" / "queue.sqlite")]) == 0
    status = capsys.readouterr().out
    assert "queued" in status and "this worker runs quadgrader 9.9.9-" in status


def test_a_job_that_kills_its_worker_every_time_ends_ungradable_after_a_bounded_number_of_tries(
        class_dir, broker, fleet, tmp_path):
    from grader.distributed.worker import MAX_TRIES
    db = 3
    worker = fleet["bounded"][0].wait_ready()
    import os
    import signal
    import subprocess
    import sys
    try:
        coordinator = subprocess.Popen(
            [sys.executable, "-m", "grader", "grade", str(class_dir / "reference"), "--scenarios",
             str(SCENARIOS / "public"), "--out", str(tmp_path / "out"), "--broker", broker.url(db)],
            cwd=tmp_path, env=env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        kills, deadline = 0, time.monotonic() + 60
        client = broker.client(db)
        while coordinator.poll() is None and time.monotonic() < deadline:
            keys = client.keys("quadgrader-tries-*")
            tries = int(client.get(keys[0])) if keys else 0
            if tries > kills and worker.grading():
                pool = worker.children()[0]
                os.kill(pool, signal.SIGKILL)  # as the kernel's out-of-memory killer would, on every try
                kills += 1
            time.sleep(0.02)
        out, err = coordinator.communicate(timeout=30)
    finally:
        if coordinator.poll() is None:
            coordinator.kill()
    assert kills == MAX_TRIES
    assert coordinator.returncode == 3, err  # ungradable, and the batch ended
    results = json.loads((tmp_path / "out" / "reference" / "results.json").read_text())
    assert results["verdict"] == "ungradable"
    assert f"lost on each of {MAX_TRIES} tries" in results["ungradable_reason"]


def test_redis_restarted_mid_batch_loses_nothing(class_dir, fleet, tmp_path):
    import subprocess
    import sys
    server = fleet["restarting_server"]  # its own server: the others' tests keep theirs
    worker = fleet["restart"][0].wait_ready()
    try:
        coordinator = subprocess.Popen(
            [sys.executable, "-m", "grader", "grade", str(class_dir / "reference"), str(class_dir / "pd_aggressive"),
             "--scenarios", str(SCENARIOS / "public"), "--out", str(tmp_path / "out"), "--broker", server.url(0)],
            cwd=tmp_path, env=env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.monotonic() + 30
        while not worker.grading() and time.monotonic() < deadline:
            time.sleep(0.02)
        assert worker.grading()
        server.stop()   # queued tasks are in its append-only file
        time.sleep(1.0)
        server.start()
        out, err = coordinator.communicate(timeout=90)
    finally:
        if server.process.poll() is not None:
            server.start()  # whatever happened above, the fleet's teardown finds it running
    assert coordinator.returncode in (0, 1), err
    assert sorted(_results(tmp_path / "out")) == ["pd_aggressive", "reference"]
    assert all(out.count(f"{name}: ") == 1 for name in ("pd_aggressive", "reference")), out


def test_the_course_service_sends_its_jobs_side_by_side_and_a_coordinator_killed_and_restarted_records_each_once(
        broker, two_workers, tmp_path):
    import sqlite3
    import subprocess
    import sys
    db = 0
    (tmp_path / "inbox").mkdir()
    for name in ("reference", "pd_aggressive"):
        shutil.copytree(CLASS[name], tmp_path / "inbox" / name, ignore=shutil.ignore_patterns("__pycache__", "expect.yaml"))
    (tmp_path / "course.yaml").write_text(
        f"name: T\nscenarios: {SCENARIOS / 'public'}\ninbox: inbox\nout: out\n"
        f"broker: redis://127.0.0.1:{broker.port}/{db}\n")
    queue = [sys.executable, "-m", "grader", "queue", "--course", str(tmp_path / "course.yaml"), "--settle", "0"]
    first = subprocess.Popen(queue + ["--once"], cwd=tmp_path, env=env(QUADGRADER_BROKER_PASSWORD=PASSWORD),
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    try:
        # both jobs out at once, one on each worker: the service does not wait for one answer
        # before it sends the next job
        deadline = time.monotonic() + 30
        while not all(w.grading() for w in two_workers) and time.monotonic() < deadline:
            time.sleep(0.02)
        assert all(w.grading() for w in two_workers)
        import os
        import signal
        os.killpg(first.pid, signal.SIGKILL)  # the coordinator dies with a job dispatched
        first.wait()
        again = subprocess.run(queue + ["--once"], cwd=tmp_path, env=env(QUADGRADER_BROKER_PASSWORD=PASSWORD),
                               capture_output=True, text=True, timeout=90)
    finally:
        if first.poll() is None:  # a failed assertion above: leave no queue behind
            first.kill()
    assert again.returncode == 0, again.stderr
    assert "resuming after an interruption" in again.stderr
    rows = sqlite3.connect(tmp_path / "out" / "queue.sqlite").execute(
        "SELECT submission, state, results_json FROM jobs").fetchall()
    assert sorted((s, state) for s, state, _ in rows) == [("pd_aggressive", "done"), ("reference", "done")]
    for _, _, text in rows:
        assert json.loads(text)["worker"]["grader_version"]
    status = subprocess.run([sys.executable, "-m", "grader", "status", "--db", str(tmp_path / "out" / "queue.sqlite")],
                            cwd=tmp_path, env=env(), capture_output=True, text=True, timeout=60)
    assert status.returncode == 0 and "done" in status.stdout


def test_a_worker_refuses_to_serve_where_no_strict_layer_set_holds(broker, monkeypatch, capsys):
    from grader import sandbox
    from grader.cli import main
    nothing = {"rlimits": True, "landlock": False, "seccomp": False, "landlock_abi": 0, "bwrap": False,
               "bwrap_error": "no user namespaces", "container": False, "container_error": "not in a container"}
    monkeypatch.setattr(sandbox, "probe_isolation", lambda: dict(nothing))
    assert main(["worker", "--broker", broker.url(0)]) == 2
    err = capsys.readouterr().err
    assert "refusing to serve" in err and "--allow-weak-isolation" in err and "bubblewrap" in err


def test_the_broker_url_takes_its_password_from_the_environment_and_never_shows_it():
    from grader.distributed.broker import BrokerError, broker_url, celery_app, redacted
    url = broker_url("redis://grading-broker:6379/0", {"QUADGRADER_BROKER_PASSWORD": "p@ss:w/rd"})
    import redis
    assert redis.Redis.from_url(url).connection_pool.connection_kwargs["password"] == "p@ss:w/rd"
    assert broker_url("redis://:inurl@h:6379/0", {"QUADGRADER_BROKER_PASSWORD": "env"}) == "redis://:inurl@h:6379/0"
    assert "p@ss" not in redacted(url) and "***" in redacted(url)
    with pytest.raises(BrokerError, match="is not a Redis URL"):
        broker_url("amqp://h/", {})
    app = celery_app(broker_url("rediss://h:6380/0", {}))
    import ssl
    assert app.conf.broker_use_ssl == {"ssl_cert_reqs": ssl.CERT_REQUIRED}  # TLS checks the server by default
    assert app.conf.accept_content == ["json"] and app.conf.task_acks_late and app.conf.task_reject_on_worker_lost


def test_tls_checks_the_broker_s_certificate_and_carries_tasks_and_answers(tmp_path):
    from grader.distributed.broker import BrokerError, broker_url, celery_app, check_reachable
    server = Redis(tmp_path / "tls", tls=True)
    try:
        url = server.url(0)  # rediss:// naming the certificate authority made for the test
        check_reachable(broker_url(url))
        app = celery_app(broker_url(url))
        try:
            sent = app.send_task("quadgrader.grade", args=[{"job": "over tls"}])
            assert app.backend.client.ping()
            queued = app.backend.client.lrange("quadgrader", 0, -1)  # the task, as Redis holds it
            assert len(queued) == 1 and sent.id.encode() in queued[0]
        finally:
            app.close()
        without_ca = url.split("?")[0]  # the system's authorities do not know the test's
        with pytest.raises(BrokerError, match="TLS certificate that cannot be verified.*ssl_ca_certs"):
            check_reachable(broker_url(without_ca))
    finally:
        server.stop()
