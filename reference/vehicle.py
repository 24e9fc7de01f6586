"""The KMel Nano+ quadrotor: physical parameters, rotor mixing and rotor limits.

Values are the handout's (section 3). The course's own ``nanoplus.m`` differs in
two places: it uses an arm length L = 0.086 m and Izz = 3.738e-4 kg m^2. The
handout's values are the default here; pass ``overrides`` to reproduce the
course file exactly::

    nanoplus({"arm_length": 0.086, "I": [[2.5e-4, 0, 2.55e-6],
                                         [0, 2.32e-4, 0],
                                         [2.55e-6, 0, 3.738e-4]]})

Rotor limits follow the course simulator: the total thrust lies within
[minF, maxF] = [0.05 m g, 2.5 m g], i.e. each rotor within [minF/4, maxF/4].
Unlike the course's Matlab code, which never clamped the yaw moment, every
moment here comes from the clamped rotor thrusts, so the yaw moment saturates
too: a real vehicle cannot make yaw torque its rotors cannot produce.

Rotor numbering (handout, section 3.1): rotor 1 on +b1, rotor 2 on +b2,
rotor 3 on -b1, rotor 4 on -b2. Rotors 1 and 3 spin about -b3 and react with
+kM w^2 about b3; rotors 2 and 4 the opposite.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

GRAVITY = 9.81  # m/s^2

_HANDOUT_INERTIA = ((2.5e-4, 0.0, 2.55e-6),
                    (0.0, 2.32e-4, 0.0),
                    (2.55e-6, 0.0, 3.73e-4))


@dataclass(frozen=True)
class VehicleParams:
    """Parameters of one quadrotor.

    Attributes (units):
        mass, kg; gravity, m/s^2; I, inertia about the centre of mass in body
        axes, kg m^2 (3x3); invI, its inverse, 1/(kg m^2); arm_length, centre of
        mass to rotor axis, m; kF, thrust coefficient, N/rpm^2; kM, moment
        coefficient, N m/rpm^2; km, motor gain, 1/s; minF, maxF, total thrust
        limits, N; maxangle, tilt the course controller may command, rad;
        rotor_speed_min, rotor_speed_max, rpm (from minF/4, maxF/4).
    """

    mass: float = 0.176
    gravity: float = GRAVITY
    I: np.ndarray = field(default_factory=lambda: np.array(_HANDOUT_INERTIA))
    arm_length: float = 0.085
    kF: float = 6.11e-8
    kM: float = 1.5e-9
    km: float = 20.0
    min_thrust_ratio: float = 0.05   # minF = ratio * m g
    max_thrust_ratio: float = 2.5    # maxF = ratio * m g
    maxangle: float = 40.0 * math.pi / 180.0

    # ----- derived quantities -------------------------------------------
    @property
    def invI(self) -> np.ndarray:
        return np.linalg.inv(self.I)

    @property
    def weight(self) -> float:
        """m g, N."""
        return self.mass * self.gravity

    @property
    def minF(self) -> float:
        return self.min_thrust_ratio * self.weight

    @property
    def maxF(self) -> float:
        return self.max_thrust_ratio * self.weight

    @property
    def gamma(self) -> float:
        """kM / kF, the yaw moment per newton of rotor thrust, m."""
        return self.kM / self.kF

    @property
    def rotor_thrust_min(self) -> float:
        return self.minF / 4.0

    @property
    def rotor_thrust_max(self) -> float:
        return self.maxF / 4.0

    @property
    def rotor_speed_min(self) -> float:
        return math.sqrt(self.rotor_thrust_min / self.kF)

    @property
    def rotor_speed_max(self) -> float:
        return math.sqrt(self.rotor_thrust_max / self.kF)

    @property
    def hover_rotor_speed(self) -> float:
        return math.sqrt(self.weight / 4.0 / self.kF)

    @property
    def mixer(self) -> np.ndarray:
        """Equation (7): [u1, u2x, u2y, u2z] = mixer @ [F1, F2, F3, F4]."""
        L, g = self.arm_length, self.gamma
        return np.array([[1.0, 1.0, 1.0, 1.0],
                         [0.0, L, 0.0, -L],
                         [-L, 0.0, L, 0.0],
                         [g, -g, g, -g]])

    @property
    def unmixer(self) -> np.ndarray:
        return np.linalg.inv(self.mixer)

    # ----- conversions ---------------------------------------------------
    def with_overrides(self, overrides: dict | None) -> "VehicleParams":
        if not overrides:
            return self
        clean = {}
        names = set(self.__dataclass_fields__)
        for key, value in overrides.items():
            if key not in names:
                raise KeyError(f"unknown vehicle parameter {key!r}; known: {', '.join(sorted(names))}")
            clean[key] = np.array(value, dtype=float) if key == "I" else float(value)
        if "I" in clean and clean["I"].shape != (3, 3):
            raise ValueError("vehicle parameter I must be a 3x3 matrix")
        return replace(self, **clean)

    def student_params(self, motors: str = "first_order") -> dict:
        """What a student's controller receives as ``params`` (plain numbers and lists).

        motors: the motor model flown, "first_order" or "ideal". Ideal motors follow their
        commands at once, the handout's km "arbitrarily" large (section 3.3), so the
        controller is told km = inf: a controller that leads the lag by 1/km then leads by 0.
        """
        return {
            "mass": self.mass,
            "gravity": self.gravity,
            "I": self.I.tolist(),
            "invI": self.invI.tolist(),
            "arm_length": self.arm_length,
            "minF": self.minF,
            "maxF": self.maxF,
            "maxangle": self.maxangle,
            "kF": self.kF,
            "kM": self.kM,
            "km": self.km if motors == "first_order" else math.inf,
            "gamma": self.gamma,
            "rotor_speed_min": self.rotor_speed_min,
            "rotor_speed_max": self.rotor_speed_max,
        }

    def to_dict(self) -> dict:
        """Primary parameters, for records and reports."""
        d = {k: getattr(self, k) for k in self.__dataclass_fields__}
        d["I"] = self.I.tolist()
        return d


def nanoplus(overrides: dict | None = None) -> VehicleParams:
    """The Nano+ with the handout's parameters, optionally overridden."""
    return VehicleParams().with_overrides(overrides)


# The course's Crazyflie (its flightsim's crazyflie_params): rotor speeds in rad/s, so kF and kM
# are per (rad/s)^2 for this vehicle. Its simulator clips the commanded rotor speeds to
# [0, 2500] rad/s; here that range is the thrust range [0, 4 kF 2500^2] in total.
CRAZYFLIE_ROTOR_SPEED_MAX = 2500.0  # rad/s
CRAZYFLIE_MOTOR_TIME_S = 0.005       # s: the motor time constant RotorPy gives its Crazyflie, for first_order motors
_CRAZYFLIE = dict(mass=0.030, I=np.diag([1.43e-5, 1.43e-5, 2.89e-5]), arm_length=0.046,
                  kF=2.3e-08, kM=7.8e-11, km=1.0 / CRAZYFLIE_MOTOR_TIME_S, min_thrust_ratio=0.0,
                  max_thrust_ratio=4.0 * 2.3e-08 * CRAZYFLIE_ROTOR_SPEED_MAX ** 2 / (0.030 * GRAVITY))
VEHICLE_MODELS = ("nanoplus", "crazyflie")


def crazyflie(overrides: dict | None = None) -> VehicleParams:
    """The course's Crazyflie (mass 0.030 kg, arm 0.046 m, rotors 0..2500 rad/s), optionally overridden.

    Its rotor speeds are in rad/s (kF in N/(rad/s)^2, kM in N m/(rad/s)^2); km, 200 1/s, is
    flown only where a scenario asks for first_order motors (the course's simulator has none).
    """
    return VehicleParams(**_CRAZYFLIE).with_overrides(overrides)


def vehicle(model: str, overrides: dict | None = None) -> VehicleParams:
    """The vehicle of a scenario's ``vehicle.model`` ("nanoplus" or "crazyflie") with its overrides."""
    if model == "crazyflie":
        return crazyflie(overrides)
    if model == "nanoplus":
        return nanoplus(overrides)
    raise ValueError(f"unknown vehicle model {model!r}; known: {', '.join(VEHICLE_MODELS)}")


def rotor_thrusts_for(params: VehicleParams, F: float, M) -> np.ndarray:
    """Per-rotor thrusts (N, unclamped) that produce total thrust F (N) and moment M (N m)."""
    return params.unmixer @ np.array([F, M[0], M[1], M[2]], dtype=float)
