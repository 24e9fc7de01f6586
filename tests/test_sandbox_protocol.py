"""The frame protocol, the output capture and the limits, without starting a child."""
from __future__ import annotations

import math
import struct

import pytest

from grader.sandbox import Limits
from grader.sandbox import protocol as P
from grader.sandbox.child import Capture
from reference.vehicle import nanoplus


def test_frame_round_trip_keeps_every_bit():
    payload = [math.pi, -0.0, 1e-300, -1e300, math.inf, math.nan] + [float(i) for i in range(26)]
    seq, kind, code, values = P.decode(P.encode(12345, P.TICK, 7, payload))
    assert (seq, kind, code) == (12345, P.TICK, 7)
    assert len(values) == P.PAYLOAD_VALUES
    for a, b in zip(payload, values):
        assert struct.pack("<d", a) == struct.pack("<d", b)


def test_short_payload_is_padded_with_zeros_and_frames_have_one_size():
    frame = P.encode(1, P.SAMPLE, 0, [2.5])
    assert len(frame) == P.FRAME_BYTES == 8 * (P.HEADER_VALUES + P.PAYLOAD_VALUES)
    assert P.decode(frame)[3] == (2.5,) + (0.0,) * (P.PAYLOAD_VALUES - 1)


def test_too_long_payload_is_refused():
    with pytest.raises(ValueError, match="a frame holds 32"):
        P.encode(1, P.TICK, 0, [0.0] * 33)


@pytest.mark.parametrize("cut", [0, 1, P.FRAME_BYTES - 1, P.FRAME_BYTES + 1])
def test_wrong_length_is_a_frame_error(cut):
    data = (P.encode(1, P.REPLY) + b"\0")[:cut]
    with pytest.raises(P.FrameError, match=f"a frame of {cut} bytes"):
        P.decode(data)


def test_garbage_without_marker_is_a_frame_error():
    with pytest.raises(P.FrameError, match="marker"):
        P.decode(b"x" * P.FRAME_BYTES)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -1.0, 2.5, 2.0 ** 60])
def test_malformed_header_numbers_are_frame_errors(bad):
    values = list(struct.unpack("<36d", P.encode(1, P.REPLY)))
    values[1] = bad  # the sequence number
    with pytest.raises(P.FrameError, match="header"):
        P.decode(struct.pack("<36d", *values))


def test_params_round_trip_and_fit_in_one_frame():
    params = nanoplus().student_params()
    values = P.params_to_values(params)
    assert len(values) <= P.PAYLOAD_VALUES
    back = P.params_from_values(P.decode(P.encode(0, P.PARAMS, 0, values))[3])
    assert back == {k: (list(map(list, v)) if isinstance(v, list) else v) for k, v in params.items()}


def test_params_with_an_unknown_key_are_refused():
    params = dict(nanoplus().student_params(), drag=0.1)
    with pytest.raises(ValueError, match="drag"):
        P.params_to_values(params)


def test_tick_layout_fits_and_does_not_overlap():
    assert P.T_STATE == P.T_HAS_DESIRED + 1
    assert P.T_EULER == P.T_STATE + P.STATE_SIZE
    assert P.T_DESIRED == P.T_EULER + P.EULER_SIZE
    assert P.T_DESIRED + P.DESIRED_SIZE <= P.PAYLOAD_VALUES
    assert P.R_DESIRED + P.DESIRED_SIZE <= P.PAYLOAD_VALUES


def test_capture_keeps_the_start_and_counts_the_rest():
    cap = Capture(10)
    for chunk in (b"0123", b"456789abc", b"defg"):
        cap.add(chunk)
    assert cap.total == 17
    assert cap.text == "0123456789\n[... 7 bytes cut]\n"
    small = Capture(100)
    small.add(b"hello")
    assert small.text == "hello"


def test_limits_refuse_nonpositive_values_by_name():
    with pytest.raises(ValueError, match="controller_call_s must be a positive number"):
        Limits(controller_call_s=0)
    with pytest.raises(ValueError, match=r"unknown sandbox limit\(s\) \['cpu'\]"):
        Limits.from_mapping({"cpu": 3}, "scenarios/public/hover.yaml: limits")


def test_limits_for_a_flight_scale_with_its_length():
    short, long = Limits.for_flight(2.0), Limits.for_flight(40.0)
    assert short.run_wall_s == 30.0 and long.run_wall_s == 210.0
    assert long.cpu_s == long.run_wall_s
    assert Limits.for_flight(40.0, memory_mb=512).memory_mb == 512
