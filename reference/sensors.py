"""What the controller sees: seeded sensor noise, a random-walk bias, and a measurement delay.

The loop owns the true state and scores it; a SensedPilot stands between the loop
and the pilot and hands the controller a measurement instead:

    seen(k) = true(k - N) + bias(k) + sigma * n(k)

with N the state delay in control ticks (for the first N ticks the controller
sees the initial state), n(k) independent standard normal numbers and bias(k) a
random walk that starts at 0 and takes one step per tick after the first,
bias(k) = bias(k - 1) + walk * sqrt(dt) * m(k). The fields are position (m),
velocity (m/s), the Z-X-Y Euler angles (rad) and the body rates (rad/s); the
standard deviations sigma are per field (the same on each axis), the random walk
intensities ``walk`` in the field's unit per square-root second.

The attitude is perturbed once, on the Euler angles, and everything the
controller receives about it is derived from that one perturbed attitude: the
quaternion is the perturbed angles' (its sign kept on the true quaternion's
side), and the Euler angles are read back from that quaternion, as the loop
reads them from the true one. So ``qd.euler``, ``qd.quat`` and ``qd.rot`` always
agree with each other.

Randomness: numpy's PCG64 generators from ``numpy.random.SeedSequence(seed)``,
spawned into two streams, the white noise first, the bias second. Each tick
draws 12 standard normal numbers from the first, in the fixed order pos x, y, z,
vel x, y, z, roll, pitch, yaw, p, q, r, and (with a bias, after the first tick)
12 from the second in the same order. Fields whose sigma is 0 draw theirs too, so
changing one field's noise never changes another's. The same seed gives the
same flight bit for bit (with the same numpy: numpy keeps its bit generators'
streams stable, not always its distributions').
"""
from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from .rotations import euler_of_quat

FIELDS = ("pos", "vel", "euler", "omega")
UNITS = {"pos": "m", "vel": "m/s", "euler": "rad", "omega": "rad/s"}
_BLOCK = 512  # ticks of normal numbers drawn at once (the same numbers as one tick at a time)


@dataclass(frozen=True)
class SensorNoise:
    """Noise on the state the controller sees.

    seed: a whole number; sigma: field -> standard deviation (pos m, vel m/s,
    euler rad, omega rad/s), missing fields 0; walk: field -> random-walk
    intensity of the bias (the field's unit per sqrt(s)), missing fields 0.
    """

    seed: int
    sigma: dict = field(default_factory=dict)
    walk: dict = field(default_factory=dict)

    def __post_init__(self):
        for name, values in (("sigma", self.sigma), ("walk", self.walk)):
            unknown = set(values) - set(FIELDS)
            if unknown:
                raise ValueError(f"sensor noise {name} has unknown fields {sorted(unknown)}; known: {FIELDS}")
            bad = {k: v for k, v in values.items() if not (v >= 0 and math.isfinite(v))}
            if bad:
                raise ValueError(f"sensor noise {name} must be finite and at least 0, got {bad}")

    def per_value(self, values: dict, scale: float = 1.0) -> tuple:
        """The 12 per-value numbers (pos x y z, vel, euler, omega) of a field -> number dict, times scale."""
        return tuple(float(values.get(f, 0.0)) * scale for f in FIELDS for _ in range(3))


def quat_of_euler(roll: float, pitch: float, yaw: float) -> tuple:
    """The unit quaternion (w, x, y, z) of Z-X-Y Euler angles (rad): R = Rz(yaw) Rx(roll) Ry(pitch).

    The product qz(yaw) qx(roll) qy(pitch) written out on floats (``rotations.euler_to_quat``
    builds the matrix first; this is the per-tick form).
    """
    cz, sz = math.cos(0.5 * yaw), math.sin(0.5 * yaw)
    cx, sx = math.cos(0.5 * roll), math.sin(0.5 * roll)
    cy, sy = math.cos(0.5 * pitch), math.sin(0.5 * pitch)
    return (cz * cx * cy - sz * sx * sy,
            cz * sx * cy - sz * cx * sy,
            cz * cx * sy + sz * sx * cy,
            cz * sx * sy + sz * cx * cy)


class _Normals:
    """Rows of 12 standard normal numbers from one generator, drawn a block at a time."""

    def __init__(self, generator: np.random.Generator):
        self.generator = generator
        self.rows: list = []
        self.i = 0

    def next(self) -> list:
        if self.i == len(self.rows):
            self.rows = self.generator.standard_normal((_BLOCK, 12)).tolist()
            self.i = 0
        row = self.rows[self.i]
        self.i += 1
        return row


class SensedPilot:
    """A pilot (``reference.pilot``) that receives a delayed and noisy measurement of the state.

    Inputs: pilot, the pilot to wrap; dt, the control period, s; noise, a
    SensorNoise or None; state_ticks, the measurement delay in control ticks.
    ``seen`` collects, per tick, the 16 numbers the pilot was given: state (13,)
    as in ``reference.student_api`` and euler (3,).
    """

    def __init__(self, pilot, dt: float, noise: SensorNoise | None, state_ticks: int = 0):
        self.pilot = pilot
        self.owns_trajectory = pilot.owns_trajectory
        self.seen: list = []
        self._history = deque(maxlen=state_ticks + 1) if state_ticks > 0 else None
        self._noise = noise
        if noise is not None:
            white, walk = np.random.SeedSequence(int(noise.seed)).spawn(2)
            self._white = _Normals(np.random.Generator(np.random.PCG64(white)))
            self._sigma = noise.per_value(noise.sigma)
            self._step = noise.per_value(noise.walk, math.sqrt(dt))
            self._walk = _Normals(np.random.Generator(np.random.PCG64(walk))) if any(self._step) else None
            self._bias = [0.0] * 12
            self._first = True

    # the rest of the pilot seam passes straight through
    def endpoints(self):
        return self.pilot.endpoints()

    def sample(self, times):
        return self.pilot.sample(times)

    def close(self):
        self.pilot.close()

    def __getattr__(self, name):
        return getattr(self.pilot, name)

    def tick(self, t, state, euler, desired):
        if self._history is not None:
            self._history.append((state, euler))
            state, euler = self._history[0]  # N ticks old once the history is full, else the first
        if self._noise is not None:
            state, euler = self._measure(state, euler)
        self.seen.append((*state, *euler))
        return self.pilot.tick(t, state, euler, desired)

    def _measure(self, state, euler) -> tuple:
        n = self._white.next()
        bias = self._bias
        if self._walk is not None:
            if self._first:
                self._first = False
            else:
                m = self._walk.next()
                bias = self._bias = [b + s * x for b, s, x in zip(bias, self._step, m)]
        true = (*state[0:6], *euler, *state[10:13])
        v = [x + s * e + b for x, s, e, b in zip(true, self._sigma, n, bias)]
        qw, qx, qy, qz = quat_of_euler(v[6], v[7], v[8])
        if qw * state[6] + qx * state[7] + qy * state[8] + qz * state[9] < 0.0:
            qw, qx, qy, qz = -qw, -qx, -qy, -qz
        seen_euler = euler_of_quat(qw, qx, qy, qz)
        return [*v[0:6], qw, qx, qy, qz, *v[9:12]], seen_euler
