"""index.html: the most similar pairs of a class, their most similar files side by side.

Everything a student wrote (names of submissions and files, code, notes) is escaped; the page
runs no script and loads nothing (its Content-Security-Policy forbids both).
"""
from __future__ import annotations

import html
from pathlib import Path

from ..atomic import write_text_atomic
from .compare import Pair
from .run import ClassComparison

FILE_PAIRS_SHOWN = 2  # file pairs shown side by side per submission pair; the rest are listed

_STYLE = """
body{font:14px/1.4 system-ui,sans-serif;margin:2em;color:#222}
table{border-collapse:collapse;margin:1em 0} th,td{border:1px solid #ccc;padding:3px 8px;text-align:left}
.pair{margin:2em 0;border-top:2px solid #888} .sides{display:flex;gap:1em}
.side{flex:1;min-width:0} pre{background:#f7f7f7;padding:6px;overflow-x:auto;font-size:12px}
mark{background:#ffd27a} .template{color:#999} .files{color:#555}
h3{font-size:14px;margin:1em 0 .2em} h4{font-size:13px;margin:.4em 0 .2em}
"""


def _e(text) -> str:
    return html.escape(str(text), quote=True)


def highlighted(raw: str, regions: list, template: list = ()) -> str:
    """The file's text, escaped: each (start, end) character region of ``regions`` (matching
    code) in <mark>, each of ``template`` (template code) in <span class="template">."""
    tagged = sorted([(start, end, "mark", "mark") for start, end in regions]
                    + [(start, end, 'span class="template"', "span") for start, end in template])
    out, at = [], 0
    for start, end, opening, closing in tagged:
        start, end = max(start, at), min(end, len(raw))
        if start >= end:
            continue
        out.append(f"{_e(raw[at:start])}<{opening}>{_e(raw[start:end])}</{closing}>")
        at = end
    out.append(_e(raw[at:]))
    return "".join(out)


def _files_cell(p: Pair) -> str:
    if not p.files:
        return "no file shares code"
    best = p.files[0]
    return f"{_e(best.path_a)} / {_e(best.path_b)}"


def _file_pair(p: Pair, fp, files: dict) -> str:
    c = fp.comparison
    side = []
    for name, path, match in ((p.a, fp.path_a, c.a), (p.b, fp.path_b, c.b)):
        code = files[name, path]
        side.append(f'<div class="side"><h4>{_e(name)}: {_e(path)} ({match.share:.0%} of its own code '
                    f"matches)</h4><pre>{highlighted(code.text, match.regions.get(path, []), code.template_spans())}"
                    "</pre></div>")
    return (f"<h3>{_e(p.a)}/{_e(fp.path_a)} and {_e(p.b)}/{_e(fp.path_b)}: {c.score:.0%}</h3>"
            f'<div class="sides">{"".join(side)}</div>')


def _section(n: int, p: Pair, files: dict) -> str:
    shown = "".join(_file_pair(p, fp, files) for fp in p.files[:FILE_PAIRS_SHOWN])
    more = "".join(f"<li>{_e(fp.path_a)} / {_e(fp.path_b)}: {fp.comparison.score:.0%}</li>"
                   for fp in p.files[FILE_PAIRS_SHOWN:])
    w = p.whole
    return (f'<section class="pair" id="pair-{n}"><h2>{n}. {_e(p.a)} and {_e(p.b)}: {p.score:.0%}</h2>'
            "<p>Most similar files first: matching code is marked, template code is grey. "
            f"Whole submissions: {w.score:.0%} ({w.a.share:.0%} of {_e(p.a)}'s code matches {_e(p.b)}'s; "
            f"{w.b.share:.0%} of {_e(p.b)}'s matches {_e(p.a)}'s).</p>" + (shown or "<p>No file shares code.</p>")
            + (f'<p class="files">Other files that share code:</p><ul class="files">{more}</ul>' if more else "")
            + "</section>")


def _notes(result: ClassComparison) -> str:
    items = [f"{_e(c.name)}: not compared: {_e(c.problem)}" for c in result.codes if c.problem]
    items += [f"{_e(c.name)}: {_e(note)}" for c in result.codes for note in c.notes]
    items += [f"starter: {_e(note)}" for note in result.starter_notes]
    return f"<ul>{''.join(f'<li>{i}</li>' for i in items)}</ul>" if items else ""


def write_page(out_dir: Path, result: ClassComparison, *, top: int) -> Path:
    """Write OUT/index.html with the ``top`` most similar pairs; outputs its path."""
    files = {(c.name, f.path): f for c in result.codes for f in c.files}
    pairs = result.pairs
    compared = sum(1 for c in result.codes if c.problem is None)
    rows = "".join(f'<tr><td>{n}</td><td><a href="#pair-{n}">{_e(p.a)} / {_e(p.b)}</a></td>'
                   f"<td>{_files_cell(p)}</td><td>{p.score:.0%}</td><td>{p.whole.score:.0%}</td></tr>"
                   for n, p in enumerate(pairs[:top], 1))
    starter = ", ".join(_e(s) for s in result.starter) or "none"
    page = ("<!doctype html><html lang=\"en\"><head><meta charset=\"utf-8\">"
            "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'\">"
            f"<title>Code similarity</title><style>{_STYLE}</style></head><body><h1>Code similarity</h1>"
            f"<p>{compared} submissions compared, {len(pairs)} pairs; the {min(top, len(pairs))} most similar "
            "are shown (all are in similarity.json). Every file is compared with every file of the other "
            "submission, whatever their names; a pair ranks by its most similar files, and the score is the "
            "larger of the two files' shares of their own code that match. The whole-submission score is the "
            "same over all of the two submissions' files. Comments and layout are dropped and names, numbers "
            "and strings count only as their kind, so renamed variables, new gains and new comments still "
            f"match. Template code never counts: the starter "
            f"({starter}), and code found in more than {result.common_limit} submissions. "
            "A high score is a reason to look, not a verdict.</p>" + _notes(result)
            + "<table><thead><tr><th>#</th><th>pair</th><th>most similar files</th><th>files</th>"
            "<th>whole submissions</th></tr></thead><tbody>" + rows + "</tbody></table>"
            + "".join(_section(n, p, files) for n, p in enumerate(pairs[:top], 1)) + "</body></html>\n")
    path = Path(out_dir) / "index.html"
    write_text_atomic(path, page)
    return path
