"""The simulation loop: fixed-rate digital control, zero-order hold, termination.

Each control tick k, at t = k / control_rate_hz:
    1. the pilot gets t, the state and (if the grader owns the trajectory) the
       desired state, and returns F, M and the desired state it used (a flightsim
       pilot, ``commands == "rotor_speeds"``, returns its four rotor speeds instead of
       F and M: they are clipped to the rotors' range, as the course's simulator does);
    2. the tick is recorded; termination is tested on the state at t;
    3. F, M become clamped rotor-speed commands, held constant while the plant
       is integrated to the next tick in fixed RK4 substeps.

Termination (as in the course simulator, with the completion time not quantised):
    complete     |pos - stop| < pos_tol and |vel| < vel_tol, where stop is the
                 desired position at t = inf, once the desired state itself has
                 reached the stop and t >= min_time;
    timeout      t reached t_final first;
    nan_command, invalid_output, runtime_error, ...   the pilot failed (PilotFault);
    over_speed   |vel| > max_speed;   over_spin   |omega| > max_spin;
    fly_away     |pos - desired pos| > fly_away_m.
Everything is plain floating point in a fixed order, so a run is bit-for-bit
repeatable.

A ``world`` (``reference.world.World``) adds disturbances: wind, gusts and motor
faults act on the plant (``reference.plant``), sensor noise and a measurement
delay on what the pilot is given (``reference.sensors``), a command delay on when
the pilot's command takes effect. The record, the termination tests and the
scoring always use the true state; the command recorded is the one the pilot
gave, the rotor command recorded the one applied at that tick.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .dynamics import FIRST_ORDER, IDEAL, PER_ROTOR, STATE_SIZE, make_dynamics
from .pilot import LocalPilot, PilotFault
from .plant import DisturbedPlant
from .rotations import euler_of_quat
from .sensors import SensedPilot
from .student_api import DESIRED_SIZE
from .vehicle import VehicleParams
from .world import World

SIM_STATUSES = ("complete", "timeout", "over_speed", "over_spin", "fly_away")


@dataclass(frozen=True)
class Termination:
    """When a run ends. Units: m, m/s, s, rad/s."""

    t_final: float = 20.0
    pos_tol: float = 0.01
    vel_tol: float = 0.01
    min_time: float = 0.0
    max_speed: float = 20.0
    max_spin: float = 50.0
    fly_away_m: float = 5.0
    # the course's flightsim rule: arrived when |pos - stop| < pos_tol and |vel| <= vel_tol,
    # without asking the desired state to be at the stop too
    course_stop: bool = False


@dataclass
class SimResult:
    """A recorded flight. Arrays have one row per control tick that was flown.

    time, s (N,); pos, m; vel, m/s; omega, rad/s (N,3); quat (N,4); euler, rad (N,3);
    rotor_speeds, rpm (N,4), at the tick; rotor_speeds_commanded, rpm (N,4), after limits;
    desired_pos, m; desired_vel, m/s; desired_acc, m/s^2 (N,3); desired_yaw, rad (N,);
    thrust, N (N,) and moment, N m (N,3), produced by the rotors at the tick;
    commanded_thrust (N,), commanded_moment (N,3), what the controller asked for;
    saturated (N,), how many rotors were clamped; stop, desired state at t = inf (11,).
    extra: with a world that changes what the pilot sees, "seen_state" (N, 13) and
    "seen_euler" (N, 3): what the pilot was given at each tick.
    """

    time: np.ndarray
    pos: np.ndarray
    vel: np.ndarray
    quat: np.ndarray
    omega: np.ndarray
    rotor_speeds: np.ndarray
    euler: np.ndarray
    desired_pos: np.ndarray
    desired_vel: np.ndarray
    desired_acc: np.ndarray
    desired_yaw: np.ndarray
    thrust: np.ndarray
    moment: np.ndarray
    commanded_thrust: np.ndarray
    commanded_moment: np.ndarray
    rotor_speeds_commanded: np.ndarray
    saturated: np.ndarray
    exit_status: str
    message: str
    completion_time: float | None
    stop: np.ndarray | None = None
    fault_detail: str = ""
    control_rate_hz: float = 500.0
    motors: str = FIRST_ORDER
    extra: dict = field(default_factory=dict)

    @property
    def completed(self) -> bool:
        return self.exit_status == "complete"


def initial_state_vector(params: VehicleParams, start_pos, initial_state: dict | None) -> list:
    """The 17-float state from the API's initial_state dict (defaults: at rest at start_pos, hovering rotors)."""
    init = dict(initial_state or {})
    unknown = set(init) - {"pos", "vel", "quat", "omega", "rotor_speeds"}
    if unknown:
        raise ValueError(f"initial_state has unknown keys {sorted(unknown)}; "
                         "allowed: pos, vel, quat, omega, rotor_speeds")

    def vec(key, default, n):
        v = np.asarray(init.get(key, default), dtype=float).reshape(-1)
        if v.shape != (n,) or not np.all(np.isfinite(v)):
            raise ValueError(f"initial_state[{key!r}] must be {n} finite numbers, got {init.get(key)!r}")
        return [float(x) for x in v]

    pos = vec("pos", start_pos, 3)
    quat = vec("quat", (1.0, 0.0, 0.0, 0.0), 4)
    n = math.sqrt(sum(x * x for x in quat))
    if n == 0.0:
        raise ValueError("initial_state['quat'] must not be zero")
    quat = [x / n for x in quat]
    w0 = params.hover_rotor_speed
    return pos + vec("vel", (0, 0, 0), 3) + quat + vec("omega", (0, 0, 0), 3) + \
        vec("rotor_speeds", (w0, w0, w0, w0), 4)


def _when(t: float) -> str:
    return f"t = {t:.3f} s"


def _fly_away_sentence(pos, des, dist, t) -> str:
    dz = pos[2] - des[2]
    if dz < -0.7 * dist:
        return f"the quadrotor fell: {-dz:.2f} m below its desired position at {_when(t)}"
    return f"the quadrotor flew away: {dist:.2f} m from its desired position at {_when(t)}"


def fly(pilot, params: VehicleParams, *, trajectory=None, termination: Termination = Termination(),
        control_rate_hz: float = 500.0, motors: str = FIRST_ORDER, initial_state: dict | None = None,
        max_step_s: float = 0.002, world: World | None = None, thrust_limits: str = PER_ROTOR) -> SimResult:
    """Fly a pilot (see ``reference.pilot``) and record the flight.

    Inputs:
        pilot: gives (F, M, desired) each tick
        params: VehicleParams of the vehicle flown (the pilot holds what its
            controller is told, which may differ)
        trajectory: the grader's trajectory, trajectory(t) -> desired (11,) array,
            or None when pilot.owns_trajectory
        termination: Termination
        control_rate_hz: control calls per second, Hz
        motors: "first_order" or "ideal"
        initial_state: dict with optional pos (m), vel (m/s), quat (w, x, y, z),
            omega (rad/s), rotor_speeds (rpm)
        max_step_s: longest integration substep, s
        world: reference.world.World, the flight's disturbances; None is calm
        thrust_limits: "per_rotor" (every moment from the clamped rotors, the physics) or
            "course" (the course simulator's rule, yaw unlimited: reference.dynamics's
            CourseThrustLimits; ideal motors and a world that leaves the vehicle alone)
    Outputs: SimResult
    """
    if control_rate_hz <= 0 or not math.isfinite(control_rate_hz):
        raise ValueError(f"control_rate_hz must be a positive number, got {control_rate_hz!r}")
    dt = 1.0 / control_rate_hz
    # a calm flight runs on the plain dynamics and the pilot itself: it pays nothing for worlds
    plant = world is not None and world.acts_on_vehicle
    if plant and thrust_limits != PER_ROTOR:
        raise ValueError("the course's thrust rule has no wind, command delay or motor fault to go with it")
    dyn = DisturbedPlant(params, motors, world, dt) if plant else make_dynamics(params, motors, thrust_limits)
    sensed = None
    if world is not None and world.acts_on_sensing:
        pilot = sensed = SensedPilot(pilot, dt, world.noise, world.state_ticks)
    substeps = max(1, math.ceil(dt / max_step_s - 1e-9))
    term = termination
    n_ticks = int(math.floor(term.t_final * control_rate_hz + 1e-9))

    rows = []  # one tuple per tick: t, state(17), desired(11), F, M(3), Fcmd, Mcmd(3), wcmd(4), n_sat, euler(3)
    status, message, completion, detail = "timeout", "", None, ""
    try:
        if trajectory is None:
            start_desired, stop = (np.asarray(v, dtype=float) for v in pilot.endpoints())
        else:
            start_desired = np.asarray(trajectory(0.0), dtype=float)
            stop = np.asarray(trajectory(math.inf), dtype=float)
    except PilotFault as fault:
        return _result([], fault.status, fault.message, None, None, fault.detail, control_rate_hz, motors)
    s = initial_state_vector(params, start_desired[:3], initial_state)
    if plant:
        dyn.start(s)
    sx, sy, sz = float(stop[0]), float(stop[1]), float(stop[2])
    pos_tol2, vel_tol2 = term.pos_tol ** 2, term.vel_tol ** 2
    max_speed2, max_spin2, away2 = term.max_speed ** 2, term.max_spin ** 2, term.fly_away_m ** 2

    ideal_motors = dyn.motors == IDEAL
    # a flightsim pilot commands rotor speeds (its cmd_motor_speeds), in F's place, M None
    speeds_pilot = getattr(pilot, "commands", "wrench") == "rotor_speeds"
    course_stop = term.course_stop
    min_time = term.min_time
    if course_stop and s[0:3] == [sx, sy, sz]:
        min_time = max(min_time, 1.0)  # the course's rule: a flight that starts at its end runs 1 s first
    k = 0
    try:
        while True:
            t = k * dt
            des_in = np.asarray(trajectory(t), dtype=float) if trajectory is not None else None
            euler = euler_of_quat(s[6], s[7], s[8], s[9])  # the state holds floats
            F, M, des = pilot.tick(t, s[:13], euler, des_in)
            if type(des) is np.ndarray:
                des = des.tolist()  # the same values; Python floats unpack and index faster
            if speeds_pilot:
                w_cmd, n_sat = dyn.speed_command(F, k)
                F, M = dyn.asked_wrench(F)
            else:
                w_cmd, n_sat = dyn.rotor_command(F, M, k)
            if ideal_motors:
                # Ideal rotors take the commanded speed at the tick itself, so the
                # record shows the thrust applied over the coming interval.
                s[13:17] = w_cmd
            Fa, Ma = dyn.wrench(s[13:17])
            # the euler the pilot was given is recorded, not recomputed afterwards: the
            # record then equals what the controller saw, bit for bit, at no cost
            rows.append((t, *s, *des, Fa, *Ma, F, *M, *w_cmd, n_sat, *euler))
            # termination on the state at t
            vx, vy, vz = s[3], s[4], s[5]
            v2 = vx * vx + vy * vy + vz * vz
            w2 = s[10] * s[10] + s[11] * s[11] + s[12] * s[12]
            ex, ey, ez = s[0] - des[0], s[1] - des[1], s[2] - des[2]
            e2 = ex * ex + ey * ey + ez * ez
            if not all(map(math.isfinite, s)):
                status, message = "diverged", f"the simulated state became non-finite at {_when(t)}"
                break
            if v2 > max_speed2:
                status = "over_speed"
                message = (f"over-speed: the quadrotor reached {math.sqrt(v2):.1f} m/s "
                           f"(limit {term.max_speed:g} m/s) at {_when(t)}")
                break
            if w2 > max_spin2:
                status = "over_spin"
                message = (f"over-spin: the quadrotor spun at {math.sqrt(w2):.1f} rad/s "
                           f"(limit {term.max_spin:g} rad/s) at {_when(t)}")
                break
            if e2 > away2:
                status = "fly_away"
                message = _fly_away_sentence(s, des, math.sqrt(e2), t)
                break
            if t >= min_time and (v2 < vel_tol2 or (course_stop and v2 == vel_tol2)):
                px, py, pz = s[0] - sx, s[1] - sy, s[2] - sz
                dx, dy, dz = des[0] - sx, des[1] - sy, des[2] - sz
                if (px * px + py * py + pz * pz < pos_tol2
                        and (course_stop or dx * dx + dy * dy + dz * dz < pos_tol2)):
                    status, completion = "complete", t
                    message = f"reached the stop and came to rest at {_when(t)}"
                    break
            if k >= n_ticks:
                dist = math.sqrt((s[0] - sx) ** 2 + (s[1] - sy) ** 2 + (s[2] - sz) ** 2)
                status = "timeout"
                message = (f"did not come to rest at the stop within the time limit of "
                           f"{term.t_final:g} s (at the end: {dist:.3f} m from the stop, "
                           f"moving at {math.sqrt(v2):.3f} m/s)")
                break
            s = dyn.advance(s, w_cmd, dt, substeps, k)
            k += 1
    except PilotFault as fault:
        status, message, detail = fault.status, fault.message, fault.detail
    result = _result(rows, status, message, completion, stop, detail, control_rate_hz, motors)
    if sensed is not None:
        seen = np.array(sensed.seen[:len(rows)], dtype=float).reshape(-1, 16)  # state 13, euler 3
        result.extra.update(seen_state=seen[:, :13], seen_euler=seen[:, 13:])
    return result


def _result(rows, status, message, completion, stop, detail, rate, motors) -> SimResult:
    width = 1 + STATE_SIZE + DESIRED_SIZE + 4 + 4 + 4 + 1 + 3
    a = np.array(rows, dtype=float).reshape(-1, width)
    c = 1 + STATE_SIZE
    d = c + DESIRED_SIZE
    return SimResult(
        time=a[:, 0], pos=a[:, 1:4], vel=a[:, 4:7], quat=a[:, 7:11], omega=a[:, 11:14],
        rotor_speeds=a[:, 14:18], euler=a[:, d + 13:d + 16],
        desired_pos=a[:, c:c + 3], desired_vel=a[:, c + 3:c + 6], desired_acc=a[:, c + 6:c + 9],
        desired_yaw=a[:, c + 9],
        thrust=a[:, d], moment=a[:, d + 1:d + 4],
        commanded_thrust=a[:, d + 4], commanded_moment=a[:, d + 5:d + 8],
        rotor_speeds_commanded=a[:, d + 8:d + 12], saturated=a[:, d + 12].astype(int),
        exit_status=status, message=message, completion_time=completion, stop=stop,
        fault_detail=detail, control_rate_hz=rate, motors=motors,
    )


def simulate(controller, trajectory, params: VehicleParams, *, t_final: float,
             control_rate_hz: float = 500.0, motors: str = FIRST_ORDER,
             initial_state: dict | None = None, pos_tol: float = 0.01, vel_tol: float = 0.01,
             min_time: float = 0.0, max_speed: float = 20.0, max_spin: float = 50.0,
             fly_away_m: float = 5.0, max_step_s: float = 0.002, world: World | None = None,
             controller_params: VehicleParams | None = None, thrust_limits: str = PER_ROTOR) -> SimResult:
    """Fly a student-API controller along a student-API trajectory, in this process.

    Inputs:
        controller: controller(qd, t, qn, params) -> (F, M[, trpy, drpy]); F in N, M in N m
        trajectory: trajectory(t, qn) -> dict(pos, vel, acc, yaw, yawdot); must accept t = inf
        params: VehicleParams (``reference.nanoplus()``)
        t_final: time limit, s
        control_rate_hz: controller calls per second, Hz
        motors: "first_order" (d omega/dt = km (omega_des - omega)) or "ideal"
        initial_state: optional dict of pos (m), vel (m/s), quat (w, x, y, z),
            omega (rad/s, body), rotor_speeds (rpm); defaults: at rest at the
            trajectory's t = 0 position with hovering rotors
        pos_tol, vel_tol: the stop test, m and m/s; min_time: earliest completion, s
        max_speed (m/s), max_spin (rad/s), fly_away_m (m): failure limits
        max_step_s: longest integration substep, s
        world: reference.world.World (wind, sensor noise, delays, motor faults); None is calm
        controller_params: the VehicleParams the controller is told (its ``params``),
            when they differ from the vehicle flown; None tells it ``params``
        thrust_limits: "per_rotor" or "course" (fly's)
    Outputs: SimResult (see its docstring); never raises for what the
        controller or trajectory does: that becomes exit_status and message.
    """
    told = params if controller_params is None else controller_params
    pilot = LocalPilot(controller, trajectory, told.student_params(motors))
    term = Termination(t_final=t_final, pos_tol=pos_tol, vel_tol=vel_tol, min_time=min_time,
                       max_speed=max_speed, max_spin=max_spin, fly_away_m=fly_away_m)
    return fly(pilot, params, termination=term, control_rate_hz=control_rate_hz, motors=motors,
               initial_state=initial_state, max_step_s=max_step_s, world=world, thrust_limits=thrust_limits)
