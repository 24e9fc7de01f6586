"""similarity.json: every pair of a class compared, file pairs included (docs/similarity-json.md).

Figures are rounded to 6 digits and every list is in a fixed order, so the same class gives
the same bytes every run.
"""
from __future__ import annotations

from pathlib import Path

from ..atomic import write_json_atomic
from .compare import FILE_PAIRS_KEPT, MIN_FILE_TOKENS, Comparison, Pair
from .fingerprints import K_TOKENS
from .run import ClassComparison

SCHEMA_VERSION = 2


def _spans(spans: list) -> list:
    return [[int(start), int(end)] for start, end in spans]


def _figures(c: Comparison) -> dict:
    return {"score": round(c.score, 6), "share_a": round(c.a.share, 6), "share_b": round(c.b.share, 6),
            "matched_a": c.a.matched, "matched_b": c.b.matched, "own_a": c.a.own, "own_b": c.b.own}


def pair_record(p: Pair) -> dict:
    """One submission pair: its best file pairs with their regions, and the whole-submission figures."""
    files = []
    for fp in p.files:
        files.append({"a": fp.path_a, "b": fp.path_b, **_figures(fp.comparison),
                      "regions_a": _spans(fp.comparison.a.regions.get(fp.path_a, [])),
                      "regions_b": _spans(fp.comparison.b.regions.get(fp.path_b, []))})
    return {"a": p.a, "b": p.b, "score": round(p.score, 6), "files": files, "whole": _figures(p.whole)}


def write_record(out_dir: Path, result: ClassComparison) -> Path:
    """Write OUT/similarity.json; outputs its path."""
    path = Path(out_dir) / "similarity.json"
    write_json_atomic(path, {
        "schema_version": SCHEMA_VERSION,
        "method": {"k_tokens": K_TOKENS, "min_file_tokens": MIN_FILE_TOKENS,
                   "file_pairs_kept": FILE_PAIRS_KEPT, "common_limit": result.common_limit},
        "boilerplate": [str(b) for b in result.starter],
        "boilerplate_notes": list(result.starter_notes),
        "common_kgrams": result.common_kgrams,
        "submissions": [{"name": c.name, "problem": c.problem, "notes": list(c.notes),
                         "files": [{"path": f.path, "tokens": len(f.tokens), "own_tokens": f.own_count}
                                   for f in c.files]}
                        for c in sorted(result.codes, key=lambda c: c.name)],
        "pairs": [pair_record(p) for p in result.pairs],
    })
    return path
