"""The replay's data, in the page, against the recorded flight: frames, attitude, rotors,
thrust, the error shown, the slider's marks, the vehicle's arm length; none for hidden."""
from __future__ import annotations

import copy
import dataclasses

import numpy as np
import pytest

from grader.report import ScenarioArtifacts, render_html
from grader.report.replay import (BODY_SCALES, MIN_SPAN_SHARE, auto_body_scale, frame_indices,
                                  position_error, scene_box)

from fixtures.report import flight, page  # tests/ is on the path under pytest


@pytest.fixture(scope="module")
def step():
    return flight.fly_step()


@pytest.fixture(scope="module")
def data(step):
    results = flight.results_for(step)
    html = render_html(results, {"step": ScenarioArtifacts(step, samples=flight.step_samples()),
                                 "secret-eight": ScenarioArtifacts(step)})
    return page.PageData(html), html


def test_every_tick_is_a_frame_of_a_short_flight_and_the_numbers_are_the_flights(step, data):
    pd, _ = data
    spec = pd.spec("replay-0")
    n = len(step.time)
    assert np.array_equal(spec["t"], step.time.astype(np.float32).astype(float))
    # the error the page prints is |pos - desired| at that tick, float32 exact
    assert np.array_equal(spec["error"], position_error(step).astype(np.float32).astype(float))
    for i in range(4):
        assert len(spec["quat"][i]) == n
        assert np.max(np.abs(spec["quat"][i] - step.quat[:, i])) <= page.quantum(step.quat[:, i])
        assert np.max(np.abs(spec["rotors"][i] - step.rotor_speeds[:, i])) <= page.quantum(step.rotor_speeds[:, i])
    assert np.max(np.abs(spec["thrust"] - step.thrust)) <= page.quantum(step.thrust)
    assert spec["duration"] == pytest.approx(step.time[-1])


def test_the_slider_marks_the_verdicts_moment_and_the_largest_error(step, data):
    spec = data[0].spec("replay-0")
    moment, worst = spec["marks"]
    assert step.completed
    assert moment["kind"] == "pass" and moment["t"] == pytest.approx(step.completion_time)
    assert f"t = {step.completion_time:.3f} s" in moment["label"]
    err = position_error(step)
    assert worst["t"] == pytest.approx(step.time[np.argmax(err)])
    assert f"{err.max():.4f} m" in worst["label"]


def test_a_fly_away_is_marked_where_the_flight_ended(step):
    away = dataclasses.replace(step, exit_status="fly_away", completion_time=None,
                               message="the quadrotor fell: 1.98 m below its desired position at t = 0.638 s")
    results = flight.results_for(away)
    results["scenarios"][0].update(verdict="fly_away", passed=False)
    spec = page.PageData(render_html(results, {"step": ScenarioArtifacts(away)})).spec("replay-0")
    moment = spec["marks"][0]
    assert moment["kind"] == "fail" and moment["t"] == pytest.approx(away.time[-1])
    assert moment["label"].startswith("fly_away, t = ") and moment["title"] == away.message


def test_a_long_flight_is_thinned_for_drawing_keeping_the_moments_that_matter(step):
    idx = frame_indices(step, max_frames=300)
    assert len(idx) <= 300 and np.all(np.diff(idx) > 0)
    assert idx[0] == 0 and idx[-1] == len(step.time) - 1
    assert int(np.argmax(position_error(step))) in idx
    assert int(np.searchsorted(step.time, step.completion_time)) in idx
    gaps = np.diff(step.time[idx])
    assert gaps.max() < 3 * (step.time[-1] / 300)  # evenly spread, not bunched


def test_the_3d_view_is_fixed_holds_the_flight_and_is_never_a_needle(step):
    box, scale = scene_box(step, flight.step_samples(), 0.085)
    lows, highs = np.array([b[0] for b in box]), np.array([b[1] for b in box])
    for points in (step.pos, step.desired_pos):
        assert np.all(points >= lows) and np.all(points <= highs)
    spans = highs - lows
    assert spans.min() >= MIN_SPAN_SHARE * spans.max() - 1e-12
    assert scale in BODY_SCALES
    assert auto_body_scale(10.0, 0.085) == 5 and auto_body_scale(1.0, 0.085) == 1
    assert auto_body_scale(0.0, 0.085) == 1


def test_the_body_is_drawn_from_the_scenarios_vehicle(step):
    results = flight.results_for(step)
    html = render_html(results, {"step": ScenarioArtifacts(step, arm_length=0.2, weight=3.0,
                                                           rotor_speed_limits=(500.0, 5000.0))})
    spec = page.PageData(html).spec("replay-0")
    assert spec["arm_length"] == 0.2 and spec["weight"] == 3.0 and spec["rotor_limits"] == [500.0, 5000.0]
    assert "arms of 0.200 m" in html
    path = page.PageData(html).spec("fig-0-path")
    roles = {t.get("meta"): t for t in path["data"] if t.get("meta")}
    assert set(roles) == {"trail-desired", "trail-actual", "body-arms", "body-front", "body-rotors",
                          "body-thrust", "body-centre"}
    discs = roles["body-rotors"]["line"]
    assert (discs["cmin"], discs["cmax"]) == (500.0, 5000.0)  # coloured against the limits
    scene = path["layout"]["scene"]
    assert scene["aspectmode"] == "manual" and all(scene[a]["autorange"] is False for a in ("xaxis", "yaxis", "zaxis"))


def test_hidden_scenarios_get_no_replay_and_a_flightless_run_none(step, data):
    pd, html = data
    assert [k for k in pd.raw if k.startswith("replay-")] == ["replay-0"]
    assert html.count('class="replay-view"') == 1
    results = flight.results_for(step)
    results["scenarios"][0].update(verdict="import_error", passed=False)
    never = render_html(results, {"step": ScenarioArtifacts(None)})
    assert 'class="replay-view"' not in never and 'id="replay-' not in never
    # a hidden scenario handed a flight by mistake, in an instructor's results: still nothing
    both = copy.deepcopy(results)
    both["scenarios"][0]["visibility"] = "hidden"
    hidden = render_html(both, {"step": ScenarioArtifacts(step)})
    assert 'class="replay-view"' not in hidden and 'id="replay-' not in hidden and "data-figure" not in hidden
