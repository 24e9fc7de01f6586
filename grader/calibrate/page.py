"""The calibration page: one self-contained HTML file for instructors, hidden scenarios in full.

Its first line says who it is for. Then: how the suggestions are computed, an overview of
every scenario, one section per scenario (verdict mix, thresholds with what each fails
and its suggestion, one distribution figure per metric, every submission's figures) and
the population table. Every string from a submission (names, sentences) is autoescaped;
the page holds no timestamp, so the same calibration gives the same bytes.
"""
from __future__ import annotations

import functools
from pathlib import Path

import jinja2

from ..report import format as fmt
from ..report.html import _json_for_script
from ..verdicts import describe
from .figures import metric_distribution, verdict_mix
from .stats import suggested_limit

PLOTLY_SLOT = "/*quadgrader:plotly.min.js*/"
INSTRUCTORS_ONLY = ("For instructors only: this calibration page shows hidden scenarios in full (their "
                    "descriptions, thresholds and the figures of every submission on them). Do not share it with "
                    "students.")


def embed_plotly(page: str) -> str:
    """The page with plotly.js spliced into its slot (the last one: after every submission's string).

    The only place the calibration page gets its plotting library: the plotly package's
    whole plotly.min.js, inline, since the page draws bar charts, which the reports'
    gl3d bundle lacks, and there is one such page a term, not one per student.
    """
    from ..report.library import full_plotly_js
    head, slot, tail = page.rpartition(PLOTLY_SLOT)
    if not slot:
        raise RuntimeError("the calibration template lost its plotting-library slot")
    return "".join((head, full_plotly_js(), tail))


@functools.lru_cache(maxsize=1)
def _environment() -> jinja2.Environment:
    """The report's template settings (autoescape, strict undefined, its filters) on this package's templates."""
    from ..report.html import _environment as report_environment
    env = report_environment().overlay(loader=jinja2.FileSystemLoader(str(Path(__file__).with_name("templates"))))
    # a dict of its own: the overlay would otherwise add these to the report's filters too
    env.filters = dict(env.filters, share=fmt_share, points_1=lambda x: "—" if x is None else f"{x:.1f}")
    return env


def _suggestion_text(metric: dict) -> str:
    s = metric["suggested"]
    if not s:
        return "—"
    text = fmt.number(suggested_limit(s), metric["metric"])
    if s["change"] in ("looser", "tighter"):
        text += f" ({s['change']})"
    elif s["change"] == "new":
        text += " (no threshold now)"
    return text


def _nearest_text(metric: dict) -> str:
    """The members nearest the threshold: the largest value it passes, the smallest it fails."""
    near = metric.get("nearest") or {}
    parts = [f"{fmt.number(near[side]['value'], metric['metric'])} {word} ({near[side]['submission']})"
             for side, word in (("below", "passes"), ("above", "fails")) if near.get(side)]
    return "; ".join(parts) or "—"


def _metric_rows(scenario: dict) -> list[dict]:
    rows = []
    for m in scenario["metrics"]:
        c = m["completed"]
        rows.append({
            "label": m["label"], "key": m["threshold_key"] or "",
            "threshold": fmt.number(m["threshold"], m["metric"]) if m["threshold"] is not None else "—",
            "range": (f"{fmt.number(c['min'], m['metric'])} / {fmt.number(c['median'], m['metric'])} / "
                      f"{fmt.number(c['max'], m['metric'])}") if c["count"] else "—",
            "fails": "—" if m["fails"] is None else m["fails"],
            "fails_alone": "—" if m["fails_alone"] is None else m["fails_alone"],
            "suggested": _suggestion_text(m),
            "nearest": _nearest_text(m), "edge": ", ".join((m.get("nearest") or {}).get("edge") or []),
            "exact": fmt.number(m["suggested"]["value"], m["metric"]) if m["suggested"] else "",
        })
    return rows


def _beyond_sentence(scenario: dict, target: float) -> str:
    beyond = scenario["beyond_thresholds"]
    if not beyond:
        text = "Every gradable flight completed, so the thresholds alone decide who passes."
    else:
        n = sum(beyond.values())
        listed = ", ".join(f"{v} {k}" for k, v in beyond.items())
        text = (f"{n} of {scenario['gradable']} did not complete ({listed}). No threshold changes their "
                "verdict: a threshold cannot make a fly_away, a timeout, a failed spec or failing code pass, "
                f"so at most {fmt_share(scenario['reachable_pass_rate'])} can pass this scenario.")
    if not scenario["target_reachable"] and scenario["gradable"]:
        text += (f" The target {fmt_share(target)} is out of reach ({scenario['needed']} must pass, "
                 f"{scenario['completed']} completed): each suggestion is the limit that passes every "
                 "completed flight.")
    return text


def fmt_share(x) -> str:
    return "—" if x is None else f"{x:.0%}"


def _together_sentence(scenario: dict) -> str:
    t = scenario["suggestion"]
    if not t:
        return ""
    listed = ", ".join(f"{k} = {fmt.number(v, k)}" for k, v in t["thresholds"].items())
    return (f"With every threshold at its suggestion ({listed}), {t['passes']} of {scenario['gradable']} "
            f"pass ({fmt_share(t['pass_rate'])}).")


def _submission_rows(scenario: dict, links: dict) -> list[dict]:
    keys = [m["metric"] for m in scenario["metrics"]]
    out = []
    for r in scenario["submissions"]:
        out.append({"name": str(r["submission"]), "href": links.get(r["submission"]) or "",
                    "verdict": r["verdict"], "passed": r["passed"], "points": r["points"],
                    "cells": [{"value": fmt.number(r["metrics"].get(k), k) if k in r["metrics"] else "—",
                               "missed": bool(m["threshold_key"] in r["missed"])}
                              for k, m in zip(keys, scenario["metrics"])],
                    "message": r["message"]})
    return out


def page_context(doc: dict, command: str, links: dict) -> dict:
    target = doc["target_pass"]
    sections = []
    for i, s in enumerate(doc["scenarios"]):
        figures = []
        for m in s["metrics"]:
            fig = metric_distribution(m, s["gradable"], target)
            figures.append({"id": f"fig-{i}-{m['metric']}", "json": _json_for_script(fig),
                            "height": int(fig["layout"]["height"])})
        sections.append({
            "anchor": f"scenario-{i}", "name": s["name"], "hidden": s["visibility"] != "public",
            "description": s["description"], "path": s["path"], "max_points": s["max_points"],
            "passed": s["passed"], "gradable": s["gradable"], "members": s["members"],
            "pass_rate": s["pass_rate"], "completed": s["completed"], "needed": s["needed"],
            "reachable": s["reachable_pass_rate"], "points": s["points"],
            "verdicts": [{"verdict": v, "count": n, "text": describe(v)} for v, n in s["verdicts"].items()],
            "metric_rows": _metric_rows(s), "metric_labels": [m["label"] for m in s["metrics"]],
            "beyond": _beyond_sentence(s, target), "together": _together_sentence(s),
            "submissions": _submission_rows(s, links), "figures": figures,
        })
    mix = verdict_mix(doc["scenarios"])
    names = [s["name"] for s in doc["scenarios"]]
    verdict_of = {(r["submission"], s["name"]): r for s in doc["scenarios"] for r in s["submissions"]}
    population = [{"name": str(p["submission"]), "href": links.get(p["submission"]) or "",
                   "score": p["score"], "max_score": p["max_score"], "reason": p["ungradable_reason"] or "",
                   "cells": [verdict_of[(p["submission"], n)] for n in names]}
                  for p in doc["population"]]
    return {
        "instructors_only": INSTRUCTORS_ONLY, "command": command, "target": target,
        "grader_version": doc["grader_version"], "n_members": len(doc["population"]),
        "n_scenarios": len(doc["scenarios"]), "sections": sections, "scenario_names": names,
        "population": population, "mix": {"json": _json_for_script(mix), "height": int(mix["layout"]["height"])},
        "plotly_slot": PLOTLY_SLOT,
    }


def render_page(doc: dict, *, command: str = "", links: dict | None = None) -> str:
    """The calibration page of a calibration document (grader.calibrate.stats.calibration).

    Inputs: doc, the calibration dict; command, the command line that produced it (shown
    so that it can be run again); links, submission name -> relative address of its report.
    Outputs: one self-contained HTML string.
    """
    page = _environment().get_template("calibration.html.j2").render(**page_context(doc, command, links or {}))
    return embed_plotly(page)
