"""The two e-mails a student gets for each submission: the receipt, then the results.

Each is a subject, a plain-text body and an HTML body, built from plain data so that the
outbox can store them and render the very same message on every try (``render``).

What the results mail says, as the handout's section 7.3 puts it: the total score and pass
or fail per test; for a public scenario also its verdict, its sentence and its figures; for
a hidden scenario pass or fail only: never its verdict, its reasons, its metrics or
anything else that would describe its inputs or why the code failed on it.
"""
from __future__ import annotations

import hashlib
import html
import re
from dataclasses import dataclass
from datetime import datetime, timezone
from email.message import EmailMessage
from email.utils import format_datetime

from ..report.redact import is_hidden
from ..verdicts import describe

REASONS_SHOWN = 5  # per public scenario; the report has them all
_CONTROL = re.compile(r"[\x00-\x1f\x7f]")


@dataclass(frozen=True)
class Mail:
    """subject, text, html: one message's content (no headers but the subject)."""

    subject: str
    text: str
    html: str


@dataclass(frozen=True)
class Context:
    """What every mail mentions. course: its name; tag: the subject prefix; tz: a tzinfo or None
    (this machine's); monitor_url: or None; alias: how the submission appears there, or None."""

    course: str
    tag: str
    tz: object
    monitor_url: str | None
    alias: str | None


def when(timestamp: float, tz) -> str:
    """'2024-02-05 14:03:12 EST' in the course's time zone (s since the epoch in)."""
    moment = datetime.fromtimestamp(timestamp, tz=timezone.utc).astimezone(tz)
    return moment.strftime("%Y-%m-%d %H:%M:%S %Z").strip()


def _one_line(text: str) -> str:
    return _CONTROL.sub(" ", str(text)).strip()


def _e(text) -> str:
    return html.escape(str(text), quote=True)


def _points(x) -> str:
    return "-" if x is None else f"{float(x):g}"


def _page(title: str, paragraphs: list[str], table: str = "") -> str:
    body = "".join(f"<p>{p}</p>" for p in paragraphs)
    return (f'<!doctype html><html lang="en"><head><meta charset="utf-8"><title>{_e(title)}</title></head>'
            f'<body style="font:14px/1.45 sans-serif;color:#222">{body}{table}</body></html>\n')


def _monitor_lines(ctx: Context) -> tuple[list[str], list[str]]:
    if not ctx.monitor_url:
        return [], []
    seen_as = f" (your submission appears there as {ctx.alias})" if ctx.alias else ""
    return ([f"Monitor page: {ctx.monitor_url}{seen_as}"],
            [f'Monitor page: <a href="{_e(ctx.monitor_url)}">{_e(ctx.monitor_url)}</a>{_e(seen_as)}'])


def receipt(ctx: Context, *, submission: str, attempt: int, received_at: float, sha256: str,
            position: int | None, same_as: int | None, earlier: dict | None) -> Mail:
    """The receipt. position: place in the grading queue (1 = next), or None; same_as: the
    attempt with identical content, graded already; earlier: that attempt's score, max_score, passed."""
    name = _one_line(submission)
    subject = f"{ctx.tag} Received: {name}, attempt {attempt}"
    lines = [f"Your submission {name} for {ctx.course} was received at {when(received_at, ctx.tz)}.",
             f"Attempt: {attempt}",
             f"Content hash (SHA-256): {sha256}"]
    if same_as is not None and earlier is not None:
        state = "passed" if earlier.get("passed") else "did not pass"
        lines.append(f"Its files are identical to your attempt {same_as}, which was graded already: "
                     f"{_points(earlier.get('score'))} of {_points(earlier.get('max_score'))} points ({state}). "
                     "That result stands; it is not graded again.")
    elif same_as is not None:
        lines.append(f"Its files are identical to your attempt {same_as}, which is being graded; "
                     "its results will follow by e-mail.")
    else:
        where = f" (number {position} in the queue)" if position else ""
        lines.append(f"It is waiting to be graded{where}; the results will follow by e-mail.")
    lines.append("Compare the hash with `grader selftest` or `sha256sum` if you want to be sure which "
                 "version was received. You may submit again at any time; every attempt is kept.")
    text_extra, html_extra = _monitor_lines(ctx)
    text = "\n\n".join(lines + text_extra) + "\n"
    paragraphs = [_e(line) for line in lines] + html_extra
    paragraphs[2] = f"Content hash (SHA-256): <code>{_e(sha256)}</code>"
    return Mail(subject, text, _page(subject, paragraphs))


def _public_details(scenario: dict) -> list[str]:
    out = [f"{scenario.get('verdict')}: {describe(scenario.get('verdict'))}"]
    metrics = scenario.get("metrics") or {}
    figures = []
    if metrics.get("completion_time_s") is not None:
        figures.append(f"completion time {metrics['completion_time_s']:.2f} s")
    if metrics.get("rms_error_m") is not None:
        figures.append(f"RMS error {metrics['rms_error_m'] * 100:.1f} cm")
    if figures:
        out.append(", ".join(figures))
    reasons = [str(r) for r in scenario.get("reasons") or []]
    out += reasons[:REASONS_SHOWN]
    if len(reasons) > REASONS_SHOWN:
        out.append(f"(and {len(reasons) - REASONS_SHOWN} more in the report)")
    return out


def results(ctx: Context, *, submission: str, attempt: int, result: dict | None, state: str,
            regraded: bool, in_reply_to: str | None = None) -> Mail:
    """The results. result: the unredacted results dict (None for a job that failed without one);
    state: the job's, done or failed; regraded: the tests changed since this attempt was graded."""
    name = _one_line(submission)
    if state != "done" or result is None or result.get("verdict") == "ungradable":
        subject = f"{ctx.tag} Not graded yet: {name}, attempt {attempt}"
        lines = [f"The grader could not grade your submission {name} (attempt {attempt}) for {ctx.course}.",
                 "This is the grader's failure, not yours: nothing is counted against you, and the staff "
                 "have been told. You do not need to submit again for it."]
        text_extra, html_extra = _monitor_lines(ctx)
        return Mail(subject, "\n\n".join(lines + text_extra) + "\n",
                    _page(subject, [_e(x) for x in lines] + html_extra))
    score, max_score, passed = result.get("score"), result.get("max_score"), bool(result.get("passed"))
    verb = "Regraded" if regraded else "Results"
    subject = f"{ctx.tag} {verb}: {name}, attempt {attempt}: {_points(score)}/{_points(max_score)}" \
              f"{' passed' if passed else ''}"
    head = [f"Your submission {name} (attempt {attempt}) for {ctx.course} has been "
            f"{'graded again, because the tests changed' if regraded else 'graded'}.",
            f"Total: {_points(score)} of {_points(max_score)} points; "
            f"{'every test passed' if passed else 'not every test passed'}."]
    refused = result.get("verdict") == "invalid_submission"
    if refused:
        head.append("The submission was refused before any of it ran:")
        head += [f"  - {r}" for r in result.get("invalid_reasons") or []]
    notes = [str(n) for n in result.get("notes") or [] if "budget" in str(n)]
    head += notes
    rows_text, rows_html = [], []
    for scenario in result.get("scenarios") or []:
        mark = "PASS" if scenario.get("passed") else "FAIL"
        label = _one_line(scenario.get("name", "?"))
        if is_hidden(scenario):
            rows_text.append(f"{mark}  {label} (hidden test: pass or fail only)")
            rows_html.append(f"<tr><td>{_e(label)} <em>(hidden)</em></td><td>{mark}</td><td></td>"
                             "<td>a hidden test says only whether it passed</td></tr>")
            continue
        points = f"{_points(scenario.get('points'))}/{_points(scenario.get('max_points'))}"
        details = [] if refused else _public_details(scenario)
        rows_text.append(f"{mark}  {label}  {points} points" + "".join(f"\n        {d}" for d in details))
        rows_html.append(f"<tr><td>{_e(label)}</td><td>{mark}</td><td>{_e(points)}</td><td>"
                         + "<br>".join(_e(d) for d in details) + "</td></tr>")
    tail = ["You may submit again at any time; every attempt is kept."]
    text_extra, html_extra = _monitor_lines(ctx)
    text = "\n\n".join(head) + "\n\n" + "\n".join(rows_text) + "\n\n" + "\n\n".join(tail + text_extra) + "\n"
    table = ('<table style="border-collapse:collapse" border="1" cellpadding="4"><thead><tr><th>test</th>'
             "<th>result</th><th>points</th><th>details</th></tr></thead><tbody>" + "".join(rows_html)
             + "</tbody></table>")
    paragraphs = [_e(x) for x in head]
    return Mail(subject, text, _page(subject, paragraphs, table + "".join(f"<p>{p}</p>" for p in
                                                                      [_e(t) for t in tail] + html_extra)))


def render(row, *, sender: str, reply_to: str | None) -> EmailMessage:
    """The message of an outbox row: the same bytes on every try (Message-ID and Date are the row's)."""
    msg = EmailMessage()
    msg["From"] = sender
    msg["To"] = row["recipient"]
    if reply_to:
        msg["Reply-To"] = reply_to
    msg["Subject"] = _one_line(row["subject"])
    msg["Date"] = format_datetime(datetime.fromtimestamp(row["created_at"], tz=timezone.utc))
    msg["Message-ID"] = row["message_id"]
    if row["in_reply_to"]:
        msg["In-Reply-To"] = row["in_reply_to"]
        msg["References"] = row["in_reply_to"]
    msg["Auto-Submitted"] = "auto-generated"  # RFC 3834: no vacation replies to the course
    msg.set_content(row["body_text"])
    msg.add_alternative(row["body_html"], subtype="html")
    # the library draws a random boundary on every rendering; one from the Message-ID keeps the bytes
    msg.set_boundary("==quadgrader-" + hashlib.sha256(row["message_id"].encode()).hexdigest()[:32] + "==")
    return msg


__all__ = ["Context", "Mail", "receipt", "results", "render", "when"]
