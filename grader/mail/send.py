"""Sending the outbox with smtplib: one pass over the mails that are due.

A reply the server gives decides what happens to the mail:
  - accepted (250 to the data): sent;
  - refused for good (5xx) for its recipient or its content: refused, never tried again
    unless the roster gives the submission another address;
  - anything temporary: 4xx replies, a server that is down, unreachable, slow or hangs up,
    a TLS failure; and also what is wrong with the course's own settings (a login the server
    rejects, a sender it refuses), which no single mail can be blamed for: tried again after
    a wait that doubles from mail.retry.first_s up to mail.retry.max_s.
A missing password variable tries nothing: the mails wait, each noting why.
Grading never waits for any of this: it runs in its own process (grader.mail.worker).
"""
from __future__ import annotations

import os
import smtplib
import socket
import ssl
import time

from ..course.config import MailSettings
from ..queue.crash import crash_point
from . import outbox
from .compose import render


def password_problem(settings: MailSettings) -> str | None:
    """The sentence for a password variable that is not set, or None."""
    var = settings.smtp.password_env
    if var and not os.environ.get(var):
        return (f"mail is held: the environment variable {var} (named by mail.smtp.password_env, "
                f"{settings.where}) is not set, so the SMTP password is unknown; grading goes on and every "
                f"mail waits in the outbox. Start grader queue again with {var} set and they are sent.")
    return None


def backoff_s(settings: MailSettings, tries: int) -> float:
    """The wait after the tries-th failed try, s: first_s, 2 first_s, 4 first_s, ... at most max_s."""
    return min(settings.retry_max_s, settings.retry_first_s * 2 ** max(0, tries - 1))


def _tls(settings: MailSettings) -> ssl.SSLContext:
    return ssl.create_default_context(cafile=settings.smtp.ca_file)


def connect(settings: MailSettings) -> smtplib.SMTP:
    """An open, authenticated SMTP session (raises smtplib/OS errors)."""
    s = settings.smtp
    if s.security == "ssl":
        server = smtplib.SMTP_SSL(s.host, s.port, timeout=s.timeout_s, context=_tls(settings))
    else:
        server = smtplib.SMTP(s.host, s.port, timeout=s.timeout_s)
    try:
        server.ehlo()
        if s.security == "starttls":
            server.starttls(context=_tls(settings))
            server.ehlo()
        if s.password_env:
            server.login(s.username, os.environ[s.password_env])
    except BaseException:
        server.close()
        raise
    return server


def classify(exc: BaseException) -> tuple[bool, str]:
    """(permanent, sentence) for what a try raised."""
    if isinstance(exc, smtplib.SMTPRecipientsRefused):
        code, text = next(iter(exc.recipients.values()))
        return code >= 500, f"the server refused the recipient: {code} {_text(text)}"
    if isinstance(exc, smtplib.SMTPSenderRefused):
        return False, (f"the server refused the sender {exc.sender}: {exc.smtp_code} {_text(exc.smtp_error)}; "
                       "check mail.from in the course file")
    if isinstance(exc, smtplib.SMTPAuthenticationError):
        return False, (f"the server rejected the login: {exc.smtp_code} {_text(exc.smtp_error)}; check "
                       "mail.smtp.username and the password variable")
    if isinstance(exc, smtplib.SMTPDataError):
        return exc.smtp_code >= 500, f"the server refused the message: {exc.smtp_code} {_text(exc.smtp_error)}"
    if isinstance(exc, smtplib.SMTPResponseException):
        return False, f"the server answered {exc.smtp_code} {_text(exc.smtp_error)}"
    if isinstance(exc, smtplib.SMTPNotSupportedError):
        if "STARTTLS" in str(exc):
            return False, ("the server does not offer STARTTLS, which mail.smtp.security: starttls asks for; "
                           "if its port speaks TLS from the first byte (465, as a rule), set security to ssl")
        if "AUTH" in str(exc):
            # servers offer AUTH only once the session is encrypted, as a rule
            return False, ("the server offers no login on this connection, which mail.smtp.username and "
                           "password_env ask for; most offer it only over TLS: set mail.smtp.security to "
                           "starttls (port 587, as a rule) or ssl (465), or leave username and password_env "
                           "out if it needs no login")
        return False, f"the server does not offer what the course's mail.smtp settings ask for ({exc})"
    if isinstance(exc, ssl.SSLError):
        return False, f"the TLS connection failed ({exc.reason or exc}); check mail.smtp.security and ca_file"
    if isinstance(exc, (socket.timeout, TimeoutError)):
        return False, "the server did not answer in time"
    if isinstance(exc, smtplib.SMTPServerDisconnected):
        return False, f"the server closed the connection ({exc})"
    if isinstance(exc, OSError):
        return False, f"cannot reach the server ({exc.strerror or exc})"
    return False, f"{type(exc).__name__}: {exc}"


def _text(value) -> str:
    return value.decode(errors="replace") if isinstance(value, bytes) else str(value)


def deliver_due(db, settings: MailSettings, *, queue_pid: int | None = None, log=None) -> dict:
    """Try every mail that is due now, oldest first, over one connection; returns counts.

    Raises nothing for the server's or the network's trouble (each mail records its own);
    a missing password variable holds every mail (counts['held']).
    """
    counts = {"sent": 0, "retry": 0, "refused": 0, "held": 0}
    problem = password_problem(settings)
    if problem:
        counts["held"] = outbox.hold_all(db, problem)
        return counts
    server = None
    try:
        while (row := outbox.next_due(db, time.time())) is not None:
            if not outbox.claim(db, row["id"]):
                continue
            crash_point("mail.before_send", queue_pid)
            connected = server is not None
            try:
                if server is None:
                    server = connect(settings)
                    connected = True
                server.send_message(render(row, sender=settings.sender, reply_to=settings.reply_to))
            except Exception as exc:  # noqa: BLE001 - every failure is the mail's record, never a crash
                permanent, sentence = classify(exc)
                delay = backoff_s(settings, row["tries"] + 1)
                if permanent:
                    outbox.mark_refused(db, row["id"], sentence)
                    counts["refused"] += 1
                else:
                    outbox.mark_retry(db, row["id"], f"{sentence}; next try in {delay:g} s", delay)
                    counts["retry"] += 1
                if log:
                    print(f"grader queue: mail to {row['recipient']} ({row['subject']}): {sentence}", file=log,
                          flush=True)
                if server is not None and not permanent:
                    _quit(server)
                    server = None
                if not connected:  # no session at all: the other due mails wait as long, untried
                    outbox.postpone_due(db, f"{sentence}; next try in {delay:g} s", delay)
                    break
                continue
            crash_point("mail.after_send", queue_pid)
            outbox.mark_sent(db, row["id"])
            counts["sent"] += 1
    finally:
        if server is not None:
            _quit(server)
    return counts


def _quit(server) -> None:
    try:
        server.quit()
    except (smtplib.SMTPException, OSError):
        server.close()


__all__ = ["backoff_s", "classify", "connect", "deliver_due", "password_problem"]
