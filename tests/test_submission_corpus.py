"""The hostile submission directories (submissions/hostile_dirs): each gets its verdict, promptly,
with no traceback and the grader's memory bounded.

Two passes over the corpus:
  - each case's snapshot, in this process, under an alarm (no hang) and tracemalloc (no
    file read whole): the refusal sentence, what was copied, the staging removed after;
  - every case graded by one ``grader grade`` of the corpus as a class (weak isolation allowed:
    the refusals need no sandbox, and the two cases that pass fly as well without), in a subprocess whose
    peak resident memory is measured (its own and its children's): the verdict on every scenario, the sentence in
    results.json and the report, the skipped entries in the notes, exit code 1 (the students'
    failures; never 3, the grader's), no traceback, nothing outside the submission leaked.

Tests run as root here, and root reads a mode-000 file anyway: the snapshot refuses such a
file by its mode, so the verdict is the same whoever grades; the permission-denied path of
an unreadable file is tested apart, in test_snapshot.py, by a child with a dropped uid.
"""
from __future__ import annotations

import html
import json
import os
import re
import signal
import stat
import subprocess
import sys
import time
import tracemalloc
from pathlib import Path

import pytest
import yaml

import grader.grade.snapshot as snapshot_module
from grader.grade.snapshot import snapshot_submission

from hostile_dirs import CANARY, CASES, ROOT, build, expect, swap_hook

SNAPSHOT_SECONDS = 20        # one case's snapshot, at most (they take milliseconds)
TRACED_PEAK_BYTES = 4 << 20  # Python memory of one snapshot: the largest file is 6 MiB, read in 64 KiB chunks
GRADER_RSS_MB = 300          # the whole `grader grade` of the corpus, its workers and sandboxes included (measured: ~80)
IS_ROOT = os.geteuid() == 0


def _runnable(case: str) -> bool:
    return IS_ROOT or not expect(case).get("root_only")


class _Alarm:
    def __init__(self, seconds: int):
        self.seconds = seconds

    def __enter__(self):
        def fired(signum, frame):
            raise TimeoutError(f"the snapshot took longer than {self.seconds} s")
        self.previous = signal.signal(signal.SIGALRM, fired)
        signal.alarm(self.seconds)

    def __exit__(self, *exc):
        signal.alarm(0)
        signal.signal(signal.SIGALRM, self.previous)


def _tree(path: Path) -> dict[bytes, int]:
    """Every entry of a copy with its lstat mode, by relative path (bytes)."""
    out = {}
    base = os.fsencode(path)
    for root, dirs, files in os.walk(base):
        for name in dirs + files:
            full = os.path.join(root, name)
            out[os.path.relpath(full, base)] = os.lstat(full).st_mode
    return out


@pytest.mark.parametrize("case", CASES)
def test_snapshot_of_each_case(case, tmp_path, monkeypatch):
    if not _runnable(case):
        pytest.skip("building this case needs root")
    want = expect(case)
    sub, swaps = build(case, tmp_path)
    monkeypatch.setattr(snapshot_module, "BEFORE_OPEN_HOOK", swap_hook({case: swaps}))
    tracemalloc.start()
    started = time.monotonic()
    try:
        with _Alarm(SNAPSHOT_SECONDS), snapshot_submission(sub) as snap:
            elapsed = time.monotonic() - started
            _, peak = tracemalloc.get_traced_memory()
            staging = snap.path.parents[1]
            root_mode = stat.S_IMODE(os.stat(staging).st_mode)
            copied = _tree(snap.path)
            small = [Path(os.fsdecode(os.path.join(os.fsencode(snap.path), rel))) for rel, mode in copied.items()
                     if stat.S_ISREG(mode)]
            copied_text = b"".join(p.read_bytes() for p in small if p.stat().st_size < 1 << 16)
    finally:
        tracemalloc.stop()
    assert elapsed < SNAPSHOT_SECONDS
    assert peak < TRACED_PEAK_BYTES, f"the snapshot held {peak / 2**20:.1f} MiB of Python memory at its peak"
    assert not staging.exists(), "the staging directory was left behind"
    assert root_mode & 0o077 in (0, 0o011), oct(root_mode)  # others may at most pass through, never list
    # only regular files and directories, readable by the sandbox's uid, writable by no one else
    for rel, mode in copied.items():
        assert stat.S_ISREG(mode) or stat.S_ISDIR(mode), (rel, oct(mode))
        assert stat.S_IMODE(mode) == (0o755 if stat.S_ISDIR(mode) else 0o644), (rel, oct(mode))
    assert CANARY.encode() not in copied_text
    if want["verdict"] == "ok":
        assert snap.valid, snap.problems
        assert b"controller.py" in copied and not any(snapshot_module.is_skipped(os.fsdecode(p).split("/")[0])
                                                    for p in copied)
        if "notes" in want:
            assert any(re.search(want["notes"], n) for n in snap.notes), snap.notes
    else:
        assert not snap.valid
        assert any(re.search(want["message"], p) for p in snap.problems), snap.problems
        assert re.search(want["message"], snap.refusal), snap.refusal
        for sentence in snap.problems:
            assert "\n" not in sentence and sentence.isprintable(), repr(sentence)


def _scenario(tmp_path: Path) -> Path:
    """One short public hover: the corpus is about the directory, not the flight."""
    doc = {"name": "short_hover", "description": "a short hover for the hostile directories",
           "visibility": "public",
           "trajectory": {"source": "reference", "name": "hover", "params": {"position": [0.0, 0.0, 1.0]}},
           "spec": "none", "termination": {"t_final": 1.0, "min_time": 0.3},
           "limits": {"controller_call_s": 0.5, "trajectory_call_s": 0.5, "run_wall_s": 15, "run_cpu_s": 10},
           "scoring": {"points": 1}}
    path = tmp_path / "short_hover.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


# Installs the swaps' hook (inherited by the grading workers it forks), then runs the CLI.
_DRIVER = """
import json, sys
sys.path.insert(0, sys.argv[1])
import grader.grade.snapshot as snapshot
from hostile_dirs import swap_hook
swaps = {case: [(rel.encode('latin-1'), step) for rel, step in items] for case, items in json.loads(sys.argv[2]).items()}
snapshot.BEFORE_OPEN_HOOK = swap_hook(swaps)
from grader.cli import main
try:
    code = main(sys.argv[4:])
finally:
    # the peak of this process (VmHWM: its own address space since exec, unlike ru_maxrss,
    # which Linux carries over exec from the test process that forked it) and of every
    # process it waited for (workers, sandboxes)
    import resource
    own = next(int(line.split()[1]) for line in open("/proc/self/status") if line.startswith("VmHWM:"))
    children = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    open(sys.argv[3], "w").write(str(max(own, children)))
sys.exit(code)
"""


def _run_measured(argv: list[str], out_dir: Path, timeout_s: float) -> dict:
    """Run argv; its exit code, output and peak resident memory (MB, its descendants included)."""
    with open(out_dir / "stdout.txt", "w") as so, open(out_dir / "stderr.txt", "w") as se:
        proc = subprocess.Popen(argv, cwd=ROOT, stdout=so, stderr=se)
    deadline = time.monotonic() + timeout_s
    while True:
        pid, status = os.waitpid(proc.pid, os.WNOHANG)
        if pid:
            break
        if time.monotonic() > deadline:
            proc.kill()
            os.waitpid(proc.pid, 0)
            pytest.fail(f"the grading hung: {(out_dir / 'stderr.txt').read_text()[-3000:]}")
        time.sleep(0.2)
    proc.returncode = os.waitstatus_to_exitcode(status)
    return {"code": proc.returncode, "stdout": (out_dir / "stdout.txt").read_text(),
            "stderr": (out_dir / "stderr.txt").read_text(),
            "max_rss_mb": int((out_dir / "peak_kb.txt").read_text()) / 1024}


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    base = tmp_path_factory.mktemp("hostile_dirs")
    klass = base / "class"
    klass.mkdir()
    swaps = {}
    for case in filter(_runnable, CASES):
        _, case_swaps = build(case, klass, outside_root=base)  # the canaries beside the class, not in it
        swaps[case] = [(rel.decode("latin-1"), step) for rel, step in case_swaps]
    out = base / "reports"
    run = _run_measured([sys.executable, "-c", _DRIVER, str(Path(__file__).parent), json.dumps(swaps),
                         str(base / "peak_kb.txt"), "grade", str(klass), "--scenarios", str(_scenario(base)), "--out", str(out),
                         "--jobs", "2", "--allow-weak-isolation"], base, timeout_s=600)
    return dict(run, out=out, cases=sorted(swaps))


def test_the_class_is_graded_as_the_students_failure_without_a_traceback(graded):
    assert graded["code"] == 1, graded["stdout"][-3000:] + graded["stderr"][-3000:]
    assert "Traceback" not in graded["stderr"], graded["stderr"][-5000:]
    assert graded["max_rss_mb"] < GRADER_RSS_MB, f"peak resident memory {graded['max_rss_mb']:.0f} MB"
    grades = (graded["out"] / "grades.csv").read_text()
    for case in graded["cases"]:
        assert case in grades


@pytest.mark.parametrize("case", CASES)
def test_each_case_graded(case, graded):
    if case not in graded["cases"]:
        pytest.skip("building this case needs root")
    want = expect(case)
    results = json.loads((graded["out"] / case / "results.json").read_text())
    [entry] = results["scenarios"]
    assert entry["verdict"] == want["verdict"], entry
    sentences = [entry.get("message", "")] + entry.get("reasons", [])
    assert any(re.search(want["message"], s) for s in sentences), sentences
    page = html.unescape((graded["out"] / case / "index.html").read_text())
    if want["verdict"] == "ok":
        assert entry["passed"] and entry["points"] == 1.0
        assert "verdict" not in results and "invalid_reasons" not in results
        if "notes" in want:
            assert any(re.search(want["notes"], n) for n in results["notes"]), results.get("notes")
            assert results["notes"][0] in page
    else:
        assert entry["points"] == 0.0 and not entry["passed"]  # the student's failure: zero, not ungradable
        assert results["verdict"] == "invalid_submission"
        assert any(re.search(want["message"], s) for s in results["invalid_reasons"])
        assert "The submission was refused" in page
        assert all(reason in page for reason in results["invalid_reasons"])
        assert entry["run"]["calls"] is None  # nothing of it ran
    assert CANARY not in page and CANARY not in json.dumps(results)
