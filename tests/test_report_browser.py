"""The report in a real headless browser (Debian's chromium): loads without console errors,
every plot is drawn, nothing is fetched from elsewhere, and the screenshots are not blank."""
from __future__ import annotations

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


@contextlib.contextmanager
def headless_page(tmp_path: Path):
    """A page in a fresh headless Chromium that records what went wrong.

    Yields a namespace: page; console_errors and page_errors (the texts); foreign_requests
    (the addresses of anything fetched from elsewhere than the file itself). Anything the
    page's policy refused (an eval, a fetch) counts as a console error.
    """
    from playwright.sync_api import sync_playwright
    seen = SimpleNamespace(console_errors=[], page_errors=[], foreign_requests=[])
    with sync_playwright() as pw:
        # a fresh, empty profile; the driver never downloads a browser: it runs the system one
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
            seen.page = page
            yield seen
        finally:
            context.close()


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


def test_report_in_headless_chromium(report_page, tmp_path):
    _require_browser()
    with headless_page(tmp_path) as seen:
        page = seen.page
        page.goto(report_page.path.as_uri(), wait_until="load")
        page.wait_for_function(
            "document.querySelectorAll('div.plot').length > 0 && "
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
