"""The per-submission budget: one allowance of the student's CPU time for all scenarios together.

The handout gives a submission "at most 10 minutes to complete all the tests". The budget
is spent across the scenarios in their order (the order they are loaded and reported in);
when it runs out, the scenario that was running and every one after it get
``budget_exhausted`` (the student's verdict, 0 points) with a sentence naming the budget and
what each scenario used.

What is counted, and why: the CPU time of the sandboxed child (``run.cpu_s``: user + system
time of the student's process tree, imports included), not wall time. Wall time depends on
how busy the grading machine is and on whether the scenarios ran one after another or side
by side on several CPUs; a student's grade must not. CPU time is what the student's code
itself consumes, whatever else runs on the machine, and it is the same whichever scenarios
shared the machine with it. The grader's own work (integrating the dynamics, scoring) is not
charged: it is the same for every student. Sleeping is not charged either, but it is not free:
every call has its sandbox deadline and every run its wall limit (grader/sandbox/limits.py).

The same rule decides in both ways of running (``apply_budget``):
  - one after another: a scenario starts only while budget is left, and its CPU limit is
    lowered to what is left, so the run that exhausts the budget stops there;
  - side by side (longest first, on several CPUs): every run's CPU limit is lowered to the
    whole budget, runs that certainly come after the exhaustion are not started, and once
    all have ended the budget is charged in scenario order, exactly as above.
A scenario is charged min(its CPU time, what was left); the first whose CPU time is more
than what was left is the one that ran out. So the same submission gets the same scenarios
exhausted either way and under any load. Only a submission whose total lands within the
noise of CPU-time measurement (a few hundredths of a second per scenario) of the budget can
come out differently on a regrade; every other grading is decided the same way each time.
"""
from __future__ import annotations

import dataclasses

from ..sandbox.limits import Limits

MEASURE = "cpu_s"  # what is charged: the run record's CPU time of the child, s
_UNCHARGED = frozenset({"ungradable"})  # the grader's failure never costs the student budget


def charge_of(entry: dict) -> float:
    """CPU seconds a scenario's run used (0 when nothing of the student's ran), s."""
    if entry.get("verdict") in _UNCHARGED:
        return 0.0
    value = (entry.get("run") or {}).get(MEASURE)
    return float(value) if isinstance(value, (int, float)) and value > 0 else 0.0


def capped(scenario, allowance_s: float):
    """The scenario with its sandbox CPU limit lowered to allowance_s (s) when that is lower."""
    own = float(scenario.limits.get("cpu_s", Limits.cpu_s))
    if allowance_s >= own:
        return scenario
    return dataclasses.replace(scenario, limits={**scenario.limits, "cpu_s": max(allowance_s, 1e-3)})


def _usage_phrase(scenarios, charges: list, cut: int | None) -> str:
    """'helix 2.10 s, diamond 589.62 s, the hidden scenarios 0.40 s together, hover 7.88 s (ran out)'."""
    parts, hidden = [], 0.0
    last = len(charges) if cut is None else cut + 1
    any_hidden = False
    for i in range(last):
        if scenarios[i].visibility != "public":
            hidden += charges[i]
            any_hidden = True
            continue
        parts.append(f"{scenarios[i].name} {charges[i]:.2f} s" + (" (ran out)" if i == cut else ""))
    if any_hidden:
        parts.append(f"the hidden scenarios {hidden:.2f} s together")
    return ", ".join(parts) if parts else "nothing"


def exhausted_sentence(budget_s: float, scenarios, charges: list, cut: int, index: int) -> str:
    """The reason of scenario ``index``, exhausted at scenario ``cut`` (its index) or before it."""
    when = "during this scenario" if index == cut else "before this scenario started"
    return (f"the submission's budget of {budget_s:g} s of CPU time for all its scenarios ran out {when} "
            f"(used, in order: {_usage_phrase(scenarios, charges, cut)}); it earns no points")


def apply_budget(scenarios, entries: list, budget_s: float | None, make_exhausted) -> tuple[list, dict | None]:
    """Charge the runs in scenario order; the scenario that ran out and those after it are exhausted.

    Inputs: scenarios, in order; entries, each scenario's results entry, or None for one that
    was not started (it certainly came after the exhaustion); budget_s, the budget, s (None:
    no budget, entries returned unchanged); make_exhausted(scenario, sentence) -> a
    replacement entry.
    Outputs: (entries, summary): the entries with the exhausted ones replaced, and for
    results.json {"limit_s", "measure", "used_s", "exhausted"} (None without a budget).
    """
    if budget_s is None:
        return list(entries), None
    used, cut = 0.0, None
    charges = [0.0] * len(entries)
    for i, entry in enumerate(entries):
        left = budget_s - used
        if entry is None or left <= 0:
            cut = i if cut is None else cut
            break
        spent = charge_of(entry)
        if spent > left:
            charges[i] = left
            used, cut = budget_s, i
            break
        charges[i] = spent
        used += spent
    out = list(entries)
    exhausted = []
    if cut is not None:
        for i in range(cut, len(entries)):
            out[i] = make_exhausted(scenarios[i], exhausted_sentence(budget_s, scenarios, charges, cut, i))
            exhausted.append(scenarios[i].name)
    summary = {"limit_s": float(budget_s), "measure": MEASURE, "used_s": round(used, 3),
               "exhausted": exhausted}
    return out, summary


def known_before(entries: list, index: int) -> float:
    """A lower bound on what scenarios before ``index`` used: the charges of those already ended."""
    return sum(charge_of(e) for e in entries[:index] if e is not None)


__all__ = ["MEASURE", "apply_budget", "capped", "charge_of", "exhausted_sentence", "known_before"]
