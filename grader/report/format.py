"""Numbers with units for people: metric names, their units and the thresholds they meet."""
from __future__ import annotations

import functools
import math

# metric key -> (label, unit shown, scale to that unit, decimals)
METRICS = {
    "completion_time_s": ("completion time", "s", 1.0, 3),
    "rms_error_m": ("RMS position error", "m", 1.0, 4),
    "max_error_m": ("maximum position error", "m", 1.0, 4),
    "path_error_m": ("path error (distance to the path, whatever the timing)", "m", 1.0, 4),
    "final_error_m": ("final position error", "m", 1.0, 4),
    "peak_tilt_deg": ("peak tilt", "°", 1.0, 1),
    "saturation_share": ("time with a rotor saturated", "%", 100.0, 1),
    "controller_ms_median": ("controller time per call, median", "ms", 1.0, 3),
    "controller_ms_max": ("controller time per call, maximum", "ms", 1.0, 3),
}

# a key's unit from its suffix, for metrics and thresholds this table does not name
_SUFFIX_UNITS = (("_s", "s", 1.0, 3), ("_ms", "ms", 1.0, 3), ("_m", "m", 1.0, 4),
                 ("_deg", "°", 1.0, 1), ("_share", "%", 100.0, 1), ("_mb", "MB", 1.0, 1))


def unit_of(key: str) -> tuple[str, float, int]:
    """(unit, scale, decimals) for a metric or threshold key."""
    for metric, threshold in _scenario_threshold_names().items():
        if key == threshold:
            key = metric
    for prefix in ("max_", "min_"):
        if key.startswith(prefix) and key[len(prefix):] in METRICS:
            key = key[len(prefix):]
    if key in METRICS:
        return METRICS[key][1:]
    for suffix, unit, scale, decimals in _SUFFIX_UNITS:
        if key.endswith(suffix):
            return unit, scale, decimals
    return "", 1.0, 4


def label_of(key: str) -> str:
    return METRICS[key][0] if key in METRICS else key.replace("_", " ")


def number(value, key: str = "") -> str:
    """A value with the unit its key implies, e.g. 0.031 for rms_error_m -> '0.0310 m'."""
    if value is None:
        return "—"
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return str(value)
    if not math.isfinite(value):
        return str(value)
    unit, scale, decimals = unit_of(key)
    text = f"{value * scale:.{decimals}f}"
    if unit in ("", "°", "%"):
        return text + unit
    return f"{text} {unit}"


def points(value) -> str:
    if not isinstance(value, (int, float)) or isinstance(value, bool):
        return "—"
    return f"{value:g}"


@functools.lru_cache(maxsize=1)
def _scenario_threshold_names() -> dict:
    """metric -> threshold key, from the scenario format, which owns those names
    (e.g. max_peak_error_m bounds max_error_m)."""
    try:
        from grader.scenarios.schema import THRESHOLDS
    except ImportError:
        return {}
    return {entry[0]: key for key, entry in THRESHOLDS.items() if key.startswith("max_")}


def threshold_key(metric: str, thresholds: dict) -> str | None:
    """The key in ``thresholds`` that bounds ``metric``: the scenario format's name for it,
    else max_<metric> or min_<metric>."""
    named = _scenario_threshold_names().get(metric)
    for key in (named, f"max_{metric}", f"min_{metric}"):
        if key and isinstance(thresholds.get(key), (int, float)) and not isinstance(thresholds[key], bool):
            return key
    return None


def threshold_for(metric: str, thresholds: dict) -> tuple[str, float] | None:
    """('max' or 'min', limit) of the threshold on ``metric``, if the scenario sets one."""
    key = threshold_key(metric, thresholds)
    if key is None:
        return None
    return ("min" if key.startswith("min_") else "max"), float(thresholds[key])


def meets(value, side: str, limit: float) -> bool | None:
    """Whether ``value`` is within its limit; None when there is no value to compare."""
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
        return None
    return value <= limit if side == "max" else value >= limit
