"""A container-like host for the tests: what Docker gives an autograder container, without Docker.

    python tests/containerlike.py [--exchange DIR] [--world-writable DIR]... -- COMMAND...

Needs root (as a container's grader has). Runs COMMAND with:

  - Docker's default capabilities: the bounding set keeps CHOWN, DAC_OVERRIDE, FSETID,
    FOWNER, MKNOD, NET_RAW, SETGID, SETUID, SETFCAP, SETPCAP, NET_BIND_SERVICE,
    SYS_CHROOT, KILL and AUDIT_WRITE, and nothing else (no SYS_ADMIN, no SYS_PTRACE);
  - a seccomp filter that answers as Docker's default profile does, for a container
    without SYS_ADMIN, the calls that bubblewrap and Landlock need: unshare, setns and
    clone with namespace flags fail with EPERM, clone3 with ENOSYS, mount, umount2,
    pivot_root and the new mount API with EPERM, and the three Landlock calls with EPERM
    (as Docker before its profile allowed them, which leaves the grader without Landlock
    as a kernel older than Landlock ABI 4 would), plus keyctl, add_key, request_key,
    bpf, perf_event_open and userfaultfd, which Docker refuses too;
  - a private mount namespace (a container has one) whose filesystem looks like an
    autograder image after its setup (grader/gradescope/harden.sh) took the world write
    away: fresh tmpfs, mode 0755, on /tmp, /var/tmp, /run/lock and /dev/shm; a minimal
    /dev as Docker makes it (null, zero, full, random, urandom, tty, a private pts);
    what an image would not hold covered by empty directories: every top directory but
    the system's own (SYSTEM_TOPS), so /work, /root, /home, /opt, /mnt, /srv and a runner's
    /check or /builds with every checkout in them, and a checkout below a system directory;
    the venv and the runtime are bound back wherever such a cover, /tmp's included, hid them; the runtime's
    directories above it traversable (0711) as an image with its Python there needs;
  - the project (grader, reference, scenarios, submissions, tests, bench, pyproject.toml)
    copied to /tmp/quadgrader-image, mode 0700 (the image's root-only source), which is
    COMMAND's working directory and PYTHONPATH;
  - the modes an image's setup leaves on what the child may not read (deny by default,
    grader/sandbox/image_view.py): the grader's own harden step applied to the venv, the
    runtime and /usr (every package directory but numpy's, the Java runtimes), each seen
    through an overlay, so that the host's files keep their modes.

--exchange DIR: a host directory, seen inside as /tmp/quadgrader-exchange (for results).
--world-writable DIR: leave DIR world-writable (a fresh tmpfs of mode 1777), as an image
    whose setup did not remove the world write: the grader must then refuse.
--java HOME: a Java runtime (HOME) at Octave's lookup path, as default-jre-headless puts
    one, in a /usr/lib/jvm the image's setup made root-only (tests/recommends_host.py).
--unhardened: skip the harden step, as an image whose setup did not take the read away:
    the grader must then refuse, naming what the child could read.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import os
import shutil
import sys
from pathlib import Path

IMAGE = "/tmp/quadgrader-image"
EXCHANGE = "/tmp/quadgrader-exchange"
REPO = Path(__file__).resolve().parents[1]
# top directories an image needs as they are (the rest are covered): a checkout below one is
# covered alone
SYSTEM_TOPS = {"/usr", "/etc", "/var", "/lib", "/lib32", "/lib64", "/libx32", "/bin", "/sbin", "/boot",
               "/proc", "/sys", "/dev", "/run", "/tmp"}
PROJECT_PARTS = ("grader", "reference", "scenarios", "submissions", "tests", "bench", "pyproject.toml", "README.md")
# Docker's default capability set (moby's defaults): CHOWN 0, DAC_OVERRIDE 1, FOWNER 3,
# FSETID 4, KILL 5, SETGID 6, SETUID 7, SETPCAP 8, NET_BIND_SERVICE 10, NET_RAW 13,
# SYS_CHROOT 18, MKNOD 27, AUDIT_WRITE 29, SETFCAP 31
DOCKER_CAPS = {0, 1, 3, 4, 5, 6, 7, 8, 10, 13, 18, 27, 29, 31}

_libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
_libc.syscall.restype = ctypes.c_long
_CLONE_NEWNS = 0x00020000
_MS_RDONLY, _MS_NOSUID, _MS_NODEV, _MS_REMOUNT, _MS_BIND, _MS_REC, _MS_PRIVATE = 1, 2, 4, 32, 4096, 16384, 1 << 18
OVERLAYS = "/dev/shm"  # a private tmpfs for the overlays' upper layers (covered by /dev later)
_PR_CAPBSET_DROP = 24


def _check(result: int, what: str) -> None:
    if result != 0:
        err = ctypes.get_errno()
        raise OSError(err, f"{what}: {os.strerror(err)}")


def _mount(source, target, fstype, flags, data=None) -> None:
    _check(_libc.mount(None if source is None else os.fsencode(source), os.fsencode(target),
                       None if fstype is None else fstype.encode(), flags,
                       None if data is None else data.encode()), f"mount {target}")


def _tmpfs(target: str, mode: int, size: str = "64m") -> None:
    _mount("tmpfs", target, "tmpfs", _MS_NOSUID | _MS_NODEV, f"mode={mode:o},size={size}")


def _bind(fd: int, target: str, readonly: bool) -> None:
    """Bind what fd names (opened before its path was covered) onto target."""
    source = f"/proc/self/fd/{fd}"
    _mount(source, target, None, _MS_BIND | _MS_REC)
    if readonly:
        _mount(None, target, None, _MS_REMOUNT | _MS_BIND | _MS_RDONLY)


def _makedirs(path: str, mode: int) -> None:
    """Create path's missing directories, each with mode (not masked by the umask)."""
    parts = Path(path).parts
    for i in range(2, len(parts) + 1):
        d = os.path.join(*parts[:i])
        if not os.path.isdir(d):
            os.mkdir(d)
            os.chmod(d, mode)


def _keep(path: str) -> int:
    return os.open(path, os.O_PATH | os.O_CLOEXEC)


def _minimal_dev(world_writable: set) -> None:
    """/dev as Docker builds it: a few character devices, a private pts, an shm."""
    nodes = {name: _keep(f"/dev/{name}") for name in ("null", "zero", "full", "random", "urandom", "tty")
             if os.path.exists(f"/dev/{name}")}
    _tmpfs("/dev", 0o755, "1m")
    for name, fd in nodes.items():
        open(f"/dev/{name}", "w").close()
        _bind(fd, f"/dev/{name}", readonly=False)
        os.close(fd)
    os.mkdir("/dev/pts", 0o755)
    _mount("devpts", "/dev/pts", "devpts", _MS_NOSUID, "newinstance,ptmxmode=0666,mode=620")
    os.symlink("pts/ptmx", "/dev/ptmx")
    os.symlink("/proc/self/fd", "/dev/fd")
    for i, name in enumerate(("stdin", "stdout", "stderr")):
        os.symlink(f"/proc/self/fd/{i}", f"/dev/{name}")
    os.mkdir("/dev/shm")
    _tmpfs("/dev/shm", 0o1777 if "/dev/shm" in world_writable else 0o755)


def private_mount_namespace() -> None:
    """This process in a mount namespace of its own: nothing mounted from now on reaches the host."""
    _check(_libc.unshare(_CLONE_NEWNS), "unshare(CLONE_NEWNS)")
    _mount("none", "/", None, _MS_REC | _MS_PRIVATE)


def harden_through_overlays(tops: list) -> None:
    """The image's setup (grader/gradescope/harden.sh) below each of tops, through overlays:
    the modes change above, the host's files below keep theirs. Only what it changes is
    overlaid (the venv, the runtime, each denied directory of /usr: an overlay slows every
    look through it), and a change anywhere else stops the launcher, never the host."""
    from grader.sandbox.harden import image_view
    from grader.sandbox.image_view import harden
    view = image_view()
    overlaid = [t for t in tops if t != "/usr"] + [d for d in view.denied if d.startswith("/usr/") and os.path.isdir(d)]
    _tmpfs(OVERLAYS, 0o700)
    for i, tree in enumerate(overlaid):
        upper, work = f"{OVERLAYS}/{i}/upper", f"{OVERLAYS}/{i}/work"
        os.makedirs(upper)
        os.makedirs(work)
        _mount("overlay", tree, "overlay", 0, f"lowerdir={tree},upperdir={upper},workdir={work}")

    def on_an_overlay(path: str, mode: int) -> None:
        if not any(path == t or path.startswith(t + "/") for t in overlaid):
            raise RuntimeError(f"containerlike: the harden step would change the host's {path}")
        os.chmod(path, mode)
    harden(view, tops, act=on_an_overlay)


def build_filesystem(world_writable: set, exchange: str | None, java: str | None = None,
                     hardened: bool = True) -> None:
    private_mount_namespace()
    venv = os.path.realpath(sys.prefix)
    runtime = os.path.realpath(sys.base_prefix)
    trees = ["/usr"] + [t for t in (runtime, venv) if not t.startswith("/usr/") and t != "/usr"]
    if hardened:
        harden_through_overlays(trees)
    if java:
        import recommends_host
        recommends_host.place_java(java, 0o700)
    kept = {"venv": _keep(venv), "runtime": _keep(runtime), "repo": _keep(str(REPO))}
    if exchange:
        kept["exchange"] = _keep(exchange)
    _tmpfs("/tmp", 0o1777 if "/tmp" in world_writable else 0o755, "3g")
    os.mkdir(IMAGE, 0o700)
    repo = Path(f"/proc/self/fd/{kept['repo']}")  # the checkout, even where /tmp's cover hid it
    for part in PROJECT_PARTS:
        source = repo / part
        if source.is_dir():
            shutil.copytree(source, Path(IMAGE) / part, symlinks=True,
                            ignore=shutil.ignore_patterns("__pycache__", ".pytest_cache"))
        elif source.exists():
            shutil.copy2(source, Path(IMAGE) / part)
    if exchange:
        os.mkdir(EXCHANGE, 0o700)
        _bind(kept["exchange"], EXCHANGE, readonly=False)
    fresh = ("/tmp", "/var/tmp", "/run/lock")  # each a fresh tmpfs: what lay below is hidden
    for top in fresh[1:]:
        if os.path.isdir(top) and not os.path.islink(top):
            _tmpfs(top, 0o1777 if top in world_writable else 0o755)
    # every top directory an image does not need as it is (/work, /root, /home, /opt, a
    # runner's /check or /builds, with every checkout and cache in them) is the host's, not
    # the image's; a checkout below a system directory (/usr/src/...) is covered alone
    covers = sorted(str(top) for top in Path("/").iterdir()
                    if top.is_dir() and not top.is_symlink() and str(top) not in SYSTEM_TOPS)
    checkout = os.path.realpath(REPO)
    hidden = tuple(top + "/" for top in (*fresh, *covers))
    if not (checkout + "/").startswith(hidden):
        covers.append(checkout)
        hidden += (checkout + "/",)
    for top in covers:
        # 0711 where the venv or the runtime is bound back below: traversed, never listed
        holds_ours = venv.startswith(top + "/") or runtime.startswith(top + "/")
        _tmpfs(top, 0o711 if holds_ours else 0o755, "16m")
    # a file at the top is the host's too (an image has none): an empty root-only one over it
    empty = f"{OVERLAYS}/empty"
    os.close(os.open(empty, os.O_WRONLY | os.O_CREAT, 0o600))
    for top in Path("/").iterdir():
        if top.is_file() and not top.is_symlink():
            _mount(empty, str(top), None, _MS_BIND)
    # the venv and the runtime come back wherever a fresh tmpfs or a cover hid them (a
    # checkout under /tmp, as a CI runner may make, or below a covered top directory)
    for name, path in (("venv", venv), ("runtime", runtime)):
        if path.startswith(hidden):
            _makedirs(path, 0o711)
            _bind(kept[name], path, readonly=True)
    _minimal_dev(world_writable)
    for fd in kept.values():
        os.close(fd)


def drop_capabilities() -> None:
    last = int(Path("/proc/sys/kernel/cap_last_cap").read_text())
    for cap in range(last + 1):
        if cap not in DOCKER_CAPS:
            _check(_libc.prctl(_PR_CAPBSET_DROP, cap, 0, 0, 0), f"dropping capability {cap}")


# -- Docker's answers, as a seccomp filter ---------------------------------------------------
_EPERM_CALLS = {"unshare": 272, "setns": 308, "mount": 165, "umount2": 166, "pivot_root": 155,
                "open_tree": 428, "move_mount": 429, "fsopen": 430, "fsconfig": 431, "fsmount": 432,
                "fspick": 433, "mount_setattr": 442, "landlock_create_ruleset": 444,
                "landlock_add_rule": 445, "landlock_restrict_self": 446, "keyctl": 250, "add_key": 248,
                "request_key": 249, "bpf": 321, "perf_event_open": 298, "userfaultfd": 323}
_CLONE, _CLONE3 = 56, 435
_NAMESPACE_FLAGS = 0x7E020000  # CLONE_NEWNS | NEWCGROUP | NEWUTS | NEWIPC | NEWUSER | NEWPID | NEWNET
_ALLOW, _EPERM, _ENOSYS = 0x7FFF0000, 0x00050000 | 1, 0x00050000 | 38


def docker_like_filter() -> list:
    """(code, jt, jf, k) instructions; jumps are relative, resolved from labels."""
    ld, jeq, jset, ret = 0x20, 0x15, 0x45, 0x06
    prog, fixups, labels = [], [], {}

    def op(code, k=0, jt=None, jf=None):
        prog.append([code, 0, 0, k])
        fixups.extend((len(prog) - 1, i, t) for i, t in ((1, jt), (2, jf)) if t is not None)

    op(ld, 4)                                   # arch
    op(jeq, 0xC000003E, jf="eperm")
    op(ld, 0)                                   # syscall number
    op(jeq, _CLONE3, jt="enosys")
    op(jeq, _CLONE, jt="clone")
    for nr in sorted(_EPERM_CALLS.values()):
        op(jeq, nr, jt="eperm")
    op(ret, _ALLOW)
    labels["clone"] = len(prog)
    op(ld, 16)                                  # clone's flags, low word
    op(jset, _NAMESPACE_FLAGS, jt="eperm")
    op(ret, _ALLOW)
    labels["eperm"] = len(prog)
    op(ret, _EPERM)
    labels["enosys"] = len(prog)
    op(ret, _ENOSYS)
    for index, which, target in fixups:
        prog[index][which] = labels[target] - index - 1
    return [tuple(p) for p in prog]


def install_filter(prog: list) -> None:
    class SockFilter(ctypes.Structure):
        _fields_ = [("code", ctypes.c_ushort), ("jt", ctypes.c_ubyte), ("jf", ctypes.c_ubyte),
                    ("k", ctypes.c_uint)]

    class SockFprog(ctypes.Structure):
        _fields_ = [("len", ctypes.c_ushort), ("filter", ctypes.POINTER(SockFilter))]

    filters = (SockFilter * len(prog))(*[SockFilter(*p) for p in prog])
    fprog = SockFprog(len(prog), filters)
    # root with SYS_ADMIN still in its effective set: no no_new_privs (Docker sets none either)
    _check(_libc.syscall(317, 1, 0, ctypes.byref(fprog)), "seccomp(SECCOMP_SET_MODE_FILTER)")


def main(argv: list) -> int:
    if "--" not in argv:
        print(__doc__, file=sys.stderr)
        return 2
    options, command = argv[:argv.index("--")], argv[argv.index("--") + 1:]
    world_writable, exchange, java, hardened = set(), None, None, True
    it = iter(options)
    for opt in it:
        if opt == "--world-writable":
            world_writable.add(next(it))
        elif opt == "--exchange":
            exchange = os.path.realpath(next(it))
        elif opt == "--java":
            java = os.path.realpath(next(it))
        elif opt == "--unhardened":
            hardened = False
        else:
            print(f"containerlike: unknown option {opt}", file=sys.stderr)
            return 2
    if os.geteuid() != 0 or not command:
        print("containerlike: needs root and a command", file=sys.stderr)
        return 2
    build_filesystem(world_writable, exchange, java, hardened)
    drop_capabilities()
    install_filter(docker_like_filter())
    os.chdir(IMAGE)
    env = dict(os.environ, PYTHONPATH=IMAGE)
    env.pop("TMPDIR", None)
    os.execvpe(command[0], command, env)
    return 127


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
