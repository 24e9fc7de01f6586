"""Plotly figure specifications (plain JSON-ready dicts) for the calibration page.

Each metric of a scenario is drawn as the empirical distribution of the completed flights:
the share of the gradable population at or below each value, one marker per submission
(hover names it). The current threshold, the suggestion and the target pass rate are
lines on the same axes, so the suggestion is visibly where the curve reaches the target,
and the curve's top is the most any threshold can pass (flights that did not complete
never join it).
"""
from __future__ import annotations

from ..report.format import number
from .stats import suggested_limit

COLORS = {"curve": "#1f5fbf", "threshold": "#c62828", "suggested": "#2e7d32", "target": "#6b7480"}
# what thresholds decide in green and amber, the flight's failures in reds and purples, the
# code's failures in blues and browns, the grader's own in grey
VERDICT_COLORS = {"ok": "#2e7d32", "threshold_missed": "#f2a900", "timeout": "#8e24aa", "fly_away": "#c62828",
                  "over_speed": "#e57373", "over_spin": "#ad1457", "diverged": "#6a1b9a",
                  "spec_failed": "#6d4c41", "nan_command": "#0277bd", "invalid_output": "#4fc3f7",
                  "runtime_error": "#1565c0", "import_error": "#283593", "missing_function": "#5c6bc0",
                  "memory_limit": "#8d6e63", "output_limit": "#a1887f", "cpu_limit": "#bcaaa4",
                  "crashed": "#37474f", "invalid_submission": "#78909c", "ungradable": "#bdbdbd"}
OTHER_VERDICT = "#455a64"
FONT = {"family": "system-ui, -apple-system, 'Segoe UI', 'DejaVu Sans', sans-serif", "size": 12}


def _layout(title: str, height: int, **extra) -> dict:
    # the title at the top of the figure, the legend (up to two rows) between it and the plot
    layout = {"title": {"text": title, "x": 0.01, "xanchor": "left", "y": 0.98, "yanchor": "top",
                        "yref": "container", "font": {"size": 14}},
              "height": height, "font": FONT, "margin": {"l": 60, "r": 20, "t": 96, "b": 50},
              "paper_bgcolor": "#ffffff", "plot_bgcolor": "#fafbfc", "hovermode": "closest",
              "legend": {"orientation": "h", "x": 0.0, "y": 1.02, "yanchor": "bottom"}}
    layout.update(extra)
    return layout


def _vertical(x: float, top: float, name: str, color: str, dash: str) -> dict:
    return {"type": "scatter", "mode": "lines", "name": name, "x": [x, x], "y": [0.0, top],
            "line": {"color": color, "width": 2, "dash": dash}, "hoverinfo": "name+x"}


def metric_distribution(metric: dict, gradable: int, target_pass: float) -> dict:
    """The figure of one metric record of calibration.json (grader.calibrate.stats)."""
    done = sorted(((v["value"], v["submission"], v["verdict"]) for v in metric["values"] if v["completed"]),
                  key=lambda item: (item[0], str(item[1])))
    scale = 1.0 / gradable if gradable else 0.0
    xs = [value for value, _, _ in done]
    ys = [(i + 1) * scale for i in range(len(done))]
    labels = [f"{name}: {number(value, metric['metric'])} ({verdict})" for value, name, verdict in done]
    sizes = [7] * len(xs)
    if xs:  # the curve rises from 0 at the smallest value; that first point carries no marker
        xs, ys, labels, sizes = [xs[0]] + xs, [0.0] + ys, [""] + labels, [0] + sizes
    data = [{"type": "scatter", "mode": "lines+markers", "name": "completed flights", "x": xs, "y": ys,
             "text": labels, "hoverinfo": "text", "line": {"color": COLORS["curve"], "shape": "hv", "width": 2},
             "marker": {"color": COLORS["curve"], "size": sizes}}]
    if metric["threshold"] is not None:
        data.append(_vertical(metric["threshold"], 1.0, "threshold", COLORS["threshold"], "solid"))
    if metric["suggested"]:
        data.append(_vertical(suggested_limit(metric["suggested"]), 1.0, f"suggested for {target_pass:.0%}",
                              COLORS["suggested"], "dash"))
    if xs:
        edges = xs + [d["x"][0] for d in data[1:]]
        span = [min(edges), max(edges)]
        data.append({"type": "scatter", "mode": "lines", "name": f"target {target_pass:.0%}", "x": span,
                     "y": [target_pass, target_pass], "hoverinfo": "name",
                     "line": {"color": COLORS["target"], "width": 1, "dash": "dot"}})
    unit = metric["unit"]
    axis_title = metric["label"] + (f", {unit}" if unit else "")
    return {"data": data, "layout": _layout(
        f"{metric['label'][0].upper() + metric['label'][1:]}: {len(done)} completed of {gradable}", 350,
        xaxis={"title": {"text": axis_title}, "gridcolor": "#e3e6ea", "zeroline": False},
        yaxis={"title": {"text": "share at or below"}, "range": [0, 1.05], "tickformat": ".0%",
               "gridcolor": "#e3e6ea"})}


def verdict_mix(scenarios: list[dict]) -> dict:
    """One horizontal stacked bar per scenario: how many members got each verdict."""
    names = [s["name"] for s in scenarios]
    verdicts = []
    for s in scenarios:
        verdicts += [v for v in s["verdicts"] if v not in verdicts]
    data = []
    for verdict in verdicts:
        counts = [s["verdicts"].get(verdict, 0) for s in scenarios]
        data.append({"type": "bar", "orientation": "h", "name": verdict, "y": names, "x": counts,
                     "marker": {"color": VERDICT_COLORS.get(verdict, OTHER_VERDICT)},
                     "hovertemplate": f"%{{y}}: %{{x}} {verdict}<extra></extra>"})
    return {"data": data, "layout": _layout("Verdicts per scenario", 120 + 34 * len(names), barmode="stack",
                                            xaxis={"title": {"text": "submissions"}, "gridcolor": "#e3e6ea"},
                                            yaxis={"autorange": "reversed"})}
