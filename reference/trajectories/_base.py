"""What every reference trajectory shares: the output dict, time scaling, yaw, parameter checks.

A trajectory is a callable ``traj(t, qn=0) -> dict`` in the student API:
    pos, m (3,); vel, m/s (3,); acc, m/s^2 (3,); yaw, rad; yawdot, rad/s.
It starts at rest at t = 0, comes to rest at ``traj.duration`` (s) and stays
there; t = inf (and any t past the duration) gives the stop, at rest. Times
before 0 give the start. ``traj.desired(t)`` gives the same state as the 11
floats of ``reference.student_api`` (pos, vel, acc, yaw, yawdot), the form
``reference.loop.fly`` takes for a grader-owned trajectory.
"""
from __future__ import annotations

import math
import numbers

import numpy as np


class Trajectory:
    """Base class. Subclasses set ``name``, ``duration`` (s) and implement ``_state(t)``.

    ``_state(t)`` is called only for 0 <= t < duration and returns
    (pos (3,), vel (3,), acc (3,), yaw, yawdot) in m, m/s, m/s^2, rad, rad/s.
    """

    name = "trajectory"
    duration = 0.0

    def __init__(self, params: dict):
        self.params = dict(params)  # the resolved parameters, defaults filled in

    def __call__(self, t, qn=0) -> dict:
        pos, vel, acc, yaw, yawdot = self._at(t)
        return {"pos": pos, "vel": vel, "acc": acc, "yaw": yaw, "yawdot": yawdot}

    def desired(self, t) -> np.ndarray:
        """The state at t (s) as the 11 floats pos, vel, acc, yaw, yawdot."""
        # Called once per control tick: the parts are written into one array as
        # they come, without _at's copies and a concatenate (the same float64 values).
        pos, vel, acc, yaw, yawdot = self._clamped(t)
        out = np.empty(11)
        out[0:3], out[3:6], out[6:9], out[9], out[10] = pos, vel, acc, yaw, yawdot
        return out

    def _at(self, t):
        pos, vel, acc, yaw, yawdot = self._clamped(t)
        return (np.array(pos, dtype=float), np.array(vel, dtype=float), np.array(acc, dtype=float),
                float(yaw), float(yawdot))

    def _clamped(self, t):
        """_state(t), or the rest state at the nearer end outside [0, duration); as computed."""
        t = float(t)
        if math.isnan(t):
            raise ValueError(f"{self.name}: time t is NaN; pass a time in seconds or inf for the stop")
        if t >= self.duration:
            return self._rest(self.duration)
        if t <= 0.0:
            return self._rest(0.0)
        return self._state(t)

    def _rest(self, t):
        """At rest at time t (0 or the duration): position and yaw only."""
        pos, _, _, yaw, _ = self._state(t)
        return np.array(pos, dtype=float), np.zeros(3), np.zeros(3), float(yaw), 0.0

    def __repr__(self):
        args = ", ".join(f"{k}={v!r}" for k, v in self.params.items())
        return f"{self.name}({args})"


# ----- time scaling -----------------------------------------------------------
class SmoothRamp:
    """Progress s(t) from 0 to 1 over T seconds: speed up, cruise, slow down.

    The rate ds/dt rises from 0 to its cruise value over ``ramp`` seconds along
    the quintic smoothstep 10x^3 - 15x^4 + 6x^5 (whose first two derivatives
    vanish at both ends), holds, and falls the same way. So s has continuous
    derivatives up to the third (position, velocity, acceleration and jerk of a
    path p(s) are continuous), and ds/dt = d2s/dt2 = d3s/dt3 = 0 at both ends.
    With ramp = T/2 there is no cruise; that choice gives the least peak
    acceleration, a short ramp the least peak speed.

    Inputs: T, s; ramp, s, in (0, T/2].
    """

    def __init__(self, T: float, ramp: float):
        self.T = float(T)
        self.ramp = float(ramp)
        self.rate = 1.0 / (self.T - self.ramp)  # cruise ds/dt, 1/s

    def _up(self, t):
        """(s, ds/dt, d2s/dt2) while speeding up, 0 <= t <= ramp."""
        Ta, c = self.ramp, self.rate
        x = t / Ta
        x2 = x * x
        x3 = x2 * x
        s = c * Ta * x2 * x2 * (2.5 - 3.0 * x + x2)        # c Ta * integral of smoothstep
        sd = c * x3 * (10.0 - 15.0 * x + 6.0 * x2)           # c * smoothstep(x)
        sdd = c / Ta * 30.0 * x2 * (1.0 - x) * (1.0 - x)     # c/Ta * smoothstep'(x)
        return s, sd, sdd

    def __call__(self, t: float):
        """(s, ds/dt in 1/s, d2s/dt2 in 1/s^2) at t (s), clamped to [0, T]."""
        T, Ta, c = self.T, self.ramp, self.rate
        if t <= 0.0:
            return 0.0, 0.0, 0.0
        if t >= T:
            return 1.0, 0.0, 0.0
        if t < Ta:
            return self._up(t)
        if t <= T - Ta:
            return c * (0.5 * Ta + (t - Ta)), c, 0.0
        s, sd, sdd = self._up(T - t)
        return 1.0 - s, sd, -sdd


def path_length(point, n: int = 4096) -> float:
    """Length of p(s), s in [0, 1], m: composite Simpson's rule on |dp/ds| (fixed nodes, deterministic)."""
    s = np.linspace(0.0, 1.0, n + 1)
    speed = np.array([np.linalg.norm(point(float(v))[1]) for v in s])
    w = np.ones(n + 1)
    w[1:-1:2] = 4.0
    w[2:-1:2] = 2.0
    return float(np.dot(w, speed) / (3.0 * n))


# ----- yaw ----------------------------------------------------------------------
class TangentYaw:
    """Yaw along the path's horizontal heading atan2(dy/ds, dx/ds), kept continuous.

    atan2 alone jumps by 2 pi; a table of the unwrapped heading on a fine grid of s
    picks the right branch, and the value itself stays the closed-form atan2.
    Needs the horizontal part of dp/ds to be non-zero everywhere.
    """

    def __init__(self, point, name: str, n: int = 2048):
        self.grid = np.linspace(0.0, 1.0, n + 1)
        heads = []
        for s in self.grid:
            d = point(float(s))[1]
            if math.hypot(d[0], d[1]) < 1e-9:
                raise ValueError(f"{name}: yaw 'tangent' needs a path that always moves horizontally "
                                 f"(it is vertical or still at progress s = {s:.3f}); give yaw as a number")
            heads.append(math.atan2(d[1], d[0]))
        self.table = np.unwrap(np.array(heads))

    def __call__(self, s: float, dp, ddp, sd: float):
        """yaw (rad) and yawdot (rad/s) at progress s with dp/ds, d2p/ds2 and ds/dt."""
        raw = math.atan2(dp[1], dp[0])
        near = float(np.interp(s, self.grid, self.table))
        yaw = raw + 2.0 * math.pi * round((near - raw) / (2.0 * math.pi))
        rate_s = (dp[0] * ddp[1] - dp[1] * ddp[0]) / (dp[0] * dp[0] + dp[1] * dp[1])
        return yaw, rate_s * sd


# ----- parameter checks ----------------------------------------------------------
def number(name: str, value, *, positive: bool = False, nonnegative: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real) or not math.isfinite(value):
        raise ValueError(f"{name} must be a finite number, got {value!r}")
    if positive and value <= 0:
        raise ValueError(f"{name} must be greater than 0, got {value!r}")
    if nonnegative and value < 0:
        raise ValueError(f"{name} must be 0 or more, got {value!r}")
    return float(value)


def point3(name: str, value) -> np.ndarray:
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be three numbers [x, y, z] in m, got {value!r}") from None
    if arr.shape != (3,) or not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be three finite numbers [x, y, z] in m, got {value!r}")
    return arr


def timing(name: str, params: dict, length: float, default_duration: float) -> float:
    """Duration (s) from ``duration`` or ``speed`` (average m/s over the path length), not both."""
    duration, speed = params.get("duration"), params.get("speed")
    if duration is not None and speed is not None:
        raise ValueError(f"{name}: give either duration (s) or speed (m/s), not both")
    if speed is not None:
        speed = number(f"{name}: speed", speed, positive=True)
        if length <= 0:
            raise ValueError(f"{name}: speed needs a path of non-zero length; give duration instead")
        return length / speed
    if duration is not None:
        return number(f"{name}: duration", duration, positive=True)
    return float(default_duration)


def ramp_time(name: str, params: dict, duration: float, default_fraction: float) -> float:
    ramp = params.get("ramp")
    if ramp is None:
        return default_fraction * duration
    ramp = number(f"{name}: ramp", ramp, positive=True)
    if ramp > 0.5 * duration:
        raise ValueError(f"{name}: ramp ({ramp:g} s) must be at most half the duration "
                         f"({duration:g} s); shorten it or lengthen the trajectory")
    return ramp


def yaw_setting(name: str, params: dict, allow_tangent: bool = True):
    """The ``yaw`` parameter: a number (rad) or "tangent"; gives a float or the string."""
    yaw = params.get("yaw", 0.0)
    if isinstance(yaw, str):
        if yaw != "tangent":
            raise ValueError(f"{name}: yaw must be a number (rad) or \"tangent\", got {yaw!r}")
        if not allow_tangent:
            raise ValueError(f"{name}: yaw \"tangent\" is not available here (its heading is not "
                             "smooth); give yaw as a number in rad")
        return yaw
    return number(f"{name}: yaw", yaw)


class YawProfile:
    """Yaw of a closed-form path, from the ``yaw`` and ``yaw_end`` parameters.

    yaw a number, no yaw_end: held constant (rad).
    yaw a number and yaw_end a number: turns from one to the other with the
        path's progress s(t), so it too starts and ends at rest.
    yaw "tangent": the path's horizontal heading (``TangentYaw``).
    """

    def __init__(self, name: str, params: dict, point, allow_tangent: bool = True):
        self.start = yaw_setting(name, params, allow_tangent)
        end = params.get("yaw_end")
        if self.start == "tangent":
            if end is not None:
                raise ValueError(f"{name}: yaw_end cannot be combined with yaw \"tangent\"; drop yaw_end")
            self.tangent = TangentYaw(point, name)
        else:
            self.tangent = None
            self.end = self.start if end is None else number(f"{name}: yaw_end", end)

    def __call__(self, s, dp, ddp, sd):
        """yaw (rad), yawdot (rad/s) at progress s with dp/ds, d2p/ds2, ds/dt (1/s)."""
        if self.tangent is not None:
            return self.tangent(s, dp, ddp, sd)
        return self.start + (self.end - self.start) * s, (self.end - self.start) * sd


def check_known(name: str, params: dict, known) -> None:
    unknown = sorted(set(params) - set(known))
    if unknown:
        raise ValueError(f"trajectory {name!r} has no parameter {unknown[0]!r}; "
                         f"its parameters are: {', '.join(known)}")


class PathTrajectory(Trajectory):
    """A closed-form path p(s), s in [0, 1], timed by a SmoothRamp, with a YawProfile.

    Subclasses define ``point(s) -> (p, dp/ds, d2p/ds2)`` and call ``_setup``.
    """

    def _setup(self, params: dict, default_duration: float, default_ramp_fraction: float,
               allow_tangent: bool = True):
        self.length = path_length(self.point)
        self.duration = timing(self.name, params, self.length, default_duration)
        self.scaling = SmoothRamp(self.duration, ramp_time(self.name, params, self.duration,
                                                           default_ramp_fraction))
        self.yaw = YawProfile(self.name, params, self.point, allow_tangent)
        self.params.update(duration=self.duration, ramp=self.scaling.ramp)

    def _state(self, t):
        s, sd, sdd = self.scaling(t)
        p, dp, ddp = self.point(s)
        yaw, yawdot = self.yaw(s, dp, ddp, sd)
        return p, dp * sd, ddp * (sd * sd) + dp * sdd, yaw, yawdot
