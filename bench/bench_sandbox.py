"""What the sandbox costs, measured side by side in one run.

Prints:
  - round trip per tick through the real sandbox (RemotePilot.tick with a controller
    that returns a constant), pinned to one CPU and unpinned: median and p99, us;
  - a bare pinned pipe round trip between two processes with the same frame size, us;
  - the dynamics' tick (NanoplusDynamics.rotor_command + advance(s, w, 0.002, 1)), us;
  - the whole per-tick overhead of a sandboxed flight (fly() through the sandbox, per
    tick, minus the student's own controller time), us, and its ratio to
    (dynamics tick + bare pinned round trip); goal <= 1.5;
  - child start-up (start to "imported") under bubblewrap vs a plain interpreter
    start with the same imports, ms; goal: within 20 ms.

With --against REV (a git revision), instead: the sandboxed flight's tick and the same
flight in-process, of this tree and of REV (and of REV again: the noise floor of the
ratio), each batch a fresh process, taken in turn A B C .. C B A; medians and ratios.
The goal: the sandboxed tick at most 2x the in-process tick of the same tree.

Run: python3 bench/bench_sandbox.py [--ticks N] [--against REV [--batches N]]
"""
from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from grader.sandbox import Limits, Sandbox, probe_isolation
from grader.sandbox import policy
from grader.sandbox import protocol as P
from reference.dynamics import NanoplusDynamics
from reference.loop import Termination, fly
from reference.student_api import make_params, make_qd
from reference.vehicle import nanoplus

TRIVIAL = '''
HOVER_F = 0.176 * 9.81


def controller(qd, t, qn, params):
    return HOVER_F, (0.0, 0.0, 0.0)
'''
STATE = [0.0, 0.0, 1.0, 0, 0, 0, 1.0, 0, 0, 0, 0, 0, 0]
EULER = [0.0, 0.0, 0.0]
DESIRED = [0.0, 0.0, 1.0] + [0.0] * 8
ECHO = ("import os,sys\nr,w=int(sys.argv[1]),int(sys.argv[2])\nn=%d\n"
        "while True:\n d=os.read(r,n)\n if not d: break\n os.write(w,d)\n" % P.FRAME_BYTES)


def percentiles(samples_s):
    a = np.sort(np.asarray(samples_s)) * 1e6
    return float(np.median(a)), float(a[min(len(a) - 1, int(0.99 * len(a)))])


def sandbox_round_trip(sub: Path, ticks: int, cpu):
    params = nanoplus()
    out = []
    with Sandbox(sub, Limits(controller_call_s=1.0), cpu=cpu) as box:  # cost, not deadlines
        pilot = box.pilot("controller", None, params=params.student_params())
        for k in range(ticks + 200):
            t0 = time.perf_counter()
            pilot.tick(k * 0.002, STATE, EULER, DESIRED)
            out.append(time.perf_counter() - t0)
    return out[200:]


def bare_round_trip(ticks: int, cpu):
    """Parent and a plain child process echoing frames over two pipes."""
    a_r, a_w = os.pipe()
    b_r, b_w = os.pipe()
    saved = os.sched_getaffinity(0)
    if cpu is not None:
        os.sched_setaffinity(0, {cpu})
    child = subprocess.Popen([sys.executable, "-c", ECHO, str(a_r), str(b_w)], pass_fds=(a_r, b_w))
    os.close(a_r)
    os.close(b_w)
    frame = P.encode(1, P.TICK, 0, [0.5] * P.PAYLOAD_VALUES)
    out = []
    try:
        for _ in range(ticks + 200):
            t0 = time.perf_counter()
            os.write(a_w, frame)
            got = 0
            while got < P.FRAME_BYTES:
                got += len(os.read(b_r, P.FRAME_BYTES - got))
            out.append(time.perf_counter() - t0)
    finally:
        os.close(a_w)
        child.wait()
        os.close(b_r)
        os.sched_setaffinity(0, saved)
    return out[200:]


def dynamics_tick(ticks: int):
    params = nanoplus()
    dyn = NanoplusDynamics(params)
    w0 = params.hover_rotor_speed
    s = [0.0, 0.0, 1.0, 0, 0, 0, 1.0, 0, 0, 0, 0, 0, 0, w0, w0, w0, w0]
    F = params.mass * params.gravity
    out = []
    for _ in range(ticks):
        t0 = time.perf_counter()
        w, _n = dyn.rotor_command(F, (0.0, 0.0, 0.0))
        s = dyn.advance(s, w, 0.002, 1)
        out.append(time.perf_counter() - t0)
    return out


def controller_own_time(ticks: int):
    """The trivial controller's call in-process, as the child makes it (qd built, then the call)."""
    ns = {}
    exec(TRIVIAL, ns)
    ctrl = ns["controller"]
    prm = make_params(nanoplus().student_params())
    qd = make_qd(0.0, STATE, EULER, DESIRED)
    out = []
    for _ in range(ticks):
        t0 = time.perf_counter()
        ctrl(qd, 0.0, 0, prm)
        out.append(time.perf_counter() - t0)
    return out


def child_api_work(ticks: int):
    """What the child does per tick besides the controller: make_qd and command_from_student."""
    from reference.student_api import command_from_student
    out = []
    for _ in range(ticks):
        t0 = time.perf_counter()
        make_qd(0.0, STATE, EULER, DESIRED)
        command_from_student((1.7, (0.0, 0.0, 0.0)))
        out.append(time.perf_counter() - t0)
    return out


def flight_per_tick(sub: Path, cpu, t_final: float):
    params = nanoplus()
    hover = np.array(DESIRED)
    # a generous call deadline: this measures cost, and a busy shared machine must not cut it short
    with Sandbox(sub, Limits.for_flight(t_final, controller_call_s=1.0), cpu=cpu) as box:
        pilot = box.pilot("controller", None, params=params.student_params())
        pilot.tick(0.0, STATE, EULER, DESIRED)  # start-up is measured separately
        t0 = time.perf_counter()
        r = fly(pilot, params, trajectory=lambda t: hover,
                termination=Termination(t_final=t_final, min_time=t_final))
        dt = time.perf_counter() - t0
    if r.exit_status != "complete":
        raise SystemExit(f"the benchmark flight ended early: {r.exit_status}: {r.message}")
    return dt / len(r.time), len(r.time)


def local_flight_per_tick(t_final: float):
    """The same flight with the controller in this process (reference.pilot.LocalPilot)."""
    from reference.pilot import LocalPilot
    ns = {}
    exec(TRIVIAL, ns)
    params = nanoplus()
    hover = np.array(DESIRED)
    pilot = LocalPilot(ns["controller"], None, params.student_params())
    t0 = time.perf_counter()
    r = fly(pilot, params, trajectory=lambda t: hover,
            termination=Termination(t_final=t_final, min_time=t_final))
    return (time.perf_counter() - t0) / len(r.time)


def startup_sandbox(sub: Path, cpu):
    params = nanoplus()
    t0 = time.perf_counter()
    with Sandbox(sub, Limits(), cpu=cpu) as box:
        box.pilot("controller", None, params=params.student_params())._ensure_ready()
        t1 = time.perf_counter()
    return t1 - t0


def startup_plain(cpu):
    """The same interpreter, flags and imports (numpy, the API, the submission), no sandbox."""
    site_dir = os.path.dirname(policy.numpy_dirs()[0])
    from reference import student_api
    code = (f"import sys; sys.path[:0] = [{site_dir!r}, {os.path.dirname(student_api.__file__)!r}];"
            "import numpy, student_api")
    pre = (lambda: os.sched_setaffinity(0, {cpu})) if cpu is not None else None
    t0 = time.perf_counter()
    subprocess.run([policy.interpreter(), *policy.PYTHON_FLAGS, "-c", code], check=True, preexec_fn=pre)
    return time.perf_counter() - t0


BATCH = r"""
import sys, tempfile
from pathlib import Path
sys.path.insert(0, "bench")
import bench_sandbox as B
with tempfile.TemporaryDirectory() as tmp:
    sub = Path(tmp) / "sub"
    sub.mkdir()
    (sub / "controller.py").write_text(B.TRIVIAL)
    for p in (Path(tmp), sub, sub / "controller.py"):
        p.chmod(0o755 if p.is_dir() else 0o644)
    t_final = float(sys.argv[1])
    cpu = int(sys.argv[2])
    import time
    cpu0 = time.process_time()
    boxed, ticks = B.flight_per_tick(sub, cpu, t_final)
    parent_cpu = (time.process_time() - cpu0) / ticks  # start-up included: the same for every tree
    print(parent_cpu * 1e6, boxed * 1e6, B.local_flight_per_tick(t_final) * 1e6)
"""


def tree_at(rev: str) -> Path:
    """A copy of the repository's files at git revision rev, in a temporary directory."""
    import io
    import tarfile
    root = Path(__file__).resolve().parents[1]
    done = subprocess.run(["git", "-C", str(root), "archive", rev], capture_output=True)
    if done.returncode != 0:
        raise SystemExit(f"git archive {rev} failed: {done.stderr.decode().strip()}")
    where = Path(tempfile.mkdtemp(prefix="bench-tree-"))
    with tarfile.open(fileobj=io.BytesIO(done.stdout)) as tar:
        tar.extractall(where, filter="data")
    where.chmod(0o755)
    return where


def report_against(rev: str, batches: int, ticks: int, cpu: int) -> None:
    trees = {"this tree": Path(__file__).resolve().parents[1], rev: tree_at(rev), "again": tree_at(rev)}
    boxed = {name: [] for name in trees}
    local = {name: [] for name in trees}
    parent = {name: [] for name in trees}
    names = list(trees)
    for i in range(batches + 1):
        for name in (names if i % 2 == 0 else names[::-1]):
            done = subprocess.run([sys.executable, "-c", BATCH, str(ticks / 500.0), str(cpu)], cwd=trees[name],
                                  capture_output=True, text=True)
            if done.returncode != 0:
                raise SystemExit(f"the batch of {name} failed:\n{done.stderr[-2000:]}")
            if i == 0:
                continue  # warm-up: the page cache, the first bubblewrap
            cpu_us, b, loc = map(float, done.stdout.split()[-3:])
            parent[name].append(cpu_us)
            boxed[name].append(b)
            local[name].append(loc)
    med = statistics.median
    print(f"a {ticks}-tick hover, trivial controller, pinned to CPU {cpu}; medians of {batches} alternating "
          "batches, each a fresh process:")
    print(f"{'':12s}{'sandboxed us/tick':>20s}{'its parent CPU':>16s}{'in-process us/tick':>20s}"
          f"{'sandboxed / in-process':>24s}")
    for name in names:
        ratio = med([a / b for a, b in zip(boxed[name], local[name])])
        print(f"{name:12s}{med(boxed[name]):20.1f}{med(parent[name]):16.1f}{med(local[name]):20.1f}{ratio:24.2f}")
    for what, times in (("sandboxed", boxed), ("sandboxed, parent CPU", parent), ("in-process", local)):
        ratio = med([a / b for a, b in zip(times["this tree"], times[rev])])
        floor = med([a / b for a, b in zip(times["again"], times[rev])])
        print(f"{what} tick: this tree / {rev} = {ratio:.3f}; {rev} / itself = {floor:.3f}")
    ours = med([a / b for a, b in zip(boxed["this tree"], local["this tree"])])
    print(f"goal: sandboxed <= 2 x in-process: {ours:.2f} x ({'met' if ours <= 2 else 'NOT met'})")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ticks", type=int, default=5000)
    ap.add_argument("--cpu", type=int, default=0, help="the CPU to pin to")
    ap.add_argument("--against", metavar="REV", help="this tree's flight tick against REV's, side by side")
    ap.add_argument("--batches", type=int, default=9, help="with --against: batches of each tree")
    args = ap.parse_args()
    if args.against:
        report_against(args.against, args.batches, args.ticks, args.cpu)
        return
    layers = probe_isolation()
    print(f"isolation layers: {', '.join(k for k, v in layers.items() if v is True)}")
    if layers.get("bwrap"):
        pass
    elif layers.get("container"):
        print("bubblewrap is not usable here: the sandbox figures are for the container layer set "
              f"(its startup probe took {layers['container_probe'].get('seconds')} s)")
    elif not policy.strict_possible(layers):
        print("bubblewrap is not usable here: the sandbox figures are for the weak layer")
    with tempfile.TemporaryDirectory() as tmp:
        sub = Path(tmp) / "sub"
        sub.mkdir()
        (sub / "controller.py").write_text(TRIVIAL)
        for p in (Path(tmp), sub, sub / "controller.py"):
            p.chmod(0o755 if p.is_dir() else 0o644)
        n, cpu = args.ticks, args.cpu
        rt_pin = percentiles(sandbox_round_trip(sub, n, cpu))
        rt_free = percentiles(sandbox_round_trip(sub, n, None))
        bare_pin = percentiles(bare_round_trip(n, cpu))
        bare_free = percentiles(bare_round_trip(n, None))
        dyn = percentiles(dynamics_tick(n))
        own = percentiles(controller_own_time(n))
        api = percentiles(child_api_work(n))
        # three of each, interleaved, median: the machine may be shared
        pinned, free, local = [], [], []
        for _ in range(3):
            pinned.append(flight_per_tick(sub, cpu, t_final=n / 500.0))
            free.append(flight_per_tick(sub, None, t_final=n / 500.0))
            local.append(local_flight_per_tick(n / 500.0))
        per_tick, ticks = sorted(pinned)[1]
        per_tick_free, _ = sorted(free)[1]
        local = statistics.median(local)
        overhead = per_tick * 1e6 - own[0]
        overhead_free = per_tick_free * 1e6 - own[0]
        goal = 1.5 * (dyn[0] + bare_pin[0])
        start_box, start_plain = [], []
        for _ in range(9):  # interleaved, so a change in the machine's load hits both
            start_box.append(startup_sandbox(sub, cpu))
            start_plain.append(startup_plain(cpu))
    print(f"{'':44s}{'median':>10s}{'p99':>10s}")
    for name, (med, p99) in [("round trip via sandbox, pinned (us)", rt_pin),
                             ("round trip via sandbox, unpinned (us)", rt_free),
                             ("bare pipe round trip, pinned (us)", bare_pin),
                             ("bare pipe round trip, unpinned (us)", bare_free),
                             ("dynamics tick (us)", dyn),
                             ("trivial controller's own call (us)", own),
                             ("student API work per tick, in the child (us)", api)]:
        print(f"{name:44s}{med:10.1f}{p99:10.1f}")
    print(f"sandboxed flight, {ticks} ticks: pinned {per_tick * 1e6:.1f} us per tick (overhead beyond the "
          f"controller {overhead:.1f} us); unpinned {per_tick_free * 1e6:.1f} us ({overhead_free:.1f} us)")
    print(f"the same flight in-process (LocalPilot): {local * 1e6:.1f} us per tick; the sandbox adds "
          f"{(per_tick - local) * 1e6:.1f} us pinned, {(per_tick_free - local) * 1e6:.1f} us unpinned")
    base = dyn[0] + bare_pin[0]
    print(f"goal: overhead <= 1.5 x (dynamics {dyn[0]:.1f} + bare pinned {bare_pin[0]:.1f}) = {goal:.1f} us; "
          f"ratio overhead / (dynamics + bare): pinned {overhead / base:.2f}, unpinned "
          f"{overhead_free / base:.2f} ({'met' if min(overhead, overhead_free) <= goal else 'NOT met'})")
    sb, pl = 1e3 * statistics.median(start_box), 1e3 * statistics.median(start_plain)
    sb_min, pl_min = 1e3 * min(start_box), 1e3 * min(start_plain)
    print(f"child start-up (start to imported), 9 each: sandbox median {sb:.1f} ms (min {sb_min:.1f}), "
          f"plain interpreter median {pl:.1f} ms (min {pl_min:.1f}); difference of medians {sb - pl:.1f} ms, "
          f"of minima {sb_min - pl_min:.1f} ms (goal <= 20 ms: {'met' if sb_min - pl_min <= 20 else 'NOT met'})")


if __name__ == "__main__":
    main()
