"""The k-grams of a token sequence, hashed, and the tokens a set of them covers.

Every k-gram is kept (no winnowing): a class is a few hundred files of a few hundred tokens,
so keeping them all costs little, and then every common run of K_TOKENS tokens or more is
found and marked exactly, not only those a winnowing window happens to sample. Each k-gram
is hashed with BLAKE2b (8 bytes), never Python's ``hash()``, which is salted afresh in
every process: the same class gives the same figures, bit for bit, every run.
"""
from __future__ import annotations

import hashlib

import numpy as np

K_TOKENS = 17  # the shortest run of tokens that counts as shared: about two lines of code
_SEPARATOR = "\x1f"  # joins the tokens of a k-gram; never inside a token's normalised text


def kgram_hashes(kinds: tuple, k: int = K_TOKENS) -> np.ndarray:
    """The 64-bit hash of each run of k consecutive tokens, in order (int64, len(kinds) - k + 1,
    or empty when the file has fewer than k tokens)."""
    count = max(0, len(kinds) - k + 1)
    out = np.empty(count, dtype=np.int64)
    for i in range(count):
        digest = hashlib.blake2b(_SEPARATOR.join(kinds[i:i + k]).encode("utf-8", "surrogatepass"),
                                 digest_size=8).digest()
        out[i] = int.from_bytes(digest, "little", signed=True)
    return out


def hash_mask(hashes: np.ndarray, wanted) -> np.ndarray:
    """One bool per hash: is it in ``wanted`` (a set of ints)."""
    return np.fromiter((h in wanted for h in hashes.tolist()), dtype=bool, count=len(hashes))


def covered_tokens(selected: np.ndarray, tokens: int, k: int = K_TOKENS) -> np.ndarray:
    """Which of ``tokens`` tokens lie in at least one selected k-gram (``selected``: one bool per
    k-gram, in order). Outputs: one bool per token."""
    if tokens == 0 or len(selected) == 0:
        return np.zeros(tokens, dtype=bool)
    before = np.concatenate(([0], np.cumsum(selected, dtype=np.int64)))
    token = np.arange(tokens)
    last = np.minimum(token, len(selected) - 1) + 1   # k-grams starting at or before the token
    first = np.maximum(token - k + 1, 0)              # ... and no earlier than k - 1 tokens before it
    return (before[last] - before[np.minimum(first, len(selected))]) > 0


def runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """The (first, last + 1) token indices of each run of True in ``mask``, in order."""
    if not mask.any():
        return []
    edges = np.diff(np.concatenate(([0], mask.astype(np.int8), [0])))
    return list(zip(np.flatnonzero(edges == 1).tolist(), np.flatnonzero(edges == -1).tolist()))
