"""Every file of a submission against every file of every other, and the submission pairs ranked.

A side's share is the part of its own code (the tokens that are not template code, see
grader.similarity.loading) lying in a run of at least K_TOKENS tokens found in the other
side, counted over at least MIN_FILE_TOKENS tokens: after names and numbers are reduced to
their kind, a file of a few lines (a gains file, a starter left almost as it was) matches
another by its shape alone, and must not rank a pair above a copied controller. A
comparison's score is the larger of its two shares, so a copy padded with code of its own
still scores as what it copied.

Files are paired whatever their names: ``controller.m`` meets ``controller_v2.m``, and a
controller split in two meets both halves. A submission pair is ranked by its most similar
file pair, because instructors look for a copied file, and a copied controller must not
drown in the two students' different trajectory files; the whole-submission figure (the same
shares over all of a submission's files) is kept beside it and breaks ties.
"""
from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

from .fingerprints import covered_tokens, hash_mask
from .loading import FileCode, SubmissionCode

FILE_PAIRS_KEPT = 5    # file pairs kept per submission pair, most similar first
MIN_FILE_TOKENS = 150  # shares are over at least this many tokens, some 15 lines of code


@dataclass(frozen=True)
class Match:
    """What one side (a file, or all of a submission's files) shares with the other.

    matched: its own tokens in shared runs; own: its own tokens;
    regions: per file path, the (start, end) character ranges of the shared runs in its text.
    """

    matched: int
    own: int
    regions: dict

    @property
    def share(self) -> float:
        """matched over own, or over MIN_FILE_TOKENS when own is fewer (0 to 1)."""
        return self.matched / max(self.own, MIN_FILE_TOKENS) if self.own else 0.0


@dataclass(frozen=True)
class Comparison:
    """Two sides compared; score: the larger share (0 to 1)."""

    a: Match
    b: Match

    @property
    def score(self) -> float:
        return max(self.a.share, self.b.share)

    def rank_key(self) -> tuple:
        """Most similar first: by score, then by the code matched on both sides."""
        return (-round(self.score, 9), -(self.a.matched + self.b.matched))


def _own_hashes(files: list[FileCode]) -> frozenset:
    return frozenset().union(*(f.own_hashes for f in files))


def _match(files: list[FileCode], shared: frozenset) -> Match:
    matched, own, regions = 0, 0, {}
    for f in files:
        own += f.own_count
        if f.own_hashes.isdisjoint(shared):
            continue
        mask = covered_tokens(hash_mask(f.hashes, shared), len(f.tokens)) & f.own
        matched += int(mask.sum())
        regions[f.path] = f.spans(mask)
    return Match(matched, own, regions)


def compare(files_a: list[FileCode], files_b: list[FileCode]) -> Comparison:
    """files_a's code against files_b's: the k-grams both have, outside template code."""
    shared = _own_hashes(files_a) & _own_hashes(files_b)
    return Comparison(_match(files_a, shared), _match(files_b, shared))


@dataclass(frozen=True)
class FilePair:
    """One file of submission a against one file of submission b."""

    path_a: str
    path_b: str
    comparison: Comparison


@dataclass(frozen=True)
class Pair:
    """Two submissions. files: their most similar file pairs, best first (at most
    FILE_PAIRS_KEPT, only pairs that share code); whole: all of a's files against all of b's."""

    a: str
    b: str
    files: list
    whole: Comparison

    @property
    def score(self) -> float:
        """The best file pair's score (0 when no two files share code)."""
        return self.files[0].comparison.score if self.files else 0.0


def compare_pair(a: SubmissionCode, b: SubmissionCode) -> Pair:
    """Every file of a against every file of b, names aside, and the whole of a against b."""
    file_pairs = [FilePair(fa.path, fb.path, compare([fa], [fb]))
                  for fa in a.files for fb in b.files if not fa.own_hashes.isdisjoint(fb.own_hashes)]
    file_pairs = [p for p in file_pairs if p.comparison.score > 0]
    file_pairs.sort(key=lambda p: (*p.comparison.rank_key(), p.path_a, p.path_b))
    return Pair(a.name, b.name, file_pairs[:FILE_PAIRS_KEPT], compare(a.files, b.files))


def compare_all(codes: list[SubmissionCode]) -> list[Pair]:
    """Every two comparable submissions (after loading.apply_template), most similar first: by
    their best file pair, then by the whole-submission figure, then by name (a stable order)."""
    usable = sorted((c for c in codes if c.problem is None and c.files), key=lambda c: c.name)
    pairs = [compare_pair(a, b) for a, b in combinations(usable, 2)]
    pairs.sort(key=lambda p: (-round(p.score, 9), *p.whole.rank_key(), p.a, p.b))
    return pairs
