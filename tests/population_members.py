"""submissions/population/: its members, their declared outcomes, and their grading as
`grader calibrate` grades them (through the sandbox, in parallel worker processes).

Shared by tests/test_population.py (the Python members) and tests/test_population_matlab.py
(the Matlab ones): two files, so that the suite's workers grade the two halves side by side.
"""
from __future__ import annotations

import functools
import re
from pathlib import Path

import yaml

from grader.batch import grade_many
from grader.commands.common import default_jobs
from grader.grade.pipeline import grade_submission
from grader.scenarios import load_scenarios

ROOT = Path(__file__).resolve().parents[1]
POPULATION = ROOT / "submissions" / "population"
MEMBERS = sorted(p.name for p in POPULATION.iterdir() if (p / "expect.yaml").is_file())
SHIPPED = load_scenarios([ROOT / "scenarios"], include_hidden=True)
FAMILIES = ("handout_pd", "lqr", "geometric")


def language(member: str) -> str:
    return "matlab" if (POPULATION / member / "controller.m").is_file() else "python"


def members(of_language: str) -> list:
    return [m for m in MEMBERS if language(m) == of_language]


def expectation(member: str) -> dict:
    return yaml.safe_load((POPULATION / member / "expect.yaml").read_text())


def allowed(outcome) -> tuple[set, str | None]:
    """(the verdicts allowed, a pattern one reason must match) of one expect.yaml outcome."""
    if isinstance(outcome, dict):
        verdicts, reason = outcome["verdict"], outcome.get("reason")
    else:
        verdicts, reason = outcome, None
    return set([verdicts] if isinstance(verdicts, str) else verdicts), reason


def grade(names: list, out_dir: Path) -> dict:
    """{member: {scenario: its results.json entry}} for the members named, each on the
    shipped scenarios its expect.yaml declares."""
    wanted = {name for m in names for name in expectation(m)["outcomes"]}
    scenarios = [s for s in SHIPPED if s.name in wanted]
    results = grade_many([POPULATION / m for m in names], scenarios, out_dir, jobs=default_jobs(),
                         allow_weak_isolation=True, progress=False,
                         grade_fn=functools.partial(grade_submission, write=False))
    return {r["submission"]: {s["name"]: s for s in r["scenarios"]} for r in results}


def check_member(graded: dict, member: str) -> None:
    """Every outcome member declares, against what grade() gave."""
    for name, outcome in expectation(member)["outcomes"].items():
        entry = graded[member][name]
        verdicts, reason = allowed(outcome)
        assert entry["verdict"] in verdicts, (member, name, entry["verdict"], entry["reasons"])
        if reason:
            assert any(re.search(reason, r) for r in entry["reasons"]), (member, name, reason, entry["reasons"])
