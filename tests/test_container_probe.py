"""The container set on a container-like host: its probe refuses a badly set up image, and
the child sees what the set promises. Runs only there (tests/test_container_host.py makes
the host and runs this file in it; elsewhere every test here is skipped).

Each test leaves one mistake in the image (a readable hidden directory, a world-writable
file, a socket any uid may connect to), sees the probe name it and refuse, then fixes
it and sees the probe pass.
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
from grader.sandbox.policy import probe_container, protected_paths
from reference.loop import Termination, fly
from reference.vehicle import nanoplus

HOVERPD = Path(__file__).resolve().parents[1] / "submissions" / "hostile" / "_shared" / "hoverpd.py"

pytestmark = pytest.mark.skipif(not probe_isolation().get("container"),
                                reason="not a container-like host: " + probe_isolation().get("container_error", ""))


@pytest.fixture
def exposed():
    """A directory under the image's /tmp that any uid may traverse (pytest's are root-only)."""
    base = Path(tempfile.mkdtemp(dir="/tmp", prefix="exposed-"))
    base.chmod(0o755)
    yield base
    shutil.rmtree(base)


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
    from grader.sandbox import policy
    answer_key = exposed / "answer_key"
    answer_key.mkdir()
    (answer_key / "controller.py").write_text("GAINS = [1, 2, 3]\n")
    answer_key.chmod(0o711)
    place = policy._place_canary
    monkeypatch.setattr(policy, "_place_canary",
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
