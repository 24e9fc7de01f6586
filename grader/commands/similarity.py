"""``grader similarity``: which submissions of a class share code (grader.similarity)."""
from __future__ import annotations

import sys
from pathlib import Path

from .common import EXIT_OK, EXIT_USAGE, PROJECT_ROOT


def register(sub) -> None:
    p = sub.add_parser("similarity", help="compare a class's code: the most similar pairs, side by side")
    p.add_argument("submissions", nargs="+", type=Path,
                   help="submission directories, or one directory holding a submission per subdirectory")
    p.add_argument("--out", type=Path, default=Path("reports/similarity"), metavar="DIR",
                   help="where index.html and similarity.json go (default: reports/similarity)")
    p.add_argument("--starter", nargs="+", type=Path, metavar="DIR",
                   help="the starter files, whose code never counts (default: submissions/starter, and "
                        "submissions/starter-matlab when it exists)")
    p.add_argument("--top", type=int, default=20, help="pairs shown on the page (default 20; all are in the JSON)")
    p.set_defaults(func=run)


def run(args) -> int:
    from ..similarity import compare_all, load_submission, write_similarity
    from ..similarity.compare import SimilarityUnavailable, boilerplate_hashes
    from .grade import expand_submissions
    submissions = expand_submissions(args.submissions)
    missing = [s for s in submissions if not s.is_dir()]
    if missing or len(submissions) < 2:
        print(f"grader similarity: {missing[0]}: not a directory" if missing else
              "grader similarity: name at least two submissions (or a directory of them)", file=sys.stderr)
        return EXIT_USAGE
    starter = args.starter or [d for d in (PROJECT_ROOT / "submissions/starter",
                                           PROJECT_ROOT / "submissions/starter-matlab") if d.is_dir()]
    try:
        boilerplate = boilerplate_hashes(starter)
        codes = [load_submission(s, boilerplate) for s in submissions]
    except SimilarityUnavailable as exc:
        print(f"grader similarity: {exc}", file=sys.stderr)
        return EXIT_USAGE
    pairs = compare_all(codes)
    page = write_similarity(args.out, codes, pairs, top=args.top, boilerplate=starter)
    for c in codes:
        if c.problem:
            print(f"grader similarity: {c.name}: not compared: {c.problem}", file=sys.stderr)
    for p in pairs[:min(5, len(pairs))]:
        print(f"{p.score:6.0%}  {p.a} / {p.b}  ({p.share_a:.0%} of {p.a}, {p.share_b:.0%} of {p.b})")
    print(f"similarity written to {page}")
    return EXIT_OK
