"""Smooth path through a list of waypoints: minimum-snap (or minimum-jerk) polynomials.

It passes through every waypoint, starts and ends at rest, and its
acceleration (and, for minimum snap, jerk, snap and beyond) is continuous at
the waypoints. Each segment's time is proportional to its length, so
``speed`` is the average speed over the whole path.

Yaw: a number (held), a list with one yaw per waypoint (rad, interpolated by
the same kind of polynomial, at rest at the ends), or "tangent": at each
waypoint the heading of the adjacent segments (their mean at interior
waypoints; a vertical segment takes its neighbour's), interpolated smoothly.
"""
from __future__ import annotations

import math

import numpy as np

from ._base import Trajectory, check_known, number, timing
from ._polynomial import PiecewisePolynomial

PARAMETERS = {
    "points": ([[0.0, 0.0, 0.0], [1.0, 0.0, 1.0], [2.0, 1.0, 1.0]], "m",
               "waypoints [[x, y, z], ...], at least two; the first is the start, the last the stop"),
    "speed": (None, "m/s", "average speed along the path (default 1 m/s; or give duration)"),
    "duration": (None, "s", "time from the first waypoint to rest at the last, instead of speed"),
    "order": ("snap", "", "\"snap\" (degree-7 segments) or \"jerk\" (degree 5)"),
    "yaw": (0.0, "rad, list of rad, or \"tangent\"", "yaw held, yaw at each waypoint, or the heading"),
}

_ORDERS = {"jerk": 3, "snap": 4}


def _points(value) -> np.ndarray:
    try:
        pts = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"waypoints: points must be a list of [x, y, z] in m, got {value!r}") from None
    if pts.ndim != 2 or pts.shape[1] != 3 or len(pts) < 2:
        raise ValueError("waypoints: points must be a list of at least two [x, y, z] in m, "
                         f"got shape {pts.shape}")
    if not np.all(np.isfinite(pts)):
        raise ValueError("waypoints: points must be finite numbers")
    return pts


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def tangent_yaws(pts: np.ndarray) -> np.ndarray:
    """Yaw at each waypoint (rad) from the headings of the adjacent segments, unwrapped."""
    d = np.diff(pts, axis=0)
    heading = [math.atan2(v[1], v[0]) if math.hypot(v[0], v[1]) > 1e-9 else None for v in d]
    if all(h is None for h in heading):
        raise ValueError("waypoints: yaw \"tangent\" needs some horizontal motion; the path is "
                         "vertical, so give yaw as a number")
    for order in (range(len(heading)), reversed(range(len(heading)))):  # fill vertical segments
        last = None
        for i in order:
            if heading[i] is None:
                heading[i] = last
            last = heading[i]
    yaws = [heading[0]]
    for i in range(1, len(pts) - 1):
        yaws.append(heading[i - 1] + 0.5 * _wrap(heading[i] - heading[i - 1]))
    yaws.append(heading[-1])
    out = [yaws[0]]
    for y in yaws[1:]:
        out.append(out[-1] + _wrap(y - out[-1]))
    return np.array(out)


class Waypoints(Trajectory):
    name = "waypoints"

    def __init__(self, **params):
        check_known(self.name, params, PARAMETERS)
        pts = _points(params.get("points", PARAMETERS["points"][0]))
        lengths = np.linalg.norm(np.diff(pts, axis=0), axis=1)
        if np.any(lengths == 0.0):
            i = int(np.argmax(lengths == 0.0))
            raise ValueError(f"waypoints: points {i} and {i + 1} are the same; remove the repeat")
        order = params.get("order", "snap")
        if order not in _ORDERS:
            raise ValueError(f"waypoints: order must be \"snap\" or \"jerk\", got {order!r}")
        total = float(lengths.sum())
        if params.get("speed") is None and params.get("duration") is None:
            params = {**params, "speed": 1.0}
        self.duration = timing(self.name, params, total, 0.0)
        yaw = params.get("yaw", 0.0)
        if isinstance(yaw, str):
            if yaw != "tangent":
                raise ValueError(f"waypoints: yaw must be a number, a list or \"tangent\", got {yaw!r}")
            yaws = tangent_yaws(pts)
        elif isinstance(yaw, (list, tuple, np.ndarray)):
            yaws = np.array([number(f"waypoints: yaw[{i}]", y) for i, y in enumerate(yaw)])
            if len(yaws) != len(pts):
                raise ValueError(f"waypoints: yaw lists {len(yaws)} angles for {len(pts)} points; "
                                 "give one yaw per waypoint")
        else:
            yaws = np.full(len(pts), number("waypoints: yaw", yaw))
        self.points = pts
        self.yaws = yaws
        self.waypoint_times = np.concatenate([[0.0], np.cumsum(lengths)]) * (self.duration / total)
        values = np.column_stack([pts, yaws])
        self.poly = PiecewisePolynomial(values, np.diff(self.waypoint_times), _ORDERS[order])
        super().__init__({"points": pts.tolist(), "duration": self.duration, "order": order,
                          "yaw": yaw if isinstance(yaw, str) else yaws.tolist()})

    def _state(self, t):
        if t <= 0.0:
            return self.points[0], np.zeros(3), np.zeros(3), float(self.yaws[0]), 0.0
        if t >= self.duration:
            return self.points[-1], np.zeros(3), np.zeros(3), float(self.yaws[-1]), 0.0
        v, d, dd = self.poly(t)
        return v[:3], d[:3], dd[:3], float(v[3]), float(d[3])
