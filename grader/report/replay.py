"""The replay of one flight: what the page animates in the 3D view, as the course's simulator did.

The page draws the quadrotor at each frame as its body frame: the arms (rotor 1 on +b1,
2 on +b2, 3 on -b1, 4 on -b2, each ``arm_length`` from the centre, as in the handout's
figure 3), a disc at each rotor coloured by its speed between the vehicle's rotor-speed
limits, and the thrust along b3 (two arm lengths at hover thrust, m g). The desired and
actual trails grow with time. The frames are the recorded ticks, all of them up to
MAX_FRAMES, evenly thinned beyond (keeping the tick of the largest error and the moment
of the verdict): for drawing only, never for scoring.
"""
from __future__ import annotations

import math

import numpy as np

from grader.verdicts import describe

from .pack import Exact

MAX_FRAMES = 2000
BODY_SCALES = (1, 2, 5, 10, 20, 50)   # the page's "body size" choices, x the real size
BODY_SHARE = 0.08                      # the automatic choice: the body spans about this share of the scene


def position_error(result) -> np.ndarray:
    """|pos - desired_pos| per tick, m (N,)."""
    return np.linalg.norm(result.pos - result.desired_pos, axis=1)


def frame_indices(result, max_frames: int = MAX_FRAMES) -> np.ndarray:
    """Tick indices of the replay's frames, in time order: every tick up to max_frames;
    beyond, evenly spaced ticks plus the first, the last, the largest error's and the
    one at the completion time."""
    n = len(result.time)
    if n <= max_frames:
        return np.arange(n)
    keep = [np.rint(np.linspace(0, n - 1, max_frames - 2)).astype(int)]
    err = position_error(result)
    if np.isfinite(err).any():
        keep.append([int(np.nanargmax(np.where(np.isfinite(err), err, np.nan)))])
    if result.completion_time is not None:
        keep.append([min(n - 1, int(np.searchsorted(result.time, result.completion_time)))])
    return np.unique(np.concatenate(keep))


def auto_body_scale(extent_m: float, arm_length_m: float) -> int:
    """The BODY_SCALES choice nearest (in ratio) to a body spanning BODY_SHARE of the scene."""
    if not (extent_m > 0 and arm_length_m > 0):
        return 1
    wanted = max(1.0, BODY_SHARE * extent_m / (2 * arm_length_m))
    return min(BODY_SCALES, key=lambda s: abs(math.log(s / wanted)))


def flight_extent(result, samples=None) -> tuple[np.ndarray, np.ndarray]:
    """(low, high) corners, m, of every finite position the 3D view shows."""
    parts = [result.pos, result.desired_pos]
    if result.stop is not None:
        parts.append(np.asarray(result.stop[:3], dtype=float).reshape(1, 3))
    if samples is not None:
        desired = np.asarray(samples[1], dtype=float)
        if desired.ndim == 2 and desired.shape[0] and desired.shape[1] >= 3:
            parts.append(desired[:, :3])
    points = np.concatenate([np.asarray(p, dtype=float).reshape(-1, 3) for p in parts])
    points = points[np.isfinite(points).all(axis=1)]
    if not len(points):
        return np.zeros(3), np.zeros(3)
    return points.min(axis=0), points.max(axis=0)


MIN_SPAN_SHARE = 0.4   # no axis of the 3D view spans less than this share of the longest


def scene_box(result, samples, arm_length_m: float) -> tuple[list, int]:
    """The 3D view's fixed axis ranges ([[lo, hi]] x 3, m) and the automatic body scale.

    Fixed, so that the view does not jump as the body moves; wide enough for the body and
    its thrust line at the automatic scale; and no axis shorter than MIN_SPAN_SHARE of the
    longest (a box drawn to scale, but not a needle: a vertical fall stays in view).
    """
    low, high = flight_extent(result, samples)
    scale = auto_body_scale(float(np.max(high - low)), arm_length_m)
    margin = 3.0 * arm_length_m * scale
    low, high = low - margin, high + margin
    half = np.maximum(high - low, MIN_SPAN_SHARE * np.max(high - low)) / 2
    mid = (low + high) / 2
    return [[float(m - h), float(m + h)] for m, h in zip(mid, half)], scale


def verdict_moment(result, verdict: str) -> dict:
    """The instant the verdict points at: when the flight came to rest at the stop, or
    when it ended otherwise (the fly-away, the crash, the time limit), s."""
    end = float(result.time[-1])
    if result.completed and result.completion_time is not None:
        t = float(result.completion_time)
        return {"t": t, "kind": "pass", "label": f"at rest at the stop, t = {t:.3f} s",
                "title": f"{verdict}: {describe(verdict)}"}
    return {"t": end, "kind": "fail", "label": f"{verdict or result.exit_status}, t = {end:.3f} s",
            "title": result.message or describe(verdict)}


def replay_spec(result, frames: np.ndarray, *, arm_length_m: float, weight_n: float,
                rotor_speed_limits: tuple[float, float], verdict: str, body_scale: int) -> dict:
    """What the page's replay animates (arrays per frame, packed for the page).

    Inputs: result, the recorded flight; frames, tick indices (frame_indices); arm_length_m,
        m; weight_n, m g of the vehicle, N; rotor_speed_limits, (min, max) rpm; verdict, the
        scenario's verdict word; body_scale, the automatic body size (x real size).
    Outputs: t (s) and error (m) exact to float32 (the page shows them as numbers);
        quat (w, x, y, z, body to world), rotors (rpm), thrust (N), for drawing; the
        vehicle's constants; the marks of the slider (the verdict's moment, the largest error).
    """
    err = position_error(result)
    marks = [verdict_moment(result, verdict)]
    finite = np.isfinite(err)
    if finite.any():
        worst = int(np.nanargmax(np.where(finite, err, np.nan)))
        marks.append({"t": float(result.time[worst]), "kind": "info",
                      "label": f"largest error {err[worst]:.4f} m, t = {result.time[worst]:.3f} s",
                      "title": "the moment the position was farthest from the desired one"})
    lo, hi = rotor_speed_limits
    return {
        "t": Exact(result.time[frames]),
        "error": Exact(err[frames]),
        "quat": [result.quat[frames, i] for i in range(4)],
        "rotors": [result.rotor_speeds[frames, i] for i in range(4)],
        "thrust": result.thrust[frames],
        "arm_length": float(arm_length_m), "weight": float(weight_n),
        "rotor_limits": [float(lo), float(hi)],
        "body_scale": int(body_scale), "body_scales": list(BODY_SCALES),
        "duration": float(result.time[-1]),
        "marks": marks,
    }
