"""Reference trajectories: the desired states of scenarios whose trajectory is the grader's.

    from reference import trajectories
    traj = trajectories.make("waypoints", points=[[0, 0, 0], [1, 0, 1], [2, 1, 1]], speed=1.0)
    traj(2.0)          # {"pos": (3,) m, "vel": m/s, "acc": m/s^2, "yaw": rad, "yawdot": rad/s}
    traj(math.inf)     # the stop, at rest
    traj.duration      # s, when it comes to rest
    traj.desired(2.0)  # the same as 11 floats, for reference.loop.fly(trajectory=traj.desired)

Every trajectory starts at rest at t = 0, its vel and acc are the exact time
derivatives of pos (and yawdot of yaw), it is smooth (continuous acceleration
and jerk), and it stays at rest at its end from ``duration`` on. A trajectory
object is also a student-API trajectory, ``traj(t, qn)``, so it can be passed
to ``reference.simulate`` directly.

Names and parameters (``PARAMETERS[name]`` maps each parameter to
(default, unit, meaning); ``describe(name)`` prints them):
    hover          hold a point
    line           straight line between two points
    helix          the handout's circle task (radius 5 m, z 0 to 2.5 m, CCW)
    diamond_helix  the handout's diamond task, at rest at each corner
    figure_eight   a horizontal eight, optionally facing the direction of travel
    waypoints      minimum-snap (or -jerk) polynomials through a list of points
"""
from __future__ import annotations

from . import diamond_helix, figure_eight, helix, hover, line, waypoints
from ._base import Trajectory

_MODULES = {"hover": (hover, hover.Hover), "line": (line, line.Line), "helix": (helix, helix.Helix),
            "diamond_helix": (diamond_helix, diamond_helix.DiamondHelix),
            "figure_eight": (figure_eight, figure_eight.FigureEight),
            "waypoints": (waypoints, waypoints.Waypoints)}
_CLASSES = {name: cls for name, (_, cls) in _MODULES.items()}
NAMES = tuple(_CLASSES)
PARAMETERS = {name: module.PARAMETERS for name, (module, _) in _MODULES.items()}


def make(name: str, **params) -> Trajectory:
    """The reference trajectory ``name`` with these parameters (see PARAMETERS[name]).

    Raises ValueError, naming the parameter and what to change, for an unknown
    name or parameter or a bad value.
    """
    if name not in _CLASSES:
        raise ValueError(f"unknown trajectory {name!r}; the reference trajectories are: "
                         f"{', '.join(NAMES)}")
    return _CLASSES[name](**params)


def describe(name: str) -> str:
    """The parameters of trajectory ``name``, one per line: name, default, unit, meaning."""
    if name not in _CLASSES:
        raise ValueError(f"unknown trajectory {name!r}; the reference trajectories are: "
                         f"{', '.join(NAMES)}")
    lines = [f"{name}:"]
    for key, (default, unit, meaning) in PARAMETERS[name].items():
        lines.append(f"  {key:12s} default {default!r:24s} [{unit}] {meaning}" if unit
                     else f"  {key:12s} default {default!r:24s} {meaning}")
    return "\n".join(lines)


__all__ = ["make", "describe", "NAMES", "PARAMETERS", "Trajectory"]
