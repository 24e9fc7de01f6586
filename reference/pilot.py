"""The seam between the simulator loop and whatever computes the commands.

The loop (``reference.loop.fly``) owns the vehicle state and integrates it. Once
per control tick it asks a *pilot* for a command: one call, one round trip when
the pilot is a sandboxed child process (``grader.sandbox``), a plain function
call when it is the in-process ``LocalPilot`` below.

A pilot has:
    owns_trajectory: bool
        True when the desired state comes from the pilot's own trajectory
        module (the student's circle or diamond); False when the grader supplies
        it (a reference trajectory) and passes it in each tick.
    endpoints() -> (start (11,), stop (11,))
        The pilot's desired state at t = 0 and at t = inf; asked once, before
        the first tick, only when owns_trajectory.
    tick(t, state, euler, desired) -> (F, M, desired)
        t, s; state (13,) and euler (3,) as in ``reference.student_api``;
        desired (11,) or None when owns_trajectory. Returns the total thrust F
        (N), the body moment M (N m, (3,)) and the desired state (11,) that the
        command was computed for.
    sample(times) -> (K, 11)
        The pilot's trajectory at each time (s), for checking its geometry;
        only when owns_trajectory.
    close()
        Release whatever the pilot holds. Safe to call more than once.

A pilot that cannot produce a usable command raises ``PilotFault`` with a status
from the verdict vocabulary (``grader.verdicts``) and a sentence that already
names the function, the simulated time and the offending value.
"""
from __future__ import annotations

import math
import os
import traceback

import numpy as np

from .student_api import (DESIRED_SIZE, QN, StudentOutputError, command_from_student,
                          desired_from_student, innermost_frame, make_params, make_qd,
                          merge_student_params)


class PilotFault(Exception):
    """A pilot could not give a command. ``status`` is a verdict word, ``message`` a sentence."""

    def __init__(self, status: str, message: str, detail: str = ""):
        super().__init__(message)
        self.status = status
        self.message = message
        self.detail = detail  # e.g. a traceback, shown to the student as their output


def _when(t: float) -> str:
    return "the stop request (t = inf)" if math.isinf(t) else f"t = {t:.3f} s"


def exception_words(exc: BaseException, root: str | None) -> str:
    """'TypeError: its text (controller.py line 29)': the innermost frame under root
    (the submission directory), or the innermost frame of all when root is None."""
    text = " ".join(str(exc).split())
    words = f"{type(exc).__name__}: {text}" if text else type(exc).__name__
    if len(words) > 240:
        words = words[:239] + "\u2026"
    where = innermost_frame(exc, root)
    return words + (f" ({where[0]} line {where[1]})" if where else "")


class LocalPilot:
    """Runs the student API functions in this process (tests, debugging, the answer key).

    Inputs:
        controller: controller(qd, t, qn, params) -> (F, M[, trpy, drpy])
        trajectory: trajectory(t, qn) -> desired-state dict, or None when the
            grader supplies the desired state each tick
        params: the dict of ``VehicleParams.student_params()``
        names: how messages name the two functions
        submission: the directory of the student's files, so a failure names the
            file and line in it (None: the innermost frame of all)
    """

    def __init__(self, controller, trajectory, params: dict, *,
                 controller_name: str = "controller", trajectory_name: str = "trajectory",
                 submission=None):
        self.controller = controller
        self.trajectory = trajectory
        self.owns_trajectory = trajectory is not None
        self.params = make_params(params)
        self.controller_name = controller_name
        self.trajectory_name = trajectory_name
        self.root = os.path.abspath(submission) if submission is not None else None

    def merge_nanoplus(self, nanoplus) -> list:
        """Add the extra fields of the student's nanoplus() to params; (name, value text)
        of each physical field it sets differently (the grader's value is kept).
        Raises PilotFault when nanoplus raises or returns something unusable."""
        try:
            extra = nanoplus()
        except Exception as exc:  # noqa: BLE001
            raise PilotFault("runtime_error", f"nanoplus raised {exception_words(exc, self.root)} "
                             "at start-up, before the first tick", traceback.format_exc()) from None
        try:
            self.params, differing = merge_student_params(self.params, extra)
        except StudentOutputError:
            raise PilotFault("invalid_output", "nanoplus() returned a value that is not a dict of "
                             "parameters (fields such as gains)") from None
        return differing

    def _desired(self, t: float) -> list:
        """The trajectory's desired state at t (s): the 11 floats of the desired layout."""
        try:
            ret = self.trajectory(t, QN)
        except Exception as exc:  # noqa: BLE001 - any student exception is a verdict
            raise PilotFault("runtime_error",
                             f"{self.trajectory_name} raised {exception_words(exc, self.root)} at {_when(t)}",
                             traceback.format_exc()) from None
        try:
            return desired_from_student(ret)
        except StudentOutputError as err:
            raise PilotFault("invalid_output", f"{self.trajectory_name} {err} at {_when(t)}") from None

    def sample(self, times) -> np.ndarray:
        """The trajectory's desired state at each of times (s); (K, 11). For spec checks."""
        return np.array([self._desired(float(t)) for t in times]).reshape(-1, DESIRED_SIZE)

    def endpoints(self):
        return np.array(self._desired(0.0)), np.array(self._desired(math.inf))

    def tick(self, t, state, euler, desired):
        if desired is None:
            desired = self._desired(t)
        qd = make_qd(t, state, euler, desired)
        try:
            ret = self.controller(qd, t, QN, self.params)
        except Exception as exc:  # noqa: BLE001
            raise PilotFault("runtime_error",
                             f"{self.controller_name} raised {exception_words(exc, self.root)} at {_when(t)}",
                             traceback.format_exc()) from None
        try:
            F, M = command_from_student(ret)
        except StudentOutputError as err:
            status = "nan_command" if err.non_finite else "invalid_output"
            raise PilotFault(status, f"{self.controller_name} {err} at {_when(t)}") from None
        # the loop reads these as floats: lists, not arrays built only to be taken apart again
        return F, M, desired

    def close(self):
        pass


class FlightsimPilot:
    """The flightsim form in this process (tests, the answer key): SE3Control and WaypointTraj objects.

    Inputs:
        controller_class: SE3Control, built once as controller_class(quad_params)
        trajectory_class: WaypointTraj, built once as trajectory_class(points), or None when
            the grader supplies the desired state each tick
        params: the dict of ``VehicleParams.student_params()`` (told as quad_params)
        points: (N, 3) waypoints, m, for trajectory_class
        submission: the directory of the student's files, so a failure names the file and line
    tick() returns the four commanded rotor speeds (rad/s) in F's place and None for M
    (``commands == "rotor_speeds"``: the loop clips and flies them).
    """

    commands = "rotor_speeds"

    def __init__(self, controller_class, trajectory_class, params: dict, points=None, *, submission=None):
        from . import flightsim_api as fs
        self._fs = fs
        self.root = os.path.abspath(submission) if submission is not None else None
        self.owns_trajectory = trajectory_class is not None
        self.controller_name = f"{getattr(controller_class, '__name__', fs.CONTROLLER_CLASS)}.update"
        self.trajectory_name = f"{getattr(trajectory_class, '__name__', fs.TRAJECTORY_CLASS)}.update"
        self.controller = self._build(controller_class, fs.quad_params(params))
        self.trajectory = None
        if trajectory_class is not None:
            self.trajectory = self._build(trajectory_class, np.array(points, dtype=float).reshape(-1, 3))

    def _build(self, cls, argument):
        name = getattr(cls, "__name__", "the class")
        try:
            return cls(argument)
        except Exception as exc:  # noqa: BLE001
            raise PilotFault("runtime_error", f"{name}.__init__ raised {exception_words(exc, self.root)} "
                             "at start-up, before the first tick", traceback.format_exc()) from None

    def _flat(self, t: float) -> tuple:
        try:
            ret = self.trajectory.update(t)
        except Exception as exc:  # noqa: BLE001
            raise PilotFault("runtime_error", f"{self.trajectory_name} raised "
                             f"{exception_words(exc, self.root)} at {_when(t)}", traceback.format_exc()) from None
        try:
            return self._fs.flat_from(ret)
        except self._fs.FlightsimOutputError as err:
            raise PilotFault("invalid_output", f"{self.trajectory_name} {self._fs.error_words('trajectory', err)} at {_when(t)}") from None

    def sample(self, times) -> np.ndarray:
        return np.array([self._flat(float(t))[0] for t in times]).reshape(-1, DESIRED_SIZE)

    def endpoints(self):
        return np.array(self._flat(0.0)[0]), np.array(self._flat(math.inf)[0])

    def tick(self, t, state, euler, desired):
        if desired is None:
            desired, flat = self._flat(t)
        else:
            flat = self._fs.flat_from_desired(desired)
        try:
            ret = self.controller.update(t, self._fs.state_dict(state), flat)
        except Exception as exc:  # noqa: BLE001
            raise PilotFault("runtime_error", f"{self.controller_name} raised "
                             f"{exception_words(exc, self.root)} at {_when(t)}", traceback.format_exc()) from None
        try:
            speeds = self._fs.motor_speeds_from(ret)
        except self._fs.FlightsimOutputError as err:
            status = "nan_command" if err.non_finite else "invalid_output"
            raise PilotFault(status, f"{self.controller_name} {self._fs.error_words('controller', err)} at {_when(t)}") from None
        return speeds, None, desired

    def close(self):
        pass

