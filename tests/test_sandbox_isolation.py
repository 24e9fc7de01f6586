"""What the child can see and do, and that a sandboxed flight is the in-process flight.

These start real children (bubblewrap where usable); each takes a fraction of a second.
"""
from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest
from child_scripts import ATTEMPT

import grader.sandbox as sandbox
from grader.sandbox import Limits, Sandbox, SandboxUnavailable, probe_isolation
from grader.sandbox.child import uid_processes
from grader.sandbox.policy import CHILD_ENV, hidden_package_dirs
from reference.loop import Termination, fly
from reference.pilot import LocalPilot
from reference.vehicle import nanoplus

REPO = Path(__file__).resolve().parents[1]
HOVERPD = REPO / "submissions" / "hostile" / "_shared" / "hoverpd.py"
# generous call deadlines: these tests are about behaviour, and the machine may be shared
EASY = Limits(controller_call_s=1.0, trajectory_call_s=1.0)
needs_bwrap = pytest.mark.skipif(not probe_isolation().get("bwrap"), reason="bubblewrap not usable here")

CIRCLE = '''
import numpy as np


def circle(t, qn):
    if np.isinf(t):
        t = 4.0
    w = 2 * np.pi / 4.0
    return {"pos": np.array([0.5 * np.cos(w * t) - 0.5, 0.5 * np.sin(w * t), 1.0]),
            "vel": np.array([-0.5 * w * np.sin(w * t), 0.5 * w * np.cos(w * t), 0.0]),
            "acc": np.array([-0.5 * w * w * np.cos(w * t), -0.5 * w * w * np.sin(w * t), 0.0]),
            "yaw": 0.1 * t, "yawdot": 0.1}
'''


def _submission(tmp_path: Path, controller_extra: str = "", circle: bool = True) -> Path:
    sub = tmp_path / "sub"
    sub.mkdir()
    (sub / "hoverpd.py").write_text(HOVERPD.read_text())
    (sub / "controller.py").write_text(
        "from hoverpd import hover_command\n" + textwrap.dedent(controller_extra) +
        "\n\ndef controller(qd, t, qn, params):\n    return hover_command(qd, qn, params)\n")
    if circle:
        (sub / "circle.py").write_text(CIRCLE)
    for p in (tmp_path, sub, *sub.iterdir()):
        p.chmod(0o755 if p.is_dir() else 0o644)
    return sub


def _load(path: Path, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    return mod


@needs_bwrap
def test_sandboxed_flight_is_bit_identical_to_the_in_process_flight(tmp_path):
    sub = _submission(tmp_path)
    params = nanoplus()
    term = Termination(t_final=1.0, min_time=0.5)
    with Sandbox(sub, EASY, cpu=0) as box:
        remote = fly(box.pilot("controller", "circle", params=params.student_params()),
                     params, termination=term)
    sys.path.insert(0, str(sub))
    try:
        ctrl, circ = _load(sub / "controller.py", "controller"), _load(sub / "circle.py", "circle")
    finally:
        sys.path.remove(str(sub))
        for name in ("controller", "circle", "hoverpd"):
            sys.modules.pop(name, None)
    local = fly(LocalPilot(ctrl.controller, circ.circle, params.student_params()), params,
                termination=term)
    assert remote.exit_status == local.exit_status == "timeout"
    assert len(remote.time) == len(local.time) == 501
    for name in ("pos", "vel", "quat", "omega", "commanded_thrust", "commanded_moment", "desired_pos"):
        assert np.array_equal(getattr(remote, name), getattr(local, name)), name
    assert box.record["calls"] == 2 + 501  # the two endpoints, then one round trip per tick
    assert box.record["stopped_by"] == "finished" and box.record["exit_code"] == 0


@needs_bwrap
def test_sample_gives_the_student_trajectory_at_each_time(tmp_path):
    sub = _submission(tmp_path)
    times = [0.0, 0.37, 1.0, 3.999, float("inf")]
    with Sandbox(sub, EASY) as box:
        pilot = box.pilot("controller", "circle", params=nanoplus().student_params())
        got = pilot.sample(times)
        start, stop = pilot.endpoints()
    ns = {}
    exec(CIRCLE, ns)  # the same source, in this process
    for row, t in zip(got, times):
        d = ns["circle"](t, 0)
        want = np.concatenate([d["pos"], d["vel"], d["acc"], [d["yaw"], d["yawdot"]]])
        assert np.array_equal(row, want)
    assert np.array_equal(start, got[0]) and np.array_equal(stop, got[-1])


@needs_bwrap
def test_child_sees_a_clean_env_a_private_root_and_no_privilege(tmp_path):
    probe = """
        import json, os, sys
        info = {"uid": os.getuid(), "env": dict(os.environ), "cwd": os.getcwd(),
                "root": sorted(os.listdir("/")), "etc": sorted(os.listdir("/etc")),
                "path": sys.path, "can_write_submission": os.access("/submission", os.W_OK),
                "ppid": os.getppid(), "pid": os.getpid(), "repo_visible": os.path.exists(REPO),
                "home_of_root": sorted(os.listdir("/root")) if os.path.isdir("/root") else None}
        try:
            import grader
            info["grader"] = grader.__file__
        except ImportError:
            info["grader"] = None
        info["hidden"] = {d: (sorted(os.listdir(d)) if os.path.isdir(d) else None) for d in HIDDEN}
        print(json.dumps(info))
    """
    hidden = hidden_package_dirs()
    assert hidden, "the runtime's site-packages should be among the hidden directories"
    sub = _submission(tmp_path, f"REPO = {str(REPO)!r}\nHIDDEN = {hidden!r}\n" + textwrap.dedent(probe),
                      circle=False)
    with Sandbox(sub, EASY) as box:
        pilot = box.pilot("controller", None, params=nanoplus().student_params())
        pilot.tick(0.0, [0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0], [0, 0, 0], [0, 0, 1] + [0] * 8)
    info = json.loads(box.stdout)
    # the scratch is HOME, TMPDIR and the working directory (bwrap's --chdir sets PWD)
    assert info["env"] == {**CHILD_ENV, "HOME": "/scratch", "TMPDIR": "/scratch", "PWD": "/scratch"}
    assert info["cwd"] == "/scratch"
    assert info["etc"] == ["ld.so.cache"]
    assert info["repo_visible"] is False
    # /root appears only where the Python runtime lives under it, and then holds only that
    assert info["home_of_root"] in (None, [".pyenv"])
    assert set(info["root"]) <= {"bin", "dev", "etc", "lib", "lib64", "sbin", "proc", "scratch", "usr",
                                 "quadgrader", "submission", "root"}
    assert info["grader"] is None
    # every installed package of the runtime (the grader's too, however installed) is hidden
    assert all(listing in (None, []) for listing in info["hidden"].values()), info["hidden"]
    assert info["can_write_submission"] is False
    assert info["pid"] == 1  # the init of its own pid namespace
    if os.geteuid() == 0:
        assert box.record["uid"] >= 62000 and "uid_drop" in box.record["isolation"]
        assert info["uid"] == box.record["uid"]  # the namespace maps the slot uid to itself


@needs_bwrap
def test_child_dies_with_the_grader(tmp_path):
    """SIGKILL the grader process mid-run: no process of its sandbox survives."""
    sub = _submission(tmp_path, "import time\ntime.sleep(60)\n", circle=False)
    script = textwrap.dedent(f"""
        import sys, time
        from pathlib import Path
        from grader.sandbox import Limits, Sandbox
        from reference.vehicle import nanoplus
        box = Sandbox(Path({str(sub)!r}), Limits(import_s=60, run_wall_s=90), slot=11).__enter__()
        box.pilot("controller", None, params=nanoplus().student_params())
        print(box.child.launch.uid, flush=True)
        time.sleep(60)
    """)
    grader_proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True,
                                   cwd=REPO)
    uid = int(grader_proc.stdout.readline())

    def interpreter_running():
        for pid in uid_processes(uid):
            try:
                if Path(f"/proc/{pid}/comm").read_text().startswith("python"):
                    return True
            except OSError:
                pass
        return False

    end = time.monotonic() + 10
    while not interpreter_running() and time.monotonic() < end:
        time.sleep(0.02)
    assert interpreter_running(), "the sandboxed interpreter never started"
    grader_proc.kill()
    grader_proc.wait()
    end = time.monotonic() + 2
    while uid_processes(uid) and time.monotonic() < end:
        time.sleep(0.02)
    assert uid_processes(uid) == []


def test_strict_refuses_without_bwrap_and_weak_runs_with_a_warning(tmp_path, monkeypatch):
    fake = {"bwrap": False, "bwrap_error": "bwrap is not installed", "rlimits": True,
            "uid_drop": False, "landlock": False, "seccomp": False, "cpu_pin": True}
    monkeypatch.setattr(sandbox, "probe_isolation", lambda: fake)
    sub = _submission(tmp_path, "print('hello from a weak sandbox')\n", circle=False)
    params = nanoplus()
    with Sandbox(sub, Limits(), isolation="strict") as box:
        with pytest.raises(SandboxUnavailable, match="refuses to run without filesystem and network isolation"):
            box.pilot("controller", None, params=params.student_params())
    hover = np.array([0.0, 0.0, 1.0] + [0.0] * 8)
    with pytest.warns(RuntimeWarning, match="WEAK"):
        with Sandbox(sub, EASY, isolation="weak") as box:
            result = fly(box.pilot("controller", None, params=params.student_params()), params,
                         trajectory=lambda t: hover, termination=Termination(t_final=0.5, min_time=0.2))
    assert result.exit_status == "complete"
    assert box.record["weakened"] is True and "bwrap" not in box.record["isolation"]
    assert "rlimits" in box.record["isolation"] and "clean_env" in box.record["isolation"]
    assert box.stdout == "hello from a weak sandbox\n"


def test_bad_arguments_are_named(tmp_path):
    with pytest.raises(ValueError, match="does not exist"):
        Sandbox(tmp_path / "nope", Limits())
    with pytest.raises(ValueError, match="isolation must be 'strict' or 'weak'"):
        Sandbox(tmp_path, Limits(), isolation="none")
    with pytest.raises(ValueError, match="not a Python identifier"):
        with Sandbox(tmp_path, Limits()) as box:
            box.pilot("../etc/passwd", None, params=nanoplus().student_params())


def test_probe_reports_every_layer():
    layers = probe_isolation()
    assert set(layers) >= {"bwrap", "uid_drop", "rlimits", "landlock", "seccomp", "cpu_pin", "container"}
    assert layers["bwrap"] or layers["bwrap_error"]
    assert layers["container"] or layers["container_error"]  # tried only where nothing stronger holds


@needs_bwrap
def test_prints_before_a_failure_reach_the_report(tmp_path):
    sub = tmp_path / "sub"
    sub.mkdir()
    (sub / "controller.py").write_text(
        "def controller(qd, t, qn, params):\n"
        "    print('thinking at', t)\n"
        "    raise ValueError('no idea')\n")
    for p in (tmp_path, sub, *sub.iterdir()):
        p.chmod(0o755 if p.is_dir() else 0o644)
    hover = np.array([0.0, 0.0, 1.0] + [0.0] * 8)
    params = nanoplus()
    with Sandbox(sub, EASY) as box:
        result = fly(box.pilot("controller", None, params=params.student_params()), params,
                     trajectory=lambda t: hover, termination=Termination(t_final=0.5))
    assert result.exit_status == "runtime_error"
    assert result.message == "controller raised ValueError: no idea (controller.py line 3) at t = 0.000 s"
    assert box.stdout == "thinking at 0.0\n"
    assert "ValueError: no idea" in box.stderr and "ValueError: no idea" in result.fault_detail
    assert box.record["stopped_by"] == "student_error" and box.record["calls"] == 1


@pytest.mark.skipif(os.geteuid() != 0, reason="slot uids are used only as root")
def test_claiming_a_uid_ends_what_a_dead_grader_left_running_as_it():
    from grader.sandbox.policy import claim_uid, slot_uid

    def as_slot_uid():
        os.setgroups([])
        os.setgid(slot_uid(13))
        os.setuid(slot_uid(13))

    leftover = subprocess.Popen(["sleep", "60"], preexec_fn=as_slot_uid)
    try:
        uid, lock = claim_uid(13)
        try:
            if uid != slot_uid(13):
                pytest.skip("another grader on this host holds the slot's uid")
            assert leftover.wait(timeout=5) == -9  # SIGKILL
        finally:
            os.close(lock)
    finally:
        leftover.kill()
        leftover.wait()


CONFINE_PROBE = r"""
import json, os, socket, sys, threading
sys.path.insert(0, sys.argv[1])
import confine
scratch, secret, numpy_site = sys.argv[2], sys.argv[3], sys.argv[4]
confine.apply_landlock([sys.base_prefix, numpy_site, "/usr", "/lib", "/lib64", sys.argv[1]],
                       [scratch, "/dev/null"])
confine.apply_seccomp()
""" + ATTEMPT + r"""
attempt("read_secret", lambda: open(secret).read())
attempt("read_scratch", lambda: os.listdir(scratch))
attempt("create_in_scratch", lambda: open(os.path.join(scratch, "x"), "w"))
attempt("list_root", lambda: os.listdir("/"))
attempt("tcp", lambda: socket.socket())
attempt("udp", lambda: socket.socket(socket.AF_INET, socket.SOCK_DGRAM))
attempt("unix", lambda: socket.socket(socket.AF_UNIX))
attempt("fork", os.fork)
attempt("exec", lambda: os.execv("/usr/bin/true", ["true"]))
attempt("kill_parent", lambda: os.kill(os.getppid(), 0))
attempt("kill_all", lambda: os.kill(-1, 0))
attempt("kill_self", lambda: os.kill(os.getpid(), 0))
attempt("devnull", lambda: open(os.devnull, "w").write("x"))
attempt("write_outside", lambda: open(os.path.join(os.path.dirname(scratch), "x"), "w"))
attempt("chmod", lambda: os.chmod(scratch, 0o777))
attempt("utime", lambda: os.utime(scratch))
th = threading.Thread(target=lambda: None)
attempt("thread", lambda: (th.start(), th.join()))
import numpy
out["numpy"] = float(numpy.linalg.norm(numpy.ones(4)))
print(json.dumps(out))
"""


@pytest.mark.skipif(not (probe_isolation().get("landlock_abi", 0) >= 4 and probe_isolation().get("seccomp")),
                    reason="Landlock ABI 4+ and seccomp are not both usable here")
def test_landlock_and_seccomp_refuse_what_namespaces_would_hide(tmp_path):
    from grader.sandbox import confine
    scratch = tmp_path / "scratch"
    scratch.mkdir()
    secret = tmp_path / "secret.yaml"
    secret.write_text("hidden: true\n")
    import numpy
    numpy_site = Path(numpy.__file__).resolve().parent.parent  # a venv's site-packages lies outside base_prefix
    r = subprocess.run([sys.executable, "-c", CONFINE_PROBE, str(Path(confine.__file__).parent),
                        str(scratch), str(secret), str(numpy_site)], capture_output=True, text=True, timeout=30)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out.pop("numpy") == 2.0
    allowed = {k for k, v in out.items() if v == "allowed"}
    assert allowed == {"read_scratch", "create_in_scratch", "unix", "kill_self", "devnull", "thread"}, out


@needs_bwrap
def test_time_queued_behind_other_processes_is_not_counted_against_a_call(tmp_path):
    """Two CPU hogs share the pinned CPU: a trivial controller still meets a 3 ms deadline."""
    sub = _submission(tmp_path, circle=False)
    hog = "import os, sys; os.sched_setaffinity(0, {0})\nwhile True: pass"
    hogs = [subprocess.Popen([sys.executable, "-c", hog]) for _ in range(2)]
    try:
        time.sleep(0.2)
        params = nanoplus()
        hover = np.array([0.0, 0.0, 1.0] + [0.0] * 8)
        with Sandbox(sub, Limits(controller_call_s=0.003), cpu=0) as box:
            result = fly(box.pilot("controller", None, params=params.student_params()), params,
                         trajectory=lambda t: hover, termination=Termination(t_final=1.0, min_time=1.0))
    finally:
        for h in hogs:
            h.kill()
            h.wait()
    assert result.exit_status == "complete", result.message
    # the hogs did make calls late by the wall clock, and that time was credited
    assert box.record["call_ms_max"] > 3.0 and box.record["queued_credit_s"] > 0.0, box.record


SWEEP = """
import sys
import grader.sandbox.policy as policy
policy.UID_LOCK_DIR = sys.argv[2]  # a grader in another container: the same kernel uids, its own locks
uid, lock = policy.claim_uid(int(sys.argv[1]))
print(uid)
"""


@pytest.mark.skipif(os.geteuid() != 0, reason="slot uids are used only as root")
@needs_bwrap
def test_a_child_swept_by_another_grader_sharing_its_uid_is_ungradable_not_crashed(tmp_path):
    """Two graders on one host that do not share their lock files (two containers): the
    second claims the slot uid the first is running a child as, and sweeps it. The first
    grader's run is its failure, said so, never the student's crash."""
    from grader.sandbox.policy import slot_uid
    from reference.pilot import PilotFault
    sub = _submission(tmp_path, circle=False)
    state, hover = [0, 0, 1.0, 0, 0, 0, 1.0, 0, 0, 0, 0, 0, 0], [0.0, 0.0, 1.0] + [0.0] * 8
    with Sandbox(sub, EASY, slot=17) as box:
        pilot = box.pilot("controller", None, params=nanoplus().student_params())
        pilot.tick(0.0, state, [0, 0, 0], hover)
        uid = box.child.launch.uid
        if uid != slot_uid(17):
            pytest.skip("another grader on this host holds the slot's first uid: the other container would claim it")
        r = subprocess.run([sys.executable, "-c", SWEEP, "17", str(tmp_path / "other-container-locks")],
                           capture_output=True, text=True, cwd=REPO, timeout=30)
        assert r.returncode == 0 and int(r.stdout) == uid, (r.stdout, r.stderr)
        with pytest.raises(PilotFault) as fault:
            pilot.tick(0.002, state, [0, 0, 0], hover)
    assert fault.value.status == "ungradable", fault.value.message
    assert "a SIGKILL that neither the grader nor the child sent" in fault.value.message
    assert f"another grader on this host that shares the slot uid {uid}" in fault.value.message
    assert box.record["stopped_by"] == "grader" and box.record["signal"] == "SIGKILL"


@pytest.mark.skipif(not (probe_isolation().get("landlock_abi", 0) >= 4 and probe_isolation().get("seccomp")),
                    reason="Landlock ABI 4+ and seccomp are not both usable here")
def test_a_child_killed_by_someone_else_is_ungradable_under_landlock_too(tmp_path, monkeypatch):
    from reference.pilot import PilotFault
    monkeypatch.setattr(sandbox, "probe_isolation",
                        lambda: dict(probe_isolation(), bwrap=False, bwrap_error="pretending bwrap is missing"))
    sub = _submission(tmp_path, circle=False)
    state, hover = [0, 0, 1.0, 0, 0, 0, 1.0, 0, 0, 0, 0, 0, 0], [0.0, 0.0, 1.0] + [0.0] * 8
    with Sandbox(sub, EASY, slot=18) as box:
        pilot = box.pilot("controller", None, params=nanoplus().student_params())
        pilot.tick(0.0, state, [0, 0, 0], hover)
        os.kill(box.child.proc.pid, 9)  # an administrator's kill -9
        with pytest.raises(PilotFault) as fault:
            pilot.tick(0.002, state, [0, 0, 0], hover)
    assert fault.value.status == "ungradable" and "not the student's doing" in fault.value.message, fault.value.message
    assert "landlock" in box.record["isolation"]
