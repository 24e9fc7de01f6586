"""What ``grader similarity`` costs for a class of 50: time and peak memory.

    python3 bench/bench_similarity.py [--size 50] [--repeat 3]

The class: the shipped submissions that read like students' (submissions/population, the
Python and Matlab conventions, the Matlab answer key: 50 together), every second one handed
in with the older course template's helpers of tests/fixtures/similarity_files/template,
as students who started from it do; past 50 the list starts again (each is numbered). Prints
the class's size (submissions, files, tokens), then the median over ``--repeat`` runs, in s,
of each step (loading: snapshot, reading and tokenising every file; template: marking the
starter's and the common k-grams; comparing: every file pair and every submission pair;
writing: similarity.json and index.html) and of the whole, and the peak memory: what Python
allocated during one whole run (tracemalloc, MiB, measured in a run of its own since tracing
slows it down) and the process's peak resident size (MiB, interpreter and libraries
included). The same steps as the command, through the same functions.
"""
from __future__ import annotations

import argparse
import resource
import shutil
import statistics
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from grader.similarity import compare_all, write_page, write_record  # noqa: E402
from grader.similarity.loading import (apply_template, default_common_limit, load_submission,  # noqa: E402
                                       starter_hashes)
from grader.similarity.run import ClassComparison  # noqa: E402

SHIPPED = sorted([*(ROOT / "submissions/population").iterdir(), *(ROOT / "submissions/conventions/python").iterdir(),
                  *(ROOT / "submissions/conventions/matlab").iterdir(), ROOT / "submissions/reference-matlab"])
TEMPLATE = ROOT / "tests/fixtures/similarity_files/template"
STARTER = [ROOT / "submissions/starter", ROOT / "submissions/starter-matlab"]


def build_class(base: Path, size: int) -> list[Path]:
    """``size`` submission directories under base, as described in the module's docstring."""
    members = [p for p in SHIPPED if p.is_dir()]
    out = []
    for i in range(size):
        source = members[i % len(members)]
        target = base / f"{i:03d}_{source.name}"  # numbered: the Python and Matlab conventions share names
        shutil.copytree(source, target)
        if i % 2:
            shutil.copytree(TEMPLATE, target, dirs_exist_ok=True)
        out.append(target)
    return out


def one_run(submissions: list[Path], out: Path) -> dict:
    """Every step of the command once; outputs the seconds of each and the ClassComparison."""
    t0 = time.perf_counter()
    boilerplate, notes = starter_hashes(STARTER)
    codes = [load_submission(s) for s in submissions]
    t1 = time.perf_counter()
    limit = default_common_limit(sum(1 for c in codes if c.problem is None))
    common = apply_template(codes, boilerplate, limit)
    t2 = time.perf_counter()
    pairs = compare_all(codes)
    t3 = time.perf_counter()
    result = ClassComparison(codes, pairs, STARTER, notes, limit, common)
    write_record(out, result)
    write_page(out, result, top=20)
    t4 = time.perf_counter()
    return {"loading": t1 - t0, "template": t2 - t1, "comparing": t3 - t2, "writing": t4 - t3, "whole": t4 - t0,
            "result": result}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=50, help="submissions in the class (default 50)")
    parser.add_argument("--repeat", type=int, default=3, help="timed runs, the median is printed (default 3)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench-similarity-") as tmp:
        submissions = build_class(Path(tmp) / "class", args.size)
        runs = [one_run(submissions, Path(tmp) / f"out{i}") for i in range(args.repeat)]
        result = runs[0]["result"]
        compared = [c for c in result.codes if c.problem is None]
        files = sum(len(c.files) for c in compared)
        tokens = sum(len(f.tokens) for c in compared for f in c.files)
        file_pairs = sum(len(a.files) * len(b.files) for i, a in enumerate(compared) for b in compared[i + 1:])
        json_bytes = (Path(tmp) / "out0/similarity.json").stat().st_size
        html_bytes = (Path(tmp) / "out0/index.html").stat().st_size
        tracemalloc.start()
        one_run(submissions, Path(tmp) / "traced")
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
    rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"class: {len(result.codes)} submissions ({len(compared)} compared), {files} source files, "
          f"{tokens:,} tokens; {len(result.pairs):,} submission pairs, {file_pairs:,} file pairs; "
          f"common_limit {result.common_limit}, {result.common_kgrams:,} common k-grams")
    for step in ("loading", "template", "comparing", "writing", "whole"):
        print(f"{step:>10}  {statistics.median(r[step] for r in runs):7.3f} s")
    print(f"peak memory: {peak / 2**20:.1f} MiB allocated by Python during a run, {rss_mb:.0f} MiB resident "
          "(the process's peak)")
    print(f"written: similarity.json {json_bytes / 1024:.0f} kB, index.html {html_bytes / 1024:.0f} kB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
