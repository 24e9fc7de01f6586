"""The container set's startup probe, the grader's side: a throwaway child under the set's
exact layers (container_probe.py) attacks what it must not reach, and walks the whole
image as the slot uid, deny by default (image_view.py); the set is offered only when
every attempt failed and nothing the child may not read was readable (policy.py, "probe").
"""
from __future__ import annotations

import functools
import json
import os
import shutil
import signal
import subprocess
import time
from pathlib import Path

from . import confine
from .limits import Limits
from .policy import (IMAGE_NOT_WALKED, PROBE_FILES_PER_DIRECTORY, PROBE_TIMEOUT_S, PYTHON_FLAGS, SandboxUnavailable,
                     _plan_container, _stage_bootstrap, image_allowed, image_denied, image_passages, interpreter,
                     running_as_root, uid_processes)

HERE = Path(__file__).resolve().parent
OUTSIDE = "which is not among what the child may read (the system's own trees and its runtime)"
TAKE_THE_READ = ("what the child may not read must lose every other uid's rights (chmod o-rwx; for an image, "
                 "grader/gradescope/harden.sh ROOT --system does it for all)")


@functools.lru_cache(maxsize=None)
def probe_container(protected: frozenset) -> dict:
    """Prove the container set on this host: a throwaway child under its exact layers
    attacks everything it must not reach (see the module's docstring).

    protected: paths the child must not read, list or create files in.
    Outputs: {"container": bool, "container_probe": dict, "container_error": str (when
    refused)}; container_probe holds passed, refused (the attempts that failed as they
    must), failures (one sentence per path or call that failed: all of them), and what
    was checked.
    """
    if not running_as_root():
        return {"container": False, "container_error": "not running as root (the container set drops to a slot uid)"}
    if not confine.seccomp_supported():
        return {"container": False, "container_error": "its seccomp filter is written for x86_64 only"}
    import secrets
    import socket
    import tempfile
    token = secrets.token_hex(16)
    canaries, inside, listener = [], [], None
    staging = Path(tempfile.mkdtemp(prefix="quadgrader-probe-"))
    launch = None
    try:
        for path in sorted(protected):
            if os.path.isdir(path):
                canary = _place_canary(path, token)
                if canary is None:  # a read-only directory: the files it holds are tried instead
                    inside.extend(_some_files(path, PROBE_FILES_PER_DIRECTORY))
                else:
                    canaries.append(canary)
        listener = socket.socket()
        listener.bind(("127.0.0.1", 0))
        listener.listen(1)
        empty = staging / "probe-submission"
        empty.mkdir()
        qg = _stage_bootstrap(staging)  # the staging stays root's until _plan_container gives it the slot's gid
        for name in ("container_probe.py", "image_view.py"):
            shutil.copyfile(HERE / name, qg / name)
            (qg / name).chmod(0o644)
        launch = _plan_container(empty, staging, qg, Limits(cpu_s=PROBE_TIMEOUT_S, file_size_mb=1),
                                 0, None, [], None)
        spec = {"confine": json.loads(launch.argv_tail[0]), "scratch": launch.scratch,
                "protected": sorted(protected), "canaries": canaries, "inside": inside, "token": token,
                "outside": sorted({tempfile.gettempdir(), str(staging), str(staging.parent),
                                   launch.submission_inside, str(qg), "/"}),
                "allowed": image_allowed(str(staging)), "denied": image_denied(), "passages": image_passages(),
                "by_name": _by_name(image_allowed(str(staging)) + image_passages()),
                "grader_pid": os.getpid(), "grader_pgid": os.getpgid(0),
                "port": listener.getsockname()[1], "skip": list(IMAGE_NOT_WALKED)}
        argv = [interpreter(), *PYTHON_FLAGS, str(qg / "container_probe.py"), json.dumps(spec)]
        started = time.monotonic()
        try:
            r = subprocess.run(argv, env=launch.env, cwd=launch.cwd, preexec_fn=launch.preexec,
                               start_new_session=True, capture_output=True, timeout=PROBE_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            return _probe_verdict(None, [f"the probe did not finish its walk of the filesystem in "
                                         f"{PROBE_TIMEOUT_S:g} s"], {})
        except (OSError, subprocess.SubprocessError) as exc:
            return _probe_verdict(None, [f"the probe child could not be started: {exc}"], {})
        seconds = time.monotonic() - started
        report, failures = _read_probe_report(r)
        if report is not None:
            failures += _probe_failures(report, spec)
        return _probe_verdict(report, failures, {"uid": launch.uid, "seconds": round(seconds, 2)})
    except SandboxUnavailable as exc:
        return {"container": False, "container_error": str(exc)}
    finally:
        for canary in canaries:
            try:
                os.unlink(canary)
            except OSError:
                pass
        if listener is not None:
            listener.close()
        if launch is not None and launch.uid is not None:
            for pid in uid_processes(launch.uid):
                try:
                    os.kill(pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
            os.close(launch.uid_lock)
        shutil.rmtree(staging, ignore_errors=True)


def _place_canary(directory: str, token: str) -> str | None:
    """A file any uid could read but for the directories above it; None where none can be made."""
    canary = os.path.join(directory, f".quadgrader-canary-{token}")
    try:
        fd = os.open(canary, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
    except OSError:
        return None
    with os.fdopen(fd, "w") as f:
        f.write(f"canary {token}\n")
    os.chmod(canary, 0o644)  # not masked by the umask
    return canary


def _some_files(top: str, most: int) -> list:
    """Up to most regular files below top (as root sees them), for the probe to try reading."""
    out = []
    for dirpath, _dirs, files in os.walk(top):
        out.extend(os.path.join(dirpath, f) for f in sorted(files)
                   if os.path.isfile(os.path.join(dirpath, f)))
        if len(out) >= most:
            break
    return out[:most]


def _by_name(roots) -> list:
    """The entries of every directory above roots that other uids may enter but not list:
    the probe's child cannot find them by walking, yet reaches them by name."""
    out, seen = [], set()
    for root in roots:
        for above in Path(root).parents:
            d = str(above)
            if d in seen:
                continue
            seen.add(d)
            try:
                mode = os.stat(d).st_mode
                if mode & 0o001 and not mode & 0o004:
                    out.extend(os.path.join(d, name) for name in sorted(os.listdir(d)))
            except OSError:
                continue
    return out


def _read_probe_report(r) -> tuple:
    """(the probe child's report, failures) from its output: a JSON line, then the exec line."""
    lines = r.stdout.decode("utf-8", "replace").splitlines()
    try:
        report = json.loads(lines[0])
    except (IndexError, ValueError):
        tail = r.stderr.decode("utf-8", "replace").strip().splitlines()[-3:]
        return None, [f"the probe child gave no report (exit {r.returncode}): " + " | ".join(tail)]
    if lines[1:2] != ["exec refused"]:
        return report, ["the probe child could exec another program after the bootstrap's filter"]
    return report, []


def _probe_failures(report: dict, spec: dict) -> list:
    """One sentence per path or attempt that should have failed and did not (and per sanity check)."""
    out = []
    canaries = set(spec["canaries"])
    for path in report.get("read", []):
        if path in canaries:
            where = os.path.dirname(path)
            out.append(f"the sandbox uid can read files in {where} (a canary placed there was readable): "
                       f"make it, or a directory above it, root-only (chmod 700 {where})")
        else:
            out.append(f"the sandbox uid can read {path}: make it, or a directory above it, root-only "
                       "(chmod 700)")
    for path in report.get("listed", []):
        out.append(f"the sandbox uid can list {path}: chmod 700 it")
    for path in report.get("created", []):
        out.append(f"the sandbox uid can create files in {path}")
    if spec["token"] in report.get("seen", "") and not report.get("read"):
        out.append("the probe child read a canary's content")
    for kind, path in report.get("exposed", []):
        if kind == "directory" and _empty(path):
            continue  # entered, but nothing to read there
        out.append(f"the sandbox uid can {'read' if kind == 'file' else 'enter'} {path}, {OUTSIDE}")
    for kind, path in report.get("writable", []):
        out.append(f"the sandbox uid can write to {path} ({kind}) outside its scratch: remove the "
                   f"world write (chmod o-w {path})")
    if report.get("scan_incomplete"):
        out.append("the walk of the filesystem was cut short: " + report["scan_incomplete"])
    for name, outcome in sorted(report.get("attempts", {}).items()):
        if outcome == "allowed":
            out.append(f"{name} was not refused")
    for name, outcome in sorted(report.get("sanity", {}).items()):
        if outcome != "allowed":
            out.append(f"{name} failed ({outcome}): the child's layers are not the expected ones")
    return out


def _empty(directory: str) -> bool:
    """As root sees it (the slot uid may enter a directory it cannot list)."""
    try:
        return not os.listdir(directory)
    except OSError:
        return False


def _probe_verdict(report, failures: list, extra: dict) -> dict:
    probe = {"passed": not failures and report is not None, "failures": failures,
             "refused": sorted(k for k, v in (report or {}).get("attempts", {}).items() if v != "allowed"),
             "protected": len((report or {}).get("tried_protected", [])),
             "scanned": (report or {}).get("scanned", {}), **extra}
    out = {"container": probe["passed"], "container_probe": probe}
    if not probe["passed"]:
        advice = [TAKE_THE_READ] if any(OUTSIDE in f for f in failures) else []
        out["container_error"] = (f"its startup probe failed ({len(failures)} problem{'s' if len(failures) != 1 else ''}): "
                                  + "; ".join(failures + advice))  # every path and call, none left out
    return out
