"""A class compared: what ``grader similarity`` and its bench run, from directories to ranked pairs."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from .compare import compare_all
from .loading import apply_template, default_common_limit, load_submission, starter_hashes


@dataclass(frozen=True)
class ClassComparison:
    """codes: every submission's SubmissionCode (those not compared carry their problem);
    pairs: every two compared, most similar first; starter: the boilerplate paths as given;
    starter_notes: starter files left out; common_limit: a k-gram in more submissions than
    this was template code; common_kgrams: how many distinct k-grams were."""

    codes: list
    pairs: list
    starter: list
    starter_notes: list
    common_limit: int
    common_kgrams: int


def compare_class(directories: list[Path], starter: list[Path], common_limit: int | None = None) -> ClassComparison:
    """Load every submission in ``directories``, mark template code (the files under ``starter``,
    and what more than ``common_limit`` submissions share: default_common_limit when None),
    compare every two. Raises SimilarityUnavailable without pygments."""
    boilerplate, notes = starter_hashes(starter)
    codes = [load_submission(d) for d in directories]
    compared = sum(1 for c in codes if c.problem is None)
    limit = default_common_limit(compared) if common_limit is None else common_limit
    common = apply_template(codes, boilerplate, limit)
    return ClassComparison(codes, compare_all(codes), list(starter), notes, limit, common)
