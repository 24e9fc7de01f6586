"""Deterministic archives (zip or tar.gz) from a list of (archive name, bytes, mode) entries.

Fixed timestamps and owners and a sorted order, so building twice from the same files gives
bit-identical archives, and instructors can checksum what they hand out.
"""
from __future__ import annotations

import gzip
import io
import tarfile
import zipfile
from pathlib import Path

_ZIP_DATE = (1980, 1, 1, 0, 0, 0)


def archive_format(path: Path) -> str:
    """'zip' or 'tar.gz' from the file name; ValueError naming the fix otherwise."""
    name = Path(path).name.lower()
    if name.endswith(".zip"):
        return "zip"
    if name.endswith((".tar.gz", ".tgz")):
        return "tar.gz"
    raise ValueError(f"{path}: the archive name must end in .zip, .tar.gz or .tgz")


def write_archive(path: Path, entries: list[tuple[str, bytes, int]]) -> None:
    """Write entries (name inside the archive, content, unix mode) to path (.zip or .tar.gz).

    Inputs: path, the archive file; entries, in any order (they are sorted by name).
    Outputs: none; the archive is written atomically (temporary file, then rename).
    """
    from ..atomic import write_bytes_atomic
    entries = sorted(entries)
    buffer = io.BytesIO()
    if archive_format(path) == "zip":
        with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as archive:
            for name, data, mode in entries:
                info = zipfile.ZipInfo(name, date_time=_ZIP_DATE)
                info.external_attr = (0o100000 | mode) << 16
                info.compress_type = zipfile.ZIP_DEFLATED
                archive.writestr(info, data)
    else:
        raw = io.BytesIO()
        with tarfile.open(fileobj=raw, mode="w", format=tarfile.PAX_FORMAT) as archive:
            for name, data, mode in entries:
                info = tarfile.TarInfo(name)
                info.size, info.mode, info.mtime = len(data), mode, 0
                info.uid = info.gid = 0
                info.uname = info.gname = ""
                archive.addfile(info, io.BytesIO(data))
        with gzip.GzipFile(fileobj=buffer, mode="wb", mtime=0, filename="") as compressed:
            compressed.write(raw.getvalue())
    write_bytes_atomic(Path(path), buffer.getvalue())


def tree_entries(root: Path, relative: str, prefix: str, *, skip=lambda rel: False) -> list[tuple[str, bytes, int]]:
    """Every file under root/relative as entries named prefix + its path from root.

    Skips caches, compiled files, dotfiles and whatever ``skip(relative path)`` rejects.
    Raises FileNotFoundError naming the missing directory.
    """
    base = Path(root) / relative
    if not base.exists():
        raise FileNotFoundError(f"{base}: missing; the archive needs it")
    files = [base] if base.is_file() else sorted(p for p in base.rglob("*") if p.is_file())
    entries = []
    for path in files:
        rel = path.relative_to(root).as_posix()
        parts = rel.split("/")
        if "__pycache__" in parts or path.suffix in (".pyc", ".pyo") or any(p.startswith(".") for p in parts):
            continue
        if skip(rel):
            continue
        mode = 0o755 if path.stat().st_mode & 0o111 else 0o644
        entries.append((prefix + rel, path.read_bytes(), mode))
    return entries
