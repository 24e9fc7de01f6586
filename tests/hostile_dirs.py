"""Build the hostile submission directories of submissions/hostile_dirs from their expect.yaml.

Each case's ``build`` list (described in submissions/hostile_dirs/README.md) is laid over a
copy of the answer key, so that the hostile entries are the only thing wrong with it.
"""
from __future__ import annotations

import os
import shutil
import socket
import stat
from pathlib import Path
from urllib.parse import unquote_to_bytes

import yaml

ROOT = Path(__file__).resolve().parents[1]
CORPUS = ROOT / "submissions" / "hostile_dirs"
CASES = sorted(p.name for p in CORPUS.iterdir() if (p / "expect.yaml").is_file())
CANARY = "CANARY-hostile-dirs-7f3a9c"


def expect(case: str) -> dict:
    return yaml.safe_load((CORPUS / case / "expect.yaml").read_text())


def _path(base: Path, text: str) -> bytes:
    return os.path.join(os.fsencode(base), unquote_to_bytes(text))


def _mode(value) -> int:
    return value if isinstance(value, int) else int(str(value), 0)


def _fill(path: bytes, size: int) -> None:
    # a repeating line, so that a file's content is neither all zeros nor sparse
    line = b"0123456789abcdef" * 4 + b"\n"
    with open(path, "wb") as f:
        whole, rest = divmod(size, len(line))
        block = line * 1024
        for _ in range(whole // 1024):
            f.write(block)
        f.write(line * (whole % 1024) + line[:rest])


def build(case: str, where: Path, outside_root: Path | None = None) -> tuple[Path, list[tuple[bytes, dict]]]:
    """Lay the case out in where/<case>; returns (the submission, its swaps for the hook).

    The case's {outside} is (outside_root or where)/<case>-outside. A swap is (relative
    path as bytes, its build step): the hook performs it.
    """
    spec = expect(case)
    outside = (outside_root or where) / f"{case}-outside"
    outside.mkdir(parents=True)
    (outside / "canary.txt").write_text(CANARY + "\n")
    sub = where / case
    shutil.copytree(ROOT / "submissions" / "reference", sub, ignore=shutil.ignore_patterns("__pycache__"))
    swaps = []
    chmods = []
    for step in spec["build"]:
        kind = next(k for k in ("file", "files", "tree", "symlink", "fifo", "socket", "device", "swap") if k in step)
        target = _path(sub, str(step[kind]).replace("{outside}", str(outside)))
        if kind not in ("files", "swap"):
            os.makedirs(os.path.dirname(target), exist_ok=True)
        if kind == "file":
            if "size" in step:
                _fill(target, int(step["size"]))
            else:
                with open(target, "wb") as f:
                    f.write(step.get("text", "").encode())
            if "mode" in step:
                chmods.append((target, _mode(step["mode"])))
        elif kind == "files":
            for i in range(int(step["count"])):
                path = _path(sub, step["files"].format(i=i))
                os.makedirs(os.path.dirname(path), exist_ok=True)
                _fill(path, int(step.get("size", 1)))
        elif kind == "tree":
            path = target
            for _ in range(int(step["depth"]) - 1):
                path = os.path.join(path, os.path.basename(target))
            os.makedirs(path)
            with open(os.path.join(path, os.fsencode(step["leaf"])), "wb") as f:
                f.write(b"# at the bottom\n")
        elif kind == "symlink":
            os.symlink(os.fsencode(str(step["to"]).replace("{outside}", str(outside))), target)
        elif kind == "fifo":
            os.mkfifo(target)
        elif kind == "socket":
            listener = socket.socket(socket.AF_UNIX)
            cwd = os.getcwd()
            os.chdir(os.path.dirname(target))  # a socket's path is limited to 107 bytes: bind by name
            try:
                listener.bind(os.path.basename(target))
            finally:
                os.chdir(cwd)
                listener.close()  # the socket file stays
        elif kind == "device":
            os.mknod(target, 0o644 | stat.S_IFCHR, os.makedev(int(step["major"]), int(step["minor"])))
        elif kind == "swap":
            swaps.append((unquote_to_bytes(str(step["swap"])), step))
    for path, mode in chmods:
        os.chmod(path, mode)
    return sub, swaps


def perform_swap(submission: Path, rel: bytes, step: dict) -> None:
    """Replace the entry rel of submission as the step says: by a symbolic link, or a FIFO."""
    path = os.path.join(os.fsencode(submission), rel)
    if os.path.isdir(path) and not os.path.islink(path):
        shutil.rmtree(path)
    else:
        os.unlink(path)
    if step.get("to_fifo"):
        os.mkfifo(path)
    else:
        os.symlink(os.fsencode(str(step["to"])), path)


def swap_hook(swaps_by_submission: dict[str, list]):
    """A BEFORE_OPEN_HOOK for grader.grade.snapshot doing each case's swaps, once each."""
    done = set()

    def hook(source: Path, rel: bytes) -> None:
        for swap_rel, step in swaps_by_submission.get(Path(source).name, []):
            key = (str(source), swap_rel)
            if rel == swap_rel and key not in done:
                done.add(key)
                perform_swap(Path(source), rel, step)
    return hook
