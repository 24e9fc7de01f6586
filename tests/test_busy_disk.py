"""Large writes on a machine whose disk is busy: the hostile fixtures that write big files
keep their verdicts, since time the child spends blocked on the disk is not counted against
its call (grader/sandbox/policy.py, "Time blocked on the disk").

The busy disk is made: an ext4 filesystem on a loop device, which the block layer's own
throttle (cgroup v1 blkio, for that device alone) holds to WRITE_BPS, mounted with `sync`
(tests/slowdisk.py) as the grader's TMPDIR, where the runs' scratches are. A 16 MiB write
there blocks for well over a second, past the fixtures' call deadline and its grace:
without the credit the Matlab fixture times out (checked), with it both fixtures get their
declared verdicts under every layer set this host offers (tests/test_sandbox_corpus.py, run
there).
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import inner_pytest
import pytest

TESTS = Path(__file__).resolve().parent
BIG_WRITERS = ("matlab_write_big_file_complete", "write_1gb_file_output_limit")
WRITE_BPS = 12 << 20  # bytes a second the loop device takes
THROTTLE = Path("/sys/fs/cgroup/blkio/blkio.throttle.write_bps_device")  # the root group's, per device

pytestmark = pytest.mark.skipif(
    os.geteuid() != 0 or not THROTTLE.exists() or not shutil.which("losetup") or not shutil.which("mkfs.ext4"),
    reason="a slow disk is made with a loop device, ext4 and the block layer's cgroup v1 throttle, as root")

UNCREDITED = r"""
import json, os, sys, tempfile
from pathlib import Path
import numpy as np
sys.path.insert(0, "tests")
import hostile_setup
import grader.sandbox.child as child
from grader.sandbox import Limits, Sandbox
from reference.loop import Termination, fly
from reference.vehicle import nanoplus
child.DiskClock.watch = lambda self, pid: None  # the disk clock never looks: nothing blocked is forgiven
tmp = Path(tempfile.mkdtemp())
sub = tmp / "sub"
lang = hostile_setup.prepare(sys.argv[1], sub, {})
params = nanoplus()
with Sandbox(sub, Limits(controller_call_s=0.5, trajectory_call_s=0.5, overrun_grace_s=0.3, run_wall_s=15.0)) as box:
    result = fly(box.pilot("controller", None, params=params.student_params(), language=lang), params,
                 trajectory=lambda t: np.array([0.0, 0.0, 1.0] + [0.0] * 8),
                 termination=Termination(t_final=1.0, min_time=0.3))
print(json.dumps({"verdict": result.exit_status, "message": result.message}))
"""


@pytest.fixture(scope="module")
def slow_disk(tmp_path_factory):
    """(device, mount point): a throttled ext4 on a loop device, removed afterwards."""
    base = tmp_path_factory.mktemp("slowdisk")
    image = base / "disk.img"
    # the staging's parents must let a slot uid through (pytest's own directories are root's)
    mountpoint = Path(tempfile.mkdtemp(prefix="quadgrader-slowdisk-"))
    mountpoint.chmod(0o755)
    with open(image, "wb") as f:
        f.truncate(160 << 20)
    device = subprocess.run(["losetup", "-f", "--show", str(image)], capture_output=True, text=True,
                            check=True).stdout.strip()
    st = os.stat(device)
    rule = f"{os.major(st.st_rdev)}:{os.minor(st.st_rdev)}"
    try:
        subprocess.run(["mkfs.ext4", "-q", "-E", "lazy_itable_init=0,lazy_journal_init=0", device],
                       check=True, capture_output=True)
        THROTTLE.write_text(f"{rule} {WRITE_BPS}\n")
        yield device, str(mountpoint)
    finally:
        THROTTLE.write_text(f"{rule} 0\n")  # no rule left on the device
        subprocess.run(["losetup", "-d", device], capture_output=True)
        image.unlink()
        mountpoint.rmdir()


def _on_slow_disk(slow_disk, *command, timeout=300):
    device, mountpoint = slow_disk
    return [sys.executable, str(TESTS / "slowdisk.py"), device, mountpoint, "--", *command]


def test_without_the_credit_a_big_write_on_the_busy_disk_times_out(slow_disk):
    """The disk is as busy as the fixtures need: the write alone outlasts the call's deadline."""
    r = subprocess.run(_on_slow_disk(slow_disk, sys.executable, "-c", UNCREDITED, BIG_WRITERS[0]),
                       capture_output=True, text=True, timeout=120, cwd=TESTS.parent)
    assert r.returncode == 0, r.stderr[-3000:]
    outcome = json.loads(r.stdout.splitlines()[-1])
    assert outcome["verdict"] == "timeout", outcome


@pytest.fixture(scope="module")
def inner(slow_disk, tmp_path_factory):
    exchange = tmp_path_factory.mktemp("exchange")
    return inner_pytest.run(_on_slow_disk(slow_disk), exchange, str(exchange),
                            ["tests/test_sandbox_corpus.py", "-k", " or ".join(BIG_WRITERS)], timeout=600)


@pytest.mark.parametrize("layer_set", ["bwrap", "landlock"])
@pytest.mark.parametrize("case", BIG_WRITERS)
def test_a_big_writer_keeps_its_verdict_on_a_busy_disk(inner, case, layer_set):
    outcomes, _ = inner
    test_id = f"test_sandbox_corpus::test_hostile_case[{layer_set}-{case}]"
    if outcomes.get(test_id, ("",))[0] == "skipped":
        pytest.skip(f"this host does not offer the {layer_set} layer set")
    inner_pytest.passed(inner, test_id, "on a busy disk")
