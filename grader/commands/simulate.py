"""``grader simulate``: fly a submission and print its figures.

For the answer key and for students debugging their own code on their own machine.
A Python submission flies in this process (no sandbox). A Matlab one cannot (GNU Octave
runs it, in its own process): it flies in the sandbox, with the weak layer allowed where
this machine has no strict one, and the output says which layers were in force.
Grading always goes through the sandbox.
"""
from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np

from .common import EXIT_FAILED, EXIT_OK, EXIT_UNGRADABLE, EXIT_USAGE, PROJECT_ROOT


def register(sub) -> None:
    p = sub.add_parser("simulate", help="fly a submission and print its figures (Python in-process; Matlab "
                                        "in the sandbox, weak isolation allowed)")
    p.add_argument("submission", nargs="?", type=Path, default=PROJECT_ROOT / "submissions" / "reference",
                   help="submission directory (default: the answer key, submissions/reference)")
    p.add_argument("--trajectory", default=None,
                   help="the submission's circle or diamond, or a reference trajectory as ref:NAME (default: circle; "
                        "for the flightsim form its WaypointTraj, through --points)")
    p.add_argument("--points", default="0,0,0;2,0,0;2,2,0;2,2,2;0,2,2;0,0,2", metavar="X,Y,Z;...",
                   help="the flightsim form's waypoints, m (default: the course's cube)")
    p.add_argument("--motors", choices=["ideal", "first_order"], default="ideal",
                   help="ideal (the handout's first approximation, as scenarios by default) or first_order "
                        "(the motor lag of handout section 3.3)")
    p.add_argument("--rate", type=float, default=500.0, help="control rate, Hz (default 500)")
    p.add_argument("--t-final", type=float, default=20.0, help="time limit, s (default 20)")
    p.set_defaults(func=run)


def run(args) -> int:
    from reference import LocalPilot, PilotFault, Termination, fly, nanoplus
    from reference.student_api import desired_from_student

    from ..grade.layout import LayoutError, inspect
    from ..grade.local_modules import load_function
    params = nanoplus()

    def function(layout, name):
        if name in layout.problems:
            raise LookupError(layout.problems[name])
        module, _, fn = layout.spec(name).partition(":")
        return load_function(args.submission, module, fn)

    try:
        layout = inspect(args.submission)
        for note in layout.notes:
            print(f"note: {note}")
        if layout.language == "matlab":
            args.trajectory = args.trajectory or "circle"
            return _simulate_in_sandbox(args, layout, params)
        if layout.kind == "flightsim":
            return _simulate_flightsim(args, layout, function)
        args.trajectory = args.trajectory or "circle"
        controller = function(layout, "controller")
        if args.trajectory.startswith("ref:"):
            from reference import trajectories
            ref = trajectories.make(args.trajectory[4:])
            pilot = LocalPilot(controller, None, params.student_params(args.motors), submission=args.submission)
            grader_traj = lambda t: np.array(desired_from_student(ref(t)))  # noqa: E731
        else:
            traj = function(layout, args.trajectory)
            pilot = LocalPilot(controller, traj, params.student_params(args.motors), trajectory_name=args.trajectory,
                               submission=args.submission)
            grader_traj = None
        if layout.spec("nanoplus"):
            from ..grade.pipeline import nanoplus_notes
            for note in nanoplus_notes(pilot.merge_nanoplus(function(layout, "nanoplus")),
                                       params.student_params(args.motors)):
                print(f"note: {note}")
    except (OSError, AttributeError, SyntaxError, ImportError, ValueError, LookupError, LayoutError) as exc:
        print(f"grader simulate: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except PilotFault as fault:
        print(f"grader simulate: {fault.message}", file=sys.stderr)
        return EXIT_FAILED
    t0 = time.perf_counter()
    r = fly(pilot, params, trajectory=grader_traj, termination=Termination(t_final=args.t_final),
            control_rate_hz=args.rate, motors=args.motors)
    return _report(args, r, time.perf_counter() - t0)


def _simulate_flightsim(args, layout, function) -> int:
    """The flightsim form in this process, on the course's Crazyflie, with the course's stop rule."""
    from reference import PilotFault, Termination, fly
    from reference.pilot import FlightsimPilot
    from reference.student_api import desired_from_student
    from reference.vehicle import crazyflie
    params = crazyflie()
    try:
        points = [[float(v) for v in p.split(",")] for p in args.points.split(";")]
        if not points or any(len(p) != 3 for p in points):
            raise ValueError
    except ValueError:
        raise ValueError(f"--points {args.points!r}: write x,y,z;x,y,z;... in m") from None
    grader_traj, traj_class = None, None
    if args.trajectory and args.trajectory.startswith("ref:"):
        from reference import trajectories
        ref = trajectories.make(args.trajectory[4:])
        grader_traj = lambda t: np.array(desired_from_student(ref(t)))  # noqa: E731
    else:
        traj_class = function(layout, "waypoint_traj")
        args.trajectory = "waypoint_traj"
    try:
        pilot = FlightsimPilot(function(layout, "controller"), traj_class, params.student_params(args.motors),
                               points, submission=args.submission)
    except PilotFault as fault:
        print(f"grader simulate: {fault.message}", file=sys.stderr)
        return EXIT_FAILED
    t0 = time.perf_counter()
    term = Termination(t_final=args.t_final, pos_tol=0.02, vel_tol=0.02, max_speed=100, max_spin=100, fly_away_m=20,
                       course_stop=True)
    r = fly(pilot, params, trajectory=grader_traj, termination=term, control_rate_hz=args.rate, motors=args.motors)
    return _report(args, r, time.perf_counter() - t0)


def _simulate_in_sandbox(args, layout, params) -> int:
    """A Matlab submission: Octave flies it in the sandbox (weak isolation allowed, and said)."""
    from reference import PilotFault, Termination, fly
    from reference.student_api import desired_from_student

    from ..grade.pipeline import nanoplus_notes
    from ..sandbox import Limits, Sandbox, SandboxUnavailable, probe_isolation, strict_possible
    from ..sandbox.matlab_words import NOTE_KINDS, note_sentences
    if args.trajectory.startswith("ref:"):
        from reference import trajectories
        ref = trajectories.make(args.trajectory[4:])
        traj_spec, grader_traj = None, (lambda t: np.array(desired_from_student(ref(t))))
    else:
        if args.trajectory in layout.problems or args.trajectory in layout.broken:
            raise LookupError(layout.problems.get(args.trajectory) or layout.broken[args.trajectory])
        traj_spec, grader_traj = layout.spec(args.trajectory), None
    strict = strict_possible(probe_isolation())
    print(f"note: Octave runs the Matlab files in its own process: they fly in the sandbox "
          f"({'strict' if strict else 'weak'} isolation on this machine)")
    limits = Limits.for_flight(args.t_final, controller_call_s=1.0, trajectory_call_s=1.0)
    t0 = time.perf_counter()
    try:
        with Sandbox(args.submission, limits, isolation="strict" if strict else "weak") as box:
            pilot = box.pilot(layout.spec("controller"), traj_spec, nanoplus_module=layout.spec("nanoplus"),
                              params=params.student_params(args.motors), language="matlab")
            try:
                r = fly(pilot, params, trajectory=grader_traj, termination=Termination(t_final=args.t_final),
                        control_rate_hz=args.rate, motors=args.motors)
            except PilotFault as fault:
                print(f"grader simulate: {fault.message}", file=sys.stderr)
                return EXIT_FAILED
            finally:
                notes = nanoplus_notes(pilot.param_notes(), params.student_params(args.motors), ".m")
                for note in notes + note_sentences(pilot.notes(NOTE_KINDS)):
                    print(f"note: {note}")
                pilot.close()
    except SandboxUnavailable as exc:
        print(f"grader simulate: {exc}", file=sys.stderr)
        return EXIT_UNGRADABLE
    print("sandbox layers: " + ", ".join(box.record.get("isolation") or []))
    if box.stdout.strip():
        print("output of the Matlab code:\n" + "\n".join("  | " + line for line in box.stdout.splitlines()[:40]))
    return _report(args, r, time.perf_counter() - t0)


def _report(args, r, wall: float) -> int:
    """The flight's figures, one per line; the exit code (0 when it completed)."""
    err = np.linalg.norm(r.pos - r.desired_pos, axis=1) if len(r.time) else np.array([math.nan])
    tilt = np.degrees(np.arccos(np.clip(1 - 2 * (r.quat[:, 1] ** 2 + r.quat[:, 2] ** 2), -1, 1))) \
        if len(r.time) else np.array([math.nan])
    flown = r.time[-1] if len(r.time) else 0.0
    print(f"{args.submission} on {args.trajectory}, motors {args.motors}, {args.rate:g} Hz")
    print(f"  status            {r.exit_status}: {r.message}")
    print(f"  completion time   {r.completion_time:.3f} s" if r.completion_time is not None
          else "  completion time   -")
    print(f"  RMS error         {math.sqrt(float(np.mean(err ** 2))) * 100:.2f} cm")
    print(f"  max error         {float(np.max(err)) * 100:.2f} cm")
    print(f"  peak tilt         {float(np.max(tilt)):.1f} deg")
    print(f"  rotors saturated  {float(np.mean(r.saturated > 0)) * 100:.1f} % of ticks")
    print(f"  real-time factor  {flown / wall:.1f}x ({flown:.2f} s flown in {wall:.2f} s)")
    return EXIT_OK if r.completed else EXIT_FAILED
