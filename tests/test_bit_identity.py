"""The same commands give the same flight, bit for bit, as the recorded ones: a guard for work on
the loop's speed, which must not change a single recorded number.

tests/fixtures/flight_digests.json holds, per flight, the SHA-256 of every array the flight
records and of its metrics, as the grader of the revision it names computed them. A flight
that differs fails here with the array that changed. Regenerate the file only where the
numbers are meant to change (a change to the physics or to a shipped scenario, or a numpy
whose arithmetic differs), with

    QUADGRADER_RECORD_DIGESTS=1 .venv/bin/python -m pytest tests/test_bit_identity.py

and say why in the commit. The sandboxed flight must give the in-process flight's digest:
the frames carry float64 exactly and the child runs the same code.
"""
from __future__ import annotations

import hashlib
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from grader.grade.pipeline import run_scenario
from grader.sandbox import probe_isolation, strict_possible
from grader.scenarios import load_scenarios
from grader.scoring.metrics import compute_metrics

ROOT = Path(__file__).resolve().parents[1]
FIXTURE = ROOT / "tests" / "fixtures" / "flight_digests.json"
RECORD = os.environ.get("QUADGRADER_RECORD_DIGESTS") == "1"
SCENARIOS = {s.name: s for s in load_scenarios([ROOT / "scenarios"], include_hidden=True)}
ARRAYS = ("time", "pos", "vel", "quat", "omega", "rotor_speeds", "euler", "desired_pos", "desired_vel",
          "desired_acc", "desired_yaw", "thrust", "moment", "commanded_thrust", "commanded_moment",
          "rotor_speeds_commanded", "saturated")
TIMING = ("controller_ms_median", "controller_ms_max")
# (submission, scenario): the answer key on the lag, the wind and noise, a payload and its own
# helix; handout PDs of the population on their own trajectories and the grader's
FLIGHTS = [("reference", "helix"), ("reference", "motor_lag"), ("reference", "windy_diamond"),
           ("reference", "payload"), ("reference", "course_diamond"),
           ("population/pd_quintic_wrapped", "diamond"), ("population/pd_matlab_port_cubic", "hover"),
           ("population/pd_minsnap_while_wrap", "waypoints_box")]


def digest(result) -> dict:
    """SHA-256 (hex) of each recorded array's float64 bytes, and of the flight's ending and metrics."""
    out = {name: hashlib.sha256(np.ascontiguousarray(getattr(result, name), dtype=float).tobytes()).hexdigest()
           for name in ARRAYS}
    metrics = {k: v for k, v in compute_metrics(result).items() if k not in TIMING}
    ending = [result.exit_status, result.message, result.completion_time, metrics]
    out["ending"] = hashlib.sha256(json.dumps(ending, sort_keys=True).encode()).hexdigest()
    return out


def fly_in_process(submission: str, scenario_name: str):
    """The flight as grading flies trusted code, in this process (grader run --in-process)."""
    run = run_scenario(ROOT / "submissions" / submission, SCENARIOS[scenario_name], in_process=True)
    assert run.artifacts.result is not None, run.entry["reasons"]
    return run.artifacts.result


def _revision() -> str:
    done = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True)
    return done.stdout.strip() or "unknown"


def recorded() -> dict:
    return json.loads(FIXTURE.read_text())["flights"] if FIXTURE.is_file() else {}


def test_record_or_compare_every_flight():
    flights = {f"{s}:{n}": digest(fly_in_process(s, n)) for s, n in FLIGHTS}
    if RECORD:
        FIXTURE.write_text(json.dumps({"revision": _revision(), "numpy": np.__version__, "flights": flights},
                                      indent=1, sort_keys=True) + "\n")
        pytest.skip(f"recorded {len(flights)} flights in {FIXTURE.name}")
    known = recorded()
    assert set(known) == set(flights), "the fixture and FLIGHTS name different flights: record it again"
    for key, got in flights.items():
        changed = [name for name in got if got[name] != known[key][name]]
        assert not changed, (f"{key}: {', '.join(changed)} differ from the recorded flight "
                             f"(numpy {np.__version__} here, {json.loads(FIXTURE.read_text())['numpy']} recorded)")


@pytest.mark.skipif(not strict_possible(probe_isolation()), reason="no strict sandbox on this host")
def test_a_sandboxed_flight_is_the_in_process_flight_bit_for_bit():
    submission, name = FLIGHTS[0]
    run = run_scenario(ROOT / "submissions" / submission, SCENARIOS[name])
    assert run.entry["verdict"] == "ok"
    assert digest(run.artifacts.result) == digest(fly_in_process(submission, name))
