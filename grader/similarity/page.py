"""similarity.json and the page of the most similar pairs, matching regions side by side."""
from __future__ import annotations

import html
from pathlib import Path

from ..atomic import write_json_atomic, write_text_atomic

_STYLE = """
body{font:14px/1.4 system-ui,sans-serif;margin:2em;color:#222}
table{border-collapse:collapse;margin:1em 0} th,td{border:1px solid #ccc;padding:3px 8px;text-align:left}
.pair{margin:2em 0;border-top:2px solid #888} .sides{display:flex;gap:1em}
.side{flex:1;min-width:0} pre{background:#f7f7f7;padding:6px;overflow-x:auto;font-size:12px}
mark{background:#ffd27a} h3{font-size:13px;margin:.6em 0 .2em}
"""


def _e(text) -> str:
    return html.escape(str(text), quote=True)


def highlighted(raw: str, regions: list) -> str:
    """The file's text, escaped, with each (start, end) region in <mark>."""
    out, at = [], 0
    for start, end in sorted(regions):
        start, end = max(start, at), min(end, len(raw))
        if start >= end:
            continue
        out.append(_e(raw[at:start]) + "<mark>" + _e(raw[start:end]) + "</mark>")
        at = end
    out.append(_e(raw[at:]))
    return "".join(out)


def _side(code, regions: dict) -> str:
    parts = []
    for f in code.files:
        parts.append(f"<h3>{_e(f.path)}</h3><pre>{highlighted(f.raw, regions.get(f.path, []))}</pre>")
    return "".join(parts)


def write_similarity(out_dir: Path, codes: list, pairs: list, *, top: int, boilerplate: list) -> Path:
    """Write OUT/similarity.json (every pair) and OUT/index.html (the ``top`` most similar)."""
    out_dir = Path(out_dir)
    by_name = {c.name: c for c in codes}
    write_json_atomic(out_dir / "similarity.json", {
        "schema_version": 1,
        "boilerplate": [str(b) for b in boilerplate],
        "submissions": [{"name": c.name, "files": [f.path for f in c.files], "problem": c.problem}
                        for c in sorted(codes, key=lambda c: c.name)],
        "pairs": [p.to_dict() for p in pairs],
    })
    rows, sections = [], []
    for n, p in enumerate(pairs[:top], 1):
        rows.append(f'<tr><td>{n}</td><td><a href="#pair-{n}">{_e(p.a)} / {_e(p.b)}</a></td>'
                    f"<td>{p.score:.0%}</td><td>{p.share_a:.0%}</td><td>{p.share_b:.0%}</td></tr>")
        sections.append(f'<section class="pair" id="pair-{n}"><h2>{n}. {_e(p.a)} and {_e(p.b)}: {p.score:.0%}</h2>'
                        f"<p>{p.share_a:.0%} of {_e(p.a)}'s code matches {_e(p.b)}'s; {p.share_b:.0%} of "
                        f"{_e(p.b)}'s matches {_e(p.a)}'s. Matching regions are marked.</p>"
                        f'<div class="sides"><div class="side"><h2>{_e(p.a)}</h2>{_side(by_name[p.a], p.regions_a)}'
                        f'</div><div class="side"><h2>{_e(p.b)}</h2>{_side(by_name[p.b], p.regions_b)}</div></div>'
                        "</section>")
    skipped = [c for c in codes if c.problem]
    notes = "".join(f"<li>{_e(c.name)}: not compared: {_e(c.problem)}</li>" for c in skipped)
    page = ("<!doctype html><html lang=\"en\"><head><meta charset=\"utf-8\">"
            "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'\">"
            f"<title>Code similarity</title><style>{_STYLE}</style></head><body><h1>Code similarity</h1>"
            f"<p>{len(codes) - len(skipped)} submissions compared, {len(pairs)} pairs; the {min(top, len(pairs))} "
            "most similar are shown (all are in similarity.json). The score is the larger of the two shares. "
            "Code of the starter files never counts. A high score is a reason to look, not a verdict.</p>"
            + (f"<ul>{notes}</ul>" if notes else "")
            + "<table><thead><tr><th>#</th><th>pair</th><th>score</th><th>share of the first</th>"
            "<th>share of the second</th></tr></thead><tbody>" + "".join(rows) + "</tbody></table>"
            + "".join(sections) + "</body></html>\n")
    write_text_atomic(out_dir / "index.html", page)
    return out_dir / "index.html"
