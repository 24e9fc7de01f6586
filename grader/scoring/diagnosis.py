"""Why a flight went wrong, in the handout's terms: the sentences that follow a fall.

A verdict such as "the quadrotor fell at t = 0.75 s" says what happened, not why. The
causes behind most falls of real submissions leave marks in the recorded flight that
the grader can read without knowing the student's code:

- saturated rotors: the controller asks for more than four rotors between minF/4 and
  maxF/4 can give. Moments 10 to 10,000 times the rotors' reach are what a moment not
  scaled by the inertia I gives (equation 16 is M = I (kp e + kd ė); I is about
  2.5e-4 kg m², so a gain written without it is thousands of times too large);
- a moment that changes sign on most control ticks: a sampled loop whose rate gain is
  too high for the control rate (with M = I kd (ω_des − ω), kd dt above 2 makes the
  rate loop unstable at dt = 1/rate, although the same gain is stable in continuous
  time, which is how the course's ode45 simulator evaluates a controller);
- an attitude that swings further at each swing: an unstable attitude loop, which
  with the motor lag of section 3.3 (km = 20 1/s) is what gains tuned for perfect
  motors, the handout's first approximation, often become;
- a thrust far outside [minF, maxF]: a mass, gravity or thrust formula that is not the
  vehicle's.

Each finding is a sentence with its figures. ``explain_flight`` reads a flight that
crashed (fly_away, over_spin, over_speed, diverged) or timed out; ``saturation_note``
says how much of any flight the rotors spent saturated, when that is more than a
quarter of it.
Neither reaches a student for a hidden scenario: redaction keeps only a hidden
scenario's name, verdict and points (grader/report/redact.py).
"""
from __future__ import annotations

import math

import numpy as np

SATURATED_SHARE = 0.25      # a flight with a rotor at its limit more often than this is "saturated"
UNSCALED_RATIO = 10.0       # commanded moment over what the rotors can give: the size an unscaled M has
CHATTER_SHARE = 0.5         # a moment axis that changes sign on more ticks than this alternates per tick
CHATTER_FLOOR = 0.1         # ... counting only ticks where it asks for at least this share of its reach
GROWTH = 1.1                # each swing at least this much larger than the one before is growing
MIN_SWING_DEG = 15.0        # and the last one at least this large
WINDOW_S = 3.0              # the seconds before the end of a flight that are read
START_S = 0.2               # the seconds from the start in which the thrust is read

AXES = ("roll (about b1)", "pitch (about b2)", "yaw (about b3)")
ANGLE_NAMES = ("roll", "pitch")


def moment_reach(params) -> np.ndarray:
    """The largest moment (N m) about b1, b2, b3 the rotors can give, each rotor within
    [minF/4, maxF/4] (equation 7's mixing: L (F2 - F4), L (F3 - F1), γ (F1 - F2 + F3 - F4))."""
    span = (params.maxF - params.minF) / 4.0
    return np.array([params.arm_length * span, params.arm_length * span, 2.0 * params.gamma * span])


def _n(x: float) -> str:
    """A figure with three significant digits, without exponent where it reads better."""
    if x == 0 or not math.isfinite(x):
        return f"{x:g}"
    if 0.01 <= abs(x) < 100000:
        digits = max(0, 2 - int(math.floor(math.log10(abs(x)))))
        return f"{x:,.{digits}f}"
    return f"{x:.3g}"


def _window(result) -> slice:
    """The ticks read: the last WINDOW_S seconds of the flight."""
    n = len(result.time)
    ticks = int(round(WINDOW_S * float(result.control_rate_hz)))
    return slice(max(0, n - ticks), n)


def _finite_rows(a: np.ndarray) -> np.ndarray:
    return np.isfinite(a).all(axis=1) if a.ndim == 2 else np.isfinite(a)


def saturation_share(result) -> float:
    """Share of the flight's ticks with at least one rotor clamped at a limit (0 to 1)."""
    sat = np.asarray(result.saturated)
    return float(np.mean(sat > 0)) if len(sat) else 0.0


def _saturation(result, params) -> list[str]:
    share = saturation_share(result)
    if share <= SATURATED_SHARE:
        return []
    sentence = f"the rotors were saturated (one or more at a limit) on {share:.0%} of the control ticks"
    saturated = np.asarray(result.saturated) > 0
    cm = np.asarray(result.commanded_moment, dtype=float)
    cf = np.asarray(result.commanded_thrust, dtype=float)
    rows = _finite_rows(cm) & np.isfinite(cf) & saturated
    cm, cf = cm[rows], cf[rows]
    if not len(cm):
        return [sentence]
    reach = moment_reach(params)
    largest = np.abs(cm).max(axis=0)
    sentence += (f". The controller asked for moments up to {_n(largest[0])}, {_n(largest[1])} and "
                 f"{_n(largest[2])} N m about b1, b2 and b3, where the rotors give at most {_n(reach[0])}, "
                 f"{_n(reach[1])} and {_n(reach[2])} N m, and thrusts from {_n(float(cf.min()))} to "
                 f"{_n(float(cf.max()))} N, where they give {_n(params.minF)} to {_n(params.maxF)} N")
    typical = np.median(np.abs(cm), axis=0) / reach   # over the saturated ticks: what was asked, as a rule
    worst = int(np.argmax(typical))
    if typical[worst] < 1.0:
        return [sentence + "; the moments stayed within reach, so it was the thrust asked for"]
    sentence += (f"; on those ticks it asked, typically, for {_n(typical[worst])} times the {AXES[worst]} "
                 f"moment the rotors can give (median {_n(typical[worst] * reach[worst])} N m)")
    if typical[worst] >= UNSCALED_RATIO:
        sentence += (": moments that large usually mean M is not multiplied by the inertia I (equation 16: "
                     f"M = I (kp e + kd ė), Ixx = {_n(params.I[0, 0])} kg m²), or attitude gains far too stiff")
        if worst == 2:
            sentence += ("; a yaw demand beyond the rotors' reach drives two rotors to their top speed and two "
                         "to their lowest, whatever thrust was asked (the yaw moment comes from the rotors, as "
                         "on the real vehicle)")
    return [sentence]


def _chatter(result, params) -> list[str]:
    """A commanded moment that changes sign on most ticks: the sampled loop alternates."""
    cm = np.asarray(result.commanded_moment, dtype=float)[_window(result)]
    cm = cm[_finite_rows(cm)]
    if len(cm) < 20:
        return []
    reach = moment_reach(params)
    found = []
    for axis in range(3):
        a = cm[:, axis]
        big = (np.abs(a[1:]) >= CHATTER_FLOOR * reach[axis]) & (np.abs(a[:-1]) >= CHATTER_FLOOR * reach[axis])
        flips = (np.sign(a[1:]) * np.sign(a[:-1]) < 0) & big
        share = float(np.mean(flips))
        if share >= CHATTER_SHARE:
            found.append((axis, share))
    if not found:
        return []
    rate = float(result.control_rate_hz)
    axes = " and ".join(AXES[a].split(" ")[0] for a, _ in found)
    shares = " and ".join(f"{s:.0%}" for _, s in found)
    first = found[0][0]
    unscaled = 2.0 * float(params.I[first, first]) * rate  # the same bound for a gain written without I
    return [f"the {axes} moment changed sign on {shares} of the control ticks: the loop alternates every tick, "
            f"the mark of a rate (derivative) gain too high for a controller called {_n(rate)} times a second. "
            f"With M = I kd (ω_des − ω), kd above 2/dt = {_n(2.0 * rate)} 1/s is unstable at this rate (written "
            f"without I, M = kd (ω_des − ω), kd above 2 I/dt: {_n(unscaled)} N m s about b{first + 1}), although "
            "the same gain is stable in continuous time (as the course's ode45 simulator evaluates a controller)"]


def _swings(angle: np.ndarray, rate: np.ndarray, time: np.ndarray) -> list[tuple[float, float]]:
    """(t, angle) at each turn of an angle: where its rate changes sign."""
    turns = np.flatnonzero(np.sign(rate[1:]) * np.sign(rate[:-1]) < 0) + 1
    return [(float(time[k]), float(angle[k])) for k in turns]


def _growing_oscillation(result, motors: str) -> list[str]:
    """Roll or pitch that swings further each time, before the end."""
    window = _window(result)
    time = np.asarray(result.time, dtype=float)[window]
    euler = np.degrees(np.asarray(result.euler, dtype=float)[window])
    omega = np.asarray(result.omega, dtype=float)[window]
    ok = _finite_rows(euler) & _finite_rows(omega)
    time, euler, omega = time[ok], euler[ok], omega[ok]
    best = None
    for axis in range(2):
        turns = [(t, a) for t, a in _swings(euler[:, axis], omega[:, axis], time) if abs(a) >= 1.0]
        # the last run of alternating swings, each larger than the one before
        run = turns[-1:]
        for prev in reversed(turns[:-1]):
            if prev[1] * run[0][1] < 0 and abs(run[0][1]) >= GROWTH * abs(prev[1]):
                run.insert(0, prev)
            else:
                break
        if len(run) >= 2 and abs(run[-1][1]) >= MIN_SWING_DEG and (best is None or len(run) > len(best[1])):
            best = (axis, run)
    if best is None:
        return []
    axis, run = best
    shown = run[-4:]
    path = ", then ".join(f"{a:+.0f}° at t = {t:.2f} s" for t, a in shown)
    growth = (abs(shown[-1][1]) / abs(shown[0][1])) ** (1.0 / (len(shown) - 1))
    period = 2.0 * (shown[-1][0] - shown[0][0]) / (len(shown) - 1)
    sentence = (f"the attitude oscillated with a growing amplitude: {ANGLE_NAMES[axis]} swung to {path} "
                f"({growth:.1f} times further each swing, a period of about {period:.2f} s)")
    if motors == "first_order":
        sentence += (". This scenario flies the motor lag of the handout's section 3.3 (km = 20 1/s: a rotor "
                     "reaches a new speed only about 50 ms after it is commanded); attitude gains tuned for "
                     "perfect motors, the handout's first approximation, are often too stiff for it: lower the "
                     "attitude gains or lead the lag")
    else:
        sentence += (": the attitude loop is unstable; check its gains against the inertia I (equation 16) and "
                     "that it is several times faster than the position loop")
    return [sentence]


def _thrust(result, params) -> list[str]:
    """A commanded thrust beyond the rotors' range, or below the weight, from the start of the
    flight (read before a crash makes every command extreme)."""
    ticks = max(2, int(round(START_S * float(result.control_rate_hz))))
    cf = np.asarray(result.commanded_thrust, dtype=float)[:ticks]
    cf = cf[np.isfinite(cf)]
    if not len(cf):
        return []
    weight, median = params.weight, float(np.median(cf))
    start = f"in the first {START_S:g} s the commanded thrust F was {_n(median)} N (median)"
    if median > params.maxF:
        return [f"{start}, above the {_n(params.maxF)} N the rotors give at most (the vehicle weighs "
                f"{_n(weight)} N): check the mass, gravity and gains in equation 17, F = m (g + r̈_des,3)"]
    if median < 0.5 * weight:
        return [f"{start}, less than half the vehicle's weight m g = {_n(weight)} N, so the rotors could not "
                "hold it up (equation 17: F = m (g + r̈_des,3))"]
    return []


def explain_flight(result, params, motors: str) -> list[str]:
    """Sentences on why a flight crashed or timed out (empty when nothing stands out).

    Inputs:
        result: reference.SimResult of the flight (per-tick records)
        params: the VehicleParams flown (its rotor limits, arm length, inertia)
        motors: "ideal" or "first_order", the scenario's motor model
    Outputs: list of sentences, most telling first.
    """
    if result is None or len(result.time) < 2:
        return []
    saturation = _saturation(result, params)
    # moments out of scale are the root of what follows from them (a rate loop that alternates,
    # swings that grow): say them first
    unscaled = [s for s in saturation if "not multiplied by the inertia" in s]
    return (_thrust(result, params) + unscaled + _chatter(result, params) + _growing_oscillation(result, motors)
            + [s for s in saturation if s not in unscaled])


def saturation_note(result, params) -> list[str]:
    """For any flight: the saturation sentence, when the rotors were saturated more than a quarter of it."""
    if result is None or len(result.time) < 2:
        return []
    return _saturation(result, params)
