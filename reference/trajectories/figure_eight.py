"""Figure-eight: a horizontal lemniscate of Gerono shape, x ~ sin(th), y ~ sin(2 th).

p(th) = center + [width/2 sin th, depth/2 sin 2th, climb * s], th = 2 pi loops s.
It starts (and ends) at the centre, where the two lobes cross, at rest. The
path always moves horizontally, so yaw "tangent" (facing the direction of
travel) is smooth.
"""
from __future__ import annotations

import math

import numpy as np

from ._base import PathTrajectory, check_known, number, point3

PARAMETERS = {
    "center": ([0.0, 0.0, 0.0], "m", "where the lobes cross; start and end point, [x, y, z]"),
    "width": (4.0, "m", "extent along x (both lobes)"),
    "depth": (2.0, "m", "extent along y"),
    "loops": (1.0, "loops", "number of times round the whole eight"),
    "climb": (0.0, "m", "rise in z from start to end"),
    "duration": (12.0, "s", "time from start to rest at the end (default 12; or give speed)"),
    "speed": (None, "m/s", "average speed along the path, instead of duration"),
    "ramp": (None, "s", "time to speed up and to slow down (default: a quarter of the duration)"),
    "yaw": (0.0, "rad or \"tangent\"", "yaw at the start, or \"tangent\": the direction of travel"),
    "yaw_end": (None, "rad", "yaw at the end, reached smoothly (default: the start yaw)"),
}


class FigureEight(PathTrajectory):
    name = "figure_eight"

    def __init__(self, **params):
        check_known(self.name, params, PARAMETERS)
        d = {k: v[0] for k, v in PARAMETERS.items()}
        self.center = point3("figure_eight: center", params.get("center", d["center"]))
        self.a = 0.5 * number("figure_eight: width", params.get("width", d["width"]), positive=True)
        self.b = 0.5 * number("figure_eight: depth", params.get("depth", d["depth"]), positive=True)
        self.loops = number("figure_eight: loops", params.get("loops", d["loops"]), positive=True)
        self.climb = number("figure_eight: climb", params.get("climb", d["climb"]))
        self.k = 2.0 * math.pi * self.loops  # rad of th per unit of s
        super().__init__({"center": self.center.tolist(), "width": 2 * self.a, "depth": 2 * self.b,
                          "loops": self.loops, "climb": self.climb,
                          **{k: params[k] for k in ("yaw", "yaw_end") if k in params}})
        self._setup(params, d["duration"], 0.25)

    def point(self, s):
        a, b, k = self.a, self.b, self.k
        th = k * s
        s1, c1 = math.sin(th), math.cos(th)
        s2, c2 = math.sin(2 * th), math.cos(2 * th)
        p = self.center + np.array([a * s1, b * s2, self.climb * s])
        dp = np.array([a * c1 * k, 2 * b * c2 * k, self.climb])
        ddp = np.array([-a * s1 * k * k, -4 * b * s2 * k * k, 0.0])
        return p, dp, ddp
