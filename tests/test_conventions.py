"""Submissions written as students write them: every convention the guide accepts is graded.

Each case in submissions/conventions/<language>/ declares the verdict it must get on the
handout's public scenarios (hover, helix, diamond: the API is what they test, not the
conditions another scenario adds), and the sentences and notes that must explain it (see
the README there).
The cases are graded through the sandbox, as `grader selftest` does, and the Python ones
also in process (`grader simulate`'s path), which must agree on every verdict. The Matlab
ones (GNU Octave) run only in the sandbox.
"""
from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest
import yaml

from grader.commands.common import default_scenario_dirs
from grader.grade.pipeline import grade_submission, run_scenario
from grader.sandbox import probe_isolation, strict_possible
from grader.scenarios import load_scenarios

ROOT = Path(__file__).resolve().parents[1]
CONVENTIONS = ROOT / "submissions" / "conventions"
CASES = sorted(p.relative_to(CONVENTIONS).as_posix() for p in CONVENTIONS.glob("*/*")
               if (p / "expect.yaml").is_file())


@pytest.fixture(scope="module")
def public():
    return load_scenarios(default_scenario_dirs(include_hidden=False), include_hidden=False)


def declared(public, expect: dict) -> list:
    """The public scenarios a case declares its verdicts on: the handout's three, at least (a
    convention is about the API, not the conditions a scenario adds, such as the motor lag)."""
    names = set(expect["verdicts"])
    assert {"hover", "helix", "diamond"} <= names, names
    return [s for s in public if s.name in names]


def _check(expect: dict, results: dict, case: str, artifacts: dict | None = None) -> None:
    by_name = {s["name"]: s for s in results["scenarios"]}
    for name, verdict in expect["verdicts"].items():
        entry = by_name[name]
        assert entry["verdict"] == verdict, (case, name, entry["verdict"], entry["reasons"])
        pattern = (expect.get("messages") or {}).get(name)
        if pattern:
            assert re.search(pattern, entry["message"]), (case, name, entry["message"])
        for pattern in (expect.get("scenario_notes") or {}).get(name, []):
            assert any(re.search(pattern, n) for n in entry["notes"]), (case, name, pattern, entry["notes"])
    for pattern in expect.get("notes") or []:
        assert any(re.search(pattern, n) for n in results["notes"]), (case, pattern, results["notes"])
    if expect.get("notes") == []:
        assert results["notes"] == [], results["notes"]
    for name, pattern in (expect.get("stdout") or {}).items():
        printed = artifacts[name].stdout
        assert re.search(pattern, printed, re.M), (case, name, pattern, printed[:500])


def _submission(case: str, expect: dict, tmp_path: Path) -> Path:
    """The case's directory, or a copy of it with the files it borrows from other cases."""
    borrow = expect.get("borrow") or {}
    if not borrow:
        return CONVENTIONS / case
    copy = tmp_path / Path(case).name
    shutil.copytree(CONVENTIONS / case, copy)
    for name, source in borrow.items():
        shutil.copy(CONVENTIONS / Path(case).parent / source / name, copy / name)
    return copy


@pytest.mark.skipif(not strict_possible(probe_isolation()), reason="no strict sandbox on this host")
@pytest.mark.parametrize("case", CASES)
def test_convention_graded_in_the_sandbox(case, public, tmp_path):
    expect = yaml.safe_load((CONVENTIONS / case / "expect.yaml").read_text())
    artifacts: dict = {}
    results = grade_submission(_submission(case, expect, tmp_path), declared(public, expect), tmp_path,
                               audience="student",
                               jobs=2, write=False, artifacts_out=artifacts)
    assert results["language"] == case.split("/")[0]
    _check(expect, results, case, artifacts)


@pytest.mark.parametrize("case", [c for c in CASES if c.startswith("python/")])
def test_python_convention_in_process_gets_the_same_verdicts(case, public):
    expect = yaml.safe_load((CONVENTIONS / case / "expect.yaml").read_text())
    for scenario in declared(public, expect):
        entry = run_scenario(CONVENTIONS / case, scenario, in_process=True).entry
        assert entry["verdict"] == expect["verdicts"][scenario.name], (case, scenario.name, entry["reasons"])
        pattern = (expect.get("messages") or {}).get(scenario.name)
        if pattern:
            assert re.search(pattern, entry["message"]), (case, scenario.name, entry["message"])
