"""``grader worker``: grade the tasks of a broker on this machine, one submission per CPU.

    grader worker --broker redis://HOST:6379/0 [--concurrency N] [--allow-weak-isolation]

At start it connects to the broker (a wrong password or no answer is a sentence and exit 2)
and runs the isolation probe: where no strict layer set holds it refuses to serve (exit 2)
unless --allow-weak-isolation. Then it serves until stopped (SIGTERM or Ctrl-C finish the
gradings under way; docs/distributed.md).
"""
from __future__ import annotations

import os
import socket
import sys

from .common import EXIT_USAGE, default_jobs


def register(sub) -> None:
    from ..distributed.broker import DEFAULT_VISIBILITY_TIMEOUT_S, PASSWORD_VARIABLE
    p = sub.add_parser("worker", help="grade the submissions a broker hands out, on this machine (instructors)")
    p.add_argument("--broker", required=True, metavar="URL",
                   help=f"the Redis broker: redis://HOST:6379/0, or rediss:// for TLS; the password in the URL "
                        f"or in {PASSWORD_VARIABLE} (docs/distributed.md)")
    p.add_argument("--concurrency", type=int, default=None, metavar="N",
                   help="submissions graded at once, each pinned to its own CPU (default: this machine's CPUs)")
    p.add_argument("--allow-weak-isolation", action="store_true",
                   help="serve even where no strict layer set holds (each report it grades then says so)")
    p.add_argument("--visibility-timeout", type=float, default=DEFAULT_VISIBILITY_TIMEOUT_S, metavar="S",
                   help="seconds after which a task taken by a worker that vanished goes back to the queue; "
                        "a task whose wall budget is not below it is refused (default: %(default)g)")
    p.add_argument("--name", default=None, help="this worker's node name (default: quadgrader-PID@HOST)")
    p.set_defaults(func=run)


def _pool_process_init() -> None:
    # a pool process must not outlive its worker killed with -9: it would go on grading a task
    # the broker hands to another worker, and answer for it a second time
    import ctypes
    import multiprocessing.process
    import signal
    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL, 0, 0, 0)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass
    # the pool marks its processes daemonic, which forbids children; each grading is one
    # (grader.batch.workers), in its own process group and killed with its parent, as locally
    multiprocessing.process.current_process()._config.pop("daemon", None)
    from ..distributed.worker import claim_cpu
    claim_cpu()  # at start, so that its CPU is this process's before any task comes


def run(args) -> int:
    from ..distributed.broker import BrokerError, broker_url, celery_app, check_reachable, redacted
    from ..distributed.worker import register as register_task
    from ..grade.pipeline import no_isolation_message
    from ..sandbox import probe_isolation, strict_possible
    concurrency = args.concurrency or default_jobs()
    if concurrency < 1:
        print("grader worker: --concurrency is how many submissions are graded at once: 1 or more", file=sys.stderr)
        return EXIT_USAGE
    if not args.visibility_timeout > 0:
        print("grader worker: --visibility-timeout is a positive number of seconds", file=sys.stderr)
        return EXIT_USAGE
    try:
        url = broker_url(args.broker)
        check_reachable(url)
    except BrokerError as exc:
        print(f"grader worker: {exc}", file=sys.stderr)
        return EXIT_USAGE
    layers = probe_isolation()
    if not strict_possible(layers):
        if not args.allow_weak_isolation:
            print(f"grader worker: refusing to serve: {no_isolation_message(layers)}", file=sys.stderr)
            return EXIT_USAGE
        print("grader worker: WARNING: no strict layer set holds on this machine; every report it grades "
              "says so (--allow-weak-isolation)", file=sys.stderr)
    from celery.signals import worker_process_init, worker_ready
    worker_process_init.connect(lambda **_: _pool_process_init(), weak=False)
    import warnings
    # as root on purpose: the sandbox drops each student's child to a uid of its own
    warnings.filterwarnings("ignore", message="You're running the worker with superuser privileges")
    app = celery_app(url, visibility_timeout_s=args.visibility_timeout)
    register_task(app, visibility_timeout_s=args.visibility_timeout)
    name = args.name or f"quadgrader-{os.getpid()}@{socket.gethostname()}"
    print(f"grader worker {name}: serving {redacted(url)} with {concurrency} process(es)", file=sys.stderr, flush=True)
    worker_ready.connect(lambda **_: print(f"grader worker {name}: ready", file=sys.stderr, flush=True), weak=False)
    worker = app.Worker(hostname=name, concurrency=concurrency, pool="prefork", loglevel="WARNING",
                        queues=["quadgrader"], without_gossip=True, without_mingle=True, without_heartbeat=True,
                        optimization="fair", quiet=True)
    worker.start()
    return int(worker.exitcode or 0)
