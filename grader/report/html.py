"""The HTML report of one submission: a summary, then one section per public scenario.

A page that works offline from a file: its Content Security Policy forbids loading
anything from elsewhere, and the plotting library travels with it (grader.report.library:
inline in the page, or one shared file per output directory that the page checks before
running). The figures' and the replay's data are packed into one blob (grader.report.pack).
Every student string (output, messages, notes) goes through Jinja's autoescaping. A
hidden scenario shows its name, pass/fail and points only, whatever else the results
dict holds.
"""
from __future__ import annotations

import functools
import json
import re
from pathlib import Path

import jinja2

from grader.verdicts import describe

from . import format as fmt
from . import library as lib
from .artifacts import ScenarioArtifacts
from ..atomic import write_bytes_atomic as write_atomic
from .library import INLINE, Placement, ReportError
from .pack import Packer, plain
from .plots import flight_figures
from .redact import is_hidden
from .replay import frame_indices, replay_spec, scene_box

__all__ = ["render_html", "write_report", "ReportError", "cap_output", "page_context"]

OUTPUT_CAP_CHARS = 20_000   # shown per stream; the head and the tail, with a marker between
OUTPUT_TAIL_CHARS = 4_000
SUMMARY_METRICS = ("completion_time_s", "rms_error_m")
RUN_FIELDS = (("cpu_s", "CPU time", "s", 3), ("wall_s", "wall time", "s", 3),
              ("max_rss_mb", "peak memory", "MB", 1), ("exit_code", "exit code", "", None),
              ("signal", "signal", "", None), ("stopped_by", "stopped by", "", None),
              ("calls", "controller calls", "", None),
              ("call_ms_median", "time per call, median", "ms", 3),
              ("call_ms_max", "time per call, maximum", "ms", 3))
LANGUAGES = {"python": "Python", "matlab": "MATLAB (run in GNU Octave)",
             "flightsim": "Python, the flightsim form (classes SE3Control and WaypointTraj)"}
SPEEDS = (0.25, 0.5, 1.0, 2.0, 4.0)

_LIBRARY_SLOT = "/*quadgrader:plotting-library*/"
_APP_JS = Path(__file__).with_name("templates") / "report.js"
_CSP = ("default-src 'none'; script-src {scripts}'unsafe-inline'; style-src 'unsafe-inline'; "
        "img-src data: blob:; font-src data:")


@functools.lru_cache(maxsize=1)
def app_js() -> str:
    """The page's own script (drawing, the replay), inlined into every report."""
    text = _APP_JS.read_text(encoding="utf-8")
    if "</script" in text.lower():
        raise ReportError(f"{_APP_JS} contains '</script', which would end the inline script")
    return text


@functools.lru_cache(maxsize=1)
def _environment() -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(Path(__file__).with_name("templates"))),
        autoescape=True, undefined=jinja2.StrictUndefined, trim_blocks=True, lstrip_blocks=True,
        keep_trailing_newline=True)
    env.filters["number"] = fmt.number
    env.filters["points"] = fmt.points
    return env


def _json_for_script(value) -> str:
    """JSON that is safe inside <script type="application/json">: no '<', '>' or '&'
    can close the element or start markup."""
    text = json.dumps(value, separators=(",", ":"), allow_nan=False, sort_keys=False)
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


# Terminal colour codes and other control characters a student's prints may carry: the
# colour codes are dropped, the rest (bar tab and newline) shown as U+FFFD.
_ANSI = re.compile(r"\x1b\[[0-9;?]*[ -/]*[@-~]")
_CONTROL = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\x7f]")


def cap_output(text: str, cap: int = OUTPUT_CAP_CHARS, tail: int = OUTPUT_TAIL_CHARS) -> dict:
    """The part of a captured stream to show: all of it up to ``cap`` characters, or
    its head and its last ``tail`` characters with the count of what was cut."""
    text = _CONTROL.sub("\ufffd", _ANSI.sub("", (text or "").replace("\r\n", "\n")))
    if len(text) <= cap:
        return {"head": text, "cut": 0, "tail": ""}
    return {"head": text[: cap - tail], "cut": len(text) - cap, "tail": text[-tail:]}


def _judge(key: str, value, thresholds: dict, words: tuple[str, str]) -> tuple[str, str, str]:
    """(value text, limit text, state) of one metric against its threshold; state is
    'pass', 'fail', 'none' (nothing to compare) or '' (no threshold)."""
    text, limit_text, state = fmt.number(value, key), "", ""
    if key == "completion_time_s" and value is None:
        text = "did not finish"   # a flight that never came to rest has no completion time
    found = fmt.threshold_for(key, thresholds)
    if found:
        side, limit = found
        limit_text = (words[0] if side == "max" else words[1]) + fmt.number(limit, key)
        ok = fmt.meets(value, side, limit)
        if ok is None:
            state = "fail" if key == "completion_time_s" and value is None else "none"
        else:
            state = "pass" if ok else "fail"
    return text, limit_text, state


def _metric_rows(metrics: dict, thresholds: dict) -> list[dict]:
    rows = []
    keys = [k for k in fmt.METRICS if k in metrics] + sorted(k for k in metrics if k not in fmt.METRICS)
    for key in keys:
        text, limit, state = _judge(key, metrics[key], thresholds, ("at most ", "at least "))
        rows.append({"label": fmt.label_of(key), "value": text, "limit": limit, "state": state})
    return rows


def _other_thresholds(metrics: dict, thresholds: dict) -> list[dict]:
    """Thresholds that name no metric of the run (shown so that none is silently dropped)."""
    known = {fmt.threshold_key(k, thresholds) for k in metrics}
    return [{"label": key.replace("_", " "), "value": fmt.number(value, key)}
            for key, value in sorted(thresholds.items()) if key not in known]


def _run_rows(run: dict) -> list[dict]:
    rows = []
    for key, label, unit, decimals in RUN_FIELDS:
        if key not in run:
            continue
        value = run[key]
        if value is None:
            text = "—"
        elif decimals is not None and isinstance(value, (int, float)):
            text = f"{value:.{decimals}f} {unit}"
        else:
            text = str(value)
        rows.append({"label": label, "value": text})
    layers = run.get("isolation")
    if isinstance(layers, (list, tuple)):
        rows.append({"label": "isolation layers", "value": ", ".join(map(str, layers)) or "none"})
    return rows


def _summary_cells(scenario: dict) -> list[dict]:
    metrics = scenario.get("metrics") or {}
    thresholds = scenario.get("thresholds") or {}
    cells = []
    for key in SUMMARY_METRICS:
        if key not in metrics:
            cells.append({"value": "—", "limit": "", "state": ""})
            continue
        text, limit, state = _judge(key, metrics[key], thresholds, ("≤ ", "≥ "))
        cells.append({"value": text, "limit": limit, "state": state})
    return cells


def sentences(value) -> list[str]:
    """A results field that holds sentences (notes, conditions): a list of strings, or one
    string; anything else is shown as its text rather than dropped."""
    if value is None:
        return []
    if isinstance(value, (list, tuple)):
        return [str(v) for v in value if v is not None and str(v).strip()]
    return [str(value)] if str(value).strip() else []


def _flight(index: int, scenario: dict, art: ScenarioArtifacts, encode) -> tuple[list, dict | None]:
    """The figures of one flight and its replay (None without a tick to replay)."""
    result = art.result
    if result is None or len(result.time) == 0:
        return [], None
    frames = frame_indices(result)
    box, scale = scene_box(result, art.samples, art.arm_length)
    figures = []
    for kind, figure in flight_figures(result, samples=art.samples, thresholds=scenario.get("thresholds") or {},
                                       rotor_speed_limits=art.rotor_speed_limits, frames=frames, box=box):
        # The div gets the figure's height: plotly's responsive resize measures the div.
        figures.append({"id": f"fig-{index}-{kind}", "kind": kind, "json": _json_for_script(encode(figure)),
                        "height": int(figure["layout"]["height"])})
    spec = replay_spec(result, frames, arm_length_m=art.arm_length, weight_n=art.weight,
                       rotor_speed_limits=art.rotor_speed_limits, verdict=str(scenario.get("verdict", "")),
                       body_scale=scale)
    duration = spec["duration"]
    err = spec["error"].values
    rotors = result.rotor_speeds[frames[-1]]
    replay = {
        "id": f"replay-{index}", "json": _json_for_script(encode(spec)), "duration": duration,
        "speeds": [{"value": f"{v:g}", "label": f"{v:g}×", "selected": v == 1.0} for v in SPEEDS],
        "scales": [{"value": v, "label": "real size" if v == 1 else f"{v}× real size", "selected": v == scale}
                   for v in spec["body_scales"]],
        "arm_length": f"{art.arm_length:.3f} m",
        # what the readout says before the script runs: the last frame, where the view opens
        "time_text": f"{duration:.3f} s", "error_text": fmt.number(float(err[-1]), "error_m"),
        "rotors_text": " ".join(f"{w:.0f}" for w in rotors),
        "marks": [dict(m, frac=(m["t"] / duration if duration > 0 else 0.0),
                       right=(duration > 0 and m["t"] / duration > 0.6)) for m in spec["marks"]],
    }
    return figures, replay


def _public_section(index: int, scenario: dict, art: ScenarioArtifacts | None, encode) -> dict:
    metrics = scenario.get("metrics") or {}
    thresholds = scenario.get("thresholds") or {}
    figures, replay = _flight(index, scenario, art, encode) if art is not None else ([], None)
    if art is None:
        no_plot = "No flight record was handed to the report for this scenario."
    elif art.result is None or len(art.result.time) == 0:
        no_plot = "The run stopped before the first control tick, so there is no flight to plot."
    else:
        no_plot = ""
    return {
        "anchor": f"scenario-{index}",
        "name": str(scenario.get("name", "?")),
        "description": str(scenario.get("description", "") or ""),
        "conditions": sentences(scenario.get("conditions")),
        "notes": sentences(scenario.get("notes")),
        "verdict": str(scenario.get("verdict", "")),
        "verdict_text": describe(str(scenario.get("verdict", ""))),
        "passed": bool(scenario.get("passed")),
        "points": scenario.get("points"), "max_points": scenario.get("max_points"),
        "message": str(scenario.get("message", "") or ""),
        "reasons": [str(r) for r in scenario.get("reasons") or []],
        # a crash's reasons already carry its diagnosis; a completed flight's saturation is only here
        "diagnosis": [str(d) for d in sentences(scenario.get("diagnosis"))
                      if str(d) not in (scenario.get("reasons") or [])],
        "checks": [{"name": str(c.get("name", "?")), "passed": bool(c.get("passed")),
                    "detail": str(c.get("detail", ""))}
                   for c in scenario.get("checks") or [] if isinstance(c, dict)],
        "metric_rows": _metric_rows(metrics, thresholds),
        "other_thresholds": _other_thresholds(metrics, thresholds),
        "run_rows": _run_rows(scenario.get("run") or {}),
        "figures": figures, "replay": replay, "no_plot": no_plot,
        "stdout": cap_output(art.stdout if art else ""),
        "stderr": cap_output(art.stderr if art else ""),
        "has_output": bool(art and (art.stdout or art.stderr)),
    }


def _headline(results: dict, scenarios: list[dict]) -> str:
    n = len(scenarios)
    n_pass = sum(1 for s in scenarios if s.get("passed"))
    score = f"{fmt.points(results.get('score'))} of {fmt.points(results.get('max_score'))} points"
    if n == 0:
        return "No scenario was graded."
    if n_pass == n:
        return f"All {n} scenarios passed: {score}."
    return f"{n_pass} of {n} scenarios passed: {score}."


def _language(value) -> str:
    if value is None:
        return ""
    return LANGUAGES.get(str(value).lower(), str(value))


def _attempt(value) -> str:
    if value is None or isinstance(value, bool):
        return ""
    return f"attempt {value}"


def page_context(results: dict, artifacts: dict, encode=plain) -> dict:
    """Everything the template shows, already reduced: hidden scenarios carry only
    name, pass/fail and points from here on. ``encode`` turns a figure's arrays into
    what the page holds (pack.plain, or a Packer's tree)."""
    scenarios = [s for s in results.get("scenarios", []) if isinstance(s, dict)]
    rows, sections, failures = [], [], []
    for index, scenario in enumerate(scenarios):
        hidden = is_hidden(scenario)
        row = {"name": str(scenario.get("name", "?")), "hidden": hidden,
               "passed": bool(scenario.get("passed")),
               "points": scenario.get("points"), "max_points": scenario.get("max_points")}
        if hidden:
            if not row["passed"]:
                failures.append({"name": row["name"], "anchor": "", "text": "a hidden scenario did not pass"})
        else:
            row.update(anchor=f"scenario-{index}", verdict=str(scenario.get("verdict", "")),
                       verdict_text=describe(str(scenario.get("verdict", ""))),
                       cells=_summary_cells(scenario))
            sections.append(_public_section(index, scenario, artifacts.get(row["name"]), encode))
            if not row["passed"]:
                reasons = scenario.get("reasons") or []
                text = str(reasons[0]) if reasons else describe(row["verdict"])
                failures.append({"name": row["name"], "anchor": row["anchor"], "text": text})
        rows.append(row)
    isolation = results.get("isolation") or {}
    return {
        "submission": str(results.get("submission", "submission")),
        "grader_version": str(results.get("grader_version", "")),
        "submission_sha256": str(results.get("submission_sha256", "")),
        "language": _language(results.get("form") if results.get("form") == "flightsim" else results.get("language")),
        "attempt": _attempt(results.get("attempt")),
        "notes": sentences(results.get("notes")),
        "warning": isolation.get("warning") or "",
        "refused": [str(r) for r in results.get("invalid_reasons") or []]
        if results.get("verdict") == "invalid_submission" else [],
        "passed": bool(results.get("passed")),
        "headline": _headline(results, scenarios),
        "score": results.get("score"), "max_score": results.get("max_score"),
        "rows": rows, "sections": sections, "failures": failures,
        "has_hidden": any(r["hidden"] for r in rows),
        "has_figures": any(s["figures"] for s in sections),
        "readme": _readme(results.get("readme")),
    }


def _readme(value) -> dict | None:
    """The student's README as the report shows it: text only (escaped by the template), its name,
    and whether it was cut."""
    if not isinstance(value, dict) or not isinstance(value.get("text"), str):
        return None
    return {"file": str(value.get("file") or "README"), "text": value["text"],
            "truncated": bool(value.get("truncated")), "bytes": value.get("bytes")}


def render_html(results: dict, artifacts: dict[str, ScenarioArtifacts], *,
                library: Placement = INLINE) -> str:
    """The report page for one submission.

    Inputs:
        results: its results dict (docs/results-json.md); instructor or student audience,
            hidden scenarios are shown reduced either way
        artifacts: scenario name -> ScenarioArtifacts for the public scenarios that flew;
            entries for hidden scenarios are ignored
        library: where the page finds its plotting library (grader.report.library):
            INLINE (one portable file), shared(up) (the caller writes the shared file with
            library.write_shared_library), or LEGACY (the unpacked layout, for comparison)
    Outputs: the HTML document (the same inputs give the same text)
    """
    legacy = library.kind == "legacy"
    packer = None if legacy else Packer()
    context = page_context(results, artifacts or {}, plain if legacy else packer.tree)
    shared = library.kind == "shared"
    context.update(
        csp=_CSP.format(scripts="'self' " if shared and context["has_figures"] else ""),
        library_kind=library.kind, library_slot=_LIBRARY_SLOT,
        data_blob=packer.blob() if packer is not None and context["has_figures"] else "",
        config_json=_json_for_script({
            "library": {"kind": library.kind, "src": library.src, "file": lib.SHARED_FILE,
                        "sha256": lib.BUNDLE_SHA256, "global": lib.SHARED_GLOBAL,
                        "name": lib.ACTIVE.name}}),
        app_js=app_js() if context["has_figures"] else "")
    page = _environment().get_template("report.html.j2").render(**context)
    if not context["has_figures"] or shared:
        return page
    # The library (0.74 MB packed, 4.8 MB legacy) is spliced in after rendering: through the
    # template it would be copied several times over. The slot is the last one on the page,
    # after every student string, so rpartition finds the template's own even if a student
    # prints it.
    head, slot, tail = page.rpartition(_LIBRARY_SLOT)
    if not slot:
        raise ReportError("the report template lost its plotting-library slot")
    return "".join((head, lib.full_plotly_js() if legacy else lib.bundle_payload(), tail))


def write_report(out_dir: Path, results: dict, artifacts: dict[str, ScenarioArtifacts], *,
                 library: Placement = INLINE) -> Path:
    """Write the report page to ``out_dir``/index.html atomically; returns that path.
    With a shared library the caller writes the shared file (library.write_shared_library)
    in the directory the placement names."""
    path = Path(out_dir) / "index.html"
    write_atomic(path, render_html(results, artifacts, library=library).encode("utf-8"))
    return path
