"""The page's data: every series of the figures and the replay, packed into one compact blob.

For drawing only (scores come from the recorded flight, never from this). The figure and
replay specifications hold numpy arrays; ``Packer.tree`` replaces each with a reference
``{"$p": [offset, count, lo, hi]}`` into one blob, and ``plain`` with plotly.js's own
typed-array form ``{"dtype": "f4", "bdata": base64}`` (float32), which is the unpacked
LEGACY layout. An ``Exact`` array (a number the page prints) stays float32 in both.

An ``Exact`` array (a number the page prints: the replay's time and error) is packed
losslessly as float32 instead, ``{"$f": [offset, count]}``: its 4 * count bytes stored as
four planes (byte 0 of every value, then byte 1, ...), which deflate better than the
values side by side.

The blob (base64 of a zlib stream, so DecompressionStream("deflate") reads it) is, for each
16-bit array in turn, ``count`` high bytes then ``count`` low bytes of 16-bit codes:
    code[i] = (code[i-1] + delta[i]) mod 65536, with code[-1] = 0;
    value   = NaN when code == 65535, else lo + (hi - lo) * code / 65534.
lo and hi are the array's finite extremes, so a value is off by at most (hi - lo) / 131068
(0.04 mm on a 5 m helix; 0.03 rpm on the rotor range): well under a pixel. Non-finite
values (a diverged flight) come back as NaN, which plotly draws as a gap. Sixteen-bit
codes of smooth signals differ little from one tick to the next, so the deltas, split into
high and low bytes, deflate to a twelfth of the float32 bytes they replace.
"""
from __future__ import annotations

import base64
import hashlib
import zlib

import numpy as np

NAN_CODE = 65535
LEVELS = 65534


class Exact:
    """An array the page shows as numbers (the replay's time and error readouts): float32
    in both forms, never quantised."""

    def __init__(self, values):
        self.values = np.asarray(values, dtype=float).reshape(-1)


def codes(values) -> tuple[np.ndarray, float, float]:
    """(16-bit codes, lo, hi) of ``values`` (float array, any shape, flattened)."""
    a = np.asarray(values, dtype=float).reshape(-1)
    finite = np.isfinite(a)
    if not finite.any():
        return np.full(len(a), NAN_CODE, dtype=np.int64), 0.0, 0.0
    lo, hi = float(a[finite].min()), float(a[finite].max())
    span = hi - lo
    scaled = (np.where(finite, a, lo) - lo) / span * LEVELS if span > 0 else np.zeros(len(a))
    return np.where(finite, np.rint(scaled), NAN_CODE).astype(np.int64), lo, hi


def decode(codes_: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """The values the browser draws for ``codes_``."""
    c = np.asarray(codes_, dtype=np.int64)
    return np.where(c == NAN_CODE, np.nan, lo + (hi - lo) * c / LEVELS)


class Packer:
    """Collects arrays into one blob; an array met twice is stored once."""

    def __init__(self):
        self._chunks: list[bytes] = []
        self._size = 0
        self._seen: dict[bytes, list] = {}

    def array(self, values) -> dict:
        a = np.ascontiguousarray(np.asarray(values, dtype=float).reshape(-1))
        key = hashlib.sha256(a.tobytes()).digest()
        if key in self._seen:
            return {"$p": self._seen[key]}
        q, lo, hi = codes(a)
        delta = (np.diff(q, prepend=0) % 65536).astype("<u2")
        pair = delta.view(np.uint8).reshape(-1, 2)  # little-endian: [low, high]
        chunk = pair[:, 1].tobytes() + pair[:, 0].tobytes()
        ref = [self._size, len(a), lo, hi]
        self._chunks.append(chunk)
        self._size += len(chunk)
        self._seen[key] = ref
        return {"$p": ref}

    def exact(self, values) -> dict:
        a = np.ascontiguousarray(np.asarray(values, dtype="<f4").reshape(-1))
        key = b"f4" + hashlib.sha256(a.tobytes()).digest()
        if key not in self._seen:
            chunk = a.view(np.uint8).reshape(-1, 4).T.tobytes()
            self._seen[key] = [self._size, len(a)]
            self._chunks.append(chunk)
            self._size += len(chunk)
        return {"$f": self._seen[key]}

    def tree(self, value):
        """A copy of ``value`` (dicts, lists, scalars, numpy arrays) with every array packed."""
        if isinstance(value, Exact):
            return self.exact(value.values)
        if isinstance(value, np.ndarray):
            return self.array(value)
        if isinstance(value, dict):
            return {k: self.tree(v) for k, v in value.items()}
        if isinstance(value, (list, tuple)):
            return [self.tree(v) for v in value]
        return _scalar(value)

    def blob(self) -> str:
        """The base64 text of the deflated blob (deterministic for the same arrays)."""
        return base64.b64encode(zlib.compress(b"".join(self._chunks), 9)).decode("ascii")


def plain(value):
    """A copy of ``value`` with every array in plotly.js's typed-array form: little-endian
    float32, base64 (NaN and infinities stay, and draw as gaps)."""
    if isinstance(value, Exact):
        value = value.values
    if isinstance(value, np.ndarray):
        data = np.ascontiguousarray(np.asarray(value, dtype="<f4").reshape(-1))
        return {"dtype": "f4", "bdata": base64.b64encode(data.tobytes()).decode("ascii")}
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    return _scalar(value)


def _scalar(value):
    if isinstance(value, np.generic):
        return value.item()
    return value
