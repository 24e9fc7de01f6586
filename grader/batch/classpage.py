"""The class page, OUT/index.html: every student on one self-contained, offline page.

Sections: a sortable table of students with per-scenario points (click a header to
sort; a few lines of inline JS), a histogram of total scores, per-scenario pass rates and
per-scenario completion-time distributions. Charts are small inline SVGs; no external
files, fonts or scripts. The page holds no timestamps, so equal results give equal bytes.
"""
from __future__ import annotations

import html
import statistics

from .gradebook import scenario_names

_STYLE = """
body{font:14px/1.4 system-ui,sans-serif;margin:2em;color:#222}
table{border-collapse:collapse;margin:1em 0}
th,td{border:1px solid #ccc;padding:3px 8px;text-align:right}
th{background:#f0f0f0;cursor:pointer;user-select:none}
td.name,th.name{text-align:left}
td.ok{background:#e3f5e3} td.bad{background:#fbe3e3} td.grader{background:#fff4d0}
svg text{font:11px system-ui,sans-serif}
"""

# Sort the table by the clicked column: numbers numerically, text alphabetically;
# a second click on the same column reverses the order.
_SORT_JS = """
document.querySelectorAll('table.sortable th').forEach(function(th, col){
  th.addEventListener('click', function(){
    var body = th.closest('table').tBodies[0], rows = Array.from(body.rows);
    var dir = th.dataset.dir === 'asc' ? -1 : 1; th.dataset.dir = dir === 1 ? 'asc' : 'desc';
    rows.sort(function(a, b){
      var x = a.cells[col].dataset.sort, y = b.cells[col].dataset.sort;
      var nx = parseFloat(x), ny = parseFloat(y);
      if (!isNaN(nx) && !isNaN(ny)) return dir * (nx - ny);
      if (isNaN(nx) !== isNaN(ny)) return isNaN(nx) ? 1 : -1;
      return dir * x.localeCompare(y);
    });
    rows.forEach(function(r){ body.appendChild(r); });
  });
});
"""


def _e(value) -> str:
    return html.escape(str(value), quote=True)


def _num(value) -> str:
    return "" if value is None else f"{value:.4g}"


def score_histogram(scores: list[float], max_score: float, bins: int = 10) -> list[int]:
    """Counts of scores per equal-width bin over [0, max_score]; the top bin includes max_score.

    Inputs: scores, points; max_score, points (> 0); bins, how many.
    Outputs: a list of ``bins`` counts summing to len(scores).
    """
    counts = [0] * bins
    for score in scores:
        share = 0.0 if max_score <= 0 else min(max(score / max_score, 0.0), 1.0)
        counts[min(int(share * bins), bins - 1)] += 1
    return counts


def _bar_chart(counts: list[int], labels: list[str], title: str) -> str:
    width, height, pad = 40 * len(counts) + 40, 160, 24
    top = max(counts) if counts and max(counts) else 1
    parts = [f'<svg role="img" aria-label="{_e(title)}" width="{width}" height="{height + 2 * pad}">']
    for i, (count, label) in enumerate(zip(counts, labels)):
        bar = height * count / top
        x = 30 + 40 * i
        parts.append(f'<rect x="{x}" y="{pad + height - bar:.1f}" width="34" height="{bar:.1f}" fill="#4a7fb5">'
                     f'<title>{_e(label)}: {count}</title></rect>')
        parts.append(f'<text x="{x + 17}" y="{pad + height - bar - 3:.1f}" text-anchor="middle">{count}</text>')
        parts.append(f'<text x="{x + 17}" y="{pad + height + 14}" text-anchor="middle">{_e(label)}</text>')
    parts.append("</svg>")
    return "".join(parts)


def _strip_plot(times: list[float], limit: float | None) -> str:
    """Completion times as ticks on an axis, with the median and the threshold marked."""
    width, height, left = 420, 40, 10
    high = max(times + ([limit] if limit else [])) if times else 1.0
    high = high * 1.05 or 1.0
    x = lambda v: left + (width - 2 * left) * v / high  # noqa: E731
    parts = [f'<svg width="{width}" height="{height + 16}"><line x1="{left}" y1="{height / 2}" '
             f'x2="{width - left}" y2="{height / 2}" stroke="#999"/>']
    for value in times:
        parts.append(f'<line x1="{x(value):.1f}" y1="8" x2="{x(value):.1f}" y2="{height - 8}" '
                     f'stroke="#4a7fb5" stroke-opacity="0.6"/>')
    if times:
        median = statistics.median(times)
        parts.append(f'<circle cx="{x(median):.1f}" cy="{height / 2}" r="4" fill="#c33">'
                     f'<title>median {median:.3f} s</title></circle>')
    if limit:
        parts.append(f'<line x1="{x(limit):.1f}" y1="2" x2="{x(limit):.1f}" y2="{height - 2}" '
                     f'stroke="#c33" stroke-dasharray="3,2"/><text x="{x(limit):.1f}" y="{height + 12}" '
                     f'text-anchor="middle">limit {limit:g} s</text>')
    parts.append(f'<text x="{left}" y="{height + 12}">0 s</text></svg>')
    return "".join(parts)


def _cell_class(verdict: str | None) -> str:
    return "ok" if verdict == "ok" else ("grader" if verdict == "ungradable" else "bad")


def class_page(results: list[dict], title: str = "Class results", *, links: dict | None = None,
               attempts: dict | None = None) -> str:
    """Render OUT/index.html.

    Inputs: results, results dicts (schema_version 1), one per student, each with its
    report at ``<submission>/index.html`` beside the page unless links (submission ->
    relative URL of its report) says otherwise; attempts, for the queue's history:
    submission -> how many attempts it has (an "attempt" column shows "2 of 3").
    Outputs: the page's HTML text.
    """
    names = scenario_names(results)
    ordered = sorted(results, key=lambda r: r["submission"])
    graded = [r for r in ordered if r.get("verdict") != "ungradable" and r.get("score") is not None]
    max_score = max((r.get("max_score") or 0.0 for r in graded), default=0.0)
    out = [f'<!doctype html><html lang="en"><head><meta charset="utf-8"><title>{_e(title)}</title>'
           f"<style>{_STYLE}</style></head><body><h1>{_e(title)}</h1>"]
    scores = [r["score"] for r in graded]
    summary = f"{len(ordered)} submissions, {len(graded)} graded"
    if scores:
        summary += (f"; total score: mean {statistics.fmean(scores):.2f}, median "
                    f"{statistics.median(scores):.2f}, min {min(scores):.2f}, max {max(scores):.2f} "
                    f"of {max_score:g}; {sum(1 for r in graded if r.get('passed'))} passed everything")
    ungradable = len(ordered) - len(graded)
    if ungradable:
        summary += f"; {ungradable} could not be graded (the grader's failure, shown in yellow)"
    out.append(f"<p>{_e(summary)}.</p>")

    out.append('<h2>Students</h2><table class="sortable" id="students"><thead><tr>'
               '<th class="name">student</th><th>total</th>'
               + ("<th>attempt</th>" if attempts is not None else "")
               + "".join(f"<th>{_e(n)}</th>" for n in names) + "</tr></thead><tbody>")
    for result in ordered:
        name = result["submission"]
        score = result.get("score")
        bad = result.get("verdict") == "ungradable"
        href = (links or {}).get(name, f"{name}/index.html")
        readme = (f' <a class="readme" href="{_e(href)}#readme" title="the student\'s README">README</a>'
                  if result.get("readme") else "")
        row = [f'<td class="name" data-sort="{_e(name)}"><a href="{_e(href)}">{_e(name)}</a>{readme}</td>',
               f'<td data-sort="{"" if score is None else score}" class="{"grader" if bad else ""}">'
               f'{"ungradable" if bad else _num(score)}</td>']
        if attempts is not None:
            row.append(f'<td data-sort="{_e(result.get("attempt", ""))}">{_e(result.get("attempt", "?"))} of '
                       f'{_e(attempts.get(name, "?"))}</td>')
        by_name = {s["name"]: s for s in result.get("scenarios", [])}
        for scen_name in names:
            scen = by_name.get(scen_name)
            if scen is None:
                row.append('<td data-sort="">-</td>')
                continue
            points = scen.get("points")
            verdict = scen.get("verdict")
            row.append(f'<td class="{_cell_class(verdict)}" data-sort="{"" if points is None else points}" '
                       f'title="{_e(verdict)}">{_num(points)} <small>{_e(verdict)}</small></td>')
        out.append("<tr>" + "".join(row) + "</tr>")
    out.append("</tbody></table>")

    if scores and max_score > 0:
        counts = score_histogram(scores, max_score)
        step = max_score / len(counts)
        labels = [f"{step * i:.0f}" for i in range(len(counts))]
        out.append(f"<h2>Score histogram</h2><p>Total score in bins of {step:.3g} points (label: bin start).</p>")
        out.append(_bar_chart(counts, labels, "score histogram"))

    out.append('<h2>Per scenario</h2><table><thead><tr><th class="name">scenario</th><th>passed</th>'
               '<th>pass rate</th><th>completion time (s): min / median / max</th><th>distribution</th>'
               "</tr></thead><tbody>")
    for scen_name in names:
        entries = [s for r in graded for s in r.get("scenarios", []) if s["name"] == scen_name]
        passed = sum(1 for s in entries if s.get("passed"))
        rate = f"{100 * passed / len(entries):.0f} %" if entries else "-"
        times = sorted(t for s in entries
                       if (t := (s.get("metrics") or {}).get("completion_time_s")) is not None)
        limit = next(((s.get("thresholds") or {}).get("max_completion_time_s") for s in entries
                      if (s.get("thresholds") or {}).get("max_completion_time_s") is not None), None)
        spread = (f"{times[0]:.3f} / {statistics.median(times):.3f} / {times[-1]:.3f} ({len(times)} flight{'s' if len(times) != 1 else ''})"
                  if times else "no completed flight (or hidden)")
        out.append(f'<tr><td class="name">{_e(scen_name)}</td><td>{passed}/{len(entries)}</td><td>{rate}</td>'
                   f'<td>{_e(spread)}</td><td>{_strip_plot(times, limit) if times else ""}</td></tr>')
    out.append("</tbody></table>")
    out.append(f"<script>{_SORT_JS}</script></body></html>\n")
    return "".join(out)
