"""grader similarity on submissions written for it: a copied file ranks its pair first, independent
code ranks low, template code counts for nothing.

tests/fixtures/similarity/ (Python): ana wrote a PD controller; ben copied it, renamed every
variable and function, moved the functions and the gains around and changed the comments;
cleo and dev wrote theirs independently (a list-based one, a geometric one). Each keeps the
starter's circle.py and diamond.py, which must count for nothing. The reference solution and
the convention fixtures are more independent code.

tests/fixtures/similarity_files/ (Matlab): in class/, fern wrote a PD controller and long
trajectories; gus copied her controller the hurried way (new gains, a few names and comments
changed, the structure kept) beside trajectories of his own. hana, ivo and jun wrote their own
controllers and trajectories, and hand them in with the course's older template helpers
(template/: QuatToRot.m, RotToRPY_ZXY.m and the like), which ``handed_in`` adds to their
copies (jun's in utils/), so that the repository holds them once. Compared whole, the helpers
outweigh the copied controller, diluted by the two different trajectories: the copy ranked
fourth. Compared file by file, with template code left out, it ranks first.
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("pygments")

ROOT = Path(__file__).resolve().parents[1]
FIXTURES = ROOT / "tests/fixtures/similarity"
CLASS = ROOT / "tests/fixtures/similarity_files/class"
TEMPLATE = ROOT / "tests/fixtures/similarity_files/template"
HELPERS = sorted(p.name for p in TEMPLATE.glob("*.m"))


@pytest.fixture(scope="module")
def handed_in(tmp_path_factory) -> Path:
    """The Matlab class as handed in: hana, ivo and jun with the older template's helpers."""
    base = tmp_path_factory.mktemp("similarity") / "class"
    shutil.copytree(CLASS, base)
    for name, folder in (("hana", "."), ("ivo", "."), ("jun", "utils")):
        shutil.copytree(TEMPLATE, base / name / folder, dirs_exist_ok=True)
    return base


def _run(out: Path, *submissions, extra=(), seed="0", expect=0):
    env = {**os.environ, "PYTHONHASHSEED": seed}
    done = subprocess.run([sys.executable, "-m", "grader", "similarity", *map(str, submissions), "--out", str(out),
                           *extra], capture_output=True, text=True, timeout=300, cwd=ROOT, env=env)
    assert done.returncode == expect, done.stderr
    assert "Traceback" not in done.stderr, done.stderr
    data = json.loads((out / "similarity.json").read_text()) if expect == 0 else None
    return data, done


def _pair(data, a, b):
    (pair,) = [p for p in data["pairs"] if {p["a"], p["b"]} == {a, b}]
    return pair


def _marked(text: str, regions) -> str:
    return "".join(text[s:e] for s, e in regions)


def test_a_renamed_reordered_copy_ranks_first_and_independent_controllers_rank_low(tmp_path):
    data, done = _run(tmp_path / "sim", FIXTURES, ROOT / "submissions/reference", *sorted(
        (ROOT / "submissions/conventions/python").iterdir()))
    pairs = data["pairs"]
    assert (pairs[0]["a"], pairs[0]["b"]) == ("ana", "ben")
    best = pairs[0]["files"][0]
    assert (best["a"], best["b"]) == ("controller.py", "controller.py")
    assert best["share_a"] > 0.8 and best["share_b"] > 0.8 and pairs[0]["score"] == best["score"]
    assert pairs[0]["whole"]["score"] > 0.8
    assert len(pairs) == 11 * 10 // 2
    independent = {"ana", "cleo", "dev", "reference"}
    for p in pairs:
        if {p["a"], p["b"]} <= independent:
            assert p["score"] < 0.3 and p["whole"]["score"] < 0.3, p
    assert pairs[0]["score"] - pairs[1]["score"] > 0.15  # the copy stands out
    assert "ana / ben" in done.stdout.splitlines()[0]
    # the regions point at real code: each marked region of ana's controller is text of the file
    ana = (FIXTURES / "ana/controller.py").read_text()
    marked = _marked(ana, best["regions_a"])
    assert "acc_cmd[0] * np.sin(yaw_des)" in marked and len(marked) > 0.6 * len(ana)
    page = (tmp_path / "sim/index.html").read_text()
    assert page.count("<mark>") >= 2 and "ana and ben" in page


def test_the_starter_is_boilerplate_and_the_figures_are_the_same_bytes_every_run(tmp_path):
    first, _ = _run(tmp_path / "one", FIXTURES / "cleo", FIXTURES / "dev", seed="1")
    (pair,) = first["pairs"]
    assert pair["score"] < 0.15 and pair["whole"]["score"] < 0.15  # both keep the starter's trajectories
    assert not [f for f in pair["files"] if "circle.py" in (f["a"], f["b"])]
    empty = tmp_path / "no_starter"
    empty.mkdir()
    without, _ = _run(tmp_path / "two", FIXTURES / "cleo", FIXTURES / "dev", extra=("--starter", str(empty)))
    (bare,) = without["pairs"]
    # with no boilerplate the starter's files match (a file this short counts as MIN_FILE_TOKENS tokens)
    assert bare["score"] > pair["score"] + 0.2 and bare["whole"]["score"] > pair["whole"]["score"] + 0.1
    assert bare["files"][0]["a"] in ("circle.py", "diamond.py")
    assert ("circle.py", "circle.py") in [(f["a"], f["b"]) for f in bare["files"]]
    _run(tmp_path / "three", FIXTURES / "cleo", FIXTURES / "dev", seed="2")
    assert (tmp_path / "three/similarity.json").read_bytes() == (tmp_path / "one/similarity.json").read_bytes()


def test_a_refused_submission_is_named_and_left_out(tmp_path):
    bad = tmp_path / "mallory"
    bad.mkdir()
    (bad / "controller.py").write_text("x = 1\n")
    (bad / "link.py").symlink_to("/etc/passwd")
    data, done = _run(tmp_path / "sim", FIXTURES / "ana", FIXTURES / "ben", bad)
    assert "mallory: not compared: the submission was refused" in done.stderr
    assert [(p["a"], p["b"]) for p in data["pairs"]] == [("ana", "ben")]


def _assert_copy_first(data):
    """fern/gus first by their controllers, clear of every pair that shares only template helpers."""
    top = data["pairs"][0]
    assert (top["a"], top["b"]) == ("fern", "gus")
    assert (top["files"][0]["a"], top["files"][0]["b"]) == ("controller.m", "controller.m")
    assert top["score"] > 0.8
    assert top["whole"]["score"] < 0.6          # the whole-submission figure: diluted by the trajectories
    assert top["score"] - data["pairs"][1]["score"] > 0.5
    for p in data["pairs"]:
        for f in p["files"]:
            assert Path(f["a"]).name not in HELPERS, (p["a"], p["b"], f)


def test_a_copied_controller_beside_different_trajectories_ranks_first_among_pairs_sharing_template_helpers(
        tmp_path, handed_in):
    # the instructor names no template: what more than half of this class of 5 shares is template code
    data, done = _run(tmp_path / "sim", handed_in)
    assert data["method"]["common_limit"] == 2 and data["common_kgrams"] > 0
    _assert_copy_first(data)
    assert done.stdout.splitlines()[0].split()[1:4] == ["fern", "/", "gus"]
    # the marked regions of gus's controller cover the code he copied, from the thrust to the end
    gus = (CLASS / "gus/controller.m").read_text()
    regions = data["pairs"][0]["files"][0]["regions_b"]
    copied = gus[gus.index("F = m * (g + acc_cmd(3));"):]
    code_lines = [line for line in copied.splitlines() if line.strip() and not line.lstrip().startswith("%")]
    assert len(code_lines) > 15
    for line in code_lines:
        start = gus.index(line, gus.index("F = m * (g + acc_cmd(3));"))
        assert any(s <= start and start + len(line) <= e for s, e in regions), line
    page = (tmp_path / "sim/index.html").read_text()
    assert "fern/controller.m and gus/controller.m" in page and page.count("<mark>") > 3


def test_a_course_older_template_named_as_starter_is_boilerplate(tmp_path, handed_in):
    common_off = ("--common", "100")
    declared, _ = _run(tmp_path / "declared", handed_in,
                       extra=("--starter", str(ROOT / "submissions/starter-matlab"), str(TEMPLATE), *common_off))
    assert declared["common_kgrams"] == 0
    _assert_copy_first(declared)
    # neither named nor common: the helpers are identical files, and their pairs come first
    undeclared, _ = _run(tmp_path / "undeclared", handed_in, extra=common_off)
    top = undeclared["pairs"][0]
    assert {top["a"], top["b"]} <= {"hana", "ivo", "jun"} and Path(top["files"][0]["a"]).name in HELPERS
    assert _pair(undeclared, "fern", "gus")["score"] > 0.8


def test_a_renamed_file_is_compared_with_the_file_it_was_copied_from(tmp_path):
    kai = tmp_path / "class/kai"
    kai.mkdir(parents=True)
    for name in ("controller.m", "circle.m", "diamond.m"):             # his own controller and trajectories ...
        shutil.copy(CLASS / "ivo" / name, kai / name)
    shutil.copy(CLASS / "fern/controller.m", kai / "controller_v2.m")  # ... and fern's, kept under a new name
    for name in ("fern", "hana"):
        shutil.copytree(CLASS / name, tmp_path / "class" / name)
    data, _ = _run(tmp_path / "sim", tmp_path / "class")
    top = data["pairs"][0]
    assert (top["a"], top["b"]) == ("fern", "kai")
    assert (top["files"][0]["a"], top["files"][0]["b"]) == ("controller.m", "controller_v2.m")
    assert top["files"][0]["share_a"] > 0.95
    assert all(f["b"] != "controller.m" or f["score"] < 0.3 for f in top["files"])


def test_unreadable_files_are_named_with_the_fix_and_the_rest_is_compared(tmp_path):
    mia = tmp_path / "class/mia"
    shutil.copytree(CLASS / "gus", mia)
    controller = (mia / "controller.m").read_text().replace("% gains for position", "% gains for position, réglés")
    (mia / "controller.m").write_bytes(controller.encode("cp1252"))   # saved by Matlab on Windows
    (mia / "live.m").write_bytes(b"PK\x03\x04\x00\x00binary live script")
    (mia / "lookup.m").write_text("table = [\n" + "1 2 3;\n" * 60_000 + "];\n")
    shutil.copytree(CLASS / "fern", tmp_path / "class/fern")
    data, done = _run(tmp_path / "sim", tmp_path / "class")
    assert "mia: controller.m: not UTF-8" in done.stderr and "save it as UTF-8" in done.stderr
    assert "mia: live.m: not compared: it is not text" in done.stderr
    assert f"mia: lookup.m: not compared: {(mia / 'lookup.m').stat().st_size:,} bytes" in done.stderr
    (mia_record,) = [s for s in data["submissions"] if s["name"] == "mia"]
    assert len(mia_record["notes"]) == 3 and {f["path"] for f in mia_record["files"]} == {
        "circle.m", "controller.m", "diamond.m"}
    assert _pair(data, "fern", "mia")["score"] > 0.8    # the replaced bytes sit in a comment: nothing changes
    assert "r\N{REPLACEMENT CHARACTER}gl" in (tmp_path / "sim/index.html").read_text()


def test_student_text_on_the_page_is_escaped(tmp_path):
    eve = tmp_path / "class/eve"
    shutil.copytree(CLASS / "gus", eve)
    hostile = "% </pre><script>alert(1)</script>\n" + (eve / "controller.m").read_text()
    (eve / "controller.m").write_text(hostile)
    (eve / "<img src=x onerror=alert(2)>.m").write_text((CLASS / "fern/controller.m").read_text())
    shutil.copytree(CLASS / "fern", tmp_path / "class/fern")
    _run(tmp_path / "sim", tmp_path / "class")
    page = (tmp_path / "sim/index.html").read_text()
    assert "<script>" not in page and "<img" not in page
    assert "&lt;/pre&gt;&lt;script&gt;alert(1)&lt;/script&gt;" in page
    assert "&lt;img src=x onerror=alert(2)&gt;.m" in page


@pytest.mark.parametrize("extra, message", [
    (("--starter", "no/such/template"), "--starter no/such/template: no such file or directory"),
    (("--common", "1"), "--common 1: must be 2 or more"),
])
def test_bad_options_are_usage_errors_that_say_what_to_change(tmp_path, extra, message):
    _, done = _run(tmp_path / "sim", CLASS, extra=extra, expect=2)
    assert message in done.stderr


def test_names_numbers_comments_and_layout_do_not_change_the_tokens_but_code_does():
    from grader.similarity.tokens import STRING, tokenise
    original = "way = [0 0 0; 1 0 0]';\nacc = s.acc_des + kp .* (s.pos_des - s.pos); % PD\n"
    disguised = ("pts = [0 0 0; 1 2.5 0]'; % corners\nacc_cmd = st.acc_des + ... feed-forward\n"
                 "    gain .* (st.pos_des - st.pos);\n")
    changed = original.replace("acc_des +", "acc_des -")
    kinds = tokenise(original, "matlab").kinds
    assert STRING not in kinds           # a transposed matrix row is no string
    assert tokenise(disguised, "matlab").kinds == kinds
    assert tokenise(changed, "matlab").kinds != kinds
    python = tokenise('def f(a):\n    """doc"""\n    return a * 2.0  # twice\n', "python")
    assert python.kinds == tokenise("def g(b):\n    return b * 3\n", "python").kinds
    assert python.kinds == ("def", "V", "(", "V", ")", ":", "return", "V", "*", "N")
