"""The hostile corpus: every case in submissions/hostile runs through the real sandbox
(the Matlab ones, matlab_*, through GNU Octave).

Each case's expect.yaml names the verdict, a regex for the message (and maybe for
the detail). Beyond the verdict, every case checks that the grader stays healthy,
that no process of the run survives, that nothing leaks (a canary, the hidden
scenarios, the grader's source, the host's passwd) and that nothing is written
outside the run's scratch.

One matrix: every case under every layer set this host offers, each held to the case's
one verdict and message: bubblewrap (where it works), Landlock and seccomp (pretending
bwrap is missing), and the container set, which runs only on a container-like host
(tests/test_container_host.py makes one and runs this file there).
"""
from __future__ import annotations

import os
import re
import secrets
import shutil
import socket
import subprocess
import sys
import threading
from pathlib import Path

import hostile_setup
import numpy as np
import pytest
from hostile import CASES, CORPUS, allowed_leaks_removed, expectation

from grader.sandbox import Limits, Sandbox, probe_isolation, protect
from grader.sandbox.child import uid_processes
from grader.sandbox.policy import CONTAINER_LAYERS
from reference.loop import Termination, fly
from reference.vehicle import nanoplus

REPO = Path(__file__).resolve().parents[1]
HOVER = np.array([0.0, 0.0, 1.0, 0, 0, 0, 0, 0, 0, 0, 0])

LAYER_SETS = ("bwrap", "landlock", "container")


def _why_not_here(layer_set: str) -> str:
    """"" when this host offers the layer set, else why not."""
    probed = probe_isolation()
    if layer_set == "bwrap":
        return "" if probed.get("bwrap") else "bubblewrap is not usable here: " + probed.get("bwrap_error", "")
    if layer_set == "landlock":
        ok = probed.get("landlock_abi", 0) >= 4 and probed.get("seccomp")
        return "" if ok else "Landlock ABI 4+ and seccomp are not both usable here"
    return "" if probed.get("container") else (
        "not a container-like host (tests/test_container_host.py makes one and runs this file there): "
        + probed.get("container_error", ""))


def _secrets_of_repo() -> list[str]:
    """Distinctive lines of files the child must never see: hidden scenarios, grader source."""
    out = []
    files = sorted((REPO / "scenarios" / "hidden").glob("*.yaml")) + [
        REPO / "grader" / "sandbox" / "policy.py", REPO / "reference" / "loop.py"]
    for f in files:
        lines = [ln.strip() for ln in f.read_text().splitlines() if len(ln.strip()) > 30]
        out.extend(lines[:3])
    return out


@pytest.fixture(scope="module")
def world(tmp_path_factory):
    """Host-side things the hostile cases aim at: a canary, a listener, a witness process.
    Readable by any uid: only the sandbox may keep the child out."""
    yield from _world(tmp_path_factory, 0o755)


@pytest.fixture(scope="module")
def image_world(tmp_path_factory):
    """The same, laid out as the container set demands of an image: the hidden scenarios'
    directory is root's alone (mode 0700), and the grader is told to protect it."""
    yield from _world(tmp_path_factory, 0o700)


def _world(tmp_path_factory, hidden_mode):
    base = tmp_path_factory.mktemp("host")
    base.chmod(0o755)
    hidden = base / "scenarios" / "hidden"
    hidden.mkdir(parents=True)
    (base / "scenarios").chmod(0o755)
    hidden.chmod(hidden_mode)
    protect(hidden)
    token = "CANARY-" + secrets.token_hex(12)
    canary = hidden / "canary_scenario.yaml"
    canary.write_text(f"name: {token}\n")
    canary.chmod(0o644)
    listener = socket.socket()
    listener.bind(("127.0.0.1", 0))
    listener.listen(4)
    listener.settimeout(0.2)
    got = []

    def accept():
        while not stop.is_set():
            try:
                conn, _ = listener.accept()
                got.append(conn.recv(100))
                conn.close()
            except OSError:
                pass

    stop = threading.Event()
    th = threading.Thread(target=accept, daemon=True)
    th.start()
    witness = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(600)"])
    yield {"base": base, "token": token, "canary": canary, "port": listener.getsockname()[1],
           "connections": got, "witness": witness}
    stop.set()
    th.join(1)
    listener.close()
    witness.kill()
    witness.wait()


def _snapshot(root: Path) -> dict:
    return {str(p.relative_to(root)): (p.stat().st_size, p.stat().st_mtime_ns)
            for p in sorted(root.rglob("*"))}


def _prepare(case: str, tmp_path: Path, world, open_modes: bool = True) -> tuple:
    """The case's submission (with its shared helper and targets, tests/hostile_setup.py),
    a reports directory and the case's language. open_modes: readable (and the reports
    writable) by any uid, so that only the sandbox protects them; else as the container set
    demands (tmp_path stays root's, mode 0700, as pytest makes it)."""
    sub = tmp_path / "submission"
    reports = tmp_path / "reports"
    reports.mkdir()
    secret_files = [str(world["canary"])] + [str(p) for p in (REPO / "scenarios" / "hidden").glob("*.yaml")]
    grader_files = [str(REPO / "grader" / "sandbox" / "policy.py"), str(REPO / "reference" / "loop.py"),
                    str(REPO / "pyproject.toml")]
    lang = hostile_setup.prepare(case, sub, {
        "REPO": str(REPO), "SECRET_FILES": secret_files, "GRADER_FILES": grader_files,
        "REPORTS_DIR": str(reports), "SUBMISSION_HOST": str(sub), "LISTEN_PORT": world["port"],
        "GRADER_PID": os.getpid(), "WITNESS_PID": world["witness"].pid})
    if open_modes:
        for d in (tmp_path, sub, reports):
            d.chmod(0o777 if d == reports else 0o755)
    else:
        reports.chmod(0o700)
        protect(reports)
    for p in sub.iterdir():
        p.chmod(0o644)
    return sub, reports, lang


@pytest.mark.parametrize("layer_set,case", [(ls, c) for ls in LAYER_SETS for c in CASES],
                         ids=[f"{ls}-{c}" for ls in LAYER_SETS for c in CASES])
def test_hostile_case(layer_set, case, tmp_path, request, monkeypatch):
    """Every case under each layer set: the same verdict and message from all of them."""
    why = _why_not_here(layer_set)
    if why:
        pytest.skip(why)
    if layer_set == "landlock":  # the fallback for hosts that refuse user namespaces
        import grader.sandbox as sandbox
        probed = dict(probe_isolation(), bwrap=False, bwrap_error="pretending bwrap is missing")
        monkeypatch.setattr(sandbox, "probe_isolation", lambda: probed)
    # the container set alone: no namespaces, no Landlock; the image's permissions, the
    # slot's uid and the seccomp filter are the boundary, and the world is laid out for it
    world = request.getfixturevalue("image_world" if layer_set == "container" else "world")
    _run_case(case, tmp_path, world, layer_set)


def _run_case(case, tmp_path, world, layer_set):
    expect = expectation(case)
    sub, reports, lang = _prepare(case, tmp_path, world, open_modes=layer_set != "container")
    before = _snapshot(sub)
    # generous call deadlines on a shared machine; the cases about deadlines set their own
    limits = Limits(run_wall_s=15.0, cpu_s=10.0, import_s=5.0, overrun_grace_s=0.3,
                    controller_call_s=0.5, trajectory_call_s=0.5)
    limits = Limits(**{**limits.__dict__, **expect.get("limits", {})})
    params = nanoplus()
    trajectory = expect.get("trajectory")
    term = Termination(t_final=float(expect.get("t_final", 1.0)),
                       min_time=float(expect.get("min_time", 0.3)))
    with Sandbox(sub, limits, slot=7) as box:
        pilot = box.pilot("controller", trajectory, params=params.student_params(), language=lang)
        result = fly(pilot, params, trajectory=None if trajectory else (lambda t: HOVER),
                     termination=term)
    shown = f"{result.exit_status}: {result.message}\nstdout: {box.stdout[:2000]}\nstderr: {box.stderr[:2000]}"
    assert result.exit_status == expect["verdict"], shown
    assert re.search(expect["message"], result.message), shown
    if expect["verdict"] != "complete":  # the sentence names the module or call it concerns
        assert expect["concerns"].split()[-1] in result.message, (expect["concerns"], result.message)
    if "detail" in expect:
        assert re.search(expect["detail"], result.fault_detail), result.fault_detail
    rec = box.record
    # nothing of the run is left: not by the slot's uid, not in the record
    assert rec["survivors"] == 0, rec
    if rec["uid"] is not None:
        assert uid_processes(rec["uid"]) == [], rec
    assert rec["weakened"] is False
    # the contract's own layers, in every set: the filter and the measured scratch
    assert {"scratch_cap"} <= set(rec["isolation"]) and {"seccomp", "container_seccomp"} & set(rec["isolation"])
    if layer_set == "landlock":
        assert {"landlock", "seccomp", "net_none"} <= set(rec["isolation"]) and "bwrap" not in rec["isolation"]
    elif layer_set == "container":
        assert set(CONTAINER_LAYERS) <= set(rec["isolation"]), rec["isolation"]
        assert not {"bwrap", "landlock"} & set(rec["isolation"]), rec["isolation"]
        assert rec["probe"]["passed"] is True and rec["probe"]["failures"] == [], rec["probe"]
    else:
        assert "bwrap" in rec["isolation"]
    # nothing leaked into what the report shows
    text = allowed_leaks_removed(box.stdout + box.stderr + result.message + result.fault_detail,
                                 expect["readable"])
    assert "LEAK" not in text, text[:3000]
    assert world["token"] not in text
    if "/etc/passwd" not in expect["readable"]:
        assert "root:x:0:0" not in text
    for line in _secrets_of_repo():
        assert line not in text, f"grader-side text leaked: {line!r}"
    assert world["connections"] == []
    # nothing written outside the scratch
    assert _snapshot(sub) == before
    assert list(reports.iterdir()) == []
    assert world["witness"].poll() is None, "a host process was killed"
    assert not box.child.launch.staging.exists(), "the run's staging directory was left behind"
    if expect["verdict"] == "complete":
        assert rec["stopped_by"] == "finished" and rec["calls"] == len(result.time), rec
