"""Distributed grading, side by side in one run: a real redis-server and real `grader worker` processes.

1. A class of --count population submissions (submissions/population, copied round the list
   under distinct names) graded through 1 worker and through 2 workers of one CPU each:
   the wall times and their ratio.
2. The broker's cost per job, enqueue to result recorded, against the local pool's, for a
   trivial submission (a controller.py with a syntax error: each scenario ends at import),
   graded one at a time --trivial times each way.
3. The coordinator's own rate: --stub-jobs queued jobs answered at once by a stub Celery
   worker (the same task name, no grading), in jobs per second recorded.

Usage: python bench/bench_distributed.py [--count 40] [--scenarios scenarios/public/hover.yaml]
           [--trivial 10] [--stub-jobs 2000] [--only workers|cost|coordinator]
"""
from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))

from distributed_parts import Redis, Worker, env  # noqa: E402
from grader.scenarios import load_scenarios  # noqa: E402


def population_class(root: Path, count: int) -> list[Path]:
    members = sorted(p for p in (ROOT / "submissions" / "population").iterdir() if p.is_dir())
    out = []
    for i in range(count):
        source = members[i % len(members)]
        target = root / f"{i:03d}_{source.name}"
        shutil.copytree(source, target, ignore=shutil.ignore_patterns("__pycache__", "expect.yaml"))
        out.append(target)
    return out


def grade_class(paths, scenarios, out: Path, broker: str | None) -> float:
    from grader.batch import grade_many
    start = time.monotonic()
    grade_many(paths, scenarios, out, progress=False, broker=broker, jobs=1 if broker is None else None)
    return time.monotonic() - start


def workers(tmp: Path, url: str, n: int, tag: str) -> list[Worker]:
    started = [Worker(tmp / f"{tag}{i}", url) for i in range(n)]
    for w in started:
        w.wait_ready(60)
    return started


def stub_worker_main(url: str) -> None:
    """A Celery worker whose quadgrader.grade answers at once (no grading): the coordinator's rate alone."""
    from grader.distributed.broker import celery_app
    app = celery_app(url)

    @app.task(name="quadgrader.grade")
    def grade(task):
        name = task["submission"]["name"]
        return {"kind": "graded", "job": task["job"], "attempt": task["attempt"], "files": [],
                "results": {"submission": name, "scenarios": [], "score": 0, "max_score": 0, "passed": True},
                "worker": {"host": "stub", "grader_version": task["grader_version"], "layers": []}}

    app.Worker(hostname=f"stub-{os.getpid()}@bench", concurrency=8, pool="threads", loglevel="WARNING",
               queues=["quadgrader"], without_gossip=True, without_mingle=True, without_heartbeat=True,
               quiet=True).start()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=40)
    parser.add_argument("--scenarios", type=Path, nargs="+", default=[ROOT / "scenarios" / "public" / "hover.yaml"])
    parser.add_argument("--trivial", type=int, default=10)
    parser.add_argument("--stub-jobs", type=int, default=2000)
    parser.add_argument("--only", choices=("workers", "cost", "coordinator"), help="run one of the three")
    parser.add_argument("--stub-worker", metavar="URL", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.stub_worker:
        return stub_worker_main(args.stub_worker)
    scenarios = load_scenarios(args.scenarios, include_hidden=True)
    tmp = Path(tempfile.mkdtemp(prefix="bench-distributed-"))
    server = Redis(tmp / "redis", fsync="everysec")  # the production setting (docs/distributed.md)
    url = server.url(0)
    running: list[Worker] = []
    try:
        if args.only in (None, "workers"):
            # 1. one worker against two
            paths = population_class(tmp / "class", args.count)
            running = workers(tmp, url, 1, "one")
            one = grade_class(paths, scenarios, tmp / "out1", url)
            running += workers(tmp, url, 1, "two")
            two = grade_class(paths, scenarios, tmp / "out2", url)
            print(f"class of {len(paths)} on {', '.join(s.name for s in scenarios)}: 1 worker {one:.1f} s, "
                  f"2 workers {two:.1f} s, ratio {one / two:.2f}x")
            for w in running:
                w.stop()
            running = []

        if args.only in (None, "cost"):
            # 2. the broker's cost per job against the local pool's
            trivial = tmp / "trivial"
            trivial.mkdir()
            (trivial / "controller.py").write_text("def controller(state, flat, params)\n    return None\n")
            (trivial / "circle.py").write_text("def circle(t):\n    return None\n")
            (trivial / "diamond.py").write_text("def diamond(t):\n    return None\n")
            running = workers(tmp, url, 1, "cost")
            local_s, remote_s = [], []
            for i in range(args.trivial):
                local_s.append(grade_class([trivial], scenarios, tmp / f"tl{i}", None))
                remote_s.append(grade_class([trivial], scenarios, tmp / f"tr{i}", url))
            lm, rm = statistics.median(local_s), statistics.median(remote_s)
            print(f"trivial submission, one job at a time ({args.trivial} each): local pool {lm * 1000:.0f} ms, "
                  f"broker {rm * 1000:.0f} ms (median, enqueue to recorded): the broker adds {(rm - lm) * 1000:.0f} ms")
            for w in running:
                w.stop()
            running = []

        if args.only in (None, "coordinator"):
            # 3. the coordinator's own rate with a stub worker
            from grader.distributed.coordinator import run_distributed
            many = tmp / "many"
            for i in range(args.stub_jobs):
                (many / f"s{i:05d}").mkdir(parents=True)
                (many / f"s{i:05d}" / "controller.py").write_text(f"# {i}\ndef controller(s, f, p):\n    return {{}}\n")
            stub = subprocess.Popen([sys.executable, __file__, "--stub-worker", url], env=env(),
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
            try:
                time.sleep(3)
                members = sorted(many.iterdir())
                recorded, sent = [], []
                start = time.monotonic()
                run_distributed(members, scenarios, tmp / "stub-out", {"audience": "instructor"}, broker=url,
                                wall_budget_s=60, on_done=recorded.append, on_start=lambda i: sent.append(time.monotonic()))
                wall = time.monotonic() - start
                sending = sent[-1] - start
            finally:
                os.killpg(stub.pid, 9)
                stub.wait()
            print(f"coordinator with a stub worker: {len(recorded)} jobs recorded in {wall:.1f} s, "
                  f"{len(recorded) / wall:.0f} jobs/s (reading, packing and sending all of them: {sending:.1f} s)")
    finally:
        for w in running:
            w.stop()
        server.stop()
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
