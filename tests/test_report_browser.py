"""The report in a real headless browser (Debian's chromium): loads without console errors,
every plot is drawn, nothing is fetched from elsewhere, and the screenshots are not blank."""
from __future__ import annotations

import base64
import contextlib
import importlib.util
import os
import shutil
import struct
import zlib
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from grader.report import ScenarioArtifacts, write_report

CHROMIUM = "/usr/bin/chromium"
# Share of the 3D scene's pixels (below the title and legend band) in the flown path's blue:
# about 0.0008 for the test's flight, 0 with the path's coordinates blanked.
PATH_SHARE = 0.0003
LEGEND_BAND_PX = 90  # the figure's top margin: title and legend
LAUNCH_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                "--disable-background-networking", "--disable-component-update", "--disable-sync"]


def _require_browser():
    """Skip only off CI and only when the browser or its driver is absent; in CI it must run."""
    have_chromium = os.path.exists(CHROMIUM) or shutil.which("chromium") is not None
    have_driver = importlib.util.find_spec("playwright") is not None
    if os.environ.get("CI"):
        return
    if not have_chromium:
        pytest.skip("chromium is not installed (apt-get install -y chromium); CI runs this test")
    if not have_driver:
        pytest.skip("the playwright package is not installed (pip install -e '.[test]'); CI runs this test")


def _load_flight_module():
    path = Path(__file__).parent / "fixtures" / "report" / "flight.py"
    spec = importlib.util.spec_from_file_location("report_flight_fixture", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


# ----- a small PNG reader (8-bit RGB/RGBA, not interlaced: what chromium writes) -----------
def _paeth_row(line: bytearray, prev: bytes, bpp: int) -> None:
    for i in range(len(line)):
        a = line[i - bpp] if i >= bpp else 0
        b = prev[i]
        c = prev[i - bpp] if i >= bpp else 0
        p = a + b - c
        pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
        line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 0xFF


def _average_row(line: bytearray, prev: bytes, bpp: int) -> None:
    for i in range(len(line)):
        a = line[i - bpp] if i >= bpp else 0
        line[i] = (line[i] + ((a + prev[i]) >> 1)) & 0xFF


def decode_png(data: bytes) -> np.ndarray:
    """Pixels (H, W, 3) uint8 of a PNG file's bytes."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, header = 8, [], None
    while pos < len(data):
        (n,) = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
    width, height, depth, colour, _, _, interlace = header
    assert depth == 8 and colour in (2, 6) and interlace == 0, f"unsupported PNG {header}"
    bpp = 3 if colour == 2 else 4
    stride = width * bpp
    raw = np.frombuffer(zlib.decompress(b"".join(idat)), dtype=np.uint8).reshape(height, stride + 1)
    out = np.zeros((height, stride), dtype=np.uint8)
    prev = np.zeros(stride, dtype=np.uint8)
    for y in range(height):
        kind, line = raw[y, 0], raw[y, 1:]
        if kind == 0:
            row = line.copy()
        elif kind == 1:   # Sub: a running sum per channel, modulo 256
            row = np.cumsum(line.reshape(width, bpp), axis=0, dtype=np.uint8).reshape(stride)
        elif kind == 2:   # Up
            row = line + prev
        else:
            buf = bytearray(line.tobytes())
            (_average_row if kind == 3 else _paeth_row)(buf, prev.tobytes(), bpp)
            row = np.frombuffer(bytes(buf), dtype=np.uint8)
        out[y] = row
        prev = row
    return out.reshape(height, width, bpp)[:, :, :3]


def test_png_reader_against_a_known_image():
    """Four rows, one per filter type the reader decodes by hand, of a known 3x4 image."""
    pixels = np.arange(4 * 3 * 3, dtype=np.uint8).reshape(4, 3, 3) * 7
    rows, prev = [], np.zeros(9, dtype=np.int32)
    for y, kind in enumerate((1, 2, 3, 4)):
        cur = pixels[y].reshape(9).astype(np.int32)
        left = np.concatenate(([0, 0, 0], cur[:-3]))
        upleft = np.concatenate(([0, 0, 0], prev[:-3]))
        if kind == 1:
            pred = left
        elif kind == 2:
            pred = prev
        elif kind == 3:
            pred = (left + prev) // 2
        else:
            p = left + prev - upleft
            pa, pb, pc = abs(p - left), abs(p - prev), abs(p - upleft)
            pred = np.where((pa <= pb) & (pa <= pc), left, np.where(pb <= pc, prev, upleft))
        rows.append(bytes([kind]) + ((cur - pred) % 256).astype(np.uint8).tobytes())
        prev = cur

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 3, 4, 8, 2, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(b"".join(rows))) + chunk(b"IEND", b""))
    assert np.array_equal(decode_png(png), pixels)


def _colour_share(img: np.ndarray, hex_colour: str, tol: int = 40) -> float:
    rgb = np.array([int(hex_colour[i:i + 2], 16) for i in (1, 3, 5)])
    return float(np.mean(np.all(np.abs(img.astype(int) - rgb) <= tol, axis=2)))


def _distinct_colours(img: np.ndarray) -> int:
    packed = (img[:, :, 0].astype(np.uint32) << 16) | (img[:, :, 1].astype(np.uint32) << 8) | img[:, :, 2]
    return len(np.unique(packed))


@pytest.fixture(scope="module")
def report_page(tmp_path_factory):
    flight = _load_flight_module()
    result = flight.fly_step()
    results = flight.results_for(result, warning="Isolation is weakened: the sandbox ran without bubblewrap.")
    failed = dict(results["scenarios"][0], name="no-flight", verdict="import_error", passed=False, points=0.0,
                  reasons=["controller.py raised ImportError: no module named 'scipy.fancy'"])
    results["scenarios"].insert(1, failed)
    artifacts = {"step": ScenarioArtifacts(result, stdout="hello <b>not bold</b>\n" * 30,
                                           samples=flight.step_samples()),
                 "no-flight": ScenarioArtifacts(None, stderr="ImportError: no module named 'scipy.fancy'")}
    out = tmp_path_factory.mktemp("report")
    page = write_report(out, results, artifacts)
    return SimpleNamespace(path=page, flight_s=float(result.time[-1]))


@contextlib.contextmanager
def chromium(tmp_path):
    """A page of the system's Chromium, in a fresh empty profile, recording what went wrong:
    console errors (with anything the page's policy refused), page errors, and requests to
    anything but the local file system."""
    _require_browser()
    from playwright.sync_api import sync_playwright

    seen = SimpleNamespace(console_errors=[], page_errors=[], foreign_requests=[])
    with sync_playwright() as pw:
        # the driver never downloads a browser: it runs the system one
        context = pw.chromium.launch_persistent_context(
            str(tmp_path / "profile"), executable_path=CHROMIUM, headless=True, args=LAUNCH_FLAGS,
            viewport={"width": 1280, "height": 900})
        try:
            page = context.new_page()
            page.add_init_script("document.addEventListener('securitypolicyviolation', e => "
                                 "console.error('refused by the page policy: ' + e.violatedDirective + ' ' + e.blockedURI))")
            page.on("console", lambda m: seen.console_errors.append(m.text) if m.type == "error" else None)
            page.on("pageerror", lambda e: seen.page_errors.append(str(e)))
            page.on("request", lambda r: None if r.url.startswith(("file:", "data:", "blob:", "about:"))
                    else seen.foreign_requests.append(r.url))
            yield page, seen
        finally:
            context.close()


def test_report_in_headless_chromium(report_page, tmp_path):
    with chromium(tmp_path) as (page, seen):
        page.goto(report_page.path.as_uri(), wait_until="load")
        page.wait_for_function(
            "() => document.querySelectorAll('div.plot').length > 0 && "
            "Array.from(document.querySelectorAll('div.plot')).every(d => d.classList.contains('js-plotly-plot'))",
            timeout=30_000)
        page.wait_for_timeout(500)  # let WebGL finish its first frame
        drawn = page.evaluate("""Array.from(document.querySelectorAll('div.plot')).map(d => ({
            kind: d.className, lines: d.querySelectorAll('.scatterlayer path.js-line').length,
            canvas: Array.from(d.querySelectorAll('canvas')).filter(c => c.width > 0 && c.height > 0).length}))""")
        # the typed arrays were decoded: the time axis spans the recorded flight
        time_range = page.evaluate("document.querySelector('div.plot-posvel')._fullLayout.xaxis.range")
        z_range = page.evaluate("document.querySelector('div.plot-path')._fullLayout.scene.zaxis.range")
        banner_first = page.evaluate(
            "document.body.firstElementChild.classList.contains('banner') && "
            "document.body.innerText.trimStart().startsWith('Warning:')")
        top_png = page.screenshot()  # before the element shots scroll the page
        # WebGL draws on a later frame; on a busy machine give it a few seconds
        for _ in range(10):
            path_png = page.locator("div.plot-path").screenshot()
            if _colour_share(decode_png(path_png)[LEGEND_BAND_PX:], "#1f5fbf") > PATH_SHARE:
                break
            page.wait_for_timeout(500)
        posvel_png = page.locator("div.plot-posvel").screenshot()
        page.screenshot(path=str(tmp_path / "report.png"), full_page=True)
        # a full-page shot resizes the viewport, and plotly re-lays out: each figure must
        # still fill its own box, neither cut nor spilling over the next one
        fits = page.evaluate("""Array.from(document.querySelectorAll('div.plot')).map(d =>
            [d.className, Math.round(d.querySelector('.main-svg').getBoundingClientRect().height),
             d.clientHeight, parseInt(d.style.height)])""")
        # a reader hovers and drags (rotating the 3D path): no error then either
        for selector in ("div.plot-path", "div.plot-posvel", "div.plot-rotors"):
            plot = page.locator(selector)
            plot.scroll_into_view_if_needed()
            box = plot.bounding_box()
            for share in (0.3, 0.5, 0.7):
                page.mouse.move(box["x"] + box["width"] * share, box["y"] + box["height"] * 0.5)
            page.mouse.down()
            page.mouse.move(box["x"] + box["width"] * 0.6, box["y"] + box["height"] * 0.4, steps=5)
            page.mouse.up()
        page.wait_for_timeout(300)

    assert seen.console_errors == [] and seen.page_errors == [], (seen.console_errors, seen.page_errors)
    assert seen.foreign_requests == [], f"the page tried to fetch {seen.foreign_requests}"
    assert banner_first
    assert len(drawn) == 5, drawn  # five figures for the one scenario that flew
    for plot in drawn:
        if "plot-path" in plot["kind"]:
            assert plot["canvas"] >= 1, plot
        else:
            assert plot["lines"] >= 2, plot  # at least a measured line and its reference or limit

    assert time_range == pytest.approx([0.0, report_page.flight_s], abs=0.01)
    assert z_range[0] <= 0.0 and z_range[1] >= 0.5  # the step climbs from 0 to 0.5 m
    for kind, figure_height, box_height, wanted in fits:
        assert abs(figure_height - wanted) <= 2 and abs(box_height - wanted) <= 2, (kind, figure_height, box_height)

    path_img, posvel_img, top_img = decode_png(path_png), decode_png(posvel_png), decode_png(top_png)
    for img in (path_img, posvel_img, top_img):
        assert img.std() > 10 and _distinct_colours(img) > 50, "a blank-looking screenshot"
    # the WebGL canvas really drew the flown path, and the 2D plots both lines
    assert _colour_share(path_img[LEGEND_BAND_PX:], "#1f5fbf") > PATH_SHARE
    assert _colour_share(posvel_img, "#1f5fbf") > 0.002 and _colour_share(posvel_img, "#e07b00") > 0.002
    # the top of the page shows the red banner and the pass/fail colours
    assert _colour_share(top_img, "#8a1c1c", tol=12) > 0.01
    assert _colour_share(top_img, "#2e7d32", tol=12) > 0.0005 and _colour_share(top_img, "#c62828", tol=12) > 0.0005


# ----- the replay ------------------------------------------------------------------------
# How far the drawn body may be from the recorded position at the time the page shows:
# the page prints the time to the millisecond (0.5 ms at under 1 m/s) and draws from 16-bit
# positions (under 0.01 mm here); a pixel of this 3D view is about 2 mm.
DRAWING_TOLERANCE_M = 0.003

_DRAWN = """() => {
  const view = document.querySelector('.replay-view'), gd = view.querySelector('div.plot');
  const role = r => gd.data.find(t => t.meta === r);
  const centre = role('body-centre'), arms = role('body-arms'), discs = role('body-rotors');
  return {time: view.querySelector('.replay-time').textContent,
          error: view.querySelector('.replay-error').textContent,
          centre: [centre.x[0], centre.y[0], centre.z[0]],
          arms: [0, 1, 3, 4].map(i => [arms.x[i], arms.y[i], arms.z[i]]),
          colours: Array.from(discs.line.color).filter((_, i) => i % 22 === 0),
          trail: role('trail-actual').x.length,
          playing: view.querySelector('.replay-play').textContent,
          cursors: Array.from(document.querySelectorAll('.replay-cursor')).map(c =>
              [c.getAttribute('data-time'), parseFloat(c.style.left), c.style.display])};
}"""


@pytest.fixture(scope="module")
def replay_page(tmp_path_factory):
    flight = _load_flight_module()
    result = flight.fly_step()
    results = flight.results_for(result)
    out = tmp_path_factory.mktemp("replay")
    page = write_report(out, results, {"step": ScenarioArtifacts(result, samples=flight.step_samples())})
    return SimpleNamespace(path=page, result=result)


def _at(result, t: float) -> np.ndarray:
    return np.array([np.interp(t, result.time, result.pos[:, i]) for i in range(3)])


def test_replay_plays_draws_the_body_where_the_flight_was_and_scrubs_to_the_final_error(replay_page, tmp_path):
    flight = replay_page.result
    end = float(flight.time[-1])
    with chromium(tmp_path) as (page, seen):
        page.goto(replay_page.path.as_uri(), wait_until="load")
        page.wait_for_function("() => document.documentElement.getAttribute('data-report') === 'drawn'", timeout=30_000)
        opened = page.evaluate(_DRAWN)
        # half speed: the flight (2.4 s) lasts long enough in the browser to catch it in flight
        page.locator(".replay-speed").select_option("0.5")
        page.locator(".replay-play").click()
        page.wait_for_function("() => parseFloat(document.querySelector('.replay-time').textContent) > 0.4",
                               timeout=20_000)
        playing = page.evaluate(_DRAWN)   # the page draws a frame and its readout together
        page.keyboard.press("Enter")      # the button has the focus: pause at once
        paused = page.evaluate(_DRAWN)
        page.wait_for_timeout(400)
        still = page.evaluate(_DRAWN)

        # a quarter of real speed: the shown time advances a quarter as fast as the clock
        page.locator(".replay-speed").select_option("0.25")
        rate = page.evaluate("""() => new Promise(done => {
            const shown = () => parseFloat(document.querySelector('.replay-time').textContent);
            document.querySelector('.replay-play').click();
            const t0 = performance.now(), s0 = shown();
            setTimeout(() => { const r = (shown() - s0) / ((performance.now() - t0) / 1000);
                               document.querySelector('.replay-play').click(); done(r); }, 1200);
        })""")

        # scrub: press on the slider's far end and drag to it, as a reader would
        slider = page.locator(".replay-slider")
        slider.scroll_into_view_if_needed()
        box = slider.bounding_box()
        page.mouse.move(box["x"] + box["width"] * 0.3, box["y"] + box["height"] / 2)
        page.mouse.down()
        page.mouse.move(box["x"] + box["width"] - 1, box["y"] + box["height"] / 2, steps=8)
        page.mouse.up()
        page.wait_for_timeout(300)
        scrubbed = page.evaluate(_DRAWN)
        page.keyboard.press("ArrowLeft")      # the slider has the focus: one frame back
        stepped = page.evaluate(_DRAWN)
        # a mark on the slider takes the replay to its moment: the largest error
        page.locator(".replay-mark.info").click()
        page.wait_for_timeout(300)
        marked = page.evaluate(_DRAWN)

    assert seen.console_errors == [] and seen.page_errors == [], (seen.console_errors, seen.page_errors)
    # it opens at the end of the flight, as the course's simulator window did
    assert float(opened["time"].split()[0]) == pytest.approx(end, abs=5e-4)
    assert opened["trail"] == len(flight.time)

    t = float(playing["time"].split()[0])
    assert 0.4 < t < end and playing["playing"].endswith("Pause")
    moved = np.linalg.norm(np.array(playing["centre"]) - np.array(opened["centre"]))
    assert moved > 0.05, "the body did not move"
    assert np.linalg.norm(np.array(playing["centre"]) - _at(flight, t)) < DRAWING_TOLERANCE_M
    # the body frame: rotors 1 and 3, 2 and 4 two arm lengths apart (drawn at real size here)
    r1, r3, r2, r4 = map(np.array, playing["arms"])
    assert np.linalg.norm(r1 - r3) == pytest.approx(2 * 0.085, rel=1e-3)
    assert np.linalg.norm(r2 - r4) == pytest.approx(2 * 0.085, rel=1e-3)
    assert np.allclose((r1 + r3) / 2, playing["centre"], atol=1e-9)
    k = int(np.argmin(np.abs(flight.time - t)))
    assert np.allclose(playing["colours"], flight.rotor_speeds[k], atol=0.5)  # discs coloured by speed
    # the trails grow with time; the cursor on every time plot is at the shown time
    assert 0 < playing["trail"] < len(flight.time)
    assert all(abs(float(c[0]) - t) < 5e-4 for c in playing["cursors"]) and len(playing["cursors"]) >= 9

    assert paused["playing"].endswith("Play") and still["time"] == paused["time"]
    assert float(paused["time"].split()[0]) < end  # paused by the reader, not by the end
    assert 0.12 < rate < 0.4, f"at 0.25x the replay ran at {rate:.2f} s of flight per second"

    final = float(np.linalg.norm(flight.pos[-1] - flight.desired_pos[-1]))
    assert float(scrubbed["time"].split()[0]) == pytest.approx(end, abs=5e-4)
    assert scrubbed["error"] == f"{final:.4f} m"
    assert np.linalg.norm(np.array(scrubbed["centre"]) - flight.pos[-1]) < DRAWING_TOLERANCE_M
    assert float(stepped["time"].split()[0]) == pytest.approx(flight.time[-2], abs=5e-4)
    cursor_left = [c[1] for c in scrubbed["cursors"]]
    assert all(b > a for a, b in zip([c[1] for c in playing["cursors"]], cursor_left))  # the cursors moved on
    worst = float(flight.time[np.argmax(np.linalg.norm(flight.pos - flight.desired_pos, axis=1))])
    assert float(marked["time"].split()[0]) == pytest.approx(worst, abs=5e-4)


# ----- the shared library of a class, and a report taken away from it ------------------------

def test_a_class_report_draws_from_the_shared_file_and_a_copy_alone_says_what_it_needs(replay_page, tmp_path):
    from grader.report import SHARED_FILE, shared, write_shared_library
    flight = _load_flight_module()
    results = flight.results_for(replay_page.result)
    artifacts = {"step": ScenarioArtifacts(replay_page.result)}
    out = tmp_path / "class"
    write_shared_library(out)
    report = write_report(out / "alice", results, artifacts, library=shared(".."))
    alone = tmp_path / "mail" / "alice"
    alone.mkdir(parents=True)
    (alone / "index.html").write_bytes(report.read_bytes())
    wrong = tmp_path / "wrong"
    (wrong / "alice").mkdir(parents=True)
    (wrong / "alice" / "index.html").write_bytes(report.read_bytes())
    # a file of that name holding something else (another version, a damaged copy)
    other = base64.b64encode(zlib.compress(b"window.Plotly = {};")).decode()
    (wrong / SHARED_FILE).write_text(f'(self.quadgraderLibrary = self.quadgraderLibrary || {{}})["{SHARED_FILE}"] = "{other}";')

    def state(page):
        page.wait_for_function("() => document.documentElement.getAttribute('data-report')", timeout=30_000)
        return page.evaluate("""() => ({state: document.documentElement.getAttribute('data-report'),
            message: (document.querySelector('p.plot-message.js') || {}).textContent || '',
            visible: !!document.querySelector('p.plot-message.js') &&
                     document.querySelector('p.plot-message.js').getBoundingClientRect().height > 0,
            plots: document.querySelectorAll('div.js-plotly-plot').length})""")

    with chromium(tmp_path) as (page, seen):
        page.goto(report.as_uri(), wait_until="load")
        in_class = state(page)
        errors_in_class = list(seen.console_errors) + list(seen.page_errors)
        page.goto((alone / "index.html").as_uri(), wait_until="load")
        copied = state(page)
        (alone / SHARED_FILE).write_bytes((out / SHARED_FILE).read_bytes())  # the reader follows the message
        page.reload(wait_until="load")
        beside = state(page)
        page.goto((wrong / "alice" / "index.html").as_uri(), wait_until="load")
        altered = state(page)

    assert in_class == {"state": "drawn", "message": "", "visible": False, "plots": 5}
    assert errors_in_class == [], errors_in_class  # the policy lets the page load that file, and only that
    assert copied["state"] == "failed" and copied["plots"] == 0 and copied["visible"]
    assert SHARED_FILE in copied["message"] and "beside this index.html" in copied["message"]
    assert beside["state"] == "drawn" and beside["plots"] == 5
    assert altered["state"] == "failed" and "is not the plotting library this report was made with" in altered["message"]


def test_without_the_fetched_bundle_the_report_draws_with_the_plotly_packages_library(monkeypatch, tmp_path):
    """An install without npm has no gl3d bundle: the page carries the plotly package's whole
    plotly.min.js instead and must draw the same figures, replay included."""
    from grader.report import library
    monkeypatch.setattr(library, "BUNDLE", tmp_path / "not-fetched.js")
    monkeypatch.setattr(library, "ACTIVE", library._choose())
    library.bundle_bytes.cache_clear()
    library.bundle_payload.cache_clear()
    try:
        flight = _load_flight_module()
        result = flight.fly_step()
        page_path = write_report(tmp_path / "out", flight.results_for(result),
                                 {"step": ScenarioArtifacts(result, samples=flight.step_samples())})
        assert "plotly.js (full) v" in page_path.read_text()
        with chromium(tmp_path) as (page, seen):
            page.goto(page_path.as_uri(), wait_until="load")
            page.wait_for_function(
                "() => document.querySelectorAll('div.plot').length > 0 && Array.from("
                "document.querySelectorAll('div.plot')).every(d => d.classList.contains('js-plotly-plot'))",
                timeout=30_000)
            lines = page.evaluate("document.querySelectorAll('div.plot-posvel .scatterlayer path.js-line').length")
    finally:
        library.bundle_bytes.cache_clear()
        library.bundle_payload.cache_clear()
    assert seen.console_errors == [] and seen.page_errors == [], (seen.console_errors, seen.page_errors)
    assert lines >= 2
