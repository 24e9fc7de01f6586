"""Grading one submission: its snapshot, then scenario by scenario, from YAML to results.json and the HTML report."""
from .pipeline import Ungradable, grade_submission, run_scenario, submission_sha256
from .snapshot import Snapshot, fingerprint_submission, snapshot_submission

__all__ = ["Ungradable", "grade_submission", "run_scenario", "submission_sha256", "Snapshot",
           "snapshot_submission", "fingerprint_submission"]
