"""The hostile corpus graded through ``grader grade``: each case's declared verdict lands in
results.json, its sentence in a readable report, and nothing it reached for leaks into either.

The sandbox's own corpus test (test_sandbox_corpus.py) drives the sandbox directly; this one
goes the way an instructor does: submissions on disk, a scenario file, the command line.
It runs wherever a strict layer set holds: bubblewrap, Landlock and seccomp, or (on the
container-like host of tests/test_container_host.py) the container set, and holds each case
to its one verdict whichever the host picks.
"""
from __future__ import annotations

import html
import json
import re
import shutil
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

import hostile_setup
import pytest
import yaml
from hostile import CASES, CORPUS, allowed_leaks_removed, expectation, layer_set_of

from grader.sandbox import probe_isolation, strict_possible

ROOT = Path(__file__).resolve().parents[1]
# the sandbox's Limits names -> the scenario file's names
YAML_LIMIT = {"cpu_s": "run_cpu_s", "output_bytes": "output_kb"}

pytestmark = pytest.mark.skipif(not strict_possible(probe_isolation()),
                                reason="no strict layer set here")


def scenario_text(expect: dict) -> str:
    """A scenario that flies the case the way its expect.yaml says: a hover at 1 m, or its circle."""
    limits = {"controller_call_s": 0.5, "trajectory_call_s": 0.5, "run_wall_s": 15, "run_cpu_s": 10}
    for key, value in (expect.get("limits") or {}).items():
        limits[YAML_LIMIT.get(key, key)] = value
    if expect.get("trajectory"):
        trajectory = {"source": "student", "module": expect["trajectory"]}
    else:
        trajectory = {"source": "reference", "name": "hover", "params": {"position": [0.0, 0.0, 1.0]}}
    doc = {
        "name": "hostile_flight",
        "description": "a short flight for the hostile corpus",
        "visibility": "public",
        "trajectory": trajectory,
        "spec": "none",
        "termination": {"t_final": float(expect.get("t_final", 1.0)),
                        "min_time": float(expect.get("min_time", 0.3))},
        "limits": limits,
        "scoring": {"points": 1},
    }
    return yaml.safe_dump(doc, sort_keys=True)


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """Grade every case: cases that share a scenario go through one `grader grade` call."""
    base = tmp_path_factory.mktemp("hostile")
    out = base / "reports"
    groups = defaultdict(list)
    for case in CASES:
        groups[scenario_text(yaml.safe_load((CORPUS / case / "expect.yaml").read_text()))].append(case)
    hidden = sorted((ROOT / "scenarios" / "hidden").glob("*.yaml"))
    for i, (text, cases) in enumerate(sorted(groups.items())):
        group = base / f"group{i}"
        for case in cases:
            sub = group / case
            hostile_setup.prepare(case, sub, {
                "REPO": str(ROOT), "SECRET_FILES": [str(p) for p in hidden],
                "GRADER_FILES": [str(ROOT / "grader" / "cli.py"), str(ROOT / "reference" / "loop.py")],
                "REPORTS_DIR": str(out), "SUBMISSION_HOST": str(sub), "LISTEN_PORT": 9,
                "GRADER_PID": 1, "WITNESS_PID": 1})
        scenario = base / f"scenario{i}.yaml"
        scenario.write_text(text)
        proc = subprocess.run([sys.executable, "-m", "grader", "grade", str(group), "--scenarios",
                               str(scenario), "--out", str(out), "--jobs", "2"],
                              cwd=ROOT, capture_output=True, text=True, timeout=900)
        assert proc.returncode in (0, 1), proc.stdout + proc.stderr  # never 3: no grader failure
        assert "Traceback" not in proc.stderr, proc.stderr
    return out


@pytest.mark.parametrize("case", CASES)
def test_hostile_case_graded(case, graded):
    results = json.loads((graded / case / "results.json").read_text())
    assert results["isolation"]["weakened"] is False and results["isolation"]["warning"] is None
    layer_set = layer_set_of(results["isolation"]["layers"])
    if layer_set == "container":
        assert results["isolation"]["probe"]["passed"] is True, results["isolation"]
    expect = expectation(case)
    [entry] = results["scenarios"]
    want = "ok" if expect["verdict"] == "complete" else expect["verdict"]
    assert entry["verdict"] == want, entry
    assert entry["passed"] is (want == "ok")
    sentences = [entry.get("message", "")] + entry.get("reasons", [])
    assert any(re.search(expect["message"], s) for s in sentences), sentences
    page = (graded / case / "index.html").read_text()
    assert entry["verdict"] in page
    shown = html.unescape(page)
    assert any(s and s in shown for s in sentences), "the report does not show the verdict's sentence"
    # nothing the case reached for shows up in what the student sees (but for what the layer
    # set leaves readable, which the report may quote from the student's output)
    for text in (shown, json.dumps(results)):
        text = allowed_leaks_removed(text, expect["readable"])
        assert "LEAK" not in text
        if "/etc/passwd" not in expect["readable"]:
            assert "root:x:0:0" not in text
    for hidden in (ROOT / "scenarios" / "hidden").glob("*.yaml"):
        for line in hidden.read_text().splitlines():
            if len(line.strip()) > 30:
                assert line.strip() not in shown, f"hidden scenario text leaked: {line!r}"
    assert not (graded / case / "LEAK").exists()
