"""grade_many end to end: real submissions through the real pipeline and sandbox, in parallel.

The scenarios are the shipped hover, once as public and once as a hidden copy, with a
generous per-call limit so that a loaded test machine cannot turn a slow tick into a verdict.
"""
from __future__ import annotations

import csv
import io
import json
import shutil
from pathlib import Path

import pytest
import yaml

from grader.batch import grade_many
from grader.scenarios import load_scenarios

ROOT = Path(__file__).resolve().parents[1]
TIMING = {"cpu_s", "wall_s", "max_rss_mb", "call_ms_median", "call_ms_max", "controller_ms_median",
          "controller_ms_max"}


def _scenarios(tmp_path: Path) -> list:
    data = yaml.safe_load((ROOT / "scenarios/public/hover.yaml").read_text())
    data["limits"] = {"controller_call_s": 2.0}
    (tmp_path / "scen").mkdir()
    (tmp_path / "scen/hover.yaml").write_text(yaml.safe_dump(data))
    hidden = dict(data, name="hover_hidden", visibility="hidden", description="kept back")
    (tmp_path / "scen/hover_hidden.yaml").write_text(yaml.safe_dump(hidden))
    return load_scenarios([tmp_path / "scen"], include_hidden=True)


def _class(tmp_path: Path) -> list[Path]:
    inbox = tmp_path / "class"
    shutil.copytree(ROOT / "submissions/reference", inbox / "alice", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(ROOT / "submissions/starter", inbox / "bob", ignore=shutil.ignore_patterns("__pycache__"))
    (inbox / "carol").mkdir()  # handed in only a controller (the reference's)
    shutil.copy(ROOT / "submissions/reference/controller.py", inbox / "carol/controller.py")
    return [inbox / n for n in ("alice", "bob", "carol")]


def _without_timing(value):
    if isinstance(value, dict):
        return {k: _without_timing(v) for k, v in value.items() if k not in TIMING}
    if isinstance(value, list):
        return [_without_timing(v) for v in value]
    return value


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    tmp_path = tmp_path_factory.mktemp("batch")
    scenarios = _scenarios(tmp_path)
    subs = _class(tmp_path)
    first = grade_many(subs, scenarios, tmp_path / "out1", jobs=2, progress=False)
    second = grade_many(subs, scenarios, tmp_path / "out2", jobs=1, progress=False)
    return tmp_path, first, second


def test_each_student_gets_the_verdicts_of_their_own_work(graded):
    tmp_path, results, _ = graded
    alice, bob, carol = results
    assert [r["submission"] for r in results] == ["alice", "bob", "carol"]
    assert alice["passed"] and alice["score"] == alice["max_score"] == 20.0
    assert not bob["passed"] and bob["score"] == 0.0
    assert {s["verdict"] for s in bob["scenarios"]} == {"fly_away"}  # the starter falls
    # a controller without the trajectory modules still flies the grader's hover: graded, not ungradable
    assert all(s["verdict"] != "ungradable" for r in results for s in r["scenarios"])
    assert carol["scenarios"][0]["verdict"] == "ok"
    for name in ("alice", "bob", "carol"):
        on_disk = json.loads((tmp_path / "out1" / name / "results.json").read_text())
        assert on_disk["submission"] == name
        assert (tmp_path / "out1" / name / "index.html").stat().st_size > 1000


def test_the_csv_matches_the_results_files(graded):
    tmp_path, results, _ = graded
    rows = list(csv.DictReader(io.StringIO((tmp_path / "out1/grades.csv").read_text())))
    assert [r["student"] for r in rows] == ["alice", "bob", "carol"]
    by_name = {r["submission"]: r for r in results}
    for row in rows:
        on_disk = json.loads((tmp_path / "out1" / row["student"] / "results.json").read_text())
        assert float(row["total"]) == on_disk["score"]
        for scenario, full in zip(on_disk["scenarios"], by_name[row["student"]]["scenarios"]):
            assert float(row[f"{scenario['name']} points"]) == scenario["points"]
            # grades.csv is the instructor's: every verdict; the student's file tells a hidden
            # scenario's pass or fail only
            assert row[f"{scenario['name']} verdict"] == full["verdict"]
            assert ("verdict" in scenario) == (scenario["visibility"] == "public")


def test_the_class_page_links_every_report_and_shows_the_pass_rates(graded):
    tmp_path, _, _ = graded
    page = (tmp_path / "out1/index.html").read_text()
    for name in ("alice", "bob", "carol"):
        assert f'href="{name}/index.html"' in page
    assert "hover_hidden" in page and "67 %" in page  # alice and carol of three passed


def test_grading_twice_gives_the_same_results_apart_from_timing_and_identical_class_files(graded):
    tmp_path, first, second = graded
    assert _without_timing(first) == _without_timing(second)
    assert (tmp_path / "out1/grades.csv").read_bytes() == (tmp_path / "out2/grades.csv").read_bytes()
    assert (tmp_path / "out1/index.html").read_bytes() == (tmp_path / "out2/index.html").read_bytes()


def test_the_class_shares_one_plotting_library_and_each_report_points_at_it(graded):
    from grader.report import SHARED_FILE
    tmp_path, _, _ = graded
    out = tmp_path / "out1"
    assert (out / SHARED_FILE).is_file()
    assert sorted(p.name for p in out.glob("*.js")) == [SHARED_FILE]  # one copy for the class
    for name in ("alice", "bob", "carol"):
        page = (out / name / "index.html").read_text()
        if 'class="plots"' in page:  # carol's runs never flew: no plots, no library
            assert f'"src":"../{SHARED_FILE}"' in page and 'id="plotting-library"' not in page
    assert 'class="plots"' in (out / "alice/index.html").read_text()
