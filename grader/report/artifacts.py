"""What the pipeline hands the report for each public scenario run, beside its results.json entry."""
from __future__ import annotations

from dataclasses import dataclass

from reference.loop import SimResult
from reference.vehicle import nanoplus

_NANOPLUS = nanoplus()
DEFAULT_ROTOR_SPEED_LIMITS = (_NANOPLUS.rotor_speed_min, _NANOPLUS.rotor_speed_max)
DEFAULT_ARM_LENGTH = _NANOPLUS.arm_length
DEFAULT_WEIGHT = _NANOPLUS.weight


@dataclass
class ScenarioArtifacts:
    """The recorded material of one public scenario run.

    Attributes (units):
        result: the recorded flight (reference.loop.SimResult), or None when the
            run failed before flying
        stdout, stderr: the student's captured output, text (capped again for display)
        rotor_speed_limits: (min, max) rotor speed of the scenario's vehicle, rpm
        arm_length: the scenario's vehicle, centre of mass to rotor axis, m (the replay
            draws the arms this long)
        weight: the scenario's vehicle, m g, N (the replay's thrust line is two arm
            lengths at this thrust)
        samples: optional (times, s (K,); desired (K, 11) in the DESIRED layout:
            pos m, vel m/s, acc m/s^2, yaw rad, yawdot rad/s) of the student's
            own trajectory, sampled over its whole duration
    """

    result: SimResult | None
    stdout: str = ""
    stderr: str = ""
    rotor_speed_limits: tuple[float, float] = DEFAULT_ROTOR_SPEED_LIMITS
    samples: tuple | None = None
    arm_length: float = DEFAULT_ARM_LENGTH
    weight: float = DEFAULT_WEIGHT
