"""``grader queue``: grade submissions as they arrive in an inbox directory, each once, in SQLite."""
from __future__ import annotations

import sys
from pathlib import Path

from .common import EXIT_OK, EXIT_USAGE, load_or_exit


def register(sub) -> None:
    p = sub.add_parser("queue", help="grade submissions arriving in an inbox directory, each exactly once")
    p.add_argument("--course", type=Path, metavar="FILE",
                   help="the course file (docs/course.md): scenarios, roster, e-mail, monitor page, budget")
    p.add_argument("--inbox", type=Path, metavar="DIR",
                   help="directory holding one submission per subdirectory (default: the course file's inbox)")
    p.add_argument("--out", type=Path, metavar="DIR",
                   help="report root (default: the course file's out, else reports/queue); current reports "
                        "in OUT/current/<name>")
    p.add_argument("--db", type=Path, metavar="FILE", help="SQLite file of jobs and results (default: OUT/queue.sqlite)")
    p.add_argument("--scenarios", nargs="+", type=Path, metavar="DIR",
                   help="scenario directories or files (default: scenarios/public and scenarios/hidden)")
    p.add_argument("--once", action="store_true", help="scan once, grade everything queued, then exit")
    p.add_argument("--regrade", action="store_true",
                   help="when the scenario files changed, grade every submission again (previous results are kept)")
    p.add_argument("--settle", type=float, default=2.0, metavar="S",
                   help="seconds a submission must be unchanged before it is graded (default 2)")
    p.add_argument("--max-attempts", type=int, default=3, metavar="N",
                   help="gradings that may end ungradable (the grader's fault) before a job is failed (default 3)")
    p.add_argument("--poll", type=float, default=2.0, metavar="S", help="seconds between inbox scans (default 2)")
    p.add_argument("--min-free-mb", type=float, default=50.0, metavar="MB",
                   help="free disk space needed to start a job (default 50)")
    p.add_argument("--attempt", choices=("last", "best"), default="last",
                   help="which attempt of each submission OUT/current/index.html and grades.csv show (default last)")
    p.add_argument("--allow-weak-isolation", action="store_true",
                   help="grade even without filesystem/network isolation (every report then says so)")
    p.add_argument("--broker", metavar="URL", default=None,
                   help="grade each submission on the `grader worker` processes of this Redis broker "
                        "(default: the course file's broker:, else this machine; docs/distributed.md)")
    p.add_argument("--broker-jobs", type=int, default=None, metavar="N",
                   help="with a broker: submissions out with its workers at once (default: the course "
                        "file's broker_jobs, else 8)")
    p.set_defaults(func=run)


def run(args) -> int:
    from ..queue import Queue, QueueConfig, QueueError
    course = None
    if args.course is not None:
        from ..course import CourseError, load_course
        try:
            course = load_course(args.course)
        except CourseError as err:
            print(str(err), file=sys.stderr)
            return EXIT_USAGE
    args.inbox = args.inbox or (course.inbox if course else None)
    args.out = args.out or (course.out if course and course.out else Path("reports/queue"))
    if args.inbox is None:
        print("grader queue: no inbox: pass --inbox DIR, or name it in the course file (inbox:)", file=sys.stderr)
        return EXIT_USAGE
    if not args.inbox.is_dir():
        print(f"grader queue: --inbox {args.inbox}: not a directory; create it and copy each submission "
              "into its own subdirectory", file=sys.stderr)
        return EXIT_USAGE
    if args.max_attempts < 1 or args.settle < 0 or args.poll <= 0 or (args.broker_jobs is not None
                                                                       and args.broker_jobs < 1):
        print("grader queue: --max-attempts and --broker-jobs must be at least 1, --settle at least 0 and "
              "--poll above 0", file=sys.stderr)
        return EXIT_USAGE
    scenarios = load_or_exit(args.scenarios or (list(course.scenario_dirs) if course else None), include_hidden=True)
    if scenarios is None:
        return EXIT_USAGE
    config = QueueConfig(inbox=args.inbox, out=args.out, db=args.db or args.out / "queue.sqlite",
                         scenarios=scenarios, regrade=args.regrade, once=args.once, settle_s=args.settle,
                         max_attempts=args.max_attempts, poll_s=args.poll, min_free_mb=args.min_free_mb,
                         allow_weak_isolation=args.allow_weak_isolation, course=course,
                         budget_s=course.budget_s if course else None, attempt_choice=args.attempt,
                         params_file=course.params_file if course else None,
                         hidden_feedback=course.hidden_feedback if course else "pass_fail",
                         broker=args.broker or (course.broker if course else None),
                         broker_jobs=args.broker_jobs or (course.broker_jobs if course else 8))
    try:
        queue = Queue(config)
    except QueueError as exc:
        print(f"grader queue: {exc}", file=sys.stderr)
        return exc.exit_code
    try:
        ended = queue.run()
    except QueueError as exc:
        print(f"grader queue: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print("grader queue: stopped; unfinished jobs stay queued for the next start", file=sys.stderr)
        return EXIT_OK
    finally:
        queue.close()
    summary = ", ".join(f"{n} {state}" for state, n in sorted(ended.items())) or "nothing new to grade"
    print(f"grader queue: {summary}; run 'grader status --db {config.db}' for the whole queue")
    return EXIT_OK
