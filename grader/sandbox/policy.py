"""THE isolation policy of the sandboxed child, in one place.

The contract for student code is one, whatever layer set enforces it (bubblewrap, Landlock
with seccomp, the container set) and whatever the host has installed: a grade must not
depend on the machine that computed it. grader/kit/STUDENT_GUIDE.md says it to students.

  A submission may
    read       its own files (the submission, read-only) and its language's runtime:
               Python with numpy, or GNU Octave with its control package;
    write      in its working directory, the scratch (also HOME and TMPDIR), up to the
               scratch cap: Limits.file_size_mb per file (RLIMIT_FSIZE), Limits.scratch_mb
               and SCRATCH_MAX_ENTRIES in all (the grader's measure, scratch_cap below);
               past it the run ends with output_limit;
    threads    start threads (RLIMIT_NPROC counts them).
  A submission may not, with the same answer in every layer set:
    programs   fork, exec or start any program: the filter refuses fork, vfork, clone of
               a process and execve with EPERM. Python's os.fork, os.exec*, os.system,
               os.posix_spawn and subprocess raise "PermissionError: [Errno 1] os.fork is
               not available to submissions: a submission is one process and starts no
               program (threads are fine)"; Octave's system, unix, dos, popen, popen2,
               fork and exec raise "system is not available to submissions (controller.m
               line 12): a submission is one process and starts no program". Why one
               process: every rlimit binds one process, so a forked tree would multiply
               the memory, CPU and open-file limits (and the deleted files that escape the
               scratch measure), and without a pid namespace a descendant in a session of
               its own outlives the group kill; bubblewrap's pid namespace could contain
               a tree, but a verdict must not depend on the layer set.
    network    open any socket but AF_UNIX (no TCP, UDP, raw, netlink or packet socket).
    signals    signal any process but itself (and its own process group, which is
               itself), nor SIGKILL even itself, so that a SIGKILL the grader did not
               send is never the student's ("Two graders on one host" below).
    secrets    read anything of the grader, the course or other students: the grader's
               files, the answer keys, the scenarios (hidden ones too), reports, results,
               the queue's inbox and database, a course file and its roster.
    the rest   change a file's owner, mode, times or attributes, raise a limit, mount,
               unshare, setns, ptrace, use io_uring, BPF, perf, keyctl, System V IPC or
               POSIX queues (confine.py's filter).
    the host   depend on what the host has installed: its Java runtimes, its Python
               packages and its Octave packages but control are never readable
               (hidden_system_dirs), so Octave's Java calls raise "Java is not available
               to submissions (controller.m line 12): javaMethod needs a Java virtual
               machine, and submissions get none" on a host with Java as on one without,
               and pkg load of another package "the signal package is not available to
               submissions (...)"; graphics do nothing and report no toolkit, gnuplot
               installed or not; no startup file is read; and the BLAS is the reference
               one ("Octave children" below).
  Outside the contract: the system's own files (/etc/passwd, /etc/hostname) hold nothing of
  the course; a layer set may show them or not (bubblewrap shows /etc's library cache
  alone, Landlock none of /etc, the container set an image's world-readable files), and a
  submission must not need them.

Layers, from the outside in:

  rlimits      CPU seconds, address space, file size, open files, no core dumps,
               process count: a runaway child hits a wall instead of the host.
  session      the child gets its own session and process group, so the whole
               group can be killed at the end of every run; PR_SET_PDEATHSIG (set
               after the uid change, which would clear it) kills it with the grader.
  clean_env    no variable of the grader's environment reaches the child.
  private_cwd  the child's working directory is its scratch.
  uid_drop     when the grader runs as root, the child runs as an unprivileged uid,
               one per concurrent slot (62000 + slot), since RLIMIT_NPROC counts
               per uid and a leftover process can be found by its uid. A lock file
               reserves the uid for the run, so two graders on one host never share
               one; claiming it ends anything a dead grader left running as it.
  scratch_cap  the scratch is a directory of the run's staging on the host's disk, in
               every layer set (the container set cannot mount a tmpfs, and the cap must
               mean the same everywhere). RLIMIT_FSIZE caps each file; while it waits for
               the child, the grader measures the scratch (and deleted files the child
               still holds open) when inotify reports a change, at most every
               SCRATCH_CHECK_S, and every quarter second in any case, and ends the run
               past scratch_mb or SCRATCH_MAX_ENTRIES entries (what the child writes in
               between overshoots the cap).
  seccomp      confine.py's one filter, in every layer set (the bootstrap, or the Octave
               launcher, applies it to itself; the container set also installs it before
               exec): no socket but AF_UNIX, no fork or exec, no signal outside itself, no
               SIGKILL, no ptrace, no raising a limit, no metadata change, no mounts,
               namespaces, io_uring, BPF or kernel modules.
  bwrap        bubblewrap: new user, mount, pid, network, ipc, uts and cgroup
               namespaces; a read-only root that holds only read-only binds of the
               Python runtime and /usr (their hidden directories, hidden_system_dirs,
               covered by empty tmpfs),
               numpy, the four bootstrap files (bootstrap, protocol, confine,
               student_api) and the submission; the scratch bound at /scratch, the only
               writable place; a private loopback and no other network; no
               capabilities; no nested user namespaces; the interpreter is the pid
               namespace's init, so everything in it dies with it, and it dies
               with bwrap, which dies with the grader.
  cpu_pin      parent and child on one CPU: a round trip on one core is several
               times cheaper than across cores.

  landlock     (hosts without usable user namespaces, see confine.py) the child may
               read only the runtime without its hidden directories, numpy, the
               bootstrap files and the submission, and read and write only its scratch;
               no TCP; no signals to processes outside it.

Time blocked on the disk: a call's deadline is for the student's code, not for a busy
machine. Time the child or the grader spent queued for a CPU is not counted against the
call (child.py's QueueClock), and neither is time the child's main thread spent blocked in
the kernel on the disk (state D: writeback throttling, a read from the disk, the file
system's journal), read from its state every DISK_SAMPLE_S while a call runs (child.py's
DiskClock). A 1 GB write is the student's doing, and the contract bounds
what it may write (RLIMIT_FSIZE, the scratch cap); how long a shared disk takes to take it
is not the student's, and would otherwise turn the same write into timeout on a busy
machine and into a pass on a quiet one. What a submission gains by blocking on purpose
(fsync in a loop) is bounded by the run's wall-time limit (run_wall_s), which no credit
extends: such a call still ends in timeout. The run record says what was forgiven
(queued_credit_s, disk_credit_s).

Two graders on one host: a slot uid is claimed by a lock file under UID_LOCK_DIR, which
keeps two graders that share it (one machine, one container) from sharing a uid. Two
containers on one Docker host share the kernel's uids (without user-namespace remapping)
but not each other's /run, so they can pick the same slot uid. What that allows:
  - RLIMIT_NPROC counts every process and thread of the uid in the kernel, both
    containers' together: a child that starts threads up to its limit in one can make the
    other's child fail to start (the grader then cannot start it: ungradable) or fail to
    start a thread (a RuntimeError in that student's code, which the grader cannot tell
    from the student's own). It is the one way two students' grades can touch: with fork
    refused a child is one process, so it takes a student who starts dozens of threads.
  - claim_uid's sweep, and the end-of-run sweep, SIGKILL every process of the uid the
    grader can see: a grader in the host's pid namespace (or in a container that shares
    it) ends the other container's child of that uid.
  A child cannot SIGKILL itself (the filter refuses it), so a child that died by a SIGKILL
  the grader did not send (not its CPU limit's) was ended by someone else: another grader
  sharing its uid, an administrator, or the kernel's out-of-memory killer. That run is
  ungradable, with the reason (remote_pilot.py), never the student's crashed. To rule the
  sharing out: user-namespace remapping for the containers (Docker's userns-remap,
  rootless Podman), or one grader per kernel.

The container set, for graders inside an unprivileged container (Gradescope, Docker,
Kubernetes: bwrap is refused its namespaces, Landlock is absent or older than ABI 4),
rests on the container running the grader as root:

  uid_drop           the slot's unprivileged uid (as above), RLIMIT_NPROC binding it:
                     the child reads only what any uid may read, and can signal,
                     trace or keep alive nothing of root's.
  container_seccomp  the filter installed between the uid drop and exec, so it holds for
                     any program the child is (a Python bootstrap or a launcher that execs
                     another interpreter), exec allowed for that one exec: NO_NEW_PRIVS
                     (set with the filter) makes a setuid or file-capability binary gain
                     nothing, so a launcher may exec its interpreter (Octave's does). The
                     bootstrap and the launcher stack the same filter without execve.
  fs_permissions     the run's staging directory is root:<slot gid> mode 0750: only
                     this slot traverses it. It holds the bootstrap files, a root-owned
                     copy of the submission (symlinks copied as links, so they resolve
                     with the child's own rights) and the scratch, the slot uid's own,
                     mode 0700. Every other slot's staging, and every protected path
                     (protect()), is out of reach by mode.
  scratch_cap        as in every layer set.
  probe              before grading, a throwaway child under exactly these layers
                     (container_check.py, container_probe.py) walks the whole filesystem
                     as the slot uid, deny by default (image_view.py): outside the
                     system's own trees and the runtime it needs (IMAGE_SYSTEM_TREES,
                     image_allowed), and inside them in hidden_system_dirs and
                     IMAGE_DENIED, no file may be readable and no directory enterable
                     (the grader's checkout with .git, submissions/ and reports/, a
                     stray copy of an answer key, a venv's other packages, the Java
                     runtimes); entries of directories it may enter but not list are
                     tried by the names root sees. It tries to read a canary beside every
                     protected path, wherever it is (the checkout, the hidden scenarios,
                     the grader's own files, report and results directories, the queue's
                     inbox and database, a course file and its roster, the submissions'
                     originals), to list them and create files in them; to open TCP,
                     UDP, raw and netlink sockets, to signal the grader, pid 1 and
                     everything (-1), to fork, exec, ptrace, unshare and mount; and it
                     looks for any place it could write outside its scratch (/tmp,
                     /var/tmp, /dev/shm, /run/lock, ...). The set is offered only when
                     every attempt fails (strict_possible), the refusal names every path
                     and call that did not, and every run record carries the probe's
                     result. An image's setup passes it with grader/gradescope/harden.sh
                     ROOT --system (python -m grader.sandbox.harden: the same view,
                     applied).

  What it does not stop: the boundary is the image's permissions, not a private view.
  World-readable files of the system's own trees stay readable (/etc/passwd, the runtime);
  /proc shows every process of the container with its command line; abstract unix
  sockets of the container's network namespace stay reachable (seccomp cannot read a
  socket address); timing side channels stay open; where containers share a host
  without user-namespace remapping, a slot uid is shared with theirs ("Two graders on
  one host" above); the scratch measure misses a file
  the child mapped and deleted (bounded by RLIMIT_AS) and, where the grader lacks
  CAP_SYS_PTRACE as in Docker's default, deleted files and memfds it holds open
  (bounded by open_files x file_size_mb, 1 GiB by default); and the kernel is shared
  with the host.

  octave       (Matlab submissions, the section "Octave children" below) the same
               layers around octave-cli instead of the Python interpreter: under bwrap
               /usr holds Octave and its packages, and the only other binds are the
               shared-library links of /etc/alternatives and the Python runtime of the
               launcher; a trusted launcher (octave_launch.py) applies the filter (and,
               without namespaces, Landlock) to itself and then becomes octave-cli,
               which is then the one program that process can execute (Octave's exec,
               system, popen and fork are refused).

Without bwrap, Landlock ABI 4+ and seccomp together, or the container set, give the
filesystem and network isolation strict mode demands. With none, the sandbox is "weak" (rlimits,
session, clean env, private cwd, uid drop where possible) and strict mode refuses
to run: the weak layer keeps the student from nothing it could read or reach as
the grader's uid, a setsid'd grandchild can outlive the run unless the uid was
dropped (the end-of-run sweep finds it by uid), and as root with the runtime under
a mode-700 directory the uid cannot be dropped and RLIMIT_NPROC does not bind root.
It is meant for students testing their own code.

Running as root, bwrap as the dropped uid could not reach a runtime under a
mode-700 directory such as /root (bwrap resolves bind sources with the caller's
permissions). So the launch first enters a private mount namespace while still
root and binds the runtime, numpy and the submission onto empty directories of a
per-run staging directory (mode 755); bwrap, now running as the slot's uid,
binds those onto their places in the sandbox. The staging mounts exist only in
that namespace and vanish with the child.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import functools
import json
import os
import resource
import shutil
import signal
import site
import stat
import subprocess
import sys
import sysconfig
from dataclasses import dataclass, field
from pathlib import Path

from . import confine
from .limits import Limits

UID_BASE = 62000           # slot uids: 62000 + slot, unused by Debian (which allocates below 60000)
INSIDE_ROOT = "/quadgrader"   # the bootstrap files inside the sandbox
INSIDE_SUBMISSION = "/submission"
INSIDE_SCRATCH = "/scratch"  # under bwrap; elsewhere the scratch keeps its host path
BOOTSTRAP_FILES = ("bootstrap.py", "protocol.py", "confine.py")

# The only environment the child gets (HOME and TMPDIR, the scratch, are added per run).
# PATH names no directory: nothing can be executed (seccomp), so what looks a program up
# (shutil.which, Octave's test for gnuplot) finds the same nothing on every host.
# PYTHONHASHSEED=0: same hashing every run (determinism); the thread variables keep BLAS
# in one thread (speed on one pinned CPU).
CHILD_ENV = {
    "PATH": "",
    "LANG": "C.UTF-8",
    "PYTHONHASHSEED": "0",
    "PYTHONDONTWRITEBYTECODE": "1",
    "PYTHONIOENCODING": "utf-8",
    "OMP_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
}
# -s: no user site; -S: no site-packages (numpy comes from the one bound directory);
# -B: no .pyc written into the read-only submission; -P: the script's directory is
# not prepended by Python (the bootstrap sets sys.path itself); -u: unbuffered
# stdout/stderr, so what the student printed before a failure is not lost with the
# child. Not -I: it would drop PYTHONHASHSEED too.
PYTHON_FLAGS = ("-s", "-S", "-B", "-P", "-u")

_CLONE_NEWNS = 0x00020000
_MS_RDONLY, _MS_REMOUNT, _MS_BIND, _MS_REC, _MS_PRIVATE = 1, 32, 4096, 16384, 1 << 18
_PR_SET_PDEATHSIG = 1
_libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)


class SandboxUnavailable(RuntimeError):
    """The grader cannot build the sandbox (a grader-side failure: the run is ungradable)."""


def bwrap_path() -> str | None:
    return shutil.which("bwrap")


def running_as_root() -> bool:
    return os.geteuid() == 0


def slot_uid(slot: int) -> int:
    return UID_BASE + int(slot)


UID_LOCK_DIR = "/run/quadgrader-uids" if os.path.isdir("/run") else "/tmp/quadgrader-uids"
UID_RANGES = 30  # slot uids tried: 62000 + slot + 1000 k, k < UID_RANGES


def claim_uid(slot: int) -> tuple:
    """An unprivileged uid for this slot that no other grader process on the host holds.

    Several graders (or test suites) may run on one host with the same slot numbers;
    a uid is held through an exclusive lock file for the whole run, so its process
    limit and the end-of-run sweep of its processes concern this run alone.
    Outputs: (uid, lock fd to close at the end of the run).
    """
    import fcntl
    os.makedirs(UID_LOCK_DIR, mode=0o700, exist_ok=True)
    for k in range(UID_RANGES):
        uid = slot_uid(slot) + 1000 * k
        fd = os.open(f"{UID_LOCK_DIR}/{uid}.lock", os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o600)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            continue
        # Held by no live grader that shares these locks, so whatever still runs as this uid
        # was left by a grader that died (e.g. killed while bwrap was still setting up): end
        # it. (A grader in another container shares the uid, not the locks: "Two graders
        # on one host" in the module's docstring.)
        sweep_uid(uid)
        return uid, fd
    raise SandboxUnavailable(f"no free sandbox uid for slot {slot}: {UID_RANGES} graders hold them")


def sweep_uid(uid: int) -> None:
    """SIGKILL every process of uid this grader can see."""
    for pid in uid_processes(uid):
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


def interpreter() -> str:
    """The real interpreter binary (not a venv's symlink, whose pyvenv.cfg would pull in the venv)."""
    return os.path.realpath(sys.executable)


def runtime_prefix() -> str:
    return os.path.realpath(sys.base_prefix)


# The packages a Python child may import besides the standard library: numpy for every form;
# the flightsim form's course environment has scipy too (its simulator and nearly every real
# SE3Control import scipy.spatial.transform), which the plain-function form never had.
PACKAGES = {"python": ("numpy",), "flightsim": ("numpy", "scipy")}


def numpy_dirs(packages=("numpy",)) -> list[str]:
    """Each package's directory and its bundled libraries (numpy.libs, scipy.libs), nothing else.

    packages: the names, PACKAGES of the child's form (numpy alone by default)."""
    import importlib
    out = []
    for name in packages:
        pkg = os.path.dirname(os.path.realpath(importlib.import_module(name).__file__))
        out.append(pkg)
        libs = pkg + ".libs"
        if os.path.isdir(libs):
            out.append(libs)
    return out


def hidden_package_dirs() -> list[str]:
    """Every site-packages/dist-packages directory inside the bound runtime trees.

    A tmpfs is laid over each, so neither the grader (even when installed
    non-editable) nor any other installed package is readable from the child.
    """
    candidates = set(site.getsitepackages()) | {sysconfig.get_paths()["purelib"],
                                                sysconfig.get_paths()["platlib"]}
    version = f"python{sys.version_info.major}.{sys.version_info.minor}"
    for root in (runtime_prefix(), "/usr", "/usr/local"):
        for sub in (f"lib/{version}/site-packages", f"lib/{version}/dist-packages",
                    "lib/python3/dist-packages"):
            candidates.add(os.path.join(root, sub))
    bound = _bound_trees()
    return sorted(p for p in {os.path.realpath(c) for c in candidates}
                  if os.path.isdir(p) and any(p == b or p.startswith(b + "/") for b in bound))


# What a host may or may not have installed, which would make a grade depend on it: a Java
# runtime (Octave's Java calls start a virtual machine on one host and fail on another,
# where Debian's recommends bring one with octave) and Octave packages other than control
# (octave-signal and the like). Hidden in every layer set, as the Python packages are.
JAVA_HOMES = ("/usr/lib/jvm", "/usr/lib64/jvm", "/usr/java", "/usr/local/java", "/usr/local/lib/jvm")
OCTAVE_PACKAGE_TREES = ("/usr/share/octave/packages", "/usr/lib/*/octave/packages",
                        "/usr/local/share/octave/packages", "/usr/local/lib/*/octave/packages")
OCTAVE_PACKAGE_KEPT = "control"  # the one package a submission gets, loaded for it


def java_runtime_dirs() -> list[str]:
    """Every Java runtime of the host: the usual homes, and the one its java command and
    JAVA_HOME name (a submission could point Octave at any of them)."""
    found = list(JAVA_HOMES)
    java = shutil.which("java")
    if java:
        found.append(os.path.dirname(os.path.dirname(os.path.realpath(java))))  # HOME/bin/java
    if os.environ.get("JAVA_HOME"):
        found.append(os.environ["JAVA_HOME"])
    return sorted({os.path.realpath(d) for d in found if os.path.isdir(d)})


def octave_other_packages() -> list[str]:
    """The directories of every installed Octave package but control."""
    import glob
    out = set()
    for pattern in OCTAVE_PACKAGE_TREES:
        for tree in glob.glob(pattern):
            for entry in os.listdir(tree):
                if not entry.startswith(OCTAVE_PACKAGE_KEPT + "-") and os.path.isdir(os.path.join(tree, entry)):
                    out.add(os.path.realpath(os.path.join(tree, entry)))
    return sorted(out)


def hidden_system_dirs() -> list[str]:
    """The directories of the bound system trees the child never reads, in any layer set:
    every Python package directory, every Java runtime, Octave's packages but control. A
    directory inside another is left out (the outer one hides it)."""
    bound = _bound_trees()
    found = {d for d in (*hidden_package_dirs(), *java_runtime_dirs(), *octave_other_packages())
             if any(d == b or d.startswith(b + "/") for b in bound)}
    return sorted(d for d in found if not any(d.startswith(o + "/") for o in found))


def _bound_trees() -> list[str]:
    trees = ["/usr"]
    prefix = runtime_prefix()
    if not (prefix == "/usr" or prefix.startswith("/usr/")):
        trees.append(prefix)
    return trees


def _others_can_traverse(path: str) -> bool:
    """True when every directory above path lets any uid through (mode o+x)."""
    p = Path(path).resolve()
    for d in [*reversed(p.parents), p]:
        try:
            if not os.stat(d).st_mode & stat.S_IXOTH:
                return False
        except OSError:
            return False
    return True


def uid_processes(uid: int) -> list[int]:
    """Live (non-zombie) processes whose real uid is uid."""
    out = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/status") as f:
                text = f.read()
        except OSError:
            continue
        fields = dict(line.split(":", 1) for line in text.splitlines() if ":" in line)
        if fields.get("Uid", "").split()[:1] == [str(uid)] and not fields.get("State", "").strip().startswith("Z"):
            out.append(int(entry))
    return out


@dataclass
class Launch:
    """How to start one child: argv, environment, the pre-exec steps, the layers in force."""

    argv: list
    env: dict | None
    layers: list
    weakened: bool
    uid: int | None
    staging: Path
    submission_inside: str
    bootstrap_inside: str
    mounts: list = field(default_factory=list)  # (source, staging mountpoint), done as root
    limits: Limits = field(default_factory=Limits)
    cpu: int | None = None
    cwd: str | None = None  # weak mode only; bwrap sets its own
    uid_lock: int | None = None  # fd of the lock that reserves uid for this run
    argv_tail: list = field(default_factory=list)  # extra bootstrap argument: what to confine
    preexec_seccomp: bool = False  # confine.py's filter installed just before exec (container set)
    scratch: str | None = None  # the scratch on the host's disk that the grader measures (scratch_cap)
    probe: dict | None = None  # the startup probe's result, for the run record

    def hand_over(self, *pipe_fds: int) -> None:
        """Give the protocol pipes to the child's uid. An Octave child reopens its ends as
        /proc/self/fd/N, which checks the pipe's owner and mode (0600, the grader's uid);
        owned by the slot uid they are the child's and still nobody else's."""
        if self.uid is not None:
            for fd in pipe_fds:
                os.fchown(fd, self.uid, self.uid)

    def preexec(self) -> None:
        """Runs in the forked child before exec (as the grader's uid, then dropped)."""
        if self.mounts:
            _stage_mounts(self.mounts)
        _apply_rlimits(self.limits)
        if self.uid is not None:
            os.setgroups([])            # no supplementary groups of root
            os.setgid(self.uid)
            os.setuid(self.uid)         # last: after this no privilege is left
        # after the uid change (which clears it): die when the grader dies
        _libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        if self.cpu is not None:
            os.sched_setaffinity(0, {self.cpu})
        if self.preexec_seccomp:
            # last: execve must pass once more, for the child's own program
            confine.apply_seccomp(allow_exec=True)


def _stage_mounts(mounts) -> None:
    """Private mount namespace (root only): bind each source onto its staging directory."""
    if _libc.unshare(_CLONE_NEWNS) != 0:
        raise OSError(ctypes.get_errno(), "unshare(CLONE_NEWNS) failed")
    # private: nothing mounted here propagates back to the host
    if _libc.mount(b"none", b"/", None, _MS_REC | _MS_PRIVATE, None) != 0:
        raise OSError(ctypes.get_errno(), "making / private failed")
    for source, target in mounts:
        if _libc.mount(os.fsencode(source), os.fsencode(target), None, _MS_BIND | _MS_REC, None) != 0:
            raise OSError(ctypes.get_errno(), f"binding {source} failed")
        if _libc.mount(b"none", os.fsencode(target), None,
                       _MS_REMOUNT | _MS_BIND | _MS_RDONLY, None) != 0:
            raise OSError(ctypes.get_errno(), f"remounting {target} read-only failed")


def _apply_rlimits(limits: Limits) -> None:
    cpu = int(limits.cpu_s + 0.999)
    # RLIMIT_CPU: a CPU hog gets SIGXCPU at the soft limit, SIGKILL a second later
    resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 1))
    # RLIMIT_AS: a huge allocation fails with MemoryError instead of swapping the host
    mem = int(limits.memory_mb) << 20
    resource.setrlimit(resource.RLIMIT_AS, (mem, mem))
    # RLIMIT_FSIZE: a file larger than this cannot be written (EFBIG)
    size = int(limits.file_size_mb) << 20
    resource.setrlimit(resource.RLIMIT_FSIZE, (size, size))
    # RLIMIT_NOFILE: no descriptor exhaustion games
    resource.setrlimit(resource.RLIMIT_NOFILE, (limits.open_files, limits.open_files))
    # RLIMIT_CORE: no core dump (which would be written outside the scratch)
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    # RLIMIT_NPROC: a thread bomb stops at this many processes and threads of the slot's
    # uid (fork is refused outright; meaningless for root, which is why the uid is dropped)
    if running_as_root():
        resource.setrlimit(resource.RLIMIT_NPROC, (limits.processes, limits.processes))


def strict_possible(layers: dict) -> bool:
    """Whether this host can isolate the filesystem and the network (what strict mode demands).

    layers: the result of probe_isolation(). bubblewrap does it with namespaces;
    Landlock (ABI 4+, with TCP rules) and seccomp together do it without; inside a
    container, the container set does it when its startup probe found every attempt
    refused.
    """
    return bool(layers.get("bwrap") or _landlock_strict(layers) or layers.get("container"))


def _landlock_strict(layers: dict) -> bool:
    return bool(layers.get("landlock_abi", 0) >= 4 and layers.get("seccomp"))


def plan(submission: Path, staging: Path, limits: Limits, *, mode: str, slot: int,
         cpu: int | None, layers: dict, language: str = "python", packages=PACKAGES["python"]) -> Launch:
    """The launch of one child for a submission directory; files are placed in staging.

    mode: "strict" (refuse without bwrap) or "weak" (fall back to rlimits only).
    layers: the result of probe_isolation(). language: "python", or "matlab" for an
    Octave child (see "Octave children" below). packages: what a Python child may import
    besides the standard library (PACKAGES of its form).
    """
    if mode not in ("strict", "weak"):
        raise ValueError(f"isolation must be 'strict' or 'weak', got {mode!r}")
    if language not in ("python", "matlab"):
        raise ValueError(f"language must be 'python' or 'matlab', got {language!r}")
    container = bool(layers.get("container") and not layers.get("bwrap") and not _landlock_strict(layers))
    if not container:  # the container set's staging is its slot's alone (_plan_container), from the start
        staging.chmod(0o755)  # the slot uid must traverse it
    qg = _stage_bootstrap(staging, language)
    base_layers = ["rlimits", "session", "clean_env", "private_cwd"]
    if cpu is not None:
        base_layers.append("cpu_pin")
    if layers.get("bwrap"):
        if language == "matlab":
            return _plan_octave_bwrap(submission, staging, qg, limits, slot, cpu, base_layers)
        return _plan_bwrap(submission, staging, qg, limits, slot, cpu, base_layers, packages)
    # Landlock with TCP rules (ABI 4+) and the seccomp filter isolate the filesystem and
    # the network without namespaces: enough for strict mode. Inside a container without
    # them, the container set does it with the image's permissions, once its probe passed.
    if container:
        return _plan_container(submission, staging, qg, limits, slot, cpu, base_layers,
                               layers.get("container_probe"), language, packages)
    if mode == "strict" and not strict_possible(layers):
        raise SandboxUnavailable(
            "bubblewrap is not usable on this host (" + layers.get("bwrap_error", "not installed")
            + "), neither are Landlock (ABI 4+) and seccomp, nor the container layer set ("
            + layers.get("container_error", "not tried") + "): instructor grading refuses to run "
            "without filesystem and network isolation; install the Debian package 'bubblewrap' "
            "or pass the flag that weakens isolation")
    if language == "matlab":
        return _plan_octave_weak(submission, staging, qg, limits, slot, cpu, base_layers, layers)
    return _plan_weak(submission, staging, qg, limits, slot, cpu, base_layers, layers, packages)


def _stage_bootstrap(staging: Path, language: str = "python") -> Path:
    """staging/qg: the bootstrap files (Python's, with an empty site/ for numpy, or
    Octave's with its launcher), readable by any uid."""
    qg = staging / "qg"
    qg.mkdir()
    here = Path(__file__).resolve().parent
    if language == "matlab":
        _stage_octave(qg)
    else:
        for name in BOOTSTRAP_FILES:
            shutil.copyfile(here / name, qg / name)
        from reference import flightsim_api, student_api  # standalone files: copied, not the package
        shutil.copyfile(student_api.__file__, qg / "student_api.py")
        shutil.copyfile(flightsim_api.__file__, qg / "flightsim_api.py")
        (qg / "site").mkdir()
    for p in (qg, *qg.rglob("*")):
        p.chmod(0o755 if p.is_dir() else 0o644)
    return qg


class _Staged:
    """Bind sources for bwrap: the real paths, or (as root) staged copies of their mounts."""

    def __init__(self, staging: Path):
        self.staging = staging
        self.root = running_as_root()
        self.mounts = []  # (source, staging mountpoint), done as root before the uid drop

    def source(self, path: str, name: str) -> str:
        """The path bwrap binds from: the real one, or (as root) a staged copy of the mount."""
        if not self.root:
            return path
        target = self.staging / name
        target.mkdir()
        target.chmod(0o755)
        self.mounts.append((path, str(target)))
        return str(target)


def _bwrap_head() -> list:
    """bwrap's namespaces and the read-only system both languages need, up to the runtime's binds."""
    args = [bwrap_path(),
            "--unshare-all",        # new user, ipc, pid, net, uts, cgroup namespaces: no network but lo
            "--unshare-user",       # always a user namespace, even where --unshare-all would skip it
            "--disable-userns",     # no nested user namespace to regain privileges in
            "--die-with-parent",    # the command gets SIGKILL when bwrap dies
            "--as-pid-1",           # the command is the pid namespace's init: when it dies the
                                    # kernel kills every process in the namespace. (bwrap's own
                                    # init loses its parent-death signal to the uid change inside,
                                    # so it would outlive a grader killed with SIGKILL.)
            "--new-session",        # no TIOCSTI into a terminal the grader holds
            "--cap-drop", "ALL",    # no capability inside the namespaces either
            "--hostname", "sandbox",
            "--ro-bind", "/usr", "/usr"]  # the C libraries the runtime links against; Octave lives here too
    for top in ("/bin", "/lib", "/lib64", "/sbin"):
        if os.path.islink(top):
            args += ["--symlink", os.readlink(top), top]  # merged-/usr hosts
        elif os.path.isdir(top):
            args += ["--ro-bind", top, top]
    if os.path.exists("/etc/ld.so.cache"):
        args += ["--ro-bind", "/etc/ld.so.cache", "/etc/ld.so.cache"]  # library lookup, no secrets
    args += _hidden_tmpfs("/usr")
    return args


def _hidden_tmpfs(tree: str) -> list:
    """An empty read-only tmpfs over each hidden directory inside tree: no installed
    package (the grader's own source among them), Java runtime or other Octave package is
    readable from the child."""
    args = []
    for hidden in hidden_system_dirs():
        if hidden == tree or hidden.startswith(tree + "/"):
            args += ["--perms", "0555", "--size", "4096", "--tmpfs", hidden, "--remount-ro", hidden]
    return args


def _bwrap_runtime(staged: _Staged) -> list:
    """bwrap's binds of the Python runtime, where it lies outside /usr (the bootstrap's, or
    the Octave launcher's), its package directories covered."""
    prefix = runtime_prefix()
    if prefix == "/usr" or prefix.startswith("/usr/"):
        return []
    return ["--ro-bind", staged.source(prefix, "runtime"), prefix, *_hidden_tmpfs(prefix)]


def _bwrap_tail(staged: _Staged, submission: Path, scratch: Path, env: dict) -> list:
    """bwrap's submission, /proc, /dev, scratch, read-only root and environment."""
    args = ["--ro-bind", staged.source(str(submission), "submission"), INSIDE_SUBMISSION]  # read-only
    args += ["--proc", "/proc",     # this pid namespace's /proc only
             "--dev", "/dev",       # null, zero, urandom; no host devices
             "--remount-ro", "/dev",  # its tmpfs (and /dev/shm) would hold files in the host's memory
             "--bind", str(scratch), INSIDE_SCRATCH,  # the measured scratch, the one writable place
             "--remount-ro", "/",   # the root tmpfs bwrap builds has no size limit: read-only
             "--chdir", INSIDE_SCRATCH,
             "--clearenv"]
    for k, v in _with_scratch(env, INSIDE_SCRATCH).items():
        args += ["--setenv", k, v]
    return args


def _with_scratch(env: dict, scratch: str) -> dict:
    """The child's environment: HOME and TMPDIR are its scratch, in every layer set."""
    return dict(env, HOME=scratch, TMPDIR=scratch)


def make_scratch(staging: Path, uid: int | None) -> Path:
    """The run's scratch (scratch_cap): a directory of the staging, on the host's disk in
    every layer set, mode 0700 and the slot uid's when there is one."""
    scratch = staging / "scratch"
    scratch.mkdir(mode=0o700)
    if uid is not None:
        os.chown(scratch, uid, uid)
    return scratch


def _bwrap_launch(args: list, staged: _Staged, submission: Path, limits, slot, cpu, layers,
                  env: dict, command: list, tail: dict) -> Launch:
    """The Launch of a bwrap plan: the slot uid, the scratch, the tail of bwrap's arguments
    and the command; tail: the confinement spec the child applies to itself (seccomp)."""
    uid, lock = claim_uid(slot) if staged.root else (None, None)
    try:
        scratch = make_scratch(staged.staging, uid)
    except BaseException:
        if lock is not None:
            os.close(lock)
        raise
    args = args + _bwrap_tail(staged, submission, scratch, env) + command
    layers = layers + ["bwrap", "net_none", "fs_readonly", "seccomp", "scratch_cap"] + (
        ["uid_drop"] if uid is not None else [])
    return Launch(argv=args, env={}, layers=layers, weakened=False, uid=uid, staging=staged.staging,
                  submission_inside=INSIDE_SUBMISSION, bootstrap_inside=INSIDE_ROOT,
                  mounts=staged.mounts, limits=limits, cpu=cpu, uid_lock=lock,
                  argv_tail=[json.dumps(tail)], scratch=str(scratch))


def _plan_bwrap(submission, staging, qg, limits, slot, cpu, layers, packages=PACKAGES["python"]) -> Launch:
    staged = _Staged(staging)
    args = _bwrap_head() + _bwrap_runtime(staged)
    args += ["--ro-bind", str(qg), INSIDE_ROOT]  # bootstrap, protocol, student_api
    for i, d in enumerate(numpy_dirs(packages)):
        (qg / "site" / os.path.basename(d)).mkdir(mode=0o755)  # a mount point in the read-only bind
        args += ["--ro-bind", staged.source(d, f"numpy{i}"), f"{INSIDE_ROOT}/site/{os.path.basename(d)}"]
    command = [interpreter(), *PYTHON_FLAGS, f"{INSIDE_ROOT}/bootstrap.py"]
    return _bwrap_launch(args, staged, submission, limits, slot, cpu, layers, CHILD_ENV, command,
                         {"seccomp": True})  # the namespaces hold the filesystem; fork, exec, signals


def _plan_weak(submission, staging, qg, limits, slot, cpu, layers, probed, packages=PACKAGES["python"]) -> Launch:
    """No namespaces: rlimits, clean env, private cwd, a dropped uid when root and the
    runtime allows it, and Landlock and seccomp where the kernel has them."""
    dirs = numpy_dirs(packages)
    for i, d in enumerate(dirs):
        os.symlink(d, qg / "site" / os.path.basename(d))
    weak = _WeakRun(staging, slot, (interpreter(), *dirs, str(submission)), layers)
    argv = [interpreter(), *PYTHON_FLAGS, str(qg / "bootstrap.py")]
    tail = []
    if weak.confinable(probed):
        spec = {"read": confine_read_paths(qg, submission, extra=dirs), "write": [str(weak.scratch), "/dev/null"],
                "landlock": probed.get("landlock_abi", 0) >= 1, "seccomp": bool(probed.get("seccomp"))}
        tail = [json.dumps(spec)]
    return weak.launch(argv, CHILD_ENV, tail, probed, submission, qg, limits, cpu)


class _WeakRun:
    """What every child without namespaces shares: its scratch directory, the slot uid (as
    root, when every path the child needs lets that uid through) and its layers."""

    def __init__(self, staging: Path, slot: int, needed_paths, layers: list):
        self.staging = staging
        self.uid = self.lock = None
        self.layers = list(layers)
        if running_as_root() and all(_others_can_traverse(p) for p in needed_paths):
            self.uid, self.lock = claim_uid(slot)
            self.layers.append("uid_drop")
        try:
            self.scratch = make_scratch(staging, self.uid)
        except BaseException:
            if self.lock is not None:
                os.close(self.lock)
            raise

    @staticmethod
    def confinable(probed: dict) -> bool:
        return probed.get("landlock_abi", 0) >= 1 or bool(probed.get("seccomp"))

    def launch(self, argv, env, tail, probed, submission, qg, limits, cpu) -> Launch:
        """The Launch; tail (the confinement spec) non-empty when Landlock or seccomp apply."""
        abi = probed.get("landlock_abi", 0)
        layers = list(self.layers) + ["scratch_cap"]
        if tail:
            layers += (["landlock"] if abi >= 1 else []) + (["seccomp"] if probed.get("seccomp") else [])
            if abi >= 4:
                layers.append("net_none")  # TCP by Landlock, every other socket family by seccomp
        weakened = not (abi >= 4 and probed.get("seccomp"))
        return Launch(argv=argv, env=_with_scratch(env, str(self.scratch)), layers=layers, weakened=weakened,
                      uid=self.uid, staging=self.staging, submission_inside=str(submission),
                      bootstrap_inside=str(qg), limits=limits, cpu=cpu, cwd=str(self.scratch),
                      uid_lock=self.lock, argv_tail=tail, scratch=str(self.scratch))


def confine_read_paths(qg: Path, submission: Path, trees=None, extra=None) -> list[str]:
    """What Landlock lets the child read: the runtime trees without their hidden
    directories (hidden_system_dirs: the grader may be installed in a package directory),
    numpy, the bootstrap files and the submission. trees, extra: an Octave child's trees
    and directories instead of the Python runtime's and numpy."""
    hidden = hidden_system_dirs()
    out = []

    def add(path: str):
        path = os.path.realpath(path)
        if not os.path.exists(path):
            return
        inner = [h for h in hidden if h == path or h.startswith(path + "/")]
        if not inner:
            out.append(path)
        elif path not in hidden and os.path.isdir(path):
            for entry in sorted(os.listdir(path)):  # split around the hidden directory
                add(os.path.join(path, entry))

    if trees is None:
        trees = (runtime_prefix(), "/usr", "/lib", "/lib64", "/etc/ld.so.cache", os.path.dirname(interpreter()))
    for tree in trees:
        add(tree)
    for d in (*(numpy_dirs() if extra is None else extra), str(qg), str(submission)):
        out.append(os.path.realpath(d))
    return sorted(set(out))


def _probe_confine() -> dict:
    """Try Landlock and seccomp in a throwaway interpreter (they cannot be undone)."""
    abi = confine.landlock_abi()
    code = ("import sys; sys.path.insert(0, sys.argv[1]); import confine, os; "
            "confine.apply_landlock([sys.base_prefix], []) if int(sys.argv[2]) else None; "
            "confine.apply_seccomp() if int(sys.argv[3]) else None; "
            "print('ok')")
    here = os.path.dirname(os.path.abspath(confine.__file__))
    sec = confine.seccomp_supported()
    try:
        r = subprocess.run([interpreter(), "-s", "-S", "-c", code, here, str(int(abi >= 1)), str(int(sec))],
                           capture_output=True, timeout=20)
        works = r.returncode == 0 and r.stdout.strip() == b"ok"
    except (OSError, subprocess.SubprocessError):
        works = False
    return {"landlock": works and abi >= 1, "landlock_abi": abi if works else 0,
            "seccomp": works and sec}


def probe_isolation() -> dict:
    """Which layers work on this host: tried once per process by starting a tiny sandbox.

    Outputs: dict of layer -> bool (bwrap, uid_drop, rlimits, landlock, seccomp,
    cpu_pin, container), landlock_abi (int), plus bwrap_error (str) when bwrap is
    unusable; where neither bwrap nor Landlock 4+ with seccomp holds, the container
    set's probe (once per set of protected paths): container_probe (dict) and, when
    it failed, container_error (str).
    """
    out = dict(_probe_host())
    if out["bwrap"] or _landlock_strict(out):
        out.update(container=False, container_error="not needed: a stronger layer set holds")
        return out
    from .container_check import probe_container
    out.update(probe_container(protected_paths()))
    return out


@functools.lru_cache(maxsize=None)
def _probe_host() -> dict:
    """bubblewrap, Landlock and seccomp, as probe_isolation() reports them."""
    out = {"rlimits": True, "landlock": False, "seccomp": False, "landlock_abi": 0,
           "cpu_pin": hasattr(os, "sched_setaffinity") and len(os.sched_getaffinity(0)) >= 1,
           "uid_drop": running_as_root(), "bwrap": False}
    out.update(_probe_confine())
    exe = bwrap_path()
    if not exe:
        out["bwrap_error"] = "bwrap is not installed"
        return out
    # the same chain as a real run: (as root) staged runtime, dropped uid, bwrap, the interpreter
    root = running_as_root()
    uid, lock = claim_uid(0) if root else (None, None)
    import tempfile
    staging = Path(tempfile.mkdtemp(prefix="quadgrader-probe-"))
    staging.chmod(0o755)  # the slot uid must traverse it
    staged = _Staged(staging)
    argv = _bwrap_head() + _bwrap_runtime(staged)  # a real run's namespaces and read-only system
    argv += ["--", interpreter(), "-S", "-c", "pass"]
    mounts = staged.mounts

    def prepare():
        if mounts:
            _stage_mounts(mounts)
        if uid is not None:
            os.setgroups([])
            os.setgid(uid)
            os.setuid(uid)

    try:
        r = subprocess.run(argv, preexec_fn=prepare, capture_output=True, timeout=20,
                           start_new_session=True)
    except subprocess.TimeoutExpired:
        out["bwrap_error"] = "bwrap did not start a trivial sandbox within 20 s"
        return out
    except subprocess.SubprocessError as exc:
        # only the staging mounts and the uid change run before exec
        out["bwrap_error"] = ("the runtime could not be staged for bwrap in a private mount namespace "
                              f"(unshare or mount refused, as in a container without CAP_SYS_ADMIN): {exc}")
        return out
    except OSError as exc:
        out["bwrap_error"] = f"bwrap could not start: {exc}"
        return out
    finally:
        if lock is not None:
            os.close(lock)
        shutil.rmtree(staging, ignore_errors=True)
    if r.returncode != 0:
        out["bwrap_error"] = "bwrap refused: " + r.stderr.decode("utf-8", "replace").strip()[:200]
        return out
    out["bwrap"] = True
    return out


# -- the container layer set ---------------------------------------------------------------
SCRATCH_CHECK_S = 0.02      # shortest time between two measures of a child's scratch, s
DISK_SAMPLE_S = 0.004       # how often a long call's child is looked at for time blocked on the disk, s
SCRATCH_MAX_ENTRIES = 4096  # files and directories a scratch may hold (inodes are disk too)
PROBE_TIMEOUT_S = 180.0     # the probe walks the whole filesystem: a huge one is refused, not waited for
PROBE_FILES_PER_DIRECTORY = 20  # files tried by name in a protected directory that takes no canary
CONTAINER_LAYERS = ["uid_drop", "container_seccomp", "net_none", "fs_permissions", "scratch_cap",
                    "container_probe"]
# The image as the container set's child may see it, deny by default (image_view.py): it may
# read the system's own trees (they hold nothing of the course: a course file or a roster
# kept there is still refused, by the canary every protected path gets) and the runtime it
# needs; nothing else of the image may be readable by the slot uid, and the probe walks the
# whole filesystem as that uid to prove it. /dev is the devices the child needs, /run the
# system's pid files and sockets (but what container engines mount secrets at); /proc and
# /sys are the kernel's views, not files of the image, and are not walked ("What it does
# not stop").
IMAGE_SYSTEM_TREES = ("/usr", "/etc", "/lib", "/lib32", "/lib64", "/libx32", "/bin", "/sbin", "/var", "/boot",
                      "/dev", "/run")
IMAGE_DENIED = ("/run/secrets",  # Docker's and Kubernetes' mounted secrets
                "/var/tmp")      # anyone's temporary files
IMAGE_NOT_WALKED = ("/proc", "/sys")

_PROTECTED: set = set()


def protect(*paths) -> None:
    """Name paths the child must never reach: the container set's probe proves it for each.

    The grader registers what it knows (hidden scenario directories, report and results
    directories, the queue's inbox and database, the submissions' originals); the
    grader's own files and the project's answer key are always included.
    """
    for path in paths:
        if path is not None:
            _PROTECTED.add(os.path.abspath(os.fspath(path)))


def permissions_are_the_boundary() -> bool:
    """True where the container set is the one that would isolate: root, and neither
    bwrap nor Landlock 4+ with seccomp. Directories the grader creates for what it
    protects must then be root-only from the start."""
    host = _probe_host()
    return running_as_root() and not (host["bwrap"] or _landlock_strict(host))


def protected_paths() -> frozenset:
    """Every path registered with protect(), and the defaults; a path inside another is
    left out (the probe proves the outer one untraversable: its canary is unreadable), so
    that a new job's directory inside a protected report root needs no new probe."""
    here = Path(__file__).resolve().parents[1]   # the grader package
    out = {str(here)}
    from reference import loop
    out.add(str(Path(loop.__file__).resolve().parent))  # the simulator package
    project = here.parent
    for default in (project / "submissions" / "reference", project / "scenarios" / "hidden"):
        if default.is_dir():
            out.add(str(default))
    if (project / "pyproject.toml").is_file():  # a checkout: every answer key, .git, reports/
        out.add(str(project))
    paths = out | _PROTECTED
    return frozenset(p for p in paths if not any(str(above) in paths for above in Path(p).parents))


def image_allowed(*own) -> list:
    """What the container set's child may read of the image: the system's own trees, the
    runtime it needs (Python and numpy; Octave is in /usr), and own (its run's staging)."""
    return sorted({os.path.realpath(p) for p in (*IMAGE_SYSTEM_TREES, runtime_prefix(), os.path.dirname(interpreter()),
                                                 *numpy_dirs(), *own) if os.path.exists(p)})


def image_denied() -> list:
    """What it may not read even inside those trees: hidden_system_dirs (every Python
    package directory, Java runtimes, Octave's packages but control), as in every layer set,
    the engines' secrets and anyone's temporary files."""
    return sorted({*hidden_system_dirs(), *IMAGE_DENIED})


def image_passages() -> list:
    """Directories the child must enter that hold nothing of its own yet: where the runs'
    stagings are made (the grader's TMPDIR)."""
    import tempfile
    return [os.path.realpath(tempfile.gettempdir())]


def _plan_container(submission, staging, qg, limits, slot, cpu, layers, probe, language="python",
                    packages=PACKAGES["python"]) -> Launch:
    """The container set: slot uid, seccomp before exec, permissions, a measured scratch.

    A Python child's bootstrap stacks the filter again without exec. An Octave child
    starts as the trusted launcher (octave_launch.py), which stacks the same filter with
    one exec, execveat of the descriptor it opened on octave-cli, and becomes
    octave-cli: Octave's own exec, system and popen stay refused.
    """
    if not running_as_root():
        raise SandboxUnavailable("the container layer set drops to a slot uid, which needs root")
    if not confine.seccomp_supported():
        raise SandboxUnavailable("the container layer set's seccomp filter is written for x86_64 only")
    if set(packages) - set(PACKAGES["python"]):
        # the image's view (image_allowed, harden.sh, the startup probe) opens numpy alone: a
        # child that imports scipy would fail there and nowhere else, so the run is not made
        raise SandboxUnavailable("the container layer set opens numpy only, and the flightsim form's child may "
                                 "import scipy as the course's environment does: grade the flightsim form on a "
                                 "host with bubblewrap, or with Landlock (ABI 4+) and seccomp")
    octave = _require_octave() if language == "matlab" else None
    needed = (interpreter(), *numpy_dirs(packages)) if octave is None else (interpreter(), octave, "/usr/share/octave")
    unreachable = [p for p in needed if os.path.exists(p) and not _others_can_traverse(p)]
    if unreachable:
        raise SandboxUnavailable(
            f"the slot uid cannot reach {unreachable[0]}: the runtime the child runs (Python and numpy, "
            "or GNU Octave) must be readable by every uid (o+rx on each directory above it)")
    uid, lock = claim_uid(slot)
    try:
        os.chown(staging, 0, uid)
        staging.chmod(0o750)  # root's, and this slot's group: no other slot comes in
        if octave is None:
            for d in numpy_dirs(packages):
                os.symlink(d, qg / "site" / os.path.basename(d))
        inside = staging / "submission"
        copy_submission(Path(submission), inside)
        scratch = make_scratch(staging, uid)
    except BaseException:
        os.close(lock)
        raise
    if octave is None:
        env = _with_scratch(CHILD_ENV, str(scratch))
        argv = [interpreter(), *PYTHON_FLAGS, str(qg / "bootstrap.py")]
        spec = {"seccomp": True}  # the bootstrap stacks the filter again, without execve
    else:
        env = _with_scratch(_octave_env(), str(scratch))
        command = _octave_command(octave, str(qg / "octave"))
        argv = [interpreter(), *PYTHON_FLAGS, str(qg / "octave_launch.py"), *command]
        spec = {"landlock": False, "seccomp": True, "script": command[-1]}
    return Launch(argv=argv, env=env,
                  layers=layers + CONTAINER_LAYERS, weakened=False, uid=uid, staging=staging,
                  submission_inside=str(inside), bootstrap_inside=str(qg), limits=limits, cpu=cpu,
                  cwd=str(scratch), uid_lock=lock, argv_tail=[json.dumps(spec)],
                  preexec_seccomp=True, scratch=str(scratch), probe=probe)


def copy_submission(source: Path, target: Path, skip: tuple = ("__pycache__",)) -> None:
    """A copy the child may read and not change, whatever the modes of the original:
    directories 0755, files 0644, owned by the grader's uid.

    Symlinks are copied as links, never followed by the grader: the child resolves them
    with its own rights. Sockets, pipes and devices are left out, and so are entries
    named in skip.
    """
    target.mkdir(mode=0o755)
    target.chmod(0o755)
    for entry in os.scandir(source):
        if entry.name in skip:
            continue
        dest = target / entry.name
        if entry.is_symlink():
            os.symlink(os.readlink(entry.path), dest)
        elif entry.is_dir(follow_symlinks=False):
            copy_submission(Path(entry.path), dest, skip)
        elif entry.is_file(follow_symlinks=False):
            shutil.copyfile(entry.path, dest, follow_symlinks=False)
            dest.chmod(0o644)


# ---- Octave children (Matlab submissions) ---------------------------------------------
#
# One fresh octave-cli per scenario run (persistent and global variables live for one
# run), under every layer a Python child has: the rlimits, session, clean environment,
# scratch, slot uid and CPU pin of Launch, the filter, and bwrap or, without namespaces,
# Landlock (or the container set). Its trusted bootstrap is Octave code (octave/bootstrap.m) that
# speaks the same frames over the same two pipe descriptors. What differs from Python:
#
#   OCTAVE_FLAGS  --norc: no startup file is read (neither the site's octaverc nor
#                 ~/.octaverc nor a ./.octaverc the student might ship); --no-history:
#                 no history file is written; --no-window-system: no X display is
#                 looked for; --silent: no banner in the student's output.
#   OCTAVE_ENV    PATH (empty, as a Python child's), HOME and TMPDIR (the scratch, where
#                 Octave looks for ~/.config/octave and finds nothing), LANG, BLAS in one
#                 thread (one pinned CPU), and LD_LIBRARY_PATH on the reference BLAS and
#                 LAPACK (reference_blas_dirs).
#   host parts    what one host has and another not must not reach a grade: Java
#                 runtimes and Octave's packages but control are hidden like the Python
#                 packages (hidden_system_dirs; the container set's probe refuses an image
#                 where they are readable), and stand-ins say so to the student (Java,
#                 pkg: octave_files.py); startup files are never read (OCTAVE_FLAGS, and
#                 HOME is the empty scratch); graphics calls do nothing and report no
#                 toolkit (octave_files.py's stand-ins, which Octave's own plot functions
#                 call too), whether or not the host has gnuplot, which Octave offers at
#                 start when it finds one in its own bindir (and which could not be
#                 started anyway: no program starts); the BLAS is the reference one
#                 where installed.
#   binds         octave-cli, its m-files (/usr/share/octave, the control package
#                 included) and its compiled functions (/usr/lib/*/octave) are all under
#                 /usr, bound read-only; at start it resolves BLAS and LAPACK through
#                 /etc/alternatives, whose shared-library links are recreated inside as
#                 symlinks. Nothing else of /etc is there: without passwd, nsswitch.conf
#                 and localtime Octave uses HOME and UTC. The Python runtime is bound for
#                 the launcher (below), its package directories covered; numpy is not.
#   launcher      Octave cannot confine itself, so a trusted Python launcher
#                 (octave_launch.py) applies the filter (and, without namespaces,
#                 Landlock) to its own process and then executes octave-cli in its place,
#                 keeping pid, limits, uid and descriptors; under bwrap too, so that
#                 fork and exec get the same answer everywhere. What it applies (confine.py):
#                   Landlock: read the runtime trees (without their package
#                     directories), the bootstrap files and the submission; read and
#                     write the scratch and /dev/null; execute only octave-cli and its ELF
#                     loader;
#                   seccomp: the Python child's filter, except that one exec is allowed:
#                     execveat of the descriptor the launcher opened on octave-cli, with
#                     AT_EMPTY_PATH. Octave's own exec, system, popen, unix and fork go
#                     through execve and fork, which stay refused: Octave code can start
#                     no program, and kill reaches no other process.
#                 What it stops: as for Python (no file outside the read list, nothing
#                 written outside the scratch, no TCP, no other socket family, no process,
#                 no signal outside), and no program but octave-cli ever runs in the child.
#
# A submission brings no compiled code: the grader refuses compiled files (.mex*, .oct) in
# a Matlab submission (grader/grade/layout.py). One the child writes into its scratch and
# loads runs inside the same layers as Octave itself (as a Python child's ctypes does).

OCTAVE_FLAGS = ("--norc", "--no-history", "--no-window-system", "--silent")
OCTAVE_ENV = {
    "PATH": "",
    "LANG": "C.UTF-8",
    "OMP_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
}
# Debian's reference BLAS and LAPACK (libblas3, liblapack3), below /usr/lib/<triplet>/. The
# host's /etc/alternatives may choose another implementation (OpenBLAS, which Debian's
# recommends bring with octave, picks its kernels by CPU): its rounding differs, and so
# would the scores of a submission's matrix arithmetic.
REFERENCE_BLAS = ("blas/libblas.so.3", "lapack/liblapack.so.3")


def reference_blas_dirs() -> list[str]:
    """The directories of the reference BLAS and LAPACK, where installed."""
    import glob
    return [os.path.dirname(path) for lib in REFERENCE_BLAS for path in sorted(glob.glob(f"/usr/lib/*/{lib}"))]


def _octave_env() -> dict:
    """OCTAVE_ENV, with the loader sent to the reference BLAS and LAPACK first."""
    dirs = reference_blas_dirs()
    return dict(OCTAVE_ENV, LD_LIBRARY_PATH=":".join(dirs)) if dirs else dict(OCTAVE_ENV)


OCTAVE_INSTALL_HINT = ("install GNU Octave (Debian: apt-get install --no-install-recommends octave "
                       "octave-control)")


def octave_cli() -> str | None:
    """The real path of octave-cli, or None when GNU Octave is not installed."""
    found = shutil.which("octave-cli")
    return os.path.realpath(found) if found else None


def _require_octave() -> str:
    exe = octave_cli()
    if exe is None:
        raise SandboxUnavailable("this machine has no GNU Octave, which grades Matlab submissions: "
                                 + OCTAVE_INSTALL_HINT)
    if not exe.startswith("/usr/"):
        raise SandboxUnavailable(f"octave-cli is at {exe}, outside /usr, which is all the sandbox binds; "
                                 + OCTAVE_INSTALL_HINT)
    return exe


def elf_interpreter(path: str) -> str | None:
    """The ELF loader a dynamically linked executable names (its PT_INTERP), real path."""
    import struct
    try:
        with open(path, "rb") as f:
            head = f.read(64)
            if head[:4] != b"\x7fELF" or head[4] != 2:  # 64-bit ELF only
                return None
            phoff, = struct.unpack_from("<Q", head, 32)
            phentsize, phnum = struct.unpack_from("<HH", head, 54)
            for i in range(phnum):
                f.seek(phoff + i * phentsize)
                p_type, _flags, p_offset, _vaddr, _paddr, p_filesz = struct.unpack("<IIQQQQ", f.read(40))
                if p_type == 3:  # PT_INTERP
                    f.seek(p_offset)
                    return os.path.realpath(f.read(p_filesz).rstrip(b"\0").decode())
    except (OSError, struct.error, UnicodeDecodeError):
        return None
    return None


def _library_alternatives() -> list:
    """(target, link) for each shared library that /etc/alternatives chooses (libblas.so.3-...)."""
    base = "/etc/alternatives"
    out = []
    try:
        names = sorted(os.listdir(base))
    except OSError:
        return out
    for name in names:
        link = os.path.join(base, name)
        if name.startswith("lib") and ".so" in name and os.path.islink(link):
            target = os.readlink(link)
            if os.path.isabs(target) and target.startswith("/usr/") and os.path.exists(target):
                out.append((target, link))
    return out


def _stage_octave(qg: Path) -> None:
    """The Octave child's trusted files: the bootstrap and its stand-ins in qg/octave, and
    beside them the launcher with the two Python files it needs."""
    from .octave_files import write_files
    here = Path(__file__).resolve().parent
    shutil.copytree(here / "octave", qg / "octave")
    write_files(qg / "octave")
    for name in ("octave_launch.py", "protocol.py", "confine.py"):
        shutil.copyfile(here / name, qg / name)


def _octave_command(exe: str, octave_dir: str) -> list:
    return [exe, *OCTAVE_FLAGS, f"{octave_dir}/start.m"]


def _plan_octave_bwrap(submission, staging, qg, limits, slot, cpu, layers) -> Launch:
    """bwrap around the launcher, which applies the filter and becomes octave-cli (so that
    fork and exec get the same refusal as without namespaces)."""
    exe = _require_octave()
    staged = _Staged(staging)
    args = _bwrap_head() + _bwrap_runtime(staged)  # the launcher is Python
    for target, link in _library_alternatives():
        args += ["--symlink", target, link]  # BLAS and LAPACK, as the host chose them
    args += ["--ro-bind", str(qg), INSIDE_ROOT]  # bootstrap.m, its stand-ins, the protocol, the launcher
    octave = _octave_command(exe, f"{INSIDE_ROOT}/octave")
    command = [interpreter(), *PYTHON_FLAGS, f"{INSIDE_ROOT}/octave_launch.py", *octave]
    return _bwrap_launch(args, staged, submission, limits, slot, cpu, layers, _octave_env(), command,
                         {"landlock": False, "seccomp": True, "script": octave[-1]})


def _plan_octave_weak(submission, staging, qg, limits, slot, cpu, layers, probed) -> Launch:
    """No namespaces: the layers of _plan_weak, and the launcher for Landlock and seccomp."""
    exe = _require_octave()
    launcher = _WeakRun.confinable(probed)
    weak = _WeakRun(staging, slot, (exe, str(submission), *([interpreter()] if launcher else [])), layers)
    command = _octave_command(exe, str(qg / "octave"))
    argv, tail = command, []
    if launcher:
        loader = elf_interpreter(exe)
        spec = {"read": confine_read_paths(qg, submission, trees=("/usr", "/lib", "/lib64", "/etc/ld.so.cache"),
                                           extra=()),
                "write": [str(weak.scratch), "/dev/null"], "execute": [exe] + ([loader] if loader else []),
                "landlock": probed.get("landlock_abi", 0) >= 1, "seccomp": bool(probed.get("seccomp")),
                "script": command[-1]}
        argv = [interpreter(), *PYTHON_FLAGS, str(qg / "octave_launch.py"), *command]
        tail = [json.dumps(spec)]
    return weak.launch(argv, _octave_env(), tail, probed, submission, qg, limits, cpu)
