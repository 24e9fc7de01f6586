"""What travels through the broker: a grading task and its answer, as JSON.

A worker shares no filesystem with the coordinator, so a task carries everything one
grading reads, each piece with its SHA-256:

    {"protocol": 1, "grader_version": "0.1.0", "job": "alice", "attempt": 1,
     "submission": {"name", "sha256", "problems", "skipped", "files": [FILE, ...]},
     "scenarios": [{"file": "hover.yaml", "visibility": "public", "sha256", "text"}, ...],
     "options": {audience, allow_weak_isolation, library, budget_s, params_file, hidden_feedback},
     "wall_budget_s": 180.0}

and the answer carries results.json and the report's files:

    {"kind": "graded", "job", "attempt", "results": {...}, "files": [FILE, ...], "worker": {...}}
    {"kind": "ungradable", "job", "attempt", "reason", "errno", "worker"}
    {"kind": "refused", "job", "attempt", "reason", "worker"}     (a check failed: nothing ran)

FILE is {"path": relative path (or "path_b64" when the name is not UTF-8), "text" (or "b64"
for bytes that are not UTF-8), "sha256": of the bytes}. The submission's ``sha256`` is
``Snapshot.sha256`` (grader.grade.snapshot), recomputed by the worker over the files it
rebuilt; any difference refuses the task with a sentence, and nothing is graded.
"""
from __future__ import annotations

import base64
import hashlib
import os
from pathlib import Path

from .. import __version__

PROTOCOL = 1


class Refused(Exception):
    """A task that must not be graded (a hash, a version or a path is wrong): one sentence."""


def encode_file(rel: bytes, data: bytes) -> dict:
    """One FILE entry. Inputs: rel, the path relative to its root, bytes; data, the content."""
    entry: dict = {}
    try:
        entry["path"] = rel.decode("utf-8")
    except UnicodeDecodeError:
        entry["path_b64"] = base64.b64encode(rel).decode("ascii")
    try:
        entry["text"] = data.decode("utf-8")
    except UnicodeDecodeError:
        entry["b64"] = base64.b64encode(data).decode("ascii")
    entry["sha256"] = hashlib.sha256(data).hexdigest()
    return entry


def pack_tree(root: Path) -> list[dict]:
    """Every regular file under root as FILE entries, sorted by path."""
    root_b = os.fsencode(Path(root))
    out = []
    for here, dirs, files in os.walk(root_b):
        dirs.sort()
        for name in sorted(files):
            full = os.path.join(here, name)
            if os.path.islink(full) or not os.path.isfile(full):
                continue  # a snapshot holds none; a report neither
            with open(full, "rb") as f:
                out.append(encode_file(os.path.relpath(full, root_b), f.read()))
    return sorted(out, key=lambda e: e.get("path", "") or e.get("path_b64", ""))


def _safe_rel(entry: dict, what: str) -> bytes:
    if "path_b64" in entry:
        rel = base64.b64decode(entry["path_b64"], validate=True)
    else:
        rel = str(entry.get("path", "")).encode("utf-8", "surrogateescape")
    parts = rel.split(b"/")
    if not rel or rel.startswith(b"/") or b"\0" in rel or any(p in (b"", b".", b"..") for p in parts):
        raise Refused(f"{what} names the file {rel!r}, which is not a plain relative path; it was not graded")
    return rel


def decode_file(entry: dict, what: str) -> tuple[bytes, bytes]:
    """(relative path, content) of a FILE entry, its hash checked; raises Refused."""
    rel = _safe_rel(entry, what)
    try:
        data = base64.b64decode(entry["b64"], validate=True) if "b64" in entry else str(entry["text"]).encode("utf-8")
    except (KeyError, ValueError) as exc:
        raise Refused(f"{what}: the file {rel.decode('utf-8', 'replace')} cannot be read from the task ({exc}); "
                      "it was not graded") from None
    if hashlib.sha256(data).hexdigest() != entry.get("sha256"):
        raise Refused(f"{what}: the file {rel.decode('utf-8', 'replace')} fails its hash check (its sha256 is not "
                      "the one the task names); it was not graded")
    return rel, data


def unpack_tree(entries: list[dict], root: Path, what: str) -> None:
    """Write FILE entries under root (directories 0755, files 0644); raises Refused on a bad entry."""
    root_b = os.fsencode(Path(root))
    os.makedirs(root_b, mode=0o755, exist_ok=True)
    for entry in entries:
        rel, data = decode_file(entry, what)
        target = os.path.join(root_b, rel)
        os.makedirs(os.path.dirname(target), mode=0o755, exist_ok=True)
        fd = os.open(target, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW, 0o644)
        with os.fdopen(fd, "wb") as f:
            f.write(data)


def pack_scenarios(scenarios) -> list[dict]:
    """The scenarios' files as a task carries them; raises Refused for a file changed since it was loaded."""
    packed = []
    for s in scenarios:
        raw = Path(s.path).read_bytes()
        if hashlib.sha256(raw).hexdigest() != s.sha256:
            raise Refused(f"{s.path} changed after it was loaded; grade again")
        entry = encode_file(os.fsencode(Path(s.path).name), raw)
        packed.append({"file": entry.pop("path"), "visibility": s.visibility, **entry})
    return packed


def pack_task(snap, scenarios, *, job: str, attempt: int, options: dict, wall_budget_s: float,
              packed_scenarios: list[dict] | None = None, contents: dict[bytes, bytes] | None = None) -> dict:
    """The task for one submission.

    Inputs: snap, its Snapshot (a copy with path; an invalid one carries its problems);
    scenarios, the loaded scenarios (their files are read again and must hash as loaded);
    job, a name unique in the batch; attempt, the student's attempt (the queue's count, 1
    otherwise); options, grade_submission's keywords that travel (``library`` as a
    Placement); wall_budget_s, s; packed_scenarios, pack_scenarios(scenarios) when already
    made (once for a whole batch); contents, the files as grader.grade.snapshot.read_submission
    kept them (default: read from the snapshot's copy, snap.path).
    """
    from ..report.library import Placement
    sent = dict(options)
    library = sent.get("library")
    if isinstance(library, Placement):
        sent["library"] = {"kind": library.kind, "up": library.up}
    if contents is not None:
        files = [encode_file(rel, data) for rel, data in sorted(contents.items())]
    else:
        files = pack_tree(snap.path) if snap.path is not None else []
    if packed_scenarios is None:
        packed_scenarios = pack_scenarios(scenarios)
    return {
        "protocol": PROTOCOL, "grader_version": __version__, "job": str(job), "attempt": int(attempt),
        "submission": {"name": snap.name, "sha256": snap.sha256, "problems": list(snap.problems),
                       "skipped": list(snap.skipped), "files": files},
        "scenarios": packed_scenarios, "options": sent, "wall_budget_s": float(wall_budget_s),
    }


def check_version(task: dict) -> None:
    """Refuse a task from a coordinator of another grader version or protocol."""
    theirs = task.get("grader_version")
    if theirs != __version__ or task.get("protocol") != PROTOCOL:
        raise Refused(f"this worker runs quadgrader {__version__} and the coordinator runs {theirs}: the same "
                      f"submission could get another grade, so the task was refused; install quadgrader {theirs} on "
                      "the worker (the coordinator's checkout) and restart it")


def rebuild_scenarios(task: dict, root: Path) -> list:
    """The task's scenarios, written under root and loaded; raises Refused on a failed check."""
    from ..scenarios import ScenarioError, load_scenarios
    paths = []
    for i, entry in enumerate(task.get("scenarios") or []):
        name = str(entry.get("file", ""))
        folder = "hidden" if entry.get("visibility") == "hidden" else "public"
        where = Path(root) / f"{i:03d}" / folder
        unpack_tree([{"path": name, **{k: v for k, v in entry.items() if k in ("text", "b64", "sha256")}}],
                    where, f"the scenario {name}")
        paths.append(where / name)
    if not paths:
        raise Refused("the task names no scenario; it was not graded")
    try:
        scenarios = load_scenarios(paths, include_hidden=True)
    except ScenarioError as exc:
        raise Refused(f"the task's scenarios cannot be loaded on this worker: {exc}") from None
    for s, entry in zip(scenarios, task["scenarios"]):
        if s.sha256 != entry.get("sha256"):
            raise Refused(f"the scenario {entry.get('file')} fails its hash check; it was not graded")
    return scenarios


def rebuild_submission(task: dict, root: Path) -> Path:
    """Write the task's submission files under root/<name> and check its hash; the directory.

    Raises Refused when a file or the whole fails its hash check.
    """
    from ..grade.snapshot import tree_sha256
    sub = task.get("submission") or {}
    name = str(sub.get("name", ""))
    if not name or "/" in name or name in (".", ".."):
        raise Refused(f"the task names the submission {name!r}, which is not a directory name; it was not graded")
    target = Path(root) / name
    what = f"the snapshot of {name}"
    unpack_tree(sub.get("files") or [], target, what)
    if tree_sha256(target, sub.get("problems") or []) != sub.get("sha256"):
        raise Refused(f"{what} fails its hash check (its files do not add up to the sha256 the task names); "
                      "it was not graded")
    return target


def library_placement(options: dict):
    """grade_submission's keywords from a task's options (the library back to a Placement)."""
    from ..report.library import Placement
    out = dict(options)
    if isinstance(out.get("library"), dict):
        out["library"] = Placement(out["library"]["kind"], out["library"].get("up", ""))
    return out
