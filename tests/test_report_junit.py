"""JUnit XML: one testsuite per submission, one testcase per scenario, failures with their reasons."""
from __future__ import annotations

import copy
import xml.etree.ElementTree as ET

from grader.report import redact_for_students, write_junit


def scenario(name, verdict, passed, reasons=(), visibility="public", wall=1.25, **extra):
    s = {"name": name, "visibility": visibility, "scenario_sha256": "0" * 64, "verdict": verdict,
         "passed": passed, "points": 10.0 if passed else 0.0, "max_points": 10.0,
         "reasons": list(reasons), "message": f"flight of {name}",
         "checks": [], "metrics": {"completion_time_s": None, "rms_error_m": None, "max_error_m": None,
                                   "path_error_m": None},
         "run": {"cpu_s": 1.0, "wall_s": wall, "max_rss_mb": 30.0, "isolation": ["bwrap"]}}
    s.update(extra)
    return s


def results(submission, scenarios):
    return {"schema_version": 1, "grader_version": "0.1.0", "submission": submission,
            "submission_sha256": "e" * 64, "audience": "instructor",
            "isolation": {"layers": ["bwrap"], "weakened": False, "warning": None},
            "score": sum(s["points"] for s in scenarios), "max_score": 10.0 * len(scenarios),
            "passed": all(s["passed"] for s in scenarios), "scenarios": scenarios}


ALICE = results("alice", [
    scenario("hover", "ok", True),
    scenario("helix", "fly_away", False, ["the quadrotor fell: 5.01 m below its desired position at t = 1.234 s",
                                          "no completion time, so no time credit"],
             checks=[{"name": "turns counter-clockwise", "passed": False,
                      "detail": "the helix turns clockwise"}]),
    scenario("diamond", "ungradable", False, ["the grader could not start the sandbox"]),
    scenario("secret", "timeout", False, ["hidden reason: lobe 2 missed"], visibility="hidden"),
])
BOB = results("bob", [scenario("hover", "nan_command", False, ["controller returned NaN thrust at t = 0.002 s \x00\x1b[31m"]),
                      scenario("helix", "ok", True, wall=2.5)])


def read(path):
    return ET.parse(path).getroot()


def test_one_suite_per_submission_one_case_per_scenario(tmp_path):
    path = tmp_path / "junit.xml"
    write_junit(path, [ALICE, BOB])
    root = read(path)
    assert root.tag == "testsuites"
    suites = root.findall("testsuite")
    assert [s.get("name") for s in suites] == ["alice", "bob"]
    assert [[c.get("name") for c in s.findall("testcase")] for s in suites] == [
        ["hover", "helix", "diamond", "secret"], ["hover", "helix"]]
    alice, bob = suites
    assert (alice.get("tests"), alice.get("failures"), alice.get("errors")) == ("4", "2", "1")
    assert (bob.get("tests"), bob.get("failures"), bob.get("errors")) == ("2", "1", "0")
    assert (root.get("tests"), root.get("failures"), root.get("errors")) == ("6", "3", "1")
    assert float(bob.get("time")) == 1.25 + 2.5
    assert bob.findall("testcase")[1].get("time") == "2.500"


def test_failures_carry_the_reasons_and_passes_carry_none(tmp_path):
    path = tmp_path / "junit.xml"
    write_junit(path, [ALICE])
    cases = {c.get("name"): c for c in read(path).iter("testcase")}
    assert cases["hover"].find("failure") is None and cases["hover"].find("error") is None
    failure = cases["helix"].find("failure")
    assert failure.get("type") == "fly_away"
    assert failure.get("message") == "the quadrotor fell: 5.01 m below its desired position at t = 1.234 s"
    assert "no completion time, so no time credit" in failure.text
    assert "the helix turns clockwise" in failure.text
    error = cases["diamond"].find("error")
    assert error is not None and cases["diamond"].find("failure") is None
    assert error.get("type") == "ungradable"


def test_hidden_scenarios_fail_without_their_details(tmp_path):
    for source, verdict in ((ALICE, "timeout"), (redact_for_students(ALICE, "verdict"), "timeout"),
                            (redact_for_students(ALICE), None)):
        path = tmp_path / "junit.xml"
        write_junit(path, [source])
        text = path.read_text(encoding="utf-8")
        assert "lobe 2" not in text and "flight of secret" not in text
        case = next(c for c in read(path).iter("testcase") if c.get("name") == "secret")
        failure = case.find("failure")
        if verdict:
            assert failure.get("type") == verdict
        else:  # pass/fail feedback: the student's view names no verdict at all
            assert failure.get("type") == "failed" and "timeout" not in text
            assert failure.get("message") == "hidden scenario: failed"


def test_characters_xml_cannot_hold_are_replaced_and_the_file_parses(tmp_path):
    path = tmp_path / "junit.xml"
    write_junit(path, [copy.deepcopy(BOB)])
    failure = next(read(path).iter("failure"))
    assert failure.get("message").startswith("controller returned NaN thrust at t = 0.002 s")
    assert "\x00" not in failure.get("message") and "\x1b" not in failure.get("message")


# The element tree of the common JUnit schema (the one CI test views read), with each
# element's allowed attributes and children; a reader may reject anything else.
SCHEMA = {
    "testsuites": ({"name", "time", "tests", "failures", "errors", "skipped", "disabled"}, {"testsuite"}),
    "testsuite": ({"name", "tests", "failures", "errors", "skipped", "time", "disabled", "timestamp",
                   "hostname", "id", "package", "file"},
                  {"properties", "testcase", "system-out", "system-err"}),
    "properties": (set(), {"property"}),
    "property": ({"name", "value"}, set()),
    "testcase": ({"name", "classname", "time", "assertions", "status", "file", "line"},
                 {"skipped", "error", "failure", "system-out", "system-err"}),
    "failure": ({"message", "type"}, set()),
    "error": ({"message", "type"}, set()),
    "skipped": ({"message"}, set()),
    "system-out": (set(), set()),
    "system-err": (set(), set()),
}
REQUIRED = {"testsuite": {"name", "tests"}, "testcase": {"name"}, "property": {"name", "value"}}
NUMERIC = {"tests", "failures", "errors", "skipped"}


def test_document_follows_the_junit_schema(tmp_path):
    path = tmp_path / "junit.xml"
    write_junit(path, [ALICE, BOB, redact_for_students(ALICE)])
    root = read(path)
    assert root.tag == "testsuites"
    for element in root.iter():
        attrs, children = SCHEMA[element.tag]
        assert set(element.attrib) <= attrs, (element.tag, element.attrib)
        assert REQUIRED.get(element.tag, set()) <= set(element.attrib), element.tag
        assert {child.tag for child in element} <= children, element.tag
        for key in NUMERIC & set(element.attrib):
            assert element.get(key).isdigit()
        if "time" in element.attrib:
            assert float(element.get("time")) >= 0
        if element.tag == "testcase":  # at most one outcome per case
            assert sum(1 for c in element if c.tag in ("failure", "error", "skipped")) <= 1
    for suite in root.iter("testsuite"):
        cases = suite.findall("testcase")
        assert int(suite.get("tests")) == len(cases)
        assert int(suite.get("failures")) == sum(1 for c in cases if c.find("failure") is not None)
        assert int(suite.get("errors")) == sum(1 for c in cases if c.find("error") is not None)
