"""Straight line: from one point to another, at rest at both ends."""
from __future__ import annotations

import numpy as np

from ._base import PathTrajectory, check_known, point3

PARAMETERS = {
    "start": ([0.0, 0.0, 0.0], "m", "first point, [x, y, z]"),
    "end": ([2.0, 0.0, 1.0], "m", "last point, [x, y, z]"),
    "duration": (4.0, "s", "time from start to rest at the end (default 4; or give speed)"),
    "speed": (None, "m/s", "average speed over the line, instead of duration"),
    "ramp": (None, "s", "time to speed up and to slow down (default: half the duration, no cruise)"),
    "yaw": (0.0, "rad or \"tangent\"", "yaw at the start, or \"tangent\": the line's heading"),
    "yaw_end": (None, "rad", "yaw at the end, reached smoothly (default: the start yaw)"),
}


class Line(PathTrajectory):
    name = "line"

    def __init__(self, **params):
        check_known(self.name, params, PARAMETERS)
        self.start = point3("line: start", params.get("start", PARAMETERS["start"][0]))
        self.end = point3("line: end", params.get("end", PARAMETERS["end"][0]))
        self.delta = self.end - self.start
        if not np.any(self.delta):
            raise ValueError("line: start and end are the same point; move end, or use hover")
        super().__init__({"start": self.start.tolist(), "end": self.end.tolist(), **{
            k: params[k] for k in ("yaw", "yaw_end") if k in params}})
        self._setup(params, PARAMETERS["duration"][0], 0.5)

    def point(self, s):
        return self.start + self.delta * s, self.delta, np.zeros(3)
