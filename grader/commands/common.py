"""What the command-line verbs share: where scenarios live, loading them, exit codes."""
from __future__ import annotations

import os
import sys
from pathlib import Path

from ..cli import EXIT_FAILED, EXIT_OK, EXIT_UNGRADABLE, EXIT_USAGE

PROJECT_ROOT = Path(__file__).resolve().parents[2]


def default_scenario_dirs(include_hidden: bool, form: str | None = None) -> list[Path]:
    """scenarios/public (and scenarios/hidden for instructors) of this checkout, else of the cwd;
    for the flightsim form, scenarios/flightsim/public (and its hidden)."""
    for root in (Path.cwd() / "scenarios", PROJECT_ROOT / "scenarios"):
        if form == "flightsim":
            root = root / "flightsim"
        if (root / "public").is_dir():
            dirs = [root / "public"]
            if include_hidden and (root / "hidden").is_dir():
                dirs.append(root / "hidden")
            return dirs
    return []


def forms_default(submissions) -> tuple:
    """(form whose default scenarios the submissions fly, None) or (None, the sentence when they mix
    the flightsim form with another: each form has its own scenarios)."""
    from ..grade.layout import LayoutError, form_of
    forms = set()
    for s in submissions or ():
        try:
            forms.add("flightsim" if form_of(Path(s)) == "flightsim" else "functions")
        except (LayoutError, OSError):
            continue
    if len(forms) > 1:
        return None, ("these submissions mix the flightsim form (se3_control.py, waypoint_traj.py) with the "
                      "function form (controller, circle, diamond), whose scenarios differ: grade each form "
                      "apart, or name the scenarios with --scenarios")
    return ("flightsim" if forms == {"flightsim"} else None), None


def load_or_exit(paths: list[Path] | None, *, include_hidden: bool, submissions=None):
    """Load scenarios; on a bad file print every problem and return None (caller exits 2).
    Without paths, the default directories of the submissions' form (forms_default)."""
    from ..scenarios import ScenarioError, load_scenarios
    form = None
    if not paths:
        form, mixed = forms_default(submissions)
        if mixed:
            print(f"grader: {mixed}", file=sys.stderr)
            return None
    dirs = paths or default_scenario_dirs(include_hidden, form)
    if not dirs:
        print("grader: no scenarios found; pass --scenarios DIR (a directory of *.yaml files)", file=sys.stderr)
        return None
    try:
        scenarios = load_scenarios([Path(p) for p in dirs], include_hidden=include_hidden)
    except ScenarioError as err:
        print(str(err), file=sys.stderr)
        return None
    if not scenarios:
        print(f"grader: no scenario files (*.yaml) in {', '.join(map(str, dirs))}", file=sys.stderr)
        return None
    return scenarios


def grade_class(verb: str, submissions: list[Path], scenarios, out_dir: Path, args):
    """grade_many for an instructor command: (results, None), or (None, exit code) after a sentence.

    args: the command's arguments (jobs, allow_weak_isolation, and budget where it has one).
    """
    from ..batch import BatchInputError, grade_many
    from ..grade.pipeline import Ungradable
    broker = getattr(args, "broker", None)
    refusals: tuple = ()
    if broker is not None:
        from ..distributed.broker import BrokerError
        from ..distributed.coordinator import RemoteRefusal
        refusals = (BrokerError, RemoteRefusal)
    try:
        return grade_many(submissions, scenarios, out_dir, jobs=args.jobs or default_jobs(), audience="instructor",
                          allow_weak_isolation=args.allow_weak_isolation,
                          budget_s=getattr(args, "budget", None),
                          params_file=getattr(args, "params_file", None),
                          hidden_feedback=_written_feedback(args),
                          class_outputs=getattr(args, "audience", "instructor") == "instructor",
                          broker=broker, wall_budget_s=getattr(args, "wall_budget", None)), None
    except BatchInputError as exc:
        print(f"grader {verb}: {exc}", file=sys.stderr)
        return None, EXIT_USAGE
    except refusals as exc:
        print(f"grader {verb}: {exc}", file=sys.stderr)
        return None, EXIT_USAGE
    except Ungradable as exc:
        print(f"grader {verb}: {exc}", file=sys.stderr)
        return None, EXIT_UNGRADABLE


def add_params_file_option(parser) -> None:
    """--params-file NAME: the course's parameters file, when it is not nanoplus."""
    parser.add_argument("--params-file", metavar="NAME", type=params_file_name, default=None,
                        help="the course's parameters file, whose function adds the student's gains to params "
                             "(default: nanoplus; a sister course's drone250x, say)")


def add_broker_options(parser) -> None:
    """--broker URL and --wall-budget S: grading on ``grader worker`` processes (docs/distributed.md)."""
    parser.add_argument("--broker", metavar="URL", default=None,
                        help="grade on the `grader worker` processes of this Redis broker instead of this "
                             "machine's CPUs: redis://HOST:6379/0, or rediss:// for TLS; the password in the URL "
                             "or in QUADGRADER_BROKER_PASSWORD (docs/distributed.md). Default: grade here")
    parser.add_argument("--wall-budget", type=positive_seconds("a wall budget", "--wall-budget 300", again=False),
                        metavar="S", default=None,
                        help="wall time, s, one submission's grading may take before it is stopped "
                             "(default: 120 s plus 60 s per scenario)")


def positive_seconds(what: str, example: str, again: bool = True):
    """An argparse type: a positive, finite number of seconds. Its refusals name what it is
    ("a budget") and an example of the option ("--budget 600"), shown again after the second
    refusal when again."""
    import argparse
    import math

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds (e.g. {example})") from None
        if not (value > 0 and math.isfinite(value)):
            shown = f" (e.g. {example})" if again else ""
            raise argparse.ArgumentTypeError(f"{text} s: {what} is a positive number of seconds{shown}")
        return value
    return parse


def add_hidden_feedback_option(parser, help_prefix: str = "what a student is told of a hidden scenario") -> None:
    """--hidden-feedback pass_fail|verdict (grader.report.redact)."""
    parser.add_argument("--hidden-feedback", choices=("pass_fail", "verdict"), default="pass_fail",
                        help=f"{help_prefix}: pass_fail (the default, as the handout promises: passed or "
                             "failed and the points) or verdict (its verdict word too)")


def params_file_of(args) -> dict:
    """grade_submission's params_file keyword from a command's --params-file, when given."""
    name = getattr(args, "params_file", None)
    return {"params_file": name} if name else {}


def params_file_name(text: str) -> str:
    """A parameters file's name as the course calls it: a function name, without .m or .py."""
    import argparse
    import re
    name = text[:-2] if text.endswith(".m") else text[:-3] if text.endswith(".py") else text
    if not re.fullmatch(r"[A-Za-z]\w{0,62}", name) or name in ("controller", "circle", "diamond"):
        raise argparse.ArgumentTypeError(f"{text!r} is not a parameters file's name: write the name of its "
                                         "function, e.g. nanoplus or drone250x")
    return name


def _written_feedback(args) -> str:
    """What an instructor command's per-submission files tell of hidden scenarios: the verdict word
    in the instructor's own reports; the student's view (--hidden-feedback) with --audience student."""
    if getattr(args, "audience", "instructor") == "student":
        return args.hidden_feedback
    return "verdict"


def default_jobs() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


def exit_code_for(results_list: list[dict]) -> int:
    verdicts = [s["verdict"] for r in results_list for s in r["scenarios"]]
    if any(v == "ungradable" for v in verdicts):
        return EXIT_UNGRADABLE
    return EXIT_OK if all(r["passed"] for r in results_list) else EXIT_FAILED


def print_summary(results: dict, out=None) -> None:
    """A plain-text table of one submission's results, on out (default: sys.stdout as it is now)."""
    out = sys.stdout if out is None else out
    if results["isolation"].get("warning"):
        print(results["isolation"]["warning"], file=out)
    print(f"{results['submission']}: {_num(results['score'])} / {_num(results['max_score'])} points"
          f" - {'PASSED' if results['passed'] else 'FAILED'}", file=out)
    refused = results.get("verdict") == "invalid_submission"
    if refused:
        print("  the submission was refused before any of it ran:", file=out)
        for reason in results.get("invalid_reasons", []):
            print(f"    {reason}", file=out)
    for note in results.get("notes", []):
        print(f"  note: {note}", file=out)
    for s in results["scenarios"]:
        pts = f"{_num(s.get('points'))}/{_num(s.get('max_points'))}"
        verdict = s.get("verdict", "(hidden)")  # a student's view of a hidden one: pass or fail only
        line = f"  {'PASS' if s['passed'] else 'FAIL'}  {s['name']:<22} {verdict:<17} {pts:>11}"
        m = s.get("metrics") or {}
        if s["visibility"] == "public" and m:
            ct = m.get("completion_time_s")
            line += f"  time {('%.2f s' % ct) if ct is not None else '-':>8}"
            if m.get("rms_error_m") is not None:
                line += f"  rms {m['rms_error_m'] * 100:.1f} cm"
        print(line, file=out)
        if s["visibility"] == "public" and not s["passed"] and not refused:
            for reason in s.get("reasons", [])[:3]:
                print(f"        {reason}", file=out)


def _num(x) -> str:
    if x is None:
        return "-"
    return f"{x:g}" if isinstance(x, (int, float)) else str(x)


__all__ = ["EXIT_OK", "EXIT_FAILED", "EXIT_USAGE", "EXIT_UNGRADABLE", "default_scenario_dirs",
           "load_or_exit", "grade_class", "default_jobs", "exit_code_for", "print_summary", "PROJECT_ROOT",
           "add_params_file_option", "params_file_of", "add_hidden_feedback_option", "add_broker_options"]
