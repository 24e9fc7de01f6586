"""The handout's geometry (section 7.1) for the student's own trajectories.

Helix (circle.py): radius 5 m about the origin in xy, starting at (5, 0, 0), z
from 0 to 2.5 m, counter-clockwise, ending at rest.
Diamond (diamond.py): through the corners (0,0,0), (0,√2,√2), (0,0,2√2),
(0,−√2,√2) in that order in the yz projection, along the straight edges
between them, x rising from 0 to 1, starting at (0,0,0) and ending at rest at
(1,0,0).
For both: finite values, the stop (t = inf) equals where the trajectory ends,
and vel and acc are the time derivatives of pos and vel.

How strict the derivative checks are, and why. They compare, over each sample
interval, the change of pos with the trapezoid integral of vel (and the change
of vel with that of acc), rather than differentiating pos numerically: an
integral stays exact across a kink, so a trajectory made of pieces (straight
segments with rest at each corner, or with a trapezoidal speed profile whose
acceleration jumps) passes, while a vel that is wrong over any stretch of time
fails. A velocity that jumps (a constant-speed diamond that turns its corners
instantly, or stops dead at the end) cannot have an acc that explains the jump;
up to MAX_VELOCITY_JUMPS such isolated intervals are accepted and named in the
check's detail, since many correct hand-written trajectories have them and the
flight itself shows what they cost. More than that is a wrong acc.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

SAMPLE_STEP_S = 0.01          # spacing of the sample times, s
SAMPLE_CAP = 6001             # at most this many samples (60 s at 0.01 s)

RADIUS_M = 5.0
HELIX_TOP_M = 2.5
SQ2 = math.sqrt(2.0)
DIAMOND_CORNERS = ((0.0, 0.0, 0.0), (0.0, SQ2, SQ2), (0.0, 0.0, 2 * SQ2), (0.0, -SQ2, SQ2))
DIAMOND_CORNER_NAMES = ("(0,0,0)", "(0,√2,√2)", "(0,0,2√2)", "(0,−√2,√2)")
DIAMOND_END = (1.0, 0.0, 0.0)

POINT_TOL_M = 0.01            # start, end and stop positions
PATH_TOL_M = 0.02             # radius, height range, corners
EDGE_TOL_M = 0.05             # between corners: room for corners rounded off within PATH_TOL_M
REST_TOL = 1e-3               # speed (m/s) and acceleration (m/s^2) that count as at rest
MONOTONE_TOL_M = 1e-6         # backwards steps smaller than this are rounding
MAX_VELOCITY_JUMPS = 8


# The checks that compare vel and acc with the change of pos and vel: a trajectory that fails
# only these has the right geometry, so it is flown and scored, less a share of the points
# (the scenario's scoring.derivatives); any other failed check is a wrong trajectory.
DERIVATIVE_CHECKS = ("vel_consistent", "acc_consistent")
DERIVATIVE_FIXES = {
    "vel_consistent": "make vel the time derivative of pos at the same t: differentiate pos's formula, or, "
                      "where you difference pos numerically, take the difference about t itself, "
                      "(pos(t + h) - pos(t - h)) / 2h with a small h",
    "acc_consistent": "make acc the time derivative of vel: differentiate vel's formula (an acc left at zero "
                      "while vel changes, or a slip in the second derivative, is the usual cause)",
}


@dataclass(frozen=True)
class Check:
    """One spec check: its name, whether it passed, and a sentence that says what was found."""

    name: str
    passed: bool
    detail: str

    def to_dict(self) -> dict:
        return asdict(self)


def sample_times(scenario) -> np.ndarray:
    """Times (s) at which to sample a student trajectory: from 0 to the time limit, every 0.01 s.

    A time limit above 60 s is sampled more coarsely (SAMPLE_CAP samples in all),
    so that sampling a sandboxed trajectory stays cheap.
    """
    t_end = float(scenario.termination.t_final)
    step = max(SAMPLE_STEP_S, t_end / (SAMPLE_CAP - 1))
    n = int(math.floor(t_end / step + 1e-9)) + 1
    return np.arange(n, dtype=float) * step


def _at(t: float) -> str:
    return f"t = {t:.2f} s"


def _point(p) -> str:
    # rounding noise such as -1e-15 prints as 0
    return "(" + ", ".join(f"{(v if abs(v) >= 5e-4 else 0.0):.3g}" for v in p) + ")"


# ----- checks shared by both shapes -----------------------------------------------------

def _finite(times, samples, start, stop) -> Check:
    for what, arr in (("the samples", samples), ("the start (t = 0)", start), ("the stop (t = inf)", stop)):
        bad = ~np.isfinite(arr)
        if bad.any():
            if arr.ndim == 2:
                k = int(np.argwhere(bad.any(axis=1))[0][0])
                return Check("finite", False, f"{what} are not finite at {_at(times[k])}")
            return Check("finite", False, f"{what} is not finite")
    return Check("finite", True, f"all {len(times)} samples, the start and the stop are finite")


def _start(start, expected) -> Check:
    d = float(np.linalg.norm(start[:3] - np.asarray(expected)))
    if d > POINT_TOL_M:
        return Check("start", False, f"starts at {_point(start[:3])}, expected {_point(expected)} "
                                     f"({d:.3f} m away)")
    return Check("start", True, f"starts within {POINT_TOL_M} m of {_point(expected)}")


def _settle_index(samples) -> int | None:
    """First sample from which the trajectory stays where it ends, at rest; None if still moving at the end."""
    end = samples[-1, 0:3]
    near = ((np.linalg.norm(samples[:, 0:3] - end, axis=1) <= POINT_TOL_M)
            & (np.linalg.norm(samples[:, 3:6], axis=1) <= REST_TOL))
    if not near[-1]:
        return None
    away = np.flatnonzero(~near)
    return int(away[-1] + 1) if away.size else 0


def _ends_at_rest(times, samples) -> Check:
    k = _settle_index(samples)
    if k is None:
        return Check("ends_at_rest", False,
                     f"does not come to rest by {_at(times[-1])}, the end of the time limit: still moving "
                     f"at {np.linalg.norm(samples[-1, 3:6]):.3f} m/s")
    return Check("ends_at_rest", True, f"at rest at {_point(samples[-1, 0:3])} from {_at(times[k])} on")


def _stop(stop, expected_desc: str, expected_ok: bool, detail_bad: str) -> Check:
    moving = float(np.linalg.norm(stop[3:6]))
    pushing = float(np.linalg.norm(stop[6:9]))
    if moving > REST_TOL or pushing > REST_TOL:
        return Check("stop", False, f"the stop (t = inf) is not at rest: vel {moving:.3g} m/s, "
                                    f"acc {pushing:.3g} m/s^2")
    if not expected_ok:
        return Check("stop", False, detail_bad)
    return Check("stop", True, f"the stop (t = inf) is {expected_desc}, at rest")


def _derivatives(times, samples) -> list[Check]:
    """vel against the change of pos, acc against the change of vel (see the module's docstring)."""
    h = np.diff(times)[:, None]
    pos, vel, acc = samples[:, 0:3], samples[:, 3:6], samples[:, 6:9]
    if len(times) < 2:
        return [Check("vel_consistent", True, "too few samples to compare"),
                Check("acc_consistent", True, "too few samples to compare")]
    dv, da = np.diff(vel, axis=0), np.diff(acc, axis=0)
    mean_speed = 0.5 * (np.linalg.norm(vel[:-1], axis=1) + np.linalg.norm(vel[1:], axis=1))
    mean_acc = 0.5 * (np.linalg.norm(acc[:-1], axis=1) + np.linalg.norm(acc[1:], axis=1))
    h1 = h[:, 0]

    # acc explains the change of vel, up to rounding, a 5 % scale error, and jumps of acc
    r_vel = np.linalg.norm(dv - h * 0.5 * (acc[:-1] + acc[1:]), axis=1)
    tol_vel = 1e-3 + 0.05 * h1 * mean_acc + 0.5 * h1 * np.linalg.norm(da, axis=1)
    jumps = np.flatnonzero(r_vel > tol_vel)
    # vel explains the change of pos; across a velocity jump the trapezoid is off by up to h |dv| / 2
    r_pos = np.linalg.norm(np.diff(pos, axis=0) - h * 0.5 * (vel[:-1] + vel[1:]), axis=1)
    tol_pos = 1e-3 + 0.05 * h1 * mean_speed
    tol_pos[jumps] += 0.5 * h1[jumps] * np.linalg.norm(dv[jumps], axis=1)

    checks = []
    bad = np.flatnonzero(r_pos > tol_pos)
    if bad.size:
        k = int(bad[0])
        implied = (pos[k + 1] - pos[k]) / h1[k]
        checks.append(Check("vel_consistent", False,
                            f"vel is not the derivative of pos in {bad.size} of {len(h1)} sample intervals, "
                            f"first between {_at(times[k])} and {_at(times[k + 1])}: pos moves at "
                            f"{_point(implied)} m/s, vel says {_point(vel[k])} m/s"))
    else:
        checks.append(Check("vel_consistent", True, "vel matches the change of pos in every sample interval"))

    if jumps.size > MAX_VELOCITY_JUMPS:
        k = int(jumps[0])
        implied = dv[k] / h1[k]
        checks.append(Check("acc_consistent", False,
                            f"acc is not the derivative of vel in {jumps.size} of {len(h1)} sample intervals "
                            f"(at most {MAX_VELOCITY_JUMPS} isolated velocity jumps are accepted), first "
                            f"between {_at(times[k])} and {_at(times[k + 1])}: vel changes at "
                            f"{_point(implied)} m/s^2, acc says {_point(acc[k])} m/s^2"))
    elif jumps.size:
        at = ", ".join(f"{times[k + 1]:.2f}" for k in jumps)
        checks.append(Check("acc_consistent", True,
                            f"acc matches the change of vel except for {jumps.size} velocity jump(s) "
                            f"at t = {at} s, which acc cannot describe"))
    else:
        checks.append(Check("acc_consistent", True, "acc matches the change of vel in every sample interval"))
    return checks


# ----- the helix ---------------------------------------------------------------------

def _helix(times, samples, start, stop) -> list[Check]:
    pos = samples[:, 0:3]
    checks = [_start(start, (RADIUS_M, 0.0, 0.0))]

    r = np.hypot(pos[:, 0], pos[:, 1])
    k = int(np.argmax(np.abs(r - RADIUS_M)))
    if abs(r[k] - RADIUS_M) > PATH_TOL_M:
        checks.append(Check("radius", False, f"radius {r[k]:.2f} m at {_at(times[k])}, expected 5 m"))
    else:
        checks.append(Check("radius", True, f"radius within {abs(r[k] - RADIUS_M):.3f} m of 5 m"))

    z = pos[:, 2]
    lo, hi = int(np.argmin(z)), int(np.argmax(z))
    if z[lo] < -PATH_TOL_M:
        checks.append(Check("height", False, f"z goes down to {z[lo]:.2f} m at {_at(times[lo])}; "
                                             "the helix runs from z = 0 to 2.5 m"))
    elif z[hi] > HELIX_TOP_M + PATH_TOL_M:
        checks.append(Check("height", False, f"z goes up to {z[hi]:.2f} m at {_at(times[hi])}; "
                                             "the helix runs from z = 0 to 2.5 m"))
    elif abs(z[-1] - HELIX_TOP_M) > POINT_TOL_M:
        checks.append(Check("height", False, f"ends at z = {z[-1]:.2f} m, expected 2.5 m"))
    else:
        checks.append(Check("height", True, "z runs from 0 to 2.5 m"))

    angle = np.unwrap(np.arctan2(pos[:, 1], pos[:, 0]))
    step = np.diff(angle)
    turned = float(angle[-1] - angle[0])
    backwards = np.flatnonzero(step < -1e-9)
    if turned <= 0.0:
        checks.append(Check("counter_clockwise", False, "the helix turns clockwise" if turned < 0
                            else "the helix does not turn about the z axis"))
    elif backwards.size:
        k = int(backwards[0])
        checks.append(Check("counter_clockwise", False,
                            f"the helix turns clockwise between {_at(times[k])} and {_at(times[k + 1])}"))
    else:
        checks.append(Check("counter_clockwise", True,
                            f"turns counter-clockwise, {turned / (2 * math.pi):.2f} turn(s)"))

    checks.append(_ends_at_rest(times, samples))
    end_r = math.hypot(stop[0], stop[1])
    d_end = float(np.linalg.norm(stop[0:3] - pos[-1]))
    on_helix = abs(end_r - RADIUS_M) <= PATH_TOL_M and abs(stop[2] - HELIX_TOP_M) <= POINT_TOL_M
    if d_end > POINT_TOL_M:
        why = f"the stop (t = inf) {_point(stop[:3])} is {d_end:.3f} m from where the trajectory ends"
    else:
        why = f"the stop (t = inf) {_point(stop[:3])} is not the helix's top end (radius 5 m, z = 2.5 m)"
    checks.append(_stop(stop, "the helix's end", on_helix and d_end <= POINT_TOL_M, why))
    return checks


# ----- the diamond ---------------------------------------------------------------------

def _distance_to_diamond(yz: np.ndarray) -> np.ndarray:
    """Distance (m) of each yz point (K,2) to the nearest of the diamond's four straight edges."""
    c = np.array([corner[1:] for corner in DIAMOND_CORNERS])
    best = np.full(len(yz), np.inf)
    for a, b in zip(c, np.roll(c, -1, axis=0)):
        ab = b - a
        u = np.clip((yz - a) @ ab / (ab @ ab), 0.0, 1.0)
        best = np.minimum(best, np.linalg.norm(yz - (a + u[:, None] * ab), axis=1))
    return best


# a sister course's diamond has its corners at 1 instead of √2: a real geometry error, but one
# a student should be told about by name
SISTER_CORNERS = ((1.0, 1.0), (0.0, 2.0), (-1.0, 1.0))


def _other_diamond(yz: np.ndarray) -> str:
    """What to add to a missed corner's sentence when the path visits the ±1 diamond's corners."""
    if all(np.linalg.norm(yz - np.array(c), axis=1).min() <= PATH_TOL_M for c in SISTER_CORNERS):
        return ("; the path passes (0,1,1), (0,0,2) and (0,−1,1), the corners of a diamond at ±1 (a sister "
                "course's): this handout's corners are at ±√2, (0,±1.414,1.414) and (0,0,2.828)")
    return ""


def _diamond(times, samples, start, stop) -> list[Check]:
    pos = samples[:, 0:3]
    checks = [_start(start, DIAMOND_CORNERS[0])]

    yz = pos[:, 1:3]
    corners = [np.array(c[1:]) for c in DIAMOND_CORNERS] + [np.array(DIAMOND_CORNERS[0][1:])]
    names = list(DIAMOND_CORNER_NAMES) + ["(0,0,0), the return"]
    k0, failed = 0, None
    visited = []
    for c, name in zip(corners[1:], names[1:]):
        d = np.linalg.norm(yz[k0:] - c, axis=1)
        close = np.flatnonzero(d <= PATH_TOL_M)
        if close.size:
            k0 = k0 + int(close[0])
            visited.append(f"{name} at {_at(times[k0])}")
            continue
        j = k0 + int(np.argmin(d))
        anywhere = np.flatnonzero(np.linalg.norm(yz - c, axis=1) <= PATH_TOL_M)
        if anywhere.size and anywhere[0] < k0:
            failed = (f"corner {name} is reached at {_at(times[anywhere[0]])}, before the previous "
                      f"corner: the corners are out of order")
        else:
            failed = f"corner {name} missed by {float(d.min()):.2f} m (closest at {_at(times[j])})"
        break
    if failed:
        checks.append(Check("corners", False, failed + _other_diamond(yz)))
    else:
        checks.append(Check("corners", True, "passes the corners in order: " + "; ".join(visited)))

    off = _distance_to_diamond(yz)
    k = int(np.argmax(off))
    if off[k] > EDGE_TOL_M:
        checks.append(Check("edges", False, f"the path leaves the diamond's edges by {off[k]:.2f} m at "
                                            f"{_at(times[k])} (seen in the yz plane)"))
    else:
        checks.append(Check("edges", True, f"stays within {off[k]:.3f} m of the diamond's edges in the yz plane"))

    x = pos[:, 0]
    back = np.flatnonzero(np.diff(x) < -MONOTONE_TOL_M)
    if back.size:
        k = int(back[0])
        checks.append(Check("x_rises", False, f"x goes back from {x[k]:.3f} m to {x[k + 1]:.3f} m "
                                              f"at {_at(times[k + 1])}; it must rise from 0 to 1"))
    elif not (-POINT_TOL_M <= x.min() <= POINT_TOL_M and 1.0 - POINT_TOL_M <= x.max() <= 1.0 + POINT_TOL_M):
        # both ends: a trajectory that never leaves x = 0 does not "rise from 0 to 1"
        checks.append(Check("x_rises", False, f"x spans {x.min():.3f} to {x.max():.3f} m, expected 0 to 1"))
    else:
        checks.append(Check("x_rises", True, "x rises monotonically from 0 to 1"))

    checks.append(_ends_at_rest(times, samples))
    d_end = float(np.linalg.norm(stop[0:3] - np.asarray(DIAMOND_END)))
    d_last = float(np.linalg.norm(stop[0:3] - pos[-1]))
    if d_end > POINT_TOL_M:
        why = f"the stop (t = inf) is {_point(stop[:3])}, expected (1, 0, 0)"
    else:
        why = f"the stop (t = inf) is {d_last:.3f} m from where the trajectory ends"
    checks.append(_stop(stop, "(1, 0, 0)", d_end <= POINT_TOL_M and d_last <= POINT_TOL_M, why))
    return checks


# ----- the flightsim form's waypoints ---------------------------------------------------

# A trajectory's position moves at most this fast between two samples (m/s): a jump of the
# desired position, a "carrot" that steps to the next waypoint, is no path a vehicle can follow
# (the course's own tests let such a trajectory pass, since they check only the flight's end).
MAX_PATH_SPEED = 20.0


def _waypoints(times, samples, start, stop, points, radius) -> list[Check]:
    """Starts at the first point, passes every point within radius (in order), moves continuously,
    ends at rest at the last point, and its stop (t = inf) is the last point."""
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    pos = samples[:, 0:3]
    checks = [_start(start, pts[0])]
    # each point in turn, no earlier than where the previous one was passed
    k0, missed = 0, None
    for i, p in enumerate(pts):
        d = np.linalg.norm(pos[k0:] - p, axis=1)
        k = int(np.argmin(d))
        if d[k] > radius:
            missed = (i, p, float(d[k]))
            break
        k0 += k
    if missed is not None:
        i, p, d = missed
        checks.append(Check("waypoints", False, f"does not pass waypoint {i + 1} {_point(p)} within {radius:g} m "
                            f"(in order, after the ones before it): it comes {d:.2f} m close at best"))
    else:
        checks.append(Check("waypoints", True, f"passes all {len(pts)} waypoints in order within {radius:g} m"))
    h = np.diff(times)
    step = np.linalg.norm(np.diff(pos, axis=0), axis=1)
    jumps = np.flatnonzero(step > MAX_PATH_SPEED * h + POINT_TOL_M)
    if jumps.size:
        k = int(jumps[0])
        checks.append(Check("continuous", False, f"the position jumps by {step[k]:.2f} m between {_at(times[k])} "
                            f"and {_at(times[k + 1])} ({jumps.size} such jump(s)): a trajectory must move "
                            "continuously from point to point, not step to the next waypoint"))
    else:
        checks.append(Check("continuous", True, "the position moves continuously"))
    checks.append(_ends_at_rest(times, samples))
    d_end = float(np.linalg.norm(stop[0:3] - pts[-1]))
    d_last = float(np.linalg.norm(stop[0:3] - pos[-1]))
    why = (f"the stop (t = inf) is {_point(stop[:3])}, expected the last waypoint {_point(pts[-1])}"
           if d_end > POINT_TOL_M else f"the stop (t = inf) is {d_last:.3f} m from where the trajectory ends")
    checks.append(_stop(stop, f"the last waypoint {_point(pts[-1])}", d_end <= POINT_TOL_M and d_last <= POINT_TOL_M,
                        why))
    return checks


SHAPES = {"helix": _helix, "diamond": _diamond, "waypoints": _waypoints}


def check_trajectory(spec: str, times, samples, start, stop, *, points=None, radius: float = 0.5) -> list[Check]:
    """Check a sampled student trajectory against a shape of the handout, or the scenario's waypoints.

    Inputs:
        spec: "helix", "diamond" or "waypoints" (then points, (N, 3) m, and radius, m)
        times: sample times, s (K,), increasing
        samples: desired states at those times (K, 11): pos m, vel m/s, acc m/s^2, yaw rad, yawdot rad/s
        start, stop: the desired state at t = 0 and at t = inf (11,)
    Outputs: list of Check, in a fixed order; only "finite" when values are not finite.
    """
    if spec not in SHAPES:
        raise ValueError(f"unknown spec {spec!r}; known: {', '.join(SHAPES)}")
    times = np.asarray(times, dtype=float).reshape(-1)
    samples = np.asarray(samples, dtype=float)
    start = np.asarray(start, dtype=float).reshape(-1)
    stop = np.asarray(stop, dtype=float).reshape(-1)
    if samples.shape != (len(times), 11) or start.shape != (11,) or stop.shape != (11,) or len(times) == 0:
        return [Check("shape", False, f"expected 11 numbers per desired state, got samples {samples.shape}, "
                                      f"start {start.shape}, stop {stop.shape}")]
    finite = _finite(times, samples, start, stop)
    if not finite.passed:
        return [finite]
    if spec == "waypoints":
        if points is None:
            raise ValueError("the waypoints spec needs the scenario's points")
        return [finite] + _waypoints(times, samples, start, stop, points, radius) + _derivatives(times, samples)
    return [finite] + SHAPES[spec](times, samples, start, stop) + _derivatives(times, samples)
