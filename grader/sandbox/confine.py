"""Landlock and seccomp: the layers that hold the contract for student code (policy.py)
inside the child's own process.

Applied by the bootstrap to itself, after the interpreter and numpy are loaded and
before any student code is imported (the seccomp filter also by the grader, before
exec, in the container set); both are inherited by every thread and can never be
lifted. Standalone (standard library only): the child loads this file by itself.

Landlock (Linux 5.13+; what it covers grows with its ABI version), on hosts without
namespaces:
    files     read and execute only beneath the runtime, numpy, the bootstrap files
              and the submission; read and write only in the scratch directory;
              nothing else of the host's filesystem, not even to list it.
    TCP       no bind, no connect (ABI 4+).
    scope     no signals to processes outside the sandbox, no abstract unix
              sockets outside it (ABI 6+). ptrace of an outside process is always
              refused by Landlock.
seccomp (x86_64 only), one filter for every layer set (bubblewrap, Landlock, the
container set), so that fork, exec, the network and signals get the same answer
everywhere: socket() for anything but AF_UNIX (so no UDP either), fork/vfork/clone of a
process (threads stay possible), execve unless the caller allows it (the grader's own
exec in the container set must pass; the bootstrap then stacks the filter without it),
ptrace, kill aimed at any process but this one or its own process group (it leads its
session, so the group's id is its pid), tgkill of another process, SIGKILL even of
itself (so a SIGKILL the grader did not send is always someone else's: policy.py,
"Two graders on one host"), raising a resource limit, changing any file's metadata
(the child may be root under Landlock, which does not cover metadata), and the
system-changing calls in _REFUSED fail with EPERM.

The Octave child cannot confine itself (Octave has no way to make these system calls),
so octave_launch.py applies both to itself and then executes octave-cli. For it:
    apply_landlock(..., execute_paths=[octave-cli, its ELF loader]): the read rules lose
        the execute right, which only those two files keep;
    apply_seccomp(exec_fd=fd): execve stays refused, and execveat is allowed only on
        the descriptor fd (octave-cli, opened before) with AT_EMPTY_PATH, which is how
        the launcher executes it. Octave's exec, system and popen use execve and fork,
        so Octave code can start no program at all.
"""
from __future__ import annotations

import ctypes
import os
import platform
import struct

_libc = ctypes.CDLL(None, use_errno=True)
_libc.syscall.restype = ctypes.c_long

_PR_SET_NO_NEW_PRIVS = 38
_SYS_LANDLOCK_CREATE_RULESET, _SYS_LANDLOCK_ADD_RULE, _SYS_LANDLOCK_RESTRICT_SELF = 444, 445, 446
_LANDLOCK_CREATE_RULESET_VERSION = 1
_LANDLOCK_RULE_PATH_BENEATH = 1

# filesystem rights by the ABI that introduced them
FS_EXECUTE, FS_WRITE_FILE, FS_READ_FILE, FS_READ_DIR = 1 << 0, 1 << 1, 1 << 2, 1 << 3
_FS_V1 = (1 << 13) - 1
_FS_REFER, _FS_TRUNCATE, _FS_IOCTL_DEV = 1 << 13, 1 << 14, 1 << 15
_FILE_RIGHTS = FS_EXECUTE | FS_WRITE_FILE | FS_READ_FILE | _FS_TRUNCATE | _FS_IOCTL_DEV
_NET_BIND_TCP, _NET_CONNECT_TCP = 1 << 0, 1 << 1
_SCOPE_ABSTRACT_UNIX, _SCOPE_SIGNAL = 1 << 0, 1 << 1


def landlock_abi() -> int:
    """The kernel's Landlock ABI version; 0 when Landlock is absent or disabled."""
    if platform.system() != "Linux":
        return 0
    v = _libc.syscall(_SYS_LANDLOCK_CREATE_RULESET, None, 0, _LANDLOCK_CREATE_RULESET_VERSION)
    return max(0, int(v))


def _handled_fs(abi: int) -> int:
    rights = _FS_V1
    if abi >= 2:
        rights |= _FS_REFER
    if abi >= 3:
        rights |= _FS_TRUNCATE
    if abi >= 5:
        rights |= _FS_IOCTL_DEV
    return rights


def apply_landlock(read_paths, write_paths, execute_paths=None) -> int:
    """Confine this process to reading read_paths and writing write_paths. Outputs: the ABI used.

    execute_paths: None lets everything readable be executed too (the Python child,
    which seccomp keeps from executing anything); a list keeps the execute right for
    those files alone. Raises OSError when Landlock is unavailable or a rule cannot be added.
    """
    abi = landlock_abi()
    if abi < 1:
        raise OSError("Landlock is not available on this kernel")
    fs = _handled_fs(abi)
    if abi >= 6:
        attr = struct.pack("<QQQ", fs, _NET_BIND_TCP | _NET_CONNECT_TCP, _SCOPE_ABSTRACT_UNIX | _SCOPE_SIGNAL)
    elif abi >= 4:
        attr = struct.pack("<QQ", fs, _NET_BIND_TCP | _NET_CONNECT_TCP)
    else:
        attr = struct.pack("<Q", fs)
    buf = ctypes.create_string_buffer(attr, len(attr))
    ruleset = _libc.syscall(_SYS_LANDLOCK_CREATE_RULESET, buf, len(attr), 0)
    if ruleset < 0:
        raise OSError(ctypes.get_errno(), "landlock_create_ruleset failed")
    try:
        read = FS_READ_FILE | FS_READ_DIR
        rules = [(read_paths, read if execute_paths is not None else read | FS_EXECUTE), (write_paths, fs)]
        if execute_paths is not None:
            rules.append((execute_paths, FS_EXECUTE | FS_READ_FILE))
        for paths, rights in rules:
            for path in paths:
                try:
                    fd = os.open(path, os.O_PATH | os.O_CLOEXEC)
                except FileNotFoundError:
                    continue
                try:
                    allowed = rights if os.path.isdir(path) else rights & _FILE_RIGHTS
                    rule = ctypes.create_string_buffer(struct.pack("<Qi", allowed & fs, fd), 12)
                    if _libc.syscall(_SYS_LANDLOCK_ADD_RULE, ruleset, _LANDLOCK_RULE_PATH_BENEATH, rule, 0) < 0:
                        raise OSError(ctypes.get_errno(), f"landlock_add_rule for {path} failed")
                finally:
                    os.close(fd)
        if _libc.prctl(_PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0:
            raise OSError(ctypes.get_errno(), "PR_SET_NO_NEW_PRIVS failed")
        if _libc.syscall(_SYS_LANDLOCK_RESTRICT_SELF, ruleset, 0) < 0:
            raise OSError(ctypes.get_errno(), "landlock_restrict_self failed")
    finally:
        os.close(ruleset)
    return abi


# -- seccomp ------------------------------------------------------------------------------
_AUDIT_ARCH_X86_64 = 0xC000003E
_NR = {"socket": 41, "clone": 56, "fork": 57, "vfork": 58, "execve": 59, "kill": 62,
       "ptrace": 101, "tkill": 200, "tgkill": 234, "execveat": 322, "clone3": 435,
       "setrlimit": 160, "prlimit64": 302}
# refused outright: changing the mounts, namespaces, limits or clock; kernel modules, keys,
# BPF and perf; another process's memory; io_uring (its operations bypass seccomp);
# signals by pidfd or queue (they would bypass the kill rule)
_REFUSED = {
    "pivot_root": 155, "chroot": 161, "settimeofday": 164, "mount": 165, "umount2": 166,
    "swapon": 167, "swapoff": 168, "reboot": 169, "sethostname": 170, "setdomainname": 171,
    "iopl": 172, "ioperm": 173, "init_module": 175, "delete_module": 176, "clock_settime": 227,
    "kexec_load": 246, "add_key": 248, "request_key": 249, "keyctl": 250, "unshare": 272,
    "perf_event_open": 298, "setns": 308, "process_vm_readv": 310, "process_vm_writev": 311,
    "finit_module": 313, "bpf": 321, "userfaultfd": 323, "pidfd_send_signal": 424,
    "io_uring_setup": 425, "io_uring_enter": 426, "io_uring_register": 427,
    "rt_sigqueueinfo": 129, "rt_tgsigqueueinfo": 297, "pidfd_getfd": 438,
    # opening by file handle skips path checks; the kernel log; process accounting; fanotify
    "name_to_handle_at": 303, "open_by_handle_at": 304, "syslog": 103, "acct": 163,
    "fanotify_init": 300, "kcmp": 312,
}
# Changing a file's owner, mode, times or attributes: the child may be root under Landlock,
# which does not cover metadata, and the answer must be the same in every layer set.
_REFUSED.update({
    "chmod": 90, "fchmod": 91, "chown": 92, "fchown": 93, "lchown": 94, "fchownat": 260,
    "fchmodat": 268, "fchmodat2": 452, "utime": 132, "utimes": 235, "futimesat": 261,
    "utimensat": 280, "setxattr": 188, "lsetxattr": 189, "fsetxattr": 190, "removexattr": 197,
    "lremovexattr": 198, "fremovexattr": 199,
    # System V IPC and POSIX message queues outlive the process that made them: without an
    # IPC namespace of its own a child would leave memory behind, readable by the next run
    # of the same uid (another student's)
    "shmget": 29, "shmat": 30, "shmctl": 31, "shmdt": 67, "semget": 64, "semop": 65,
    "semctl": 66, "semtimedop": 220, "msgget": 68, "msgsnd": 69, "msgrcv": 70, "msgctl": 71,
    "mq_open": 240, "mq_unlink": 241, "mq_timedsend": 242, "mq_timedreceive": 243,
    "mq_notify": 244, "mq_getsetattr": 245,
    # the new mount API: mounting by other names
    "open_tree": 428, "move_mount": 429, "fsopen": 430, "fsconfig": 431, "fsmount": 432,
    "fspick": 433, "mount_setattr": 442,
})
_RET_ALLOW = 0x7FFF0000
_RET_EPERM = 0x00050000 | 1
_RET_ENOSYS = 0x00050000 | 38   # clone3: glibc then falls back to clone, whose flags we can see
_LD_W_ABS, _JEQ_K, _JSET_K, _JGE_K, _RET_K = 0x20, 0x15, 0x45, 0x35, 0x06
_CLONE_THREAD = 0x00010000
# CLONE_NEWNS, NEWCGROUP, NEWUTS, NEWIPC, NEWUSER, NEWPID, NEWNET: no namespace, even with a thread
_CLONE_NAMESPACES = 0x00020000 | 0x02000000 | 0x04000000 | 0x08000000 | 0x10000000 | 0x20000000 | 0x40000000
_AF_UNIX = 1
_SIGKILL = 9
_AT_EMPTY_PATH = 0x1000


def _seccomp_program(pid: int, allow_exec: bool = False, exec_fd: int | None = None) -> list:
    """The filter as (code, jt, jf, k) tuples; jumps are relative, as BPF wants them.

    pid: the process the filter is for (kill may aim at it and its group); allow_exec:
    execve and execveat pass; exec_fd: otherwise, a descriptor that execveat(exec_fd, "",
    ..., AT_EMPTY_PATH) may execute, and nothing else (the Octave launcher's one exec).
    """
    prog = []
    fixups = []  # (index, "jt"/"jf", label)
    labels = {}

    def op(code, k=0, jt=None, jf=None):
        prog.append([code, 0, 0, k])
        for which, target in (("jt", jt), ("jf", jf)):
            if target is not None:
                fixups.append((len(prog) - 1, which, target))

    def label(name):
        labels[name] = len(prog)

    op(_LD_W_ABS, 4)                                     # arch
    op(_JEQ_K, _AUDIT_ARCH_X86_64, jf="eperm")
    op(_LD_W_ABS, 0)                                     # syscall number
    op(_JGE_K, 0x40000000, jt="eperm")                   # the x32 ABI: refused
    op(_JEQ_K, _NR["socket"], jt="socket")
    op(_JEQ_K, _NR["clone"], jt="clone")
    op(_JEQ_K, _NR["clone3"], jt="enosys")
    op(_JEQ_K, _NR["kill"], jt="kill")
    op(_JEQ_K, _NR["tgkill"], jt="tgkill")
    op(_JEQ_K, _NR["prlimit64"], jt="prlimit")
    if exec_fd is not None and not allow_exec:
        op(_JEQ_K, _NR["execveat"], jt="execveat")
    refused = ["fork", "vfork", "ptrace", "tkill", "setrlimit"] + ([] if allow_exec else ["execve", "execveat"])
    for name in refused:
        op(_JEQ_K, _NR[name], jt="eperm")
    for nr in sorted(set(_REFUSED.values())):
        op(_JEQ_K, nr, jt="eperm")
    op(_RET_K, _RET_ALLOW)
    label("prlimit")
    op(_LD_W_ABS, 32)                                    # args[2]: the new limit; NULL only reads
    op(_JEQ_K, 0, jf="eperm")
    op(_LD_W_ABS, 36)
    op(_JEQ_K, 0, jt="allow", jf="eperm")
    label("socket")
    op(_LD_W_ABS, 16)                                    # args[0], low word: the domain
    op(_JEQ_K, _AF_UNIX, jt="allow", jf="eperm")
    label("clone")
    op(_LD_W_ABS, 16)                                    # args[0]: the clone flags
    op(_JSET_K, _CLONE_NAMESPACES, jt="eperm")
    op(_JSET_K, _CLONE_THREAD, jt="allow", jf="eperm")
    label("kill")
    # kill(pid, sig): the kernel reads both as 32-bit ints, so the low words decide
    op(_LD_W_ABS, 24)                                    # args[1]: the signal
    op(_JEQ_K, _SIGKILL, jt="eperm")
    op(_LD_W_ABS, 16)                                    # args[0]: this process (pid), its own
    op(_JEQ_K, pid, jt="allow")                          # group (0), or that group by number (-pid)
    op(_JEQ_K, 0, jt="allow")
    op(_JEQ_K, (-pid) & 0xFFFFFFFF, jt="allow", jf="eperm")
    label("tgkill")
    op(_LD_W_ABS, 32)                                    # args[2]: the signal
    op(_JEQ_K, _SIGKILL, jt="eperm")
    op(_LD_W_ABS, 20)                                    # args[0], high word: 0 for a positive pid
    op(_JEQ_K, 0, jf="eperm")
    op(_LD_W_ABS, 16)                                    # args[0]: the thread group, this one only
    op(_JEQ_K, pid, jt="allow", jf="eperm")
    if exec_fd is not None and not allow_exec:
        label("execveat")
        op(_LD_W_ABS, 16)                                # args[0], low word: the directory fd (an int)
        op(_JEQ_K, exec_fd, jf="eperm")
        op(_LD_W_ABS, 48)                                # args[4], low word: the flags (an int)
        op(_JEQ_K, _AT_EMPTY_PATH, jt="allow", jf="eperm")
    label("allow")
    op(_RET_K, _RET_ALLOW)
    label("eperm")
    op(_RET_K, _RET_EPERM)
    label("enosys")
    op(_RET_K, _RET_ENOSYS)
    for index, which, target in fixups:
        offset = labels[target] - index - 1
        if not 0 <= offset < 256:
            raise ValueError("seccomp jump out of range")
        prog[index][1 if which == "jt" else 2] = offset
    return [tuple(p) for p in prog]


class _SockFilter(ctypes.Structure):
    _fields_ = [("code", ctypes.c_ushort), ("jt", ctypes.c_ubyte), ("jf", ctypes.c_ubyte),
                ("k", ctypes.c_uint)]


class _SockFprog(ctypes.Structure):
    _fields_ = [("len", ctypes.c_ushort), ("filter", ctypes.POINTER(_SockFilter))]


def seccomp_supported() -> bool:
    return platform.system() == "Linux" and platform.machine() in ("x86_64", "AMD64")


def apply_seccomp(allow_exec: bool = False, exec_fd: int | None = None) -> None:
    """Install the filter on this process and all its threads. Raises OSError on failure.

    Filters stack: a second call can only refuse more (the strictest answer wins).
    allow_exec, exec_fd: see _seccomp_program.
    """
    if not seccomp_supported():
        raise OSError("the seccomp filter is written for x86_64 only")
    program = _seccomp_program(os.getpid(), allow_exec, exec_fd)
    filters = (_SockFilter * len(program))(*[_SockFilter(*p) for p in program])
    fprog = _SockFprog(len(program), filters)
    if _libc.prctl(_PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0:
        raise OSError(ctypes.get_errno(), "PR_SET_NO_NEW_PRIVS failed")
    # seccomp(SECCOMP_SET_MODE_FILTER, SECCOMP_FILTER_FLAG_TSYNC, prog): every thread at once
    if _libc.syscall(317, 1, 1, ctypes.byref(fprog)) != 0:
        raise OSError(ctypes.get_errno(), "seccomp(SECCOMP_SET_MODE_FILTER) failed")


def apply_spec(spec: dict) -> None:
    """Apply what the grader's CONFINE spec asks for, in order: Landlock, then seccomp.

    spec: {"landlock": bool, "read": [paths], "write": [paths], "seccomp": bool}. execve is
    never allowed here: what the bootstrap runs after this is Python and the student's
    modules.
    """
    if spec.get("landlock"):
        apply_landlock(spec["read"], spec["write"])
    if spec.get("seccomp"):
        apply_seccomp(allow_exec=False)
