"""JUnit XML for CI test views: one <testsuite> per submission, one <testcase> per scenario.

The element and attribute names are those of the common JUnit schema that CI systems
read (testsuites > testsuite > testcase with failure, error or skipped). A scenario
the student failed is a <failure>; one the grader could not run ("ungradable") is an
<error>, since it is the grader's fault, not the student's.
"""
from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

from grader.verdicts import GRADER_FAULT, describe

from ..atomic import write_bytes_atomic as write_atomic
from .redact import is_hidden

# Characters XML 1.0 cannot carry at all, even escaped; a student's message may hold them.
_NOT_XML = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ud800-\udfff\ufffe\uffff]")


def _text(value) -> str:
    return _NOT_XML.sub("\ufffd", str(value))


def _seconds(scenario: dict) -> float:
    run = scenario.get("run") if isinstance(scenario.get("run"), dict) else {}
    wall = run.get("wall_s")
    return float(wall) if isinstance(wall, (int, float)) and wall >= 0 else 0.0


def _outcome(scenario: dict) -> tuple[str, str, str] | None:
    """(element, message, body) for a scenario that did not pass, None for one that did."""
    if scenario.get("passed"):
        return None
    verdict = str(scenario.get("verdict", "unknown"))
    element = "error" if verdict in GRADER_FAULT else "failure"
    if is_hidden(scenario):
        # Only the reduced fields may appear: no reasons, no message; and with pass/fail
        # feedback no verdict word either
        if "verdict" not in scenario:
            return element, "hidden scenario: failed", "a hidden scenario says only whether it passed"
        return element, f"hidden scenario: {verdict}", f"verdict: {verdict} ({describe(verdict)})"
    reasons = [str(r) for r in scenario.get("reasons") or []]
    message = reasons[0] if reasons else describe(verdict)
    lines = [f"verdict: {verdict} ({describe(verdict)})"]
    if scenario.get("message") and scenario["message"] not in reasons:
        lines.append(f"flight: {scenario['message']}")
    lines += [f"- {r}" for r in reasons]
    for check in scenario.get("checks") or []:
        if isinstance(check, dict) and not check.get("passed", True):
            lines.append(f"- check {check.get('name', '?')}: {check.get('detail', '')}")
    return element, message, "\n".join(lines)


def _suite(results: dict) -> ET.Element:
    submission = str(results.get("submission", "submission"))
    scenarios = [s for s in results.get("scenarios", []) if isinstance(s, dict)]
    outcomes = [_outcome(s) for s in scenarios]
    suite = ET.Element("testsuite", {
        "name": _text(submission),
        "tests": str(len(scenarios)),
        "failures": str(sum(1 for o in outcomes if o and o[0] == "failure")),
        "errors": str(sum(1 for o in outcomes if o and o[0] == "error")),
        "skipped": "0",
        "time": f"{sum(_seconds(s) for s in scenarios):.3f}",
    })
    props = ET.SubElement(suite, "properties")
    for key in ("score", "max_score", "passed", "submission_sha256", "grader_version"):
        if key in results:
            value = results[key]
            text = ("true" if value else "false") if isinstance(value, bool) else _text(value)
            ET.SubElement(props, "property", {"name": key, "value": text})
    for scenario, outcome in zip(scenarios, outcomes):
        case = ET.SubElement(suite, "testcase", {
            "name": _text(scenario.get("name", "?")),
            "classname": _text(f"quadgrader.{submission}"),
            "time": f"{_seconds(scenario):.3f}",
        })
        if outcome:
            element, message, body = outcome
            node = ET.SubElement(case, element, {"message": _text(message),
                                                 "type": _text(scenario.get("verdict", "failed"))})
            node.text = _text(body)
        points = f"points: {scenario.get('points', 0)} of {scenario.get('max_points', 0)}"
        ET.SubElement(case, "system-out").text = _text(points)
    return suite


def junit_bytes(results_list: list[dict]) -> bytes:
    """The JUnit XML document (UTF-8) for a list of results dicts, one per submission."""
    suites = [_suite(r) for r in results_list]
    root = ET.Element("testsuites", {
        "name": "quadgrader",
        "tests": str(sum(int(s.get("tests")) for s in suites)),
        "failures": str(sum(int(s.get("failures")) for s in suites)),
        "errors": str(sum(int(s.get("errors")) for s in suites)),
        "skipped": "0",
        "time": f"{sum(float(s.get('time')) for s in suites):.3f}",
    })
    root.extend(suites)
    ET.indent(root)
    return ET.tostring(root, encoding="utf-8", xml_declaration=True) + b"\n"


def write_junit(path: Path, results_list: list[dict]) -> None:
    """Write JUnit XML for ``results_list`` (results dicts, one per submission) to
    ``path`` atomically. Times are the scenarios' wall times, s."""
    write_atomic(Path(path), junit_bytes(list(results_list)))
