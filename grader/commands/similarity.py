"""``grader similarity``: which files of a class's submissions share code (grader.similarity)."""
from __future__ import annotations

import sys
from pathlib import Path

from .common import EXIT_OK, EXIT_USAGE, PROJECT_ROOT

DEFAULT_STARTERS = ("submissions/starter", "submissions/starter-matlab")
SHOWN_ON_STDOUT = 5


def register(sub) -> None:
    p = sub.add_parser("similarity", help="compare a class's code: the most similar files, side by side")
    p.add_argument("submissions", nargs="+", type=Path,
                   help="submission directories, or one directory holding a submission per subdirectory")
    p.add_argument("--out", type=Path, default=Path("reports/similarity"), metavar="DIR",
                   help="where index.html and similarity.json go (default: reports/similarity)")
    p.add_argument("--starter", nargs="+", type=Path, metavar="PATH",
                   help="starter and template files (directories or files), whose code never counts; name "
                        "the course's older templates too (default: submissions/starter, and "
                        "submissions/starter-matlab when it exists)")
    p.add_argument("--common", type=int, metavar="N",
                   help="code found in more than N submissions is template code (default: 10, or half the "
                        "class when fewer, and at least 2)")
    p.add_argument("--top", type=int, default=20, metavar="N",
                   help="pairs shown on the page (default 20; all are in the JSON)")
    p.set_defaults(func=run)


def _usage_problem(args, submissions: list[Path]) -> str | None:
    missing = [s for s in submissions if not s.is_dir()]
    if missing:
        return f"{missing[0]}: not a directory"
    if len(submissions) < 2:
        return "name at least two submissions (or a directory of them)"
    absent = [s for s in args.starter or () if not s.exists()]
    if absent:
        return f"--starter {absent[0]}: no such file or directory"
    if args.common is not None and args.common < 2:
        return f"--common {args.common}: must be 2 or more (what two students share always counts)"
    if args.top < 1:
        return f"--top {args.top}: must be 1 or more"
    return None


def run(args) -> int:
    from ..similarity import SimilarityUnavailable, compare_class, write_page, write_record
    from .grade import expand_submissions
    submissions = expand_submissions(args.submissions)
    problem = _usage_problem(args, submissions)
    if problem:
        print(f"grader similarity: {problem}", file=sys.stderr)
        return EXIT_USAGE
    starter = args.starter or [PROJECT_ROOT / d for d in DEFAULT_STARTERS if (PROJECT_ROOT / d).is_dir()]
    try:
        result = compare_class(submissions, starter, args.common)
    except SimilarityUnavailable as exc:
        print(f"grader similarity: {exc}", file=sys.stderr)
        return EXIT_USAGE
    write_record(args.out, result)
    page = write_page(args.out, result, top=args.top)
    for note in result.starter_notes:
        print(f"grader similarity: starter: {note}", file=sys.stderr)
    for c in result.codes:
        if c.problem:
            print(f"grader similarity: {c.name}: not compared: {c.problem}", file=sys.stderr)
        for note in c.notes:
            print(f"grader similarity: {c.name}: {note}", file=sys.stderr)
    for p in result.pairs[:SHOWN_ON_STDOUT]:
        best = f"{p.files[0].path_a} / {p.files[0].path_b}" if p.files else "no file shares code"
        print(f"{p.score:6.0%}  {p.a} / {p.b}  ({best}; whole submissions {p.whole.score:.0%})")
    print(f"similarity written to {page}")
    return EXIT_OK
