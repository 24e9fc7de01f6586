"""The broker: one Celery application over Redis, configured the same on both sides.

The coordinator and every worker build their application here, so the settings that keep
a job from being lost or graded twice are the same everywhere:

    task_acks_late / task_reject_on_worker_lost: a task is acknowledged only after its
        answer is stored; a worker process that dies mid-grading gives it back at once;
    visibility_timeout: a task taken by a worker that vanished entirely (its machine died)
        goes back to the queue after this many seconds. It must exceed the longest wall
        budget of one grading, or a slow grading would be handed to a second worker;
    JSON only (accept_content): a task never carries a pickle, which would run code on
        whoever reads it.

The password may be in the URL (redis://:PASSWORD@host:6379/0) or in the environment
variable QUADGRADER_BROKER_PASSWORD, which keeps it out of process listings. rediss://
is Redis over TLS; the server's certificate is checked unless the URL says otherwise
(docs/distributed.md).
"""
from __future__ import annotations

import os
import ssl
import urllib.parse

PASSWORD_VARIABLE = "QUADGRADER_BROKER_PASSWORD"
QUEUE = "quadgrader"
TASK_NAME = "quadgrader.grade"
# the default above the wall budget of any shipped course: 120 s + 60 s per scenario
# (grader.batch.default_wall_budget_s) stays below it up to 55 scenarios
DEFAULT_VISIBILITY_TIMEOUT_S = 3600.0
RESULT_EXPIRES_S = 7 * 24 * 3600


class BrokerError(Exception):
    """The broker cannot be used as configured; the message is one sentence naming the setting."""


def require_packages() -> None:
    """Raise BrokerError, with the command that installs them, where celery or redis is missing."""
    import importlib.util
    missing = [name for name in ("celery", "redis") if importlib.util.find_spec(name) is None]
    if missing:
        raise BrokerError(f"grading through a broker needs the Python packages {' and '.join(missing)}, which are "
                          "not installed: pip install -e '.[distributed]' in the repository (or leave out --broker to grade "
                          "on this machine)")


def broker_url(given: str, environ=None) -> str:
    """The URL to connect to: ``given`` with QUADGRADER_BROKER_PASSWORD as its password when
    it names none. Raises BrokerError for a URL that is not redis:// or rediss://."""
    require_packages()
    environ = os.environ if environ is None else environ
    parts = urllib.parse.urlsplit(given or "")
    if parts.scheme not in ("redis", "rediss") or not parts.hostname:
        raise BrokerError(f"--broker {redacted(given)!r} is not a Redis URL: write redis://HOST:6379/0 "
                          "(or rediss://HOST:6380/0 for TLS), with the password in "
                          f"{PASSWORD_VARIABLE} or in the URL as redis://:PASSWORD@HOST:6379/0")
    password = environ.get(PASSWORD_VARIABLE)
    if password and parts.password is None:
        user = urllib.parse.quote(parts.username or "", safe="")
        host = parts.hostname if ":" not in parts.hostname else f"[{parts.hostname}]"
        netloc = f"{user}:{urllib.parse.quote(password, safe='')}@{host}" + (f":{parts.port}" if parts.port else "")
        parts = parts._replace(netloc=netloc)
    return urllib.parse.urlunsplit(parts)


def redacted(url: str) -> str:
    """The URL as it may be printed: its password replaced by ***."""
    try:
        parts = urllib.parse.urlsplit(url or "")
        if parts.password is None:
            return url
        netloc = f"{parts.username or ''}:***@{parts.hostname}" + (f":{parts.port}" if parts.port else "")
        return urllib.parse.urlunsplit(parts._replace(netloc=netloc))
    except ValueError:
        return "(an unreadable URL)"


def _tls_options(url: str) -> dict | None:
    """Celery's TLS settings for rediss:// when the URL does not set ssl_cert_reqs: verify the server."""
    parts = urllib.parse.urlsplit(url)
    if parts.scheme != "rediss" or "ssl_cert_reqs" in urllib.parse.parse_qs(parts.query):
        return None
    return {"ssl_cert_reqs": ssl.CERT_REQUIRED}


def celery_app(url: str, *, visibility_timeout_s: float = DEFAULT_VISIBILITY_TIMEOUT_S):
    """The Celery application for ``url`` (already through broker_url), tasks not registered.

    Inputs: url, the broker (also the result store); visibility_timeout_s, s.
    """
    from celery import Celery
    app = Celery("quadgrader", broker=url, backend=url, set_as_current=False)
    # how often a worker looks for tasks past their visibility timeout (kombu's default: 10 s)
    transport = {"visibility_timeout": float(visibility_timeout_s),
                 "unacked_restore_interval": min(10.0, max(1.0, visibility_timeout_s / 4))}
    app.conf.update(
        task_serializer="json", result_serializer="json",
        accept_content=["json"], result_accept_content=["json"],
        task_acks_late=True, task_reject_on_worker_lost=True,
        worker_prefetch_multiplier=1,          # a worker takes one task per free process, no more
        task_default_queue=QUEUE, task_create_missing_queues=True,
        task_track_started=True,
        broker_transport_options=transport, result_backend_transport_options=transport,
        result_expires=RESULT_EXPIRES_S,
        # an answer stored while Redis restarts is stored again until it can be, never lost
        # a grading under way when Redis goes away goes on (its answer is stored when Redis is
        # back); its message, not acknowledged, comes back after the visibility timeout and its
        # second answer is dropped by the coordinator
        worker_cancel_long_running_tasks_on_connection_loss=False,
        result_backend_always_retry=True, result_backend_max_retries=120,
        result_backend_base_sleep_between_retries_ms=50, result_backend_max_sleep_between_retries_ms=2000,
        broker_connection_retry_on_startup=True,
        worker_hijack_root_logger=False,
        worker_redirect_stdouts=False,
        enable_utc=True,
    )
    tls = _tls_options(url)
    if tls:
        app.conf.broker_use_ssl = tls
        app.conf.redis_backend_use_ssl = tls
    return app


def check_reachable(url: str, *, timeout_s: float = 5.0) -> None:
    """Connect to the broker once and authenticate; raises BrokerError with the sentence to show.

    Inputs: url (through broker_url); timeout_s, the connect timeout, s.
    """
    import redis
    from redis import exceptions
    parts = urllib.parse.urlsplit(url)
    where = f"{parts.hostname}:{parts.port or 6379}"
    try:
        client = redis.Redis.from_url(url, socket_connect_timeout=timeout_s, socket_timeout=timeout_s)
        try:
            client.ping()
        finally:
            client.close()
    except exceptions.AuthenticationError:
        how = "no password was given" if parts.password is None else "the password was refused"
        raise BrokerError(f"the broker at {where} requires a password and {how}: set "
                          f"{PASSWORD_VARIABLE} (or write it in --broker as redis://:PASSWORD@{where}/0)") from None
    except exceptions.ResponseError as exc:
        if "NOAUTH" in str(exc) or "WRONGPASS" in str(exc) or "AUTH" in str(exc).upper():
            raise BrokerError(f"the broker at {where} refused the password: set {PASSWORD_VARIABLE} to the "
                              "password in the server's requirepass (or write it in --broker)") from None
        raise BrokerError(f"the broker at {where} answered with an error ({exc}); check --broker") from None
    except (exceptions.ConnectionError, exceptions.TimeoutError, OSError) as exc:
        detail = str(exc).split("\n")[0] or type(exc).__name__
        if "CERTIFICATE_VERIFY_FAILED" in detail or "certificate verify failed" in detail:
            raise BrokerError(f"the broker at {where} offers a TLS certificate that cannot be verified ({detail}): "
                              "name the certificate authority that signed it in --broker, as "
                              f"rediss://{where}/0?ssl_ca_certs=/path/to/ca.pem") from None
        raise BrokerError(f"no broker answers at {where} ({detail}): start redis-server there, or fix "
                          f"--broker {redacted(url)}") from None
