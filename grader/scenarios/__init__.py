"""Scenarios: the YAML files that say what one graded flight is (format: scenarios/README.md).

    from grader.scenarios import load_scenarios
    scenarios = load_scenarios([Path("scenarios/public")], include_hidden=False)
"""
from .load import ScenarioError, find_scenarios, load_scenario, load_scenarios
from .model import ErrorCredit, Scenario, Scoring, TimeCredit

__all__ = ["Scenario", "Scoring", "TimeCredit", "ErrorCredit", "ScenarioError",
           "load_scenario", "load_scenarios", "find_scenarios"]
