"""Grading one submission: scenario by scenario, from YAML to results.json and the HTML report."""
from .pipeline import Ungradable, grade_submission, run_scenario, submission_sha256

__all__ = ["Ungradable", "grade_submission", "run_scenario", "submission_sha256"]
