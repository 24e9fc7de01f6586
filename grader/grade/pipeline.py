"""One submission against a list of scenarios: the path from YAML to results.json.

For each scenario, in order:
    1. start the submission's sandboxed child (grader.sandbox) with the scenario's limits;
    2. if the trajectory is the student's and the scenario has a spec, sample the
       trajectory and check its geometry (grader.scoring.spec);
    3. fly it (reference.fly) against the scenario's vehicle, motors, rate and termination;
    4. compute metrics and score (grader.scoring), keep the sandbox's run record;
then assemble results.json (docs/results-json.md) and the HTML report (grader.report).

Before any of that, the submission directory is copied (grader.grade.snapshot): the copy
is what is hashed, flown and reported. A directory that breaks the rules for submissions
(a symbolic link, a FIFO, too large, ...) is flown on no scenario: each gets the verdict
``invalid_submission`` with the sentence saying why.

A student's failure is a verdict in the results; only the grader's own failure
(the sandbox cannot start, a scenario cannot be read) becomes ``ungradable``.
"""
from __future__ import annotations

import errno
import os
import sys
from contextlib import ExitStack
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from reference import LocalPilot, PilotFault
from reference.pilot import FlightsimPilot
from reference.loop import SIM_STATUSES

from .. import __version__
from ..report import ScenarioArtifacts, redact_for_students, write_report, write_results_json
from ..report.redact import PASS_FAIL
from ..report.library import INLINE, Placement
from ..scenarios.conditions import conditions
from ..scoring.diagnosis import explain_flight, saturation_note
from ..scoring.metrics import compute_metrics
from ..scoring.score import CRASHES, score_scenario, total
from ..scoring.spec import check_trajectory, sample_times
from . import budget as budgets
from .layout import DEFAULT_PARAMS_FILE, WHAT_A_SUBMISSION_IS, Layout, LayoutError, fault_hint, inspect, language_of
from .local_modules import load_function
from .readme import read_readme
from .snapshot import Snapshot, fingerprint_submission, snapshot_submission

SCHEMA_VERSION = 1
FLIGHT_STATUSES = frozenset(SIM_STATUSES) | {"diverged"}


class Ungradable(Exception):
    """The grader itself cannot grade (not the student's fault)."""


@dataclass
class ScenarioRun:
    """One scenario flown: its results.json entry, what the report draws from, and the
    sandbox's startup probe where the layer set rests on one."""

    entry: dict
    artifacts: ScenarioArtifacts
    probe: dict | None = None


def submission_sha256(submission: Path) -> str:
    """SHA-256 (hex) of a submission as grading sees it: every file its snapshot would copy.

    Reads the directory the way the snapshot does (grader.grade.snapshot), so a FIFO or a
    link to /dev/zero cannot hang it; the value is ``Snapshot.sha256``.
    """
    return fingerprint_submission(Path(submission)).sha256


def _in_process_pilot(submission: Path, layout: Layout, trajectory_module: str | None,
                      params: dict, points=None) -> tuple:
    """(LocalPilot, differing physical params of nanoplus) for trusted code run in this process
    (a FlightsimPilot for the flightsim form, whose classes are built here)."""
    def function(name):
        module, _, fn = layout.spec(name).partition(":")
        return load_function(submission, module, fn)

    if layout.kind == "flightsim":
        trajectory = function(trajectory_module) if trajectory_module else None
        return FlightsimPilot(function("controller"), trajectory, params, points, submission=submission), []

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


def _fly_and_check(pilot, scenario):
    """Spec checks (for a student trajectory with a spec), then the flight. Raises PilotFault from sampling."""
    checks, samples = [], None
    if scenario.spec and pilot.owns_trajectory:
        times = np.asarray(sample_times(scenario), dtype=float)
        desired = pilot.sample(times)
        start, stop = pilot.endpoints()
        checks = check_trajectory(scenario.spec, times, desired, start, stop, points=scenario.points,
                                  radius=scenario.waypoint_radius_m)
        samples = (times, desired)
    return scenario.fly(pilot), checks, samples


_RUN_KEYS = ("cpu_s", "wall_s", "max_rss_mb", "exit_code", "signal", "stopped_by", "isolation",
             "weakened", "calls", "call_ms_median", "call_ms_max", "stdout_bytes", "stderr_bytes")


def run_scenario(submission: Path, scenario, *, isolation: str = "strict", slot: int = 0,
                 cpu: int | None = None, in_process: bool = False,
                 layout: Layout | None = None) -> ScenarioRun:
    """Fly one scenario. ``in_process`` runs trusted code (the answer key) without the sandbox.

    submission: a snapshot's path (grade_submission takes one first), or a trusted directory
    such as the answer key; a student's directory as it lies is never passed here.
    layout: where the submission keeps each function (grader.grade.layout); found
    here when not given.
    The controller is told the scenario's controller_vehicle(), which is not
    always the vehicle flown (model mismatch: scenarios/README.md).
    """
    params = scenario.vehicle_params()
    told = scenario.controller_params()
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
    if fault is None and in_process:
        try:
            pilot, differing = _in_process_pilot(submission, layout, traj_module, told, scenario.points)
            notes = nanoplus_notes(differing, told, layout.suffix)
            result, checks, samples = _fly_and_check(pilot, scenario)
        except PilotFault as f:
            fault = (f.status, f.message)
        except (FileNotFoundError, AttributeError, SyntaxError, ImportError) as exc:
            fault = ("import_error", str(exc))
        except Exception as exc:  # noqa: BLE001 - trusted code, but still never a traceback
            fault = ("runtime_error", f"{type(exc).__name__}: {exc}")
        record = {"isolation": ["in_process"], "weakened": True}
    elif fault is None:
        from ..sandbox import Limits, Sandbox, SandboxUnavailable
        from ..sandbox.matlab_words import NOTE_KINDS, note_sentences
        try:
            with Sandbox(Path(submission), Limits(**scenario.limits), isolation=isolation,
                         slot=slot, cpu=cpu) as box:
                pilot = box.pilot(controller_module=layout.spec("controller"),
                                  trajectory_module=layout.spec(traj_module) if traj_module else None,
                                  nanoplus_module=layout.spec("nanoplus"),
                                  params=told, language=layout.language,
                                  form="flightsim" if layout.kind == "flightsim" else None,
                                  points=scenario.points)
                try:
                    result, checks, samples = _fly_and_check(pilot, scenario)
                except PilotFault as f:
                    fault = (f.status, f.message)
                finally:
                    notes = nanoplus_notes(pilot.param_notes(), told, layout.suffix)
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
    if fault is not None and fault[0] == "runtime_error":
        fault = (fault[0], fault_hint(layout, fault[1]))
    metrics = compute_metrics(result, record) if result is not None and len(result.time) else None
    scored = score_scenario(scenario, fault=fault, result=result, metrics=metrics, checks=checks,
                            diagnosis=_diagnosis(scenario, result, params) if fault is None else [])
    return ScenarioRun(entry=_scenario_entry(scenario, scored, record, notes),
                       artifacts=_artifacts(params, result, stdout, stderr, samples), probe=record.get("probe"))


def _diagnosis(scenario, result, params) -> list[str]:
    """Why the flight went as it did (grader.scoring.diagnosis): for a crash or a timeout, what its
    record shows; for a completed flight, its rotors' saturation when that took more than a quarter
    of it."""
    if result is None or not len(result.time):
        return []
    if result.exit_status in CRASHES or result.exit_status == "timeout":
        return explain_flight(result, params, scenario.motors)
    return saturation_note(result, params)


def _scenario_entry(scenario, scored: dict, record: dict, notes: list = ()) -> dict:
    return {
        "name": scenario.name,
        "description": scenario.description,
        "visibility": scenario.visibility,
        "scenario_sha256": scenario.sha256,
        "conditions": conditions(scenario),
        **scored,
        "notes": list(notes),
        "run": {k: record.get(k) for k in _RUN_KEYS},
    }


def exhausted_run(scenario, sentence: str) -> ScenarioRun:
    """A scenario the submission's budget did not cover (grader.grade.budget): 0 points, the sentence."""
    return _unflown(scenario, "budget_exhausted", sentence)


def refused_run(scenario, snapshot: Snapshot) -> ScenarioRun:
    """A scenario of a refused submission: nothing ran; ``invalid_submission``, 0 points, every refusal."""
    return _unflown(scenario, "invalid_submission", snapshot.refusal, reasons=list(snapshot.problems))


def _unflown(scenario, verdict: str, sentence: str, reasons: list | None = None) -> ScenarioRun:
    """A scenario no child was started for: the verdict and its sentence, 0 points, no flight."""
    scored = score_scenario(scenario, fault=(verdict, sentence), result=None, metrics=None, checks=[])
    if reasons is not None:
        scored["reasons"] = reasons
    return ScenarioRun(entry=_scenario_entry(scenario, scored, {"isolation": [], "weakened": False}),
                       artifacts=_artifacts(scenario.vehicle_params(), None))


def _artifacts(params, result, stdout: str = "", stderr: str = "", samples=None) -> ScenarioArtifacts:
    """What the report draws a scenario from: the flight and output, with the vehicle's
    rotor-speed limits, arm length and weight."""
    return ScenarioArtifacts(result=result, stdout=stdout, stderr=stderr,
                             rotor_speed_limits=(params.rotor_speed_min, params.rotor_speed_max),
                             samples=samples, arm_length=params.arm_length, weight=params.weight)


def isolation_summary(isolation: str, layers: list[str], weakened: bool, probe: dict | None = None) -> dict:
    """results.json's isolation: the layers in force, whether weakened, the warning, and
    (under the container set) the startup probe's stable outcome: passed and what it
    found refused."""
    warning = None
    if weakened:
        warning = ("WARNING: graded with weakened isolation (" + (", ".join(layers) or "none") +
                   "): the student's code could read or change files and reach the network. "
                   "Do not trust these results for a grade.")
    out = {"layers": layers, "weakened": weakened, "warning": warning}
    if probe is not None:
        out["probe"] = {"passed": bool(probe.get("passed")), "refused": list(probe.get("refused", []))}
    return out


def protect_grading(submissions: list, scenarios: list, out_dir: Path) -> None:
    """Tell the sandbox what the student's child must never reach: the hidden scenarios'
    directories, the report root and the submissions' originals (the child reads a copy).

    Where the image's permissions are the boundary (the container layer set), a report
    root that does not exist yet is created root-only (mode 0700); the sandbox's startup
    probe then proves each of these out of reach, or grading refuses.
    """
    from ..sandbox import permissions_are_the_boundary, protect
    out_dir = Path(out_dir)
    if not out_dir.exists() and permissions_are_the_boundary():
        out_dir.mkdir(parents=True, mode=0o700)
    hidden = {Path(s.path).resolve().parent for s in scenarios if s.visibility != "public"}
    protect(*sorted(hidden), out_dir, *[Path(p) for p in submissions])


def no_isolation_message(layers: dict) -> str:
    """Why instructor grading refuses here, and what to do."""
    container = layers.get("container_error")
    return ("this machine offers no filesystem and network isolation (bubblewrap with user "
            "namespaces, Landlock and seccomp, or, inside a container running as root, the container "
            "layer set" + (f", which was refused: {container}" if container else "") + "); instructor "
            "grading refuses to run without it. Install bubblewrap (apt-get install bubblewrap), fix "
            "what the container set's probe found (grader/gradescope/harden.sh does it for an image), or "
            "pass --allow-weak-isolation to grade anyway with a warning on every report.")


def check_submission(submission: Path) -> list[str]:
    """Problems that make a directory not a submission at all (a usage error, not a grade).

    Only names are looked at (no file is opened: the directory is not yet snapshotted).
    """
    submission = Path(submission)
    if not submission.is_dir():
        return [f"{submission}: not a directory; a submission is {WHAT_A_SUBMISSION_IS}"]
    try:
        language_of(submission)
    except LayoutError as exc:
        return [str(exc)]
    return []


def _summary(entry: dict) -> str:
    return f"{entry['verdict']} ({entry['points']}/{entry['max_points']} points)"


def _parallel_runs(submission, scenarios, isolation, slot, cpu, jobs, in_process, progress, layout,
                   budget_s=None):
    """Run the scenarios, in their order; with jobs > 1 in worker processes pinned one CPU each.

    budget_s: the submission's CPU budget for all scenarios, s (grader.grade.budget), or None.
    Returns (runs, budget summary or None).
    """
    from ..progress import Progress
    shown = Progress(len(scenarios), enabled=progress)
    runs: list = [None] * len(scenarios)
    if jobs <= 1 or len(scenarios) <= 1:
        used = 0.0
        for i, s in enumerate(scenarios):
            if budget_s is not None:
                if budget_s - used <= 0:
                    break  # the rest are exhausted (apply_budget below)
                s = budgets.capped(s, budget_s - used)
            shown.start(s.name)
            runs[i] = run_scenario(submission, s, isolation=isolation, slot=slot, cpu=cpu,
                                   in_process=in_process, layout=layout)
            used += budgets.charge_of(runs[i].entry)
            shown.finish(s.name, _summary(runs[i].entry))
    else:
        _run_side_by_side(runs, submission, scenarios, isolation, slot, jobs, in_process, layout, budget_s, shown)
    shown.close()
    if budget_s is None:
        return runs, None
    replaced = {}

    def exhausted(scenario, sentence):
        replaced[scenario.name] = exhausted_run(scenario, sentence)
        return replaced[scenario.name].entry

    _, summary = budgets.apply_budget(scenarios, [r.entry if r is not None else None for r in runs],
                                      budget_s, exhausted)
    return [replaced.get(s.name, run) for s, run in zip(scenarios, runs)], summary


def _run_side_by_side(runs, submission, scenarios, isolation, slot, jobs, in_process, layout, budget_s, shown):
    """Fill runs with worker processes, longest flights first; with a budget, each run may use
    at most all of it, and a run that certainly comes after its exhaustion is not started."""
    import concurrent.futures as cf
    import multiprocessing as mp
    cpus = sorted(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else list(range(jobs))
    # longest flights first, so the last one to start is a short one
    order = sorted(range(len(scenarios)), key=lambda i: -scenarios[i].termination.t_final)
    with cf.ProcessPoolExecutor(max_workers=jobs, mp_context=mp.get_context("fork")) as pool:
        futures = {}
        for n, i in enumerate(order):
            scenario = scenarios[i] if budget_s is None else budgets.capped(scenarios[i], budget_s)
            futures[pool.submit(run_scenario, submission, scenario, isolation=isolation,
                                slot=slot * jobs + (n % jobs), cpu=cpus[n % len(cpus)],
                                in_process=in_process, layout=layout)] = i
            shown.start(scenarios[i].name)
        for future in cf.as_completed(futures):
            i = futures[future]
            if future.cancelled():
                continue
            runs[i] = future.result()
            shown.finish(scenarios[i].name, _summary(runs[i].entry))
            if budget_s is not None:
                entries = [r.entry if r is not None else None for r in runs]
                for other, j in futures.items():
                    if runs[j] is None and budgets.known_before(entries, j) >= budget_s:
                        other.cancel()  # no effect on one already running: it is charged in order


def grade_submission(submission: Path, scenarios: list, out_dir: Path, *, audience: str = "instructor",
                     allow_weak_isolation: bool = False, slot: int = 0, cpu: int | None = None,
                     jobs: int = 1, in_process: bool = False, write: bool = True,
                     progress: bool | None = False, artifacts_out: dict | None = None,
                     snapshot: Snapshot | None = None, library: Placement = INLINE,
                     budget_s: float | None = None, attempt: int = 1,
                     params_file: str = DEFAULT_PARAMS_FILE, hidden_feedback: str = PASS_FAIL) -> dict:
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
        snapshot: a snapshot of submission already taken by the caller (the queue, which
            compares its hash first; Gradescope, which names it), graded as it is; by
            default the snapshot is taken here and removed when grading ends
        library: where the report finds its plotting library (grader.report.library):
            INLINE, one portable file, unless the caller writes a shared one for many reports
        budget_s: the submission's CPU-time budget for all scenarios together, s
            (grader.grade.budget; a course's budget_s), or None for none
        attempt: which of the student's submissions this is (1 for the first; the queue
            counts them), written to results.json as ``attempt``
        params_file: the course's parameters file, without suffix (nanoplus; a course file's
            params_file), whose function adds the student's gains to params
        hidden_feedback: what the files written tell of a hidden scenario (grader.report.redact):
            "pass_fail" (the default: what a student may see) or "verdict" (its verdict word too,
            for an instructor's reports)
    Outputs: the results dict (docs/results-json.md), unredacted; the files written are
        redacted for students (hidden scenarios: name, pass/fail and points, and the verdict
        word with hidden_feedback "verdict").
    Raises: Ungradable when the grader cannot grade at all (no isolation, no sandbox).
    """
    submission = Path(submission)
    if not submission.is_dir():
        raise Ungradable(check_submission(submission)[0])
    if not in_process:
        protect_grading([submission], scenarios, out_dir)
    isolation = _isolation_for(audience, allow_weak_isolation, in_process)
    layout = None
    budget = None
    readme = None
    with ExitStack() as cleanup:
        snap = snapshot or _take_snapshot(cleanup, submission)
        if snap.valid:
            readme = read_readme(snap.path)
            try:
                layout = inspect(snap.path, params_file)
            except LayoutError:
                pass  # every scenario gets the sentence as its verdict (run_scenario)
            runs, budget = _parallel_runs(snap.path, scenarios, isolation, slot, cpu, jobs, in_process,
                                          progress, layout, budget_s)
        else:
            runs = [refused_run(s, snap) for s in scenarios]
    # what was in force, as the runs' records say (not what was asked for)
    records = [r.entry["run"] for r in runs]
    layers = sorted({layer for rec in records for layer in (rec.get("isolation") or [])})
    weakened = in_process or any(rec.get("weakened") for rec in records)
    probe = next((r.probe for r in runs if r.probe is not None), None)
    entries = [r.entry for r in runs]
    score, max_score, passed = total(entries)
    results = {
        "schema_version": SCHEMA_VERSION,
        "grader_version": __version__,
        "submission": snap.name,
        "submission_sha256": snap.sha256,
        "attempt": int(attempt),
        "language": layout.language if layout else None,
        "form": layout.kind if layout else None,
        "notes": list(layout.notes) if layout else [],
        "audience": audience,
        "isolation": isolation_summary(isolation, layers, weakened, probe),
        "score": score,
        "max_score": max_score,
        "passed": passed,
        "scenarios": entries,
    }
    add_notes(results, snap.notes)
    if readme is not None:
        results["readme"] = readme
    if budget is not None:
        results["budget"] = budget
        if budget["exhausted"]:
            add_notes(results, [f"The budget of {budget['limit_s']:g} s of CPU time for all scenarios ran out; "
                                f"{len(budget['exhausted'])} scenario(s) got budget_exhausted: "
                                + ", ".join(budget["exhausted"]) + "."])
    if not snap.valid:
        results["verdict"] = "invalid_submission"
        results["invalid_reasons"] = list(snap.problems)
    if artifacts_out is not None:
        artifacts_out.update({r.entry["name"]: r.artifacts for r in runs})
    if write:
        write_outputs(Path(out_dir) / results["submission"], results,
                      {r.entry["name"]: r.artifacts for r in runs if r.entry["visibility"] == "public"},
                      library=library, hidden_feedback=hidden_feedback)
    return results


def _take_snapshot(cleanup: ExitStack, submission: Path) -> Snapshot:
    """The snapshot, removed when cleanup closes; the grader's own trouble copying is Ungradable."""
    try:
        return cleanup.enter_context(snapshot_submission(submission))
    except OSError as exc:
        if exc.errno in (errno.ENOSPC, errno.EDQUOT):
            raise  # a full disk stops the whole grading: callers keep the job for later
        raise Ungradable(f"the grader could not copy the submission ({exc.strerror or exc}); "
                         "this is not the student's fault") from None


def add_notes(results: dict, sentences: list[str]) -> None:
    """Append sentences to the results' top-level ``notes`` (created when absent)."""
    if sentences:
        results.setdefault("notes", []).extend(sentences)


def _isolation_for(audience: str, allow_weak_isolation: bool, in_process: bool) -> str:
    """The isolation mode, "strict", "weak" or "none"; raises Ungradable where instructor grading must refuse."""
    if in_process:
        return "none"
    from ..sandbox import probe_isolation, strict_possible
    probed = probe_isolation()
    if strict_possible(probed):
        return "strict"
    if audience == "student" or allow_weak_isolation:
        return "weak"
    raise Ungradable(no_isolation_message(probed))


def write_outputs(report_dir: Path, results: dict, artifacts: dict, *, library: Placement = INLINE,
                  hidden_feedback: str = PASS_FAIL) -> None:
    """results.json and index.html, as a student may see them (hidden scenarios redacted)."""
    report_dir.mkdir(parents=True, exist_ok=True)
    public = redact_for_students(results, hidden_feedback)
    write_results_json(report_dir / "results.json", public)
    write_report(report_dir, public, artifacts, library=library)
