"""The course file: one YAML file that says how a course's submission service runs.

Read by ``grader queue --course FILE`` and documented, with an annotated example, in
docs/course.md. Like a scenario file, every problem is reported at once as
``FILE:LINE: FIELD: what is wrong; how to fix it`` (the same schema rules and YAML reader,
grader/scenarios/schema.py and load.py). Relative paths are relative to the course file.
The file never holds the SMTP password: it names the environment variable that does.
"""
from __future__ import annotations

import difflib
import ipaddress
from dataclasses import asdict, dataclass
from email.errors import HeaderParseError
from email.headerregistry import Address
from email.utils import parseaddr
from pathlib import Path

from ..scenarios.load import ScenarioError, read_yaml
from ..scenarios.schema import Choice, Context, Number, Section, Text, check_section
from .roster import Roster, RosterError, read_roster

GUIDE = "docs/course.md"
DEFAULT_BUDGET_S = 600.0  # the handout: "at most 10 minutes to complete all the tests"
DEFAULT_PORTS = {"starttls": 587, "ssl": 465, "none": 25}


class CourseError(ScenarioError):
    """One or more problems in a course file (or its roster), one line each."""


SMTP = Section("the mail server", {
    "host": Text("the SMTP server's host name", required=True),
    "port": Number("its port (default: 587 for starttls, 465 for ssl, 25 for none)", integer=True,
                   at_least=1, at_most=65535),
    "security": Choice("starttls (port 587), ssl (port 465) or none (a relay on this machine)",
                       ("starttls", "ssl", "none"), default="starttls"),
    "username": Text("the login name (default: the sender's address, when password_env is set)"),
    "password_env": Text("the environment variable that holds the password (never the password itself)",
                         pattern=r"[A-Za-z_][A-Za-z0-9_]*", pattern_doc="letters, digits and '_'",
                         pattern_fix="write a variable's name, e.g. MEAM620_SMTP_PASSWORD"),
    "ca_file": Text("a PEM file of the certificate authority to trust (default: the system's)"),
    "timeout_s": Number("how long to wait for the server, s", default=30.0, above=0.0, at_most=600.0),
}, required=True)

RETRY = Section("how a mail that could not be sent is tried again", {
    "first_s": Number("the wait before the second try, s (doubling after each failure)", default=60.0,
                      above=0.0, at_most=86400.0),
    "max_s": Number("the longest wait between tries, s", default=3600.0, above=0.0, at_most=7 * 86400.0),
}, default={})

MAIL = Section("e-mail to students: a receipt for each submission, then its results", {
    "from": Text("the sender, e.g. 'MEAM 620 <meam620@seas.upenn.edu>'", required=True),
    "reply_to": Text("where replies go (default: the sender)"),
    "subject_tag": Text("what every subject starts with (default: '[<course name>]')"),
    "smtp": SMTP,
    "retry": RETRY,
}, default=None, nullable=True)

MONITOR = Section("the monitor page: every submission's state on one static HTML page", {
    "page": Text("the HTML file to write (e.g. in a web server's directory)", required=True),
    "url": Text("where students open it, quoted in the e-mails"),
    "label": Choice("what identifies a submission on the page: alias (a code name each student is told "
                    "by e-mail) or name (the submission's name)", ("alias", "name"), default="alias"),
    "refresh_s": Number("how often an open page reloads itself, s", default=60.0, at_least=5.0, at_most=3600.0,
                        integer=True),
}, default=None, nullable=True)

COURSE = Section("a course", {
    "name": Text("the course's name, shown in e-mails and on the monitor page", required=True),
    "scenarios": None,  # a path or a list of paths: checked by _paths
    "inbox": Text("the directory of submissions, one per subdirectory (grader queue --inbox overrides it)"),
    "out": Text("where reports and the queue's database go (grader queue --out overrides it)"),
    "roster": Text("the roster CSV: submission name -> e-mail address"),
    "params_file": Text("the course's parameters file, whose function adds a student's gains to params "
                        "(default nanoplus; a sister course's drone250x, say)", default="nanoplus",
                        pattern=r"[A-Za-z]\w{0,62}", pattern_doc="a function name, without .m or .py",
                        pattern_fix="write e.g. nanoplus or drone250x"),
    "hidden_feedback": Choice("what a student is told of a hidden scenario: pass_fail (passed or failed and its "
                              "points, as the handout promises) or verdict (its verdict word too)",
                              ("pass_fail", "verdict"), default="pass_fail"),
    "budget_s": Number("CPU time, s, a submission's code may use for all scenarios together", default=DEFAULT_BUDGET_S,
                       above=0.0, at_most=86400.0),
    "timezone": Text("the time zone of the times in e-mails and on the monitor page, e.g. America/New_York "
                     "(default: this machine's)"),
    "monitor": MONITOR,
    "mail": MAIL,
    "broker": Text("a Redis URL (redis://HOST:6379/0, rediss:// for TLS): each submission is graded by the "
                   "`grader worker` processes of that broker instead of this machine (docs/distributed.md); "
                   "the password in QUADGRADER_BROKER_PASSWORD, never in this file",
                   pattern=r"rediss?://[^\s]+", pattern_doc="a redis:// or rediss:// URL",
                   pattern_fix="write e.g. redis://grading-broker:6379/0"),
    "broker_jobs": Number("with a broker: how many submissions are out with its workers at once (about the "
                          "workers' CPUs together)", integer=True, default=8, at_least=1, at_most=1000),
})


@dataclass(frozen=True)
class SmtpSettings:
    """host, port; security: starttls | ssl | none; username (None: no login); password_env: the
    variable's name (None: no login); ca_file: a PEM path or None; timeout_s, s."""

    host: str
    port: int
    security: str
    username: str | None
    password_env: str | None
    ca_file: str | None
    timeout_s: float


@dataclass(frozen=True)
class MailSettings:
    """Everything sending needs (no secret: the password is read from password_env when sending).

    sender, reply_to: header values; domain: the sender's, for Message-IDs; subject_tag;
    retry_first_s, retry_max_s: the back-off, s; where: 'FILE:LINE' of password_env, for messages.
    """

    sender: str
    reply_to: str | None
    domain: str
    subject_tag: str
    smtp: SmtpSettings
    retry_first_s: float
    retry_max_s: float
    where: str

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict) -> "MailSettings":
        return cls(**{**data, "smtp": SmtpSettings(**data["smtp"])})


@dataclass(frozen=True)
class MonitorSettings:
    """page: the HTML file; url: its address or None; label: alias | name; refresh_s, s."""

    page: Path
    url: str | None
    label: str
    refresh_s: int


@dataclass(frozen=True)
class Course:
    """A loaded, checked course file. Paths are absolute; budget_s in s of CPU time; params_file, the
    name (no suffix) of the students' parameters file; hidden_feedback, what a student is told of a
    hidden scenario ("pass_fail" or "verdict")."""

    path: Path
    name: str
    scenario_dirs: tuple
    inbox: Path | None
    out: Path | None
    roster_path: Path | None
    budget_s: float
    timezone: str | None
    monitor: MonitorSettings | None
    mail: MailSettings | None
    params_file: str = "nanoplus"
    hidden_feedback: str = "pass_fail"
    broker: str | None = None
    broker_jobs: int = 8

    def read_roster(self) -> Roster:
        """The roster now (it may change while the queue runs); an empty one when the course has none."""
        if self.roster_path is None:
            return Roster(Path("(no roster)"))
        return read_roster(self.roster_path)


def _resolve(base: Path, text: str) -> Path:
    return (base / Path(text).expanduser()).resolve() if not Path(text).expanduser().is_absolute() \
        else Path(text).expanduser()


def _paths(data: dict, base: Path, ctx: Context) -> tuple:
    value = data.get("scenarios")
    if value is None:
        ctx.add("", "missing required key 'scenarios'", "add 'scenarios: [scenarios/public, scenarios/hidden]'")
        return ()
    items = [value] if isinstance(value, str) else value
    if not isinstance(items, list) or not items or not all(isinstance(v, str) for v in items):
        ctx.add("scenarios", "expected a directory or a list of directories",
                "write e.g. [scenarios/public, scenarios/hidden]")
        return ()
    out = []
    for i, item in enumerate(items):
        path = _resolve(base, item)
        field = "scenarios" if isinstance(value, str) else f"scenarios[{i}]"
        if not path.exists():
            ctx.add(field, f"{item!r} does not exist ({path})", "check the path (relative to the course file)")
        out.append(path)
    return tuple(out)


def _existing(base: Path, data: dict, key: str, ctx: Context, *, kind: str):
    """The absolute path at ``key`` (None when unset); a problem when it is not an existing ``kind``."""
    text = _get(data, key)
    if text is None:
        return None
    path = _resolve(base, text)
    if not (path.is_dir() if kind == "directory" else path.is_file()):
        ctx.add(key, f"{path} does not exist" if not path.exists() else f"{path} is not a {kind}",
                "create it, or check the path (relative to the course file)")
    return path


def _get(data: dict, dotted: str):
    value = data
    for part in dotted.split("."):
        if not isinstance(value, dict):
            return None
        value = value.get(part)
    return value


def _check_timezone(name: str | None, ctx: Context) -> None:
    if name is None:
        return
    import zoneinfo
    try:
        zoneinfo.ZoneInfo(name)
    except (zoneinfo.ZoneInfoNotFoundError, ValueError):
        near = difflib.get_close_matches(name, sorted(zoneinfo.available_timezones()), n=1)
        ctx.add("timezone", f"unknown time zone {name!r}",
                f"did you mean {near[0]!r}?" if near else "write an IANA name such as America/New_York")


def _is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def _mail(data: dict, base: Path, name: str, path: Path, ctx: Context) -> MailSettings | None:
    mail = data.get("mail")
    if not mail or mail.get("smtp") is None:
        return None
    smtp = mail["smtp"]
    sender = mail.get("from")
    domain = ""
    if sender:
        _, address = parseaddr(sender)
        try:
            domain = Address(addr_spec=address).domain if address else ""
        except (HeaderParseError, ValueError, IndexError):
            domain = ""
        if not domain:
            ctx.add("mail.from", f"{sender!r} is not a sender address",
                    "write e.g. 'MEAM 620 <meam620@seas.upenn.edu>'")
    for key in ("reply_to",):
        if mail.get(key) and "@" not in parseaddr(mail[key])[1]:
            ctx.add(f"mail.{key}", f"{mail[key]!r} is not an e-mail address", "write e.g. meam620@seas.upenn.edu")
    security = smtp.get("security") or "starttls"
    if smtp.get("username") and not smtp.get("password_env"):
        ctx.add("mail.smtp.username", "a login needs a password",
                "add 'password_env: VARIABLE' naming the environment variable that holds it")
    if smtp.get("password_env") and security == "none" and smtp.get("host") and not _is_loopback(smtp["host"]):
        ctx.add("mail.smtp.security", f"'none' would send the password unencrypted to {smtp['host']}",
                "write 'security: starttls' (port 587) or 'security: ssl' (port 465)")
    ca_file = _existing(base, data, "mail.smtp.ca_file", ctx, kind="file")
    retry = mail.get("retry") or {}
    if None not in (retry.get("first_s"), retry.get("max_s")) and retry["first_s"] > retry["max_s"]:
        ctx.add("mail.retry.max_s", f"{retry['max_s']:g} s is shorter than first_s {retry['first_s']:g} s",
                "make max_s at least first_s")
    if ctx.problems:
        return None
    where = f"{path}:{ctx.lines.get('mail.smtp.password_env', ctx.lines.get('mail.smtp', 1))}"
    return MailSettings(
        sender=sender, reply_to=mail.get("reply_to"), domain=domain,
        subject_tag=mail.get("subject_tag") or f"[{name}]",
        smtp=SmtpSettings(host=smtp["host"], port=int(smtp.get("port") or DEFAULT_PORTS[security]),
                          security=security,
                          username=smtp.get("username") or (parseaddr(sender)[1] if smtp.get("password_env") else None),
                          password_env=smtp.get("password_env"), ca_file=str(ca_file) if ca_file else None,
                          timeout_s=float(smtp["timeout_s"])),
        retry_first_s=float(retry["first_s"]), retry_max_s=float(retry["max_s"]), where=where)


def load_course(path) -> Course:
    """Read and check a course file (and that its roster can be read).

    Inputs: path of the YAML file. Outputs: Course. Raises CourseError listing every
    problem of the file; a roster whose header is unusable is one of them (a roster line
    that is wrong is not: it is reported when the roster is read, and left out).
    """
    path = Path(path).resolve()
    try:
        text = path.read_bytes().decode("utf-8")
    except OSError as exc:
        raise CourseError.single(path, f"cannot read the course file: {exc.strerror or exc}", "check the path") from None
    except UnicodeDecodeError as exc:
        raise CourseError.single(path, f"not UTF-8 text (byte {exc.start})", "save the file as UTF-8") from None
    data, lines = read_yaml(path, text, what="a course file", guide=GUIDE, example="name:, scenarios:, mail:, ...",
                            error=CourseError)
    ctx = Context(lines=lines)
    smtp = (data.get("mail") or {}).get("smtp") if isinstance(data.get("mail"), dict) else None
    if isinstance(smtp, dict) and "password" in smtp:
        ctx.add("mail.smtp.password", "the course file must never hold the password",
                "remove it, put the password in an environment variable and name that variable in "
                "'password_env:'")
        smtp = dict(smtp)
        smtp.pop("password")
        data = {**data, "mail": {**data["mail"], "smtp": smtp}}
    schema = Section(COURSE.doc, {k: v for k, v in COURSE.fields.items() if v is not None})
    clean = check_section(schema, {k: v for k, v in data.items() if k != "scenarios"}, "", ctx)
    base = path.parent
    scenario_dirs = _paths(data, base, ctx)
    if clean is None:
        raise CourseError([(path, p) for p in ctx.problems])
    roster_path = _existing(base, clean, "roster", ctx, kind="file")
    inbox = _existing(base, clean, "inbox", ctx, kind="directory")
    out = _resolve(base, clean["out"]) if clean.get("out") else None
    _check_timezone(clean.get("timezone"), ctx)
    monitor = None
    if clean.get("monitor"):
        m = clean["monitor"]
        if m.get("page"):  # its directory is made when the page is first written, like --out
            monitor = MonitorSettings(page=_resolve(base, m["page"]), url=m.get("url"), label=m["label"],
                                      refresh_s=int(m["refresh_s"]))
    mail = _mail(clean, base, clean.get("name") or "", path, ctx) if clean.get("mail") else None
    if clean.get("mail") and roster_path is None and "roster" not in lines:
        ctx.add("mail", "e-mail is set up but no roster says where it goes",
                "add 'roster: roster.csv' (submission,email per line)")
    if roster_path is not None and roster_path.is_file():
        try:
            read_roster(roster_path)
        except RosterError as exc:
            ctx.add("roster", str(exc))
    if ctx.problems:
        raise CourseError([(path, p) for p in sorted(ctx.problems, key=lambda p: p.line)])
    return Course(path=path, name=clean["name"], scenario_dirs=scenario_dirs, inbox=inbox, out=out,
                  roster_path=roster_path, budget_s=float(clean["budget_s"]), timezone=clean.get("timezone"),
                  monitor=monitor, mail=mail, params_file=clean["params_file"],
                  hidden_feedback=clean["hidden_feedback"], broker=clean.get("broker"),
                  broker_jobs=int(clean["broker_jobs"]))



__all__ = ["Course", "CourseError", "MailSettings", "MonitorSettings", "SmtpSettings", "load_course",
           "DEFAULT_BUDGET_S"]
