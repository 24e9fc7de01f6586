"""One sandboxed child process: start, frames with deadlines, capped output, a total kill.

The parent never blocks on the child: every wait is a poll() with a timeout, and
stdout/stderr are drained during every wait so a chatty child cannot stall on a
full pipe, nor fill the parent's memory (only the first capture_bytes are kept).
"""
from __future__ import annotations

import os
import select
import shutil
import signal
import subprocess
import time

from . import protocol as P
from .policy import DISK_SAMPLE_S, SCRATCH_CHECK_S, SCRATCH_MAX_ENTRIES, Launch, SandboxUnavailable, uid_processes
from .record import RunRecord
from .scratch import ScratchWatch


MAX_TEXT_RECORDS = 32  # text records the child may send before one reply (nanoplus notes, an error)


class ChildEvent(Exception):
    """The child did something other than answer in time; ``kind`` says what."""

    def __init__(self, kind: str, elapsed: float | None = None, detail: str = ""):
        super().__init__(kind)
        self.kind = kind        # "deadline", "output_limit", "scratch_limit", "eof"
        self.elapsed = elapsed  # s, for "deadline": how long the call really took (None: still running)
        self.detail = detail    # for "scratch_limit": what was over the cap


class Capture:
    """The first ``cap`` bytes of a stream, and how many bytes there were in all."""

    def __init__(self, cap: int):
        self.cap = cap
        self.kept = bytearray()
        self.total = 0

    def add(self, data: bytes) -> None:
        self.total += len(data)
        room = self.cap - len(self.kept)
        if room > 0:
            self.kept += data[:room]

    @property
    def text(self) -> str:
        out = self.kept.decode("utf-8", "replace")
        if self.total > len(self.kept):
            out += f"\n[... {self.total - len(self.kept)} bytes cut]\n"
        return out


class QueueClock:
    """Seconds the child's interpreter and the grader's thread spent runnable but
    waiting for a CPU (the kernel's schedstat run_delay).

    A call's deadline is for the student's code, not for a busy machine: time the
    child or the grader spent queued behind other processes is not counted against
    the call. Where /proc offers no schedstat the clock reads 0 and nothing is credited.
    """

    def __init__(self):
        self._fds = []
        self._child_fd = None
        self.child_run_s = 0.0  # the child's main thread's CPU time at the last reading, s
        self.child_run_at = time.monotonic()  # when that reading was taken
        self.own_s = 0.0  # the grader's thread's share of the latest whole reading, s
        self.watch("/proc/thread-self/schedstat")
        self._own = self._fds[0] if self._fds else None  # the grader's thread alone

    def watch(self, path: str, child: bool = False) -> None:
        try:
            self._fds.append(os.open(path, os.O_RDONLY | os.O_CLOEXEC))
        except OSError:
            return
        if child:
            self._child_fd = self._fds[-1]

    def __call__(self) -> float:
        total = 0.0
        for fd in self._fds:
            value = self._read(fd)
            if fd == self._own:
                self.own_s = value  # the grader's share of this reading, for own() to go on from
            total += value
        return total

    def own(self) -> float:
        """The grader's thread's share alone, s."""
        return self._read(self._own) if self._own is not None else 0.0

    def _read(self, fd: int) -> float:
        try:
            fields = os.pread(fd, 96, 0).split()
            if fd == self._child_fd:  # the same reading: the time it ran (the kernel's, exact)
                self.child_run_s = int(fields[0]) * 1e-9
                self.child_run_at = time.monotonic()
            return int(fields[1]) * 1e-9  # ns
        except (OSError, ValueError, IndexError):
            return 0.0

    def close(self) -> None:
        for fd in self._fds:
            os.close(fd)
        self._fds = []


class DiskClock:
    """Seconds the child's main thread spent blocked in the kernel on the disk during the
    current call (policy.py, "Time blocked on the disk"): its state is read every
    DISK_SAMPLE_S while a call runs, and each interval that ends in state D
    (uninterruptible: writeback throttling, a read from the disk, the journal) counts.
    The kernel's own count (delay accounting) is off by default, so it is sampled."""

    def __init__(self):
        self._fd = None
        self.blocked_s = 0.0
        self._last = 0.0

    def watch(self, pid: int) -> None:
        try:
            self._fd = os.open(f"/proc/{pid}/stat", os.O_RDONLY | os.O_CLOEXEC)
        except OSError:
            self._fd = None  # nothing to read: nothing is credited

    @property
    def watching(self) -> bool:
        return self._fd is not None

    def start(self, now: float) -> None:
        self.blocked_s, self._last = 0.0, now

    def sample(self, now: float) -> None:
        try:
            state = os.pread(self._fd, 512, 0).rsplit(b")", 1)[1].split()[0]
        except (OSError, IndexError):
            return
        if state == b"D":
            self.blocked_s += now - self._last
        self._last = now

    def close(self) -> None:
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None


class Child:
    """A started child: ``call`` sends a frame and returns the reply; ``stop`` ends it all."""

    def __init__(self, launch: Launch, specs: list, params_values: list, extra_frames=()):
        """specs: the bootstrap's CONTROLLER, TRAJECTORY and NANOPLUS arguments
        ("module:function" or "-"); params_values: the PARAMS frame's payload; extra_frames:
        encoded frames sent right after it (the flightsim form's POINTS)."""
        self.launch = launch
        self.limits = launch.limits
        self.record = RunRecord(isolation=list(launch.layers), weakened=launch.weakened,
                                uid=launch.uid, cpu=launch.cpu, probe=launch.probe)
        self.stdout = Capture(self.limits.capture_bytes)
        self.stderr = Capture(self.limits.capture_bytes)
        self.seq = 0
        self.texts: list = []  # (TEXT kind, bytes) records sent with the latest reply
        self.durations: list = []
        self.proc = None
        self._oom_kills0 = _oom_kills()  # the kernel's count, to tell its out-of-memory kills
        self._wait = None  # (status, rusage) once reaped
        self.stopped = False
        self._t0 = self._call_start = time.monotonic()
        req_r, self._req_w = os.pipe()
        self._rep_r, rep_w = os.pipe()
        launch.hand_over(req_r, rep_w)
        # a child that stops reading can never block the grader on a full pipe
        os.set_blocking(self._req_w, False)
        argv = launch.argv + [str(req_r), str(rep_w), launch.submission_inside,
                              *specs, *launch.argv_tail]
        try:
            self.proc = subprocess.Popen(
                argv, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                pass_fds=(req_r, rep_w), env=launch.env, cwd=launch.cwd,
                preexec_fn=launch.preexec, start_new_session=True, close_fds=True)
        except (OSError, subprocess.SubprocessError) as exc:
            for fd in (req_r, rep_w, self._req_w, self._rep_r):
                os.close(fd)
            if launch.uid_lock is not None:
                os.close(launch.uid_lock)
            shutil.rmtree(launch.staging, ignore_errors=True)
            raise SandboxUnavailable(f"the sandboxed child could not be started: {exc}") from None
        finally:
            if self.proc is not None:
                os.close(req_r)
                os.close(rep_w)
        self.run_deadline = self._t0 + self.limits.run_wall_s
        self._out_fd = self.proc.stdout.fileno()
        self._err_fd = self.proc.stderr.fileno()
        self._open = {self._out_fd: self.stdout, self._err_fd: self.stderr}
        self._poller = select.poll()  # one for the run: reply pipe, then stdout and stderr while open
        for fd in (self._rep_r, *self._open):
            self._poller.register(fd, select.POLLIN | select.POLLHUP | select.POLLERR)
        self._queued = QueueClock()
        self._disk = DiskClock()
        self.scratch_watch = None if launch.scratch is None else ScratchWatch(
            launch.scratch, self.proc.pid, self.limits.scratch_mb << 20, SCRATCH_MAX_ENTRIES, SCRATCH_CHECK_S)
        if self.scratch_watch is not None and self.scratch_watch.fd is not None:
            self._poller.register(self.scratch_watch.fd, select.POLLIN)
        self._send(P.encode(0, P.PARAMS, 0, params_values))
        for frame in extra_frames:
            self._send(frame)

    # -- frames -------------------------------------------------------------------------
    def _send(self, frame: bytes) -> bool:
        """Write a request; False when the child no longer reads (it died or closed its end)."""
        try:
            # a frame is smaller than PIPE_BUF, so the write is whole or fails
            return os.write(self._req_w, frame) == len(frame)
        except OSError:  # EPIPE: the child's end is closed; EAGAIN: it stopped reading
            return False

    def _drain(self, fd: int) -> None:
        data = os.read(fd, 1 << 16)
        if data:
            self._open[fd].add(data)
        else:
            del self._open[fd]
            self._poller.unregister(fd)

    def output_exceeded(self) -> bool:
        return self.stdout.total + self.stderr.total > self.limits.output_bytes

    def wait_frame(self, deadline: float, hard_deadline: float, queued0: float | None = None,
                   start: float | None = None, initial: bytes = b"", discount: float = 0.0) -> tuple:
        """One frame's bytes and the time waited, s. Raises ChildEvent.

        deadline, hard_deadline: time.monotonic() values; past deadline the call is
        late (a "deadline" event), and it is watched until hard_deadline only to
        learn how long it really took. queued0: the QueueClock at the call's start;
        given, time spent queued for a CPU since then, and time the child spent blocked
        on the disk (DiskClock), extend both (see QueueClock).
        start: when the call began (its request was sent after), time.monotonic().
        initial: the bytes of this frame already read (by call's quick look); discount:
        the grader's own queueing already known not to be the call's (the same look's).
        """
        start = time.monotonic() if start is None else start
        buf = bytearray(initial)
        poller = self._poller
        credited = 0.0
        # the grader's own wait for a CPU after a wake-up that only the scratch measure or
        # the disk clock asked for: it delays nobody's reply, so it is not credited to the call
        disk = self._disk if queued0 is not None and self._disk.watching else None  # started by call()
        late_after = deadline  # a reply after this is late by the wall clock, forgiven or not

        def not_the_childs() -> float:
            """Time of this call the machine, not the child, took: queued for a CPU, on the disk."""
            if queued0 is None:
                return 0.0
            return self._queued() - queued0 - discount + (disk.blocked_s if disk is not None else 0.0)

        while True:
            if len(buf) == P.FRAME_BYTES:
                now = time.monotonic()
                elapsed = now - start
                if now > late_after:
                    waited = not_the_childs()
                    if now - (waited - credited) > deadline:
                        raise ChildEvent("deadline", elapsed - waited)
                    on_disk = disk.blocked_s if disk is not None else 0.0
                    self._forgiven = (waited - on_disk, on_disk)
                return bytes(buf), elapsed
            now = time.monotonic()
            if now >= hard_deadline:
                extra = not_the_childs() - credited
                if extra > 1e-4 and hard_deadline < self.run_deadline:
                    credited += extra
                    deadline += extra
                    hard_deadline = min(hard_deadline + extra, self.run_deadline)
                    continue
                raise ChildEvent("deadline", None)
            wait_s = hard_deadline - now
            watch = self.scratch_watch
            if watch is not None:
                if watch.due(now):
                    self._check_scratch(now)
                wait_s = min(wait_s, watch.wait_s(now))  # measured while the call runs, too
            if disk is not None:
                # look at the child's state as a long call goes (a quick reply ends the wait)
                wait_s = min(wait_s, DISK_SAMPLE_S)
            # the grader's own queue, read whenever it may be woken for the measure or the disk
            # clock (a quick reply never comes here: call's quick look answered it)
            own0 = self._queued.own() if queued0 is not None and wait_s < hard_deadline - now else None
            events = poller.poll(max(0.0, wait_s) * 1e3 + 0.5)
            if disk is not None and (not events or now - start >= DISK_SAMPLE_S):
                disk.sample(time.monotonic())  # not for a quick reply: nothing to forgive there
            if own0 is not None and not events:
                discount += self._queued.own() - own0
            for fd, _ev in events:
                if fd == self._rep_r:
                    chunk = os.read(fd, P.FRAME_BYTES - len(buf))
                    if not chunk:
                        raise ChildEvent("eof")
                    buf += chunk
                elif watch is not None and fd == watch.fd:
                    watch.read_events()
                else:
                    self._drain(fd)
                    if self.output_exceeded():
                        raise ChildEvent("output_limit")

    def _check_scratch(self, now: float) -> None:
        """End the child at once when its scratch is over the cap (scratch_cap)."""
        over = self.scratch_watch.over(now)
        if over:
            try:
                os.killpg(self.proc.pid, signal.SIGKILL)  # before it writes another byte
            except ProcessLookupError:
                pass
            raise ChildEvent("scratch_limit", detail=over)

    def drain_ready_output(self) -> None:
        """Read whatever output is already waiting (e.g. a traceback sent before an error frame)."""
        while self._open:
            ready = [fd for fd, _ in _poll_now(self._open)]
            if not ready:
                return
            for fd in ready:
                self._drain(fd)
            if self.output_exceeded():
                return

    def call(self, kind: int, payload, deadline_s: float) -> tuple:
        """Send a request, wait for its reply. Outputs: (kind, code, payload, elapsed s).

        Raises ChildEvent ("deadline", "output_limit", "eof"), or P.FrameError /
        ValueError for a reply that is malformed or out of turn.
        """
        self.seq += 1
        now = self._call_start = time.monotonic()
        deadline = min(now + deadline_s, self.run_deadline)
        hard = min(deadline + self.limits.overrun_grace_s, self.run_deadline)
        queued0 = self._queued()  # read before the request goes: all of the call's queueing counts
        self._disk.start(now)
        self._forgiven = (0.0, 0.0)  # (queued, on the disk) of a late reply kept: its last frame's
        if not self._send(P.encode(self.seq, kind, 0, payload)):
            raise ChildEvent("eof")
        quick = self._quick_reply(now, deadline, min(DISK_SAMPLE_S, deadline_s / 8))
        if type(quick) is tuple:
            self.texts = []
            self.durations.append(quick[1])
            return (*quick[0][1:], quick[1])
        (rseq, rkind, code, values), elapsed = self._reply(self.seq, deadline, hard, queued0, now, quick,
                                                          self._look_discount)
        self.record.queued_credit_s += self._forgiven[0]
        self.record.disk_credit_s += self._forgiven[1]
        self.durations.append(elapsed)
        if rkind == P.ERROR:
            self.drain_ready_output()  # the traceback the child printed just before
        return rkind, code, values, elapsed

    def _quick_reply(self, start: float, deadline: float, look_s: float):
        """The common case at the cost of one poll and one read: a whole reply frame
        within look_s, and nothing else to read or measure. Outputs: ((seq, kind, code, payload),
        elapsed s) then; otherwise the bytes of the frame read so far (maybe b""), for
        wait_frame to go on from, which handles everything else (late replies and their
        credit, the child's output, the scratch measure, the disk clock)."""
        self._look_discount = 0.0
        watch = self.scratch_watch
        if look_s < 1e-3 or watch is not None and (watch.due(start) or watch.wait_s(start) < look_s):
            return b""  # poll waits whole milliseconds: a deadline under 8 ms has no quick look
        events = self._poller.poll(max(0.0, look_s) * 1e3)
        if len(events) != 1 or events[0][0] != self._rep_r:
            if not events:
                # woken by the look's own timer: the grader's wait for a CPU since the call
                # began delayed no reply (there was none), so it is not the call's
                self._look_discount = self._queued.own() - self._queued.own_s
                if self._disk.watching:
                    self._disk.sample(time.monotonic())  # as wait_frame does after a quiet wait
            return b""
        chunk = os.read(self._rep_r, P.FRAME_BYTES)
        if len(chunk) != P.FRAME_BYTES:
            if not chunk:
                raise ChildEvent("eof")
            return chunk
        now = time.monotonic()
        if now > deadline:
            return chunk  # late: wait_frame decides, with the time the machine took
        frame = P.decode(chunk)
        if frame[0] != self.seq or frame[1] != P.REPLY:
            return chunk  # _reply collects the text, says what is wrong, or drains the traceback
        return frame, now - start

    def _reply(self, seq: int, deadline: float, hard: float, queued0=None, start=None,
               initial: bytes = b"", discount: float = 0.0) -> tuple:
        """The decoded reply to request seq, and the time waited; the TEXT records sent
        before it are kept in ``self.texts`` as (kind, bytes). Raises ChildEvent,
        P.FrameError or ValueError (a reply out of turn, or too much text).
        initial, discount: the first frame's bytes already read, and wait_frame's discount."""
        self.texts = []
        part_kind, parts = None, bytearray()
        while True:
            frame, elapsed = self.wait_frame(deadline, hard, queued0, start, initial, discount)
            initial, discount = b"", 0.0
            rseq, rkind, code, values = P.decode(frame)
            if rseq != seq:
                raise ValueError(f"a reply numbered {rseq} to request {seq}")
            if rkind != P.TEXT:
                if part_kind is not None:
                    raise ValueError("a text record left unfinished")
                return (rseq, rkind, code, values), elapsed
            if code not in P.TEXT_KINDS or (part_kind is not None and code != part_kind):
                raise ValueError(f"a text frame of unknown kind {code}")
            data, last = P.text_part(values)
            parts += data
            part_kind = code
            if len(parts) > P.TEXT_MAX_BYTES:
                raise ValueError("a text record longer than the protocol allows")
            if last:
                if len(self.texts) >= MAX_TEXT_RECORDS:
                    raise ValueError(f"more than {MAX_TEXT_RECORDS} text records before one reply")
                self.texts.append((part_kind, bytes(parts)))
                part_kind, parts = None, bytearray()

    def cpu_at_most(self) -> float:
        """An upper bound of the CPU time (s) the child's main thread had used by now: the
        kernel's count at its latest reading plus the wall time since. Where the
        rusage of a killed child undercounts (it is sampled), this tells whether a SIGKILL
        can have been the CPU limit's (an Octave child ignores the SIGXCPU before it)."""
        clock = self._queued  # the reading may predate the call: the bound counts from the reading
        return clock.child_run_s + max(0.0, time.monotonic() - clock.child_run_at)

    def wait_ready(self) -> tuple:
        """The child's first frame (READY or an import ERROR). Outputs: (kind, code, payload)."""
        deadline = min(self._t0 + self.limits.import_s, self.run_deadline)
        (_seq, kind, code, values), _ = self._reply(0, deadline, deadline)
        self.record.start_s = time.monotonic() - self._t0
        self.drain_ready_output()
        pid = self._interpreter_pid()
        if pid is not None:
            self._queued.watch(f"/proc/{pid}/schedstat", child=True)
            self._disk.watch(pid)
            if self.scratch_watch is not None:
                self.scratch_watch.pid = pid  # whose deleted files still open count (not bwrap's)
        if kind not in (P.READY, P.ERROR):
            raise ValueError("a first frame that is neither ready nor an error")
        return kind, code, values

    def _interpreter_pid(self) -> int | None:
        """The host pid of the child's interpreter: bwrap's one child, or the process itself."""
        if "bwrap" not in self.launch.layers:
            return self.proc.pid
        try:
            with open(f"/proc/{self.proc.pid}/task/{self.proc.pid}/children") as f:
                kids = f.read().split()
        except OSError:
            return None
        return int(kids[0]) if len(kids) == 1 else None

    # -- the end ------------------------------------------------------------------------
    def _reap(self, block: bool) -> bool:
        """wait4 on the child (not Popen's wait, which would lose the resource usage)."""
        if self._wait is None:
            try:
                pid, status, usage = os.wait4(self.proc.pid, 0 if block else os.WNOHANG)
            except ChildProcessError:
                return True
            if pid == 0:
                return False
            self._wait = (status, usage)
            self.proc.returncode = status  # reaped here, so Popen must not wait again
        return True

    def oom_kills_since_start(self) -> int:
        """How many processes the kernel's out-of-memory killer ended since this child started."""
        return _oom_kills() - self._oom_kills0

    def alive(self) -> bool:
        return not self._reap(block=False)

    def exit_status(self, wait_s: float = 0.0):
        """(exit_code, signal_name) if the child has ended within wait_s seconds, else None."""
        end = time.monotonic() + wait_s
        while True:
            if self._reap(block=False):
                return _decode_wait(self._wait[0])
            if time.monotonic() >= end:
                return None
            self.drain_ready_output()
            time.sleep(0.005)

    def stop(self, stopped_by: str = "finished") -> dict:
        """End the child and everything it started; fill and return the run record."""
        if self.stopped:
            return self.record.as_dict()
        self.stopped = True
        rec = self.record
        rec.stopped_by = stopped_by
        tree_cpu, tree_rss = _tree_usage(self.proc.pid)
        if stopped_by in ("finished", "student_error") and self.alive():  # it still answers: let it exit
            self._send(P.encode(self.seq + 1, P.BYE))
            end = time.monotonic() + 0.5
            while self.alive() and time.monotonic() < end and not self.output_exceeded():
                for fd, _ in _poll_now(self._open, 0.01):
                    self._drain(fd)
        try:
            os.killpg(self.proc.pid, signal.SIGKILL)  # bwrap's group; its pid namespace dies with it
        except ProcessLookupError:
            pass
        self._reap(block=True)
        status, usage = self._wait
        rec.wall_s = time.monotonic() - self._t0
        # bwrap does not wait for its pid-namespace children in a way that reaches our
        # rusage, so the tree is also read from /proc just before the end: take the larger
        rec.cpu_s = max(usage.ru_utime + usage.ru_stime, tree_cpu)
        rec.max_rss_mb = max(usage.ru_maxrss / 1024.0, tree_rss)
        rec.exit_code, rec.signal = _decode_wait(status)
        if self.launch.uid is not None:
            rec.survivors = _kill_uid(self.launch.uid)
        for fd in list(self._open):
            for _ in range(64):  # what is left in the pipes, still capped
                if fd not in self._open or not _poll_now({fd: None}):
                    break
                self._drain(fd)
        self._open = {}
        rec.stdout_bytes, rec.stderr_bytes = self.stdout.total, self.stderr.total
        rec.set_calls(self.durations)
        for f in (self.proc.stdout, self.proc.stderr):
            f.close()
        for fd in (self._req_w, self._rep_r):
            try:
                os.close(fd)
            except OSError:
                pass
        self._queued.close()
        self._disk.close()
        if self.scratch_watch is not None:
            self.scratch_watch.close()
        shutil.rmtree(self.launch.staging, ignore_errors=True)
        if self.launch.uid_lock is not None:
            os.close(self.launch.uid_lock)  # the uid is free for another run only now
            self.launch.uid_lock = None
        return rec.as_dict()


def _poll_now(fds, timeout_s: float = 0.0):
    p = select.poll()
    for fd in fds:
        p.register(fd, select.POLLIN | select.POLLHUP)
    return p.poll(timeout_s * 1e3)


def _decode_wait(status: int) -> tuple:
    """(exit_code, signal name) from a wait status. bwrap reports a child killed by
    signal N as exit 128 + N, which is read as that signal."""
    if os.WIFSIGNALED(status):
        return None, signal.Signals(os.WTERMSIG(status)).name
    code = os.WEXITSTATUS(status)
    if code > 128 and code - 128 in signal.Signals._value2member_map_:
        return code, signal.Signals(code - 128).name
    return code, None


def _oom_kills() -> int:
    """The kernel's count of out-of-memory kills (/proc/vmstat oom_kill; 0 where it has none)."""
    try:
        with open("/proc/vmstat") as f:
            for line in f:
                if line.startswith("oom_kill "):
                    return int(line.split()[1])
    except (OSError, ValueError):
        pass
    return 0


_TICK = os.sysconf("SC_CLK_TCK")


def _tree_usage(root: int) -> tuple:
    """(CPU s, peak RSS MiB) over root and its live descendants, read from /proc."""
    cpu, rss, todo, seen = 0.0, 0.0, [root], set()
    while todo:
        pid = todo.pop()
        if pid in seen:
            continue
        seen.add(pid)
        try:
            with open(f"/proc/{pid}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            cpu += (int(fields[11]) + int(fields[12])) / _TICK  # utime, stime
            with open(f"/proc/{pid}/status") as f:
                for line in f:
                    if line.startswith("VmHWM:"):
                        rss = max(rss, int(line.split()[1]) / 1024.0)
            for tid in os.listdir(f"/proc/{pid}/task"):
                with open(f"/proc/{pid}/task/{tid}/children") as f:
                    todo.extend(int(c) for c in f.read().split())
        except (OSError, ValueError, IndexError):
            continue
    return cpu, rss


def _kill_uid(uid: int, settle_s: float = 0.5) -> int:
    """Wait for the slot uid's processes to die with the namespace; kill and count any left."""
    end = time.monotonic() + settle_s
    while True:
        left = uid_processes(uid)
        if not left or time.monotonic() >= end:
            break
        time.sleep(0.01)
    for pid in left:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    return len(left)
