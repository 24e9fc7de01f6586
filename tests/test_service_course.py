"""The course file and the roster: every problem with its file, line, field and fix; the history of
attempts, last or best, on the class page, in grades.csv and in results.json's attempt."""
from __future__ import annotations

import csv
import io
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from grader.course import CourseError, load_course, read_roster

ROOT = Path(__file__).resolve().parents[1]


def test_the_documented_example_loads():
    course = load_course(ROOT / "docs/examples/course.yaml")
    assert course.budget_s == 600.0 and course.mail.smtp.port == 587 and course.mail.smtp.security == "starttls"
    assert course.mail.smtp.password_env == "MEAM620_SMTP_PASSWORD" and course.monitor.label == "alias"
    assert sorted(course.read_roster().students) == ["alice", "bob", "carol"]
    assert course.read_roster().get("carol").recipient == '"Carol, the third" <carol@example.edu>'


def _write(tmp_path, text: str) -> Path:
    (tmp_path / "roster.csv").write_text("submission,email\nalice,alice@example.edu\n")
    (tmp_path / "scen").mkdir(exist_ok=True)
    (tmp_path / "course.yaml").write_text(text)
    return tmp_path / "course.yaml"


def test_every_problem_names_its_line_field_and_fix(tmp_path):
    path = _write(tmp_path, """name: Test
scenarios: [scen, missing_dir]
roster: roster.csv
budget_s: -5
timezone: America/New_Yrok
monitor:
  page: web/index.html
  lable: alias
mail:
  from: not an address
  smtp:
    host: smtp.example.edu
    security: tls
    password: hunter2
""")
    with pytest.raises(CourseError) as err:
        load_course(path)
    lines = str(err.value).splitlines()
    text = str(err.value)
    assert "hunter2" not in text
    assert any(":2: scenarios[1]: 'missing_dir' does not exist" in line for line in lines)
    assert any(":4: budget_s: -5 is out of range: it must be above 0" in line for line in lines)
    assert any(":5: timezone: unknown time zone 'America/New_Yrok'; did you mean 'America/New_York'?" in line
               for line in lines)
    assert any(":8: monitor.lable: unknown key; did you mean 'label'?" in line for line in lines)
    assert any(":13: mail.smtp.security: expected one of starttls, ssl, none" in line for line in lines)
    assert any(":14: mail.smtp.password: the course file must never hold the password; remove it" in line
               for line in lines)
    assert all(line.startswith(str(path)) or line.startswith("course.yaml") for line in lines)


def test_a_password_over_an_unencrypted_link_to_another_host_is_refused(tmp_path):
    path = _write(tmp_path, "name: T\nscenarios: scen\nroster: roster.csv\nmail:\n  from: a@b.edu\n  smtp:\n"
                            "    host: smtp.example.edu\n    security: none\n    password_env: PW\n")
    with pytest.raises(CourseError, match=r":8: mail.smtp.security: 'none' would send the password unencrypted"):
        load_course(path)


def test_a_roster_line_that_is_wrong_is_named_and_the_rest_is_used(tmp_path):
    roster = tmp_path / "r.csv"
    roster.write_text("\ufeffsubmission,email,name\nalice,alice@example.edu,Alice\n\n# a comment\n"
                      "bob,bob-at-example.edu,Bob\ncarol,carol@example.edu\nalice,other@example.edu,A2\n"
                      "dave,dave@example.edu,Dave\n")
    r = read_roster(roster)
    assert sorted(r.students) == ["alice", "dave"] and r.get("alice").email == "alice@example.edu"
    assert r.problems[0].startswith(f"{roster}:5: 'bob-at-example.edu' is not an e-mail address")
    assert r.problems[1] == (f"{roster}:6: has 2 field(s) but the header names 3; write one line per student as "
                             "submission,email")
    assert r.problems[2].startswith(f"{roster}:7: submission 'alice' is listed again (first on line 2, which is used)")
    semicolons = tmp_path / "s.csv"
    semicolons.write_text("submission;email\nalice;alice@example.edu\n")
    with pytest.raises(Exception, match=r"s.csv:1: the columns are separated by semicolons"):
        read_roster(semicolons)


# ----- the history of attempts ----------------------------------------------------------------

def _submit(inbox: Path, name: str, kind: str):
    target = inbox / name
    if target.exists():
        shutil.rmtree(target)
    shutil.copytree(ROOT / "submissions" / kind, target, ignore=shutil.ignore_patterns("__pycache__"))
    old = time.time() - 60
    for p in [target, *target.rglob("*")]:
        os.utime(p, (old, old))


def _queue(tmp_path, *extra):
    done = subprocess.run([sys.executable, "-m", "grader", "queue", "--course", str(tmp_path / "course.yaml"),
                           "--inbox", str(tmp_path / "inbox"), "--out", str(tmp_path / "out"), "--settle", "0",
                           "--once", *extra], capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    return done


def test_every_attempt_is_kept_and_the_class_page_takes_the_last_or_the_best(tmp_path):
    data = yaml.safe_load((ROOT / "scenarios/public/hover.yaml").read_text())
    data["limits"] = {"controller_call_s": 2.0}
    data["termination"]["t_final"] = 5.0
    (tmp_path / "scen").mkdir()
    (tmp_path / "scen/hover.yaml").write_text(yaml.safe_dump(data))
    (tmp_path / "roster.csv").write_text("submission,email\nalice,alice@example.edu\n")
    (tmp_path / "course.yaml").write_text("name: T\nscenarios: scen\nroster: roster.csv\n"
                                          "monitor: {page: web/index.html, label: name}\n")
    (tmp_path / "inbox").mkdir()
    _submit(tmp_path / "inbox", "alice", "reference")   # attempt 1: 10 points
    _queue(tmp_path)
    _submit(tmp_path / "inbox", "alice", "starter")     # attempt 2: 0 points
    _queue(tmp_path)
    last = list(csv.DictReader(io.StringIO((tmp_path / "out/current/grades.csv").read_text())))
    assert [(r["student"], r["total"], r["attempt"], r["attempts"]) for r in last] == [("alice", "0.0", "2", "2")]
    _queue(tmp_path, "--attempt", "best")
    best = list(csv.DictReader(io.StringIO((tmp_path / "out/current/grades.csv").read_text())))
    assert [(r["total"], r["attempt"]) for r in best] == [("10.0", "1")]
    page = (tmp_path / "out/current/index.html").read_text()
    assert "1 of 2" in page and 'href="../jobs/1-1/alice/index.html"' in page
    # results.json and the report carry the attempt
    assert json.loads((tmp_path / "out/current/alice/results.json").read_text())["attempt"] == 2
    assert "attempt 2" in (tmp_path / "out/current/alice/index.html").read_text()
    # back to the first version: attempt 3, identical to 1, not graded again
    _submit(tmp_path / "inbox", "alice", "reference")
    done = _queue(tmp_path)
    assert "attempt 3 is identical to attempt 1" in done.stderr and "nothing new to grade" in done.stdout
    gradebook = subprocess.run([sys.executable, "-m", "grader", "gradebook", "--db", str(tmp_path / "out/queue.sqlite"),
                                "--attempt", "last"], capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert gradebook.returncode == 0, gradebook.stderr
    rows = list(csv.DictReader(io.StringIO((tmp_path / "out/gradebook-last/grades.csv").read_text())))
    assert [(r["total"], r["attempt"], r["attempts"]) for r in rows] == [("10.0", "3", "3")]
    monitor = (tmp_path / "web/index.html").read_text()
    assert "<code>alice</code>" in monitor and "<td>3</td>" in monitor


@pytest.mark.parametrize("feedback", [None, "verdict"])
def test_the_course_tells_students_a_hidden_scenario_as_it_says(tmp_path, feedback):
    data = yaml.safe_load((ROOT / "scenarios/public/hover.yaml").read_text())
    data.update(name="secret_hover", visibility="hidden", description="a hover students must not read about")
    data["termination"]["t_final"] = 3.0
    (tmp_path / "hidden").mkdir()
    (tmp_path / "hidden/secret.yaml").write_text(yaml.safe_dump(data))
    (tmp_path / "course.yaml").write_text("name: T\nscenarios: hidden\n"
                                          + (f"hidden_feedback: {feedback}\n" if feedback else ""))
    (tmp_path / "inbox").mkdir()
    _submit(tmp_path / "inbox", "alice", "starter")
    _queue(tmp_path)
    [entry] = json.loads((tmp_path / "out/current/alice/results.json").read_text())["scenarios"]
    assert entry["passed"] is False and entry["points"] == 0.0 and "description" not in entry
    if feedback is None:  # pass/fail, the default: as the handout promises
        assert "verdict" not in entry
    else:
        assert entry["verdict"] == "fly_away"
    # the instructor's grades.csv keeps the verdict either way
    rows = list(csv.DictReader(io.StringIO((tmp_path / "out/current/grades.csv").read_text())))
    assert rows[0]["secret_hover verdict"] == "fly_away"
