"""A Matlab submission's files read as Matlab reads them (grader/grade/layout.py,
grader/grade/matlab_files.py), and the sentences for files that cannot be graded."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from grader.grade.layout import LayoutError, api_files_missing, has_controller, inspect, language_of
from grader.grade.matlab_files import read_m_file

ROOT = Path(__file__).resolve().parents[1]


def _dir(tmp_path: Path, files: dict) -> Path:
    sub = tmp_path / "sub"
    sub.mkdir()
    for name, data in files.items():
        (sub / name).write_bytes(data if isinstance(data, bytes) else data.encode())
    return sub


@pytest.mark.parametrize("text, kind, name", [
    ("function desired_state = circle(t, qn)\n", "function", "circle"),
    ("%% a comment\n% more\n\n  function [F, M, trpy, drpy] = controller(qd, t, qn, params)", "function", "controller"),
    ("%{\nfunction wrong = inside_a_block_comment()\n%}\nfunction y = circle5(t, qn)\n", "function", "circle5"),
    ("function [F, ...\n  M] = controller(qd, t, qn, params)\n", "function", "controller"),
    ("# Octave comment\nfunction nanoplus\n", "function", "nanoplus"),
    ("function circle(t, qn) % no outputs\n", "function", "circle"),
    ("T = 10;\nfunction y = local(x)\ny = x;\nend\n", "script", ""),
    ("1;\nfunction y = f()\nend\n", "script", ""),
    ("   \n% only comments\n%{\nblock\n%}\n", "empty", ""),
    ("", "empty", ""),
    ("function y = f(x) % v\xe9locit\xe9 (Latin-1)\n".encode("latin-1"), "function", "f"),
])
def test_read_m_file_tells_functions_scripts_and_empty_files(tmp_path, text, kind, name):
    path = tmp_path / "f.m"
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    found = read_m_file(path)
    assert (found.kind, found.name) == (kind, name)


@pytest.mark.parametrize("data, what", [
    (b"PK\x03\x04rest of a zip", "a zip archive"),
    (b"%PDF-1.7\n...", "a PDF document"),
    (b"MATLAB 5.0 MAT-file, Platform: GLNXA64", "a MAT data file"),
    (b"\x7fELF\x02\x01\x01", "a compiled program"),
    (b"function y = f(x)\n\x00\x00\x00", "binary data"),
])
def test_read_m_file_tells_what_a_binary_file_looks_like(tmp_path, data, what):
    path = tmp_path / "f.m"
    path.write_bytes(data)
    found = read_m_file(path)
    assert found.kind == "binary" and found.what.startswith(what)


def test_a_matlab_submission_is_called_by_file_names_with_notes_and_problems(tmp_path):
    sub = _dir(tmp_path, {
        "controller.m": "function [F, M] = controller(qd, t, qn, params)\nF = 0; M = [0;0;0];\nend\n",
        "circle.m": "function d = circle_v2(t, qn)\nend\n",
        "diamond.m": "% forgot the function line\nd.pos = [0 0 0];\n",
        "nanoplus.m": "function p = params_for_me()\np.k = 1;\n",
        "helper.m": "x = 1;\n",  # a helper script: fine, it is not called by the grader
    })
    layout = inspect(sub)
    assert layout.language == "matlab"
    assert layout.functions == {"controller": "controller:controller", "circle": "circle:circle",
                                "nanoplus": "nanoplus:nanoplus"}
    assert layout.notes == (
        "circle.m defines function circle_v2; Matlab, and the grader, call it by its file name, circle "
        "(rename the function to circle to match)",
        "nanoplus.m defines function params_for_me; Matlab, and the grader, call it by its file name, nanoplus "
        "(rename the function to nanoplus to match)")
    assert layout.problems == {"diamond": "diamond.m is a script, not a function, so the grader cannot call it "
                                          "with arguments: make its first line function desired_state = "
                                          "diamond(t, qn)"}
    assert layout.fault(["controller"]) is None
    assert layout.fault(["controller", "diamond"])[0] == "missing_function"


def test_an_unusable_nanoplus_fails_every_scenario(tmp_path):
    sub = _dir(tmp_path, {"controller.m": "function [F, M] = controller(qd, t, qn, params)\nend\n",
                          "nanoplus.m": b"PK\x03\x04 a live script"})
    verdict, sentence = inspect(sub).fault(["controller"])
    assert verdict == "import_error" and sentence.startswith("nanoplus.m is not a text file")


def test_a_missing_matlab_file_says_which_first_line_to_write(tmp_path):
    sub = _dir(tmp_path, {"controller.m": "function [F, M] = controller(qd, t, qn, params)\nend\n"})
    layout = inspect(sub)
    assert layout.problems["circle"] == "there is no circle.m: add circle.m, starting with the line " \
                                        "function desired_state = circle(t, qn)"
    assert "nanoplus" not in layout.problems  # optional
    assert api_files_missing(sub) == ["circle.m", "diamond.m"] and has_controller(sub)


@pytest.mark.parametrize("files, words", [
    ({"builtin.m": "function varargout = builtin(varargin)\nend\n"}, "builtin.m replaces Octave's builtin()"),
    ({"PKG_ADD": "disp(1)\n"}, "PKG_ADD is run by Octave itself"),
    ({"fast.mexa64": b"\x7fELF"}, "fast.mexa64 is compiled code, which the grader does not run"),
    ({"lib/fast.oct": b"\x7fELF"}, "lib/fast.oct is compiled code"),
    ({"@double/plus.m": "function c = plus(a, b)\nend\n"}, "@double/ overloads Octave's built-in class double"),
])
def test_files_that_would_run_before_the_bootstrap_make_no_submission(tmp_path, files, words):
    sub = _dir(tmp_path, {"controller.m": "function [F, M] = controller(qd, t, qn, params)\nend\n"})
    for name, data in files.items():
        (sub / name).parent.mkdir(parents=True, exist_ok=True)
        (sub / name).write_bytes(data if isinstance(data, bytes) else data.encode())
    with pytest.raises(LayoutError) as err:
        inspect(sub)
    assert words in str(err.value)


def test_live_scripts_and_pcode_alone_are_told_how_to_save_plain_files(tmp_path):
    sub = _dir(tmp_path, {"controller.mlx": b"PK\x03\x04", "circle.p": b"v01.00"})
    with pytest.raises(LayoutError) as err:
        language_of(sub)
    text = str(err.value)
    assert "neither a Python nor a Matlab submission" in text
    assert "controller.mlx is a Live Script, which Octave cannot run: in Matlab, save it as a plain .m file" in text
    assert "circle.p is p-code, which only Matlab can read: submit the .m source" in text


def _grader(*args, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "grader", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=300)


def test_selftest_names_both_controllers_of_a_mixed_directory_without_a_traceback(tmp_path):
    sub = _dir(tmp_path, {"controller.py": "def controller(qd, t, qn, params):\n    return 0, [0, 0, 0]\n",
                          "controller.m": "function [F, M] = controller(qd, t, qn, params)\nend\n"})
    done = _grader("selftest", str(sub), "--out", str(tmp_path / "out"))
    assert done.returncode == 2
    assert "holds both controller.py and controller.m" in done.stderr and "Traceback" not in done.stderr


def test_selftest_of_a_submission_shipping_builtin_m_says_what_to_rename(tmp_path):
    """Not a usage error: in a class or a queue one such submission must not stop the rest,
    so every scenario gets invalid_submission with the sentence (exit 1, the student's)."""
    sub = _dir(tmp_path, {"controller.m": "function [F, M] = controller(qd, t, qn, params)\nend\n",
                          "builtin.m": "function varargout = builtin(varargin)\nend\n"})
    done = _grader("selftest", str(sub), "--out", str(tmp_path / "out"))
    assert done.returncode == 1, done.stdout + done.stderr
    results = json.loads((tmp_path / "out" / sub.name / "results.json").read_text())
    assert {s["verdict"] for s in results["scenarios"]} == {"invalid_submission"}
    assert "builtin.m replaces Octave's builtin(), which the grader itself calls: rename or remove it" in done.stdout
    assert "Traceback" not in done.stderr
