"""The forms of the student API that real submissions use, and where the grader finds them.

qd and params accept the four ways students read them; nanoplus's extra fields reach
params while its physical fields do not; the layout finds a function in another module
only when exactly one module defines it.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from grader.grade.layout import LayoutError, inspect, language_of
from reference.student_api import (StudentOutputError, command_from_student, make_params, make_qd,
                                   merge_student_params)
from reference.vehicle import nanoplus

STATE = [0.1, 0.2, 0.3, 1.0, 2.0, 3.0, 1.0, 0.0, 0.0, 0.0, 0.4, 0.5, 0.6]
EULER = [0.01, 0.02, 0.03]
DESIRED = [1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1, 0.7, 0.2]


def test_the_one_quadrotor_reads_four_ways():
    qd = make_qd(0.0, STATE, EULER, DESIRED)
    forms = [qd[0].pos, qd[0]["pos"], qd["pos"], qd.pos]
    for form in forms:
        assert form is forms[0]  # one array, not copies: writing through one shows in all
    assert qd.yaw_des == qd[0]["yaw_des"] == 0.7
    np.testing.assert_array_equal(qd["euler"], EULER)
    assert len(qd) == 1 and isinstance(qd, list)


def test_a_missing_field_says_which_fields_there_are():
    qd = make_qd(0.0, STATE, EULER, DESIRED)
    with pytest.raises(KeyError):
        qd["position"]
    with pytest.raises(AttributeError, match="position"):
        qd.position
    with pytest.raises(IndexError):
        qd[1]  # qn is 0: a hard-coded Matlab index is still an error, with Python's words


def test_params_have_the_course_names_and_attributes():
    params = make_params(nanoplus().student_params())
    assert params["grav"] == params["gravity"] == params.grav == 9.81
    assert params.I.shape == (3, 3) and params["invI"] @ params["I"] == pytest.approx(np.eye(3))


@pytest.mark.parametrize("ret", [
    (1.0, [0, 0, 0]), (1.0, np.zeros((3, 1))), (1.0, np.zeros((1, 3))), [1.0, (0, 0, 0)],
    (np.array([1.0]), np.zeros(3), [0, 0, 0, 0]), (1.0, np.zeros(3), [], [], "extra output"),
])
def test_controller_returns_of_two_or_more_outputs_are_accepted(ret):
    F, M = command_from_student(ret)
    assert F == 1.0 and M == [0.0, 0.0, 0.0]


def test_nanoplus_gains_join_params_and_physical_fields_keep_the_graders_values():
    params = make_params(nanoplus().student_params())
    extra = {"mass": 0.2, "grav": 9.81, "arm_length": 0.085, "Kp": [1, 2, 3], "I": np.eye(3),
             "maxangle": math.radians(85), 7: "not a name"}
    merged, differing = merge_student_params(params, extra)
    assert merged["mass"] == 0.176 and merged["Kp"] == [1, 2, 3]
    assert dict(differing) == {"mass": "0.2", "I": "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]",
                               "maxangle": "1.48353"}
    assert "Kp" not in params  # the grader's own params are not changed


def test_nanoplus_may_return_an_object_with_attributes():
    class P:
        pass
    obj = P()
    obj.Kd = 4.0
    merged, differing = merge_student_params(make_params(nanoplus().student_params()), obj)
    assert merged.Kd == 4.0 and differing == []


@pytest.mark.parametrize("bad", [None, [1, 2], "params", 3.0])
def test_a_nanoplus_that_returns_no_fields_is_refused(bad):
    with pytest.raises(StudentOutputError, match="expected a dict of parameters"):
        merge_student_params(make_params(nanoplus().student_params()), bad)


def _files(tmp_path, files: dict):
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    return tmp_path


def test_layout_takes_a_function_from_the_only_module_that_defines_it(tmp_path):
    sub = _files(tmp_path, {"controller.py": "def controller(qd, t, qn, params):\n    pass\n",
                            "trajectories.py": "import math\n\ndef circle(t, qn):\n    pass\n\n"
                                               "def diamond(t, qn):\n    pass\n",
                            "notes.py": "# def circle(t, qn) was the old one\n"
                                        "class X:\n    def circle(self):\n        pass\n"})
    layout = inspect(sub)
    assert layout.language == "python"
    assert layout.functions == {"controller": "controller:controller", "circle": "trajectories:circle",
                                "diamond": "trajectories:diamond"}
    assert layout.problems == {}
    assert len(layout.notes) == 2 and "trajectories.py" in layout.notes[0]


def test_layout_names_every_module_when_several_define_it(tmp_path):
    sub = _files(tmp_path, {"controller.py": "def controller(qd, t, qn, params): pass\n",
                            "a.py": "def circle(t, qn): pass\n", "b.py": "def circle (t, qn): pass\n",
                            "circle_old.txt": "def diamond(t, qn): pass\n"})
    layout = inspect(sub)
    assert "a.py, b.py" in layout.problems["circle"]
    assert "no file of the submission defines diamond()" in layout.problems["diamond"]
    assert "nanoplus" not in layout.problems  # optional


def test_own_file_wins_even_when_another_module_defines_it_too(tmp_path):
    sub = _files(tmp_path, {"controller.py": "", "circle.py": "x = 1\n", "t.py": "def circle(t, qn): pass\n"})
    assert inspect(sub).functions["circle"] == "circle:circle"  # missing_function is the sandbox's to say


def test_both_languages_in_one_directory_is_refused_naming_both(tmp_path):
    sub = _files(tmp_path, {"controller.py": "", "controller.m": ""})
    with pytest.raises(LayoutError, match=r"both controller\.py and controller\.m"):
        language_of(sub)


def test_a_directory_without_sources_says_what_a_submission_is(tmp_path):
    sub = _files(tmp_path, {"README.txt": "my report", "plot.png": ""})
    with pytest.raises(LayoutError, match=r"neither a Python nor a Matlab submission \(it holds README\.txt, "
                                          r"plot\.png\).*controller\.py, circle\.py and diamond\.py"):
        language_of(sub)
