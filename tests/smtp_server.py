"""A real SMTP server on loopback for the tests (aiosmtpd), that keeps every message it accepts.

``refuse`` makes it answer chosen replies: {"rcpt": "550 5.1.1 no such user"} refuses every
recipient for good, {"data": ["451 4.3.0 try later"] * 2} refuses the first two messages
for now and accepts the rest.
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
        return "250 Message accepted for delivery"


class SmtpServer:
    """Start with ``start()`` (or as a context manager); ``messages()`` parses what arrived."""

    def __init__(self, port: int | None = None, refuse: dict | None = None, password: str | None = None):
        self.port = port or free_port()
        self.password = password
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
                return AuthResult(success=ok)
            kwargs = {"authenticator": check, "auth_require_tls": False, "auth_required": True}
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
