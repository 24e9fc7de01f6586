"""The monitor page in headless Chromium, served over HTTP by a plain web server on loopback.

A queue graded alice (a public and a hidden scenario) and then received bob and carol, who
wait in the queue: the page lists all three with their state, place in the queue, score,
pass or fail per scenario and attempts, never a hidden scenario's details, and loads with
no error and no request to anywhere else.
"""
from __future__ import annotations

import functools
import http.server
import os
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path


from grader.queue.db import QueueDB
from grader.queue.monitor import alias, render_monitor
from grader.scenarios import load_scenarios
from service_scenarios import write_hover_pair
from test_report_browser import CHROMIUM, LAUNCH_FLAGS, _distinct_colours, _require_browser, decode_png

ROOT = Path(__file__).resolve().parents[1]
SECRET = "SECRET-HIDDEN-DESCRIPTION-4410"


def _setup(tmp_path: Path) -> list:
    write_hover_pair(tmp_path, SECRET)
    (tmp_path / "inbox").mkdir()
    target = tmp_path / "inbox/alice"
    shutil.copytree(ROOT / "submissions/reference", target, ignore=shutil.ignore_patterns("__pycache__"))
    old = time.time() - 60
    for p in [target, *target.rglob("*")]:
        os.utime(p, (old, old))
    done = subprocess.run([sys.executable, "-m", "grader", "queue", "--inbox", str(tmp_path / "inbox"), "--out",
                           str(tmp_path / "out"), "--scenarios", str(tmp_path / "scen/public"),
                           str(tmp_path / "scen/hidden"), "--settle", "0", "--once"],
                          capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    return load_scenarios([tmp_path / "scen/public", tmp_path / "scen/hidden"], include_hidden=True)


def test_the_monitor_page_in_a_browser(tmp_path):
    _require_browser()
    scenarios = _setup(tmp_path)
    db = QueueDB(tmp_path / "out/queue.sqlite")
    for name in ("bob", "carol"):  # received, waiting to be graded
        db.enqueue(name, "ab" * 32, "cd" * 32, new_attempt=True)
    web = tmp_path / "web"
    web.mkdir()
    (web / "index.html").write_text(render_monitor(db, course="MEAM 620 <test>", scenarios=scenarios, tz=None,
                                                   label="alias", refresh_s=60, roster=None, now=time.time()))
    key = db.meta("alias_key")
    db.close()
    page_text = (web / "index.html").read_text()
    assert SECRET not in page_text and "fly_away" not in page_text and "alice" not in page_text
    from playwright.sync_api import sync_playwright

    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(web))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    errors, foreign = [], []
    try:
        with sync_playwright() as pw:
            context = pw.chromium.launch_persistent_context(str(tmp_path / "profile"), executable_path=CHROMIUM,
                                                            headless=True, args=LAUNCH_FLAGS,
                                                            viewport={"width": 1100, "height": 500})
            try:
                page = context.new_page()
                page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
                page.on("pageerror", lambda e: errors.append(str(e)))
                base = f"http://127.0.0.1:{httpd.server_address[1]}/"
                page.on("request", lambda r: None if r.url.startswith(base) else foreign.append(r.url))
                page.goto(base, wait_until="load")
                title = page.title()
                header = page.eval_on_selector_all("#submissions thead th", "els => els.map(e => e.innerText)")
                cells = page.eval_on_selector_all("#submissions tbody tr",
                                                  "rows => rows.map(r => Array.from(r.cells).map(c => c.innerText))")
                shot = page.screenshot(full_page=True)
            finally:
                context.close()
    finally:
        httpd.shutdown()
    assert errors == [] and foreign == []
    assert title == "MEAM 620 <test>: submissions"
    assert header == ["submission", "received", "state", "score", "hover", "hover_hidden (hidden)", "attempts"]
    rows = {r[0]: r for r in cells}
    assert set(rows) == {alias(key, n) for n in ("alice", "bob", "carol")}
    alice, bob, carol = (rows[alias(key, n)] for n in ("alice", "bob", "carol"))
    assert alice[2:] == ["graded", "20 / 20", "pass", "pass", "1"]
    assert bob[2] == "queued, number 1 in the queue" and carol[2] == "queued, number 2 in the queue"
    assert bob[3] == "not graded yet" and bob[-1] == "1"
    img = decode_png(shot)
    assert img.std() > 10 and _distinct_colours(img) > 20
