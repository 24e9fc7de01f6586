"""Scoring: the handout's trajectory geometry (spec), flight metrics, and points with reasons."""
from .metrics import METRIC_NAMES, compute_metrics
from .score import score_scenario, total
from .spec import Check, check_trajectory, sample_times

__all__ = ["Check", "check_trajectory", "sample_times", "compute_metrics", "METRIC_NAMES",
           "score_scenario", "total"]
