"""The conditions of a scenario as plain sentences, for results.json and the report.

One sentence per way the scenario's world is not the perfect one (the handout's
Nano+, told its own parameters, with perfect motors, called 500 times a second, in
still air, seeing its exact state at once, with healthy motors): a model mismatch,
the motor lag, another control rate, wind, a gust, sensor noise, a delay, a motor
fault. A scenario without any has no conditions.

The perfect motors are the handout's "first approximation" (section 3.3), which is
what students tune their gains for; the motor lag is therefore a condition a student
is told about, like the wind.
"""
from __future__ import annotations

import math

import numpy as np

from reference import nanoplus

from .schema import DEFAULT_CONTROL_RATE_HZ

_AXES = ("x", "y", "z")


def _n(x: float, digits: int = 3) -> str:
    return f"{x:.{digits}g}"


def _inertia(I) -> str:
    I = np.asarray(I, dtype=float)
    text = f"Ixx {_n(I[0, 0])}, Iyy {_n(I[1, 1])}, Izz {_n(I[2, 2])}"
    off = [(f"I{a}{b}", I[i, j]) for i, j, a, b in ((0, 1, "x", "y"), (0, 2, "x", "z"), (1, 2, "y", "z"))
           if I[i, j] != 0.0]
    if off:
        text += " (" + ", ".join(f"{name} {_n(v)}" for name, v in off) + ")"
    return text + " kg m²"


# what a mismatch may be about: label, how to read it off a VehicleParams, how to show it
_QUANTITIES = (
    ("mass", lambda p: p.mass, lambda v: f"{_n(v, 4)} kg"),
    ("inertia", lambda p: p.I, _inertia),
    ("arm length", lambda p: p.arm_length, lambda v: f"{_n(v)} m"),
    ("thrust coefficient kF", lambda p: p.kF, lambda v: f"{_n(v)} N/rpm²"),
    ("moment coefficient kM", lambda p: p.kM, lambda v: f"{_n(v)} N m/rpm²"),
    ("motor gain km", lambda p: p.km, lambda v: f"{_n(v)} 1/s"),
    ("gravity", lambda p: p.gravity, lambda v: f"{_n(v)} m/s²"),
    ("maximum thrust maxF", lambda p: p.maxF, lambda v: f"{_n(v)} N"),
    ("minimum thrust minF", lambda p: p.minF, lambda v: f"{_n(v)} N"),
)


def vehicle_sentences(plant, told, model: str = "nanoplus") -> list[str]:
    """What the vehicle flown and the one the controller is told about differ in, from each other and
    from the model's own (the handout's Nano+, or the course's Crazyflie). Differences too small to show
    at three significant digits are left out."""
    from reference.vehicle import vehicle
    nominal = vehicle(model)
    name = "the course's Crazyflie" if model == "crazyflie" else "the handout's Nano+"
    out = []
    for label, read, show in _QUANTITIES:
        p, c, n = show(read(plant)), show(read(told)), show(read(nominal))
        if p != c:
            if label == "mass":
                out.append(f"the controller is told mass {c}; the vehicle weighs {p}")
            else:
                out.append(f"the controller is told {label} {c}; the vehicle's is {p}")
        elif p != n:
            out.append(f"the vehicle's {label} is {p} ({name}: {n}), and the controller is told so")
    if _n(told.maxangle) != _n(nominal.maxangle):
        out.append(f"the controller is told maxangle {_n(told.maxangle)} rad "
                   f"({name}: {_n(nominal.maxangle)} rad)")
    return out


def motor_sentences(motors: str, plant) -> list[str]:
    """The motor lag, when the scenario flies it (ideal motors are the perfect world)."""
    if motors != "first_order":
        return []
    return [f"the rotors follow their commands with the motor lag of the handout's section 3.3: "
            f"dω/dt = km (ω_des − ω), km = {_n(plant.km)} 1/s (a time constant of {_n(1000.0 / plant.km)} ms), "
            "not at once as with perfect motors"]


def thrust_limit_sentences(thrust_limits: str) -> list[str]:
    """The course simulator's thrust rule, when the scenario flies it instead of the physics."""
    if thrust_limits != "course":
        return []
    return ["the thrust and the roll and pitch moments are limited through the rotors as the course's "
            "simulator limits them, and the yaw moment not at all: a yaw demand beyond the rotors' reach leaves "
            "the thrust as asked (on the real vehicle, and in the other scenarios, it drives two rotors to their "
            "top and two to their lowest)"]


def rate_sentences(rate_hz: float) -> list[str]:
    """A control rate other than the default 500 Hz."""
    if rate_hz == DEFAULT_CONTROL_RATE_HZ:
        return []
    return [f"the controller is called {_n(rate_hz)} times a second (every {_n(1000.0 / rate_hz)} ms; "
            f"the default is {_n(DEFAULT_CONTROL_RATE_HZ)} Hz), its commands held in between"]


def _direction(v) -> str:
    """'+x' for a vector along +x, else the unit vector, e.g. '(0.71, -0.71, 0)'."""
    norm = math.sqrt(sum(x * x for x in v))
    along = [i for i, x in enumerate(v) if x != 0.0]
    if len(along) == 1:
        i = along[0]
        return ("+" if v[i] > 0 else "-") + _AXES[i]
    return "(" + ", ".join(f"{x / norm:.2g}" for x in v) + ")"


def wind_sentences(wind: dict, gust=None) -> list[str]:
    """The wind section's sentences; gust, the reference.wind.Gust as flown (on whole control ticks)."""
    velocity = wind["velocity"]
    speed = math.sqrt(sum(x * x for x in velocity))
    text = (f"wind {speed:.1f} m/s from {_direction([-x for x in velocity])}" if speed > 0
            else "still air")
    turb = wind.get("turbulence")
    if turb:
        text += (f" with turbulence sigma {_n(turb['sigma'])} m/s (time scale {_n(turb['time_scale'])} s), "
                 f"seed {turb['seed']}")
    out = [text + f"; drag coefficient {_n(wind['drag_coefficient'], 2)} kg/m "
                  "(drag = coefficient x airspeed squared)"]
    if gust is not None:
        peak = math.sqrt(sum(x * x for x in gust.peak))
        out.append(f"a gust of {_n(peak)} N toward {_direction(gust.peak)} from t = {gust.start:.3f} s "
                   f"for {gust.duration:.3f} s (its peak force; impulse {_n(0.5 * peak * gust.duration)} N s)"
                   if peak > 0 else f"a gust of 0 N at t = {gust.start:.3f} s")
    return out


_FIELDS = (("pos", "position", "m"), ("vel", "velocity", "m/s"), ("euler", "Euler angles", "rad"),
           ("omega", "body rates", "rad/s"))


def sensor_sentences(sensors: dict) -> list[str]:
    def listed(values: dict, unit_suffix: str) -> list[str]:
        parts = []
        for key, label, unit in _FIELDS:
            v = values.get(key)
            if v:
                extra = f" ({math.degrees(v):.2g} deg)" if key == "euler" and not unit_suffix else ""
                parts.append(f"{label} {_n(v)} {unit}{unit_suffix}{extra}")
        return parts

    noise = listed(sensors.get("noise") or {}, "")
    bias = listed(sensors.get("bias_walk") or {}, "/√s")
    text = f"the controller sees a noisy state (seed {sensors['seed']})"
    if noise:
        text += ": noise sigma " + ", ".join(noise)
    if bias:
        text += ("; and" if noise else ":") + " a random-walk bias on " + ", ".join(bias)
    return [text]


def _ticks(n: int, rate_hz: float) -> str:
    return f"{n} control tick{'s' if n != 1 else ''} ({_n(1000.0 * n / rate_hz)} ms)"


def latency_sentences(latency: dict, rate_hz: float) -> list[str]:
    out = []
    if latency.get("state_ticks"):
        out.append(f"the controller sees the state {_ticks(latency['state_ticks'], rate_hz)} old")
    if latency.get("command_ticks"):
        out.append(f"its commands take effect {_ticks(latency['command_ticks'], rate_hz)} late")
    return out


def fault_sentences(faults: dict, plant) -> list[str]:
    out = []
    cut = faults.get("speed_cut")
    if cut:
        top = plant.rotor_speed_max
        out.append(f"from t = {cut['time']:.2f} s rotor {cut['rotor']} reaches at most "
                   f"{100 * cut['factor']:.3g} % of its top speed ({cut['factor'] * top:.0f} of {top:.0f} rpm), "
                   f"so at most {100 * cut['factor'] ** 2:.3g} % of its thrust")
    drop = faults.get("km_drop")
    if drop:
        km = plant.km
        out.append(f"from t = {drop['time']:.2f} s rotor {drop['rotor']}'s motor follows its command with "
                   f"km = {_n(km * drop['factor'])} 1/s instead of {_n(km)} 1/s (time constant "
                   f"{_n(1000.0 / (km * drop['factor']))} ms instead of {_n(1000.0 / km)} ms)")
    return out


def conditions(scenario) -> list[str]:
    """The scenario's conditions (grader.scenarios.Scenario), in a fixed order: the vehicle and what the
    controller is told, the motor lag, the control rate, the wind and the gust, the sensors, the delays,
    the motor faults."""
    out = vehicle_sentences(scenario.vehicle_params(), scenario.controller_vehicle(),
                            getattr(scenario, "vehicle_model", "nanoplus"))
    out += motor_sentences(scenario.motors, scenario.vehicle_params())
    out += thrust_limit_sentences(scenario.thrust_limits)
    out += rate_sentences(scenario.control_rate_hz)
    if scenario.wind is not None:
        out += wind_sentences(scenario.wind, scenario.world().wind.gust)
    if scenario.sensors is not None:
        out += sensor_sentences(scenario.sensors)
    if scenario.latency is not None:
        out += latency_sentences(scenario.latency, scenario.control_rate_hz)
    if scenario.motor_faults is not None:
        out += fault_sentences(scenario.motor_faults, scenario.vehicle_params())
    return out
