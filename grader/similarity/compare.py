"""Fingerprints per submission and the comparison of every two (see grader.similarity)."""
from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from itertools import combinations
from pathlib import Path

import numpy as np

NOISE_TOKENS = 25   # the shortest match that counts, in filtered characters (copydetect's default)
GUARANTEE_TOKENS = 30  # a match this long is always found (sets the winnowing window)
SOURCE_SUFFIXES = {"python": (".py",), "matlab": (".m",)}


class SimilarityUnavailable(RuntimeError):
    """copydetect is not installed (the 'similarity' extra)."""


def _copydetect():
    try:
        from copydetect import utils
    except ImportError:
        raise SimilarityUnavailable("grader similarity needs the copydetect package: "
                                    "python3 -m pip install -e '.[similarity]'") from None
    return utils


def _kgram_hashes(text: str, k: int) -> np.ndarray:
    """Stable 64-bit hashes of every k-gram (copydetect uses the per-process salted hash())."""
    out = np.empty(max(0, len(text) - k + 1), dtype=np.int64)
    for i in range(len(out)):
        digest = hashlib.blake2b(text[i:i + k].encode("utf-8", "surrogatepass"), digest_size=8).digest()
        out[i] = int.from_bytes(digest, "little", signed=True)
    return out


@dataclass
class FileCode:
    """One source file: its raw text, the filtered token text, the offsets back to the raw text,
    and its winnowed fingerprints (hash -> positions in the filtered text)."""

    path: str
    raw: str
    filtered: str
    offsets: np.ndarray
    prints: dict = field(default_factory=dict)
    coverage: int = 0


@dataclass
class SubmissionCode:
    """A submission's source files, fingerprinted; problem: why it could not be read, or None."""

    name: str
    files: list = field(default_factory=list)
    problem: str | None = None

    @property
    def coverage(self) -> int:
        return sum(f.coverage for f in self.files)

    def hashes(self) -> set:
        return {h for f in self.files for h in f.prints}


def _fingerprint(path: str, raw: str, language: str, boilerplate: np.ndarray, k: int, window: int) -> FileCode:
    utils = _copydetect()
    filtered, offsets = utils.filter_code(raw, path, language)
    code = FileCode(path, raw, filtered, offsets)
    hashes = _kgram_hashes(filtered, k)
    if len(hashes) == 0:
        return code
    selected, index = utils.winnow(hashes, window_size=window, remove_duplicates=False)
    keep = ~np.isin(selected, boilerplate)
    for h, i in zip(selected[keep].tolist(), index[keep].tolist()):
        code.prints.setdefault(h, []).append(i)
    code.coverage = int(utils.get_token_coverage(code.prints, k, len(filtered)))
    return code


def _sources(root: Path, language: str) -> list[Path]:
    suffixes = SOURCE_SUFFIXES.get(language, (".py", ".m"))
    return sorted(p for p in root.rglob("*") if p.is_file() and p.suffix in suffixes)


def boilerplate_hashes(dirs: list[Path], k: int = NOISE_TOKENS) -> np.ndarray:
    """Every k-gram hash of the starter files (all of them, not winnowed: nothing of theirs counts)."""
    utils = _copydetect()
    out = []
    for d in dirs:
        for path in sorted(Path(d).rglob("*")):
            if path.suffix in (".py", ".m") and path.is_file():
                language = "python" if path.suffix == ".py" else "matlab"
                filtered, _ = utils.filter_code(path.read_text(encoding="utf-8", errors="replace"), str(path),
                                                language)
                out.append(_kgram_hashes(filtered, k))
    return np.unique(np.concatenate(out)) if out else np.array([], dtype=np.int64)


def load_submission(directory: Path, boilerplate: np.ndarray, *, k: int = NOISE_TOKENS,
                    guarantee: int = GUARANTEE_TOKENS) -> SubmissionCode:
    """Snapshot the submission, then fingerprint its source files (.py, or .m for Matlab)."""
    from ..grade.layout import LayoutError, language_of
    from ..grade.snapshot import snapshot_submission
    directory = Path(directory)
    code = SubmissionCode(directory.name)
    with snapshot_submission(directory) as snap:
        code.name = snap.name
        if not snap.valid:
            code.problem = snap.refusal
            return code
        try:
            language = language_of(snap.path)
        except LayoutError as exc:
            language = "python" if any(snap.path.rglob("*.py")) else "matlab"
            code.problem = None if any(snap.path.rglob("*.py")) or any(snap.path.rglob("*.m")) else str(exc)
        for path in _sources(snap.path, language):
            raw = path.read_text(encoding="utf-8", errors="replace")
            lang = "python" if path.suffix == ".py" else "matlab"
            code.files.append(_fingerprint(path.relative_to(snap.path).as_posix(), raw, lang, boilerplate, k,
                                           guarantee - k + 1))
    if not code.files and code.problem is None:
        code.problem = "no source file (.py or .m) to compare"
    return code


@dataclass
class Pair:
    """Two submissions compared. score = max(share_a, share_b); regions: per side, per file,
    the matching (start, end) character ranges of the raw text."""

    a: str
    b: str
    score: float
    share_a: float
    share_b: float
    regions_a: dict
    regions_b: dict

    def to_dict(self) -> dict:
        return {"a": self.a, "b": self.b, "score": round(self.score, 6), "share_a": round(self.share_a, 6),
                "share_b": round(self.share_b, 6),
                "regions_a": {f: [list(map(int, r)) for r in rs] for f, rs in self.regions_a.items()},
                "regions_b": {f: [list(map(int, r)) for r in rs] for f, rs in self.regions_b.items()}}


def _side(code: SubmissionCode, shared: set, k: int) -> tuple[float, dict]:
    utils = _copydetect()
    matched, regions = 0, {}
    for f in code.files:
        index = [i for h in shared if h in f.prints for i in f.prints[h]]
        if not index:
            continue
        slices = utils.get_copied_slices(np.array(index, dtype=np.int64), k)
        matched += int(np.sum(slices[1] - slices[0]))
        if len(f.offsets):  # filtered positions back to the raw text
            raw = slices + f.offsets[:, 1][np.clip(np.searchsorted(f.offsets[:, 0], slices), 0,
                                                   f.offsets.shape[0] - 1)]
        else:
            raw = slices
        regions[f.path] = [(int(s), int(e)) for s, e in zip(raw[0], raw[1])]
    return (matched / code.coverage if code.coverage else 0.0), regions


def compare_all(codes: list[SubmissionCode], k: int = NOISE_TOKENS) -> list[Pair]:
    """Every two comparable submissions, most similar first (then by name, for a stable order)."""
    usable = [c for c in codes if c.problem is None and c.files]
    pairs = []
    for a, b in combinations(sorted(usable, key=lambda c: c.name), 2):
        shared = a.hashes() & b.hashes()
        share_a, regions_a = _side(a, shared, k)
        share_b, regions_b = _side(b, shared, k)
        pairs.append(Pair(a.name, b.name, max(share_a, share_b), min(share_a, 1.0), min(share_b, 1.0),
                          regions_a, regions_b))
    pairs.sort(key=lambda p: (-p.score, -(p.share_a + p.share_b), p.a, p.b))
    return pairs
