"""submissions/population/: every member gets the outcomes its expect.yaml declares on the
shipped scenarios, graded through the sandbox as `grader calibrate` grades them.

The members fly in parallel worker processes (grader.batch.grade_many), once for the module.
"""
from __future__ import annotations

import functools
import re
from pathlib import Path

import pytest
import yaml

from grader.batch import grade_many
from grader.commands.common import default_jobs
from grader.grade.pipeline import grade_submission, submission_sha256
from grader.scenarios import load_scenarios
from grader.verdicts import VERDICTS

ROOT = Path(__file__).resolve().parents[1]
POPULATION = ROOT / "submissions" / "population"
MEMBERS = sorted(p.name for p in POPULATION.iterdir() if (p / "expect.yaml").is_file())
SHIPPED = load_scenarios([ROOT / "scenarios"], include_hidden=True)
FAMILIES = ("handout_pd", "lqr", "geometric")


def expectation(member: str) -> dict:
    return yaml.safe_load((POPULATION / member / "expect.yaml").read_text())


def allowed(outcome) -> tuple[set, str | None]:
    """(the verdicts allowed, a pattern one reason must match) of one expect.yaml outcome."""
    if isinstance(outcome, dict):
        verdicts, reason = outcome["verdict"], outcome.get("reason")
    else:
        verdicts, reason = outcome, None
    return set([verdicts] if isinstance(verdicts, str) else verdicts), reason


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    names = {name for m in MEMBERS for name in expectation(m)["outcomes"]}
    scenarios = [s for s in SHIPPED if s.name in names]
    results = grade_many([POPULATION / m for m in MEMBERS], scenarios, tmp_path_factory.mktemp("population"),
                         jobs=default_jobs(), allow_weak_isolation=True, progress=False,
                         grade_fn=functools.partial(grade_submission, write=False))
    return {r["submission"]: {s["name"]: s for s in r["scenarios"]} for r in results}


def test_the_population_is_large_distinct_and_declared():
    assert len(MEMBERS) >= 12
    assert len({submission_sha256(POPULATION / m) for m in MEMBERS}) == len(MEMBERS)
    shipped = {s.name for s in SHIPPED}
    for m in MEMBERS:
        expect = expectation(m)
        assert expect["family"] in FAMILIES, m
        assert set(expect["outcomes"]) <= shipped, (m, set(expect["outcomes"]) - shipped)
        for name, outcome in expect["outcomes"].items():
            verdicts, _ = allowed(outcome)
            assert verdicts <= set(VERDICTS), (m, name, verdicts)
        lines = [line for line in (POPULATION / m / "README.md").read_text().splitlines() if line.strip()]
        assert len(lines) == 1, f"{m}/README.md: one line saying what it is"
        assert any((POPULATION / m / name).is_file() for name in ("controller.py", "controller.m")), m


@pytest.mark.parametrize("member", MEMBERS)
def test_member_gets_its_declared_outcomes(graded, member):
    for name, outcome in expectation(member)["outcomes"].items():
        entry = graded[member][name]
        verdicts, reason = allowed(outcome)
        assert entry["verdict"] in verdicts, (member, name, entry["verdict"], entry["reasons"])
        if reason:
            assert any(re.search(reason, r) for r in entry["reasons"]), (member, name, reason, entry["reasons"])


def test_no_shipped_scenario_fails_every_handout_pd_controller(graded):
    pds = [m for m in MEMBERS if expectation(m)["family"] == "handout_pd"]
    assert len(pds) >= 8
    for scenario in SHIPPED:
        flown = [m for m in pds if scenario.name in graded[m]]
        if not flown:
            continue  # a scenario the population has not been calibrated on yet
        passing = [m for m in flown if graded[m][scenario.name]["verdict"] == "ok"]
        assert passing, f"{scenario.name} fails every handout-style PD of the population"
