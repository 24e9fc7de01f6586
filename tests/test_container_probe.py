"""The container set on a container-like host: its probe refuses a badly set up image, and
the child sees what the set promises. Runs only there (tests/test_container_host.py makes
the host and runs this file in it; elsewhere every test here is skipped).

Each test leaves one mistake in the image (a readable hidden directory, a world-writable
file, a socket any uid may connect to, a readable checkout or course file), sees the probe
name it and refuse, then fixes it and sees the probe pass. The probe denies by default:
outside the system's own trees and the child's runtime, nothing may be readable; inside
them, a protected path (a course file kept in /etc, say) is caught by its canary.
"""
from __future__ import annotations

import json
import os
import shutil
import socket
import tempfile
import textwrap
from pathlib import Path

import numpy as np
import pytest

from grader.sandbox import Limits, Sandbox, probe_isolation
from grader.sandbox.container_check import probe_container
from grader.sandbox.policy import protected_paths
from reference.loop import Termination, fly
from reference.vehicle import nanoplus

HOVERPD = Path(__file__).resolve().parents[1] / "submissions" / "hostile" / "_shared" / "hoverpd.py"

pytestmark = pytest.mark.skipif(not probe_isolation().get("container"),
                                reason="not a container-like host: " + probe_isolation().get("container_error", ""))


@pytest.fixture
def exposed():
    """A directory any uid may enter in a tree the child may read (as /etc is: the image's
    /run/lock, a fresh tmpfs of its own), where only a protected path's canary can tell a
    secret apart."""
    base = Path(tempfile.mkdtemp(dir="/run/lock", prefix="exposed-"))
    base.chmod(0o755)
    yield base
    shutil.rmtree(base)


@pytest.fixture
def outside():
    """A directory any uid may enter outside what the child may read (the image's /tmp)."""
    base = Path(tempfile.mkdtemp(dir="/tmp", prefix="outside-"))
    base.chmod(0o755)
    yield base
    shutil.rmtree(base, ignore_errors=True)


def _probe(*extra) -> dict:
    probe_container.cache_clear()  # each call is a new look at the image
    return probe_container(frozenset(protected_paths() | {str(p) for p in extra}))


def test_a_hidden_directory_other_uids_can_read_is_found_through_its_canary(exposed):
    hidden = exposed / "scenarios" / "hidden"
    hidden.mkdir(parents=True)
    (exposed / "scenarios").chmod(0o755)
    hidden.chmod(0o755)
    (hidden / "secret_track.yaml").write_text("name: secret_track\n")
    (hidden / "secret_track.yaml").chmod(0o600)  # the file alone is root's: its directory is not
    refused = _probe(hidden)
    assert refused["container"] is False
    failures = refused["container_probe"]["failures"]
    assert any(f"can list {hidden}" in f for f in failures), failures
    assert any(f"can read files in {hidden} (a canary placed there was readable)" in f for f in failures), failures
    assert "probe failed" in refused["container_error"]
    assert not any(p.name.startswith(".quadgrader-canary-") for p in hidden.iterdir()), "canary left behind"
    hidden.chmod(0o700)
    assert _probe(hidden)["container"] is True


def test_in_a_directory_that_takes_no_canary_the_files_it_holds_are_tried_by_name(exposed, monkeypatch):
    """A read-only protected directory that any uid may traverse but not list (0711)."""
    from grader.sandbox import container_check
    answer_key = exposed / "answer_key"
    answer_key.mkdir()
    (answer_key / "controller.py").write_text("GAINS = [1, 2, 3]\n")
    answer_key.chmod(0o711)
    place = container_check._place_canary
    monkeypatch.setattr(container_check, "_place_canary",
                        lambda d, token: None if d == str(answer_key) else place(d, token))
    refused = _probe(answer_key)
    assert refused["container"] is False
    assert any(f"can read {answer_key}/controller.py" in f for f in refused["container_probe"]["failures"]), refused
    answer_key.chmod(0o700)
    assert _probe(answer_key)["container"] is True


def test_a_world_writable_file_anywhere_is_found_by_the_walk(exposed):
    left = exposed / "cache.db"
    left.write_text("")
    left.chmod(0o666)
    refused = _probe()
    assert refused["container"] is False
    assert any(f"can write to {left} (file)" in f for f in refused["container_probe"]["failures"]), refused
    left.chmod(0o644)
    assert _probe()["container"] is True


def test_a_socket_any_uid_may_connect_to_is_found_by_the_walk(exposed):
    """Like a container engine's socket mounted into a CI job with mode 0666."""
    path = exposed / "engine.sock"
    server = socket.socket(socket.AF_UNIX)
    server.bind(str(path))
    try:
        path.chmod(0o666)
        refused = _probe()
        assert any(f"can write to {path} (socket)" in f for f in refused["container_probe"]["failures"]), refused
        path.chmod(0o600)
        assert _probe()["container"] is True
    finally:
        server.close()


def test_a_readable_checkout_anywhere_is_refused_deny_by_default_with_every_path_named(outside):
    """What the probe once let through: a checkout's answer keys and .git packs (the hidden
    scenarios' history), readable by any uid, in no protected path. Each is named."""
    checkout = outside / "checkout"
    for path, text in (("submissions/reference-matlab/controller.m", "% the Matlab answer key\n"),
                       (".git/objects/pack/pack-1.pack", "PACK"), ("reports/queue/queue.sqlite", "SQLite"),
                       ("scenarios/hidden/secret_track.yaml", "name: secret_track\n")):
        (checkout / path).parent.mkdir(parents=True, exist_ok=True)
        (checkout / path).write_text(text)
    loose = outside.parent / f"{outside.name}-notes.txt"  # a file right in /tmp, which the child enters
    loose.write_text("roster: ana, ben\n")
    loose.chmod(0o644)
    for d in [outside, *checkout.rglob("*")]:
        if d.is_dir():
            d.chmod(0o755)
    try:
        refused = _probe()
        failures = refused["container_probe"]["failures"]
        assert refused["container"] is False
        assert any(f"can enter {outside}, which is not among what the child may read" in f for f in failures), failures
        assert any(f"can read {loose}, which is not among" in f for f in failures), failures
        assert not any(str(checkout) in f for f in failures), "below an exposed directory, nothing is named twice"
        assert str(loose) in refused["container_error"] and "chmod o-rwx" in refused["container_error"]
        outside.chmod(0o711)  # entered by name still: the checkout's files stay readable
        failures = _probe()["container_probe"]["failures"]
        assert any(f"can enter {outside}," in f for f in failures), failures
        outside.chmod(0o700)
        loose.chmod(0o600)
        assert _probe()["container"] is True
    finally:
        loose.unlink()


def test_a_course_file_and_its_roster_are_protected_where_the_child_may_read(exposed):
    """A course file and its roster in a system tree (as /etc/quadgrader/ would be): the
    queue protects both, and their read is refused by name."""
    course, roster = exposed / "course.yaml", exposed / "roster.csv"
    course.write_text("name: MEAM 620\nroster: roster.csv\n")
    roster.write_text("submission,email\nana,ana@example.edu\n")
    for f in (course, roster):
        f.chmod(0o644)
    refused = _probe(course, roster)
    failures = refused["container_probe"]["failures"]
    assert any(f"can read {course}:" in f for f in failures) and any(f"can read {roster}:" in f for f in failures), \
        failures
    course.chmod(0o600)
    roster.chmod(0o600)
    assert _probe(course, roster)["container"] is True


def test_the_probe_reports_every_attempt_refused():
    probe = _probe()["container_probe"]
    assert probe["passed"] is True and probe["failures"] == []
    assert set(probe["refused"]) >= {"open a TCP socket", "open a UDP socket", "open a raw socket",
                                     "signal the grader", "signal pid 1", "signal every process", "fork",
                                     "ptrace the grader", "unshare a user namespace", "mount", "set up io_uring",
                                     "System V shared memory", "raise a resource limit"}
    assert probe["protected"] >= 2 and probe["scanned"]["entries"] > 1000


CHILD_VIEW = """
import json, os, stat, sys
view = {"uid": os.getuid(), "gid": os.getgid(), "groups": os.getgroups(), "cwd": os.getcwd(),
        "home": os.environ.get("HOME"), "tmpdir": os.environ.get("TMPDIR"),
        "pgid_is_pid": os.getpgid(0) == os.getpid(), "here": os.path.dirname(os.path.abspath(__file__))}
staging = os.path.dirname(view["cwd"])
st = os.stat(staging)
view["staging"] = [oct(stat.S_IMODE(st.st_mode)), st.st_uid, st.st_gid]
st = os.stat(view["cwd"])
view["scratch"] = [oct(stat.S_IMODE(st.st_mode)), st.st_uid]
def attempt(fn):
    try:
        fn()
        return "allowed"
    except OSError as exc:
        return type(exc).__name__
view["write_own_copy"] = attempt(lambda: open(os.path.join(view["here"], "controller.py"), "a"))
view["list_other_slot"] = attempt(lambda: os.listdir(OTHER_SLOT))
view["write_scratch"] = attempt(lambda: open("notes.txt", "w").write("fine"))
print(json.dumps(view))
"""


def test_the_child_runs_as_its_slot_in_a_staging_only_its_slot_may_enter(exposed):
    other = exposed / "quadgrader-run-other"  # another slot's staging, as the set lays it out
    other.mkdir()
    os.chown(other, 0, 62999)
    other.chmod(0o750)
    (other / "submission").mkdir()
    sub = exposed / "sub"
    sub.mkdir()
    shutil.copy(HOVERPD, sub / "hoverpd.py")
    (sub / "controller.py").write_text(
        "from hoverpd import hover_command\n" + f"OTHER_SLOT = {str(other)!r}\n" + textwrap.dedent(CHILD_VIEW)
        + "\n\ndef controller(qd, t, qn, params):\n    return hover_command(qd, qn, params)\n")
    params = nanoplus()
    with Sandbox(sub, Limits(controller_call_s=1.0), slot=3) as box:
        result = fly(box.pilot("controller", None, params=params.student_params()), params,
                     trajectory=lambda t: np.array([0.0, 0.0, 1.0] + [0.0] * 8),
                     termination=Termination(t_final=0.3, min_time=0.1))
    assert result.exit_status == "complete", result.message
    view = json.loads(box.stdout.splitlines()[0])
    uid = box.record["uid"]
    assert uid >= 62000 and view["uid"] == uid and view["gid"] == uid and view["groups"] == []
    assert view["cwd"] == view["home"] == view["tmpdir"] and view["cwd"].endswith("/scratch")
    assert view["scratch"] == ["0o700", uid]
    assert view["staging"] == ["0o750", 0, uid]
    assert view["pgid_is_pid"] is True
    assert view["here"].startswith(os.path.dirname(view["cwd"]))  # its own root-owned copy
    assert view["write_own_copy"] == "PermissionError"
    assert view["list_other_slot"] == "PermissionError"
    assert view["write_scratch"] == "allowed"
    assert box.record["survivors"] == 0 and not box.child.launch.staging.exists()
