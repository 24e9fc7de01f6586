"""A class's code read for comparison: each submission's source files tokenised and hashed, and
in each file what is template code.

Template code never counts: every k-gram of the starter files (``--starter``, which may also
name a course's older template), and every k-gram found in more than ``common_limit``
submissions, since code most of the class has came with the course, whoever wrote it first
(MOSS ignores such passages too, and for the same reason).
"""
from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .fingerprints import covered_tokens, hash_mask, kgram_hashes, runs
from .sources import SourceText, read_source, source_paths
from .tokens import Tokens, tokenise

COMMON_LIMIT_MAX = 10  # a k-gram in more submissions than this is template code (MOSS's default)


@dataclass
class FileCode:
    """One source file, tokenised and hashed.

    path: relative to its submission, with /; text: what was read (line ends \\n);
    tokens: its Tokens; hashes: one int64 per k-gram, in order;
    own: one bool per token, False where template code covers it (set by apply_template);
    own_hashes: the hashes of its k-grams that are not template code.
    """

    path: str
    text: str
    tokens: Tokens
    hashes: np.ndarray
    own: np.ndarray | None = None
    own_hashes: frozenset = frozenset()

    @property
    def own_count(self) -> int:
        """Tokens of the student's own code (all of them before apply_template)."""
        return int(self.own.sum()) if self.own is not None else len(self.tokens)

    def spans(self, mask: np.ndarray) -> list[tuple[int, int]]:
        """The (start, end) character ranges in text of each run of tokens where mask is True."""
        return [(int(self.tokens.starts[first]), int(self.tokens.ends[last - 1])) for first, last in runs(mask)]

    def template_spans(self) -> list[tuple[int, int]]:
        """Where template code is, as character ranges."""
        return self.spans(~self.own) if self.own is not None else []


@dataclass
class SubmissionCode:
    """A submission's source files; problem: why it is not compared at all, or None;
    notes: sentences about single files (left out, or read with replacement characters)."""

    name: str
    files: list = field(default_factory=list)
    problem: str | None = None
    notes: list = field(default_factory=list)


def _file_code(source: SourceText) -> FileCode:
    tokens = tokenise(source.text, source.language)
    return FileCode(source.path, source.text, tokens, kgram_hashes(tokens.kinds))


def load_submission(directory: Path) -> SubmissionCode:
    """Snapshot the submission (as every grading does), then tokenise and hash its source files."""
    from ..grade.snapshot import snapshot_submission
    code = SubmissionCode(Path(directory).name)
    with snapshot_submission(Path(directory)) as snap:
        code.name = snap.name
        if not snap.valid:
            code.problem = snap.refusal
            return code
        for path in source_paths(snap.path):
            source = read_source(path, path.relative_to(snap.path).as_posix())
            if isinstance(source, str):
                code.notes.append(source)
                continue
            if source.note:
                code.notes.append(source.note)
            code.files.append(_file_code(source))
    if not code.files:
        code.problem = "no source file (.py or .m) to compare"
    return code


def starter_hashes(paths: list[Path]) -> tuple[set, list[str]]:
    """Every k-gram hash of the starter and template files under ``paths`` (directories or
    single files, the instructor's own), and a note for each file left out."""
    hashes, notes = set(), []
    for base in map(Path, paths):
        for path in ([base] if base.is_file() else source_paths(base)):
            source = read_source(path, str(path))
            if isinstance(source, str):
                notes.append(source)
                continue
            hashes.update(_file_code(source).hashes.tolist())
    return hashes, notes


def default_common_limit(submissions: int) -> int:
    """More than this many submissions sharing a k-gram make it template code: COMMON_LIMIT_MAX,
    or half the class when that is fewer, but never under 2 (what two students share counts)."""
    return min(COMMON_LIMIT_MAX, max(2, submissions // 2))


def apply_template(codes: list[SubmissionCode], starter: set, common_limit: int) -> int:
    """Mark in every file of the comparable submissions what is template code: the starter's
    k-grams and those found in more than ``common_limit`` submissions.
    Outputs: how many distinct k-grams were found in more than common_limit submissions."""
    usable = [c for c in codes if c.problem is None]
    in_submissions = Counter()
    for c in usable:
        in_submissions.update(set().union(*(f.hashes.tolist() for f in c.files)) - starter)
    common = {h for h, n in in_submissions.items() if n > common_limit}
    for c in usable:
        for f in c.files:
            template = hash_mask(f.hashes, starter) | hash_mask(f.hashes, common)
            f.own = ~covered_tokens(template, len(f.tokens))
            f.own_hashes = frozenset(f.hashes[~template].tolist())
    return len(common)
