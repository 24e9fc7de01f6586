"""The page's packed data against its documented format: what the browser decodes is the
series within half a 16-bit step, NaN stays a gap, exact arrays stay exact."""
from __future__ import annotations

import base64
import json
import zlib

import numpy as np

from grader.report.pack import Exact, Packer, plain

from fixtures.report import page  # tests/ is on the path under pytest


def unpacked(tree: dict):
    """Pack ``tree``, lay it out as a page would, and decode it as the browser does."""
    packer = Packer()
    packed = packer.tree(tree)
    html = (f'<script type="application/json" id="spec">{json.dumps(packed)}</script>'
            f'<script type="application/octet-stream" id="report-data">{packer.blob()}</script>')
    return page.PageData(html).spec("spec"), packer


def test_a_smooth_and_a_noisy_series_come_back_within_half_a_step():
    t = np.linspace(0.0, 20.0, 10_001)
    smooth = 5.0 * np.cos(0.4 * t)
    noisy = 2900.0 + 1300.0 * np.random.default_rng(3).uniform(-1, 1, size=t.size)
    out, _ = unpacked({"t": t, "a": smooth, "b": noisy})
    for key, values in (("t", t), ("a", smooth), ("b", noisy)):
        step = (values.max() - values.min()) / 65534
        err = np.abs(out[key] - values)
        assert err.max() <= step / 2 * (1 + 1e-9), key
        assert err.max() > step / 100, key  # it really is quantised: the bound is not vacuous
    assert out["t"][-1] == 20.0 and out["t"][0] == 0.0  # the extremes are exact


def test_non_finite_values_become_gaps_and_the_rest_is_unharmed():
    values = np.array([0.0, 1.0, np.nan, 2.0, np.inf, -np.inf, 3.0])
    out, _ = unpacked({"v": values})
    finite = np.isfinite(values)
    assert np.all(np.isnan(out["v"][~finite]))
    assert np.allclose(out["v"][finite], values[finite], atol=3.0 / 65534)
    all_nan, _ = unpacked({"v": np.full(4, np.nan)})
    assert np.all(np.isnan(all_nan["v"]))


def test_constant_empty_and_scalar_values():
    out, _ = unpacked({"c": np.full(5, 4203.17), "e": np.zeros(0), "n": np.float64(2.5), "s": "text",
                       "nested": [{"x": np.arange(3.0)}]})
    assert np.array_equal(out["c"], np.full(5, 4203.17))  # a limit line is drawn at its exact value
    assert out["e"].size == 0
    assert out["n"] == 2.5 and isinstance(out["n"], float) and out["s"] == "text"
    assert np.allclose(out["nested"][0]["x"], [0.0, 1.0, 2.0], atol=1e-4)


def test_exact_arrays_are_float32_bit_for_bit():
    t = np.arange(0, 1201) * 0.002
    err = np.abs(np.sin(t)) * 0.0123456789
    out, _ = unpacked({"t": Exact(t), "e": Exact(err)})
    assert np.array_equal(out["t"], t.astype(np.float32).astype(float))
    assert np.array_equal(out["e"], err.astype(np.float32).astype(float))
    # the plain (old) form carries them as plotly's typed arrays
    assert plain({"t": Exact(t)})["t"]["dtype"] == "f4"


def test_an_array_met_twice_is_stored_once():
    a = np.cos(np.linspace(0, 3, 500))
    packer = Packer()
    first, second = packer.tree(a), packer.tree(a.copy())
    assert first == second
    size = len(zlib.decompress(base64.b64decode(packer.blob())))
    assert size == 2 * 500  # one array's high and low bytes, not two
    packer.tree(Exact(a))
    assert len(zlib.decompress(base64.b64decode(packer.blob()))) == 2 * 500 + 4 * 500


def test_packing_is_deterministic_and_much_smaller_than_float32():
    t = np.linspace(0.0, 20.0, 10_001)
    tree = {"x": 5 * np.cos(0.3 * t), "y": 5 * np.sin(0.3 * t), "z": 0.125 * t}
    a, b = Packer(), Packer()
    ja, jb = json.dumps(a.tree(tree)), json.dumps(b.tree(tree))
    assert ja == jb and a.blob() == b.blob()
    plain_bytes = len(json.dumps(plain(tree)))
    assert len(a.blob()) + len(ja) < plain_bytes / 5  # the reason for packing at all
