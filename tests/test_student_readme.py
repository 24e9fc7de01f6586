"""The student's README ("a README file detailing anything we should be aware of"): found by
name, capped, shown escaped in the report and linked from the class page, never rendered."""
from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from grader.batch.classpage import class_page
from grader.grade.pipeline import grade_submission
from grader.grade.readme import MAX_BYTES, find_readme, read_readme
from grader.report.html import render_html
from grader.scenarios import load_scenarios

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("names, found", [
    (["readme.txt"], "readme.txt"), (["README.md", "README"], "README"), (["Readme.MD"], "Readme.MD"),
    (["README.md", "README.txt"], "README.md"), (["READ_ME.md", "notes.txt"], None),
])
def test_a_readme_is_found_by_its_name_in_any_case(tmp_path, names, found):
    for name in names:
        (tmp_path / name).write_text("x")
    got = find_readme(tmp_path)
    assert (got.name if got else None) == found


def test_a_readme_is_text_capped_and_cleaned(tmp_path):
    (tmp_path / "README.md").write_bytes(b"gains in nanoplus.m\r\n\x1b[31mred\x1b[0m \xff\n" + b"a" * (2 * MAX_BYTES))
    readme = read_readme(tmp_path)
    assert readme["file"] == "README.md" and readme["truncated"] and readme["bytes"] > 2 * MAX_BYTES
    assert readme["text"].startswith("gains in nanoplus.m\n[31mred[0m \ufffd\n")
    assert "\x1b" not in readme["text"] and "\r" not in readme["text"]
    assert len(readme["text"].encode()) <= MAX_BYTES + 2  # the cut, plus the replacement character's bytes
    assert read_readme(tmp_path / "nowhere") is None


def test_the_readme_is_shown_escaped_in_the_report_and_linked_from_the_class_page(tmp_path):
    sub = tmp_path / "ada"
    shutil.copytree(ROOT / "submissions" / "starter", sub, ignore=shutil.ignore_patterns("__pycache__"))
    (sub / "README.md").unlink()  # the starter's own, which a student replaces
    (sub / "README.txt").write_text("My controller is in controller.py.\n<script>alert('x')</script> & <b>bold</b>\n")
    hover = load_scenarios([ROOT / "scenarios" / "public" / "hover.yaml"], include_hidden=False)
    results = grade_submission(sub, hover, tmp_path / "out", write=True, allow_weak_isolation=True)
    assert results["readme"]["file"] == "README.txt" and "controller.py" in results["readme"]["text"]
    page = (tmp_path / "out" / "ada" / "index.html").read_text()
    assert "The student's README.txt" in page and "My controller is in controller.py." in page
    assert "&lt;script&gt;alert(" in page and "<script>alert(" not in page and "&lt;b&gt;bold&lt;/b&gt;" in page
    klass = class_page([results, dict(results, submission="bo", readme=None)])
    assert 'href="ada/index.html#readme"' in klass and 'href="bo/index.html#readme"' not in klass
    # a submission without one shows none
    del results["readme"]
    assert "The student's" not in render_html(results, {})
