"""Calibration: a population of submissions flown on scenarios, to set fair thresholds.

``calibration(results, scenarios, target_pass)`` (``stats``) reduces the results dicts of
a population to per-scenario figures: pass rate, verdict mix, the distribution of each
scored metric against its threshold, how many each threshold fails, and suggested
thresholds for a target pass rate. ``render_page`` (``page``) draws them for instructors,
hidden scenarios in full. The format of calibration.json is docs/calibration-json.md.
"""
from .page import render_page
from .stats import SCHEMA_VERSION, SCORED_METRICS, calibration, order_statistic, round_up

__all__ = ["calibration", "render_page", "order_statistic", "round_up", "SCHEMA_VERSION", "SCORED_METRICS"]
