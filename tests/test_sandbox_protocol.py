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


class _LyingChild:
    """Stands in for a child whose every reply is chosen by the test (no process)."""

    def __init__(self, ready, replies, texts=()):
        from grader.sandbox.record import RunRecord
        self.limits = Limits()
        self.record = RunRecord()
        self.stderr = Capture(100)
        self.ready, self.replies = ready, list(replies)
        self.texts = list(texts)  # the TEXT records "sent" with every reply
        self.stopped = False

    def wait_ready(self):
        return self.ready

    def call(self, kind, payload, deadline_s):
        return self.replies.pop(0)

    def stop(self, stopped_by="finished"):
        self.stopped = True
        return self.record.as_dict()

    def drain_ready_output(self):
        pass

    def alive(self):
        return not self.stopped

    def exit_status(self, wait_s=0.0):
        return (1, None)


def _fuzz_frames(seed: int, n: int):
    """Adversarial replies: random kinds, codes and payloads, with NaN, inf and huge values."""
    import random
    rnd = random.Random(seed)
    odd = [math.nan, math.inf, -math.inf, 1e300, -1e300, -1.0, 0.5, 2.0 ** 53, 7.0, 1.0, 0.0]
    for _ in range(n):
        kind = rnd.choice([P.REPLY, P.ERROR, P.READY, P.TICK, 99])
        code = rnd.choice([0, *P.ERROR_CODES, 42])
        payload = tuple(rnd.choice(odd) if rnd.random() < 0.5 else rnd.uniform(-5, 5)
                        for _ in range(P.PAYLOAD_VALUES))
        yield kind, code, payload


def test_a_lying_child_gets_a_verdict_never_a_grader_error():
    from grader.sandbox.remote_pilot import RemotePilot
    from grader.verdicts import VERDICTS
    from reference.pilot import PilotFault
    state, euler = [0.0] * 6 + [1.0] + [0.0] * 6, [0.0] * 3
    faults = 0
    for kind, code, payload in _fuzz_frames(seed=620, n=3000):
        for owns in (False, True):
            child = _LyingChild((P.READY, 0, (0.0,) * P.PAYLOAD_VALUES), [(kind, code, payload, 0.0)])
            pilot = RemotePilot(child, "controller", "circle" if owns else None)
            try:
                F, M, des = pilot.tick(0.5, state, euler, None if owns else [0.0] * 11)
            except PilotFault as fault:
                faults += 1
                assert fault.status in VERDICTS and fault.status != "ungradable"
                assert isinstance(fault.message, str) and fault.message.endswith(" s") or \
                    "(limit" in fault.message, fault.message
                continue
            # accepted only as a reply whose numbers are all finite
            assert kind == P.REPLY and all(map(math.isfinite, [F, *M, *des]))
    assert faults > 5000  # nearly every random frame is refused


@pytest.mark.parametrize("ready, status, pattern", [
    ((P.ERROR, P.ERR_IMPORT, (0.0,) * 4 + (1e300, 0.0) + (0.0,) * 26), "import_error",
     r"^import of controller failed: Exception$"),
    ((P.ERROR, P.ERR_IMPORT, (0.0,) * 4 + (3.0, 1.0) + (0.0,) * 26), "import_error",
     r"^import of controller failed: Exception at line 3$"),
    ((P.ERROR, P.ERR_MISSING_FUNCTION, (0.0,) * 5 + (1.0,) + (0.0,) * 26), "missing_function",
     r"^controller\.py has no function controller\(\)$"),  # claims the trajectory, which there is not
    ((P.REPLY, 0, (0.0,) * 32), "crashed", r"^the child broke the protocol"),
    ((P.ERROR, 42, (0.0,) * 32), "crashed", r"^the child broke the protocol: an error frame with an unknown code 42"),
    ((P.ERROR, P.ERR_CONFINE, (0.0,) * 32), "ungradable", r"could not confine the child"),
])
def test_start_up_frames_become_sentences_written_by_the_parent(ready, status, pattern):
    import re
    from grader.sandbox.remote_pilot import RemotePilot
    from reference.pilot import PilotFault
    pilot = RemotePilot(_LyingChild(ready, []), "controller", None)
    with pytest.raises(PilotFault) as info:
        pilot.tick(0.0, [0.0] * 6 + [1.0] + [0.0] * 6, [0.0] * 3, [0.0] * 11)
    assert info.value.status == status
    assert re.search(pattern, info.value.message), info.value.message


MAPPING_PROBE = r"""
import json, sys
sys.path[:0] = [sys.argv[1], sys.argv[2]]
import bootstrap as B
from student_api import command_from_student, desired_from_student, StudentOutputError
cases = [("c", "without"), ("c", None), ("c", [1.0, [0, 0]]), ("c", ["x", [0, 0, 0]]),
         ("c", [float("nan"), [0, 0, 0]]), ("t", "expected a dict"), ("t", {"pos": [0, 0, 1]}),
         ("t", {"pos": [0, 0, 1], "vel": [0, 0, 0], "acc": [0, 0]}),
         ("t", {"pos": [0, 0, float("-inf")], "vel": [0, 0, 0], "acc": [0, 0, 0]})]
out = []
for kind, ret in cases:
    try:
        (command_from_student if kind == "c" else desired_from_student)(ret)
        out.append(None)
    except StudentOutputError as err:
        code, payload = B._output_error(err)
        out.append([code, int(payload[0]), int(payload[1]), repr(payload[2])])
print(json.dumps(out))
"""


def test_the_child_turns_the_apis_complaints_into_codes_a_repr_cannot_fake():
    import json
    import subprocess
    import sys
    from pathlib import Path
    import grader.sandbox
    import reference
    r = subprocess.run([sys.executable, "-c", MAPPING_PROBE, str(Path(grader.sandbox.__file__).parent),
                        str(Path(reference.__file__).parent)], capture_output=True, text=True, timeout=30)
    assert r.returncode == 0, r.stderr
    inv, nonf = P.ERR_INVALID_OUTPUT, P.ERR_NON_FINITE
    assert json.loads(r.stdout) == [
        [inv, 0, P.P_NOT_TUPLE, "0.0"],    # the string 'without' is not a missing key
        [inv, 0, P.P_NOT_TUPLE, "0.0"],
        [inv, 2, P.P_WRONG_SIZE, "0.0"],   # moment M
        [inv, 1, P.P_NOT_NUMBERS, "0.0"],  # thrust F
        [nonf, 1, 0, "nan"],
        [inv, 0, P.P_NOT_DICT, "0.0"],     # the string 'expected a dict' is still not a dict
        [inv, 0, P.P_MISSING_KEY, "0.0"],
        [inv, 5, P.P_WRONG_SIZE, "0.0"],   # acc
        [nonf, 3, 0, "-inf"],              # pos
    ]


@pytest.mark.parametrize("fields", [[], ["a"], ["TypeError", "x" * 185], ["é" * 400, "\x1f", "b"],
                                    ["t", "y" * P.TEXT_BYTES_PER_FRAME * 2]])
def test_text_records_round_trip_through_frames(fields):
    frames = P.encode_text(5, P.TEXT_EXCEPTION, fields)
    data, ended = b"", False
    for i, frame in enumerate(frames):
        seq, kind, code, values = P.decode(frame)
        assert (seq, kind, code) == (5, P.TEXT, P.TEXT_EXCEPTION)
        part, ended = P.text_part(values)
        assert ended == (i == len(frames) - 1)
        data += part
    joined = P.TEXT_SEPARATOR.join(f.replace(P.TEXT_SEPARATOR, " ") for f in fields).encode()
    assert data == joined[:P.TEXT_MAX_BYTES]
    if len(joined) <= P.TEXT_MAX_BYTES:  # a separator inside a field cannot add one
        assert len(P.text_fields(data)) == max(1, len(fields))


@pytest.mark.parametrize("values", [
    [P.TEXT_BYTES_PER_FRAME + 1.0] + [0.0] * 31, [-1.0] + [0.0] * 31, [math.nan] + [0.0] * 31,
    [2.5] + [0.0] * 31, [6.0, 2.0 ** 48] + [0.0] * 30, [6.0, -1.0] + [0.0] * 30, [6.0, 0.5] + [0.0] * 30,
])
def test_malformed_text_frames_are_frame_errors(values):
    with pytest.raises(P.FrameError):
        P.text_part(values)


def test_a_childs_words_are_cleaned_checked_and_capped():
    from grader.sandbox import student_words as W
    text = P.TEXT_SEPARATOR.join(["Evil<b>", "line one\nline\x1b[2J two\u202e" + "z" * 500,
                                  "../../etc/passwd.py", "12x"]).encode()
    record = W.exception_record([(P.TEXT_EXCEPTION, text)])
    assert record["type"] == ""                   # not an identifier: left out
    assert record["file"] == "" and record["line"] is None
    assert record["message"].startswith("line one line [2J two z") and len(record["message"]) == W.MESSAGE_CHARS
    assert W.exception_words(record, "ValueError").startswith("ValueError: line one")
    good = W.exception_record([(P.TEXT_EXCEPTION, "Boom\x1fbad\x1fpkg/ctl.py\x1f29".encode())])
    assert W.exception_words(good, "an exception of its own class") == "Boom: bad (pkg/ctl.py line 29)"
