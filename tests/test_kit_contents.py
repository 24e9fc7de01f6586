"""The student kit: open it and prove it holds what students need and nothing the instructor keeps."""
from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
import tarfile
import zipfile
from pathlib import Path

import pytest

from grader.kit import PREFIX, KitError, build_kit

ROOT = Path(__file__).resolve().parents[1]


def _names_and_digests(path: Path) -> dict[str, str]:
    if path.suffix == ".zip":
        with zipfile.ZipFile(path) as archive:
            return {n: hashlib.sha256(archive.read(n)).hexdigest() for n in archive.namelist()}
    with tarfile.open(path) as archive:
        return {m.name: hashlib.sha256(archive.extractfile(m).read()).hexdigest() for m in archive.getmembers()}


def _instructor_digests() -> set[str]:
    return {hashlib.sha256(p.read_bytes()).hexdigest()
            for d in ("scenarios/hidden", "submissions/reference", "submissions/reference-matlab")
            for p in (ROOT / d).rglob("*")
            if p.is_file() and p.stat().st_size and "__pycache__" not in p.parts}


@pytest.mark.parametrize("suffix", [".zip", ".tar.gz"])
def test_the_kit_has_the_student_files_and_nothing_of_the_instructors(tmp_path, suffix):
    kit = build_kit(tmp_path / f"kit{suffix}")
    contents = _names_and_digests(kit)
    names = {n[len(PREFIX):] for n in contents}
    assert all(n.startswith(PREFIX) for n in contents)
    for needed in ("pyproject.toml", "STUDENT_GUIDE.md", "grader/cli.py", "reference/loop.py",
                   "my_submission/controller.py", "my_submission/circle.py", "my_submission/diamond.py",
                   ".github/workflows/selftest.yml"):
        assert needed in names
    public = {f"scenarios/public/{p.name}" for p in (ROOT / "scenarios/public").glob("*.yaml")}
    assert public and public <= names
    forbidden = ("scenarios/hidden", "submissions/", "tests/", "reports/", "bench/", ".ci/")
    assert not [n for n in names if n.startswith(forbidden) or "hidden" in n.split("/")]
    assert not [n for n in names if "__pycache__" in n or n.endswith(".pyc")]
    # by content too: no file in the kit is a hidden scenario or a reference-solution file
    assert _instructor_digests() and not (_instructor_digests() & set(contents.values()))
    # the starter is the starter
    starter = hashlib.sha256((ROOT / "submissions/starter/controller.py").read_bytes()).hexdigest()
    assert contents[PREFIX + "my_submission/controller.py"] == starter


def test_building_twice_gives_identical_bytes(tmp_path):
    a = build_kit(tmp_path / "a.zip").read_bytes()
    b = build_kit(tmp_path / "b.zip").read_bytes()
    assert a == b


def test_a_kit_that_would_leak_the_answer_key_is_refused(tmp_path):
    # a project whose starter is (by mistake) a copy of the reference solution
    fake = tmp_path / "project"
    import shutil
    for part in ("grader", "reference", "scenarios", "ci"):
        shutil.copytree(ROOT / part, fake / part, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy(ROOT / "pyproject.toml", fake / "pyproject.toml")
    shutil.copytree(ROOT / "submissions/reference", fake / "submissions/reference")
    shutil.copytree(ROOT / "submissions/reference", fake / "submissions/starter")
    with pytest.raises(KitError, match="instructor-only submissions/reference"):
        build_kit(tmp_path / "kit.zip", root=fake)
    assert not (tmp_path / "kit.zip").exists()


def test_an_unknown_archive_suffix_is_refused_with_the_fix(tmp_path):
    with pytest.raises(ValueError, match=r"must end in \.zip, \.tar\.gz or \.tgz"):
        build_kit(tmp_path / "kit.rar")


def test_the_unpacked_kit_runs_the_students_selftest(tmp_path):
    with zipfile.ZipFile(build_kit(tmp_path / "kit.zip")) as archive:
        archive.extractall(tmp_path / "x")
    kit = tmp_path / "x" / PREFIX.rstrip("/")
    env = dict(os.environ, PYTHONPATH=str(kit))  # the kit's own grader, not this checkout's
    done = subprocess.run([sys.executable, "-m", "grader", "selftest", "my_submission", "--out", "reports"],
                          cwd=kit, env=env, capture_output=True, text=True, timeout=300)
    assert done.returncode == 1, done.stderr  # the starter fails: it falls
    results = json.loads((kit / "reports/my_submission/results.json").read_text())
    assert {s["visibility"] for s in results["scenarios"]} == {"public"}
    assert results["scenarios"] and not any(s["passed"] for s in results["scenarios"])
    assert (kit / "reports/my_submission/index.html").exists()


def test_the_matlab_kit_ships_the_matlab_starter_and_says_to_install_octave(tmp_path):
    done = subprocess.run([sys.executable, "-m", "grader", "kit", "--language", "matlab", "--out",
                           str(tmp_path / "kit.zip")], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    with zipfile.ZipFile(tmp_path / "kit.zip") as archive:
        names = {n[len(PREFIX):] for n in archive.namelist()}
        readme = archive.read(PREFIX + "README.md").decode()
        guide = archive.read(PREFIX + "STUDENT_GUIDE.md").decode()
        digests = {hashlib.sha256(archive.read(n)).hexdigest() for n in archive.namelist()}
    for name in ("controller.m", "circle.m", "diamond.m", "nanoplus.m"):
        assert f"my_submission/{name}" in names
        assert (ROOT / "submissions/starter-matlab" / name).read_bytes()  # the starter's own files
    assert not [n for n in names if n.startswith("my_submission/") and n.endswith(".py")]
    assert "octave octave-control" in readme and "## Writing Matlab" in guide
    assert "grader/sandbox/octave/bootstrap.m" in names  # the kit's grader grades Matlab too
    assert not (_instructor_digests() & digests)


def test_a_kit_that_would_ship_the_matlab_answer_key_is_refused(tmp_path):
    with pytest.raises(KitError, match="reference-matlab"):
        build_kit(tmp_path / "kit.zip", starter="submissions/reference-matlab")
