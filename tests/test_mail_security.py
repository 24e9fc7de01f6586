"""The course's SMTP security settings against a real server on loopback: STARTTLS, implicit
TLS (SSL), the certificate check, and a login the server rejects.

Each test writes one mail to a fresh queue database's outbox and runs one sending pass
(grader.mail.send.deliver_due), as the mail worker does. The server is aiosmtpd with a
certificate made here for 127.0.0.1 by the openssl command; the client trusts it only
through mail.smtp.ca_file.
"""
from __future__ import annotations

import shutil
import subprocess

import pytest
from smtp_server import SmtpServer

from grader.course.config import MailSettings, SmtpSettings
from grader.mail import outbox
from grader.mail.compose import Mail
from grader.mail.send import deliver_due
from grader.queue.db import QueueDB

PASSWORD_ENV = "QUADGRADER_TEST_SMTP_PASSWORD"
PASSWORD = "correct horse battery staple"

pytestmark = pytest.mark.skipif(shutil.which("openssl") is None, reason="needs the openssl command")


def _pem_pair(directory, name: str):
    cert, key = directory / f"{name}.pem", directory / f"{name}.key"
    subprocess.run(["openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-days", "2",
                    "-subj", "/CN=127.0.0.1", "-addext", "subjectAltName=IP:127.0.0.1",
                    "-keyout", str(key), "-out", str(cert)], check=True, capture_output=True)
    return cert, key


@pytest.fixture(scope="module")
def certs(tmp_path_factory):
    """The server's pair, and another self-signed certificate the server does not use."""
    directory = tmp_path_factory.mktemp("tls")
    return {"server": _pem_pair(directory, "server"), "stranger": _pem_pair(directory, "stranger")}


def _settings(port: int, security: str, ca_file=None, login: bool = True) -> MailSettings:
    smtp = SmtpSettings(host="127.0.0.1", port=port, security=security,
                        username="meam620" if login else None, password_env=PASSWORD_ENV if login else None,
                        ca_file=None if ca_file is None else str(ca_file), timeout_s=5.0)
    return MailSettings(sender="MEAM 620 <meam620@example.edu>", reply_to=None, domain="example.edu",
                        subject_tag="[MEAM 620]", smtp=smtp, retry_first_s=0.3, retry_max_s=1.0,
                        where="course.yaml:9")


def _one_mail(tmp_path) -> QueueDB:
    db = QueueDB(tmp_path / "queue.sqlite")
    with db.transaction() as conn:
        outbox.add(conn, kind="receipt", key=1, instance=db.meta("instance"), domain="example.edu",
                   submission="alice", attempt=1, job_id=None, recipient="Alice <alice@example.edu>",
                   mail=Mail("[MEAM 620] Received: alice, attempt 1", "Received.", "<p>Received.</p>"))
    return db


def _row(db) -> dict:
    return dict(db.conn.execute("SELECT state, tries, last_error FROM outbox").fetchone())


@pytest.mark.parametrize("security", ["starttls", "ssl"])
def test_the_mail_goes_encrypted_and_logs_in_over_tls(tmp_path, certs, monkeypatch, security):
    monkeypatch.setenv(PASSWORD_ENV, PASSWORD)
    cert, key = certs["server"]
    db = _one_mail(tmp_path)
    with SmtpServer(password=PASSWORD, tls=(security, cert, key)) as server:
        counts = deliver_due(db, _settings(server.port, security, ca_file=cert))
    assert counts["sent"] == 1, _row(db)
    assert _row(db)["state"] == "sent"
    assert server.tls_seen == [True]
    ((rcpt, message, _),) = server.messages()
    assert rcpt == ["alice@example.edu"] and message["Subject"] == "[MEAM 620] Received: alice, attempt 1"


def test_without_starttls_a_server_that_offers_login_only_over_tls_gets_no_password(tmp_path, certs, monkeypatch):
    """security: none against a server that offers AUTH only after STARTTLS: the password is not
    sent in clear, and the mail waits with a sentence that names the setting to change."""
    monkeypatch.setenv(PASSWORD_ENV, PASSWORD)
    cert, key = certs["server"]
    db = _one_mail(tmp_path)
    with SmtpServer(password=PASSWORD, tls=("starttls", cert, key)) as server:
        counts = deliver_due(db, _settings(server.port, "none"))
    assert counts == {"sent": 0, "retry": 1, "refused": 0, "held": 0}
    row = _row(db)
    assert row["state"] == "pending" and server.messages() == []
    assert row["last_error"].startswith("the server offers no login on this connection"), row["last_error"]
    assert "set mail.smtp.security to starttls" in row["last_error"]


@pytest.mark.parametrize("security", ["starttls", "ssl"])
def test_a_certificate_not_signed_by_ca_file_is_refused_and_the_mail_waits(tmp_path, certs, monkeypatch, security):
    monkeypatch.setenv(PASSWORD_ENV, PASSWORD)
    cert, key = certs["server"]
    stranger, _ = certs["stranger"]
    db = _one_mail(tmp_path)
    with SmtpServer(password=PASSWORD, tls=(security, cert, key)) as server:
        counts = deliver_due(db, _settings(server.port, security, ca_file=stranger))
    assert counts["retry"] == 1 and server.messages() == []
    row = _row(db)
    assert row["state"] == "pending" and row["tries"] == 1
    assert row["last_error"].startswith("the TLS connection failed (CERTIFICATE_VERIFY_FAILED)"), row["last_error"]
    assert "check mail.smtp.security and ca_file" in row["last_error"]


def test_starttls_asked_of_a_server_without_it_names_the_setting(tmp_path):
    db = _one_mail(tmp_path)
    with SmtpServer() as server:
        counts = deliver_due(db, _settings(server.port, "starttls", login=False))
    assert counts["retry"] == 1 and server.messages() == []
    assert _row(db)["last_error"].startswith("the server does not offer STARTTLS, which mail.smtp.security: "
                                             "starttls asks for; if its port speaks TLS from the first byte")


def test_a_rejected_login_is_a_535_that_names_the_settings_and_the_mail_waits(tmp_path, certs, monkeypatch):
    monkeypatch.setenv(PASSWORD_ENV, "not the password")
    cert, key = certs["server"]
    db = _one_mail(tmp_path)
    with SmtpServer(password=PASSWORD, tls=("starttls", cert, key)) as server:
        counts = deliver_due(db, _settings(server.port, "starttls", ca_file=cert))
    assert counts["retry"] == 1 and server.messages() == []
    row = _row(db)
    assert row["state"] == "pending"
    assert row["last_error"].startswith("the server rejected the login: 535 "), row["last_error"]
    assert "check mail.smtp.username and the password variable" in row["last_error"]
    assert "not the password" not in row["last_error"]  # the secret is never written down
    # the password fixed, the same mail goes on the next pass (its wait over)
    monkeypatch.setenv(PASSWORD_ENV, PASSWORD)
    db.conn.execute("UPDATE outbox SET next_try_at=0")
    with SmtpServer(password=PASSWORD, tls=("starttls", cert, key), port=server.port) as again:
        assert deliver_due(db, _settings(again.port, "starttls", ca_file=cert))["sent"] == 1
    assert again.tls_seen == [True] and _row(db)["state"] == "sent" and _row(db)["tries"] == 2
