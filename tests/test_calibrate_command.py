"""``grader calibrate`` on a small population with broken members, as an instructor runs it.

The population: the answer key, three members of submissions/population, and four that fail
as real ones do (a missing helper module, an exception mid-flight, a controller that hangs,
a directory that is no submission). The command's calibration.json and page are checked
against the same members flown again in this process and counted here with numpy; the page
is opened in headless Chromium.
"""
from __future__ import annotations

import html.parser
import json
import math
import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from grader.grade.pipeline import run_scenario
from grader.report.format import number
from grader.scenarios import load_scenarios
from grader.scenarios.schema import THRESHOLDS

ROOT = Path(__file__).resolve().parents[1]
SCENARIO_FILES = [ROOT / "scenarios" / "public" / "hover.yaml", ROOT / "scenarios" / "hidden" / "waypoints_box.yaml"]
FLYING = {"answer_key": ROOT / "submissions" / "reference",
          "soft": ROOT / "submissions" / "population" / "pd_soft_trapezoid_nanoplus",
          "stiff": ROOT / "submissions" / "population" / "pd_matlab_port_cubic",
          "sluggish": ROOT / "submissions" / "population" / "pd_sluggish"}
HOVER_PD = (ROOT / "submissions" / "hostile" / "_shared" / "hoverpd.py").read_text()
BROKEN = {
    # forgot to hand in the helper module
    "missing_helper": ("import_error", {"controller.py": "from my_gains import KP\n\n\ndef controller(qd, t, qn, params):\n"
                                                         "    return 0.0, [0, 0, 0]\n"}),
    "raises": ("runtime_error", {"hoverpd.py": HOVER_PD, "controller.py":
               "from hoverpd import hover_command\n\n\ndef controller(qd, t, qn, params):\n"
               "    if t > 0.5:\n        return 1 / 0\n    return hover_command(qd, qn, params)\n"}),
    "hangs": ("timeout", {"hoverpd.py": HOVER_PD, "controller.py":
              "from hoverpd import hover_command\n\n\ndef controller(qd, t, qn, params):\n"
              "    while t > 0.2:\n        pass\n    return hover_command(qd, qn, params)\n"}),
    "not_a_submission": ("invalid_submission", {"notes.txt": "my controller is on my laptop\n"}),
}
TARGET = 0.3


def _run(*args, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "grader", "calibrate", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=900)


@pytest.fixture(scope="module")
def calibrated(tmp_path_factory):
    base = tmp_path_factory.mktemp("calibrate")
    klass = base / "class"
    for name, source in FLYING.items():
        shutil.copytree(source, klass / name, ignore=shutil.ignore_patterns("__pycache__", "expect.yaml"))
    for name, (_, files) in BROKEN.items():
        (klass / name).mkdir(parents=True)
        for file, text in files.items():
            (klass / name / file).write_text(text)
    out = base / "out"
    proc = _run(klass, "--scenarios", *SCENARIO_FILES, "--out", out, "--target-pass", TARGET, "--jobs", 2,
                "--allow-weak-isolation")
    assert proc.returncode == 0, proc.stderr + proc.stdout
    doc = json.loads((out / "calibration.json").read_text())
    return {"doc": doc, "out": out, "stdout": proc.stdout, "klass": klass}


@pytest.fixture(scope="module")
def flown_here(calibrated):
    """Each flying member on each scenario, in this process (no sandbox, no workers)."""
    scenarios = load_scenarios(SCENARIO_FILES, include_hidden=True)
    return {s.name: {name: run_scenario(calibrated["klass"] / name, s, in_process=True).entry for name in FLYING}
            for s in scenarios}


def test_every_member_is_counted_with_its_verdict(calibrated):
    doc = calibrated["doc"]
    assert [p["submission"] for p in doc["population"]] == sorted(list(FLYING) + list(BROKEN))
    for s in doc["scenarios"]:
        verdict = {r["submission"]: r["verdict"] for r in s["submissions"]}
        for name, (expected, _) in BROKEN.items():
            assert verdict[name] == expected, (s["name"], name, s["submissions"])
        assert s["members"] == s["gradable"] == 8 and sum(s["verdicts"].values()) == 8
    # hidden scenarios are shown in full: their figures are there
    hidden = next(s for s in doc["scenarios"] if s["visibility"] == "hidden")
    assert hidden["name"] == "waypoints_box" and all(m["values"] for m in hidden["metrics"])
    # each member's own report is written too
    for name in list(FLYING) + list(BROKEN):
        assert (calibrated["out"] / "submissions" / name / "results.json").is_file()


def test_the_figures_match_the_flights_counted_independently(calibrated, flown_here):
    for s in calibrated["doc"]["scenarios"]:
        here = flown_here[s["name"]]
        thresholds = s["thresholds"]
        mine = {r["submission"]: r for r in s["submissions"]}
        for name, entry in here.items():  # the same flight in the sandbox and here, bit for bit
            assert mine[name]["verdict"] == entry["verdict"], (s["name"], name)
            for key, value in mine[name]["metrics"].items():
                assert value == entry["metrics"][key], (s["name"], name, key)
        passed = sum(e["verdict"] == "ok" for e in here.values())
        completed = [e for e in here.values() if e["verdict"] in ("ok", "threshold_missed")]
        assert s["passed"] == passed and s["pass_rate"] == passed / 8 and s["completed"] == len(completed)
        k = math.ceil(TARGET * 8)
        assert s["needed"] == k and s["target_reachable"] == (len(completed) >= k)
        for m in s["metrics"]:
            values = np.array([e["metrics"][m["metric"]] for e in completed])
            assert m["completed"]["count"] == len(values)
            assert m["completed"]["min"] == values.min() and m["completed"]["max"] == values.max()
            assert m["suggested"]["value"] == np.sort(values)[min(k, len(values)) - 1]
            if m["threshold"] is not None:
                assert m["fails"] == int(np.sum(values > m["threshold"]))
                key = m["threshold_key"]
                alone = [e for e in completed if e["metrics"][m["metric"]] > thresholds[key]
                         and all(e["metrics"][THRESHOLDS[other][0]] <= limit
                                 for other, limit in thresholds.items() if other != key)]
                assert m["fails_alone"] == len(alone)
    # the population has misses to show: the sluggish member misses the waypoints' RMS and path limits
    box = next(s for s in calibrated["doc"]["scenarios"] if s["name"] == "waypoints_box")
    missed = next(r for r in box["submissions"] if r["submission"] == "sluggish")["missed"]
    assert missed == ["max_rms_error_m", "max_path_error_m"]


class _Tables(html.parser.HTMLParser):
    """The text of every table cell, per scenario section and table class."""

    def __init__(self):
        super().__init__()
        self.section, self.table, self.rows, self.cell = None, None, {}, None
        self.paragraphs = {}

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "section" and "scenario" in (a.get("class") or ""):
            self.section = a["id"]
        elif tag == "table":
            self.table = a.get("class")
        elif tag == "tr" and self.section and self.table:
            self.rows.setdefault((self.section, self.table), []).append([])
        elif tag == "td" and self.section and self.table:
            self.cell = []
        elif tag == "p" and self.section and a.get("class") == "summary":
            self.cell = []
            self.table = None

    def handle_data(self, data):
        if self.cell is not None:
            self.cell.append(data)

    def handle_endtag(self, tag):
        if tag == "td" and self.cell is not None and self.table:
            self.rows[(self.section, self.table)][-1].append(" ".join("".join(self.cell).split()))
            self.cell = None
        elif tag == "p" and self.cell is not None:
            self.paragraphs[self.section] = " ".join("".join(self.cell).split())
            self.cell = None
        elif tag == "table":
            self.table = None


def test_the_page_shows_the_same_numbers(calibrated):
    page = (calibrated["out"] / "index.html").read_text()
    assert page.splitlines()[0].startswith("<!-- For instructors only: this calibration page shows hidden scenarios")
    tables = _Tables()
    tables.feed(page)
    for i, s in enumerate(calibrated["doc"]["scenarios"]):
        anchor = f"scenario-{i}"
        assert tables.paragraphs[anchor].startswith(
            f"Passed: {s['passed']} of {s['gradable']} gradable ({s['pass_rate']:.0%}).")
        verdicts = {row[0]: int(row[1]) for row in tables.rows[(anchor, "verdicts")] if row}
        assert verdicts == s["verdicts"]
        rows = [row for row in tables.rows[(anchor, "thresholds")] if row]
        assert len(rows) == len(s["metrics"])
        for row, m in zip(rows, s["metrics"]):
            assert row[0].startswith(m["label"])
            shown = m["suggested"]["rounded"]
            assert row[6].startswith(number(shown, m["metric"]))
            if m["threshold"] is not None:
                assert row[1] == number(m["threshold"], m["metric"])
                assert (int(row[3]), int(row[4])) == (m["fails"], m["fails_alone"])
                for side, word in (("below", "passes"), ("above", "fails")):
                    near = m["nearest"][side]
                    if near:
                        assert f"{number(near['value'], m['metric'])} {word} ({near['submission']})" in row[5]
            else:
                assert row[1] == "—" and row[5] == "—" and "no threshold now" in row[6]
        members = {row[0]: row[1] for row in tables.rows[(anchor, "members")] if row}
        assert members == {r["submission"]: r["verdict"] for r in s["submissions"]}


def test_the_terminal_summary(calibrated):
    out = calibrated["stdout"]
    assert "hover (public): passed" in out and "waypoints_box (hidden): passed" in out
    assert "calibration written to" in out


def test_the_same_population_gives_the_same_calibration(calibrated, tmp_path):
    proc = _run(calibrated["klass"], "--scenarios", *SCENARIO_FILES, "--out", tmp_path, "--target-pass", TARGET,
                "--jobs", 2, "--allow-weak-isolation")
    assert proc.returncode == 0, proc.stderr
    first = calibrated["out"]
    assert (tmp_path / "calibration.json").read_bytes() == (first / "calibration.json").read_bytes()
    # the page names its output directory in the command line it shows, and nothing else differs
    a = (tmp_path / "index.html").read_text().replace(str(tmp_path), "OUT")
    b = (first / "index.html").read_text().replace(str(first), "OUT")
    assert a == b


def test_an_empty_population_is_a_usage_error(tmp_path):
    empty = tmp_path / "class_of_nobody"
    empty.mkdir()
    proc = _run(empty, "--scenarios", SCENARIO_FILES[0], "--out", tmp_path / "out")
    assert proc.returncode == 2
    assert "no submission to calibrate with" in proc.stderr and "it is empty" in proc.stderr
    (empty / "alice").mkdir()
    (empty / "alice" / "notes.txt").write_text("nothing here")
    proc = _run(empty, "--scenarios", SCENARIO_FILES[0], "--out", tmp_path / "out")
    assert proc.returncode == 2 and "not submissions" in proc.stderr
    assert not (tmp_path / "out").exists()


def test_bad_arguments_are_usage_errors(tmp_path):
    proc = _run(tmp_path / "nowhere", "--scenarios", SCENARIO_FILES[0])
    assert proc.returncode == 2 and "nowhere: no such directory" in proc.stderr
    proc = _run(ROOT / "submissions" / "reference", "--scenarios", SCENARIO_FILES[0], "--target-pass", 80)
    assert proc.returncode == 2 and "0.8 for 80 %" in proc.stderr


def test_calibration_page_in_headless_chromium(calibrated, tmp_path):
    from test_report_browser import chromium
    with chromium(tmp_path) as (page, seen):
        page.goto((calibrated["out"] / "index.html").as_uri(), wait_until="load")
        page.wait_for_function("Array.from(document.querySelectorAll('div.plot')).every("
                               "d => d.classList.contains('js-plotly-plot'))", timeout=30_000)
        drawn = page.evaluate("""Array.from(document.querySelectorAll('div.plot')).map(d => ({
            id: d.dataset.figure, lines: d.querySelectorAll('.scatterlayer path.js-line').length,
            points: d.querySelectorAll('.scatterlayer .trace:first-child path.point').length,
            bars: d.querySelectorAll('.barlayer path').length}))""")
        first = page.evaluate("document.body.firstElementChild.innerText")
    assert seen.console_errors == [] and seen.page_errors == [] and seen.foreign_requests == [], vars(seen)
    assert first.startswith("For instructors only") and "hidden scenarios" in first
    doc = calibrated["doc"]
    assert len(drawn) == 1 + sum(len(s["metrics"]) for s in doc["scenarios"])
    mix = next(d for d in drawn if d["id"] == "fig-mix")
    assert mix["bars"] >= len(doc["scenarios"])
    for i, s in enumerate(doc["scenarios"]):
        for m in s["metrics"]:
            plot = next(d for d in drawn if d["id"] == f"fig-{i}-{m['metric']}")
            # the distribution, the threshold (when there is one), the suggestion and the target
            assert plot["lines"] >= 3 + (m["threshold"] is not None), plot
            assert plot["points"] >= m["completed"]["count"], plot


def test_a_grading_worker_that_dies_is_counted_and_said(tmp_path, monkeypatch, capsys):
    """The grader's own failure on one member: the page is still written, that member is left
    out of the rates with its reason, and the command says so (exit 3)."""
    import grader.batch
    from grader.cli import main
    from grader.grade.pipeline import grade_submission

    def die_or_grade(submission, scenarios, out_dir, *, slot, cpu, **options):
        if Path(submission).name == "unlucky":
            os.kill(os.getpid(), signal.SIGKILL)
        return grade_submission(submission, scenarios, out_dir, in_process=True, write=False)

    real_grade_many = grader.batch.grade_many
    monkeypatch.setattr(grader.batch, "grade_many",
                        lambda *a, **k: real_grade_many(*a, **dict(k, grade_fn=die_or_grade, progress=False)))
    klass = tmp_path / "class"
    for name in ("answer_key", "unlucky"):
        shutil.copytree(ROOT / "submissions" / "reference", klass / name, ignore=shutil.ignore_patterns("__pycache__"))
    code = main(["calibrate", str(klass), "--scenarios", str(SCENARIO_FILES[0]), "--out", str(tmp_path / "out"),
                 "--jobs", "2"])
    err = capsys.readouterr().err
    assert code == 3
    assert "could not grade 1 of 2 submissions" in err and "unlucky: the grading worker was killed by signal 9" in err
    doc = json.loads((tmp_path / "out" / "calibration.json").read_text())
    hover = doc["scenarios"][0]
    assert (hover["members"], hover["gradable"], hover["passed"], hover["pass_rate"]) == (2, 1, 1, 1.0)
    assert hover["verdicts"] == {"ok": 1, "ungradable": 1}
    assert (tmp_path / "out" / "index.html").is_file()
    assert (tmp_path / "out" / "submissions" / "unlucky" / "results.json").is_file()
