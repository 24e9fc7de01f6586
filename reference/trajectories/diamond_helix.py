"""Diamond helix: the handout's diamond.m task.

Four straight edges through the corners (0, 0), (h/2, h/2), (0, h), (-h/2, h/2)
of the yz projection and back to (0, 0), while x advances evenly from the start
by ``length`` in all. Defaults are the handout's (section 7.1): h = 2 sqrt(2),
so the corners are (0,0,0), (0,sqrt2,sqrt2), (0,0,2 sqrt2), (0,-sqrt2,sqrt2),
and x goes from 0 to 1, ending at rest at (1, 0, 0).

The path turns sharply at each corner, so the trajectory comes to rest there:
each edge takes a quarter of the duration with its own smooth speed-up and
slow-down. (Rounding the corners instead would leave the diamond.)
"""
from __future__ import annotations

import math

import numpy as np

from ._base import SmoothRamp, Trajectory, check_known, number, point3, ramp_time, timing, \
    yaw_setting

PARAMETERS = {
    "start": ([0.0, 0.0, 0.0], "m", "first corner, also the stop's yz, [x, y, z]"),
    "height": (2.0 * math.sqrt(2.0), "m", "extent of the diamond along z (and along y)"),
    "length": (1.0, "m", "advance along x from start to end"),
    "duration": (8.0, "s", "time from start to rest at the end (default 8; or give speed)"),
    "speed": (None, "m/s", "average speed along the edges, instead of duration"),
    "ramp": (None, "s", "time to speed up and to slow down on each edge (default: half an edge's time)"),
    "yaw": (0.0, "rad", "the yaw to hold (the heading jumps at corners, so no \"tangent\")"),
}

_SHAPE_YZ = ((0.0, 0.0), (0.5, 0.5), (0.0, 1.0), (-0.5, 0.5), (0.0, 0.0))  # in units of height


class DiamondHelix(Trajectory):
    name = "diamond_helix"

    def __init__(self, **params):
        check_known(self.name, params, PARAMETERS)
        d = {k: v[0] for k, v in PARAMETERS.items()}
        self.start = point3("diamond_helix: start", params.get("start", d["start"]))
        h = number("diamond_helix: height", params.get("height", d["height"]), positive=True)
        length = number("diamond_helix: length", params.get("length", d["length"]))
        self.corners = [self.start + np.array([length * i / 4.0, h * y, h * z])
                        for i, (y, z) in enumerate(_SHAPE_YZ)]
        edge = float(np.linalg.norm(self.corners[1] - self.corners[0]))
        self.duration = timing(self.name, params, 4.0 * edge, d["duration"])
        self.edge_time = self.duration / 4.0
        self.scaling = SmoothRamp(self.edge_time, ramp_time(self.name, params, self.edge_time, 0.5))
        self.yaw = yaw_setting(self.name, params, allow_tangent=False)
        super().__init__({"start": self.start.tolist(), "height": h, "length": length,
                          "duration": self.duration, "ramp": self.scaling.ramp, "yaw": self.yaw})

    def _state(self, t):
        i = min(3, int(t // self.edge_time))
        a, b = self.corners[i], self.corners[i + 1]
        s, sd, sdd = self.scaling(t - i * self.edge_time)
        return a + (b - a) * s, (b - a) * sd, (b - a) * sdd, self.yaw, 0.0
