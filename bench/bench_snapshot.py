"""What the snapshot of a submission costs, beside what hashing it by path cost before.

    python3 bench/bench_snapshot.py [--repeat 5]

For three submissions (the answer key; the answer key with 1,990 small files; the answer
key with 3 files of 5 MiB, 15 MiB in all: both near the limits), prints the median, in ms:
    by path      the *.py files hashed through pathlib (rglob, read_bytes), as the grader
                 did before the snapshot (unsafe: it follows links and blocks on FIFOs);
    fingerprint  the snapshot's walk without a copy (the queue's scan);
    snapshot     the walk with the copy into the staging directory, and its removal
                 (what every grading now does once);
and the ratio of the snapshot to the old hash. Measured side by side in one run.
"""
from __future__ import annotations

import argparse
import hashlib
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from grader.grade.snapshot import fingerprint_submission, snapshot_submission  # noqa: E402

ANSWER_KEY = ROOT / "submissions" / "reference"


def hash_by_path(submission: Path) -> str:
    h = hashlib.sha256()
    for path in sorted(p for p in submission.rglob("*.py") if "__pycache__" not in p.parts):
        rel = path.relative_to(submission).as_posix().encode()
        data = path.read_bytes()
        h.update(len(rel).to_bytes(8, "little") + rel + len(data).to_bytes(8, "little") + data)
    return h.hexdigest()


def snapshot_and_remove(submission: Path) -> str:
    with snapshot_submission(submission) as snap:
        assert snap.valid, snap.problems
        return snap.sha256


def median_ms(fn, arg, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn(arg)
        times.append(time.perf_counter() - start)
    return 1000 * statistics.median(times)


def submissions(base: Path) -> dict[str, Path]:
    key = base / "answer_key"
    shutil.copytree(ANSWER_KEY, key, ignore=shutil.ignore_patterns("__pycache__"))
    many = base / "many_files"
    shutil.copytree(key, many)
    (many / "log").mkdir()
    for i in range(1990):
        (many / "log" / f"t{i:04d}.txt").write_text(f"{i}\n")
    large = base / "large_files"
    shutil.copytree(key, large)
    block = bytes(range(256)) * 4096
    for i in range(3):
        (large / f"table{i}.bin").write_bytes(block * 5)  # 5 MiB each
    return {"answer key": key, "1,990 small files": many, "3 x 5 MiB": large}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        print(f"{'submission':<20} {'by path':>10} {'fingerprint':>12} {'snapshot':>10} {'snapshot/by path':>17}")
        for name, path in submissions(Path(tmp)).items():
            snapshot_and_remove(path)  # warm the page cache for all three alike
            old = median_ms(hash_by_path, path, args.repeat)
            walk = median_ms(fingerprint_submission, path, args.repeat)
            copy = median_ms(snapshot_and_remove, path, args.repeat)
            print(f"{name:<20} {old:>8.2f} ms {walk:>9.2f} ms {copy:>7.2f} ms {copy / old:>16.1f}x")


if __name__ == "__main__":
    main()
