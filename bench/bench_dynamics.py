"""Benchmark of the reference dynamics: cost per control tick, real-time factor, accuracy,
and the same tick in RotorPy, all measured in one run.

    python3 bench/bench_dynamics.py [--batches N] [--ticks N] [--no-rotorpy] [--against REV]

Prints:
    tick     one 500 Hz control tick of the dynamics: rotor_command (mixing and
             limits) + advance over 2 ms (RK4), median over batches, microseconds;
    RotorPy  the same tick in RotorPy's Multirotor.step (Nano+ parameters,
             rotor-speed commands, aerodynamics off), timed in its own venv
             (bench/.rotorpy-venv, created and filled from PyPI if absent) in a
             helper process, its batches alternating with ours, and the ratio; then
             how far apart the two end up after the same rotor commands (they
             must agree, or they did not simulate the same vehicle);
    flight   the real-time factor of a closed-loop helix flight in this process
             (simulated s per wall-clock s), with the instructor's controller
             from submissions/reference/controller.py if it exists, else the
             small PD controller below;
    accuracy the largest position difference (m) between that flight and a
             replay of its recorded rotor commands through solve_ivp (DOP853,
             rtol 1e-10) on the same equations: the error of the fixed-step
             integrator alone.
    worlds   the same tick, and the loop's tick (fly() with a pilot that returns
             a constant command, so the loop's own cost is what is timed), calm
             and with each disturbance of reference.world on, batches
             alternating: what a disturbance costs when it is there;
    against  with --against REV (a git revision, e.g. main), the dynamics tick
             and the calm loop tick of reference/ as it is at REV, extracted from
             git into a temporary package and timed in batches alternating with
             ours: what a change costs a scenario that does not use it.
Goals (issue 2): at most 30 us per tick and at least 40 times faster than RotorPy.
"""
from __future__ import annotations

import argparse
import importlib
import importlib.util
import io
import json
import math
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

from reference import nanoplus, simulate, trajectories
from reference.dynamics import NanoplusDynamics

ROOT = Path(__file__).resolve().parent.parent
VENV = ROOT / "bench" / ".rotorpy-venv"
VENV_PYTHON = VENV / "bin" / "python"
ROTORPY_REQUIREMENT = "rotorpy==3.0.0"
ROTORPY_TICK = ROOT / "bench" / "rotorpy_tick.py"
REFERENCE_CONTROLLER = ROOT / "submissions" / "reference" / "controller.py"
TICK_S = 0.002  # 500 Hz
GOAL_US, GOAL_RATIO = 30.0, 40.0


# ----- our tick ------------------------------------------------------------------
class OurTick:
    """Times batches of rotor_command + advance(2 ms), the dynamics' share of one control tick.

    dynamics: the plant to time (default: the Nano+'s NanoplusDynamics); it has
    the interface of reference.dynamics, of this tree or of another revision's.
    """

    def __init__(self, ticks: int, dynamics=None):
        p = nanoplus()
        self.dyn = dynamics if dynamics is not None else NanoplusDynamics(p, "first_order")
        self.start = [0.0] * 6 + [1.0, 0.0, 0.0, 0.0] + [0.0] * 3 + [p.hover_rotor_speed] * 4
        # Commands as the loop passes them (F a float, M a numpy array), gently varying.
        self.commands = [(p.weight * (1 + 0.01 * math.sin(0.01 * k)),
                          np.array([1e-5 * math.sin(0.02 * k), -1e-5 * math.cos(0.03 * k), 1e-6]))
                         for k in range(ticks)]

    def batch(self) -> float:
        """Mean cost of one tick over a batch, microseconds."""
        dyn, s = self.dyn, self.start
        if hasattr(dyn, "start"):  # a DisturbedPlant: it needs the tick index, and the initial rotor speeds
            dyn.start(s)
            t0 = time.perf_counter()
            for k, (F, M) in enumerate(self.commands):
                w_cmd, _ = dyn.rotor_command(F, M, k)
                s = dyn.advance(s, w_cmd, TICK_S, 1, k)
            return (time.perf_counter() - t0) / len(self.commands) * 1e6
        t0 = time.perf_counter()
        for F, M in self.commands:
            w_cmd, _ = dyn.rotor_command(F, M)
            s = dyn.advance(s, w_cmd, TICK_S, 1)
        return (time.perf_counter() - t0) / len(self.commands) * 1e6


# ----- RotorPy's tick, in its own venv --------------------------------------------
def ensure_rotorpy() -> str | None:
    """Make bench/.rotorpy-venv hold RotorPy; returns None when ready, else why not."""
    if VENV_PYTHON.exists() and _venv_has_rotorpy():
        return None
    print(f"installing {ROTORPY_REQUIREMENT} into {VENV.relative_to(ROOT)} (once) ...", flush=True)
    steps = ([[sys.executable, "-m", "venv", str(VENV)]] if not VENV_PYTHON.exists() else []) + \
        [[str(VENV_PYTHON), "-m", "pip", "install", "--quiet", ROTORPY_REQUIREMENT]]
    for cmd in steps:
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode != 0:
            tail = (done.stderr or done.stdout).strip().splitlines()[-3:]
            return f"`{' '.join(cmd)}` failed: {' | '.join(tail)}"
    return None if _venv_has_rotorpy() else "RotorPy still does not import in the venv"


def _venv_has_rotorpy() -> bool:
    probe = subprocess.run([str(VENV_PYTHON), "-c", "import rotorpy.vehicles.multirotor"],
                           capture_output=True, text=True)
    return probe.returncode == 0


def rotor_commands(ticks: int) -> list:
    """Per-tick rotor-speed commands (rpm) near hover, varying so the vehicle rolls, pitches and yaws."""
    hover = nanoplus().hover_rotor_speed
    return [[hover * (1.0 + 0.004 * math.sin(0.05 * k + phase)) for phase in (0.0, 1.0, 2.5, 4.0)]
            for k in range(ticks)]


class RotorPyTick:
    """RotorPy's Multirotor.step in a helper process of its venv, one batch per request."""

    def __init__(self, commands: list):
        p = nanoplus()
        vehicle = {"mass": p.mass, "I": p.I.tolist(), "arm_length": p.arm_length, "kF": p.kF,
                   "kM": p.kM, "km": p.km, "rotor_speed_min": p.rotor_speed_min,
                   "rotor_speed_max": p.rotor_speed_max, "hover_rotor_speed": p.hover_rotor_speed,
                   "tick_s": TICK_S}
        self.proc = subprocess.Popen(
            [str(VENV_PYTHON), str(ROTORPY_TICK)], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
            stderr=subprocess.PIPE, text=True,
            env={k: v for k, v in os.environ.items() if k != "PYTHONPATH"})
        self.version = self._ask(json.dumps({"vehicle": vehicle, "rotor_commands_rpm": commands}))["ready"]

    def _ask(self, line: str) -> dict:
        self.proc.stdin.write(line + "\n")
        self.proc.stdin.flush()
        answer = self.proc.stdout.readline()
        if not answer:
            err = self.proc.stderr.read().strip().splitlines()
            raise RuntimeError("RotorPy helper failed: " + (err[-1] if err else "no output"))
        return json.loads(answer)

    def batch(self) -> float:
        """Mean cost of one step over a batch, microseconds."""
        return self._ask("batch")["us_per_tick"]

    def end(self) -> dict:
        """Where the last batch ended (final_pos_m, final_quat_wxyz); stops the helper."""
        final = self._ask("end")
        self.proc.communicate(timeout=30)
        return final


def gap_to_rotorpy(commands: list, rotorpy_out: dict) -> tuple:
    """Fly RotorPy's command list through our dynamics, to show both timed the same vehicle.

    Returns the gaps in end position (m) and attitude (rad), and how far ours
    moved (m) and turned (rad), for scale: a mismatch of model, units or rotor
    layout would show as a gap of the order of the motion itself.
    """
    p = nanoplus()
    dyn = NanoplusDynamics(p, "first_order")
    s = [0.0] * 6 + [1.0, 0.0, 0.0, 0.0] + [0.0] * 3 + [p.hover_rotor_speed] * 4
    for w_cmd in commands:
        s = dyn.advance(s, w_cmd, TICK_S, 1)
    dpos = float(np.linalg.norm(np.array(s[:3]) - rotorpy_out["final_pos_m"]))
    q, q_theirs = np.array(s[6:10]), np.array(rotorpy_out["final_quat_wxyz"])
    if q @ q_theirs < 0:
        q_theirs = -q_theirs
    # 2 |q - q'| is the angle between the attitudes to first order, rad (acos loses it near 1).
    datt = 2.0 * float(np.linalg.norm(q - q_theirs))
    turned = 2.0 * math.acos(min(1.0, abs(s[6])))
    return dpos, datt, float(np.linalg.norm(s[:3])), turned


# ----- a closed-loop flight ---------------------------------------------------------
def pd_controller(qd, t, qn, params):
    """Small-angle PD tracking (handout, sections 4.2-4.4); F in N, M in N m."""
    s = qd[qn]
    g, m = params["gravity"], params["mass"]
    acc = (s.acc_des + np.array([3.0, 3.0, 4.0]) * (s.vel_des - s.vel)
           + np.array([4.0, 4.0, 6.0]) * (s.pos_des - s.pos))
    yaw = s.yaw_des
    roll_des = (acc[0] * math.sin(yaw) - acc[1] * math.cos(yaw)) / g
    pitch_des = (acc[0] * math.cos(yaw) + acc[1] * math.sin(yaw)) / g
    err = np.array([roll_des, pitch_des, yaw]) - s.euler
    rate_err = np.array([0.0, 0.0, s.yawdot_des]) - s.omega
    M = np.asarray(params["I"]) @ (np.array([150.0, 150.0, 60.0]) * err
                                   + np.array([20.0, 20.0, 12.0]) * rate_err)
    return m * (g + acc[2]), M


def load_controller():
    """The instructor's controller if present (a fresh module: it may keep state), else the PD."""
    if not REFERENCE_CONTROLLER.exists():
        return pd_controller, "the bench's PD controller"
    spec = importlib.util.spec_from_file_location("bench_reference_controller", REFERENCE_CONTROLLER)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.controller, str(REFERENCE_CONTROLLER.relative_to(ROOT))


def fly_helix():
    controller, who = load_controller()
    helix = trajectories.make("helix")
    t0 = time.perf_counter()
    res = simulate(controller, helix, nanoplus(), t_final=20.0)
    wall = time.perf_counter() - t0
    return res, wall, who


def integrator_error_m(res) -> float:
    """Max |pos - replay| (m): the recorded commands, held per tick, through DOP853."""
    dyn = NanoplusDynamics(nanoplus(), res.motors)

    def rhs(t, s, w_des):
        return dyn.derivative(s.tolist(), w_des)

    s = np.concatenate([res.pos[0], res.vel[0], res.quat[0], res.omega[0], res.rotor_speeds[0]])
    worst = 0.0
    for k in range(len(res.time) - 1):
        w_des = [float(v) for v in res.rotor_speeds_commanded[k]]
        if res.motors == "ideal":
            s[13:17] = w_des
        sol = solve_ivp(rhs, (res.time[k], res.time[k + 1]), s, method="DOP853",
                        rtol=1e-10, atol=1e-12, args=(w_des,))
        s = sol.y[:, -1]
        s[6:10] /= np.linalg.norm(s[6:10])  # the exact solution has |q| = 1; RK4 renormalises too
        worst = max(worst, float(np.linalg.norm(s[:3] - res.pos[k + 1])))
    return worst


# ----- disturbances, and another revision --------------------------------------------
class ConstantPilot:
    """A pilot (reference.pilot) that returns the hover command: fly()'s own cost per tick is left."""

    owns_trajectory = False

    def __init__(self, weight: float):
        self.command = (weight, np.zeros(3))

    def tick(self, t, state, euler, desired):
        return self.command[0], self.command[1], desired

    def close(self):
        pass


class LoopTick:
    """Times fly() per tick: a hover at (0, 0, 1) with a constant-command pilot, no termination.

    reference_pkg: the reference package to time (this tree's, or another revision's);
    world: a reference.world.World for this tree's fly, or None.
    """

    def __init__(self, ticks: int, reference_pkg, world=None):
        self.loop = importlib.import_module(reference_pkg.__name__ + ".loop")
        self.params = reference_pkg.nanoplus()
        self.hover = np.array([0.0, 0.0, 1.0] + [0.0] * 8)
        self.t_final = ticks * TICK_S
        self.world = world

    def batch(self) -> float:
        term = self.loop.Termination(t_final=self.t_final, min_time=1e9, fly_away_m=1e9,
                                     max_speed=1e9, max_spin=1e9)
        extra = {} if self.world is None else {"world": self.world}
        pilot = ConstantPilot(self.params.weight)
        t0 = time.perf_counter()
        res = self.loop.fly(pilot, self.params, trajectory=lambda t: self.hover, termination=term, **extra)
        return (time.perf_counter() - t0) / len(res.time) * 1e6


class StudentLoopTick:
    """Times a whole student-API tick: fly() with LocalPilot and a trivial controller (the hover
    command, returned as (float, ndarray) as students return it), the controller given qd and
    params as every submission is; with own_trajectory, the trajectory is a student-API function
    returning a dict (reference.simulate's path), else the grader's hover array.

    reference_pkg: the reference package to time (this tree's, or another revision's).
    """

    def __init__(self, ticks: int, reference_pkg, own_trajectory: bool = False):
        self.pkg = reference_pkg
        self.loop = importlib.import_module(reference_pkg.__name__ + ".loop")
        self.params = reference_pkg.nanoplus()
        self.t_final = ticks * TICK_S
        self.own = own_trajectory
        weight, zero = self.params.weight, np.zeros(3)
        self.controller = lambda qd, t, qn, params: (weight, zero)
        hover = {"pos": np.array([0.0, 0.0, 1.0]), "vel": np.zeros(3), "acc": np.zeros(3), "yaw": 0.0,
                 "yawdot": 0.0}
        self.trajectory = lambda t, qn: hover
        self.hover = np.array([0.0, 0.0, 1.0] + [0.0] * 8)

    def batch(self) -> float:
        term = self.loop.Termination(t_final=self.t_final, min_time=1e9, fly_away_m=1e9,
                                     max_speed=1e9, max_spin=1e9)
        pilot = self.pkg.LocalPilot(self.controller, self.trajectory if self.own else None,
                                    self.params.student_params())
        t0 = time.perf_counter()
        res = self.loop.fly(pilot, self.params, trajectory=None if self.own else (lambda t: self.hover),
                            termination=term)
        return (time.perf_counter() - t0) / len(res.time) * 1e6


def worlds() -> dict:
    """One World per disturbance, and one with all of them (reference.world)."""
    from reference.faults import MotorGainDrop, RotorSpeedCut
    from reference.sensors import SensorNoise
    from reference.wind import Gust, Turbulence, Wind
    from reference.world import World
    noise = SensorNoise(11, {"pos": 0.005, "vel": 0.02, "euler": 0.005, "omega": 0.02}, {"pos": 0.001})
    return {
        "calm World()": World(),
        "constant wind": World(wind=Wind((-3.0, 0.0, 0.0))),
        "wind + turbulence + gust": World(wind=Wind((-3.0, 0.0, 0.0), turbulence=Turbulence(0.5, 1.0, 7),
                                                    gust=Gust(1.0, 0.5, (0.0, 0.3, 0.0)))),
        "sensor noise + bias": World(noise=noise),
        "delays (2 + 1 ticks)": World(state_ticks=2, command_ticks=1),
        "motor faults": World(speed_cut=RotorSpeedCut(2, 0.9, 0.0), km_drop=MotorGainDrop(3, 0.5, 0.0)),
        "all of them": World(wind=Wind((-3.0, 0.0, 0.0), turbulence=Turbulence(0.5, 1.0, 7)), noise=noise,
                             state_ticks=2, command_ticks=1, speed_cut=RotorSpeedCut(2, 0.9, 0.0),
                             km_drop=MotorGainDrop(3, 0.5, 0.0)),
    }


def alternate(timers: dict, batches: int) -> dict:
    """us per tick of each timer's batches, taken in turn so that all see the same load, in the
    order A B .. then .. B A, so that none gains from always going first."""
    for timer in timers.values():
        timer.batch()  # warm-up
    times = {name: [] for name in timers}
    names = list(timers)
    for i in range(batches):
        for name in (names if i % 2 == 0 else names[::-1]):
            times[name].append(timers[name].batch())
    return times


def reference_at(rev: str):
    """The reference package as it is at git revision rev, imported under another name."""
    done = subprocess.run(["git", "-C", str(ROOT), "archive", rev, "reference"], capture_output=True)
    if done.returncode != 0:
        raise SystemExit(f"git archive {rev} failed: {done.stderr.decode().strip()}")
    where = Path(tempfile.mkdtemp(prefix="bench-reference-"))
    with tarfile.open(fileobj=io.BytesIO(done.stdout)) as tar:
        tar.extractall(where, filter="data")
    name = "reference_at_" + "".join(c if c.isalnum() else "_" for c in rev)
    (where / "reference").rename(where / name)
    sys.path.insert(0, str(where))
    return importlib.import_module(name)


def report_worlds(batches: int, ticks: int) -> None:
    import reference
    from reference.plant import DisturbedPlant
    p = nanoplus()
    ticks_of = {"calm (NanoplusDynamics)": OurTick(ticks)}
    loops = {"calm (no world)": LoopTick(ticks, reference)}
    for name, world in worlds().items():
        if world.acts_on_vehicle:
            ticks_of[name] = OurTick(ticks, DisturbedPlant(p, "first_order", world, TICK_S))
        loops[name] = LoopTick(ticks, reference, world)
    dyn = alternate(ticks_of, batches)
    print(f"dynamics tick with each disturbance on (median of {batches} alternating batches of {ticks}):")
    for name, us in dyn.items():
        ratio = statistics.median([a / b for a, b in zip(us, dyn["calm (NanoplusDynamics)"])])
        print(f"  {name:28s} {statistics.median(us):8.2f} us  ({ratio:.2f} x calm)")
    lp = alternate(loops, batches)
    print(f"fly() tick, constant-command pilot (median of {batches} alternating batches of {ticks}):")
    for name, us in lp.items():
        ratio = statistics.median([a / b for a, b in zip(us, lp["calm (no world)"])])
        print(f"  {name:28s} {statistics.median(us):8.2f} us  ({ratio:.2f} x calm)")
    student = alternate({"the grader's trajectory": StudentLoopTick(ticks, reference),
                         "the student's trajectory": StudentLoopTick(ticks, reference, own_trajectory=True)},
                        batches)
    print(f"a whole tick through the student API (LocalPilot, a trivial controller; median of {batches} "
          f"alternating batches of {ticks}; goal <= {GOAL_US:g} us):")
    for name, us in student.items():
        print(f"  {name:28s} {statistics.median(us):8.2f} us")


def report_against(rev: str, batches: int, ticks: int) -> None:
    """This tree against rev, and rev against a second copy of itself: the noise floor of the ratio."""
    import reference
    old, again = reference_at(rev), reference_at(rev + "^{commit}")
    timers = {"this tree": OurTick(ticks)}
    for name, pkg in ((rev, old), ("again", again)):
        dyn_module = importlib.import_module(pkg.__name__ + ".dynamics")
        timers[name] = OurTick(ticks, dyn_module.NanoplusDynamics(pkg.nanoplus(), "first_order"))
    dyn = alternate(timers, batches)
    loops = alternate({"this tree": LoopTick(ticks, reference), rev: LoopTick(ticks, old),
                       "again": LoopTick(ticks, again)}, batches)
    student = alternate({"this tree": StudentLoopTick(ticks, reference, True), rev: StudentLoopTick(ticks, old, True),
                         "again": StudentLoopTick(ticks, again, True)}, batches)
    for what, times in (("dynamics tick", dyn), ("fly() tick, calm", loops), ("student-API tick", student)):
        ours, theirs = times["this tree"], times[rev]
        ratio = statistics.median([a / b for a, b in zip(ours, theirs)])
        floor = statistics.median([a / b for a, b in zip(times["again"], theirs)])
        print(f"{what:18s} this tree {statistics.median(ours):8.2f} us, {rev} {statistics.median(theirs):8.2f} us: "
              f"this tree / {rev} = {ratio:.3f}; {rev} / itself = {floor:.3f} "
              f"(medians of {batches} ratios of neighbouring batches)")
    # and the same numbers: the batch's commands through both, state by state
    states = []
    for timer in (timers["this tree"], timers[rev]):
        s, trace = timer.start, []
        for F, M in timer.commands:
            s = timer.dyn.advance(s, timer.dyn.rotor_command(F, M)[0], TICK_S, 1)
            trace.append(s)
        states.append(trace)
    same = states[0] == states[1]
    print(f"the same {ticks} commands through both give {'bit-identical' if same else 'DIFFERENT'} states")


# ----- report --------------------------------------------------------------------------
def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--batches", type=int, default=21, help="timed batches of each")
    ap.add_argument("--ticks", type=int, default=2000, help="ticks per batch of ours")
    ap.add_argument("--rotorpy-ticks", type=int, default=200, help="ticks per batch of RotorPy's")
    ap.add_argument("--no-rotorpy", action="store_true", help="skip the RotorPy comparison")
    ap.add_argument("--against", metavar="REV", help="also time reference/ at this git revision, side by side")
    ap.add_argument("--only-worlds", action="store_true",
                    help="time only the disturbances (and --against), not RotorPy, the flight or its accuracy")
    args = ap.parse_args(argv)
    if args.only_worlds:
        print(f"python {sys.version.split()[0]}, numpy {np.__version__}, {os.cpu_count()} cpu(s)")
        if args.against:
            report_against(args.against, args.batches, args.ticks)
        report_worlds(args.batches, args.ticks)
        return 0

    why_not = None if args.no_rotorpy else ensure_rotorpy()
    ours = OurTick(args.ticks)
    commands = rotor_commands(args.rotorpy_ticks)
    theirs = RotorPyTick(commands) if not args.no_rotorpy and why_not is None else None
    # Batches alternate, ours then RotorPy's, so both see the same load; the
    # ratio is the median of the ratios of neighbouring batches.
    ours.batch()  # warm-up
    our_us, their_us = [], []
    for _ in range(args.batches):
        our_us.append(ours.batch())
        if theirs is not None:
            their_us.append(theirs.batch())
    ours_median = statistics.median(our_us)

    print(f"python {sys.version.split()[0]}, numpy {np.__version__}, {os.cpu_count()} cpu(s)")
    print(f"our tick (rotor_command + advance 2 ms, RK4, 1 substep): {ours_median:8.2f} us "
          f"(median of {args.batches} batches of {args.ticks}; "
          f"fastest {min(our_us):.2f}, slowest {max(our_us):.2f})")
    ratio = None
    if theirs is not None:
        final = theirs.end()
        ratio = statistics.median([t / o for o, t in zip(our_us, their_us)])
        print(f"RotorPy {theirs.version} Multirotor.step (2 ms, solve_ivp RK45): "
              f"{statistics.median(their_us):8.2f} us (median of {args.batches} batches of "
              f"{args.rotorpy_ticks}, alternating with ours)")
        print(f"ratio, RotorPy / ours, side by side in this run:     {ratio:8.1f} x "
              f"(of the medians: {statistics.median(their_us) / ours_median:.1f} x)")
        dpos, datt, flown_m, turned = gap_to_rotorpy(commands, final)
        print(f"same vehicle: after {args.rotorpy_ticks} ticks of the same rotor commands "
              f"({flown_m:.3f} m moved, {turned:.3f} rad turned) RotorPy and ours differ by "
              f"{dpos:.1e} m and {datt:.1e} rad")
    else:
        print(f"RotorPy: not measured ({why_not or 'skipped with --no-rotorpy'})")

    res, wall, who = fly_helix()
    flown = res.time[-1]
    print(f"closed-loop helix with {who}: {res.exit_status} ({res.message}); "
          f"{len(res.time)} ticks, {flown:.3f} s simulated in {wall:.3f} s wall: "
          f"real-time factor {flown / wall:.1f}")
    t0 = time.perf_counter()
    err = integrator_error_m(res)
    print(f"accuracy of that flight against solve_ivp (DOP853, rtol 1e-10), same commands: "
          f"max position error {err:.2e} m (replay took {time.perf_counter() - t0:.1f} s)")

    if args.against:
        report_against(args.against, args.batches, args.ticks)
    report_worlds(args.batches, args.ticks)

    ok_us = ours_median <= GOAL_US
    ok_ratio = ratio is not None and ratio >= GOAL_RATIO
    print(f"goal <= {GOAL_US:g} us per tick: {'met' if ok_us else 'MISSED'}; "
          f">= {GOAL_RATIO:g} x faster than RotorPy: "
          f"{'met' if ok_ratio else ('not measured' if ratio is None else 'MISSED')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
