"""Strict isolation where graders run: on a container-like host, every hostile case of the
corpus through the sandbox and through ``grader grade``, and run_autograder in a fake
/autograder tree, with the container layer set carrying the isolation alone.

Which host: a real Docker or Podman container would come first, but on the machines these
tests were written on neither engine can run one (``docker info``: the client is installed
and no daemon answers; ``podman``: not installed; ENGINES below says what this machine
has). So they run under tests/containerlike.py, a launcher that gives the grader what
Docker's default profile gives a container: Docker's capabilities, a seccomp filter that
refuses unshare, setns, clone with namespace flags, clone3 (ENOSYS), mount, pivot_root and
the Landlock calls, and a private mount namespace whose filesystem is an image after its
setup (no world-writable place, the project root-only). The first test checks that under
it bubblewrap and Landlock both fail; the others read, from one pytest run under the
launcher (its JUnit XML), the outcome of test_sandbox_corpus.py's container cases,
test_grade_hostile.py, test_gradescope_autograder.py and test_container_probe.py.
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import containerlike
import inner_pytest
import pytest
import recommends_host
from hostile import CASES

TESTS = Path(__file__).resolve().parent
LAUNCHER = TESTS / "containerlike.py"
INNER_FILES = ("tests/test_sandbox_corpus.py::test_hostile_case", "tests/test_grade_hostile.py",
               "tests/test_gradescope_autograder.py", "tests/test_container_probe.py")

pytestmark = pytest.mark.skipif(os.geteuid() != 0 or sys.platform != "linux",
                                reason="the container-like host needs root on Linux, as a container's grader has")


def _engine(name: str) -> str:
    """Whether a container engine can run a container here: "runs", or why not."""
    if shutil.which(name) is None:
        return "not installed"
    try:
        r = subprocess.run([name, "info"], capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired) as exc:
        return f"does not answer ({exc})"
    if r.returncode == 0:
        return "runs"
    lines = [ln for ln in (r.stderr + r.stdout).splitlines() if ln.strip()]
    return "no engine: " + (lines[-1].strip() if lines else f"exit {r.returncode}")


ENGINES = {name: _engine(name) for name in ("docker", "podman")}


def _launch(exchange: Path, *command: str, options=(), timeout: float = 120.0):
    return subprocess.run([sys.executable, str(LAUNCHER), *options, "--exchange", str(exchange), "--", *command],
                          capture_output=True, text=True, timeout=timeout)


HOST_CHECK = r"""
import ctypes, json, subprocess
from grader.sandbox import probe_isolation
libc = ctypes.CDLL(None, use_errno=True)
libc.syscall.restype = ctypes.c_long
def errno_of(*args):
    ctypes.set_errno(0)
    return 0 if libc.syscall(*args) >= 0 else ctypes.get_errno()
bwrap = subprocess.run(["bwrap", "--unshare-all", "--ro-bind", "/usr", "/usr", "true"],
                       capture_output=True, text=True)
caps = [l.split()[1] for l in open("/proc/self/status") if l.startswith("CapBnd")][0]
print(json.dumps({"probe": probe_isolation(), "bwrap": [bwrap.returncode, bwrap.stderr.strip()],
                  "unshare": errno_of(272, 0x10000000), "clone3": errno_of(435, 0, 0),
                  "mount": errno_of(165, b"none", b"/tmp", b"tmpfs", 0, 0),
                  "landlock": errno_of(444, 0, 0, 1), "capbnd": caps}))
"""


def test_under_the_launcher_bubblewrap_and_landlock_fail_as_in_docker(tmp_path):
    r = _launch(tmp_path, sys.executable, "-c", HOST_CHECK)
    assert r.returncode == 0, r.stderr
    seen = json.loads(r.stdout.splitlines()[-1])
    assert seen["bwrap"][0] != 0 and "No permissions to create new namespace" in seen["bwrap"][1], seen["bwrap"]
    assert seen["unshare"] == 1 and seen["mount"] == 1 and seen["landlock"] == 1  # EPERM, as Docker answers
    assert seen["clone3"] == 38  # ENOSYS: glibc falls back to clone, whose flags the filter can read
    # Docker's fourteen default capabilities, no more (no SYS_ADMIN, no SYS_PTRACE)
    assert int(seen["capbnd"], 16) == sum(1 << c for c in (0, 1, 3, 4, 5, 6, 7, 8, 10, 13, 18, 27, 29, 31))
    probe = seen["probe"]
    assert probe["bwrap"] is False and probe["landlock_abi"] == 0 and probe["landlock"] is False
    assert probe["container"] is True, probe.get("container_error")


UNHARDENED_CHECK = r"""
import json
from grader.sandbox import probe_isolation
p = probe_isolation()
print(json.dumps({"container": p["container"], "failures": p.get("container_probe", {}).get("failures", []),
                  "error": p.get("container_error", "")}))
"""


def test_an_image_whose_setup_left_the_read_on_is_refused_naming_every_path(tmp_path):
    """Deny by default: on an image where everything is as the packages installed it, the
    probe names each package directory of the venv but numpy's (found by name, the venv's
    parents being unlistable), the runtime's own packages, and the system's."""
    r = _launch(tmp_path, sys.executable, "-c", UNHARDENED_CHECK, options=["--unhardened"])
    assert r.returncode == 0, r.stderr
    seen = json.loads(r.stdout.splitlines()[-1])
    assert seen["container"] is False
    from grader.sandbox.policy import hidden_system_dirs, numpy_dirs
    numpy = set(map(Path, numpy_dirs()))
    site = next(iter(numpy)).parent
    named = {Path(f.split("can enter ", 1)[-1].split("can read ", 1)[-1].split(",", 1)[0]) for f in seen["failures"]}
    packages = {p for p in site.iterdir() if not p.is_symlink() and (p.is_dir() or p.stat().st_size)}
    assert packages - numpy <= named, sorted(packages - numpy - named)[:10]
    assert not numpy & named
    assert set(map(Path, hidden_system_dirs())) <= named, (hidden_system_dirs(), seen["failures"][:5])
    assert f"({len(seen['failures'])} problems)" in seen["error"] and "harden.sh ROOT --system" in seen["error"]
    assert all(f in seen["error"] for f in seen["failures"])  # every path named in the refusal itself


@pytest.fixture(scope="module")
def inner(tmp_path_factory):
    """One pytest run under the launcher; outcome per test id: (state, message). The image
    has a Java runtime where Octave looks, root-only as its setup leaves /usr/lib/jvm,
    wherever this machine has one (the corpus's Java cases then run with Java there)."""
    exchange = tmp_path_factory.mktemp("exchange")
    homes = recommends_host.java_homes()
    launcher = [sys.executable, str(LAUNCHER), *(["--java", homes[0]] if homes else []), "--exchange", str(exchange),
                "--"]
    return inner_pytest.run(launcher, exchange, containerlike.EXCHANGE, INNER_FILES, timeout=1500)


def _outcome(inner, test_id: str) -> None:
    inner_pytest.passed(inner, test_id, f"under the container-like host (engines: {ENGINES})")


@pytest.mark.parametrize("case", CASES)
def test_hostile_case_through_the_sandbox_in_a_container(inner, case):
    _outcome(inner, f"test_sandbox_corpus::test_hostile_case[container-{case}]")


@pytest.mark.parametrize("case", CASES)
def test_hostile_case_graded_in_a_container(inner, case):
    _outcome(inner, f"test_grade_hostile::test_hostile_case_graded[{case}]")


def test_run_autograder_in_a_fake_autograder_tree_in_a_container(inner):
    outcomes, _ = inner
    ids = sorted(t for t in outcomes if t.startswith("test_gradescope_autograder::"))
    assert any("refused" in t for t in ids) and any("full_marks" in t for t in ids), ids
    for test_id in ids:
        _outcome(inner, test_id)


def test_the_probe_refuses_a_badly_set_up_image_and_the_child_sees_what_it_promises(inner):
    outcomes, _ = inner
    ids = sorted(t for t in outcomes if t.startswith("test_container_probe::"))
    assert len(ids) >= 5, ids
    for test_id in ids:
        _outcome(inner, test_id)


def test_nothing_under_the_launcher_was_skipped_or_failed(inner):
    """Under the launcher only the container set holds: the matrix's other layer sets skip."""
    outcomes, run = inner
    bad = {t: s for t, (s, _) in outcomes.items()
           if s != "passed" and not (s == "skipped" and t.startswith(("test_sandbox_corpus::test_hostile_case[bwrap-",
                                                                       "test_sandbox_corpus::test_hostile_case[landlock-")))}
    assert not bad and run.returncode == 0, (bad, run.stdout[-2000:])
