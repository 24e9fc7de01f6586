"""Hidden means hidden: a student command never opens or lists anything hidden."""
from __future__ import annotations

import builtins
import io
import os
from pathlib import Path

import pytest

from grader.scenarios import ScenarioError, find_scenarios, load_scenarios

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = "name: {name}\nvisibility: {vis}\ntrajectory: {{source: reference, name: hover}}\n"


@pytest.fixture
def tree(tmp_path):
    """scenarios/{public,hidden}/ plus a loose directory with one public and one hidden file."""
    root = tmp_path / "scenarios"
    for vis, names in (("public", ("p1", "p2")), ("hidden", ("h1",))):
        (root / vis).mkdir(parents=True)
        for n in names:
            (root / vis / f"{n}.yaml").write_text(SCENARIO.format(name=n, vis=vis))
    (root / "hidden" / "deeper").mkdir()
    (root / "hidden" / "deeper" / "h2.yaml").write_text(SCENARIO.format(name="h2", vis="hidden"))
    loose = tmp_path / "loose"
    loose.mkdir()
    (loose / "l_public.yaml").write_text(SCENARIO.format(name="lp", vis="public"))
    (loose / "l_hidden.yaml").write_text(SCENARIO.format(name="lh", vis="hidden"))
    (loose / "notes.txt").write_text("not a scenario")
    return tmp_path


@pytest.fixture
def touched(monkeypatch):
    """Every path opened or listed while the test runs."""
    seen: list[str] = []
    real_open, real_scandir, real_listdir = io.open, os.scandir, os.listdir

    def spy_open(file, *a, **k):
        seen.append(os.fspath(file) if not isinstance(file, int) else "<fd>")
        return real_open(file, *a, **k)

    def spy_scandir(path="."):
        seen.append(os.fspath(path))
        return real_scandir(path)

    def spy_listdir(path="."):
        seen.append(os.fspath(path))
        return real_listdir(path)

    monkeypatch.setattr(io, "open", spy_open)
    monkeypatch.setattr(builtins, "open", spy_open)
    monkeypatch.setattr(os, "scandir", spy_scandir)
    monkeypatch.setattr(os, "listdir", spy_listdir)
    return seen


def test_directories_expand_sorted_and_recursively(tree):
    found = find_scenarios([tree / "scenarios"], include_hidden=True)
    rel = [p.relative_to(tree / "scenarios").as_posix() for p in found]
    assert rel == ["hidden/deeper/h2.yaml", "hidden/h1.yaml", "public/p1.yaml", "public/p2.yaml"]
    assert found == sorted(found)


def test_without_hidden_nothing_under_hidden_is_opened_or_listed(tree, touched):
    scenarios = load_scenarios([tree / "scenarios"], include_hidden=False)
    assert [s.name for s in scenarios] == ["p1", "p2"]
    assert touched, "the spy saw nothing: it is not measuring"
    assert not [p for p in touched if "hidden" in Path(p).parts]


def test_a_hidden_directory_given_explicitly_is_refused_unopened(tree, touched):
    with pytest.raises(ScenarioError) as info:
        find_scenarios([tree / "scenarios" / "hidden"], include_hidden=False)
    assert "refused" in str(info.value) and "hidden" in str(info.value)
    assert not [p for p in touched if "hidden" in Path(p).parts]


def test_a_file_under_hidden_is_refused_by_its_path_without_opening_it(tree, touched):
    target = tree / "scenarios" / "hidden" / "h1.yaml"
    with pytest.raises(ScenarioError) as info:
        load_scenarios([target], include_hidden=False)
    assert "refused" in info.value.message and info.value.path == target
    assert str(target) not in touched


def test_a_file_that_says_hidden_is_skipped_in_a_directory_and_refused_by_name(tree):
    found = find_scenarios([tree / "loose"], include_hidden=False)
    assert [p.name for p in found] == ["l_public.yaml"]
    with pytest.raises(ScenarioError) as info:
        find_scenarios([tree / "loose" / "l_hidden.yaml"], include_hidden=False)
    assert "this scenario is hidden" in str(info.value)
    assert "grader grade" in info.value.fix


def test_instructors_see_everything(tree):
    names = [s.name for s in load_scenarios([tree / "scenarios", tree / "loose"], include_hidden=True)]
    assert sorted(names) == ["h1", "h2", "lh", "lp", "p1", "p2"]


def test_the_same_file_twice_is_loaded_once(tree):
    p = tree / "scenarios" / "public" / "p1.yaml"
    assert find_scenarios([p, tree / "scenarios" / "public"], include_hidden=False) == \
        [p, tree / "scenarios" / "public" / "p2.yaml"]


def test_a_path_that_does_not_exist(tree):
    with pytest.raises(ScenarioError) as info:
        find_scenarios([tree / "nowhere"], include_hidden=False)
    assert "no such file or directory" in str(info.value)


def test_the_shipped_public_scenarios_for_a_student():
    names = {s.name for s in load_scenarios([ROOT / "scenarios"], include_hidden=False)}
    assert names == {"helix", "diamond", "hover", "motor_lag", "course_helix", "course_diamond",
                     "cube", "cf_hover"}  # the last two: the flightsim form's (scenarios/flightsim/public)
