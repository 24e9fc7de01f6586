"""submissions/population/, its Matlab members (written the way real students of the course
wrote): every one gets the outcomes its expect.yaml declares on the public scenarios, each
flight an Octave child in the sandbox, as `grader calibrate` grades them.
"""
from __future__ import annotations

import pytest

from population_members import check_member, grade, members

MATLAB = members("matlab")


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    return grade(MATLAB, tmp_path_factory.mktemp("population_matlab"))


def test_the_matlab_members_are_the_courses_failures():
    assert len(MATLAB) >= 10


@pytest.mark.parametrize("member", MATLAB)
def test_member_gets_its_declared_outcomes(graded, member):
    check_member(graded, member)
