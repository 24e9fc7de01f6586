"""Submissions laid out for another course, or another version of this one: the course's
parameters file under its own name (nanoplus, or a course file's params_file), a gains file
under another name, an API file under another name, an API function with fewer inputs."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from grader.course import CourseError, load_course
from grader.grade.layout import fault_hint, inspect, params_file_hint

ROOT = Path(__file__).resolve().parents[1]

# a sister course's gains file, as a hurried student leaves it: the template's comments, the
# vehicle's fields, and the gains the controller reads
DRONE250X = """function params = drone250x()
% DRONE250X basic parameters for the 250x quadrotor
m = 0.5; % kg
g = 9.81;
I = [2.32e-3,0,0;0,2.32e-3,0;0,0,4e-3];
params.mass = m;
params.I    = I;
params.invI = inv(I);
params.grav = g;
params.arm_length = 0.086;
params.maxangle = 40*pi/180;
params.maxF = 2.5*m*g; params.minF = 0.05*m*g;
% gains
params.k = [10 4 10 4 15 6]; params.k_angle(1) = 300;
end
"""

CONTROLLER = """function [F, M, trpy, drpy] = controller(qd, t, qn, params)
kp = params.k(1:3)'; kd = params.k(4:6)';
acc = qd{qn}.acc_des + kd.*(qd{qn}.vel_des - qd{qn}.vel) + kp.*(qd{qn}.pos_des - qd{qn}.pos);
F = params.mass*(params.grav + acc(3));
M = [0;0;0];
trpy = [0 0 0 0]; drpy = [0 0 0 0];
end
"""


def _matlab(tmp_path, files: dict) -> Path:
    sub = tmp_path / "sub"
    sub.mkdir(parents=True)
    for name, text in {"controller.m": CONTROLLER, "circle.m": "function s = circle(t, qn)\ns = [];\nend\n",
                       "diamond.m": "function s = diamond(t, qn)\ns = [];\nend\n", **files}.items():
        (sub / name).write_text(text)
    return sub


def test_a_gains_file_under_another_name_is_found_and_named(tmp_path):
    layout = inspect(_matlab(tmp_path, {"drone250x.m": DRONE250X}))
    assert "nanoplus" not in layout.functions
    [(name, fields)] = layout.stray_params
    assert name == "drone250x.m" and {"k", "k_angle", "mass", "minF"} <= fields
    [note] = layout.notes
    assert "drone250x.m looks like a parameters file" in note and "nanoplus.m" in note
    octave = "controller.m line 2: structure has no member 'k', at t = 0.000 s"
    hinted = params_file_hint(layout, octave)
    assert hinted.startswith(octave)
    assert "drone250x.m sets params.k" in hinted and "rename drone250x.m to nanoplus.m" in hinted
    # a missing field the stray file does not set is not blamed on it
    assert params_file_hint(layout, "controller.m line 2: structure has no member 'gains'") .endswith("'gains'")


def test_the_course_names_its_parameters_file(tmp_path):
    layout = inspect(_matlab(tmp_path, {"drone250x.m": DRONE250X}), params_file="drone250x")
    assert layout.functions["nanoplus"] == "drone250x:drone250x"
    assert layout.stray_params == () and layout.notes == ()
    # and the other way round: nanoplus.m is the stray file of a drone250x course
    other = inspect(_matlab(tmp_path / "b", {"nanoplus.m": DRONE250X.replace("drone250x", "nanoplus")}),
                    params_file="drone250x")
    assert [n for n, _ in other.stray_params] == ["nanoplus.m"] and "drone250x.m" in other.notes[0]


def test_helpers_and_scripts_are_not_parameters_files(tmp_path):
    files = {"tj_from_line.m": "function [pos, vel, acc] = tj_from_line(a, b, T, t)\npos = a;\nvel = 0; acc = 0;\nend\n",
             "setup_gains.m": "% a script\nparams.mass = 0.176;\n",
             "quintic.m": "function c = quintic()\nc.mass_of_nothing = 1;\nend\n"}
    layout = inspect(_matlab(tmp_path, files))
    assert layout.stray_params == () and layout.notes == ()


def test_a_python_gains_module_under_another_name(tmp_path):
    sub = tmp_path / "py"
    sub.mkdir()
    (sub / "controller.py").write_text("def controller(qd, t, qn, params):\n    return 0, [0, 0, 0]\n")
    (sub / "circle.py").write_text("def circle(t, qn):\n    return {}\n")
    (sub / "diamond.py").write_text("def diamond(t, qn):\n    return {}\n")
    (sub / "drone250x.py").write_text("def drone250x():\n    return {'mass': 0.5, 'k': [1, 2]}\n")
    layout = inspect(sub)
    assert [n for n, _ in layout.stray_params] == ["drone250x.py"]
    hinted = params_file_hint(layout, "controller raised KeyError: 'k' (controller.py line 3) at t = 0.000 s")
    assert "drone250x.py sets params.k" in hinted and "nanoplus.py" in hinted
    assert inspect(sub, params_file="drone250x").functions["nanoplus"] == "drone250x:drone250x"


def test_a_course_file_names_the_parameters_file(tmp_path):
    (tmp_path / "public").mkdir()
    course = tmp_path / "course.yaml"
    course.write_text("name: CMSC 828T\nscenarios: public\nparams_file: drone250x\n")
    assert load_course(course).params_file == "drone250x"
    course.write_text("name: MEAM 620\nscenarios: public\n")
    assert load_course(course).params_file == "nanoplus"
    course.write_text("name: MEAM 620\nscenarios: public\nparams_file: drone250x.m\n")
    with pytest.raises(CourseError) as err:
        load_course(course)
    assert "course.yaml:3: params_file" in str(err.value) and "without .m" in str(err.value)


def test_the_commands_refuse_a_name_that_is_no_parameters_file(tmp_path):
    done = subprocess.run([sys.executable, "-m", "grader", "selftest", str(tmp_path), "--params-file", "controller"],
                          cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and "not a parameters file's name" in done.stderr
    assert "Traceback" not in done.stderr


def test_a_controller_with_another_courses_inputs_is_told_what_the_grader_calls(tmp_path):
    three = CONTROLLER.replace("controller(qd, t, qn, params)", "controller(qd,t,params)")
    layout = inspect(_matlab(tmp_path, {"controller.m": three,
                                        "circle.m": "function desired_state = circle(t)\ndesired_state = [];\nend\n"}))
    octave = "controller.m: controller: function called with too many inputs, at t = 0.000 s"
    hinted = fault_hint(layout, octave)
    assert hinted.startswith(octave)
    assert "controller.m declares controller(qd, t, params), 3 input(s)" in hinted
    assert "calls controller(qd, t, qn, params)" in hinted and "declare all 4" in hinted
    circle = fault_hint(layout, "circle.m: circle: function called with too many inputs, at t = 0.000 s")
    assert "circle.m declares circle(t), 1 input(s)" in circle and "circle(t, qn)" in circle
    # a function of the right inputs that fails otherwise is left as Octave said it
    assert fault_hint(inspect(_matlab(tmp_path / "ok", {})), octave) == octave


def test_a_controller_under_another_name_is_named(tmp_path):
    sub = _matlab(tmp_path, {"nonlinearcontroller.m": CONTROLLER.replace("= controller(", "= nonlinearcontroller(")})
    (sub / "controller.m").unlink()
    problem = inspect(sub).problems["controller"]
    assert problem.startswith("there is no controller.m")
    assert "nonlinearcontroller.m has that signature (nonlinearcontroller(qd, t, qn, params))" in problem
    assert "rename nonlinearcontroller.m to controller.m" in problem
    # a helper of another shape is not taken for the controller
    (sub / "nonlinearcontroller.m").write_text("function y = nonlinearcontroller(x)\ny = x;\nend\n")
    assert "has that signature" not in inspect(sub).problems["controller"]
