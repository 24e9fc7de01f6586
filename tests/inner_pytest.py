"""One pytest run under a launcher (a container-like host, a host with Java), read back
from its JUnit XML: the outcome of every test it ran."""
from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path


def run(launcher: list, exchange: Path, inside: str, files, timeout: float) -> tuple:
    """Run pytest on files under launcher (an argv that ends with "--"); the JUnit XML goes
    to inside/junit.xml, which is exchange/junit.xml seen from here. Outputs: ({test id:
    (state, message)}, the completed process); a test id is "module::name[params]"."""
    r = subprocess.run([*launcher, sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-o",
                        "addopts=-ra", f"--junitxml={inside}/junit.xml", *files],
                       capture_output=True, text=True, timeout=timeout)
    report = exchange / "junit.xml"
    assert report.exists(), "the run under the launcher wrote no report:\n" + r.stdout[-3000:] + r.stderr[-3000:]
    outcomes = {}
    for case in ET.parse(report).iter("testcase"):
        name = case.get("classname").rsplit(".", 1)[-1] + "::" + case.get("name")
        state, message = "passed", ""
        for child in case:
            if child.tag in ("failure", "error", "skipped"):
                state, message = child.tag, (child.get("message") or "") + "\n" + (child.text or "")[-2000:]
        outcomes[name] = (state, message)
    return outcomes, r


def passed(inner: tuple, test_id: str, where: str) -> None:
    """Assert that test_id ran under the launcher and passed there."""
    outcomes, run_ = inner
    assert test_id in outcomes, f"{test_id} did not run {where}:\n" + run_.stdout[-2000:]
    state, message = outcomes[test_id]
    assert state == "passed", f"{test_id} {state} {where}:\n{message}"
