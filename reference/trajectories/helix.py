"""Helix: the handout's circle.m task, a helix about a vertical axis.

Defaults are the handout's geometry (section 7.1): radius 5 m about (0, 0, 0),
starting at (5, 0, 0), z rising from 0 to 2.5 m, one counter-clockwise turn
(seen from above), at rest at both ends.
"""
from __future__ import annotations

import math

import numpy as np

from ._base import PathTrajectory, check_known, number, point3

PARAMETERS = {
    "center": ([0.0, 0.0, 0.0], "m", "centre of the helix's first circle, [x, y, z]"),
    "radius": (5.0, "m", "radius"),
    "height": (2.5, "m", "rise in z from start to end (negative descends)"),
    "turns": (1.0, "turns", "number of turns (may be fractional)"),
    "start_angle": (0.0, "rad", "angle of the start point about the axis, from +x"),
    "clockwise": (False, "bool", "turn clockwise seen from above (default counter-clockwise)"),
    "duration": (12.0, "s", "time from start to rest at the end (default 12; or give speed)"),
    "speed": (None, "m/s", "average speed along the helix, instead of duration"),
    "ramp": (None, "s", "time to speed up and to slow down (default: a quarter of the duration)"),
    "yaw": (0.0, "rad or \"tangent\"", "yaw at the start, or \"tangent\": the direction of travel"),
    "yaw_end": (None, "rad", "yaw at the end, reached smoothly (default: the start yaw)"),
}


class Helix(PathTrajectory):
    name = "helix"

    def __init__(self, **params):
        check_known(self.name, params, PARAMETERS)
        d = {k: v[0] for k, v in PARAMETERS.items()}
        self.center = point3("helix: center", params.get("center", d["center"]))
        self.radius = number("helix: radius", params.get("radius", d["radius"]), positive=True)
        self.height = number("helix: height", params.get("height", d["height"]))
        self.turns = number("helix: turns", params.get("turns", d["turns"]), positive=True)
        self.start_angle = number("helix: start_angle", params.get("start_angle", d["start_angle"]))
        clockwise = params.get("clockwise", False)
        if not isinstance(clockwise, bool):
            raise ValueError(f"helix: clockwise must be true or false, got {clockwise!r}")
        self.sweep = (-1.0 if clockwise else 1.0) * 2.0 * math.pi * self.turns  # rad over s in [0, 1]
        super().__init__({"center": self.center.tolist(), "radius": self.radius, "height": self.height,
                          "turns": self.turns, "start_angle": self.start_angle,
                          "clockwise": clockwise,
                          **{k: params[k] for k in ("yaw", "yaw_end") if k in params}})
        self._setup(params, d["duration"], 0.25)

    def point(self, s):
        k, r = self.sweep, self.radius
        th = self.start_angle + k * s
        c, sn = math.cos(th), math.sin(th)
        p = self.center + np.array([r * c, r * sn, self.height * s])
        dp = np.array([-r * sn * k, r * c * k, self.height])
        ddp = np.array([-r * c * k * k, -r * sn * k * k, 0.0])
        return p, dp, ddp
