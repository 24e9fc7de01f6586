"""Where a report finds its plotting library: inline, one shared file per output directory,
or the old layout; and the file every layout that writes reports leaves beside them."""
from __future__ import annotations

import base64
import hashlib
import json
import re
import zlib

import pytest

from grader.report import INLINE, LEGACY, SHARED_FILE, ScenarioArtifacts, render_html, shared, write_report
from grader.report import library
from grader.report.library import Placement

from fixtures.report import flight, page  # tests/ is on the path under pytest


@pytest.fixture(scope="module")
def inputs():
    step = flight.fly_step()
    return flight.results_for(step), {"step": ScenarioArtifacts(step, samples=flight.step_samples())}


def shared_payload(text: str) -> bytes:
    found = re.search(r'\["' + re.escape(SHARED_FILE) + r'"\] = "([A-Za-z0-9+/=]+)";', text)
    assert found, "the shared file does not assign its payload under its own name"
    return zlib.decompress(base64.b64decode(found.group(1)))


def test_a_shared_report_loads_the_file_and_carries_no_library(inputs):
    results, artifacts = inputs
    html = render_html(results, artifacts, library=shared(".."))
    data = page.PageData(html)
    assert data.library_bytes() is None and 'id="plotting-library"' not in html
    assert data.config["library"]["src"] == f"../{SHARED_FILE}"
    assert data.config["library"]["sha256"] == library.BUNDLE_SHA256
    # the page may load that one kind of thing from the disk, and still nothing from elsewhere
    assert "script-src 'self' 'unsafe-inline'" in html and "default-src 'none'" in html
    assert len(html) < len(render_html(results, artifacts)) - 700_000
    assert page.PageData(render_html(results, artifacts, library=shared("../.."))).config["library"]["src"] \
        == f"../../{SHARED_FILE}"
    # the same figures either way
    inline = page.PageData(render_html(results, artifacts, library=INLINE))
    assert (data.spec("fig-0-error")["data"][0]["y"] == inline.spec("fig-0-error")["data"][0]["y"]).all()


def test_the_shared_file_holds_the_pinned_library_and_is_written_once(tmp_path):
    path = library.write_shared_library(tmp_path)
    assert path == tmp_path / SHARED_FILE
    assert SHARED_FILE.startswith(f"quadgrader-plotly-gl3d-{library.BUNDLE_VERSION}-{library.BUNDLE_SHA256[:12]}")
    text = path.read_text(encoding="ascii")
    assert hashlib.sha256(shared_payload(text)).hexdigest() == library.BUNDLE_SHA256
    stamp = path.stat().st_mtime_ns, path.stat().st_ino
    library.write_shared_library(tmp_path)
    assert (path.stat().st_mtime_ns, path.stat().st_ino) == stamp  # already right: left alone
    path.write_text("damaged")
    library.write_shared_library(tmp_path)
    assert path.read_text(encoding="ascii") == text


def test_the_old_layout_is_still_there_to_measure_against(inputs, tmp_path):
    results, artifacts = inputs
    html = render_html(results, artifacts, library=LEGACY)
    assert html.count("plotly.js v") == 1 and len(html) > 4_800_000  # the whole plotly.min.js, inline
    data = page.PageData(html)
    assert "report-data" not in data.raw  # figures unpacked, as plotly's own typed arrays
    actual = next(t for t in json.loads(data.raw["fig-0-path"])["data"] if t["name"] == "actual")
    assert actual["x"]["dtype"] == "f4"
    assert write_report(tmp_path, results, artifacts, library=LEGACY).stat().st_size == len(html.encode())


def test_a_placement_must_be_one_that_works():
    with pytest.raises(ValueError, match="inline, shared or legacy"):
        Placement("cdn")
    for bad in ("", "/srv/reports", "..\\up"):
        with pytest.raises(ValueError, match="relative directory"):
            shared(bad)
