"""The layers around an Octave child (grader/sandbox/policy.py, "Octave children"):
what octave-cli can read, run and start under bwrap, and under the launcher's Landlock and
seccomp where there are no namespaces; and the two confinement variants themselves."""
from __future__ import annotations

import glob
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import grader.sandbox as sandbox
from grader.sandbox import Limits, Sandbox, confine, probe_isolation
from grader.sandbox.policy import (REFERENCE_BLAS, elf_interpreter, java_runtime_dirs, octave_cli,
                                   octave_other_packages)
from reference.pilot import PilotFault
from reference.vehicle import nanoplus

HERE = Path(confine.__file__).resolve().parent
STATE = np.array([0, 0, 1.0, 0, 0, 0, 1.0, 0, 0, 0, 0, 0, 0])
DESIRED = np.array([0, 0, 1.0, 0, 0, 0, 0, 0, 0, 0, 0])
PROBED = probe_isolation()
CONFINABLE = PROBED.get("landlock_abi", 0) >= 4 and PROBED.get("seccomp")

needs_octave = pytest.mark.skipif(octave_cli() is None, reason="GNU Octave is not installed")


@pytest.fixture(params=["bwrap", "landlock_seccomp"])
def layer(request, monkeypatch):
    """Each test twice: under bubblewrap, and as if bwrap were missing (Landlock + seccomp)."""
    if request.param == "bwrap" and not PROBED.get("bwrap"):
        pytest.skip("bubblewrap is not usable here")
    if request.param == "landlock_seccomp":
        if not CONFINABLE:
            pytest.skip("Landlock ABI 4+ and seccomp are not both usable here")
        monkeypatch.setattr(sandbox, "probe_isolation",
                            lambda: dict(PROBED, bwrap=False, bwrap_error="pretending bwrap is missing"))
    return request.param


def _probe(tmp_path: Path, body: str, extra: dict | None = None, after_tick=None) -> tuple:
    """Run body once inside a Matlab controller; returns (what it printed, the run record).
    after_tick(child): called while the child still runs, after its first reply."""
    sub = tmp_path / "sub"
    sub.mkdir()
    (sub / "controller.m").write_text("function [F, M] = controller(qd, t, qn, params)\n" + body
                                      + "\nF = params.mass * params.grav; M = [0; 0; 0];\nend\n")
    for name, text in (extra or {}).items():
        (sub / name).write_text(text)
    with Sandbox(sub, Limits(controller_call_s=5.0)) as box:
        pilot = box.pilot("controller", None, params=nanoplus().student_params(), language="matlab")
        pilot.tick(0.0, STATE, np.zeros(3), DESIRED)
        if after_tick is not None:
            after_tick(box.child)
    return box.stdout, box.record


@needs_octave
def test_octave_sees_no_host_secrets_and_writes_nothing_outside_scratch(tmp_path, layer):
    printed, record = _probe(tmp_path, textwrap.dedent(f"""
        for p = {{'/etc/passwd', '/etc/hostname', '{sys.prefix}/pyvenv.cfg', '{HERE}/policy.py', '/root/.bashrc'}}
          fid = fopen(p{{1}}, 'r');
          printf('read %s: %d\\n', p{{1}}, fid >= 0);
        end
        for p = {{'/submission/x.m', '/usr/x', '/x', '{tmp_path}/x'}}
          fid = fopen(p{{1}}, 'w');
          printf('write %s: %d\\n', p{{1}}, fid >= 0);
        end
        printf('home %s\\n', getenv('HOME'));
        """))
    assert "read " in printed and ": 1" not in printed, printed
    assert "home /tmp" in printed or f"home {tmp_path}" not in printed
    assert not (tmp_path / "x").exists()
    assert "bwrap" in record["isolation"] or {"landlock", "seccomp", "net_none"} <= set(record["isolation"])


@needs_octave
def test_octave_starts_without_the_students_startup_files(tmp_path, layer):
    # Matlab runs startup.m and finish.m; Octave reads .octaverc: none of them runs here
    printed, _ = _probe(tmp_path, "disp('controller ran');", {
        ".octaverc": "disp('LEAK octaverc')", "startup.m": "disp('LEAK startup')",
        "finish.m": "disp('LEAK finish')", "octaverc": "disp('LEAK octaverc')"})
    assert "controller ran" in printed and "LEAK" not in printed


@needs_octave
def test_octave_can_start_no_program_even_around_the_stand_ins(tmp_path, layer):
    """Octave's own system, fork, popen, kill and exec, called through builtin() around the
    stand-ins: the filter refuses them under bwrap as without namespaces."""
    printed, record = _probe(tmp_path, textwrap.dedent(f"""
        attempts = {{@() builtin('system', 'true'), @() builtin('fork'), @() builtin('popen', 'true', 'r'), ...
                    @() builtin('kill', {os.getpid()}, 0), @() builtin('exec', '{octave_cli()}', {{'--version'}}), ...
                    @() builtin('exec', '/bin/true', {{}})}};
        for k = 1:numel(attempts)
          try
            r = attempts{{k}}();
            printf('attempt %d returned %d\\n', k, r(1));
          catch err
            printf('attempt %d refused: %s\\n', k, err.message);
          end
        end
        """))
    # system's shell never starts (127); fork, popen, kill of the grader and both execs fail
    # (-1), and Octave goes on: octave-cli itself cannot be executed again either
    assert printed.strip().splitlines() == ["attempt 1 returned 127"] + [
        f"attempt {k} returned -1" for k in range(2, 7)], printed
    assert "seccomp" in record["isolation"]


@needs_octave
def test_the_stand_ins_say_what_submissions_do_not_get(tmp_path, layer):
    printed, _ = _probe(tmp_path, textwrap.dedent("""
        attempts = {@() system('true'), @() javaObject('java.lang.Object'), @() pkg('load', 'signal'), ...
                    @() pkg('install', 'signal')};
        for k = 1:numel(attempts)
          try
            attempts{k}();
          catch err
            printf('%s | %s\\n', err.identifier, err.message);
          end
        end
        printf('usejava %d\\n', usejava('jvm'));
        pkg load control
        printf('lqr %d\\n', exist('lqr'));
        listed = pkg('list');
        printf('listed %s\\n', strjoin(cellfun(@(p) p.name, listed, 'UniformOutput', false), ' '));
        [~, status] = pkg('describe', 'signal');
        printf('signal %s\\n', status{1});
        """))
    assert printed.strip().splitlines() == [
        "Octave:quadgrader-unavailable | system is not available to submissions: a submission is one process "
        "and starts no program",
        "Octave:quadgrader-unavailable | Java is not available to submissions: javaObject needs a Java virtual "
        "machine, and submissions get none",
        "Octave:quadgrader-unavailable | the signal package is not available to submissions: the grader gives "
        "submissions the control package alone, and loads it for them",
        "Octave:quadgrader-unavailable | pkg install is not available to submissions: the grader gives "
        "submissions the control package alone, and loads it for them",
        "usejava 0", "lqr 2", "listed control", "signal Not installed"], printed


@needs_octave
def test_the_hosts_java_gnuplot_other_packages_and_blas_choice_do_not_reach_the_child(tmp_path, layer):
    """What one host has and another not: its Java runtimes and Octave packages but control
    are out of sight, plotting does nothing and offers no toolkit to the student's code
    (gnuplot installed or not), and the BLAS and LAPACK loaded are the reference ones,
    whatever /etc/alternatives chose."""
    hidden = java_runtime_dirs() + octave_other_packages()
    listed = ", ".join(f"'{d}'" for d in hidden)
    maps = []
    printed, _ = _probe(tmp_path, textwrap.dedent(f"""
        for d = {{{listed}}}
          entries = dir(d{{1}});
          printf('%s shows %d\\n', d{{1}}, numel(setdiff({{entries.name}}, {{'.', '..'}})));
        end
        printf('libjvm readable %d\\n', fopen('/usr/lib/jvm/default-java/lib/server/libjvm.so') >= 0);
        figure; hist(randn(1, 20)); semilogy(1:3); surf(peaks(5)); hold on; drawnow;
        printf('toolkits %d %d\\n', numel(available_graphics_toolkits()), numel(graphics_toolkit()));
        """), after_tick=lambda child: maps.extend(
            Path(f"/proc/{child._interpreter_pid()}/{name}").read_bytes() for name in ("maps", "environ")))
    assert printed.strip().splitlines() == [f"{d} shows 0" for d in hidden] + ["libjvm readable 0",
                                                                             "toolkits 0 0"], printed
    loaded = {os.path.realpath(line.split()[-1]) for line in maps[0].decode().splitlines()
              if "libblas" in line or "liblapack" in line}
    reference = {os.path.realpath(path) for lib in REFERENCE_BLAS for path in glob.glob(f"/usr/lib/*/{lib}")}
    assert len(loaded) == 2 and loaded <= reference, (loaded, reference)
    # the loader looks there first, so /etc/alternatives does not choose (on this host they may agree)
    environ = dict(item.split(b"=", 1) for item in maps[1].split(b"\0") if b"=" in item)
    assert {os.path.dirname(p) for p in reference} <= set(environ[b"LD_LIBRARY_PATH"].decode().split(":"))


def _child(code: str) -> subprocess.CompletedProcess:
    """Run code in a fresh interpreter that has confine.py on its path."""
    prelude = f"import os, sys; sys.path.insert(0, {str(HERE)!r}); import confine\n"
    return subprocess.run([sys.executable, "-c", prelude + textwrap.dedent(code)], capture_output=True,
                          text=True, timeout=60)


@pytest.mark.skipif(not PROBED.get("seccomp"), reason="seccomp is not usable here")
def test_the_launchers_seccomp_variant_allows_one_exec_through_one_descriptor():
    done = _child("""
        ok = os.open("/bin/true", os.O_RDONLY | os.O_CLOEXEC)
        other = os.open("/bin/false", os.O_RDONLY | os.O_CLOEXEC)
        confine.apply_seccomp(exec_fd=ok)
        for what, call in (("execv", lambda: os.execv("/bin/true", ["true"])),
                           ("other fd", lambda: os.execve(other, ["false"], {}))):
            try:
                call()
            except PermissionError:
                print(what, "refused", flush=True)
        os.execve(ok, ["true"], {})
    """)
    assert done.returncode == 0, done.stderr           # /bin/true, through the one allowed descriptor
    assert done.stdout.split("\n")[:2] == ["execv refused", "other fd refused"], done.stdout


@pytest.mark.skipif(PROBED.get("landlock_abi", 0) < 1, reason="Landlock is not usable here")
def test_landlock_keeps_the_execute_right_for_the_listed_programs_only():
    true, false = os.path.realpath("/bin/true"), os.path.realpath("/bin/false")
    loader = elf_interpreter(true)
    done = _child(f"""
        confine.apply_landlock(["/usr", "/lib", "/lib64"], [], [{true!r}, {loader!r}])
        try:
            os.execv({false!r}, ["false"])
        except PermissionError:
            print("false refused", flush=True)
        os.execv({true!r}, ["true"])
    """)
    assert done.returncode == 0 and done.stdout.strip() == "false refused", (done.stdout, done.stderr)


@needs_octave
def test_without_octave_a_matlab_run_is_the_graders_failure_not_the_students(tmp_path, monkeypatch):
    import grader.sandbox.policy as policy
    monkeypatch.setattr(policy, "octave_cli", lambda: None)
    sub = tmp_path / "sub"
    sub.mkdir()
    (sub / "controller.m").write_text("function [F, M] = controller(qd, t, qn, params)\nend\n")
    with pytest.raises(sandbox.SandboxUnavailable, match="apt-get install --no-install-recommends octave octave-control"):
        with Sandbox(sub, Limits()) as box:
            box.pilot("controller", None, params=nanoplus().student_params(), language="matlab")
    assert PilotFault  # the failure never reaches the student as a verdict of theirs


@needs_octave
def test_on_a_host_with_no_isolation_layer_a_matlab_run_is_weak_and_says_so(tmp_path, monkeypatch):
    # grader simulate's and a student's selftest's last resort: rlimits, session, clean
    # environment and a private scratch only, octave-cli started directly
    monkeypatch.setattr(sandbox, "probe_isolation", lambda: {"bwrap": False, "bwrap_error": "pretend",
                                                             "landlock_abi": 0, "seccomp": False})
    sub = tmp_path / "sub"
    sub.mkdir()
    (sub / "controller.m").write_text("function [F, M] = controller(qd, t, qn, params)\n"
                                      "F = params.mass * params.grav; M = [0; 0; 0];\nend\n")
    with pytest.warns(RuntimeWarning, match="WEAK"):
        with Sandbox(sub, Limits(), isolation="weak") as box:
            pilot = box.pilot("controller", None, params=nanoplus().student_params(), language="matlab")
            F, _, _ = pilot.tick(0.0, STATE, np.zeros(3), DESIRED)
    assert F == pytest.approx(0.176 * 9.81)
    assert box.record["weakened"] is True
    assert not {"bwrap", "landlock", "seccomp"} & set(box.record["isolation"])
    assert box.child.launch.argv[0] == octave_cli()  # no launcher: nothing to apply
    with pytest.raises(sandbox.SandboxUnavailable, match="refuses to run without filesystem and network"):
        with Sandbox(sub, Limits(), isolation="strict") as box:
            box.pilot("controller", None, params=nanoplus().student_params(), language="matlab")
