"""Motor faults: a rotor that can no longer reach its top speed, a motor that responds slowly.

Both start at the first control tick at or after their time and last to the end
of the flight. Rotors are numbered as in the handout (1 on +b1, 2 on +b2, 3 on
-b1, 4 on -b2).

- RotorSpeedCut: the rotor's top speed becomes factor * rotor_speed_max (rpm), so
  its thrust ceiling becomes factor^2 * maxF / 4 (thrust goes with the square of
  the speed). Commands above it are clamped, like any saturated command. Should
  the ceiling fall below the rotor's minimum speed, the minimum falls with it.
- MotorGainDrop: the motor's gain becomes factor * km (1/s): the first-order lag
  d(w)/dt = km (w_des - w) of that rotor slows, its time constant 1/km growing by
  1 / factor. Needs first-order motors (ideal ones have no lag to slow).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

ROTORS = (1, 2, 3, 4)


@dataclass(frozen=True)
class _MotorFault:
    """A fault of rotor ``rotor`` (1..4) by ``factor`` (0..1] from ``time`` (s)."""

    rotor: int
    factor: float
    time: float = 0.0
    kind = "a motor fault"

    def __post_init__(self):
        if self.rotor not in ROTORS:
            raise ValueError(f"{self.kind}: rotor must be 1, 2, 3 or 4, got {self.rotor!r}")
        if not 0.0 < self.factor <= 1.0:
            raise ValueError(f"{self.kind}: factor must be above 0 and at most 1, got {self.factor!r}")
        if not (self.time >= 0.0 and math.isfinite(self.time)):
            raise ValueError(f"{self.kind}: time must be a finite number of seconds from 0, got {self.time!r}")


@dataclass(frozen=True)
class RotorSpeedCut(_MotorFault):
    """Rotor ``rotor`` reaches at most ``factor`` of its top speed from ``time`` (s)."""

    kind = "a rotor speed cut"


@dataclass(frozen=True)
class MotorGainDrop(_MotorFault):
    """Rotor ``rotor`` follows its command with ``factor`` times km from ``time`` (s)."""

    kind = "a motor gain drop"


def first_tick(time: float, dt: float) -> int:
    """Index of the first control tick (period dt, s) at or after ``time`` (s)."""
    # the tolerance absorbs time / dt landing a rounding error above a whole number
    return max(0, math.ceil(time / dt - 1e-9))
