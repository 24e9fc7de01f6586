"""A controller that returns garbage ends the run with a status and a sentence, never a traceback.

Each bad controller behaves well until t = 0.1 s, then misbehaves; the run must
stop at that tick with the verdict word, and the message must name the time
and the offending value.
"""
import collections
import math

import numpy as np
import pytest

from reference import nanoplus, simulate

BAD_FROM_S = 0.1


class FloatRaises:
    def __float__(self):
        raise ZeroDivisionError("no float for you")

    def __repr__(self):
        return "FloatRaises()"


class ReprRaises:
    def __float__(self):
        raise RuntimeError("nope")

    def __repr__(self):
        raise RuntimeError("nope")


class LenRaises(list):
    def __len__(self):
        raise RuntimeError("no len")


def boom():
    raise KeyError("pos_des")


BAD = {
    # name: (returns at the bad tick, status, text the message must contain)
    "moment of two": (lambda: (1.0, [0.0, 0.0]), "invalid_output", "(2,)"),
    "moment 2x2": (lambda: (1.0, np.zeros((2, 2))), "invalid_output", "(2, 2)"),
    "a string": (lambda: "hover please", "invalid_output", "'hover please'"),
    "None": (lambda: None, "invalid_output", "None"),
    "moment None": (lambda: (1.7, None), "invalid_output", "None"),
    "one value": (lambda: (1.7,), "invalid_output", "(1.7,)"),
    "string thrust": (lambda: ("1.7", [0, 0, 0]), "invalid_output", "'1.7'"),
    "NaN thrust": (lambda: (float("nan"), [0, 0, 0]), "nan_command", "nan"),
    "inf moment": (lambda: (1.7, [0, -math.inf, 0]), "nan_command", "-inf"),
    "numpy NaN": (lambda: (np.float64("nan"), np.zeros(3)), "nan_command", "nan"),
    "raises": (boom, "runtime_error", "KeyError"),
    "float raises": (lambda: (FloatRaises(), [0, 0, 0]), "invalid_output", "FloatRaises()"),
    "repr raises": (lambda: (1.7, [ReprRaises(), 0, 0]), "invalid_output", "a list object"),
    "int beyond float": (lambda: (10 ** 400, [0, 0, 0]), "invalid_output", "1000000"),
    "list subclass raises": (lambda: LenRaises([1.7, [0, 0, 0]]), "invalid_output", "LenRaises"),
}


def stay(t, qn):
    return {"pos": [0, 0, 0], "vel": [0, 0, 0], "acc": [0, 0, 0], "yaw": 0.0, "yawdot": 0.0}


def turns_bad(bad):
    def controller(qd, t, qn, params):
        if t >= BAD_FROM_S - 1e-9:
            return bad()
        return params["mass"] * params["gravity"], [0.0, 0.0, 0.0]
    return controller


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_command_ends_the_run_with_a_sentence(name):
    bad, status, shown = BAD[name]
    res = simulate(turns_bad(bad), stay, nanoplus(), t_final=1.0, min_time=10.0)
    assert res.exit_status == status, res.message
    assert "t = 0.100 s" in res.message
    assert shown in res.message
    assert res.message.startswith("controller ")
    # The good ticks before the fault are kept: 0, 2, ..., 98 ms.
    assert len(res.time) == 50 and res.time[-1] == pytest.approx(0.098)
    assert res.completion_time is None


def test_a_named_tuple_is_a_fine_answer():
    Command = collections.namedtuple("Command", "F M")
    p = nanoplus()
    res = simulate(turns_bad(lambda: Command(p.weight, [0.0, 0.0, 0.0])), stay, p, t_final=0.2,
                   min_time=10.0)
    assert res.exit_status == "timeout"
    np.testing.assert_allclose(res.commanded_thrust, p.weight)


def test_runtime_error_keeps_the_traceback_as_detail():
    res = simulate(turns_bad(boom), stay, nanoplus(), t_final=1.0, min_time=10.0)
    assert "boom" in res.fault_detail and "KeyError" in res.fault_detail


def test_a_bad_trajectory_is_reported_too():
    def bad_traj(t, qn):
        if t == math.inf:
            return {"pos": [0, 0, 0], "vel": [0, 0, 0], "acc": [float("nan"), 0, 0]}
        return stay(t, qn)

    res = simulate(turns_bad(lambda: (0, [0, 0, 0])), bad_traj, nanoplus(), t_final=1.0)
    assert res.exit_status in ("invalid_output", "nan_command")
    assert "t = inf" in res.message and "nan" in res.message
    assert len(res.time) == 0


def test_an_absurd_but_finite_command_just_saturates():
    res = simulate(turns_bad(lambda: (1e308, [1e308, -1e308, 1e308])), stay, nanoplus(),
                   t_final=0.2, min_time=10.0, fly_away_m=1e6, max_speed=1e6, max_spin=1e6)
    assert res.exit_status == "timeout"
    assert np.isfinite(res.pos).all() and np.isfinite(res.rotor_speeds).all()
    assert (res.saturated[res.time >= BAD_FROM_S] == 4).all()


def test_a_trajectory_dict_subclass_that_raises_is_reported():
    class Hostile(dict):
        def __getitem__(self, key):
            raise RuntimeError("no")

        def __contains__(self, key):
            raise RuntimeError("no")

        def keys(self):
            raise RuntimeError("no")

        def __iter__(self):
            raise RuntimeError("no")

    def traj(t, qn):
        return Hostile(pos=[0, 0, 0], vel=[0, 0, 0], acc=[0, 0, 0])

    res = simulate(turns_bad(lambda: (0, [0, 0, 0])), traj, nanoplus(), t_final=1.0)
    assert res.exit_status == "invalid_output"
    assert "Hostile" in res.message and "t = 0.000 s" in res.message
