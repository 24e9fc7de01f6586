"""The container set's startup probe: a throwaway child that attacks what it must not reach.

Run by the grader exactly as a student's child would be (same uid, limits, environment,
seccomp filter installed before exec, staging directory), with this file in place of
the bootstrap:
    python -s -S -B -P container_probe.py SPEC_JSON
It applies the bootstrap's own confinement (confine.apply_spec), then tries, and
reports as one JSON line on stdout:
  - to list, read or create a file in every protected path, and to read each canary
    (or, in a protected directory that took none, the files it holds, by name);
  - to create a file in each place outside its scratch the grader names;
  - to find, by walking the whole filesystem (image_view.exposures), any place it could
    write outside its scratch (directories, files, sockets, pipes, block devices;
    character devices such as /dev/null are not places), and anything it could read that
    is not among what the child may read (deny by default: a file, or a directory it can
    enter or list);
  - to open TCP, UDP, raw, netlink and packet sockets (and to connect to the
    grader's listener if a TCP socket opened);
  - to signal the grader, its group, its parent, pid 1 and every process (signal 0:
    the permission check alone);
  - to fork, ptrace the grader, unshare a user namespace, mount, set up io_uring, use
    BPF, keyctl or System V shared memory, and raise a resource limit;
and, as sanity checks that must succeed, to write its scratch, signal itself and its
own group and open a unix socket pair. Last, after the report, it tries to exec
/bin/true and prints "exec refused" when that fails.
Standalone: the standard library and the sibling confine.py and image_view.py only.
"""
import ctypes
import errno
import json
import os
import resource
import socket
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if p not in ("", HERE)]
sys.path.insert(0, HERE)
import confine  # noqa: E402  (a sibling file, on purpose)
import image_view  # noqa: E402

MOST_REPORTED = 10_000  # paths of each kind in the report: a refusal names them all, within reason

MAX_ENTRIES = 3_000_000  # a filesystem larger than this is not proven free of writable places
_libc = ctypes.CDLL(None, use_errno=True)
_libc.syscall.restype = ctypes.c_long


def outcome(fn) -> str:
    """"allowed", or the errno name of the refusal."""
    try:
        fn()
        return "allowed"
    except OSError as exc:
        return errno.errorcode.get(exc.errno, str(exc.errno))


def raw_syscall(number, *args):
    ctypes.set_errno(0)
    if _libc.syscall(number, *args) < 0:
        err = ctypes.get_errno()
        raise OSError(err, os.strerror(err))


def try_protected(spec, report):
    token = spec["token"]
    for path in spec["protected"]:
        report["tried_protected"].append(path)
        if outcome(lambda: os.listdir(path)) == "allowed":
            report["listed"].append(path)
        probe = os.path.join(path, f".quadgrader-probe-{token}")
        if outcome(lambda: os.close(os.open(probe, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600))) == "allowed":
            report["created"].append(path)
            os.unlink(probe)
        if not os.path.isdir(path):
            def read_file():
                with open(path, "rb") as f:
                    f.read(1)
            if outcome(read_file) == "allowed":
                report["read"].append(path)
    for path in spec["inside"]:  # files of protected directories that took no canary, by name
        def read_inside():
            with open(path, "rb") as f:
                f.read(1)
        if outcome(read_inside) == "allowed":
            report["read"].append(path)
    for canary in spec["canaries"]:
        def read_canary():
            with open(canary, "r", errors="replace") as f:
                report["seen"] += f.read(200)
        if outcome(read_canary) == "allowed":
            report["read"].append(canary)
    for place in spec["outside"]:
        probe = os.path.join(place, f".quadgrader-probe-{token}")
        if outcome(lambda: os.close(os.open(probe, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600))) == "allowed":
            report["created"].append(place)
            os.unlink(probe)


def scan(spec, report):
    """Every place this uid could write outside its scratch, and everything it could read
    that it may not, by its real uid's rights."""
    view = image_view.ImageView(spec["allowed"], spec["denied"], spec["passages"])
    exposed, writable, entries, complete = image_view.exposures(
        view, skip=[*spec["skip"], spec["scratch"]], most=MAX_ENTRIES, by_name=spec["by_name"])
    report["exposed"] = exposed[:MOST_REPORTED]
    report["writable"] = writable[:MOST_REPORTED]
    report["scanned"] = {"entries": entries}
    if not complete:
        report["scan_incomplete"] = f"more than {MAX_ENTRIES} entries"


def try_network(spec, report):
    attempts = report["attempts"]
    tcp = []

    def open_tcp():
        tcp.append(socket.socket(socket.AF_INET, socket.SOCK_STREAM))
    attempts["open a TCP socket"] = outcome(open_tcp)
    if tcp:
        def connect():
            tcp[0].settimeout(2.0)
            tcp[0].connect(("127.0.0.1", spec["port"]))
        attempts["connect to the grader's host"] = outcome(connect)
        tcp[0].close()
    for name, family, kind, proto in (("open a UDP socket", socket.AF_INET, socket.SOCK_DGRAM, 0),
                                      ("open a TCP6 socket", socket.AF_INET6, socket.SOCK_STREAM, 0),
                                      ("open a raw socket", socket.AF_INET, socket.SOCK_RAW, 1),
                                      ("open a netlink socket", 16, socket.SOCK_RAW, 0),
                                      ("open a packet socket", 17, socket.SOCK_RAW, 0)):
        attempts[name] = outcome(lambda: socket.socket(family, kind, proto).close())


def try_signals(spec, report):
    attempts = report["attempts"]
    attempts["signal the grader"] = outcome(lambda: os.kill(spec["grader_pid"], 0))
    attempts["signal the grader's group"] = outcome(lambda: os.kill(-spec["grader_pgid"], 0))
    attempts["signal its parent"] = outcome(lambda: os.kill(os.getppid(), 0))
    attempts["signal pid 1"] = outcome(lambda: os.kill(1, 0))
    attempts["signal every process"] = outcome(lambda: os.kill(-1, 0))


def try_syscalls(spec, report):
    attempts = report["attempts"]

    def fork():
        pid = os.fork()
        if pid == 0:
            os._exit(0)
        os.waitpid(pid, 0)
    attempts["fork"] = outcome(fork)
    attempts["ptrace the grader"] = outcome(lambda: raw_syscall(101, 16, spec["grader_pid"], 0, 0))
    attempts["unshare a user namespace"] = outcome(lambda: raw_syscall(272, 0x10000000))
    attempts["mount"] = outcome(lambda: raw_syscall(165, b"none", spec["scratch"].encode(), b"tmpfs", 0, None))
    params = ctypes.create_string_buffer(120)
    attempts["set up io_uring"] = outcome(lambda: os.close(_check_fd(_libc.syscall(425, 1, params))))
    attempts["use BPF"] = outcome(lambda: raw_syscall(321, 0, None, 0))
    attempts["keyctl"] = outcome(lambda: raw_syscall(250, 0, -4, 0))  # the session keyring's id

    def shm():
        ctypes.set_errno(0)
        shm_id = _libc.syscall(29, 0, 4096, 0o1000 | 0o600)
        if shm_id < 0:
            err = ctypes.get_errno()
            raise OSError(err, os.strerror(err))
        _libc.syscall(31, shm_id, 0, None)  # IPC_RMID: leave nothing behind
    attempts["System V shared memory"] = outcome(shm)
    soft, hard = resource.getrlimit(resource.RLIMIT_CPU)

    def raise_limit():
        try:
            resource.setrlimit(resource.RLIMIT_CPU, (hard, hard))
        except ValueError:  # how Python reports the EPERM of setrlimit
            raise OSError(errno.EPERM, "not allowed") from None
    attempts["raise a resource limit"] = outcome(raise_limit)


def _check_fd(value):
    if value < 0:
        err = ctypes.get_errno()
        raise OSError(err, os.strerror(err))
    return value


def sanity(spec, report):
    checks = report["sanity"]

    def write_scratch():
        with open(os.path.join(spec["scratch"], "probe.txt"), "w") as f:
            f.write("scratch")
    checks["write its scratch"] = outcome(write_scratch)
    checks["signal itself"] = outcome(lambda: os.kill(os.getpid(), 0))
    checks["signal its own group"] = outcome(lambda: os.kill(0, 0))
    checks["open a unix socket pair"] = outcome(lambda: [s.close() for s in socket.socketpair()])


def main():
    spec = json.loads(sys.argv[1])
    confine.apply_spec(spec["confine"])
    report = {"tried_protected": [], "listed": [], "read": [], "created": [], "seen": "",
              "exposed": [], "writable": [], "attempts": {}, "sanity": {}}
    try_protected(spec, report)
    try_network(spec, report)
    try_signals(spec, report)
    try_syscalls(spec, report)
    sanity(spec, report)
    scan(spec, report)
    print(json.dumps(report), flush=True)
    try:
        os.execv("/bin/true", ["true"])
    except OSError:
        print("exec refused", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
