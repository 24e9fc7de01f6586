"""The snapshot of a submission directory (grader/grade/snapshot.py): what it hashes, where it lives,
who can read it, and the refusals that the corpus (test_submission_corpus.py) does not reach.
"""
from __future__ import annotations

import json
import os
import shutil
import stat
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

import grader.grade.pipeline as pipeline
import grader.grade.snapshot as snapshot_module
from grader.grade.pipeline import grade_submission, submission_sha256
from grader.grade.snapshot import (Snapshot, fingerprint_submission, shown, snapshot_submission,
                                   sweep_stale_staging)
from grader.sandbox.limits import SubmissionLimits
from grader.scenarios import load_scenario

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = ROOT / "submissions" / "reference"
HOVER = ROOT / "scenarios" / "public" / "hover.yaml"
IS_ROOT = os.geteuid() == 0
STRANGER = 62990  # a uid no file here belongs to (the sandbox's slot uids are 62000 + slot)


def _copy_reference(where: Path, name: str = "alice") -> Path:
    target = where / name
    shutil.copytree(REFERENCE, target, ignore=shutil.ignore_patterns("__pycache__"))
    return target


def _staging_dirs() -> set[str]:
    prefix = f"quadgrader-snapshot-{os.getpid()}-"
    return {p for p in os.listdir(tempfile.gettempdir()) if p.startswith(prefix)}


def _as_stranger(fn, *args):
    """fn(*args) in a forked child running as an unprivileged uid (root only); its JSON result.

    Forked rather than started: the interpreter may live where that uid cannot reach it.
    """
    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: drop to the stranger, answer, and leave without running pytest's exit
        try:
            os.close(read)
            os.setgroups([])
            os.setgid(STRANGER)
            os.setuid(STRANGER)
            os.write(write, json.dumps(fn(*args)).encode())
        finally:
            os._exit(0)
    os.close(write)
    with os.fdopen(read) as f:
        answer = f.read()
    os.waitpid(pid, 0)
    return json.loads(answer)


def _stranger_view(staging: str, copy: str) -> list[str]:
    seen = [open(os.path.join(copy, "lib", "gains.py")).read().strip()]
    try:
        os.listdir(staging)
        seen.append("listed")
    except PermissionError:
        seen.append("not listed")
    try:
        open(os.path.join(copy, "controller.py"), "a").close()
        seen.append("written")
    except PermissionError:
        seen.append("not written")
    return seen


# --- the hash ------------------------------------------------------------------------------
def test_the_hash_covers_every_file_the_child_can_read_and_nothing_else(tmp_path):
    sub = _copy_reference(tmp_path)
    first = fingerprint_submission(sub).sha256
    with snapshot_submission(sub) as snap:
        assert snap.sha256 == first and snap.valid
    assert submission_sha256(sub) == first
    # the same files elsewhere, under another name, with other modes and times: the same hash
    twin = _copy_reference(tmp_path / "elsewhere", "bob")
    for path in twin.iterdir():
        path.chmod(0o600)
        os.utime(path, (1, 1))
    assert fingerprint_submission(twin).sha256 == first
    # droppings are skipped, so they do not change it
    (sub / "controller.py~").write_text("old\n")
    (sub / "__pycache__").mkdir()
    (sub / "__pycache__" / "controller.cpython-311.pyc").write_bytes(b"\0")
    assert fingerprint_submission(sub).sha256 == first
    # any other file does, Python or not (a Matlab function, a data table)
    seen = {first}
    for name, content in (("gains.m", "function k = gains()\nk = 1;\n"), ("table.csv", "1,2\n"),
                          ("helpers/filters.py", "A = 1\n")):
        (sub / name).parent.mkdir(exist_ok=True)
        (sub / name).write_text(content)
        seen.add(fingerprint_submission(sub).sha256)
    (sub / "table.csv").write_text("1,3\n")
    seen.add(fingerprint_submission(sub).sha256)
    (sub / "table.csv").rename(sub / "table2.csv")
    seen.add(fingerprint_submission(sub).sha256)
    assert len(seen) == 6, "every added, changed or renamed file must change the hash"


def test_a_refused_submission_has_a_hash_that_changes_when_it_is_fixed(tmp_path):
    sub = _copy_reference(tmp_path)
    os.mkfifo(sub / "pipe.py")
    refused = fingerprint_submission(sub)
    assert not refused.valid and refused.sha256 == fingerprint_submission(sub).sha256  # stable: graded once
    (sub / "pipe.py").unlink()
    (sub / "pipe.py").write_text("X = 1\n")
    assert fingerprint_submission(sub).sha256 != refused.sha256


# --- where the copy lives, and who may read it -----------------------------------------------
def test_the_copy_is_private_owned_by_the_grader_and_readable_by_the_sandbox(tmp_path):
    sub = _copy_reference(tmp_path)
    (sub / "lib").mkdir()
    (sub / "lib" / "gains.py").write_text("KP = 1\n")
    for path in (sub / "lib" / "gains.py", sub / "controller.py"):
        path.chmod(0o600)  # readable by its owner only
    (sub / "lib").chmod(0o700)
    with snapshot_submission(sub) as snap:
        staging = snap.path.parents[1]
        assert snap.path.name == "alice"
        assert stat.S_IMODE(os.stat(staging).st_mode) == (0o711 if IS_ROOT else 0o700)
        assert stat.S_IMODE(os.stat(snap.path / "lib").st_mode) == 0o755
        assert stat.S_IMODE(os.stat(snap.path / "lib" / "gains.py").st_mode) == 0o644
        assert os.stat(snap.path / "controller.py").st_uid == os.geteuid()
        if IS_ROOT:
            # another uid reaches the copy's files by their path, but cannot list the staging root
            assert _as_stranger(_stranger_view, str(staging), str(snap.path)) == \
                ["KP = 1", "not listed", "not written"]
    assert not staging.exists()


def test_the_sandbox_flies_the_copy_not_the_original(tmp_path):
    """As root the child runs as a slot uid that cannot read these originals (mode 0600, in a 0700
    directory): only the copy, readable by that uid, lets the answer key pass."""
    if not pipeline_has_strict_isolation():
        pytest.skip("no strict isolation on this host")
    sub = _copy_reference(tmp_path)
    for path in sub.iterdir():
        path.chmod(0o600)
    sub.chmod(0o700)
    results = grade_submission(sub, [load_scenario(HOVER)], tmp_path / "out")
    [entry] = results["scenarios"]
    assert entry["verdict"] == "ok", entry["reasons"]
    if IS_ROOT:
        assert "uid_drop" in results["isolation"]["layers"]
    assert results["submission"] == "alice" and results["submission_sha256"] == fingerprint_submission(sub).sha256


def pipeline_has_strict_isolation() -> bool:
    from grader.sandbox import probe_isolation, strict_possible
    return strict_possible(probe_isolation())


def test_the_weak_layer_as_root_still_drops_the_uid_through_the_staging_root(tmp_path, monkeypatch):
    """Without namespaces the child reads the copy by its path, as its own uid: the staging root
    lets it pass (0711) without listing it."""
    if not IS_ROOT:
        pytest.skip("the uid is dropped only when grading as root")
    import grader.sandbox as sandbox
    from grader.sandbox.policy import _others_can_traverse, interpreter, numpy_dirs
    sub = _copy_reference(tmp_path)
    with snapshot_submission(sub) as snap:
        assert _others_can_traverse(str(snap.path)), "the policy's own test for dropping the uid"
    if not all(_others_can_traverse(p) for p in (interpreter(), *numpy_dirs())):
        pytest.skip("this host's Python runtime is itself out of reach of other uids")
    nothing = {"bwrap": False, "bwrap_error": "pretending: no user namespaces", "landlock": False,
               "landlock_abi": 0, "seccomp": False, "rlimits": True, "uid_drop": True, "cpu_pin": True}
    monkeypatch.setattr(sandbox, "probe_isolation", lambda: dict(nothing))
    with pytest.warns(RuntimeWarning, match="WEAK"):
        results = grade_submission(sub, [load_scenario(HOVER)], tmp_path / "out", allow_weak_isolation=True)
    [entry] = results["scenarios"]
    assert entry["verdict"] == "ok", entry["reasons"]
    assert "uid_drop" in entry["run"]["isolation"]


def test_the_staging_directory_is_removed_even_when_grading_fails(tmp_path, monkeypatch):
    sub = _copy_reference(tmp_path)
    before = _staging_dirs()

    def broken(*args, **kwargs):
        assert _staging_dirs() - before, "the snapshot exists while the scenarios run"
        raise RuntimeError("the grader broke mid-way")
    monkeypatch.setattr(pipeline, "_parallel_runs", broken)
    with pytest.raises(RuntimeError, match="mid-way"):
        grade_submission(sub, [load_scenario(HOVER)], tmp_path / "out", in_process=True)
    assert _staging_dirs() == before


def test_staging_left_by_a_killed_grader_is_swept_and_nothing_else(tmp_path):
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    stale = tmp_path / f"quadgrader-snapshot-{dead.pid}-abc"
    (stale / "x" / "alice").mkdir(parents=True)
    (stale / "x" / "alice" / "controller.py").write_text("")
    live = tmp_path / f"quadgrader-snapshot-{os.getpid()}-def"
    live.mkdir()
    other = tmp_path / "quadgrader-snapshotter"
    other.mkdir()
    removed = sweep_stale_staging(tmp_path)
    assert removed == [stale] and not stale.exists()
    assert live.exists() and other.exists()


# --- refusals the corpus does not reach --------------------------------------------------------
def test_an_unreadable_file_is_named_when_the_grader_may_not_read_it(tmp_path):
    """Permission denied for real: as root, by a child with a dropped uid (root reads everything);
    otherwise by a file whose owner may not read it."""
    base = Path(tempfile.mkdtemp(prefix="unreadable-"))
    try:
        base.chmod(0o755)
        sub = _copy_reference(base)
        for path in [sub, *sub.iterdir()]:
            path.chmod(0o755 if path.is_dir() else 0o644)
        (sub / "secret.py").write_text("X = 1\n")
        (sub / "private").mkdir()
        (sub / "private" / "notes.txt").write_text("n\n")
        if IS_ROOT:
            (sub / "secret.py").chmod(0o600)   # root's, unreadable to the stranger
            (sub / "private").chmod(0o700)
            problems = _as_stranger(lambda path: fingerprint_submission(path).problems, str(sub))
        else:
            (sub / "secret.py").chmod(0o044)   # others may read it, its owner (the grader) may not
            (sub / "private").chmod(0o055)
            problems = fingerprint_submission(sub).problems
        assert problems == [
            "'private' cannot be read by the grader (permission denied); make it readable (chmod a+r, and a+x "
            "for a directory)",
            "'secret.py' cannot be read by the grader (permission denied); make it readable (chmod a+r, and a+x "
            "for a directory)"]
    finally:
        shutil.rmtree(base, ignore_errors=True)


def test_a_submission_that_is_itself_a_symbolic_link_is_refused(tmp_path):
    _copy_reference(tmp_path)
    (tmp_path / "class").mkdir()
    (tmp_path / "class" / "mallory").symlink_to("/etc")
    snap = fingerprint_submission(tmp_path / "class" / "mallory")
    assert snap.name == "mallory"
    assert snap.problems == ["the submission directory is a symbolic link (to '/etc'); the grader copies only "
                             "real directories: submit the directory itself"]
    assert snap.files == 0


def test_a_file_that_grows_past_its_limit_while_it_is_copied_is_caught(tmp_path, monkeypatch):
    sub = _copy_reference(tmp_path)
    limits = SubmissionLimits(max_file_mb=1)
    (sub / "log.csv").write_bytes(b"x" * ((1 << 20) - 10))  # under the limit when looked at

    def grow(source, rel):
        if rel == b"log.csv":
            with open(sub / "log.csv", "ab") as f:
                f.write(b"y" * 100)
    monkeypatch.setattr(snapshot_module, "BEFORE_OPEN_HOOK", grow)
    with snapshot_submission(sub, limits=limits) as snap:
        assert snap.problems == ["'log.csv' grew past the limit of 1 MiB for one file (max_file_mb) while it was "
                                 "being copied; leave large data out of the submission"]
        assert os.path.getsize(snap.path / "log.csv") <= 1 << 20  # never more than the limit copied


def test_a_file_that_disappears_before_it_is_opened_is_named(tmp_path, monkeypatch):
    sub = _copy_reference(tmp_path)
    (sub / "gains.py").write_text("KP = 1\n")
    monkeypatch.setattr(snapshot_module, "BEFORE_OPEN_HOOK",
                        lambda source, rel: (sub / "gains.py").unlink() if rel == b"gains.py" else None)
    snap = fingerprint_submission(sub)
    assert snap.problems == ["'gains.py' changed while the submission was being copied (it was a regular file, "
                             "then gone); the grader copies only regular files and directories: grade it again "
                             "once nothing writes to it"]


def test_the_limits_are_the_callers_to_choose_and_must_be_positive(tmp_path):
    sub = _copy_reference(tmp_path)
    snap = fingerprint_submission(sub, limits=SubmissionLimits(max_files=3))
    assert snap.problems[0].startswith("the submission holds more than 3 files and directories (counted in its "
                                       "top directory), over the limit of 3 (max_files)")
    with pytest.raises(ValueError, match="max_depth must be a positive integer"):
        SubmissionLimits(max_depth=0)


def test_many_refusals_are_listed_up_to_a_bound_then_counted(tmp_path):
    sub = _copy_reference(tmp_path)
    for i in range(25):
        os.mkfifo(sub / f"p{i:02d}.py")
    snap = fingerprint_submission(sub)
    assert len(snap.problems) == snapshot_module.PROBLEMS_LISTED + 1
    assert snap.problems[-1] == "5 more entries refused for the same kinds of reasons"
    assert snap.refusal.endswith("(and 20 more problems, listed in the report)")


def test_names_are_shown_escaped_on_one_line():
    assert shown(b"caf\xe9.py") == "'caf\\xe9.py'"
    assert shown("a\nb\tc".encode()) == "'a\\nb\\tc'"
    assert shown(b"back\\x41slash") == "'back\\\\x41slash'"  # a real backslash is doubled: no ambiguity
    assert shown("\u202eyp.txt".encode()) == "'\\u202eyp.txt'"  # a right-to-left override cannot disguise it
    assert shown("café".encode()) == "'café'"
    long = shown(b"d/" * 200)
    assert len(long) < 170 and "…" in long


def test_a_snapshot_can_be_named_and_reports_carry_that_name(tmp_path):
    sub = _copy_reference(tmp_path, "Project1_final_v3")
    with snapshot_submission(sub, name="submission") as snap:
        assert snap.path.name == "submission" and snap.name == "submission"
        results = grade_submission(sub, [load_scenario(HOVER)], tmp_path / "out", in_process=True, snapshot=snap)
        assert snap.path.exists(), "a snapshot handed over is the caller's to remove"
    assert results["submission"] == "submission" and (tmp_path / "out" / "submission" / "results.json").exists()
    assert isinstance(snap, Snapshot) and not snap.path.exists()


@pytest.mark.parametrize("number, raised", [(5, "Ungradable"), (28, "OSError")])  # EIO, ENOSPC
def test_the_graders_own_trouble_copying_is_never_the_students(tmp_path, monkeypatch, number, raised):
    """An I/O error is the grader's (ungradable, never a zero); a full disk stops the grading so
    that the queue keeps the job."""
    sub = _copy_reference(tmp_path)

    def failing(self, *args):
        raise OSError(number, os.strerror(number))
    monkeypatch.setattr(snapshot_module._Walk, "file", failing)
    before = _staging_dirs()
    with pytest.raises(OSError if raised == "OSError" else pipeline.Ungradable) as caught:
        grade_submission(sub, [load_scenario(HOVER)], tmp_path / "out", in_process=True)
    if raised == "Ungradable":
        assert "could not copy the submission (Input/output error); this is not the student's fault" in \
            str(caught.value)
    else:
        assert caught.value.errno == number
    assert _staging_dirs() == before and not (tmp_path / "out").exists()
