"""Hover: hold one point (and one yaw). At rest from the start; the stop is the point itself.

Flown from an offset start (``simulate(..., initial_state={"pos": ...})``) it is the
handout's hover controller test (section 4.3).
"""
from __future__ import annotations

import numpy as np

from ._base import Trajectory, check_known, number, point3

PARAMETERS = {
    "position": ([0.0, 0.0, 0.0], "m", "the point to hold, [x, y, z]"),
    "yaw": (0.0, "rad", "the yaw to hold"),
}


class Hover(Trajectory):
    name = "hover"

    def __init__(self, **params):
        check_known(self.name, params, PARAMETERS)
        self.position = point3("hover: position", params.get("position", PARAMETERS["position"][0]))
        self.yaw = number("hover: yaw", params.get("yaw", 0.0))
        super().__init__({"position": self.position.tolist(), "yaw": self.yaw})
        self.duration = 0.0

    def _state(self, t):
        return self.position, np.zeros(3), np.zeros(3), self.yaw, 0.0
