"""One submission against a list of scenarios: the path from YAML to results.json.

For each scenario, in order:
    1. start the submission's sandboxed child (grader.sandbox) with the scenario's limits;
    2. if the trajectory is the student's and the scenario has a spec, sample the
       trajectory and check its geometry (grader.scoring.spec);
    3. fly it (reference.fly) against the scenario's vehicle, motors, rate and termination;
    4. compute metrics and score (grader.scoring), keep the sandbox's run record;
then assemble results.json (docs/results-json.md) and the HTML report (grader.report).

A student's failure is a verdict in the results; only the grader's own failure
(the sandbox cannot start, a scenario cannot be read) becomes ``ungradable``.
"""
from __future__ import annotations

import errno
import hashlib
import os
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from reference import LocalPilot, PilotFault, fly
from reference.loop import SIM_STATUSES

from .. import __version__
from ..report import ScenarioArtifacts, redact_for_students, write_report, write_results_json
from ..scoring.metrics import compute_metrics
from ..scoring.score import score_scenario, total
from ..scoring.spec import check_trajectory, sample_times
from .layout import WHAT_A_SUBMISSION_IS, Layout, LayoutError, inspect
from .local_modules import load_function

SCHEMA_VERSION = 1
FLIGHT_STATUSES = frozenset(SIM_STATUSES) | {"diverged"}
MODULES = ("controller", "circle", "diamond")


class Ungradable(Exception):
    """The grader itself cannot grade (not the student's fault)."""


@dataclass
class ScenarioRun:
    """One scenario flown: its results.json entry and what the report draws from."""

    entry: dict
    artifacts: ScenarioArtifacts


def submission_sha256(submission: Path) -> str:
    """SHA-256 over the submission's source files (.py and .m): relative path and bytes, in
    sorted order."""
    submission = Path(submission)
    h = hashlib.sha256()
    for path in sorted(p for p in submission.rglob("*") if p.suffix in (".py", ".m") and p.is_file()
                       and "__pycache__" not in p.parts):
        rel = path.relative_to(submission).as_posix().encode()
        h.update(len(rel).to_bytes(8, "little") + rel)
        data = path.read_bytes()
        h.update(len(data).to_bytes(8, "little") + data)
    return h.hexdigest()


def _in_process_pilot(submission: Path, layout: Layout, trajectory_module: str | None,
                      params: dict) -> tuple:
    """(LocalPilot, differing physical params of nanoplus) for trusted code run in this process."""
    def function(name):
        module, _, fn = layout.spec(name).partition(":")
        return load_function(submission, module, fn)

    controller = function("controller")
    trajectory = function(trajectory_module) if trajectory_module else None
    pilot = LocalPilot(controller, trajectory, params, trajectory_name=trajectory_module or "trajectory",
                       submission=submission)
    differing = []
    if layout.spec("nanoplus"):
        differing = pilot.merge_nanoplus(function("nanoplus"))
    return pilot, differing


# the unit of each physical parameter a student's nanoplus may set (VehicleParams)
PARAM_UNITS = {"mass": "kg", "gravity": "m/s^2", "grav": "m/s^2", "I": "kg m^2", "invI": "1/(kg m^2)",
               "arm_length": "m", "minF": "N", "maxF": "N", "maxangle": "rad", "kF": "N/rpm^2",
               "kM": "N m/rpm^2", "km": "1/s", "gamma": "m", "rotor_speed_min": "rpm",
               "rotor_speed_max": "rpm"}


def nanoplus_notes(differing: list, params: dict, suffix: str = ".py") -> list[str]:
    """One sentence per physical parameter the student's nanoplus set differently.

    differing: (name, value text) pairs, as the child reported them; params: the
    student_params() the grader sent, whose values are the ones used.
    """
    from reference.student_api import value_text
    shown = dict(params, grav=params.get("gravity"))
    out = []
    for name, value in differing:
        unit = PARAM_UNITS.get(name, "")
        kept = value_text(shown[name])
        if name == "maxangle":
            kept += f" rad ({float(shown[name]) * 180 / np.pi:.0f} degrees)"
        elif unit:
            kept += f" {unit}"
        out.append(f"nanoplus{suffix} sets {name} = {value}, but the grader flies its own vehicle "
                   f"and passes {name} = {kept}")
    return out


def _fly_and_check(pilot, scenario, params):
    """Spec checks (for a student trajectory with a spec), then the flight. Raises PilotFault from sampling."""
    checks, samples = [], None
    if scenario.spec and pilot.owns_trajectory:
        times = np.asarray(sample_times(scenario), dtype=float)
        desired = pilot.sample(times)
        start, stop = pilot.endpoints()
        checks = check_trajectory(scenario.spec, times, desired, start, stop)
        samples = (times, desired)
    result = fly(pilot, params, trajectory=scenario.reference_trajectory(),
                 termination=scenario.termination, control_rate_hz=scenario.control_rate_hz,
                 motors=scenario.motors, initial_state=scenario.initial_state)
    return result, checks, samples


_RUN_KEYS = ("cpu_s", "wall_s", "max_rss_mb", "exit_code", "signal", "stopped_by", "isolation",
             "weakened", "calls", "call_ms_median", "call_ms_max", "stdout_bytes", "stderr_bytes")


def run_scenario(submission: Path, scenario, *, isolation: str = "strict", slot: int = 0,
                 cpu: int | None = None, in_process: bool = False,
                 layout: Layout | None = None) -> ScenarioRun:
    """Fly one scenario. ``in_process`` runs trusted code (the answer key) without the sandbox.

    layout: where the submission keeps each function (grader.grade.layout); found
    here when not given.
    """
    params = scenario.vehicle_params()
    traj_module = scenario.trajectory_module if scenario.trajectory_source == "student" else None
    result, checks, samples, fault = None, [], None, None
    stdout = stderr = ""
    record: dict = {}
    notes: list = []
    if layout is None:
        try:
            layout = inspect(Path(submission))
        except LayoutError as exc:
            fault = ("invalid_submission", str(exc))
    needed = [n for n in ("controller", traj_module) if n]
    if fault is None:
        fault = layout.fault(needed)
    if fault is None and in_process and layout.language == "matlab":
        # Octave cannot run in this process: the sandbox runs it, weakened where it must be
        in_process = False
        isolation = isolation if isolation in ("strict", "weak") else "weak"
    if fault is not None:
        pass
    elif in_process:
        pilot = None
        try:
            pilot, differing = _in_process_pilot(submission, layout, traj_module, params.student_params())
            notes = nanoplus_notes(differing, params.student_params(), layout.suffix)
            result, checks, samples = _fly_and_check(pilot, scenario, params)
        except PilotFault as f:
            fault = (f.status, f.message)
        except (FileNotFoundError, AttributeError, SyntaxError, ImportError) as exc:
            fault = ("import_error", str(exc))
        except Exception as exc:  # noqa: BLE001 - trusted code, but still never a traceback
            fault = ("runtime_error", f"{type(exc).__name__}: {exc}")
        record = {"isolation": ["in_process"], "weakened": True}
    else:
        from ..sandbox import Limits, Sandbox, SandboxUnavailable
        from ..sandbox.matlab_words import NOTE_KINDS, note_sentences
        try:
            with Sandbox(Path(submission), Limits(**scenario.limits), isolation=isolation,
                         slot=slot, cpu=cpu) as box:
                pilot = box.pilot(controller_module=layout.spec("controller"),
                                  trajectory_module=layout.spec(traj_module) if traj_module else None,
                                  nanoplus_module=layout.spec("nanoplus"),
                                  params=params.student_params(), language=layout.language)
                try:
                    result, checks, samples = _fly_and_check(pilot, scenario, params)
                except PilotFault as f:
                    fault = (f.status, f.message)
                finally:
                    notes = nanoplus_notes(pilot.param_notes(), params.student_params(), layout.suffix)
                    if layout.language == "matlab":
                        notes += note_sentences(pilot.notes(NOTE_KINDS))
                    pilot.close()
            record, stdout, stderr = dict(box.record), box.stdout, box.stderr
        except SandboxUnavailable as exc:
            fault = ("ungradable", f"the sandbox could not run this scenario: {exc}")
        except Exception as exc:  # noqa: BLE001 - the grader's own failure is a verdict too
            if isinstance(exc, OSError) and exc.errno in (errno.ENOSPC, errno.EDQUOT):
                raise  # a full disk stops the whole grading: callers keep the job for later
            fault = ("ungradable", f"the grader failed on this scenario ({type(exc).__name__}: {exc}); "
                                   "this is not the student's fault")
            print(f"grader: {scenario.name}: {type(exc).__name__}: {exc}", file=sys.stderr)
    if result is not None and fault is None and result.exit_status not in FLIGHT_STATUSES:
        fault = (result.exit_status, result.message)
    metrics = compute_metrics(result, record) if result is not None and len(result.time) else None
    scored = score_scenario(scenario, fault=fault, result=result, metrics=metrics, checks=checks)
    entry = {
        "name": scenario.name,
        "description": scenario.description,
        "visibility": scenario.visibility,
        "scenario_sha256": scenario.sha256,
        **scored,
        "notes": notes,
        "run": {k: record.get(k) for k in _RUN_KEYS},
    }
    artifacts = ScenarioArtifacts(
        result=result, stdout=stdout, stderr=stderr,
        rotor_speed_limits=(params.rotor_speed_min, params.rotor_speed_max), samples=samples)
    return ScenarioRun(entry=entry, artifacts=artifacts)


def isolation_summary(isolation: str, layers: list[str], weakened: bool) -> dict:
    warning = None
    if weakened:
        warning = ("WARNING: graded with weakened isolation (" + (", ".join(layers) or "none") +
                   "): the student's code could read or change files and reach the network. "
                   "Do not trust these results for a grade.")
    return {"layers": layers, "weakened": weakened, "warning": warning}


def check_submission(submission: Path) -> list[str]:
    """Problems that make a directory not a submission at all (a usage error, not a grade)."""
    submission = Path(submission)
    if not submission.is_dir():
        return [f"{submission}: not a directory; a submission is {WHAT_A_SUBMISSION_IS}"]
    try:
        inspect(submission)
    except LayoutError as exc:
        return [str(exc)]
    return []


def _summary(entry: dict) -> str:
    return f"{entry['verdict']} ({entry['points']}/{entry['max_points']} points)"


def _parallel_runs(submission, scenarios, isolation, slot, cpu, jobs, in_process, progress, layout):
    """Run the scenarios, in their order; with jobs > 1 in worker processes pinned one CPU each."""
    from ..progress import Progress
    shown = Progress(len(scenarios), enabled=progress)
    if jobs <= 1 or len(scenarios) <= 1:
        runs = []
        for s in scenarios:
            shown.start(s.name)
            runs.append(run_scenario(submission, s, isolation=isolation, slot=slot, cpu=cpu,
                                     in_process=in_process, layout=layout))
            shown.finish(s.name, _summary(runs[-1].entry))
        shown.close()
        return runs
    import concurrent.futures as cf
    import multiprocessing as mp
    cpus = sorted(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else list(range(jobs))
    # longest flights first, so the last one to start is a short one
    order = sorted(range(len(scenarios)), key=lambda i: -scenarios[i].termination.t_final)
    with cf.ProcessPoolExecutor(max_workers=jobs, mp_context=mp.get_context("fork")) as pool:
        futures = {}
        for n, i in enumerate(order):
            futures[pool.submit(run_scenario, submission, scenarios[i], isolation=isolation,
                                slot=slot * jobs + (n % jobs), cpu=cpus[n % len(cpus)],
                                in_process=in_process, layout=layout)] = i
            shown.start(scenarios[i].name)
        runs = [None] * len(scenarios)
        for future in cf.as_completed(futures):
            i = futures[future]
            runs[i] = future.result()
            shown.finish(scenarios[i].name, _summary(runs[i].entry))
    shown.close()
    return runs


def grade_submission(submission: Path, scenarios: list, out_dir: Path, *, audience: str = "instructor",
                     allow_weak_isolation: bool = False, slot: int = 0, cpu: int | None = None,
                     jobs: int = 1, in_process: bool = False, write: bool = True,
                     progress: bool | None = False, artifacts_out: dict | None = None) -> dict:
    """Grade one submission directory; write out_dir/<name>/results.json and index.html.

    Inputs:
        submission: a submission directory (Python or Matlab files)
        scenarios: loaded Scenario objects (grader.scenarios)
        out_dir: where the submission's report directory goes
        audience: "instructor" (strict isolation unless allow_weak_isolation) or
            "student" (falls back to the weak layer with a warning)
        slot: sandbox slot (its own uid when running as root); cpu: pin to this CPU
        jobs: scenarios run in parallel (worker processes), 1 = in this process
        progress: None shows each scenario as it ends (a bar on a terminal), False nothing
        artifacts_out: a dict to receive every scenario's ScenarioArtifacts by name (the
            flight, the student's output), hidden ones included: for instructor commands
    Outputs: the results dict (docs/results-json.md), unredacted; the files written are
        redacted for students (hidden scenarios: name, verdict, points only).
    Raises: Ungradable when the grader cannot grade at all (no isolation, no sandbox).
    """
    submission = Path(submission)
    if not submission.is_dir():
        raise Ungradable(check_submission(submission)[0])
    if in_process:
        isolation = "none"
    else:
        from ..sandbox import probe_isolation, strict_possible
        if strict_possible(probe_isolation()):
            isolation = "strict"
        elif audience == "student" or allow_weak_isolation:
            isolation = "weak"
        else:
            raise Ungradable(
                "this machine offers no filesystem and network isolation (bubblewrap with user "
                "namespaces, or Landlock and seccomp); instructor grading refuses to run without "
                "it. Install bubblewrap (apt-get install bubblewrap), or pass "
                "--allow-weak-isolation to grade anyway with a warning on every report.")
    try:
        layout = inspect(submission)
    except LayoutError:
        layout = None  # every scenario gets the sentence as its verdict (run_scenario)
    runs = _parallel_runs(submission, scenarios, isolation, slot, cpu, jobs, in_process, progress, layout)
    # what was in force, as the runs' records say (not what was asked for)
    records = [r.entry["run"] for r in runs]
    layers = sorted({layer for rec in records for layer in (rec.get("isolation") or [])})
    weakened = in_process or any(rec.get("weakened") for rec in records)
    entries = [r.entry for r in runs]
    score, max_score, passed = total(entries)
    results = {
        "schema_version": SCHEMA_VERSION,
        "grader_version": __version__,
        "submission": submission.resolve().name,
        "submission_sha256": submission_sha256(submission),
        "language": layout.language if layout else None,
        "notes": list(layout.notes) if layout else [],
        "audience": audience,
        "isolation": isolation_summary(isolation, layers, weakened),
        "score": score,
        "max_score": max_score,
        "passed": passed,
        "scenarios": entries,
    }
    if artifacts_out is not None:
        artifacts_out.update({r.entry["name"]: r.artifacts for r in runs})
    if write:
        write_outputs(Path(out_dir) / results["submission"], results,
                      {r.entry["name"]: r.artifacts for r in runs if r.entry["visibility"] == "public"})
    return results


def write_outputs(report_dir: Path, results: dict, artifacts: dict) -> None:
    """results.json and index.html, as a student may see them (hidden scenarios redacted)."""
    report_dir.mkdir(parents=True, exist_ok=True)
    public = redact_for_students(results)
    write_results_json(report_dir / "results.json", public)
    write_report(report_dir, public, artifacts)
