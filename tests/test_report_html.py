"""The HTML report rendered from a real recorded flight: self-contained, escaped, hidden kept hidden."""
from __future__ import annotations

import copy
import hashlib
import os
import re
from html.parser import HTMLParser

import numpy as np
import pytest

from grader.report import ScenarioArtifacts, render_html, write_report
from grader.report import library
from grader.report.html import OUTPUT_CAP_CHARS, cap_output
from grader.report.plots import MAX_POINTS, envelope_indices, saturated_stretches
from grader.report.replay import MAX_FRAMES

from fixtures.report import flight  # tests/ is on the path under pytest
from fixtures.report import page as page_data

arr, quantum = page_data.arr, page_data.quantum
WARNING = "The sandbox ran without bubblewrap: isolation is weakened on this machine."


class _Tags(HTMLParser):
    """Every start tag with its attributes, and the text, in document order."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.tags, self.texts, self.scripts = [], [], {}
        self._script_id, self._raw, self._in_body = None, False, False

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        self.tags.append((tag, attrs))
        self._in_body = self._in_body or tag == "body"
        self._raw = tag in ("script", "style")
        self._script_id = attrs.get("id") if tag == "script" else None

    def handle_data(self, data):
        if self._script_id:
            self.scripts[self._script_id] = data
        elif self._in_body and not self._raw and data.strip():
            self.texts.append(data.strip())  # what a reader sees, in order

    def handle_endtag(self, tag):
        self._script_id, self._raw = None, False


def parse(html: str) -> _Tags:
    p = _Tags()
    p.feed(html)
    return p


@pytest.fixture(scope="module")
def step():
    return flight.fly_step()


@pytest.fixture(scope="module")
def results(step):
    r = flight.results_for(step, warning=WARNING)
    public = r["scenarios"][0]
    public["reasons"] = ["slow by 0.2 s " + flight.HOSTILE]
    public["checks"][1]["detail"] = "detail " + flight.HOSTILE
    public["message"] = "message " + flight.HOSTILE
    return r


@pytest.fixture(scope="module")
def artifacts(step):
    return {
        "step": ScenarioArtifacts(step, stdout="before\n" + flight.HOSTILE + "\nafter",
                                  stderr="Traceback: " + flight.HOSTILE, samples=flight.step_samples()),
        # handed over by mistake: the report must not use it
        "secret-eight": ScenarioArtifacts(step, stdout="SECRET-OUTPUT-OF-HIDDEN", stderr="SECRET-ERR"),
    }


@pytest.fixture(scope="module")
def html(results, artifacts):
    return render_html(results, artifacts)


def test_the_flight_fixture_is_a_real_completed_flight(step):
    assert step.completed, step.message
    assert len(step.time) > 100
    # the recorded flight tracked its step: a plot of it is worth looking at
    assert np.max(np.linalg.norm(step.pos - step.desired_pos, axis=1)) < 0.1


def test_page_is_self_contained(html):
    doc = parse(html)
    for tag, attrs in doc.tags:
        assert tag not in ("link", "iframe", "object", "embed"), (tag, attrs)
        if tag == "script":
            assert "src" not in attrs, f"external script: {attrs}"
        for name in ("src", "href", "action", "data"):
            value = (attrs.get(name) or "").strip().lower()
            assert not re.match(r"^(https?:)?//", value), f"<{tag} {name}={value!r}> loads from elsewhere"
    assert "@import" not in html and not re.search(r"url\(\s*['\"]?(https?:)?//", html)
    # the plotting library is inlined once, packed: the vendored bundle, byte for byte
    data = page_data.PageData(html)
    inline = data.library_bytes()
    assert hashlib.sha256(inline).hexdigest() == library.BUNDLE_SHA256
    if library.ACTIVE.flavour == "gl3d":
        assert inline.startswith(b"/**\n* plotly.js (gl3d - minified) v4.1.1")
    assert html.count(data.raw["plotting-library"]) == 1
    assert "default-src 'none'" in html and "'self'" not in html  # nothing loads, even from the disk


def test_hostile_student_strings_are_escaped(html):
    assert flight.HOSTILE not in html
    assert "alert(1)" in html  # it is shown, as text
    assert html.count("&lt;script&gt;alert(1)&lt;/script&gt;") >= 4  # stdout, stderr, reason, check, message
    assert "alice &amp; &lt;bob&gt;" in html


def test_hidden_scenario_shows_name_pass_fail_and_points_only(html):
    assert "secret-eight" in html
    for secret in (flight.HIDDEN_SECRET_MESSAGE, "a figure-eight kept back", "SECRET-OUTPUT-OF-HIDDEN",
                   "SECRET-ERR", "4.5679", str(flight.HIDDEN_SECRET_METRIC), "b" * 64):
        assert secret not in html, f"hidden scenario detail {secret!r} reached the page"
    doc = parse(html)
    assert not any("0.2000 m" in text for text in doc.texts)  # its threshold
    # plots only for the one public scenario (five figures), none for the hidden one
    plots = [a for t, a in doc.tags if t == "div" and "data-figure" in a]
    assert len(plots) == 5
    assert all(a["data-figure"].startswith("fig-0-") for a in plots)
    assert "0 / 20" in html


def test_hidden_details_stay_out_even_when_visibility_is_missing(results, artifacts):
    r = copy.deepcopy(results)
    del r["scenarios"][1]["visibility"]
    assert flight.HIDDEN_SECRET_MESSAGE not in render_html(r, artifacts)


def test_weakened_isolation_banner_is_the_first_line(html, results, artifacts):
    doc = parse(html)
    body = [i for i, (t, _) in enumerate(doc.tags) if t == "body"][0]
    tag, attrs = doc.tags[body + 1]
    assert tag == "div" and "banner" in attrs.get("class", "")
    assert doc.texts[:2] == ["Warning:", WARNING]  # the first thing a reader sees

    loud = copy.deepcopy(results)
    loud["isolation"]["warning"] = "WARNING: graded with weakened isolation (rlimits)."
    assert parse(render_html(loud, artifacts)).texts[0] == "WARNING: graded with weakened isolation (rlimits)."

    quiet = copy.deepcopy(results)
    quiet["isolation"]["warning"] = None
    assert 'class="banner"' not in render_html(quiet, artifacts)


def test_summary_sentence_and_threshold_verdicts(html, results):
    metrics = results["scenarios"][0]["metrics"]
    assert "1 of 2 scenarios passed: 30 of 50 points." in html
    assert f"{metrics['completion_time_s']:.3f} s" in html
    assert "limit ≤ 5.000 s" in html and "limit ≤ 0.1000 m" in html
    assert "Why points were lost" not in html  # the public scenario passed: its reasons are notes


def test_figures_carry_the_recorded_flight(html, step, artifacts):
    data = page_data.PageData(html)
    path = data.spec("fig-0-path")
    actual = next(t for t in path["data"] if t["name"] == "actual")
    assert actual["type"] == "scatter3d"
    # the whole flight is there: every tick (it is shorter than MAX_FRAMES), in order, each
    # within half a 16-bit step of the recorded position (the packing's drawing error)
    for i, k in enumerate("xyz"):
        drawn = arr(actual[k])
        assert len(drawn) == len(step.time)
        assert np.max(np.abs(drawn - step.pos[:, i])) <= quantum(step.pos[:, i])
    rotors = data.spec("fig-0-rotors")
    lo, hi = artifacts["step"].rotor_speed_limits
    limits = sorted(arr(t["y"])[0] for t in rotors["data"] if "rotor speed" in t["name"])
    assert limits == pytest.approx([lo, hi], rel=1e-12)
    euler = data.spec("fig-0-euler")
    pitch = next(t for t in euler["data"] if t["name"] == "pitch")
    true_pitch = np.degrees(step.euler[:, 1])
    assert np.abs(arr(pitch["y"])).max() == pytest.approx(np.abs(true_pitch).max(), abs=quantum(true_pitch))
    for key in data.raw:
        if not key.startswith("fig-"):
            continue
        for trace in data.spec(key)["data"]:
            limit = MAX_FRAMES if trace["type"] == "scatter3d" else MAX_POINTS
            assert len(arr(trace["x"])) == len(arr(trace["y"])) <= limit


def test_saturated_stretches_shade_the_ticks_a_rotor_was_clamped():
    t = np.arange(10) * 0.5
    sat = np.array([0, 2, 2, 0, 0, 1, 0, 0, 4, 4])
    # each run from its first tick to one tick after its last, where the next command takes over
    assert saturated_stretches(t, sat) == [(0.5, 1.5), (2.5, 3.0), (4.0, 5.0)]
    assert saturated_stretches(t, np.zeros(10)) == []
    # a chattering flight: 2,500 one-tick runs merge into at most 200 bands covering them all
    t = np.arange(5000) * 0.002
    chatter = np.arange(5000) % 2
    bands = saturated_stretches(t, chatter)
    assert 1 <= len(bands) <= 200
    on = t[chatter > 0]
    assert all(any(a <= x < b for a, b in bands) for x in on[::97])


def test_long_flights_are_cut_to_their_envelope():
    rng = np.random.default_rng(7)
    y = rng.normal(size=20_000)
    y[12_345] = 50.0   # a spike plain striding would likely miss
    idx = envelope_indices(y)
    assert len(idx) <= MAX_POINTS
    assert idx[0] == 0 and idx[-1] == len(y) - 1 and np.all(np.diff(idx) > 0)
    assert 12_345 in idx and int(np.argmin(y)) in idx
    assert list(envelope_indices(np.arange(10.0))) == list(range(10))


def test_long_output_is_cut_with_a_visible_marker(results, step):
    noisy = "x" * 30_000 + "THE-END"
    page = render_html(results, {"step": ScenarioArtifacts(step, stdout=noisy)})
    shown = cap_output(noisy)
    assert shown["cut"] == len(noisy) - OUTPUT_CAP_CHARS
    assert f"{shown['cut']} characters cut here" in page
    assert "THE-END" in page and "x" * 20_000 not in page


def test_a_run_that_never_flew_has_no_plots(results):
    failed = copy.deepcopy(results)
    failed["scenarios"][0].update(verdict="import_error", passed=False, points=0.0,
                                  reasons=["controller.py could not be imported: SyntaxError at line 3"])
    page = render_html(failed, {"step": ScenarioArtifacts(None, stderr="SyntaxError: invalid syntax")})
    assert "data-figure" not in page and 'id="plotting-library"' not in page and 'id="report-data"' not in page
    assert "before the first control tick" in page
    assert "controller.py could not be imported" in page and "Why points were lost" in page


def test_rendering_is_deterministic(results, artifacts, html):
    assert render_html(copy.deepcopy(results), artifacts) == html


def test_write_report_replaces_index_html_atomically(tmp_path, results, artifacts, html):
    out = tmp_path / "reports" / "alice"
    path = write_report(out, results, artifacts)
    assert path == out / "index.html"
    assert path.read_text(encoding="utf-8") == html
    path.write_text("old")
    write_report(out, results, artifacts)
    assert path.read_text(encoding="utf-8") == html
    assert sorted(os.listdir(out)) == ["index.html"]  # no temporary file left behind


def test_thresholds_are_matched_to_their_metric_by_the_scenario_format_names(results, artifacts):
    r = copy.deepcopy(results)
    r["scenarios"][0]["thresholds"] = {"max_peak_error_m": 0.001, "max_rms_error_m": 0.5,
                                       "max_mystery_s": 3.0}
    page = render_html(r, artifacts)
    row = re.search(r"<tr class=\"(\w+)\"><td>maximum position error</td>.*?</tr>", page, re.S)
    assert row and row.group(1) == "fail" and "at most 0.0010 m" in row.group(0)
    row = re.search(r"<tr class=\"(\w+)\"><td>RMS position error</td>.*?</tr>", page, re.S)
    assert row and row.group(1) == "pass"
    assert "mystery s" in page  # a threshold on no known metric is still shown
    error_fig = page_data.PageData(page).spec("fig-0-error")
    names = [t["name"] for t in error_fig["data"]]
    assert "largest error limit 0.001 m" in names
    # the RMS limit, ten times the largest error, does not squash the error curve
    assert any(n.startswith("RMS error limit 0.5 m (far above") for n in names)
    assert error_fig["layout"]["yaxis"]["range"][1] < 0.5


def test_a_flight_that_never_came_to_rest_fails_its_time_limit(results, artifacts):
    r = copy.deepcopy(results)
    r["scenarios"][0]["metrics"]["completion_time_s"] = None
    page = render_html(r, artifacts)
    row = re.search(r"<tr class=\"(\w+)\"><td>completion time</td>.*?</tr>", page, re.S)
    assert row and row.group(1) == "fail" and "did not finish" in row.group(0)
    assert re.search(r'<td class="num fail">did not finish<br><span class="limit">limit ≤ 5.000 s', page)


def test_a_diverged_flight_with_non_finite_values_still_renders(results, step):
    broken = copy.deepcopy(step)
    broken.pos[-3:] = np.nan
    broken.vel[-2:] = np.inf
    broken.euler[-1] = -np.inf
    broken.rotor_speeds[-1] = np.nan
    broken.exit_status, broken.message = "diverged", "the simulated state became non-finite at t = 2.410 s"
    page = render_html(results, {"step": ScenarioArtifacts(broken)})
    data = page_data.PageData(page)  # strict JSON: no NaN literal
    figures = {k: data.spec(k) for k in data.raw if k.startswith("fig-")}
    actual = next(t for t in figures["fig-0-path"]["data"] if t["name"] == "actual")
    assert np.isnan(arr(actual["x"])[-1])
    velocity = [t for t in figures["fig-0-posvel"]["data"] if t["name"] == "actual"]
    assert any(np.isnan(arr(t["y"])[-1]) for t in velocity)  # the infinite speed: a gap, too
    error = figures["fig-0-error"]
    assert "flight ended: diverged" in error["layout"]["annotations"][0]["text"]


def test_missing_or_altered_plotting_library_is_a_clear_error(results, artifacts, monkeypatch, tmp_path):
    fake = tmp_path / "plotly-gl3d.min.js"
    fake.write_bytes(b"/* not plotly */")
    cases = [(library.Library("gl3d", library.PINNED_VERSION, fake, library.PINNED_SHA256), "not the pinned"),
             (library.Library("full", "6.0", None, ""), "needs a plotting library")]
    for active, words in cases:
        monkeypatch.setattr(library, "ACTIVE", active)
        library.bundle_bytes.cache_clear()
        library.bundle_payload.cache_clear()
        try:
            with pytest.raises(library.ReportError) as err:
                render_html(results, artifacts)
            assert words in str(err.value) and ("fetch.sh" in str(err.value) or "pip install" in str(err.value))
            if active.path is not None:
                assert str(fake) in str(err.value)
        finally:
            library.bundle_bytes.cache_clear()
            library.bundle_payload.cache_clear()


def test_without_the_fetched_bundle_the_report_draws_with_the_plotly_package(monkeypatch, tmp_path):
    import importlib.metadata
    monkeypatch.setattr(library, "BUNDLE", tmp_path / "not-fetched.js")
    chosen = library._choose()
    assert chosen.flavour == "full" and chosen.path == library._plotly_min_js()
    assert chosen.sha256 == hashlib.sha256(chosen.path.read_bytes()).hexdigest()
    assert chosen.version == importlib.metadata.version("plotly")


def test_a_student_printing_the_library_slot_gets_their_text_back(results, step):
    from grader.report.html import _LIBRARY_SLOT
    page = render_html(results, {"step": ScenarioArtifacts(step, stdout=f"look: {_LIBRARY_SLOT} done")})
    payload = library.bundle_payload()
    assert page.count(payload) == 1
    assert f"look: {_LIBRARY_SLOT} done" in page
    assert page.index(payload) > page.index("look: ")


def test_terminal_colours_and_control_characters_are_cleaned_from_output():
    shown = cap_output("\x1b[31mred\x1b[0m plain\x00nul\r\nnext\tTab")
    assert shown["head"] == "red plain\ufffdnul\nnext\tTab"


# ----- fields of results.json that other parts of the grader may add ---------------------

def test_language_attempt_notes_and_conditions_are_shown_when_present(results, artifacts):
    r = copy.deepcopy(results)
    r.update(language="matlab", attempt=3,
             notes=["circle() was found in trajectories.py", "nanoplus.m sets kp <b>=</b> 12"])
    r["scenarios"][0]["conditions"] = ["wind 2 m/s from the north", "position noise 5 mm"]
    r["scenarios"][1]["conditions"] = ["HIDDEN-CONDITION gusts of 4 m/s"]
    doc = parse(render_html(r, artifacts))
    texts = doc.texts
    header = texts[texts.index("alice & <bob>") + 1:texts.index("Summary")]
    assert "MATLAB (run in GNU Octave)" in header and "attempt 3" in header
    summary = texts[texts.index("Summary"):texts.index("Scenario")]
    assert "circle() was found in trajectories.py" in summary
    assert "nanoplus.m sets kp <b>=</b> 12" in summary  # text, not markup
    section = texts[texts.index("Conditions"):]
    assert section[1:3] == ["wind 2 m/s from the north", "position noise 5 mm"]
    assert not any("HIDDEN-CONDITION" in t for t in texts)  # a hidden world is not described
    assert texts.count("circle() was found in trajectories.py") == 1  # once, in the summary

    # a run's own notes (what nanoplus set differently, graphics calls skipped) in its section
    r["scenarios"][0]["notes"] = ["nanoplus.m sets arm_length = 0.086, but the grader flies its own vehicle"]
    r["scenarios"][1]["notes"] = ["HIDDEN-NOTE figure() did nothing"]
    texts = parse(render_html(r, artifacts)).texts
    run = texts[texts.index("About this run"):]
    assert run[1] == "nanoplus.m sets arm_length = 0.086, but the grader flies its own vehicle"
    assert not any("HIDDEN-NOTE" in t for t in texts)

    r["language"] = "python"
    assert "Python" in parse(render_html(r, artifacts)).texts


def test_without_those_fields_nothing_is_made_up(html):
    doc = parse(html)
    assert not any(t in doc.texts for t in ("Conditions", "About this submission", "About this run"))
    assert 'class="meta"' not in html and "attempt" not in " ".join(doc.texts)
