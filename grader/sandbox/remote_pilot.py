"""RemotePilot: the Pilot seam of ``reference.pilot`` answered by the sandboxed child.

One round trip per control tick. Every failure of the student's code becomes a
``PilotFault`` whose sentence is written here, from numbers in the child's frames
and from what the parent itself observed (times, exit codes, signals).
"""
from __future__ import annotations

import math

import numpy as np

from reference.pilot import PilotFault

from . import matlab_words as M
from . import protocol as P
from . import student_words as W
from .child import Child, ChildEvent


def _when(t: float) -> str:
    return "the stop request (t = inf)" if math.isinf(t) else f"t = {t:.3f} s"


def split_spec(spec: str | None, default_function: str | None = None) -> tuple:
    """(module, function) from "module:function" or "module" (function = default or module)."""
    if spec is None:
        return None, None
    module, _, function = spec.partition(":")
    return module, function or default_function or module


class RemotePilot:
    """A pilot whose controller (and trajectory) run in a sandboxed child.

    Inputs:
        child: a started Child
        controller: "module:function" of the controller (e.g. "controller:controller";
            a bare module name means its function controller)
        trajectory: "module:function" of the student's trajectory ("circle:circle",
            "trajectories:diamond"; a bare name is both), or None when the grader
            gives the desired state each tick
        nanoplus: "module:function" of the student's nanoplus(), or None
        language: "python", or "matlab" (an Octave child: its sentences are written
            the way Matlab reports errors, see matlab_words)
    After start-up, ``param_notes()`` lists the physical parameters the student's
    nanoplus set differently; ``notes()`` the other notes the child sent, at start-up
    or with any reply since (an Octave child's graphics calls, say).
    """

    MAX_NOTES = 32  # note records kept from one run (each kind and name once)

    def __init__(self, child: Child, controller: str, trajectory: str | None,
                 nanoplus: str | None = None, *, language: str = "python", form: str | None = None):
        self.child = child
        self.limits = child.limits
        self.controller_module, self.controller_name = split_spec(controller, "controller")
        self.trajectory_module, self.trajectory_name = split_spec(trajectory)
        # the flightsim form: classes, whose update() the sentences name, and rotor speeds as commands
        self.flightsim = form == "flightsim"
        self.commands = "rotor_speeds" if self.flightsim else "wrench"
        if self.flightsim:
            self.controller_class, self.controller_name = self.controller_name, f"{self.controller_name}.update"
            if self.trajectory_name is not None:
                self.trajectory_class, self.trajectory_name = self.trajectory_name, f"{self.trajectory_name}.update"
        self.nanoplus_module, self.nanoplus_name = split_spec(nanoplus, "nanoplus")
        self.matlab = language == "matlab"
        self.suffix = ".m" if self.matlab else ".py"
        self.owns_trajectory = trajectory is not None
        self._both = f"{self.trajectory_name} and {self.controller_name}"  # a tick that runs both
        self._ready = False
        self._start_texts: list = []
        self._note_texts: list = []  # TEXT_NOTE records sent with replies after start-up
        self.fault: PilotFault | None = None

    # -- faults -------------------------------------------------------------------------
    def _fail(self, status: str, message: str, stopped_by: str, stop: bool = True):
        """Record the fault, stop the child when it cannot go on, raise PilotFault."""
        if stop:
            self.child.stop(stopped_by)
        else:
            self.child.drain_ready_output()
        self.child.record.stopped_by = stopped_by
        self.fault = PilotFault(status, message, self.child.stderr.text)
        raise self.fault

    def _event(self, event: ChildEvent, during: str, deadline_s: float, t: float | None):
        when = "" if t is None else f" at {_when(t)}"
        if event.kind == "output_limit":
            hint = ("a line without a semicolon prints its value on every call: end such lines with ;"
                    if self.matlab else "printing on every call adds up: remove the prints, or print less often")
            self._fail("output_limit",
                       f"your code printed more than the limit of {_size(self.limits.output_bytes)} "
                       f"during {during}{when} ({hint})", "output_limit")
        if event.kind == "scratch_limit":
            self._fail("output_limit",
                       f"the child filled its scratch past the limit of {self.limits.scratch_mb} MiB "
                       f"({event.detail}) during {during}{when}", "output_limit")
        if event.kind == "deadline":
            if self.child.alive() and _past_run_deadline(self.child):
                self._fail("timeout", f"the run exceeded its wall-time limit of "
                           f"{self.limits.run_wall_s:g} s during {during}{when}", "deadline")
            took = (f"took {event.elapsed:.3f} s" if event.elapsed is not None
                    else f"took more than {deadline_s + self.limits.overrun_grace_s:.3f} s")
            self._fail("timeout", f"{during} {took}{when} (deadline {deadline_s:.3f} s)", "deadline")
        # eof: the child's end of the protocol is gone; tell death apart from a closed descriptor
        status = self.child.exit_status(wait_s=0.5)
        if status is None:
            self._fail("crashed", f"the child closed the protocol descriptor during {during}{when}",
                       "protocol")
        code, sig = status
        child = "the Octave child" if self.matlab else "the child"
        if sig == "SIGXCPU" or (sig == "SIGKILL" and self._cpu_exhausted()):
            self._fail("cpu_limit", f"the child used more than its CPU-time limit of "
                       f"{self.limits.cpu_s:g} s during {during}{when}", "cpu_limit")
        if sig == "SIGXFSZ":
            self._fail("output_limit", f"the child wrote a file past the limit of "
                       f"{self.limits.file_size_mb} MiB during {during}{when}", "output_limit")
        if sig == "SIGKILL" and {"seccomp", "container_seccomp"} & set(self.child.launch.layers):
            self._fail("ungradable", self._killed_by_another(during, when), "grader")
        how = f"was killed by signal {sig}" if sig else f"exited with code {code}"
        self._fail("crashed", f"{child} {how} during {during}{when}", "crashed")

    def _killed_by_another(self, during: str, when: str) -> str:
        """Why a SIGKILL that neither the grader nor the child sent (the filter refuses a
        child's SIGKILL of itself) ended the run: the kernel's out-of-memory killer, or
        another process of the slot uid's (policy.py, "Two graders on one host")."""
        rec = self.child.stop("grader")
        if self.child.oom_kills_since_start():
            why = (f"the kernel's out-of-memory killer: the machine ran out of memory (the child's peak was "
                   f"{rec['max_rss_mb']:.0f} MiB, within its limit of {self.limits.memory_mb} MiB)")
        else:
            uid = f" {rec['uid']}" if rec.get("uid") is not None else ""
            why = (f"another process: another grader on this host that shares the slot uid{uid} (containers "
                   "without user-namespace remapping share uids, not each other's locks), or an administrator")
        return (f"the child was ended by a SIGKILL that neither the grader nor the child sent, during {during}"
                f"{when}; it came from {why}; not the student's doing")

    def _cpu_exhausted(self) -> bool:
        used = self.child.cpu_at_most()  # before stop(): the last call's time counts to now
        rec = self.child.stop("crashed")
        return max(rec["cpu_s"], used) >= self.limits.cpu_s - 0.5

    def _exception(self, values) -> str:
        """The exception's words: its class from the numbers, its text, file and line from
        the TEXT record that came with them (checked and capped; see student_words)."""
        exc_index = int(values[P.E_EXC]) if math.isfinite(values[P.E_EXC]) else -1
        exc = (P.EXCEPTION_NAMES[exc_index] if 0 <= exc_index < len(P.EXCEPTION_NAMES)
               else "an exception of its own class")
        return W.exception_words(W.exception_record(self.child.texts), exc)

    def _error(self, code: int, values, fn: str, t: float | None):
        """The sentence for an ERROR frame: the verdict from its numbers alone."""
        when = "" if t is None else f" at {_when(t)}"
        if code == P.ERR_EXCEPTION:
            if self.matlab:
                self._fail("runtime_error", M.error_sentence(W.exception_record(self.child.texts), fn, t),
                           "student_error", stop=False)
            self._fail("runtime_error", f"{fn} raised {self._exception(values)}{when}",
                       "student_error", stop=False)
        if code == P.ERR_MEMORY:
            record = W.exception_record(self.child.texts) if self.matlab else None
            said = M.error_sentence(record, fn, t) if record else f"{fn} ran out of memory{when}"
            self._fail("memory_limit", f"{said} (limit {self.limits.memory_mb} MiB of address space)",
                       "memory_limit")
        if code == P.ERR_OUTPUT_LIMIT:
            self._fail("output_limit", f"{fn} wrote a file past the limit of "
                       f"{self.limits.file_size_mb} MiB (or filled the {self.limits.scratch_mb} MiB "
                       f"scratch){when}", "output_limit")
        field = int(values[P.E_FIELD]) if math.isfinite(values[P.E_FIELD]) else -1
        name = P.FIELD_NAMES.get(field, "value")
        is_controller = fn == self.controller_name
        if self.flightsim and code in (P.ERR_NON_FINITE, P.ERR_INVALID_OUTPUT):
            self._flightsim_output(code, values, fn, name, is_controller, t)
        if code == P.ERR_NON_FINITE:
            value = values[P.E_VALUE]
            shown = "nan" if math.isnan(value) else ("inf" if value > 0 else "-inf")
            if self.matlab:  # Matlab's spelling, and its sentence's shape
                shown = {"nan": "NaN", "inf": "Inf", "-inf": "-Inf"}[shown]
                when = M.when(t)
            self._fail("nan_command" if is_controller else "invalid_output",
                       f"{fn} returned {name} containing {shown}{when}", "student_error", stop=False)
        if code == P.ERR_INVALID_OUTPUT and self.matlab:
            self._fail("invalid_output", M.output_sentence(fn, values, t), "student_error", stop=False)
        if code == P.ERR_INVALID_OUTPUT:
            problem = int(values[P.E_PROBLEM]) if math.isfinite(values[P.E_PROBLEM]) else 0
            if problem == P.P_NOT_TUPLE:
                what = "a value that is not (F, M) or (F, M, trpy, drpy)"
            elif problem == P.P_NOT_DICT:
                what = "a value that is not a dict with pos, vel, acc, yaw, yawdot"
            elif problem == P.P_MISSING_KEY:
                what = "a dict without one of pos, vel, acc"
            elif problem == P.P_WRONG_SIZE and field in P.FIELD_SIZES:
                what = f"{name} of the wrong shape (expected {P.FIELD_SIZES[field]} numbers)"
            elif field in P.FIELD_SIZES:
                what = f"{name} that is not {P.FIELD_SIZES[field]} number(s)"
            else:
                what = "an unusable value"
            self._fail("invalid_output", f"{fn} returned {what}{when}", "student_error", stop=False)
        self._protocol(f"an error frame with an unknown code {code}", fn, t)

    def _flightsim_output(self, code: int, values, fn: str, key: str, is_controller: bool, t: float | None):
        """The sentence of an unusable update() return, naming the key (reference.flightsim_api)."""
        from reference.flightsim_api import returned_words
        when = "" if t is None else f" at {_when(t)}"
        role = "controller" if is_controller else "trajectory"
        if code == P.ERR_NON_FINITE:
            words = returned_words(role, key, "non_finite", values[P.E_VALUE])
            self._fail("nan_command" if is_controller else "invalid_output", f"{fn} {words}{when}",
                       "student_error", stop=False)
        problem = int(values[P.E_PROBLEM]) if math.isfinite(values[P.E_PROBLEM]) else 0
        kind = {P.P_NOT_DICT: "not_dict", P.P_MISSING_KEY: "missing", P.P_WRONG_SIZE: "shape"}.get(problem,
                                                                                                  "not_numbers")
        if kind != "not_dict" and key not in P.FLIGHTSIM_FIELDS:
            kind = "not_dict"  # a field number no key has: the parent's own words, never the child's
        self._fail("invalid_output", f"{fn} {returned_words(role, key, kind, values[P.E_VALUE])}{when}",
                   "student_error", stop=False)

    def _protocol(self, what: str, during: str, t: float | None):
        when = "" if t is None else f" at {_when(t)}"
        self._fail("crashed", f"the child broke the protocol: {what} during {during}{when}",
                   "protocol")

    # -- start-up -----------------------------------------------------------------------
    def _ensure_ready(self) -> None:
        if self.fault is not None:
            raise self.fault
        if self._ready:
            return
        during = "the import of the submission"
        try:
            kind, code, values = self.child.wait_ready()
        except ChildEvent as event:
            if event.kind == "deadline":
                self._fail("timeout", f"importing the submission took more than "
                           f"{self.limits.import_s:g} s (limit {self.limits.import_s:g} s)", "deadline")
            self._event(event, during, self.limits.import_s, None)
        except (P.FrameError, ValueError) as err:
            self._protocol(str(err), during, None)
        if kind not in (P.READY, P.ERROR):
            self._protocol(f"a {P.KIND_NAMES.get(kind, 'unknown')} frame instead of ready", during, None)
        if kind == P.ERROR and code == P.ERR_CONFINE:
            self._fail("ungradable", "the sandbox could not confine the child (Landlock or seccomp "
                       "failed at start-up); not the student's fault", "grader")
        if kind == P.ERROR:
            self._start_error(code, values)
        self._start_texts = list(self.child.texts)
        self._ready = True

    def _start_error(self, code: int, values) -> None:
        """The sentence for an ERROR frame at start-up (import, nanoplus)."""
        module_index = values[P.E_MODULE]
        if module_index == P.MODULE_NANOPLUS and self.nanoplus_module is not None:
            module, fn = self.nanoplus_module, self.nanoplus_name
        elif module_index == P.MODULE_TRAJECTORY and self.trajectory_name is not None:
            module, fn = self.trajectory_module, self.trajectory_name
        else:
            module, fn = self.controller_module, self.controller_name
        if self.flightsim:
            self._flightsim_start_error(code, values, module, fn, module_index)
        if code == P.ERR_MISSING_FUNCTION:
            if self.matlab:
                self._fail("missing_function", f"Octave found no function file {module}.m: it must start "
                           f"with a function line", "student_error")
            self._fail("missing_function", f"{module}{self.suffix} has no function {fn}()", "student_error")
        record = W.exception_record(self.child.texts)
        if code == P.ERR_MEMORY:
            said = M.error_sentence(record, fn, None) if self.matlab and record else f"import of {module} ran out of memory"
            self._fail("memory_limit", f"{said} (limit {self.limits.memory_mb} MiB of address space)",
                       "memory_limit")
        if self.matlab:
            self._matlab_start_error(code, values, module, fn, record)
        if code == P.ERR_IMPORT:
            if record is None:  # the numbers alone: class and line
                line = values[P.E_LINE]
                at = f" at line {int(line)}" if 0 < line < 1e7 else ""
                words = self._exception(values) + at
            else:
                words = self._exception(values)
            self._fail("import_error", f"import of {module} failed: {words}", "student_error")
        if code == P.ERR_SETUP and module_index == P.MODULE_NANOPLUS and self.nanoplus_module:
            problem = values[P.E_PROBLEM]
            if problem == P.P_NOT_DICT:
                self._fail("invalid_output", f"{fn}() in {module}{self.suffix} returned a value that "
                           "is not a dict of parameters (fields such as gains)", "student_error")
            self._fail("runtime_error", f"{fn} raised {self._exception(values)} at start-up, "
                       "before the first tick", "student_error")
        self._protocol(f"an error frame with an unknown code {code}", "the import of the submission", None)

    def _flightsim_start_error(self, code: int, values, module: str, fn: str, module_index) -> None:
        """The start-up sentences of the flightsim form: a missing class, an __init__ that failed."""
        cls = fn.rsplit(".", 1)[0]
        if code == P.ERR_MISSING_FUNCTION:
            self._fail("missing_function", f"{module}.py has no class {cls}", "student_error")
        if code == P.ERR_SETUP:
            argument = "points" if module_index == P.MODULE_TRAJECTORY else "quad_params"
            self._fail("runtime_error", f"{cls}.__init__ raised {self._exception(values)} at start-up, when "
                       f"built as {cls}({argument}), before the first tick", "student_error")

    def _matlab_start_error(self, code: int, values, module: str, fn: str, record) -> None:
        """The start-up sentences of an Octave child: Octave could not read a file, or
        nanoplus failed."""
        if code == P.ERR_IMPORT:
            said = M.error_sentence(record, fn, None)
            self._fail("import_error", f"{said} (Octave cannot run {module}.m until this is fixed)",
                       "student_error")
        if code == P.ERR_SETUP and values[P.E_MODULE] == P.MODULE_NANOPLUS and self.nanoplus_module:
            if values[P.E_PROBLEM] == P.P_NOT_DICT:
                self._fail("invalid_output", M.nanoplus_output_sentence(fn, module, values), "student_error")
            self._fail("runtime_error", M.error_sentence(record, fn, None) + ", at start-up, before the first tick",
                       "student_error")

    def param_notes(self) -> list:
        """(name, value text) of each physical parameter the student's nanoplus set
        differently; [] before a successful start-up."""
        known = {key for key, _ in P.PARAM_LAYOUT} | {"grav"}
        return W.param_records(self._start_texts, known)

    def notes(self, known: set) -> list:
        """(kind, words) of the child's notes whose kind is in known (each once)."""
        return W.note_records(self._start_texts + self._note_texts, known)

    def _keep_notes(self) -> None:
        for record in self.child.texts:
            if record[0] == P.TEXT_NOTE and len(self._note_texts) < self.MAX_NOTES \
                    and record not in self._note_texts:
                self._note_texts.append(record)

    # -- the Pilot seam -----------------------------------------------------------------
    def _request(self, kind: int, payload, fn: str, deadline_s: float, t: float,
                 label: str | None = None):
        """The reply's payload; fn names the function for errors, label the call for events."""
        try:
            rkind, code, values, _ = self.child.call(kind, payload, deadline_s)
        except ChildEvent as event:
            self._event(event, f"the {label or fn} call", deadline_s, t)
        except (P.FrameError, ValueError) as err:
            self._protocol(str(err), f"the {label or fn} call", t)
        if self.child.texts:
            self._keep_notes()
        if rkind == P.REPLY:
            return values
        during = f"the {label or fn} call"
        if rkind == P.ERROR:
            module = values[P.E_MODULE]
            self._error(code, values, self.trajectory_name if module == P.MODULE_TRAJECTORY
                        and self.trajectory_name else fn, t)
        if rkind != P.REPLY:
            self._protocol(f"a {P.KIND_NAMES.get(rkind, 'unknown')} frame instead of a reply",
                           during, t)
        return values

    def _nan_command(self, command, t: float) -> None:
        """nan_command for a NaN or Inf in (F, M) as the Octave child sent it: the child's
        loop saves the check (an Octave expression costs microseconds), the verdict is the
        same one its own check would give."""
        for i, value in enumerate(command):
            if not math.isfinite(value):
                shown = "NaN" if math.isnan(value) else ("Inf" if value > 0 else "-Inf")
                name = P.FIELD_NAMES[1 if i == 0 else 2]
                self._fail("nan_command", f"{self.controller_name} returned {name} containing {shown}{M.when(t)}",
                           "student_error", stop=False)

    def _checked(self, values, start: int, n: int, fn: str, t: float) -> tuple:
        out = values[start:start + n]
        if not all(map(math.isfinite, out)):
            self._protocol("a reply with non-finite values", f"the {fn} call", t)
        return out

    def sample(self, times) -> np.ndarray:
        """The student's trajectory at each time; (K, 11): pos m, vel m/s, acc m/s^2, yaw rad, yawdot rad/s."""
        self._ensure_ready()
        if not self.owns_trajectory:
            raise RuntimeError("sample() needs a pilot that owns its trajectory")
        fn = self.trajectory_name
        rows = []
        for t in times:
            t = float(t)
            values = self._request(P.SAMPLE, [t], fn, self.limits.trajectory_call_s, t)
            rows.append(self._checked(values, 0, P.DESIRED_SIZE, fn, t))
        return np.array(rows, dtype=float).reshape(-1, P.DESIRED_SIZE)

    def endpoints(self):
        """The desired state (11,) at t = 0 and at t = inf."""
        both = self.sample([0.0, math.inf])
        return both[0], both[1]

    def tick(self, t, state, euler, desired):
        """(F N, M (3,) N m, desired (11,)) for time t (s), state (13,), euler (3,) rad.

        M and desired come as sequences of floats (the loop reads them as floats: arrays
        built only to be taken apart again would cost more than the rest of the tick)."""
        if not self._ready:
            self._ensure_ready()
        t = float(t)
        if len(state) != P.STATE_SIZE or len(euler) != P.EULER_SIZE:
            raise ValueError(f"tick needs state (13,) and euler (3,), got {len(state)} and {len(euler)}")
        if desired is None:
            p = [t, 0.0, *state, *euler]
            deadline = self.limits.controller_call_s + self.limits.trajectory_call_s
        else:
            given = desired.tolist() if hasattr(desired, "tolist") else desired
            if len(given) != P.DESIRED_SIZE:
                raise ValueError(f"tick needs desired (11,), got {len(given)} values")
            p = [t, 1.0, *state, *euler, *given]
            deadline = self.limits.controller_call_s
        label = self.controller_name if desired is not None else self._both
        values = self._request(P.TICK, p, self.controller_name, deadline, t, label)
        if self.matlab:  # the Octave child leaves NaN and Inf in F and M to this check
            self._nan_command(values[0:4], t)
        command = self._checked(values, 0, 4, self.controller_name, t)
        if desired is None:
            given = self._checked(values, P.R_DESIRED, P.DESIRED_SIZE, self.trajectory_name, t)
        if self.flightsim:  # the four rotor speeds, rad/s, in F's place (the loop clips them)
            return list(command), None, given
        return command[0], command[1:4], given

    def close(self) -> None:
        if not self.child.stopped:
            self.child.stop(self.child.record.stopped_by if self.fault else "finished")


def _past_run_deadline(child: Child) -> bool:
    import time
    return time.monotonic() >= child.run_deadline - 1e-3


def _size(n: int) -> str:
    return f"{n / (1 << 20):g} MiB" if n >= 1 << 20 else f"{n / 1024:g} KiB"
