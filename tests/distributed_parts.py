"""The real parts of the distributed tests: a redis-server on loopback and `grader worker` processes.

A redis-server is started with a password and append-only persistence in a temporary
directory; each worker runs in its own working directory, in its own session so that a
test can kill it (and its pool and gradings) at once with SIGKILL, as a machine dies.
"""
from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PASSWORD = "pw-of-the-tests"
SCENARIOS = ROOT / "tests" / "fixtures" / "distributed"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def env(**extra) -> dict:
    out = {k: v for k, v in os.environ.items() if not k.startswith("QUADGRADER_")}
    out["PYTHONPATH"] = str(extra.pop("pythonpath", ROOT))
    out.update(extra)
    return out


class Redis:
    """redis-server on 127.0.0.1:port, requirepass PASSWORD, appendonly in directory."""

    def __init__(self, directory: Path, port: int | None = None, fsync: str = "always", tls: bool = False):
        self.fsync = fsync  # always: nothing acknowledged is lost; everysec: the production default
        self.tls = tls      # TLS only, with a certificate of a certificate authority made here (ca.pem)
        self.directory = Path(directory)
        self.directory.mkdir(parents=True, exist_ok=True)
        self.port = port or free_port()
        self.process = None
        self.start()

    def make_certificates(self) -> list[str]:
        """A certificate authority and a server certificate for 127.0.0.1 (openssl); redis-server's TLS options."""
        d = self.directory
        run = lambda *a: subprocess.run(["openssl", *a], cwd=d, check=True, capture_output=True)  # noqa: E731
        key = ["-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes"]  # quick to make
        run("req", "-x509", *key, "-keyout", "ca.key", "-out", "ca.pem", "-days", "2", "-subj", "/CN=quadgrader test CA")
        run("req", *key, "-keyout", "server.key", "-out", "server.csr", "-subj", "/CN=127.0.0.1")
        (d / "ext").write_text("subjectAltName=IP:127.0.0.1\n")
        run("x509", "-req", "-in", "server.csr", "-CA", "ca.pem", "-CAkey", "ca.key", "-CAcreateserial",
            "-out", "server.pem", "-days", "2", "-extfile", "ext")
        return ["--port", "0", "--tls-port", str(self.port), "--tls-cert-file", str(d / "server.pem"),
                "--tls-key-file", str(d / "server.key"), "--tls-ca-cert-file", str(d / "ca.pem"),
                "--tls-auth-clients", "no"]

    def start(self) -> None:
        ports = self.make_certificates() if self.tls else ["--port", str(self.port)]
        self.process = subprocess.Popen(
            [shutil.which("redis-server"), *ports, "--bind", "127.0.0.1",
             "--requirepass", PASSWORD, "--appendonly", "yes", "--appendfsync", self.fsync,
             "--dir", str(self.directory), "--save", ""],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline:
            try:
                with socket.create_connection(("127.0.0.1", self.port), timeout=0.2):
                    return
            except OSError:
                time.sleep(0.05)
        raise RuntimeError("redis-server did not start")

    def url(self, db: int = 0, password: str | None = PASSWORD) -> str:
        auth = f":{password}@" if password else ""
        if self.tls:
            return f"rediss://{auth}127.0.0.1:{self.port}/{db}?ssl_ca_certs={self.directory / 'ca.pem'}"
        return f"redis://{auth}127.0.0.1:{self.port}/{db}"

    def client(self, db: int = 0):
        import redis
        return redis.Redis(host="127.0.0.1", port=self.port, db=db, password=PASSWORD)

    def stop(self, how=signal.SIGTERM) -> None:
        if self.process and self.process.poll() is None:
            self.process.send_signal(how)
            self.process.wait(timeout=10)


class Worker:
    """One `grader worker` process in its own directory (and session)."""

    def __init__(self, directory: Path, url: str, *extra: str, pythonpath: Path = ROOT):
        self.directory = Path(directory)
        self.directory.mkdir(parents=True, exist_ok=True)
        self.log = self.directory / "worker.log"
        with open(self.log, "wb") as out:
            self.process = subprocess.Popen(
                [sys.executable, "-m", "grader", "worker", "--broker", url, "--concurrency", "1", *extra],
                cwd=self.directory, env=env(pythonpath=pythonpath), stdout=out, stderr=subprocess.STDOUT,
                start_new_session=True)

    def wait_ready(self, timeout_s: float = 30) -> "Worker":
        """Until the worker says it takes tasks (its pool started)."""
        deadline = time.monotonic() + timeout_s
        while b": ready" not in self.log.read_bytes():
            if self.process.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError("the worker did not start: " + self.log.read_text(errors="replace")[-2000:])
            time.sleep(0.05)
        return self

    def depth(self) -> int:
        """How many levels of processes run below the worker: 1 for its idle pool, 2 or more
        while a grading runs (pool process -> grading process -> the student's sandbox)."""
        deepest, todo = 0, [(self.process.pid, 0)]
        while todo:
            pid, level = todo.pop()
            deepest = max(deepest, level)
            try:
                for task in os.listdir(f"/proc/{pid}/task"):
                    with open(f"/proc/{pid}/task/{task}/children") as f:
                        todo += [(int(x), level + 1) for x in f.read().split()]
            except OSError:
                continue
        return deepest

    def children(self) -> list[int]:
        """The worker's own child processes (its pool)."""
        with open(f"/proc/{self.process.pid}/task/{self.process.pid}/children") as f:
            return [int(x) for x in f.read().split()]

    def grading(self) -> bool:
        """Whether a grading runs under this worker."""
        return self.depth() >= 2

    def kill(self) -> None:
        try:
            os.killpg(self.process.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.process.wait(timeout=10)

    def stop(self) -> None:
        if self.process.poll() is None:
            self.kill()


def grade(args: list[str], cwd: Path, **extra_env) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "grader", "grade", *args], cwd=cwd, env=env(**extra_env),
                          capture_output=True, text=True, timeout=120)


def without_timing(results: dict) -> dict:
    """results.json less what differs from run to run by the clock, and the worker record."""
    out = {k: v for k, v in results.items() if k != "worker"}
    out["scenarios"] = []
    for s in results["scenarios"]:
        s = dict(s)
        s["run"] = {k: v for k, v in (s.get("run") or {}).items()
                    if k not in ("cpu_s", "wall_s", "max_rss_mb", "call_ms_median", "call_ms_max")}
        s["metrics"] = {k: v for k, v in (s.get("metrics") or {}).items()
                        if not k.startswith("controller_ms") and not k.startswith("trajectory_ms")}
        out["scenarios"].append(s)
    return out
