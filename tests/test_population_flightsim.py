"""submissions/population-flightsim/: the flightsim form's calibration population.

Every member declares its outcome on each scenario of scenarios/flightsim/ (what `grader
calibrate` gave when the thresholds were set); the test grades them all through the sandbox on
one of them, cf_gusty_line, where the sound members pass and the step, unclipped and fast ones
each fail their own way (the slow one, whose failure is a completion time, only in calibrate),
and checks the population's shape.
"""
from __future__ import annotations

import functools
from pathlib import Path

import pytest
import yaml

from grader.batch import grade_many
from grader.commands.common import default_jobs
from grader.grade.layout import form_of
from grader.grade.pipeline import grade_submission, submission_sha256
from grader.scenarios import load_scenarios
from grader.verdicts import VERDICTS

ROOT = Path(__file__).resolve().parents[1]
POPULATION = ROOT / "submissions" / "population-flightsim"
MEMBERS = sorted(p.name for p in POPULATION.iterdir() if (p / "expect.yaml").is_file())
SCENARIOS = load_scenarios([ROOT / "scenarios" / "flightsim"], include_hidden=True)
GRADED_ON = "cf_gusty_line"
# flown by calibrate, not here: its outcome is a completion time 3 times the others' (the test's cost)
NOT_FLOWN_HERE = {"geo_slow_constspeed"}


def expectation(member: str) -> dict:
    return yaml.safe_load((POPULATION / member / "expect.yaml").read_text())


def test_the_population_is_large_distinct_and_declared():
    assert len(MEMBERS) >= 8
    assert len({submission_sha256(POPULATION / m) for m in MEMBERS}) == len(MEMBERS)
    assert all(form_of(POPULATION / m) == "flightsim" for m in MEMBERS)
    names = {s.name for s in SCENARIOS}
    families = set()
    for m in MEMBERS:
        expect = expectation(m)
        families.add(expect["family"])
        assert set(expect["outcomes"]) == names, m  # every scenario of the form declared
        assert set(expect["outcomes"].values()) <= set(VERDICTS), m
    assert families == {"geometric", "small_angle_pd"}
    # both sides of every threshold: some members pass each scenario, some fail it
    for name in names - {"cf_hover"}:
        verdicts = {expectation(m)["outcomes"][name] for m in MEMBERS}
        assert "ok" in verdicts and len(verdicts) > 1, (name, verdicts)


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    scenarios = [s for s in SCENARIOS if s.name == GRADED_ON]
    results = grade_many([POPULATION / m for m in MEMBERS if m not in NOT_FLOWN_HERE], scenarios, tmp_path_factory.mktemp("population"),
                         jobs=default_jobs(), allow_weak_isolation=True, progress=False,
                         grade_fn=functools.partial(grade_submission, write=False))
    return {r["submission"]: r["scenarios"][0] for r in results}


@pytest.mark.parametrize("member", sorted(set(MEMBERS) - NOT_FLOWN_HERE))
def test_each_member_gets_its_declared_outcome(graded, member):
    entry = graded[member]
    assert entry["verdict"] == expectation(member)["outcomes"][GRADED_ON], (member, entry["message"], entry["reasons"])
