"""What a flight measured: the figures scoring and reports use (results.json ``metrics``).

Every value is a plain float or None (JSON null), never NaN: a run that ended
before its first tick, or a figure that does not apply (no completion time for
a flight that did not complete), is None.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.spatial import cKDTree

METRIC_NAMES = ("completion_time_s", "rms_error_m", "max_error_m", "path_error_m", "final_error_m",
                "peak_tilt_deg", "saturation_share", "controller_ms_median", "controller_ms_max")

_NEIGHBOURS = 4  # polyline vertices whose adjacent segments are searched per point


def empty_metrics() -> dict:
    return {name: None for name in METRIC_NAMES}


def _clean(x) -> float | None:
    if x is None:
        return None
    x = float(x)
    return round(x, 9) if math.isfinite(x) else None


def path_distances(points: np.ndarray, path: np.ndarray) -> np.ndarray:
    """Distance (m) from each point (N,3) to the polyline through path (M,3), timing ignored.

    The nearest vertices are found with a k-d tree; the exact point-to-segment
    distance is then taken over the segments on either side of each of them.
    With a densely sampled path (one vertex per control tick) the nearest
    segment always touches one of the nearest few vertices.
    """
    path = np.asarray(path, dtype=float)
    points = np.asarray(points, dtype=float)
    if len(path) == 1:
        return np.linalg.norm(points - path[0], axis=1)
    k = min(_NEIGHBOURS, len(path))
    _, idx = cKDTree(path).query(points, k=k)
    idx = np.asarray(idx).reshape(len(points), k)
    best = np.full(len(points), np.inf)
    for j in range(k):
        for first in (idx[:, j] - 1, idx[:, j]):
            a = np.clip(first, 0, len(path) - 2)
            p0, p1 = path[a], path[a + 1]
            seg = p1 - p0
            L2 = np.einsum("ij,ij->i", seg, seg)
            u = np.where(L2 > 0, np.einsum("ij,ij->i", points - p0, seg) / np.where(L2 > 0, L2, 1.0), 0.0)
            u = np.clip(u, 0.0, 1.0)
            d = np.linalg.norm(points - (p0 + u[:, None] * seg), axis=1)
            best = np.minimum(best, d)
    return best


def tilt_deg(quat: np.ndarray) -> np.ndarray:
    """Angle (deg) between the body b3 axis and the world vertical, per quaternion (w, x, y, z) row."""
    q = np.asarray(quat, dtype=float)
    n2 = np.einsum("ij,ij->i", q, q)
    # the z component of b3 = R e3 is 1 - 2 (x^2 + y^2) for a unit quaternion
    b3z = 1.0 - 2.0 * (q[:, 1] ** 2 + q[:, 2] ** 2) / np.where(n2 > 0, n2, 1.0)
    return np.degrees(np.arccos(np.clip(b3z, -1.0, 1.0)))


def compute_metrics(result, run_record: dict | None = None) -> dict:
    """The metrics of one flight.

    Inputs:
        result: reference.SimResult
        run_record: the sandbox's run record (call_ms_median, call_ms_max, ms), or None in-process
    Outputs: dict with exactly METRIC_NAMES:
        completion_time_s, s (None unless complete); rms_error_m and max_error_m, m, the distance
        to the desired position at the same tick; path_error_m, m, RMS over the ticks of the
        distance to the desired path regardless of timing; final_error_m, m, last position to
        the stop; peak_tilt_deg, deg; saturation_share, ticks with any rotor clamped / ticks;
        controller_ms_median, controller_ms_max, ms per controller call.
    """
    out = empty_metrics()
    record = run_record or {}
    out["controller_ms_median"] = _clean(record.get("call_ms_median"))
    out["controller_ms_max"] = _clean(record.get("call_ms_max"))
    if result is None or len(result.time) == 0:
        return out
    if result.exit_status == "complete" and result.completion_time is not None:
        out["completion_time_s"] = _clean(result.completion_time)

    # a diverged run's last rows may be non-finite; measure the flight up to there
    ok = np.isfinite(result.pos).all(axis=1) & np.isfinite(result.desired_pos).all(axis=1)
    pos, des = result.pos[ok], result.desired_pos[ok]
    if len(pos):
        err = np.linalg.norm(pos - des, axis=1)
        out["rms_error_m"] = _clean(math.sqrt(float(np.mean(err ** 2))))
        out["max_error_m"] = _clean(float(err.max()))
        path = des if result.stop is None else np.vstack([des, np.asarray(result.stop, dtype=float)[None, 0:3]])
        path = path[np.isfinite(path).all(axis=1)]
        out["path_error_m"] = _clean(math.sqrt(float(np.mean(path_distances(pos, path) ** 2))))
        if result.stop is not None and np.isfinite(result.stop[0:3]).all():
            out["final_error_m"] = _clean(float(np.linalg.norm(pos[-1] - result.stop[0:3])))
    quat_ok = np.isfinite(result.quat).all(axis=1)
    if quat_ok.any():
        out["peak_tilt_deg"] = _clean(float(tilt_deg(result.quat[quat_ok]).max()))
    out["saturation_share"] = _clean(float(np.mean(np.asarray(result.saturated) > 0)))
    return out
