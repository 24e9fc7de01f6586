"""The flightsim form's interface: what a submission's SE3Control and WaypointTraj receive and return.

This module stands alone (standard library and numpy only) because the sandboxed
child loads it as a single file beside student_api.py, without the rest of quadgrader.

The course's Python simulator (flightsim, 2020 on) and RotorPy call two classes:

    SE3Control(quad_params) once per flight; then update(t, state, flat_output) each tick ->
        a dict with cmd_motor_speeds (4, rad/s: what flies), and optionally cmd_thrust (N),
        cmd_moment (3, N m), cmd_q (4, desired attitude i, j, k, w)
    WaypointTraj(points) once per flight, points (N, 3), m; then update(t) ->
        a dict with x (3, m), x_dot (3, m/s), x_ddot (3, m/s^2), x_dddot, x_ddddot and yaw (rad),
        yaw_dot (rad/s); it must accept t = inf (the end point)

state: x (3, m), v (3, m/s), q (4, the attitude i, j, k, w), w (3, body rates, rad/s).
Each returned value is flattened, as the course's simulator of 2024 does: a (3, 1) column,
a list or a (1, 3) row all count as 3 numbers.

Layouts shared with the sandbox's frames (student_api): state (13,) pos, vel, quat w x y z,
omega; desired (11,) pos, vel, acc, yaw, yawdot.
"""
from __future__ import annotations

import math

import numpy as np

CONTROLLER_CLASS, CONTROLLER_FILE = "SE3Control", "se3_control"
TRAJECTORY_CLASS, TRAJECTORY_FILE = "WaypointTraj", "waypoint_traj"
COMMAND_KEYS = ("cmd_motor_speeds", "cmd_thrust", "cmd_moment", "cmd_q")
FLAT_KEYS = ("x", "x_dot", "x_ddot", "x_dddot", "x_ddddot", "yaw", "yaw_dot")
# what the grader needs of a flat output; the others are the controller's own business and
# are zeros when a trajectory leaves them out
FLAT_REQUIRED = ("x", "x_dot", "x_ddot")


class FlightsimOutputError(Exception):
    """An update() returned something unusable.

    key: the dict key at fault ("" for the value itself); problem: "not_dict", "missing",
    "shape" or "not_numbers"; non_finite: a NaN or inf (value holds it).
    """

    def __init__(self, message: str, key: str = "", problem: str = "", non_finite: bool = False,
                 value: float = math.nan):
        super().__init__(message)
        self.key, self.problem, self.non_finite, self.value = key, problem, non_finite, value


def quad_params(params: dict) -> dict:
    """The quad_params dict SE3Control(quad_params) receives, from the grader's vehicle.

    params: student_params() of reference.vehicle (mass kg, gravity, I (3x3) kg m^2, arm_length m,
    kF N/(rad/s)^2, kM N m/(rad/s)^2, km 1/s, rotor_speed_min/max rad/s). The course's names
    (mass, Ixx, Iyy, Izz, arm_length, rotor_speed_min, rotor_speed_max, k_thrust, k_drag) and
    RotorPy's for the same quantities (Ixy, Ixz, Iyz, num_rotors, rotor_pos, rotor_directions,
    k_eta, k_m, tau_m, and its aerodynamic coefficients, zero: the model has no drag).
    """
    inertia = np.array(params["I"], dtype=float)
    L = float(params["arm_length"])
    km = float(params["km"])
    return {
        "mass": float(params["mass"]), "g": float(params["gravity"]),
        "Ixx": float(inertia[0, 0]), "Iyy": float(inertia[1, 1]), "Izz": float(inertia[2, 2]),
        "Ixy": float(inertia[0, 1]), "Ixz": float(inertia[0, 2]), "Iyz": float(inertia[1, 2]),
        "arm_length": L,
        "rotor_speed_min": float(params["rotor_speed_min"]), "rotor_speed_max": float(params["rotor_speed_max"]),
        "k_thrust": float(params["kF"]), "k_drag": float(params["kM"]),
        # RotorPy: rotor 1 on +x, 2 on +y, 3 on -x, 4 on -y; 1 and 3 react with +k_m w^2 about z
        "num_rotors": 4,
        "rotor_pos": {"r1": np.array([L, 0.0, 0.0]), "r2": np.array([0.0, L, 0.0]),
                      "r3": np.array([-L, 0.0, 0.0]), "r4": np.array([0.0, -L, 0.0])},
        "rotor_directions": np.array([1, -1, 1, -1]),
        "rI": np.zeros(3),
        "k_eta": float(params["kF"]), "k_m": float(params["kM"]),
        "tau_m": 0.0 if not math.isfinite(km) else 1.0 / km,
        "c_Dx": 0.0, "c_Dy": 0.0, "c_Dz": 0.0, "k_d": 0.0, "k_z": 0.0, "k_h": 0.0, "k_flap": 0.0,
        "rotor_radius": 0.0, "motor_noise_std": 0.0,
    }


def state_dict(state) -> dict:
    """The state dict update() receives from the 13-float state (quaternion reordered to i, j, k, w)."""
    s = [float(v) for v in state[:13]]
    return {"x": np.array(s[0:3]), "v": np.array(s[3:6]),
            "q": np.array([s[7], s[8], s[9], s[6]]), "w": np.array(s[10:13])}


def flat_from_desired(desired) -> dict:
    """A flat output from the grader's desired state (11,): higher derivatives zero."""
    d = [float(v) for v in desired[:11]]
    return {"x": np.array(d[0:3]), "x_dot": np.array(d[3:6]), "x_ddot": np.array(d[6:9]),
            "x_dddot": np.zeros(3), "x_ddddot": np.zeros(3), "yaw": d[9], "yaw_dot": d[10]}


def _describe(value) -> str:
    try:
        text = repr(value)
    except Exception:  # noqa: BLE001 - a student's __repr__ may raise
        text = f"a {type(value).__name__} object"
    return text if len(text) <= 60 else text[:57] + "..."


def _flat_numbers(value, size: int, key: str) -> np.ndarray:
    """value flattened to size float64 numbers, all finite; FlightsimOutputError naming key otherwise."""
    if isinstance(value, (str, bytes)) or value is None:
        raise FlightsimOutputError(f"{key} is {_describe(value)}, not {size} numbers", key, "not_numbers")
    try:
        arr = np.asarray(value, dtype=np.float64).ravel()
    except Exception:  # noqa: BLE001 - converting runs the student's __float__, which may raise anything
        raise FlightsimOutputError(f"{key} is {_describe(value)}, not {size} numbers", key, "not_numbers") from None
    if arr.size != size:
        raise FlightsimOutputError(f"{key} has {arr.size} numbers, expected {size}", key, "shape",
                                   value=float(arr.size))
    bad = arr[~np.isfinite(arr)]
    if bad.size:
        raise FlightsimOutputError(f"{key} contains {float(bad[0])!r}", key, non_finite=True, value=float(bad[0]))
    return arr


def _as_dict(ret, what: str) -> dict:
    if not isinstance(ret, dict):
        raise FlightsimOutputError(f"returned {_describe(ret)}; expected a dict with {what}", "", "not_dict")
    if type(ret) is not dict:
        try:  # a subclass's own methods may raise anything
            ret = dict(ret)
        except Exception:  # noqa: BLE001
            raise FlightsimOutputError(f"returned a {type(ret).__name__} that cannot be read as a dict",
                                       "", "not_dict") from None
    return ret


def motor_speeds_from(ret) -> list:
    """The four commanded rotor speeds (rad/s, floats) of SE3Control.update's return.

    Only cmd_motor_speeds flies; the other keys are not needed and not checked (the course's
    simulator plots them, and real submissions leave them out or at zero)."""
    ret = _as_dict(ret, "cmd_motor_speeds")
    if "cmd_motor_speeds" not in ret:
        raise FlightsimOutputError("returned a dict without cmd_motor_speeds", "cmd_motor_speeds", "missing")
    return _flat_numbers(ret["cmd_motor_speeds"], 4, "cmd_motor_speeds").tolist()


def flat_from(ret) -> tuple:
    """(desired (11,) floats, the flat output dict as the controller gets it) of WaypointTraj.update's return.

    x, x_dot and x_ddot are required (3 numbers each); x_dddot, x_ddddot, yaw and yaw_dot
    are zeros when absent. Every value is flattened to float64, as the course's simulator does."""
    ret = _as_dict(ret, "x, x_dot, x_ddot, yaw, yaw_dot")
    for key in FLAT_REQUIRED:
        if key not in ret:
            raise FlightsimOutputError(f"returned a dict without {key}", key, "missing")
    flat = {}
    for key in ("x", "x_dot", "x_ddot", "x_dddot", "x_ddddot"):
        flat[key] = _flat_numbers(ret[key], 3, key) if key in ret else np.zeros(3)
    for key in ("yaw", "yaw_dot"):
        flat[key] = float(_flat_numbers(ret[key], 1, key)[0]) if key in ret else 0.0
    desired = [*flat["x"].tolist(), *flat["x_dot"].tolist(), *flat["x_ddot"].tolist(), flat["yaw"], flat["yaw_dot"]]
    return desired, flat


# sizes of the keys, for sentences
SIZES = {"cmd_motor_speeds": 4, "x": 3, "x_dot": 3, "x_ddot": 3, "x_dddot": 3, "x_ddddot": 3, "yaw": 1, "yaw_dot": 1}
WHAT_IT_RETURNS = {"controller": "cmd_motor_speeds", "trajectory": "x, x_dot, x_ddot, yaw, yaw_dot"}


def returned_words(role: str, key: str, problem: str, value: float = math.nan) -> str:
    """The middle of a failure sentence, the same in this process and from the sandbox's numbers:
    "returned a dict without cmd_motor_speeds", "returned cmd_motor_speeds containing nan", ...

    role: "controller" or "trajectory"; key: the dict key at fault; problem: "not_dict",
    "missing", "shape", "not_numbers" or "non_finite"; value: the count for shape, the value for
    non_finite.
    """
    if problem == "non_finite":
        shown = "nan" if math.isnan(value) else ("inf" if value > 0 else "-inf")
        return f"returned {key} containing {shown}"
    if problem == "missing":
        return f"returned a dict without {key}"
    if problem == "shape":
        n = f"{int(value)} numbers" if math.isfinite(value) and 0 <= value < 1e9 else "a wrong number of values"
        return f"returned {key} with {n} (expected {SIZES.get(key, '?')}; a (4, 1) column or a list counts)"
    if problem == "not_numbers":
        return f"returned {key} that is not {SIZES.get(key, '?')} number(s)"
    return f"returned a value that is not a dict with {WHAT_IT_RETURNS[role]}"


def error_words(role: str, err: FlightsimOutputError) -> str:
    """returned_words for an error raised in this process."""
    return returned_words(role, err.key, "non_finite" if err.non_finite else err.problem, err.value)
