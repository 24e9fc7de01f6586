"""The class page and the gradebook CSV, from small results dicts in the shared data model."""
from __future__ import annotations

import csv
import io
import re

from grader.batch.classpage import class_page, score_histogram
from grader.batch.gradebook import grades_csv
from grader.batch.ungradable import ungradable_result


class _Scenario:
    def __init__(self, name, visibility="public"):
        self.name, self.visibility, self.sha256 = name, visibility, "ab" * 32


def _scenario(name, points, max_points, verdict, time_s=None, visibility="public"):
    entry = {"name": name, "visibility": visibility, "verdict": verdict, "passed": verdict == "ok",
             "points": points, "max_points": max_points}
    if visibility == "public":
        entry.update({"reasons": [], "metrics": {"completion_time_s": time_s},
                      "thresholds": {"max_completion_time_s": 12.0}})
    return entry


def _result(name, scenarios):
    return {"schema_version": 1, "submission": name, "score": sum(s["points"] for s in scenarios),
            "max_score": sum(s["max_points"] for s in scenarios),
            "passed": all(s["passed"] for s in scenarios), "scenarios": scenarios,
            "isolation": {"layers": [], "weakened": False, "warning": None}}


def _class():
    return [
        _result("carol", [_scenario("helix", 30.0, 30.0, "ok", 9.5), _scenario("secret", 20.0, 20.0, "ok", None, "hidden")]),
        _result("alice", [_scenario("helix", 12.5, 30.0, "threshold_missed", 14.25),
                          _scenario("secret", 0.0, 20.0, "fly_away", None, "hidden")]),
        ungradable_result(__import__("pathlib").Path("bob"), [_Scenario("helix"), _Scenario("secret", "hidden")],
                          "the grading worker was killed by signal 9 before reporting a result"),
    ]


def test_csv_has_a_row_per_student_sorted_with_points_and_verdicts():
    rows = list(csv.reader(io.StringIO(grades_csv(_class()))))
    assert rows[0] == ["student", "total", "max_total", "passed", "helix points", "secret points",
                       "helix verdict", "secret verdict"]
    assert [r[0] for r in rows[1:]] == ["alice", "bob", "carol"]
    assert rows[1] == ["alice", "12.5", "50.0", "no", "12.5", "0.0", "threshold_missed", "fly_away"]
    # ungradable: blank total and points, so an import never records a zero the student did not earn
    assert rows[2][1] == "" and rows[2][4] == "" and rows[2][6] == "ungradable"
    assert rows[3][1:4] == ["50.0", "50.0", "yes"]


def test_csv_neutralises_spreadsheet_formulas_in_names():
    rows = list(csv.reader(io.StringIO(grades_csv([_result("=HYPERLINK(1)", [_scenario("helix", 1.0, 1.0, "ok", 1.0)])]))))
    assert rows[1][0] == "'=HYPERLINK(1)"


def test_histogram_counts_every_score_once_and_puts_full_marks_in_the_top_bin():
    counts = score_histogram([0.0, 9.9, 10.0, 50.0, 100.0, 100.0], 100.0)
    assert sum(counts) == 6
    assert counts[0] == 2 and counts[1] == 1 and counts[5] == 1 and counts[9] == 2


def test_class_page_lists_students_links_reports_and_is_self_contained():
    page = class_page(_class())
    for name in ("alice", "bob", "carol"):
        assert f'href="{name}/index.html"' in page
    assert not re.search(r'(src|href)="(https?:)?//', page)  # offline: nothing fetched
    assert "<script>" in page and "sortable" in page
    assert "50 %" in page  # helix pass rate over the two graded students
    assert "9.500 / 11.875 / 14.250" in page  # completion times: min / median / max
    assert "1 could not be graded" in page


def test_class_page_escapes_student_names():
    page = class_page([_result("<img onerror=x>", [_scenario("helix", 1.0, 1.0, "ok", 1.0)])])
    assert "<img onerror" not in page and "&lt;img onerror=x&gt;" in page


def test_class_page_is_deterministic():
    assert class_page(_class()) == class_page(list(reversed(_class())))


def test_ungradable_result_hides_hidden_scenarios_from_students():
    result = ungradable_result(__import__("pathlib").Path("dave"), [_Scenario("helix"), _Scenario("secret", "hidden")],
                               "worker died", audience="student")
    hidden = result["scenarios"][1]
    assert set(hidden) == {"name", "visibility", "verdict", "passed", "points", "max_points"}
    assert result["scenarios"][0]["reasons"] == ["worker died"] and result["score"] is None


def test_atomic_writes_leave_no_temporary_file_and_an_ordinary_mode(tmp_path):
    import os
    from grader.atomic import write_text_atomic
    old = os.umask(0o022)
    try:
        write_text_atomic(tmp_path / "a" / "grades.csv", "x\n")
    finally:
        os.umask(old)
    assert [p.name for p in (tmp_path / "a").iterdir()] == ["grades.csv"]
    assert (tmp_path / "a" / "grades.csv").stat().st_mode & 0o777 == 0o644


class _Terminal:
    def __init__(self):
        import io
        self.buffer = io.StringIO()

    def isatty(self):
        return True

    def write(self, text):
        self.buffer.write(text)

    def flush(self):
        pass


def test_progress_is_a_redrawn_bar_on_a_terminal_and_silent_when_disabled():
    from grader.progress import Progress
    terminal = _Terminal()
    bar = Progress(4, None, terminal)
    for name in ("a", "b"):
        bar.start(name)
        bar.finish(name, "10/10, all passed")
    bar.close()
    text = terminal.buffer.getvalue()
    assert text.count("\r") == 4 and "\n" not in text[:-1] and text.endswith("\n")
    assert f"[{'#' * 15}{'.' * 15}] 2/4" in text
    quiet = _Terminal()
    bar = Progress(1, False, quiet)
    bar.start("a")
    bar.finish("a", "done")
    bar.close()
    assert quiet.buffer.getvalue() == ""
