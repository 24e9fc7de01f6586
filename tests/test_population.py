"""submissions/population/, its Python members: every one gets the outcomes its expect.yaml
declares on the shipped scenarios, graded through the sandbox as `grader calibrate` grades
them; and no shipped scenario fails every handout-style PD. The population as a whole is
checked here too (tests/test_population_matlab.py grades the Matlab members).
"""
from __future__ import annotations

import pytest

from grader.grade.pipeline import submission_sha256
from grader.verdicts import VERDICTS
from population_members import (FAMILIES, MEMBERS, POPULATION, SHIPPED, allowed, check_member, expectation,
                                grade, members)

PYTHON = members("python")


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    return grade(PYTHON, tmp_path_factory.mktemp("population"))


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


@pytest.mark.parametrize("member", PYTHON)
def test_member_gets_its_declared_outcomes(graded, member):
    check_member(graded, member)


def test_no_shipped_scenario_fails_every_handout_pd_controller(graded):
    """Over the Python PDs, which fly every shipped scenario (the Matlab ones fly the public
    ones only): where this holds for some PDs it holds for all of them."""
    pds = [m for m in PYTHON if expectation(m)["family"] == "handout_pd"]
    assert len(pds) >= 8
    for scenario in SHIPPED:
        flown = [m for m in pds if scenario.name in graded[m]]
        if not flown:
            continue  # a scenario the population has not been calibrated on yet
        passing = [m for m in flown if graded[m][scenario.name]["verdict"] == "ok"]
        assert passing, f"{scenario.name} fails every handout-style PD of the population"
