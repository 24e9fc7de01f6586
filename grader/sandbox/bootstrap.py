"""The trusted entry of the sandboxed child: imports the student's modules and answers frames.

Run by a fresh interpreter inside the sandbox as a standalone file:
    python -s -S -B -P bootstrap.py READ_FD WRITE_FD SUBMISSION_DIR CONTROLLER TRAJECTORY|- NANOPLUS|- [CONFINE]
where CONTROLLER, TRAJECTORY and NANOPLUS are MODULE:FUNCTION (the grader has
already found which module of the submission defines each function); a CONTROLLER
of the form class:MODULE:CLASS is the flightsim form (SE3Control and WaypointTraj
objects, reference/flightsim_api.py: _serve_flightsim), and
CONFINE is the JSON spec of the seccomp filter (every layer set) and of Landlock (on
hosts without namespaces), confine.apply_spec.
It sits next to two other standalone files, ``student_api.py`` (the API the
student's functions are called with) and ``protocol.py`` (the frames), and
imports nothing else but the standard library and numpy.

Everything the student does becomes a numeric ERROR frame; the human sentence is
written by the grader. An exception's type, text, file and line go before it in a
TEXT record, which the grader checks and quotes. Tracebacks go to this process's
stderr, which the grader captures and shows as the student's output.
"""
import errno
import math
import os
import sys
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if p not in ("", HERE)]
sys.path.insert(0, HERE)
sys.path.insert(1, os.path.join(HERE, "site"))  # numpy, and nothing else of site-packages
# The siblings are imported now, before the submission joins sys.path, so a
# student's file of the same name can never stand in for them. confine (and json,
# which reads its spec) only when there is something to confine: ctypes costs
# start-up time.
import protocol as P  # noqa: E402  (a sibling file, on purpose)
import student_api as api  # noqa: E402

if len(sys.argv) > 7:
    import json

    import confine

_NAME_TO_FIELD = {"thrust F": 1, "moment M": 2, "pos": 3, "vel": 4, "acc": 5, "yaw": 6, "yawdot": 7}


def _read_exact(fd, n):
    first = os.read(fd, n)
    if len(first) == n or not first:  # a whole frame (a pipe write under PIPE_BUF is atomic), or EOF
        return first
    chunks, got = [first], len(first)
    while got < n:
        chunk = os.read(fd, n - got)
        if not chunk:
            return b""
        chunks.append(chunk)
        got += len(chunk)
    return b"".join(chunks)


def _exception_payload(exc, module_index=-1):
    """The numeric description of an exception: class index, line number, module."""
    name = type(exc).__name__
    idx = P.EXCEPTION_NAMES.index(name) if name in P.EXCEPTION_NAMES else -1
    line = getattr(exc, "lineno", None) if isinstance(exc, SyntaxError) else None
    payload = [0.0] * 6
    payload[P.E_EXC] = idx
    payload[P.E_LINE] = line if isinstance(line, int) else -1
    payload[P.E_MODULE] = module_index
    return payload


def _exception_text(exc, submission):
    """The TEXT_EXCEPTION fields: type, text, file, line. The text is the student's own
    str(exc), which may raise or be huge: it is cut before it is sent."""
    try:
        text = str(exc)
    except Exception:  # noqa: BLE001 - a student's __str__ may raise anything
        text = ""
    if isinstance(exc, SyntaxError) and exc.msg:
        text = exc.msg  # without the file and line, which the record carries on its own
    file_, line = api.innermost_frame(exc, submission) or ("", "")
    line = line if isinstance(line, int) else ""
    # each field within its share of the record, so a long text cannot push out the file
    return [_cut(type(exc).__name__, 100), _cut(text, 400), _cut(file_, 200), line]


def _cut(text, n):
    """text in at most n bytes of UTF-8 (the record is capped in bytes)."""
    return str(text).encode("utf-8", "replace")[:n].decode("utf-8", "ignore")


def _error_for(exc, module_index=-1):
    """(code, payload) for an exception raised by student code."""
    if isinstance(exc, MemoryError):
        return P.ERR_MEMORY, _exception_payload(exc, module_index)
    if isinstance(exc, OSError) and exc.errno in (errno.EFBIG, errno.ENOSPC, errno.EDQUOT):
        return P.ERR_OUTPUT_LIMIT, _exception_payload(exc, module_index)
    return P.ERR_EXCEPTION, _exception_payload(exc, module_index)


def _output_error(err):
    """(code, payload) for a StudentOutputError: which field, what is wrong with it."""
    text = str(err)
    payload = [0.0] * 6
    payload[P.E_EXC] = -1
    payload[P.E_LINE] = -1
    field = 0
    for name, number in sorted(_NAME_TO_FIELD.items(), key=lambda kv: -len(kv[0])):
        if text.startswith(name + " "):
            field = number
            break
    payload[P.E_FIELD] = field
    if err.non_finite:
        payload[P.E_PROBLEM] = 0
        bad = text.rsplit(" ", 1)[-1]
        payload[P.E_VALUE] = {"nan": math.nan, "inf": math.inf, "-inf": -math.inf}.get(bad, math.nan)
        return P.ERR_NON_FINITE, payload
    if field == 0:
        # "returned <repr>; expected ..." or "returned a dict without ...": the repr is the
        # student's, so only the API's own tail decides
        tail = text.rsplit("; ", 1)[-1]
        if tail.startswith("expected a dict"):
            payload[P.E_PROBLEM] = P.P_NOT_DICT
        elif tail.startswith("expected (F, M)"):
            payload[P.E_PROBLEM] = P.P_NOT_TUPLE
        else:
            payload[P.E_PROBLEM] = P.P_MISSING_KEY
    elif "has shape" in text:
        payload[P.E_PROBLEM] = P.P_WRONG_SIZE
    else:
        payload[P.E_PROBLEM] = P.P_NOT_NUMBERS
    return P.ERR_INVALID_OUTPUT, payload


def _import(spec, module_index, send_text):
    """The function MODULE:FUNCTION names, or (code, payload) describing why not."""
    name, _, function = spec.partition(":")
    try:
        module = __import__(name)
    except BaseException as exc:  # noqa: BLE001 - SystemExit at import is a failed import too
        traceback.print_exc()
        send_text(P.TEXT_EXCEPTION, _exception_text(exc, SUBMISSION[0]))
        if isinstance(exc, MemoryError):
            return None, (P.ERR_MEMORY, _exception_payload(exc, module_index))
        return None, (P.ERR_IMPORT, _exception_payload(exc, module_index))
    fn = getattr(module, function or name, None)
    if not callable(fn):
        payload = [0.0] * 6
        payload[P.E_EXC], payload[P.E_LINE], payload[P.E_MODULE] = -1, -1, module_index
        return None, (P.ERR_MISSING_FUNCTION, payload)
    return fn, None


SUBMISSION = [""]  # the submission's directory inside the sandbox, set by main


CLASS_FORM = "class:"  # the CONTROLLER argument's prefix for the flightsim form


def main(argv):
    rfd, wfd = int(argv[1]), int(argv[2])
    submission, controller_spec, trajectory_spec, nanoplus_spec = argv[3], argv[4], argv[5], argv[6]
    flightsim = controller_spec.startswith(CLASS_FORM)
    controller_spec = controller_spec[len(CLASS_FORM):] if flightsim else controller_spec
    SUBMISSION[0] = os.path.abspath(submission)
    sys.path.insert(0, submission)

    def write(data):
        sent = os.write(wfd, data)  # a frame is under PIPE_BUF: whole in one write, as a rule
        while sent < len(data):
            sent += os.write(wfd, data[sent:])

    def send(seq, kind, code=0, payload=()):
        write(P.encode(seq, kind, code, payload))

    current = [0]  # the sequence number of the request being answered

    def send_text(kind, fields):
        for frame in P.encode_text(current[0], kind, fields):
            write(frame)

    if len(argv) > 7:  # confine this process before any student code
        try:
            _confine(argv[7])
        except OSError:
            traceback.print_exc()
            send(0, P.ERROR, P.ERR_CONFINE)
            return 1
    _refuse_programs()

    controller, failure = _import(controller_spec, P.MODULE_CONTROLLER, send_text)
    trajectory = nanoplus = None
    if failure is None and trajectory_spec != "-":
        trajectory, failure = _import(trajectory_spec, P.MODULE_TRAJECTORY, send_text)
    if failure is None and nanoplus_spec != "-":
        nanoplus, failure = _import(nanoplus_spec, P.MODULE_NANOPLUS, send_text)
    if failure is not None:
        send(0, P.ERROR, *failure)
        return 0
    if flightsim:
        return _serve_flightsim(rfd, controller, trajectory, send, send_text, current)
    params = api.make_params(_read_params(rfd))
    if nanoplus is not None:
        params, failure = _merge_nanoplus(nanoplus, params, send_text)
        if failure is not None:
            send(0, P.ERROR, *failure)
            return 0
    send(0, P.READY)

    exit_status = [0]
    for seq, kind, req in _requests(rfd, send, current, exit_status):
        t = req[P.T_TIME]
        if kind == P.SAMPLE or (kind == P.TICK and not req[P.T_HAS_DESIRED]):
            try:
                ret = trajectory(t, api.QN)
            except Exception as exc:  # noqa: BLE001 - any student exception is a verdict
                traceback.print_exc()
                send_text(P.TEXT_EXCEPTION, _exception_text(exc, SUBMISSION[0]))
                send(seq, P.ERROR, *_trajectory_error(*_error_for(exc)))
                continue
            try:
                desired = api.desired_from_student(ret)
            except api.StudentOutputError as err:
                print(f"trajectory: {err}", file=sys.stderr)
                send(seq, P.ERROR, *_trajectory_error(*_output_error(err)))
                continue
            if kind == P.SAMPLE:
                send(seq, P.REPLY, 0, desired)
                continue
        else:
            desired = req[P.T_DESIRED:P.T_DESIRED + P.DESIRED_SIZE]
        state = req[P.T_STATE:P.T_STATE + P.STATE_SIZE]
        euler = req[P.T_EULER:P.T_EULER + P.EULER_SIZE]
        qd = api.make_qd(t, state, euler, desired)
        try:
            ret = controller(qd, t, api.QN, params)
        except Exception as exc:  # noqa: BLE001
            traceback.print_exc()
            send_text(P.TEXT_EXCEPTION, _exception_text(exc, SUBMISSION[0]))
            send(seq, P.ERROR, *_error_for(exc, P.MODULE_CONTROLLER))
            continue
        try:
            F, M = api.command_from_student(ret)
        except api.StudentOutputError as err:
            print(f"controller: {err}", file=sys.stderr)
            code, payload = _output_error(err)
            payload[P.E_MODULE] = P.MODULE_CONTROLLER
            send(seq, P.ERROR, code, payload)
            continue
        send(seq, P.REPLY, 0, [F, *M, *desired])
    return exit_status[0]


def _serve_flightsim(rfd, controller_class, trajectory_class, send, send_text, current):
    """The flightsim form's start-up and loop: the classes built once, update() per request.

    After PARAMS come the waypoints (POINTS frames) when the trajectory is the student's.
    SE3Control(quad_params) and WaypointTraj(points) are built before READY; a failure there
    is ERR_SETUP with the class's module. Each TICK calls WaypointTraj.update(t) (unless the
    grader sent the desired state) and SE3Control.update(t, state, flat_output), and replies
    with the four commanded rotor speeds in F and M's place, then the desired state.
    """
    import flightsim_api as fs  # a sibling file, imported before the submission joined sys.path
    import numpy as np
    raw = _read_params(rfd)
    points = _read_points(rfd) if trajectory_class is not None else None
    if trajectory_class is not None and points is None:
        send(0, P.ERROR, P.ERR_BAD_REQUEST)
        return 1
    controller, failure = _build(controller_class, fs.quad_params(raw), P.MODULE_CONTROLLER, send_text)
    trajectory = None
    if failure is None and trajectory_class is not None:
        trajectory, failure = _build(trajectory_class, np.array(points, dtype=float), P.MODULE_TRAJECTORY, send_text)
    if failure is not None:
        send(0, P.ERROR, *failure)
        return 0
    send(0, P.READY)
    exit_status = [0]
    for seq, kind, req in _requests(rfd, send, current, exit_status):
        t = req[P.T_TIME]
        if kind == P.SAMPLE or not req[P.T_HAS_DESIRED]:
            try:
                ret = trajectory.update(t)
            except Exception as exc:  # noqa: BLE001 - any student exception is a verdict
                traceback.print_exc()
                send_text(P.TEXT_EXCEPTION, _exception_text(exc, SUBMISSION[0]))
                send(seq, P.ERROR, *_trajectory_error(*_error_for(exc)))
                continue
            try:
                desired, flat = fs.flat_from(ret)
            except fs.FlightsimOutputError as err:
                print(f"WaypointTraj.update: {err}", file=sys.stderr)
                send(seq, P.ERROR, *_flightsim_output_error(err, P.MODULE_TRAJECTORY))
                continue
            if kind == P.SAMPLE:
                send(seq, P.REPLY, 0, desired)
                continue
        else:
            desired = list(req[P.T_DESIRED:P.T_DESIRED + P.DESIRED_SIZE])
            flat = fs.flat_from_desired(desired)
        state = fs.state_dict(req[P.T_STATE:P.T_STATE + P.STATE_SIZE])
        try:
            ret = controller.update(t, state, flat)
        except Exception as exc:  # noqa: BLE001
            traceback.print_exc()
            send_text(P.TEXT_EXCEPTION, _exception_text(exc, SUBMISSION[0]))
            send(seq, P.ERROR, *_error_for(exc, P.MODULE_CONTROLLER))
            continue
        try:
            speeds = fs.motor_speeds_from(ret)
        except fs.FlightsimOutputError as err:
            print(f"SE3Control.update: {err}", file=sys.stderr)
            send(seq, P.ERROR, *_flightsim_output_error(err, P.MODULE_CONTROLLER))
            continue
        send(seq, P.REPLY, 0, [*speeds, *desired])
    return exit_status[0]


def _requests(rfd, send, current, exit_status):
    """Each TICK and SAMPLE request as (seq, kind, payload), until the grader says BYE or
    closes its end; any other kind is answered ERR_BAD_REQUEST, and a frame that is not one
    ends the child with exit_status[0] = 1. current[0]: the request being answered."""
    seq = 0
    while True:
        data = _read_exact(rfd, P.FRAME_BYTES)
        if not data:
            return
        try:
            seq, kind, _code, req = P.decode(data)
        except P.FrameError:
            send(seq + 1, P.ERROR, P.ERR_BAD_REQUEST)
            exit_status[0] = 1
            return
        current[0] = seq
        if kind == P.BYE:
            return
        if kind not in (P.TICK, P.SAMPLE):
            send(seq, P.ERROR, P.ERR_BAD_REQUEST)
            continue
        yield seq, kind, req


def _build(cls, argument, module_index, send_text):
    """(cls(argument), None), or (None, (code, payload)) when the constructor fails."""
    try:
        return cls(argument), None
    except BaseException as exc:  # noqa: BLE001 - SystemExit in __init__ is its failure too
        traceback.print_exc()
        send_text(P.TEXT_EXCEPTION, _exception_text(exc, SUBMISSION[0]))
        code, payload = _error_for(exc, module_index)
        return None, (P.ERR_MEMORY if code == P.ERR_MEMORY else P.ERR_SETUP, payload)


_FLIGHTSIM_PROBLEMS = {"not_dict": P.P_NOT_DICT, "missing": P.P_MISSING_KEY, "shape": P.P_WRONG_SIZE,
                       "not_numbers": P.P_NOT_NUMBERS}


def _flightsim_output_error(err, module_index):
    """(code, payload) for a FlightsimOutputError: the key by its field number, what is wrong."""
    payload = [0.0] * 6
    payload[P.E_EXC], payload[P.E_LINE], payload[P.E_MODULE] = -1, -1, module_index
    payload[P.E_FIELD] = P.FLIGHTSIM_FIELDS.get(err.key, 0)
    if err.non_finite:
        payload[P.E_VALUE] = err.value
        return P.ERR_NON_FINITE, payload
    payload[P.E_PROBLEM] = _FLIGHTSIM_PROBLEMS.get(err.problem, P.P_NOT_NUMBERS)
    payload[P.E_VALUE] = err.value if err.problem == "shape" else 0.0
    return P.ERR_INVALID_OUTPUT, payload


def _read_points(rfd):
    """The waypoints of the POINTS frames that follow PARAMS: a list of [x, y, z], or None."""
    rows, total = [], None
    while total is None or len(rows) < total:
        data = _read_exact(rfd, P.FRAME_BYTES)
        try:
            _seq, kind, _code, values = P.decode(data)
            if kind != P.POINTS:
                return None
            n, first, part = P.points_part(values)
        except P.FrameError:
            return None
        if (total is not None and n != total) or first != len(rows):
            return None
        total = n
        rows.extend(part)
    return rows


def _merge_nanoplus(nanoplus, params, send_text):
    """params with the extra fields of the student's nanoplus() (their gains), and
    (code, payload) when it fails; each physical field it sets differently goes to
    the grader as a TEXT_PARAM record (the grader's value is kept)."""
    try:
        extra = nanoplus()
    except BaseException as exc:  # noqa: BLE001 - SystemExit in nanoplus() is its failure too
        traceback.print_exc()
        send_text(P.TEXT_EXCEPTION, _exception_text(exc, SUBMISSION[0]))
        code, payload = _error_for(exc, P.MODULE_NANOPLUS)
        return params, (P.ERR_MEMORY if code == P.ERR_MEMORY else P.ERR_SETUP, payload)
    try:
        merged, differing = api.merge_student_params(params, extra)
    except api.StudentOutputError as err:
        print(f"nanoplus: {err}", file=sys.stderr)
        payload = [0.0] * 6
        payload[P.E_EXC], payload[P.E_LINE], payload[P.E_MODULE] = -1, -1, P.MODULE_NANOPLUS
        payload[P.E_PROBLEM] = P.P_NOT_DICT
        return params, (P.ERR_SETUP, payload)
    for name, value in differing:
        send_text(P.TEXT_PARAM, [name, value])
    return merged, None


def _confine(spec_text):
    confine.apply_spec(json.loads(spec_text))  # written by the grader


# The calls through which Python forks or runs a program. The filter refuses them in every
# layer set (a bare EPERM); these stand-ins say why, in the student's traceback, and give
# the same answer where no filter holds (a student's own weak run).
_PROGRAM_CALLS = ("fork", "forkpty", "execv", "execve", "posix_spawn", "posix_spawnp", "system")
NOT_AVAILABLE = "is not available to submissions: a submission is one process and starts no program (threads are fine)"


def _refuse_programs():
    import _posixsubprocess  # subprocess.Popen and multiprocessing's spawn go through it

    def refusing(name):
        def refused(*_args, **_kwargs):
            raise PermissionError(errno.EPERM, f"{name} {NOT_AVAILABLE}")
        return refused

    for name in _PROGRAM_CALLS:
        if hasattr(os, name):
            setattr(os, name, refusing(f"os.{name}"))
    _posixsubprocess.fork_exec = refusing("starting a program (subprocess)")


def _trajectory_error(code, payload):
    payload[P.E_MODULE] = P.MODULE_TRAJECTORY
    return code, payload


def _read_params(rfd):
    """The vehicle parameters: the first frame after start-up, PARAM_KEYS in order."""
    data = _read_exact(rfd, P.FRAME_BYTES)
    _seq, kind, _code, values = P.decode(data)
    if kind != P.PARAMS:
        raise P.FrameError("the first request is not the vehicle parameters")
    return P.params_from_values(values)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
