"""The container layer set's parts, each on its own, on any host: the seccomp filter (the
one every layer set applies), the scratch measure, the copy of the submission, what is
protected.

The set as a whole (no namespaces, no Landlock, the image's modes as the boundary) runs on
the container-like host of tests/test_container_host.py.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from child_scripts import ATTEMPT

from grader.sandbox import confine
from grader.sandbox.image_view import ALLOWED, ANCESTOR, DENIED, ImageView, harden
from grader.sandbox.scratch import ScratchWatch
from grader.sandbox.policy import copy_submission, protect, protected_paths

REPO = Path(__file__).resolve().parents[1]
needs_seccomp = pytest.mark.skipif(not confine.seccomp_supported(), reason="the filter is written for x86_64")

PROFILE_PROBE = r"""
import ctypes, json, os, signal, socket, sys, threading
sys.path.insert(0, sys.argv[1])
import confine
allow_exec, scratch = sys.argv[2] == "1", sys.argv[3]
confine.apply_seccomp(allow_exec=allow_exec)
libc = ctypes.CDLL(None, use_errno=True)
libc.syscall.restype = ctypes.c_long
""" + ATTEMPT + r"""
def raw(*args):
    ctypes.set_errno(0)
    if libc.syscall(*args) < 0:
        raise OSError(ctypes.get_errno(), "refused")
attempt("tcp", lambda: socket.socket())
attempt("udp", lambda: socket.socket(socket.AF_INET, socket.SOCK_DGRAM))
attempt("unix", lambda: socket.socket(socket.AF_UNIX))
attempt("fork", os.fork)
attempt("kill_parent", lambda: os.kill(os.getppid(), 0))
attempt("kill_all", lambda: os.kill(-1, 0))
attempt("kill_self", lambda: os.kill(os.getpid(), 0))
attempt("kill_own_group", lambda: os.kill(0, 0))
attempt("kill_own_group_by_number", lambda: os.kill(-os.getpid(), 0))
attempt("chmod", lambda: os.chmod(scratch, 0o700))
attempt("utime", lambda: os.utime(scratch))
# allowed, either would end this process here, and the test with it
attempt("sigkill_self", lambda: os.kill(os.getpid(), signal.SIGKILL))
attempt("sigkill_own_group", lambda: os.kill(0, signal.SIGKILL))
attempt("sigkill_own_thread", lambda: signal.pthread_kill(threading.main_thread().ident, signal.SIGKILL))
attempt("signal_own_thread", lambda: signal.pthread_kill(threading.main_thread().ident, 0))
attempt("shmget", lambda: raw(29, 0, 4096, 0o1000 | 0o600))
attempt("unshare", lambda: raw(272, 0x10000000))
attempt("mount", lambda: raw(165, b"none", scratch.encode(), b"tmpfs", 0, None))
attempt("ptrace", lambda: raw(101, 16, os.getppid(), 0, 0))
attempt("io_uring", lambda: raw(425, 1, ctypes.create_string_buffer(120)))
th = threading.Thread(target=lambda: None)
attempt("thread", lambda: (th.start(), th.join()))
attempt("exec_then_stacked", lambda: None)
print(json.dumps(out), flush=True)
if allow_exec:
    confine.apply_seccomp(allow_exec=False)  # filters stack: the stricter one wins
try:
    os.execv("/bin/true", ["true"])
except OSError as exc:
    print("exec", type(exc).__name__)
"""


def _filtered(allow_exec: bool, tmp_path: Path) -> tuple:
    r = subprocess.run([sys.executable, "-c", PROFILE_PROBE, str(Path(confine.__file__).parent),
                        "1" if allow_exec else "0", str(tmp_path)], capture_output=True, text=True, timeout=30,
                       start_new_session=True)  # as the sandbox's child: its group's id is its pid
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    return json.loads(lines[0]), lines[1:]


@needs_seccomp
def test_the_filter_refuses_the_network_fork_metadata_sigkill_and_signals_outside_itself(tmp_path):
    """One filter for every layer set: what it lets through is the contract's."""
    out, after = _filtered(False, tmp_path)
    allowed = {k for k, v in out.items() if v == "allowed"}
    assert allowed == {"unix", "kill_self", "kill_own_group", "kill_own_group_by_number", "signal_own_thread",
                       "thread", "exec_then_stacked"}, out
    assert after == ["exec PermissionError"]


@needs_seccomp
def test_exec_passes_the_filter_installed_before_exec_until_a_stricter_one_is_stacked(tmp_path):
    out, after = _filtered(True, tmp_path)
    assert out["tcp"] == "PermissionError" and out["fork"] == "PermissionError"
    assert after == ["exec PermissionError"]  # the stacked filter without execve wins
    script = ("import sys, os; sys.path.insert(0, sys.argv[1]); import confine; "
              "confine.apply_seccomp(allow_exec=True); os.execv('/bin/echo', ['echo', 'ran'])")
    r = subprocess.run([sys.executable, "-c", script, str(Path(confine.__file__).parent)],
                       capture_output=True, text=True, timeout=30)
    assert r.stdout == "ran\n", r.stderr


def _write(path: Path, mib: int) -> None:
    with open(path, "wb") as f:
        f.write(os.urandom(1 << 20) * mib)


def test_the_scratch_measure_counts_blocks_entries_and_deleted_files_still_open(tmp_path):
    scratch = tmp_path / "scratch"
    scratch.mkdir()
    watch = ScratchWatch(str(scratch), os.getpid(), cap_bytes=3 << 20, max_entries=20, interval_s=0.02)
    try:
        assert watch.over(0.0) == ""
        _write(scratch / "a.bin", 2)
        os.link(scratch / "a.bin", scratch / "same.bin")  # one inode: counted once
        assert watch.over(1.0) == ""
        (scratch / "sub").mkdir()
        held = open(scratch / "sub" / "b.bin", "wb")
        held.write(os.urandom(1 << 20) * 2)
        held.flush()
        os.unlink(scratch / "sub" / "b.bin")  # gone from the tree, still on the disk
        assert watch.over(2.0) == "4 MiB"
        held.close()
        assert watch.over(3.0) == ""
        for i in range(20):
            (scratch / f"empty{i}").touch()
        assert watch.over(4.0) == "more than 20 files"
    finally:
        watch.close()


def test_the_scratch_measure_wakes_on_writes_and_otherwise_only_for_the_backstop(tmp_path):
    scratch = tmp_path / "scratch"
    scratch.mkdir()
    watch = ScratchWatch(str(scratch), os.getpid(), cap_bytes=1 << 30, max_entries=100, interval_s=0.02)
    try:
        assert watch.fd is not None, "inotify is available on Linux"
        watch.over(100.0)
        assert not watch.due(100.1) and watch.wait_s(100.0) == pytest.approx(ScratchWatch.BACKSTOP_S)
        (scratch / "deeper").mkdir()
        watch.read_events()
        assert watch.dirty and watch.due(100.03) and watch.wait_s(100.0) == pytest.approx(0.02)
        watch.over(100.03)
        (scratch / "deeper" / "log.txt").write_text("a line")  # inside a directory made after the start
        watch.read_events()
        assert watch.dirty, "the new directory is watched too"
        watch.over(101.0)
        outside = tmp_path / "outside"
        outside.mkdir()
        (scratch / "link").symlink_to(outside)  # the child's link out of its scratch
        watch._watch(str(scratch / "link"))
        watch.read_events()
        watch.over(102.0)
        (outside / "elsewhere.txt").write_text("not the scratch")
        watch.read_events()
        assert not watch.dirty, "a link out of the scratch is never watched"
    finally:
        watch.close()


def test_the_submission_copy_normalises_modes_and_never_follows_a_link(tmp_path):
    source = tmp_path / "upload"
    (source / "pkg").mkdir(parents=True)
    (source / "controller.py").write_text("x = 1\n")
    (source / "controller.py").chmod(0o600)
    (source / "pkg").chmod(0o700)
    (source / "pkg" / "helpers.py").write_text("y = 2\n")
    (source / "__pycache__").mkdir()
    secret = tmp_path / "hidden.yaml"
    secret.write_text("hidden: yes\n")
    (source / "notes.txt").symlink_to(secret)
    os.mkfifo(source / "pipe")
    target = tmp_path / "copy"
    copy_submission(source, target)
    assert sorted(p.name for p in target.iterdir()) == ["controller.py", "notes.txt", "pkg"]
    assert (target / "controller.py").stat().st_mode & 0o777 == 0o644
    assert (target / "pkg").stat().st_mode & 0o777 == 0o755
    assert (target / "pkg" / "helpers.py").read_text() == "y = 2\n"
    assert (target / "notes.txt").is_symlink() and os.readlink(target / "notes.txt") == str(secret)


def test_the_grader_and_the_answer_key_are_always_protected(tmp_path):
    """A checkout is protected whole (every answer key, .git, reports/), the packages too."""
    paths = protected_paths()
    assert str(REPO) in paths
    assert not any(p.startswith(str(REPO) + "/") for p in paths)  # inside the checkout: its canary proves them
    protect(tmp_path / "inbox")
    assert str(tmp_path / "inbox") in protected_paths()


@pytest.mark.parametrize("name", ["container_probe.py", "image_view.py"])
def test_the_probe_child_is_standalone_files(name):
    """Copied beside the bootstrap into the sandbox: they may import nothing of the grader."""
    source = (REPO / "grader" / "sandbox" / name).read_text()
    imports = {line.split()[1].split(".")[0] for line in source.splitlines()
               if line.startswith(("import ", "from "))}
    assert imports <= {"__future__", "ctypes", "errno", "json", "os", "resource", "socket", "stat", "sys", "confine",
                       "image_view"}, imports
    if name == "container_probe.py":
        assert source.count("confine.apply_spec(") == 1


def _tree(root: Path, files: dict) -> None:
    for path, mode in files.items():
        (root / path).parent.mkdir(parents=True, exist_ok=True)
        if path.endswith("/"):
            (root / path).mkdir(exist_ok=True)
        else:
            (root / path).write_text("x")
        (root / path).chmod(mode)


def test_the_image_view_denies_by_default_and_harden_makes_an_image_pass(tmp_path):
    """Deny by default: nothing outside the allowed trees, and nothing of a denied tree inside
    them, may be read; an allowed tree's ancestors may be entered. harden takes exactly what
    must go, and finds nothing more to take the second time (the container-like host walks
    a hardened image as the slot uid: tests/test_container_host.py)."""
    root = tmp_path / "image"
    _tree(root, {"usr/bin/python3": 0o755, "usr/lib/jvm/java/lib/server/libjvm.so": 0o644,
                 "usr/lib/python3/dist-packages/numpy/core.py": 0o644, "usr/lib/python3/dist-packages/yaml/x.py": 0o644,
                 "venv/lib/site-packages/numpy/linalg.py": 0o644, "venv/lib/site-packages/grader/policy.py": 0o644,
                 "venv/pyvenv.cfg": 0o644, "checkout/.git/objects/pack/pack-1.pack": 0o644,
                 "checkout/submissions/reference-matlab/controller.m": 0o644, "tmp/": 0o755, "tmp/stale/": 0o755,
                 "home/empty/": 0o755})
    for d in root.rglob("*"):
        if d.is_dir() and d.name not in ("tmp", "stale", "empty"):
            d.chmod(0o755)
    root.chmod(0o755)
    r = str(root)
    view = ImageView([f"{r}/usr", f"{r}/usr/lib/python3/dist-packages/numpy", f"{r}/venv/lib/site-packages/numpy"],
                     [f"{r}/usr/lib/jvm", f"{r}/usr/lib/python3/dist-packages"], [f"{r}/tmp"])
    assert view.kind(r) == ANCESTOR and view.kind(f"{r}/usr/lib/python3/dist-packages") == ANCESTOR
    assert view.kind(f"{r}/usr/lib/jvm/java") == DENIED and view.kind(f"{r}/checkout") == DENIED
    assert view.kind(f"{r}/usr/lib/python3/dist-packages/numpy/core.py") == ALLOWED
    changes = dict(harden(view, [r]))
    assert changes == {f"{r}/usr/lib/jvm": 0o750, f"{r}/usr/lib/python3/dist-packages/yaml": 0o750,
                       f"{r}/venv/lib/site-packages/grader": 0o750, f"{r}/venv/pyvenv.cfg": 0o640,
                       f"{r}/checkout": 0o750, f"{r}/tmp/stale": 0o750, f"{r}/home": 0o750}, changes
    assert harden(view, [r]) == []  # nothing left to take
