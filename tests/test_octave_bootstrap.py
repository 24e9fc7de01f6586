"""The Octave child's bootstrap (grader/sandbox/octave/): what it sends, what the student's
Matlab functions receive, and what comes back, through the real sandbox.

Each test writes a small Matlab submission whose functions turn what they received into
numbers the test can check (a thrust that is a params field, a moment that is qd's euler),
so a field put in the wrong place, a wrong row of I or a lost Inf shows as a wrong number.
"""
from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from grader.sandbox import Limits, Sandbox, probe_isolation, strict_possible
from grader.sandbox import protocol as P
from grader.sandbox.policy import octave_cli
from reference.pilot import PilotFault
from reference.student_api import value_text
from reference.vehicle import nanoplus

OCTAVE_DIR = Path(__file__).resolve().parents[1] / "grader" / "sandbox" / "octave"

needs_octave = pytest.mark.skipif(octave_cli() is None or not strict_possible(probe_isolation()),
                                  reason="GNU Octave or a strict sandbox is missing here")


def test_the_octave_constants_are_protocol_py_s():
    text = (OCTAVE_DIR / "private" / "quadgrader_protocol.m").read_text()
    found = dict(re.findall(r"^P\.(\w+) = ([-\d.e]+);", text, re.M))
    assert len(found) > 30
    for name, value in found.items():
        assert float(value) == float(getattr(P, name)), name


def _submission(tmp_path: Path, files: dict) -> Path:
    sub = tmp_path / "sub"
    sub.mkdir()
    for name, text in files.items():
        (sub / name).write_text(text)
    return sub


def _pilot(box, trajectory=None, nanoplus_module=None, params=None):
    return box.pilot("controller", trajectory, nanoplus_module=nanoplus_module,
                     params=params or nanoplus().student_params(), language="matlab")


STATE = np.array([0.1, -0.2, 0.3,  1.5, -2.5, 3.5,  0.98, 0.1, -0.1, 0.1,  0.4, -0.5, 0.6])
EULER = np.array([0.11, -0.22, 0.33])
DESIRED = np.array([1.0, 2.0, 3.0,  4.0, 5.0, 6.0,  7.0, 8.0, 9.0,  0.25, -0.75])


@needs_octave
def test_qd_is_the_courses_cell_of_column_vectors(tmp_path):
    # the controller answers with numbers read from qd, t and qn: every field in its place
    sub = _submission(tmp_path, {"controller.m": """
function [F, M] = controller(qd, t, qn, params)
s = qd{qn};
assert(iscell(qd) && numel(qd) == 1 && qn == 1);
assert(all([size(s.pos), size(s.vel), size(s.euler), size(s.omega), size(s.pos_des)] == [3 1 3 1 3 1 3 1 3 1]));
code = [s.pos; s.vel; s.euler; s.omega; s.pos_des; s.vel_des; s.acc_des; s.yaw_des; s.yawdot_des; s.quat];
F = t + 1000 * qn;
M = [code' * (1:numel(code))'; s.euler(3); numel(code)];
end
"""})
    with Sandbox(sub, Limits()) as box:
        pilot = _pilot(box)
        F, M, desired = pilot.tick(0.125, STATE, EULER, DESIRED)
    code = np.concatenate([STATE[0:3], STATE[3:6], EULER, STATE[10:13], DESIRED, STATE[6:10]])
    assert F == 1000.125
    assert M[2] == len(code) == 27
    assert M[1] == EULER[2]
    assert M[0] == pytest.approx(code @ np.arange(1, 28), rel=1e-15)
    np.testing.assert_array_equal(desired, DESIRED)


@needs_octave
def test_params_carry_the_vehicle_under_the_courses_names(tmp_path):
    vehicle = nanoplus({"mass": 0.2, "arm_length": 0.09})
    sub = _submission(tmp_path, {"controller.m": """
function [F, M] = controller(qd, t, qn, params)
names = {'mass', 'grav', 'I', 'invI', 'arm_length', 'maxangle', 'maxF', 'minF', 'gravity', 'kF', 'kM', ...
         'km', 'gamma', 'rotor_speed_min', 'rotor_speed_max'};
assert(all(isfield(params, names)));
F = params.mass * params.grav;
M = [params.I(1, 3) * 1e6; params.invI(3, 1); params.rotor_speed_max + params.arm_length + params.km];
end
"""})
    with Sandbox(sub, Limits()) as box:
        F, M, _ = _pilot(box, params=vehicle.student_params()).tick(0.0, STATE, EULER, DESIRED)
    assert F == vehicle.mass * vehicle.gravity
    assert M[0] == pytest.approx(2.55)             # I's off-diagonal term, row 1 column 3
    assert M[1] == vehicle.invI[2, 0]
    assert M[2] == vehicle.rotor_speed_max + 0.09 + 20.0


@needs_octave
def test_a_student_trajectory_answers_samples_ticks_and_the_stop(tmp_path):
    sub = _submission(tmp_path, {
        "controller.m": "function [F, M] = controller(qd, t, qn, params)\nF = qd{qn}.yaw_des; M = qd{qn}.acc_des';\nend\n",
        "circle.m": """
function desired_state = circle(t, qn)
% rows on purpose; yawdot left out (the grader takes 0)
desired_state.pos = [min(t, 10), 2 * min(t, 10), isinf(t)];
desired_state.vel = [1 2 3];
desired_state.acc = [4; 5; 6];
desired_state.yaw = min(t, 99);
end
"""})
    with Sandbox(sub, Limits()) as box:
        pilot = _pilot(box, trajectory="circle")
        start, stop = pilot.endpoints()
        F, M, desired = pilot.tick(0.5, STATE, EULER, None)
    np.testing.assert_array_equal(start, [0, 0, 0, 1, 2, 3, 4, 5, 6, 0, 0])
    assert list(stop[:3]) == [10.0, 20.0, 1.0] and stop[9] == 99.0  # t = Inf reached circle.m as Inf
    np.testing.assert_array_equal(desired, [0.5, 1.0, 0, 1, 2, 3, 4, 5, 6, 0.5, 0])
    assert F == 0.5 and list(M) == [4.0, 5.0, 6.0]


@needs_octave
def test_nanoplus_merges_gains_and_reports_physical_fields_as_python_writes_them(tmp_path):
    values = {"arm_length": 0.086, "maxangle": 85 * math.pi / 180,
              "I": [[2.5e-4, 0, 2.55e-6], [0, 2.32e-4, 0], [2.55e-6, 0, 3.738e-4]], "mass": 0.176}
    sub = _submission(tmp_path, {
        "nanoplus.m": """
function params = nanoplus()
params.arm_length = 0.086;
params.maxangle = 85*pi/180;
params.I = [2.5e-4, 0, 2.55e-6; 0, 2.32e-4, 0; 2.55e-6, 0, 3.738e-4];
params.mass = 0.176;          % the grader's own value: no note
params.grav = 'nine point eight one';
params.Kp = [7 8 9];
end
""",
        "controller.m": "function [F, M] = controller(qd, t, qn, params)\nF = params.arm_length; M = params.Kp;\nend\n"})
    with Sandbox(sub, Limits()) as box:
        pilot = _pilot(box, nanoplus_module="nanoplus")
        F, M, _ = pilot.tick(0.0, STATE, EULER, DESIRED)
        noted = dict(pilot.param_notes())
    assert F == 0.085 and list(M) == [7.0, 8.0, 9.0]  # the grader's arm length; the student's gains
    assert set(noted) == {"arm_length", "maxangle", "I", "grav"}
    for name in ("arm_length", "maxangle", "I"):
        assert noted[name] == value_text(values[name])  # the same text as a Python nanoplus gets
    assert noted["grav"] == "'nine point eight one'"


@needs_octave
def test_display_calls_do_nothing_and_are_noted_once(tmp_path):
    sub = _submission(tmp_path, {"controller.m": """
function [F, M] = controller(qd, t, qn, params)
h = figure; hold on; plot3(1, 2, 3); drawnow; pause(0.5);
F = 1; M = [0 0 0];
end
"""})
    with Sandbox(sub, Limits()) as box:
        pilot = _pilot(box)
        for k in range(3):
            pilot.tick(0.002 * k, STATE, EULER, DESIRED)
        notes = pilot.notes({"display", "pause"})
    assert notes == [("display", "figure"), ("display", "hold"), ("display", "plot3"), ("display", "drawnow"),
                     ("pause", "pause")]
    assert box.record["calls"] == 3


@needs_octave
def test_one_frame_in_gets_one_reply_without_waiting_for_more(tmp_path):
    # the child reads exactly a frame from the pipe and flushes its reply: each call is
    # answered while the grader sends nothing else
    sub = _submission(tmp_path, {"controller.m": "function [F, M] = controller(qd, t, qn, params)\nF = t; M = [1; 2; 3];\nend\n"})
    with Sandbox(sub, Limits(controller_call_s=2.0)) as box:
        pilot = _pilot(box)
        pilot._ensure_ready()
        for k in range(50):
            rkind, _, values, elapsed = box.child.call(P.TICK, [k * 0.01, 1.0, *STATE, *EULER, *DESIRED], 2.0)
            assert rkind == P.REPLY and values[0] == k * 0.01
            assert elapsed < 1.0


@needs_octave
@pytest.mark.parametrize("body, status, message", [
    ("F = [1 2]; M = [0 0 0];", "invalid_output", r"^controller returned thrust F with 2 elements \(expected 1\)"),
    ("F = 1; M = eye(3);", "invalid_output", r"^controller returned moment M with 9 elements \(expected 3\)"),
    ("F = 1; M = {0, 0, 0};", "invalid_output", r"^controller returned moment M that is not 3 number"),
    ("F = sqrt(-1); M = [0 0 0];", "invalid_output", r"^controller returned thrust F with complex values"),
    ("F = 1; M = [0 Inf 0];", "nan_command", r"^controller returned moment M containing Inf, at t = 0\.000 s$"),
    ("F = int8(3); M = single([1 2 3]);", "complete", None),
])
def test_what_a_controller_returns_is_checked_field_by_field(tmp_path, body, status, message):
    sub = _submission(tmp_path, {"controller.m": f"function [F, M] = controller(qd, t, qn, params)\n{body}\nend\n"})
    with Sandbox(sub, Limits()) as box:
        pilot = _pilot(box)
        if status == "complete":
            F, M, _ = pilot.tick(0.0, STATE, EULER, DESIRED)
            assert F == 3.0 and list(M) == [1.0, 2.0, 3.0]
            return
        with pytest.raises(PilotFault) as fault:
            pilot.tick(0.0, STATE, EULER, DESIRED)
    assert fault.value.status == status
    assert re.search(message, fault.value.message), fault.value.message


@needs_octave
def test_an_error_quotes_octave_the_file_the_line_and_shows_the_report(tmp_path):
    sub = _submission(tmp_path, {
        "controller.m": "function [F, M] = controller(qd, t, qn, params)\n% calls a helper\n[F, M] = helper(t);\nend\n",
        "helper.m": "function [F, M] = helper(t)\nv = [1 2 3];\nF = v(4);\nM = [0 0 0];\nend\n"})
    with Sandbox(sub, Limits()) as box:
        with pytest.raises(PilotFault) as fault:
            _pilot(box).tick(0.25, STATE, EULER, DESIRED)
    assert fault.value.status == "runtime_error"
    assert fault.value.message == ("helper.m line 3 (called by controller): index (4): out of bound; value 4 out "
                                   "of bound 3, at t = 0.250 s") or re.fullmatch(
        r"helper\.m line 3 \(called by controller\): v\(4\): out of bound 3 \(dimensions are 1x3\), at t = 0\.250 s",
        fault.value.message), fault.value.message
    # the report on stderr, as Octave prints it, with the calls inside the submission
    assert "error: called from\n    helper at line 3" in box.stderr
    assert "controller at line 3" in box.stderr and "bootstrap" not in box.stderr


def test_the_loops_builtin_twin_calls_none_of_octaves_functions_directly():
    from grader.sandbox.octave_files import DIRECT_CALLS, builtin_twin
    serve = (OCTAVE_DIR / "private" / "serve.m").read_text()
    twin = builtin_twin(serve)
    code = [line.split("%")[0] for line in twin.splitlines()]
    for name in DIRECT_CALLS:
        assert any(re.search(rf"(?<![\w'.]){name}\(", line.split("%")[0]) for line in serve.splitlines()), name
        assert not any(re.search(rf"(?<![\w'.]){name}\(", line) for line in code), name
        assert f"builtin('{name}', " in twin
    assert twin.startswith("function serve_builtin(") and twin.count("function serve(") == 0
    # the bootstrap checks exactly these names before it chooses the direct loop
    boot = (OCTAVE_DIR / "bootstrap.m").read_text()
    checked = re.search(r"for name = \{([^}]*)\}", boot).group(1)
    assert sorted(n.strip(" '") for n in checked.split(",")) == sorted(DIRECT_CALLS)


@needs_octave
def test_random_numbers_are_the_same_every_run(tmp_path):
    sub = _submission(tmp_path, {"controller.m": "function [F, M] = controller(qd, t, qn, params)\n"
                                                "F = rand(); M = randn(3, 1);\nend\n"})
    got = []
    for _ in range(2):
        with Sandbox(sub, Limits()) as box:
            F, M, _ = _pilot(box).tick(0.0, STATE, EULER, DESIRED)
        got.append((F, *M))
    assert got[0] == got[1] and 0 < got[0][0] < 1
