"""The monitor page: one static HTML file with the state of every submission of a course.

Rewritten (atomically: a reader gets the old page or the new one) after every change of a
job's state, so any web server can serve it as it is; it reloads itself every refresh_s.
One row per submission: how it is known on the page, when its latest attempt was received,
its state (queued with its place in the queue, running, graded, not graded), its score and
pass or fail per scenario (of the latest graded attempt, which is named), and how many
attempts it has. A hidden scenario shows pass or fail only, as does every scenario here:
verdicts, reasons and figures are in the e-mail and the report, never on this page.

Who can read it: the page is meant for a web server, so by default a submission appears
under its alias, a code name derived from its name with a key only the queue's database
holds (told to the student in every e-mail), not under its name; ``monitor.label: name``
shows the names, for a page behind the course's login.
"""
from __future__ import annotations

import hashlib
import hmac
import html

from ..mail.compose import when
from .history import attempts

_STYLE = """
body{font:14px/1.45 system-ui,sans-serif;margin:2em;color:#222}
table{border-collapse:collapse;margin:1em 0}
th,td{border:1px solid #ccc;padding:4px 8px;text-align:left;vertical-align:top}
th{background:#f0f0f0}
td.pass{background:#e3f5e3} td.fail{background:#fbe3e3} td.wait{background:#fff4d0}
.muted{color:#666} .flag{color:#8a4b00}
"""


def alias(key: str, submission: str) -> str:
    """The submission's code name on the monitor page: 10 hex digits of HMAC-SHA256(key, name)."""
    return hmac.new(key.encode(), submission.encode("utf-8", "surrogateescape"), hashlib.sha256).hexdigest()[:10]


def _e(value) -> str:
    return html.escape(str(value), quote=True)


def _points(x) -> str:
    return "" if x is None else f"{float(x):g}"


def _state(db, history) -> tuple[str, str]:
    """(text, css class) of the latest attempt's grading."""
    latest = history[-1]
    if latest.state == "queued":
        position = db.queue_position(latest.job_id)
        return (f"queued, number {position} in the queue" if position else "queued"), "wait"
    if latest.state == "running":
        return "running", "wait"
    if latest.state == "done":
        return "graded", ""
    if latest.state == "failed":
        return "not graded: the grader failed (not the student's fault)", "wait"
    if latest.state == "superseded":
        return "replaced by a newer submission before it was graded", "muted"
    return "received", "wait"


def render_monitor(db, *, course: str, scenarios: list, tz, label: str, refresh_s: int,
                   roster=None, now: float) -> str:
    """The page's HTML.

    Inputs: db, the queue's QueueDB; course, its name; scenarios, the loaded scenarios (their
    names and order make the columns); tz, the course's time zone (None: this machine's);
    label, alias | name; refresh_s, s; roster, the course's Roster (a submission it lacks is
    flagged) or None; now, s since the epoch, shown as the time of the update.
    """
    key = db.meta("alias_key") or ""
    names = [s.name for s in scenarios]
    counts = db.counts()
    rows = []
    for submission, history in sorted(attempts(db).items(), key=lambda kv: alias(key, kv[0]) if label == "alias"
                                      else kv[0]):
        shown = alias(key, submission) if label == "alias" else submission
        latest = history[-1]
        state, css = _state(db, history)
        graded = next((a for a in reversed(history) if a.graded_job_id is not None), None)
        result = _scenario_marks(db, graded) if graded else {}
        flag = ""
        if roster is not None and roster.get(submission) is None:
            flag = ' <span class="flag" title="no e-mail is sent for it">(not on the roster)</span>'
        cells = [f"<td><code>{_e(shown)}</code>{flag}</td>",
                 f"<td>{_e(when(latest.received_at, tz))}</td>",
                 f'<td class="{css}">{_e(state)}</td>']
        if graded is None:
            cells.append('<td class="muted">not graded yet</td>')
            cells += ['<td class="muted"></td>'] * len(names)
        else:
            note = "" if graded is latest else f" <span class=\"muted\">(attempt {graded.number})</span>"
            cells.append(f"<td>{_e(_points(graded.score))} / {_e(_points(graded.max_score))}{note}</td>")
            for name in names:
                passed = result.get(name)
                if passed is None:
                    cells.append('<td class="muted">-</td>')
                else:
                    cells.append(f'<td class="{"pass" if passed else "fail"}">{"pass" if passed else "fail"}</td>')
        cells.append(f"<td>{len(history)}</td>")
        rows.append("<tr>" + "".join(cells) + "</tr>")
    hidden = {s.name for s in scenarios if s.visibility != "public"}
    tag = ' <span class="muted">(hidden)</span>'
    head = "".join(f"<th>{_e(n)}{tag if n in hidden else ''}</th>" for n in names)
    who = ("Each submission appears under its code name, which its receipt e-mail gives."
           if label == "alias" else "Each submission appears under its name.")
    return (f'<!doctype html><html lang="en"><head><meta charset="utf-8">'
            f'<meta http-equiv="refresh" content="{int(refresh_s)}">'
            f"<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'\">"
            f"<title>{_e(course)}: submissions</title><style>{_STYLE}</style></head><body>"
            f"<h1>{_e(course)}: submissions</h1>"
            f"<p>Updated {_e(when(now, tz))}. {counts['queued']} queued, {counts['running']} being graded. "
            f"{_e(who)} Scores and pass or fail are those of the latest graded attempt; the results e-mail "
            "says more about the public tests.</p>"
            f'<table id="submissions"><thead><tr><th>submission</th><th>received</th><th>state</th><th>score</th>'
            f"{head}<th>attempts</th></tr></thead><tbody>{''.join(rows)}</tbody></table></body></html>\n")


def _scenario_marks(db, attempt) -> dict[str, bool]:
    import json
    row = db.conn.execute("SELECT results_json FROM jobs WHERE id=?", (attempt.graded_job_id,)).fetchone()
    if row is None or not row[0]:
        return {}
    return {s["name"]: bool(s.get("passed")) for s in json.loads(row[0]).get("scenarios", [])}


__all__ = ["alias", "render_monitor"]
