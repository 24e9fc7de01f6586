"""grader similarity on submissions written for it: a disguised copy ranks first, independent code low.

tests/fixtures/similarity/: ana wrote a PD controller; ben copied it, renamed every variable and
function, moved the functions and the gains around and changed the comments; cleo and dev
wrote theirs independently (a list-based one, a geometric one). Each keeps the starter's
circle.py and diamond.py, which must count for nothing. The reference solution and the
convention fixtures are more independent code.
"""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("copydetect")

ROOT = Path(__file__).resolve().parents[1]
FIXTURES = ROOT / "tests/fixtures/similarity"


def _run(tmp_path, *submissions, extra=()):
    done = subprocess.run([sys.executable, "-m", "grader", "similarity", *map(str, submissions), "--out",
                           str(tmp_path / "sim"), *extra], capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    return json.loads((tmp_path / "sim/similarity.json").read_text()), done


def test_a_renamed_reordered_copy_ranks_first_and_independent_controllers_rank_low(tmp_path):
    data, done = _run(tmp_path, FIXTURES, ROOT / "submissions/reference", *sorted(
        (ROOT / "submissions/conventions/python").iterdir()))
    pairs = data["pairs"]
    assert (pairs[0]["a"], pairs[0]["b"]) == ("ana", "ben")
    assert pairs[0]["share_a"] > 0.8 and pairs[0]["share_b"] > 0.8 and pairs[0]["score"] > 0.8
    assert len(pairs) == 11 * 10 // 2
    independent = {"ana", "cleo", "dev", "reference"}
    for p in pairs:
        if {p["a"], p["b"]} <= independent:
            assert p["score"] < 0.3, p
    second = pairs[1]["score"]
    assert pairs[0]["score"] - second > 0.4  # the copy stands out
    assert "97%  ana / ben" in done.stdout or "ana / ben" in done.stdout.splitlines()[0]
    # the regions point at real code: each marked region of ana's controller is text of the file
    ana = (FIXTURES / "ana/controller.py").read_text()
    regions = pairs[0]["regions_a"]["controller.py"]
    marked = "".join(ana[s:e] for s, e in regions)
    assert "acc_cmd[0] * np.sin(yaw_des)" in marked and len(marked) > 0.6 * len(ana)
    page = (tmp_path / "sim/index.html").read_text()
    assert page.count("<mark>") >= 2 and "ana and ben" in page


def test_the_starter_is_boilerplate_and_the_figures_are_the_same_every_run(tmp_path):
    first, _ = _run(tmp_path, FIXTURES / "cleo", FIXTURES / "dev")
    (pair,) = first["pairs"]
    assert pair["score"] < 0.15  # both keep the starter's circle.py and diamond.py: not counted
    assert pair["regions_a"].get("circle.py") is None
    without, _ = _run(tmp_path, FIXTURES / "cleo", FIXTURES / "dev", extra=("--starter", str(tmp_path / "none")))
    assert without["pairs"][0]["score"] > pair["score"] + 0.2  # with no boilerplate the starter files match
    again, _ = _run(tmp_path, FIXTURES / "cleo", FIXTURES / "dev")
    assert again == first


def test_a_refused_submission_is_named_and_left_out(tmp_path):
    bad = tmp_path / "mallory"
    bad.mkdir()
    (bad / "controller.py").write_text("x = 1\n")
    (bad / "link.py").symlink_to("/etc/passwd")
    data, done = _run(tmp_path, FIXTURES / "ana", FIXTURES / "ben", bad)
    assert "mallory: not compared: the submission was refused" in done.stderr
    assert [(p["a"], p["b"]) for p in data["pairs"]] == [("ana", "ben")]
