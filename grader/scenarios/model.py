"""A loaded, validated scenario: what one graded flight is made of.

Objects of these classes are built only by ``grader.scenarios.load``, which has
already checked every value; the methods here turn them into the simulator's
own types.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from reference import Termination, VehicleParams, fly
from reference.vehicle import vehicle
from reference.faults import MotorGainDrop, RotorSpeedCut, first_tick
from reference.sensors import SensorNoise
from reference.student_api import desired_from_student
from reference.wind import Gust, Turbulence, Wind
from reference.world import World

from .schema import DEFAULT_DERIVATIVE_SHARE


@dataclass(frozen=True)
class TimeCredit:
    """Partial credit for speed: ``share`` of the points (0..1) depends on the completion time.

    The whole share is earned at or below ``full_at_s`` (s), none at or above
    ``zero_at_s`` (s), linearly in between.
    """

    share: float
    full_at_s: float
    zero_at_s: float


@dataclass(frozen=True)
class ErrorCredit:
    """Partial credit for accuracy: ``share`` of the points (0..1) depends on the RMS error.

    The whole share is earned at or below ``full_at_m`` (m), none at or above
    ``zero_at_m`` (m), linearly in between.
    """

    share: float
    full_at_m: float
    zero_at_m: float


@dataclass(frozen=True)
class DerivativeRule:
    """What a student trajectory whose vel or acc is not the derivative of pos or vel costs.

    on_failure: "penalty" (flown and scored, less ``share`` of the points, 0..1) or "fail"
    (spec_failed, no points, as a geometry failure).
    """

    on_failure: str = "penalty"
    share: float = DEFAULT_DERIVATIVE_SHARE


@dataclass(frozen=True)
class Scoring:
    """How a scenario turns a flight into points.

    points: what the scenario is worth; thresholds: threshold name -> limit, in
    the unit its name ends with (e.g. ``max_rms_error_m``: m); a completed flight
    that misses any threshold earns nothing. time_credit, error_credit: optional
    partial credit on a passing flight. derivatives: what inconsistent vel or acc of a
    student trajectory costs.
    """

    points: float = 10.0
    thresholds: dict = field(default_factory=dict)
    time_credit: TimeCredit | None = None
    error_credit: ErrorCredit | None = None
    derivatives: DerivativeRule = DerivativeRule()


@dataclass(frozen=True)
class Scenario:
    """One scenario file, validated.

    Fields (units): name, description, visibility ("public" | "hidden"); path
    of the file and sha256 of its bytes; trajectory_source ("student" |
    "reference"), trajectory_module ("circle" | "diamond" | None),
    trajectory_name and trajectory_params (a reference trajectory's registry
    name and keyword arguments); wrap_yaw (a reference trajectory's desired yaw is
    handed on wrapped into (-pi, pi], the range of the measured yaw, else as computed);
    spec ("helix" | "diamond" | None);
    vehicle_overrides (VehicleParams field -> value) of the vehicle flown;
    controller_overrides, the same for the vehicle the controller is told about
    (empty: the handout's Nano+); wind, sensors, latency, motor_faults: the
    file's validated sections (scenarios/README.md) or None; motors ("first_order" |
    "ideal"); thrust_limits ("per_rotor" | "course"); control_rate_hz, Hz; initial_state (pos m, vel m/s, quat w x y z,
    omega rad/s, rotor_speeds rpm) or None; termination (reference Termination);
    vehicle_model ("nanoplus" | "crazyflie"); points, the flightsim form's waypoints ((N, 3), m)
    for a trajectory of module waypoint_traj, else None; waypoint_radius_m, m;
    limits (keyword arguments of grader.sandbox.Limits, only those the file sets:
    ``Limits(**scenario.limits)``); scoring.
    """

    name: str
    description: str
    visibility: str
    path: Path
    sha256: str
    trajectory_source: str
    trajectory_module: str | None
    trajectory_name: str | None
    trajectory_params: dict
    wrap_yaw: bool
    spec: str | None
    vehicle_overrides: dict
    controller_overrides: dict
    wind: dict | None
    sensors: dict | None
    latency: dict | None
    motor_faults: dict | None
    motors: str
    thrust_limits: str
    control_rate_hz: float
    initial_state: dict | None
    termination: Termination
    limits: dict
    scoring: Scoring
    vehicle_model: str = "nanoplus"
    points: tuple | None = None          # the flightsim form's waypoints (N, 3), m, for WaypointTraj(points)
    waypoint_radius_m: float = 0.5       # how close the trajectory and the flight pass each waypoint, m

    def __hash__(self) -> int:
        # the dict fields are not hashable; a file's name and bytes identify it
        return hash((self.name, self.sha256))

    @property
    def hidden(self) -> bool:
        return self.visibility == "hidden"

    @property
    def form(self) -> str:
        """The submission form the scenario is written for: "flightsim" (the Crazyflie, or the student's
        WaypointTraj) or "functions" (the handout's controller, circle and diamond)."""
        return "flightsim" if self.vehicle_model == "crazyflie" or self.trajectory_module == "waypoint_traj" \
            else "functions"

    def vehicle_params(self) -> VehicleParams:
        """The vehicle flown: the model (the Nano+ or the Crazyflie) with this scenario's overrides."""
        return vehicle(self.vehicle_model, self.vehicle_overrides or None)

    def controller_vehicle(self) -> VehicleParams:
        """The vehicle the controller is told about (its ``params``, the flightsim form's quad_params): the
        model's own unless controller_params says otherwise."""
        return vehicle(self.vehicle_model, self.controller_overrides or None)

    def controller_params(self) -> dict:
        """What the controller's ``params`` hold: the controller_vehicle()'s student_params, with
        km = inf when the motors are ideal (reference.vehicle.VehicleParams.student_params)."""
        return self.controller_vehicle().student_params(self.motors)

    def world(self) -> World:
        """The flight's disturbances as a reference.world.World (calm when the file names none).

        A gust starts at the first control tick at or after its time and lasts its
        duration rounded to whole ticks (at least one), so that no integration step
        crosses either of its ends.
        """
        dt = 1.0 / self.control_rate_hz
        wind = None
        if self.wind is not None:
            turb, gust = self.wind.get("turbulence"), self.wind.get("gust")
            if gust:
                ticks = max(1, round(gust["duration"] / dt))
                gust = Gust(first_tick(gust["time"], dt) * dt, ticks * dt, gust["force"])
            wind = Wind(self.wind["velocity"], self.wind["drag_coefficient"],
                        Turbulence(turb["sigma"], turb["time_scale"], turb["seed"]) if turb else None,
                        gust or None)
        noise = None
        if self.sensors is not None:
            noise = SensorNoise(self.sensors["seed"], dict(self.sensors.get("noise") or {}),
                                dict(self.sensors.get("bias_walk") or {}))
        latency = self.latency or {}
        faults = self.motor_faults or {}
        cut, drop = faults.get("speed_cut"), faults.get("km_drop")
        return World(wind=wind, noise=noise, state_ticks=int(latency.get("state_ticks") or 0),
                     command_ticks=int(latency.get("command_ticks") or 0),
                     speed_cut=RotorSpeedCut(**cut) if cut else None,
                     km_drop=MotorGainDrop(**drop) if drop else None)

    def fly(self, pilot, trajectory=None):
        """Fly a pilot in this scenario: its vehicle, world, motors, rate, start and termination.

        Inputs: pilot (``reference.pilot``), given the controller_vehicle()'s
        student_params; trajectory, the grader's f(t) -> desired (11,), by default
        reference_trajectory(). Outputs: reference.SimResult.
        """
        return fly(pilot, self.vehicle_params(),
                   trajectory=self.reference_trajectory() if trajectory is None else trajectory,
                   termination=self.termination, control_rate_hz=self.control_rate_hz,
                   motors=self.motors, initial_state=self.initial_state, world=self.world(),
                   thrust_limits=self.thrust_limits)

    def reference_trajectory(self):
        """The grader's trajectory as ``f(t) -> desired (11,)`` (t in s), or None when it is the student's.

        Output layout (reference.student_api): pos m (3), vel m/s (3), acc m/s^2 (3),
        yaw rad (in (-pi, pi] when wrap_yaw), yawdot rad/s.
        """
        if self.trajectory_source != "reference":
            return None
        from reference import trajectories
        fn = trajectories.make(self.trajectory_name, **self.trajectory_params)
        wrap = self.wrap_yaw

        def desired(t: float) -> np.ndarray:
            out = np.array(desired_from_student(fn(t)))
            if wrap:
                out[9] = wrap_angle(out[9])
            return out

        return desired


def wrap_angle(angle: float) -> float:
    """angle (rad) in (-pi, pi], as the measured Z-X-Y yaw comes out of atan2; exact (no sin/cos round trip)."""
    wrapped = math.remainder(angle, 2.0 * math.pi)
    return math.pi if wrapped == -math.pi else wrapped
