"""The Nano+ in a disturbed world: wind, motor faults and a late command, on top of the plain dynamics.

``reference.loop.fly`` uses a DisturbedPlant only when the scenario's World acts
on the vehicle; a calm flight runs on NanoplusDynamics itself and pays nothing
for what is here. The interface is NanoplusDynamics's, with the control tick's
index k as the last argument of rotor_command and advance (t = k dt).

- Wind (``reference.wind``): its force enters the translational equation,
  m dv/dt = ... + F_air(t, v), at every RK4 stage with the stage's time and
  velocity, so the integrator keeps its order (the force is smooth in t and v).
- Command delay: the (F, M) the controller returned at tick k takes effect at
  tick k + N; it is mixed and limited when it takes effect (as the vehicle's own
  mixer would, after the link). For the first N ticks the rotors are commanded
  to keep their initial speeds.
- Motor faults (``reference.faults``): per-rotor thrust limits and motor gains
  that change at their first tick.
"""
from __future__ import annotations

import math
from collections import deque

from .dynamics import IDEAL, NanoplusDynamics
from .faults import MotorGainDrop, RotorSpeedCut, first_tick


def _slowed(rates, rotor: int, km: float):
    """The rates closure of NanoplusDynamics with rotor ``rotor`` (1..4) following its command with gain km (1/s).

    The arguments are (qw, qx, qy, qz, p, q, r, w1..w4, d1..d4) and the derivatives
    (vel 3, quat 4, omega 3, rotors 4), so rotor i's speed is argument 6 + i, its
    command 10 + i and its derivative 9 + i. Only a faulty flight pays for the wrapper.
    """
    w_at, d_at, out_at = 6 + rotor, 10 + rotor, 9 + rotor

    def slowed(*args):
        out = list(rates(*args))
        out[out_at] = km * (args[d_at] - args[w_at])
        return out

    return slowed


class DisturbedPlant(NanoplusDynamics):
    """NanoplusDynamics with a World's wind, motor faults and command delay.

    Inputs: params, VehicleParams; motors, "first_order" or "ideal"; world, a
    ``reference.world.World``; dt, the control period, s.
    """

    def __init__(self, params, motors: str, world, dt: float):
        super().__init__(params, motors)
        self.dt = float(dt)
        self.wind = world.wind
        self._inv_m = 1.0 / self.m
        self._pending = deque([None] * world.command_ticks) if world.command_ticks else None
        self._initial_speeds = None
        self._limits_from, self._limits_after = self._speed_cut(world.speed_cut)
        self._rates_from, self._rates_after = self._gain_drop(params, motors, world.km_drop)
        self._rates_before = self._rates

    def _speed_cut(self, cut: RotorSpeedCut | None):
        """(first tick, per-rotor (f_min, f_max) in N from then on), or (None, None)."""
        if cut is None:
            return None, None
        f_max = [self.f_max] * 4
        f_min = [self.f_min] * 4
        i = cut.rotor - 1
        f_max[i] = cut.factor ** 2 * self.f_max  # thrust goes with the square of the speed
        f_min[i] = min(self.f_min, f_max[i])
        return first_tick(cut.time, self.dt), tuple(zip(f_min, f_max))

    def _gain_drop(self, params, motors, drop: MotorGainDrop | None):
        """(first tick, the rates closure with that rotor's km lowered), or (None, None)."""
        if drop is None:
            return None, None
        if motors == IDEAL:
            raise ValueError("a motor gain drop needs first-order motors: ideal ones have no lag")
        return first_tick(drop.time, self.dt), _slowed(self._rates, drop.rotor, drop.factor * self.km)

    # ----- commands to rotors -----------------------------------------------------
    def start(self, s) -> None:
        """Remember the initial rotor speeds (rpm), which a delayed command holds until it arrives."""
        self._initial_speeds = list(s[13:17])

    def rotor_command(self, F: float, M, k: int = 0) -> tuple:
        """The rotor speeds (rpm) commanded at tick k, and how many rotors were clamped."""
        if self._pending is not None:
            self._pending.append((F, M))
            command = self._pending.popleft()
            if command is None:
                if self._initial_speeds is None:
                    raise RuntimeError("DisturbedPlant.start(state) must be called before the first tick")
                return list(self._initial_speeds), 0
            F, M = command
        if self._limits_from is None or k < self._limits_from:
            return super().rotor_command(F, M)
        return self._limited_command(F, M, self._limits_after)

    def speed_command(self, speeds, k: int = 0) -> tuple:
        """NanoplusDynamics.speed_command through the command delay and a rotor's speed cut."""
        if self._pending is not None:
            self._pending.append(("speeds", list(speeds)))
            command = self._pending.popleft()
            if command is None:
                if self._initial_speeds is None:
                    raise RuntimeError("DisturbedPlant.start(state) must be called before the first tick")
                return list(self._initial_speeds), 0
            speeds = command[1]
        clipped, n_sat = super().speed_command(speeds, k)
        if self._limits_from is not None and k >= self._limits_from:
            for i, (_, f_hi) in enumerate(self._limits_after):
                top = math.sqrt(f_hi / self.kF)
                if clipped[i] > top:
                    clipped[i], n_sat = top, n_sat + 1
        return clipped, n_sat

    def _limited_command(self, F, M, limits) -> tuple:
        """NanoplusDynamics.rotor_command with a thrust range (N) per rotor."""
        u = (float(F), float(M[0]), float(M[1]), float(M[2]))
        big = max(map(abs, u))
        if big > 1e100:  # as in rotor_command: keeps the direction, avoids inf - inf
            u = tuple(v * (1e100 / big) for v in u)
        speeds, n_sat = [], 0
        for row, (lo, hi) in zip(self.unmix, limits):
            f = sum(r * v for r, v in zip(row, u))
            if f < lo or f > hi:
                f, n_sat = (lo if f < lo else hi), n_sat + 1
            speeds.append(math.sqrt(f / self.kF))
        return speeds, n_sat

    # ----- integration -----------------------------------------------------------------
    def advance(self, s, w_des, dt: float, substeps: int, k: int = 0) -> list:
        """Hold w_des (rpm) over the tick k -> k + 1 of length dt (s), in equal RK4 substeps."""
        if self._rates_from is not None:
            self._rates = self._rates_after if k >= self._rates_from else self._rates_before
        if self.wind is None:
            return super().advance(s, w_des, dt, substeps)
        if self.motors == IDEAL:
            s = s[:13] + list(w_des)
        h = dt / substeps
        t0 = k * dt
        for i in range(substeps):
            s = self._forced_step(s, w_des, t0 + i * h, h)
        return s

    def derivative_at(self, t: float, s, w_des) -> list:
        """ds/dt at time t (s): the plain equations plus the air's force on the translation."""
        d = self._rates(*s[6:17], *w_des)
        fx, fy, fz = self.wind.force(t, s[3], s[4], s[5])
        a = self._inv_m
        return [s[3], s[4], s[5], d[0] + a * fx, d[1] + a * fy, d[2] + a * fz, *d[3:]]

    def _forced_step(self, s, w_des, t: float, h: float) -> list:
        """One classical RK4 step from time t (s) of length h (s); the quaternion renormalised after it."""
        f = self.derivative_at
        hh = 0.5 * h
        k1 = f(t, s, w_des)
        k2 = f(t + hh, [u + hh * d for u, d in zip(s, k1)], w_des)
        k3 = f(t + hh, [u + hh * d for u, d in zip(s, k2)], w_des)
        k4 = f(t + h, [u + h * d for u, d in zip(s, k3)], w_des)
        h6 = h / 6.0
        out = [u + h6 * (a + 2.0 * (b + c) + d) for u, a, b, c, d in zip(s, k1, k2, k3, k4)]
        norm = math.sqrt(sum(v * v for v in out[6:10]))
        out[6:10] = [v / norm for v in out[6:10]]
        return out
