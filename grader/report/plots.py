"""Plotly figure specifications (plain dicts, drawn in the browser by plotly.js) for one flight.

The figures are built as plain JSON-ready dicts rather than through plotly's Python
figure classes: those add an import and validation cost the report's time budget does
not need, while the browser library does the drawing either way.

Long series are cut to at most MAX_POINTS per trace by keeping, in each of
MAX_POINTS/2 equal slices, the lowest and the highest sample: the envelope of a
chattering signal (a rotor at its limit) survives, where plain striding would alias it.
The 3D path is drawn at the replay's frames instead (grader.report.replay), so that its
trails can grow with the replay's time. Data arrays are numpy arrays; the page packs them.

The 3D figure's traces carry a ``meta`` naming their role (TRAIL_DESIRED, TRAIL_ACTUAL,
BODY_*), which the page's replay animates; the replay's cursor on the time plots is the
page's own overlay, not a figure shape (moving a shape makes plotly recompute the figure).
"""
from __future__ import annotations

import math

import numpy as np

from .format import threshold_for

MAX_POINTS = 1500

COLORS = {
    "actual": "#1f5fbf", "desired": "#e07b00", "planned": "#9aa3ad", "limit": "#c62828",
    "x": "#1f5fbf", "y": "#2e7d32", "z": "#8e24aa",
    "rotors": ("#1f5fbf", "#e07b00", "#2e7d32", "#8e24aa"),
}
TRAIL_DESIRED, TRAIL_ACTUAL = "trail-desired", "trail-actual"
BODY_ARMS, BODY_FRONT, BODY_ROTORS, BODY_THRUST, BODY_CENTRE = (
    "body-arms", "body-front", "body-rotors", "body-thrust", "body-centre")
# rotor speed from the lower limit (idle, blue) through the middle (yellow) to the upper (red)
ROTOR_SCALE = [[0.0, "#1565c0"], [0.5, "#f9a825"], [1.0, "#c62828"]]
FONT = {"family": "system-ui, -apple-system, 'Segoe UI', 'DejaVu Sans', sans-serif", "size": 12}


def envelope_indices(y: np.ndarray, max_points: int = MAX_POINTS) -> np.ndarray:
    """Indices into y (N,) to draw: all of them when N <= max_points, otherwise the first,
    the last and each slice's argmin and argmax, in time order. NaN counts as neither."""
    n = len(y)
    if n <= max_points:
        return np.arange(n)
    slices = max(1, (max_points - 2) // 2)
    width = n // slices
    body = np.asarray(y[: slices * width], dtype=float).reshape(slices, width)
    finite = np.isfinite(body)
    low = np.where(finite, body, np.inf).argmin(axis=1)
    high = np.where(finite, body, -np.inf).argmax(axis=1)
    start = np.arange(slices) * width
    idx = np.sort(np.concatenate(([0, n - 1], start + low, start + high)))
    return idx[np.concatenate(([True], idx[1:] != idx[:-1]))]  # np.unique, without its hashing cost


def _values(a) -> np.ndarray:
    """A data array for a figure: float64, one dimension. The page packs it (grader.report.pack)."""
    return np.array(a, dtype=float).reshape(-1)


def _line(t, y, name, color, *, dash=None, width=2.0, xaxis=None, yaxis=None,
          visible=True, legendgroup=None, showlegend=True) -> dict:
    idx = envelope_indices(np.asarray(y, dtype=float))
    trace = {"type": "scatter", "mode": "lines", "name": name,
             "x": _values(np.asarray(t)[idx]), "y": _values(np.asarray(y)[idx]),
             "line": {"color": color, "width": width}}
    if dash:
        trace["line"]["dash"] = dash
    if xaxis:
        trace["xaxis"], trace["yaxis"] = xaxis, yaxis
    if visible is not True:
        trace["visible"] = visible
    if legendgroup:
        trace["legendgroup"] = legendgroup
    if not showlegend:
        trace["showlegend"] = False
    return trace


def _layout(title: str, height: int, **extra) -> dict:
    # The legend sits between the title and the plot, where it cannot cover an axis title.
    layout = {"title": {"text": title, "x": 0.01, "xanchor": "left", "y": 0.98, "yanchor": "top",
                        "yref": "container", "font": {"size": 15}},
              "height": height, "font": FONT, "margin": {"l": 64, "r": 20, "t": 84, "b": 48},
              "paper_bgcolor": "#ffffff", "plot_bgcolor": "#fafbfc",
              "legend": {"orientation": "h", "x": 0.0, "y": 1.02, "yanchor": "bottom"},
              "hovermode": "x"}
    layout.update(extra)
    return layout


def _axis(title: str, **extra) -> dict:
    axis = {"title": {"text": title}, "gridcolor": "#e3e6ea", "zerolinecolor": "#c9ced4"}
    axis.update(extra)
    return axis


def path_3d(result, samples=None, *, frames=None, box=None,
            rotor_speed_limits: tuple[float, float] | None = None) -> dict:
    """3D path: actual position against the desired one (m), with the student's whole
    planned trajectory when sampled, the start, end and stop marked, and the (empty)
    traces of the quadrotor's body that the replay fills.

    frames: the tick indices the trails are drawn at (default every tick); box: fixed axis
    ranges [[lo, hi]] x 3, m (default: plotly's own); rotor_speed_limits, rpm: the rotor
    discs' colour range.
    """
    data = []
    if samples is not None:
        times, desired = samples
        desired = np.asarray(desired, dtype=float)
        if desired.ndim == 2 and desired.shape[0] > 0 and desired.shape[1] >= 3:
            idx = envelope_indices(np.linalg.norm(np.nan_to_num(desired[:, :3]), axis=1))
            data.append({"type": "scatter3d", "mode": "lines", "name": "planned trajectory",
                         "x": _values(desired[idx, 0]), "y": _values(desired[idx, 1]),
                         "z": _values(desired[idx, 2]),
                         "line": {"color": COLORS["planned"], "width": 3}})
    dp, p = result.desired_pos, result.pos
    idx = np.arange(len(p)) if frames is None else np.asarray(frames)
    # the whole desired path, faint, under the trail: where the flight should go next
    data.append({"type": "scatter3d", "mode": "lines", "name": "desired (whole flight)",
                 "x": _values(dp[idx, 0]), "y": _values(dp[idx, 1]), "z": _values(dp[idx, 2]),
                 "line": {"color": COLORS["desired"], "width": 2}, "opacity": 0.3,
                 "legendgroup": "desired", "showlegend": False, "hoverinfo": "skip"})
    for name, arr, color, width, role in (("desired", dp, COLORS["desired"], 4, TRAIL_DESIRED),
                                          ("actual", p, COLORS["actual"], 5, TRAIL_ACTUAL)):
        data.append({"type": "scatter3d", "mode": "lines", "name": name, "meta": role,
                     "x": _values(arr[idx, 0]), "y": _values(arr[idx, 1]),
                     "z": _values(arr[idx, 2]), "line": {"color": color, "width": width},
                     "legendgroup": name})
    marks = [("start", p[0], "#2e7d32", "circle"), ("end of flight", p[-1], COLORS["limit"], "x")]
    if result.stop is not None and np.all(np.isfinite(result.stop[:3])):
        marks.append(("stop (goal)", result.stop[:3], "#212121", "diamond"))
    for name, point, color, symbol in marks:
        data.append({"type": "scatter3d", "mode": "markers", "name": name,
                     "x": _values(point[0:1]), "y": _values(point[1:2]),
                     "z": _values(point[2:3]),
                     "marker": {"color": color, "size": 5, "symbol": symbol}})
    data += _body_traces(rotor_speed_limits)
    axis = {"gridcolor": "#d5d9de", "backgroundcolor": "#fafbfc", "showbackground": True}
    layout = _layout("3D path: desired against actual", 560, hovermode="closest")
    layout["scene"] = {"aspectmode": "data", "camera": {"eye": {"x": 1.3, "y": -1.3, "z": 0.85}},
                       "xaxis": dict(axis, title={"text": "x (m)"}),
                       "yaxis": dict(axis, title={"text": "y (m)"}),
                       "zaxis": dict(axis, title={"text": "z (m)"})}
    if box is not None:
        spans = [hi - lo for lo, hi in box]
        longest = max(spans) or 1.0
        for name, (lo, hi) in zip(("xaxis", "yaxis", "zaxis"), box):
            layout["scene"][name].update(range=[lo, hi], autorange=False)
        # drawn to scale: each axis as long as its range
        layout["scene"]["aspectmode"] = "manual"
        layout["scene"]["aspectratio"] = {k: span / longest for k, span in zip("xyz", spans)}
    layout["margin"] = {"l": 0, "r": 0, "t": 84, "b": 0}
    # keep the reader's camera when the replay redraws the traces
    layout["uirevision"] = "replay"
    return {"data": data, "layout": layout}


def _body_traces(rotor_speed_limits) -> list[dict]:
    """The quadrotor's body frame, drawn by the replay (empty here: the page fills them)."""
    lo, hi = rotor_speed_limits if rotor_speed_limits else (0.0, 1.0)
    common = {"type": "scatter3d", "x": [], "y": [], "z": [], "legendgroup": "quadrotor",
              "showlegend": False, "hoverinfo": "skip"}
    rotor_line = {"width": 7, "color": [], "colorscale": ROTOR_SCALE, "cmin": lo, "cmax": hi,
                  "showscale": True,
                  "colorbar": {"title": {"text": "rotor speed (rpm)", "side": "right"}, "len": 0.55,
                               "thickness": 12, "x": 1.0, "y": 0.4,
                               "tickvals": [lo, (lo + hi) / 2, hi],
                               "ticktext": [f"min {lo:.0f}", f"{(lo + hi) / 2:.0f}", f"max {hi:.0f}"]}}
    return [
        dict(common, mode="lines", name="quadrotor (body frame)", meta=BODY_ARMS, showlegend=True,
             line={"color": "#263238", "width": 6}),
        dict(common, mode="lines", name="front arm (rotor 1, +b1)", meta=BODY_FRONT,
             line={"color": "#6a1b9a", "width": 8}),
        dict(common, mode="lines", name="rotor discs", meta=BODY_ROTORS, line=rotor_line),
        dict(common, mode="lines", name="thrust (along b3)", meta=BODY_THRUST,
             line={"color": "#2e7d32", "width": 5}),
        dict(common, mode="markers", name="quadrotor", meta=BODY_CENTRE,
             marker={"color": "#263238", "size": 3}, hoverinfo="text", text=[]),
    ]


def position_velocity(result) -> dict:
    """Position (m) and velocity (m/s) per axis against time (s): desired dashed, actual solid."""
    t = result.time
    data = []
    layout = _layout("Position and velocity per axis", 620,
                     grid={"rows": 3, "columns": 2, "pattern": "independent", "ygap": 0.12,
                           "xgap": 0.12})
    for row, axis_name in enumerate("xyz"):
        for col, (actual, desired, label, unit) in enumerate(
                ((result.pos, result.desired_pos, axis_name, "m"),
                 (result.vel, result.desired_vel, f"v{axis_name}", "m/s"))):
            n = row * 2 + col + 1
            xa, ya = ("x", "y") if n == 1 else (f"x{n}", f"y{n}")
            first = n == 1
            data.append(_line(t, desired[:, row], "desired", COLORS["desired"], dash="dash",
                              xaxis=xa, yaxis=ya, legendgroup="desired", showlegend=first))
            data.append(_line(t, actual[:, row], "actual", COLORS["actual"], xaxis=xa, yaxis=ya,
                              legendgroup="actual", showlegend=first))
            suffix = "" if first else str(n)
            layout[f"xaxis{suffix}"] = _axis("time (s)" if row == 2 else "",
                                             **({} if first else {"matches": "x"}))
            layout[f"yaxis{suffix}"] = _axis(f"{label} ({unit})")
    return {"data": data, "layout": layout}


def tracking_error(result, thresholds: dict | None = None) -> dict:
    """Distance from the desired position (m) against time (s), with the per-axis errors
    (hidden until clicked in the legend) and the scenario's error limits."""
    t = result.time
    err = result.pos - result.desired_pos
    norm = np.linalg.norm(err, axis=1)
    data = [_line(t, norm, "|position error|", COLORS["actual"])]
    for i, axis_name in enumerate("xyz"):
        data.append(_line(t, err[:, i], f"error in {axis_name}", COLORS[axis_name], width=1.2, visible="legendonly"))
    finite = norm[np.isfinite(norm)]
    largest = float(finite.max()) if finite.size else 0.0
    top, shown = None, [largest]  # a fixed y range when a limit far above the error would flatten it
    for metric, label in (("rms_error_m", "RMS error limit"), ("max_error_m", "largest error limit")):
        found = threshold_for(metric, thresholds or {})
        limit = found[1] if found else None
        if limit is not None and math.isfinite(limit) and len(t):
            name = f"{label} {limit:g} m"
            if largest > 0 and limit > 4 * largest:
                name += " (far above the plot)"
                top = 1.0
            else:
                shown.append(limit)
            data.append(_line([t[0], t[-1]], [limit, limit], name,
                              COLORS["limit"], dash="dot", width=1.5))
    layout = _layout("Tracking error against time", 340)
    layout["xaxis"] = _axis("time (s)")
    if top:
        top = 1.1 * max(shown)
    layout["yaxis"] = (_axis("error (m)", range=[0, top]) if top else
                       _axis("error (m)", rangemode="tozero"))
    if len(t):
        _mark_end(layout, result)
    return {"data": data, "layout": layout}


def _mark_end(layout: dict, result) -> None:
    """A vertical line where the flight ended, labelled with how: the place to look first."""
    end = float(result.time[-1])
    if result.completed:
        color, label = "#2e7d32", f"at rest at the stop, t = {end:.3f} s"
    else:
        color, label = COLORS["limit"], f"flight ended: {result.exit_status}, t = {end:.3f} s"
    layout["shapes"] = [{"type": "line", "xref": "x", "yref": "paper", "x0": end, "x1": end,
                         "y0": 0, "y1": 1, "line": {"color": color, "width": 1.5, "dash": "dot"}}]
    layout["annotations"] = [{"xref": "x", "yref": "paper", "x": end, "y": 1.0, "xanchor": "right",
                              "yanchor": "bottom", "text": label, "showarrow": False,
                              "font": {"color": color, "size": 11}}]


MAX_STRETCHES = 200  # shaded stretches on the rotor plot at most; closer ones merge


def saturated_stretches(time, saturated, max_stretches: int = MAX_STRETCHES) -> list[tuple[float, float]]:
    """(start, end) times (s) of the runs of ticks with a rotor clamped at a limit. Runs closer
    than the gaps that keep them to max_stretches are merged, so a chattering flight shades
    one wide band rather than thousands of slivers."""
    t = np.asarray(time, dtype=float)
    on = np.asarray(saturated) > 0
    if not len(t) or not on.any():
        return []
    dt = float(t[1] - t[0]) if len(t) > 1 else 0.0
    edges = np.flatnonzero(np.diff(np.concatenate([[0], on.astype(int), [0]])))
    runs = [(float(t[a]), float(t[b - 1]) + dt) for a, b in zip(edges[0::2], edges[1::2])]
    gap = 0.0
    while len(runs) > max_stretches:
        gap = max(gap * 2, dt) if gap else dt
        merged = [runs[0]]
        for start, end in runs[1:]:
            if start - merged[-1][1] <= gap:
                merged[-1] = (merged[-1][0], end)
            else:
                merged.append((start, end))
        runs = merged
    return runs


def rotor_speeds(result, limits: tuple[float, float]) -> dict:
    """The four rotor speeds (rpm) against time (s), with the vehicle's rotor limits, and the
    stretches in which a rotor was clamped at a limit shaded: where the rotors could not give
    what the controller asked."""
    t = result.time
    data = [_line(t, result.rotor_speeds[:, i], f"rotor {i + 1}", COLORS["rotors"][i],
                  width=1.5) for i in range(4)]
    lo, hi = limits
    if len(t):
        for value, label in ((hi, "max"), (lo, "min")):
            data.append(_line([t[0], t[-1]], [value, value], f"{label} rotor speed {value:.0f} rpm",
                              COLORS["limit"], dash="dash", width=1.5))
    layout = _layout("Rotor speeds", 340)
    layout["xaxis"] = _axis("time (s)")
    layout["yaxis"] = _axis("rotor speed (rpm)")
    stretches = saturated_stretches(t, result.saturated)
    if stretches:
        layout["shapes"] = [{"type": "rect", "xref": "x", "yref": "paper", "x0": a, "x1": b, "y0": 0, "y1": 1,
                             "fillcolor": COLORS["limit"], "opacity": 0.12, "line": {"width": 0},
                             "layer": "below"} for a, b in stretches]
        share = float(np.mean(np.asarray(result.saturated) > 0))
        layout["annotations"] = [{"xref": "paper", "yref": "paper", "x": 0, "y": 1.0, "xanchor": "left",
                                  "yanchor": "bottom", "showarrow": False, "font": {"color": COLORS["limit"],
                                                                                    "size": 11},
                                  "text": f"shaded: a rotor at its limit ({share:.0%} of the ticks)"}]
    return {"data": data, "layout": layout}


def euler_angles(result) -> dict:
    """Roll, pitch, yaw (deg, Z-X-Y) against time (s), with the desired yaw."""
    t = result.time
    deg = np.degrees(result.euler)
    data = [_line(t, deg[:, i], name, COLORS[c], width=1.5)
            for i, (name, c) in enumerate((("roll", "x"), ("pitch", "y"), ("yaw", "z")))]
    data.append(_line(t, np.degrees(result.desired_yaw), "desired yaw", COLORS["desired"],
                      dash="dash", width=1.5))
    layout = _layout("Euler angles (Z-X-Y)", 340)
    layout["xaxis"] = _axis("time (s)")
    layout["yaxis"] = _axis("angle (deg)")
    return {"data": data, "layout": layout}


def flight_figures(result, *, samples=None, thresholds: dict | None = None,
                   rotor_speed_limits: tuple[float, float], frames=None, box=None) -> list[tuple[str, dict]]:
    """All figures of one flight as (kind, figure) pairs; none for a flight with no tick.
    frames and box: the replay's frames and fixed 3D ranges (see path_3d)."""
    if result is None or len(result.time) == 0:
        return []
    return [("path", path_3d(result, samples, frames=frames, box=box, rotor_speed_limits=rotor_speed_limits)),
            ("posvel", position_velocity(result)),
            ("error", tracking_error(result, thresholds)),
            ("rotors", rotor_speeds(result, rotor_speed_limits)),
            ("euler", euler_angles(result))]
