"""A real SMTP server on loopback for the tests (aiosmtpd), that keeps every message it accepts.

``refuse`` makes it answer chosen replies: {"rcpt": "550 5.1.1 no such user"} refuses every
recipient for good, {"data": ["451 4.3.0 try later"] * 2} refuses the first two messages
for now and accepts the rest. ``tls`` = (mode, cert, key) serves TLS with that PEM pair:
mode "starttls" offers STARTTLS and requires it before anything else (and before a login),
"ssl" speaks TLS from the first byte; ``tls_seen`` says, per accepted message, whether its
session was encrypted.
"""
from __future__ import annotations

import socket
import threading
from email import message_from_bytes, policy

from aiosmtpd.controller import Controller


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class _Handler:
    def __init__(self, server):
        self.server = server

    async def handle_RCPT(self, server, session, envelope, address, rcpt_options):
        reply = self.server._next("rcpt")
        if reply:
            return reply
        envelope.rcpt_tos.append(address)
        return "250 OK"

    async def handle_DATA(self, server, session, envelope):
        reply = self.server._next("data")
        if reply:
            return reply
        with self.server.lock:
            self.server.received.append((list(envelope.rcpt_tos), envelope.original_content or envelope.content))
            # the transport the message came over, for STARTTLS and implicit TLS alike
            self.server.tls_seen.append(server.transport.get_extra_info("ssl_object") is not None)
        return "250 Message accepted for delivery"


class SmtpServer:
    """Start with ``start()`` (or as a context manager); ``messages()`` parses what arrived."""

    def __init__(self, port: int | None = None, refuse: dict | None = None, password: str | None = None,
                 tls: tuple | None = None):
        self.port = port or free_port()
        self.password = password
        self.tls = tls
        self.tls_seen: list = []
        self.refuse = {k: (list(v) if isinstance(v, list) else v) for k, v in (refuse or {}).items()}
        self.received: list = []
        self.lock = threading.Lock()
        self.controller = None

    def _next(self, stage: str):
        with self.lock:
            reply = self.refuse.get(stage)
            if isinstance(reply, list):
                return reply.pop(0) if reply else None
            return reply

    def start(self) -> "SmtpServer":
        kwargs = {}
        if self.password is not None:
            from aiosmtpd.smtp import AuthResult, LoginPassword

            def check(server, session, envelope, mechanism, auth_data):
                ok = isinstance(auth_data, LoginPassword) and auth_data.password.decode() == self.password
                return AuthResult(success=ok, handled=False)  # handled=False: aiosmtpd answers 535 itself
            kwargs = {"authenticator": check,
                      # aiosmtpd knows of STARTTLS only: under implicit TLS it would refuse every login
                      "auth_require_tls": bool(self.tls and self.tls[0] == "starttls"), "auth_required": True}
        if self.tls is not None:
            import ssl
            mode, cert, key = self.tls
            context = ssl.SSLContext(ssl.PROTOCOL_TLS_SERVER)
            context.load_cert_chain(cert, key)
            if mode == "starttls":
                kwargs.update(tls_context=context, require_starttls=True)
            else:
                kwargs["ssl_context"] = context
        self.controller = Controller(_Handler(self), hostname="127.0.0.1", port=self.port, **kwargs)
        self.controller.start()
        return self

    def stop(self) -> None:
        if self.controller is not None:
            self.controller.stop()
            self.controller = None

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.stop()

    def messages(self) -> list:
        with self.lock:
            return [(rcpt, message_from_bytes(raw, policy=policy.default), raw) for rcpt, raw in self.received]
