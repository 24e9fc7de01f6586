"""The flightsim form as students write it: each variant gets its declared verdict and sentence.

Every case of submissions/flightsim_variants/ flies tests/fixtures/flightsim/short_line.yaml in
the sandbox (as grader grade does), and each failing one in process too (the answer key's
path); both must give the case's declared verdict and sentence.
"""
from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

from grader.grade.layout import LayoutError, form_of, inspect
from grader.grade.pipeline import check_submission, run_scenario
from grader.sandbox import probe_isolation, strict_possible
from grader.scenarios import load_scenario

ROOT = Path(__file__).resolve().parents[1]
VARIANTS = ROOT / "submissions" / "flightsim_variants"
CASES = sorted(p.name for p in VARIANTS.iterdir() if (p / "expect.yaml").is_file())
SCENARIO = ROOT / "tests" / "fixtures" / "flightsim" / "short_line.yaml"


@pytest.fixture(scope="module")
def scenario():
    return load_scenario(SCENARIO)


def _check(case: str, expect: dict, run) -> None:
    entry = run.entry
    assert entry["verdict"] == expect["verdict"], (case, entry["verdict"], entry["message"], entry["reasons"])
    if expect.get("message"):
        assert re.search(expect["message"], entry["message"]), (case, entry["message"])
    if expect.get("reason"):
        assert any(re.search(expect["reason"], r) for r in entry["reasons"]), (case, entry["reasons"])
    for pattern in [expect["stdout"]] if expect.get("stdout") else []:
        assert re.search(pattern, run.artifacts.stdout, re.M), (case, run.artifacts.stdout[:300])


@pytest.mark.skipif(not strict_possible(probe_isolation()), reason="no strict sandbox on this host")
@pytest.mark.parametrize("case", CASES)
def test_variant_in_the_sandbox(case, scenario):
    expect = yaml.safe_load((VARIANTS / case / "expect.yaml").read_text())
    _check(case, expect, run_scenario(VARIANTS / case, scenario, isolation="strict"))


# the failures: each raised its own way in this process (the flights that pass share their numbers'
# flattening with the sandbox's child, reference/flightsim_api.py, and are flown above)
FAILING = [c for c in CASES if yaml.safe_load((VARIANTS / c / "expect.yaml").read_text())["verdict"] != "ok"]


@pytest.mark.parametrize("case", FAILING)
def test_variant_in_process_agrees(case, scenario, capsys):
    expect = yaml.safe_load((VARIANTS / case / "expect.yaml").read_text())
    run = run_scenario(VARIANTS / case, scenario, in_process=True)
    capsys.readouterr()  # the prints of prints_every_call_ok
    assert run.entry["verdict"] == expect["verdict"], (case, run.entry["message"])
    if expect.get("message") and expect["verdict"] != "invalid_submission":
        assert re.search(expect["message"], run.entry["message"]), (case, run.entry["message"])


def test_the_form_is_told_from_the_files(tmp_path):
    assert inspect(ROOT / "submissions" / "reference-flightsim").kind == "flightsim"
    assert inspect(ROOT / "submissions" / "reference").kind == "python"
    (tmp_path / "se3_control.py").write_text("class SE3Control: pass\n")
    assert form_of(tmp_path) == "flightsim"
    layout = inspect(tmp_path)  # waypoint_traj.py missing: its scenarios fail, naming the file
    assert "there is no waypoint_traj.py" in layout.fault(["controller", "waypoint_traj"])[1]
    assert layout.fault(["controller"]) is None
    assert "the function form" in layout.fault(["controller", "circle"])[1]
    (tmp_path / "circle.py").write_text("def circle(t, qn): pass\n")
    with pytest.raises(LayoutError, match=r"se3_control\.py .* beside circle\.py"):
        form_of(tmp_path)
    # a usage error for the commands, naming the files
    assert re.search(r"se3_control\.py.*circle\.py", check_submission(tmp_path)[0])


def test_the_flightsim_kit_ships_its_starter_and_public_scenarios_only(tmp_path):
    import zipfile

    from grader.cli import main
    out = tmp_path / "kit.zip"
    assert main(["kit", "--form", "flightsim", "--out", str(out)]) == 0
    names = zipfile.ZipFile(out).namelist()
    assert "quadgrader-student-kit/my_submission/se3_control.py" in names
    assert "quadgrader-student-kit/scenarios/flightsim/public/cube.yaml" in names
    assert not [n for n in names if "hidden/" in n or "reference-flightsim" in n or "/scenarios/public/" in n]


def test_a_course_test_file_imports_as_a_scenario_of_the_form(tmp_path):
    import json

    from grader.cli import main
    course = tmp_path / "test_step.json"
    course.write_text(json.dumps({"initial_state": {"x": [0, 0, 1], "v": [0, 0, 0], "q": [0, 0, 0.0998, 0.995],
                                                    "w": [0, 0, 0]},
                                  "points": [[0, 0, 1], [1, 0, 1]]}))
    assert main(["scenario", "import", str(course), "--out", str(tmp_path / "out"), "--radius", "1.0"]) == 0
    text = (tmp_path / "out" / "test_step.yaml").read_text()
    assert "test_step.json" in text.splitlines()[0]  # where it came from
    s = load_scenario(tmp_path / "out" / "test_step.yaml")
    assert s.points == ((0.0, 0.0, 1.0), (1.0, 0.0, 1.0)) and s.waypoint_radius_m == 1.0
    assert s.termination.course_stop and s.termination.t_final == 60 and s.vehicle_model == "crazyflie"
    assert s.initial_state["quat"] == [0.995, 0.0, 0.0, 0.0998]  # i, j, k, w reordered
    bad = tmp_path / "test_bad.json"
    bad.write_text(json.dumps({"initial_state": {"x": [0, 0, 0], "v": [0, 0, 0], "q": [0, 0, 0, 1]},
                               "points": [[0, 0, 0]]}))
    from grader.scenarios.course_import import ImportProblem, scenario_yaml
    with pytest.raises(ImportProblem, match=r"test_bad\.json: missing key 'initial_state\.w'"):
        scenario_yaml(bad)
    assert main(["scenario", "import", str(bad), "--out", str(tmp_path / "out")]) == 2


def test_the_flightsim_autograder_packs_the_forms_scenarios_and_finds_its_files(tmp_path):
    import zipfile

    from grader.gradescope import build_autograder
    from grader.gradescope.run import find_submission
    names = zipfile.ZipFile(build_autograder(tmp_path / "a.zip", form="flightsim")).namelist()
    assert "scenarios/public/cube.yaml" in names and "scenarios/hidden/zigzag_lag.yaml" in names
    assert not [n for n in names if n.startswith("scenarios/") and n.endswith("helix.yaml")]
    upload = tmp_path / "upload" / "proj1_1" / "code"
    upload.mkdir(parents=True)
    (upload / "se3_control.py").write_text("class SE3Control: pass\n")
    assert find_submission(tmp_path / "upload") == upload
