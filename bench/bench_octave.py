"""What grading Matlab with Octave costs, measured side by side in one run.

Prints:
  - the Octave bootstrap's own cost per call (a frame read, qd built, the student's
    function called, its return checked, a frame written), against handout-style
    controllers' own time per call in the same Octave; goal: overhead <= 50 % of such
    a controller's time. Both are CPU time of octave-cli: the real bootstrap (staged as
    for a sandboxed run) reads N frames from a file and writes its replies to /dev/null,
    so no round trip and no machine load count; the controllers' own time is a loop of
    calls in the same Octave. overhead = per frame with a controller that returns
    constants, minus that controller's own call. Ticks with the student's trajectory
    (the helix) are shown too: overhead against controller + circle;
  - Octave start-up in the sandbox (start to READY), under bwrap and under the launcher
    (Landlock and seccomp) where this host has them, against a bare octave-cli start;
  - the floor: the loop's steps alone in octave-cli (read and write a frame, build qd, call
    a constant controller, build the reply), each added to the last, and other ways of
    building qd, beside the bootstrap's whole frame;
  - wall time of `grader selftest submissions/reference-matlab`, beside the Python answer
    key's; goal: <= 15 s.

Run: python3 bench/bench_octave.py [--frames N] [--repeat K]
"""
from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import grader.sandbox as sandbox
from grader.sandbox import Limits, Sandbox, probe_isolation
from grader.sandbox import policy
from grader.sandbox import protocol as P
from reference.vehicle import nanoplus

ROOT = Path(__file__).resolve().parents[1]
CONSTANT = "function [F, M] = controller(qd, t, qn, params)\nF = 1.7; M = [0; 0; 0];\nend\n"
# The handout's hover controller (sections 4.3 and 4.2, equations 10-16), the way the
# course's solutions write it.
HOVER_PD = """function [F, M, trpy, drpy] = controller(qd, t, qn, params)
Kp = [15;15;30];
Kd = [12;12;10];
KpM = ones(3,1)*3000;
KdM = ones(3,1)*300;
acc_des = qd{qn}.acc_des + Kd.*(qd{qn}.vel_des - qd{qn}.vel) + Kp.*(qd{qn}.pos_des - qd{qn}.pos);
phi_des = 1/params.grav * (acc_des(1)*sin(qd{qn}.yaw_des) - acc_des(2)*cos(qd{qn}.yaw_des));
theta_des = 1/params.grav * (acc_des(1)*cos(qd{qn}.yaw_des) + acc_des(2)*sin(qd{qn}.yaw_des));
psi_des = qd{qn}.yaw_des;
euler_des = [phi_des;theta_des;psi_des];
pqr_des = [0;0; qd{qn}.yawdot_des];
F = params.mass*(params.grav + acc_des(3));
M = params.I*(KdM.*(pqr_des - qd{qn}.omega) + KpM.*(euler_des - qd{qn}.euler));
trpy = [F, phi_des, theta_des, psi_des];
drpy = [0, 0, 0, 0];
end
"""
CONTROLLERS = {
    "hover PD (handout 4.3)": HOVER_PD,
    "3D tracking, course template": (ROOT / "submissions/conventions/matlab/column_vectors_four_outputs_passes"
                                     / "controller.m").read_text(),
    "answer key (geometric)": (ROOT / "submissions/reference-matlab/controller.m").read_text(),
}
CIRCLE = (ROOT / "submissions/conventions/matlab/column_vectors_four_outputs_passes/circle.m").read_text()
STATE = [0.3, -0.2, 0.9, 0.1, 0.2, -0.1, 0.99, 0.05, -0.05, 0.1, 0.3, -0.2, 0.1]
EULER = [0.1, -0.1, 0.2]
DESIRED = [0.0, 0.0, 1.0, 0.1, 0.0, 0.0, 0.0, 0.1, 0.0, 0.2, 0.0]
# The controllers' own time: called in a loop, in Octave, on the qd the bootstrap builds.
OWN_TIME = """
addpath(getenv('SUB'));
v = [%s];
params = struct('mass', 0.176, 'grav', 9.81, 'I', [2.5e-4 0 2.55e-6; 0 2.32e-4 0; 2.55e-6 0 3.73e-4], ...
                'maxangle', 40*pi/180, 'km', 20);
qd = {cell2struct(mat2cell(v(:), [3;3;4;3;3;3;3;3;1;1], 1), ...
      {'pos';'vel';'quat';'omega';'euler';'pos_des';'vel_des';'acc_des';'yaw_des';'yawdot_des'}, 1)};
n = str2double(getenv('N'));
for k = 1:50, [F, M] = controller(qd, k * 0.002, 1, params); end
t0 = cputime; for k = 1:n, [F, M] = controller(qd, k * 0.002, 1, params); end
c = (cputime - t0) / n;
t0 = cputime; for k = 1:n, d = circle(k * 0.002, 1); end
printf('%%.9f %%.9f\\n', c, (cputime - t0) / n);
"""


# The floor: what the bootstrap's loop cannot do without, each step added to the last, in
# the same octave-cli, frames read from a file and replies written to /dev/null (CPU time).
# FORMS: other ways to build qd, to see whether the bootstrap's is the cheapest.
FLOOR = """
r = fopen(getenv('FRAMES'), 'r', 'ieee-le');
w = fopen('/dev/null', 'w', 'ieee-le');
n = str2double(getenv('N'));
step = str2double(getenv('STEP'));
QD_FIELDS = {'pos'; 'vel'; 'quat'; 'omega'; 'euler'; 'pos_des'; 'vel_des'; 'acc_des'; 'yaw_des'; 'yawdot_des'};
QD_SIZES = [3; 3; 4; 3; 3; 3; 3; 3; 1; 1];
reply = [2718.28125; 0; 11; 0; zeros(32, 1)];
controller = str2func('constant_controller');
params = struct('mass', 0.176);
t0 = cputime;
for k = 1:n
  v = fread(r, 36, 'double');
  if step >= 2
    qd = {cell2struct(mat2cell(v(7:33), QD_SIZES, 1), QD_FIELDS, 1)};
  elseif step == -1
    qd = {struct('pos', v(7:9), 'vel', v(10:12), 'quat', v(13:16), 'omega', v(17:19), 'euler', v(20:22), ...
                 'pos_des', v(23:25), 'vel_des', v(26:28), 'acc_des', v(29:31), 'yaw_des', v(32), 'yawdot_des', v(33))};
  elseif step == -2
    s.pos = v(7:9); s.vel = v(10:12); s.quat = v(13:16); s.omega = v(17:19); s.euler = v(20:22);
    s.pos_des = v(23:25); s.vel_des = v(26:28); s.acc_des = v(29:31); s.yaw_des = v(32); s.yawdot_des = v(33);
    qd = {s};
  elseif step == -3
    qd = {cell2struct({v(7:9); v(10:12); v(13:16); v(17:19); v(20:22); v(23:25); v(26:28); v(29:31); v(32); ...
                       v(33)}, QD_FIELDS, 1)};
  end
  if step >= 3
    [F, M] = controller(qd, v(5), 1, params);
  end
  if step >= 4
    out = reply; out(2) = v(2); out(5, 1) = F; out(6:8, 1) = M;
    ok = isreal(out);
  else
    out = v;
  end
  fwrite(w, out, 'double');
  fflush(w);
end
printf('%.9f\\n', (cputime - t0) / n);
"""
FLOOR_STEPS = [(1, "read a frame, write a frame (fread, fwrite, fflush)"),
               (2, "+ qd from the frame (cell2struct of mat2cell: the bootstrap's)"),
               (3, "+ the constant controller called through its handle"),
               (4, "+ the reply built in a preallocated frame, isreal checked")]
FLOOR_FORMS = [(-1, "qd by struct(...) of ten slices instead (I/O + qd)"),
               (-2, "qd by ten field assignments instead (I/O + qd)"),
               (-3, "qd by cell2struct of a cell of ten slices instead (I/O + qd)")]


def floor_cpu(base: Path, frames: int, step: int) -> float:
    """CPU s per iteration of the FLOOR loop up to step, in octave-cli."""
    sub = base / "floor"
    sub.mkdir(exist_ok=True)
    (sub / "constant_controller.m").write_text(CONSTANT.replace("controller(", "constant_controller("))
    data = sub / "frames.bin"
    if not data.exists():
        payload = [0.0, 1.0, *STATE, *EULER, *DESIRED]
        data.write_bytes(b"".join(P.encode(i + 1, P.TICK, 0, payload) for i in range(frames)))
    out = subprocess.run([policy.octave_cli(), *policy.OCTAVE_FLAGS, "--eval", f"addpath('{sub}');" + FLOOR],
                         capture_output=True, text=True, check=True,
                         env=dict(os.environ, FRAMES=str(data), N=str(frames), STEP=str(step)))
    return float(out.stdout.split()[-1])


def _submission(base: Path, controller: str) -> Path:
    sub = base / f"sub{abs(hash(controller)) % 10 ** 8}"
    if not sub.exists():
        sub.mkdir()
        (sub / "controller.m").write_text(controller)
        (sub / "circle.m").write_text(CIRCLE)
    return sub


def _child_cpu(argv, pass_fds) -> float:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(argv, pass_fds=pass_fds, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def bootstrap_cpu_per_frame(staged: Path, sub: Path, frames: int, student_trajectory: bool) -> float:
    """CPU s per frame of the real bootstrap answering frames from a file, replies to /dev/null."""
    def run(n):
        with tempfile.TemporaryFile() as f:
            f.write(P.encode(0, P.PARAMS, 0, P.params_to_values(nanoplus().student_params())))
            for i in range(n):
                desired = [] if student_trajectory else DESIRED
                f.write(P.encode(i + 1, P.TICK, 0, [0.002 * i, 0.0 if student_trajectory else 1.0,
                                                     *STATE, *EULER, *desired]))
            f.flush()
            f.seek(0)
            out = os.open("/dev/null", os.O_WRONLY)
            try:
                argv = [policy.octave_cli(), *policy.OCTAVE_FLAGS, str(staged / "octave" / "start.m"),
                        str(f.fileno()), str(out), str(sub), "controller:controller",
                        "circle:circle" if student_trajectory else "-", "-"]
                return _child_cpu(argv, (f.fileno(), out))
            finally:
                os.close(out)
    return (run(frames + 1) - run(1)) / frames


def own_time(sub: Path, frames: int) -> tuple:
    """(controller, circle) CPU s per call, in a loop in octave-cli."""
    v = ", ".join(repr(x) for x in STATE[:6] + STATE[6:10] + STATE[10:13] + EULER + DESIRED)
    code = OWN_TIME % v
    out = subprocess.run([policy.octave_cli(), *policy.OCTAVE_FLAGS, "--eval", code], capture_output=True,
                         text=True, env=dict(os.environ, SUB=str(sub), N=str(frames)), check=True)
    controller, circle = (float(x) for x in out.stdout.split())
    return controller, circle


def startup_ms(sub: Path, repeat: int, layer: str) -> float:
    probed = probe_isolation()
    if layer == "launcher":
        probed = dict(probed, bwrap=False, bwrap_error="measured without namespaces")
    saved = sandbox.probe_isolation
    sandbox.probe_isolation = lambda: probed
    times = []
    try:
        for _ in range(repeat):
            with Sandbox(sub, Limits()) as box:
                pilot = box.pilot("controller", None, params=nanoplus().student_params(), language="matlab")
                pilot._ensure_ready()
                times.append(box.child.record.start_s)
    finally:
        sandbox.probe_isolation = saved
    return 1e3 * statistics.median(times)


def bare_start_ms(repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run([policy.octave_cli(), *policy.OCTAVE_FLAGS, "--eval", "1;"], check=True)
        times.append(time.perf_counter() - t0)
    return 1e3 * statistics.median(times)


def selftest_s(submission: str) -> float:
    with tempfile.TemporaryDirectory() as out:
        t0 = time.perf_counter()
        proc = subprocess.run([sys.executable, "-m", "grader", "selftest", submission, "--out", out], cwd=ROOT,
                              capture_output=True, text=True)
        wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"selftest {submission} failed:\n{proc.stdout}\n{proc.stderr}")
    return wall


def print_floor(base: Path, frames: int, repeat: int, bootstrap_frame: float) -> None:
    """The loop's floor in this Octave, step by step, beside the bootstrap's whole frame."""
    med = lambda step: statistics.median(floor_cpu(base, frames, step) for _ in range(repeat))  # noqa: E731
    print(f"The floor: the loop's steps alone in octave-cli, CPU per frame (median of {repeat}, {frames} frames)")
    last = 0.0
    for step, what in FLOOR_STEPS:
        cpu = med(step)
        print(f"  {what:66s} {cpu * 1e6:7.1f} us  ({(cpu - last) * 1e6:+.1f})")
        last = cpu
    for step, what in FLOOR_FORMS:
        print(f"  {what:66s} {med(step) * 1e6:7.1f} us")
    print(f"  the bootstrap's whole frame, constant controller: {bootstrap_frame * 1e6:.1f} us, of which the floor "
          f"above is {last / bootstrap_frame * 100:.0f} %")


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, default=4000)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    if policy.octave_cli() is None:
        print("GNU Octave is not installed: " + policy.OCTAVE_INSTALL_HINT)
        return 1
    base = Path(tempfile.mkdtemp(prefix="bench-octave-"))
    try:
        staged = base / "qg"
        staged.mkdir()
        policy._stage_octave(staged)
        constant = _submission(base, CONSTANT)
        med = lambda f: statistics.median(f() for _ in range(args.repeat))  # noqa: E731

        null_frame = med(lambda: bootstrap_cpu_per_frame(staged, constant, args.frames, False))
        null_own = med(lambda: own_time(constant, args.frames)[0])
        overhead = null_frame - null_own
        null_traj_frame = med(lambda: bootstrap_cpu_per_frame(staged, constant, args.frames, True))
        null_circle = med(lambda: own_time(constant, args.frames)[1])
        overhead_traj = null_traj_frame - null_own - null_circle
        print(f"Octave bootstrap, CPU per call (median of {args.repeat}, {args.frames} frames each)")
        print(f"  overhead, grader's trajectory   {overhead * 1e6:8.1f} us  (frame with a constant controller "
              f"{null_frame * 1e6:.1f} us, minus its own call {null_own * 1e6:.1f} us)")
        print(f"  overhead, student's trajectory  {overhead_traj * 1e6:8.1f} us  (circle's own call "
              f"{null_circle * 1e6:.1f} us not counted)")
        print(f"  {'controller':32s} {'own':>9s} {'overhead/own':>13s} {'frame':>9s} {'check':>9s}")
        for name, source in CONTROLLERS.items():
            sub = _submission(base, source)
            own = med(lambda: own_time(sub, args.frames)[0])
            frame = med(lambda: bootstrap_cpu_per_frame(staged, sub, args.frames, False))
            ratio = overhead / own
            print(f"  {name:32s} {own * 1e6:7.1f}us {ratio * 100:12.0f}% {frame * 1e6:7.1f}us "
                  f"{(frame - own - overhead) * 1e6:+7.1f}us  goal <= 50 %: {'met' if ratio <= 0.5 else 'MISSED'}")
        own_c, own_circle = own_time(_submission(base, CONTROLLERS["3D tracking, course template"]), args.frames)
        print(f"  with the student's circle: overhead {overhead_traj * 1e6:.1f} us against controller + circle "
              f"{(own_c + own_circle) * 1e6:.1f} us = {overhead_traj / (own_c + own_circle) * 100:.0f} %")
        print("  ('check': a frame's CPU minus the controller's own and the overhead; near 0 when they add up)")
        print_floor(base, args.frames, args.repeat, null_frame)

        print("Octave start-up, start to READY (median of 5)")
        print(f"  bare octave-cli with the grader's flags  {bare_start_ms(5):7.0f} ms (start and exit)")
        probed = probe_isolation()
        if probed.get("bwrap"):
            print(f"  in the sandbox, bwrap                    {startup_ms(constant, 5, 'bwrap'):7.0f} ms")
        if probed.get("landlock_abi", 0) >= 1 or probed.get("seccomp"):
            print(f"  in the sandbox, launcher (Landlock, seccomp) {startup_ms(constant, 5, 'launcher'):5.0f} ms")

        print("grader selftest, public scenarios, wall (one run each)")
        matlab = selftest_s("submissions/reference-matlab")
        python = selftest_s("submissions/reference")
        print(f"  submissions/reference-matlab  {matlab:6.2f} s  goal <= 15 s: {'met' if matlab <= 15 else 'MISSED'}")
        print(f"  submissions/reference         {python:6.2f} s  (the Python answer key, for comparison)")
        print(f"  load average during the run: {os.getloadavg()[0]:.2f} on {os.cpu_count()} CPUs")
    finally:
        shutil.rmtree(base, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
