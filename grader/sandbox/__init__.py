"""The sandbox: student code in an isolated child process, one round trip per control tick.

    from grader.sandbox import Limits, Sandbox, SandboxUnavailable, probe_isolation

    with Sandbox(submission_dir, Limits(), isolation="strict", slot=0, cpu=0) as box:
        pilot = box.pilot(controller_module="controller", trajectory_module="circle",
                          params=params.student_params())
        result = reference.loop.fly(pilot, params, termination=...)
    box.record, box.stdout, box.stderr

See policy.py for what the child can and cannot do, protocol.py for the frames.
"""
from __future__ import annotations

import os
import tempfile
import warnings
from pathlib import Path

from . import protocol
from .child import Child
from .limits import Limits
from .policy import (PACKAGES, SandboxUnavailable, permissions_are_the_boundary, plan, probe_isolation, protect,
                     strict_possible)
from .remote_pilot import RemotePilot

CLASS_FORM = "class:"  # the bootstrap's CONTROLLER prefix for the flightsim form (bootstrap.CLASS_FORM)

__all__ = ["Limits", "Sandbox", "SandboxUnavailable", "permissions_are_the_boundary", "probe_isolation",
           "protect", "strict_possible", "RemotePilot"]


class Sandbox:
    """One scenario run's sandbox: at most one child, started by ``pilot()``.

    Inputs:
        submission_dir: the student's directory (bound read-only)
        limits: Limits
        isolation: "strict" raises SandboxUnavailable without filesystem and network
            isolation; "weak" then falls back to rlimits, clean env and a private cwd,
            with a warning, and the record says weakened = True
        slot: concurrent-run index; as root the child runs as uid 62000 + slot (or
            62000 + slot + 1000 k when another grader on the host holds that uid:
            record["uid"] says which)
        cpu: pin this process and the child to that CPU for the run (None: no pinning)

    The child is started with a pre-exec function (mount staging, rlimits, uid drop),
    which Python documents as unsafe in a process with other threads: run concurrent
    sandboxes from separate processes, one slot each, not from threads.
    """

    def __init__(self, submission_dir: Path, limits: Limits | None = None, *,
                 isolation: str = "strict", slot: int = 0, cpu: int | None = None):
        self.submission_dir = Path(submission_dir).resolve()
        if not self.submission_dir.is_dir():
            raise ValueError(f"submission directory {submission_dir} does not exist; "
                             "pass the directory holding controller.py (or controller.m)")
        if isolation not in ("strict", "weak"):
            raise ValueError(f"isolation must be 'strict' or 'weak', got {isolation!r}")
        if not (isinstance(slot, int) and 0 <= slot < 1000):
            raise ValueError(f"slot must be an integer in 0..999, got {slot!r}")
        self.limits = limits or Limits()
        self.isolation = isolation
        self.slot = slot
        self.cpu = cpu
        self.child: Child | None = None
        self._pilot: RemotePilot | None = None
        self._saved_affinity = None
        self.record: dict = {}
        self.stdout = ""
        self.stderr = ""

    def __enter__(self) -> "Sandbox":
        if self.cpu is not None:
            self._saved_affinity = os.sched_getaffinity(0)
            os.sched_setaffinity(0, {self.cpu})
        return self

    def pilot(self, controller_module: str = "controller", trajectory_module: str | None = None,
              *, params: dict, nanoplus_module: str | None = None, language: str = "python",
              form: str | None = None, points=None) -> RemotePilot:
        """Start the child and return its pilot. params: ``VehicleParams.student_params()``.

        Each module argument is "module" or "module:function" (a trajectory kept in
        another module of the submission: "trajectories:circle"); a bare controller
        module means its function controller, a bare trajectory module the function
        of its own name. nanoplus_module: the student's nanoplus(), whose extra
        fields (gains) join params, or None. language: "python", or "matlab" for
        .m files run by GNU Octave (a module is then a file, called by its name).
        form: "flightsim" for the class form (controller_module "se3_control:SE3Control",
        trajectory_module "waypoint_traj:WaypointTraj" or None; points, the (N, 3) waypoints
        its WaypointTraj is built with); None for the form of the language.

        Import failures are not raised here: they surface as PilotFault from the
        pilot's first endpoints(), sample() or tick(), as every student failure does.
        """
        if self.child is not None:
            raise RuntimeError("a Sandbox runs one child; open a new Sandbox per scenario run")
        specs = []
        for spec, default in ((controller_module, "controller"), (trajectory_module, None),
                              (nanoplus_module, "nanoplus")):
            if spec is None:
                specs.append("-")
                continue
            module, _, function = spec.partition(":")
            function = function or default or module
            if not (module.isidentifier() and function.isidentifier()):
                raise ValueError(f"module name {spec!r} is not a Python identifier (or module:function)")
            specs.append(f"{module}:{function}")
        flightsim = form == "flightsim"
        if flightsim and (language != "python" or nanoplus_module is not None):
            raise ValueError("the flightsim form is Python and has no nanoplus")
        extra = protocol.encode_points(points) if flightsim and specs[1] != "-" else []
        layers = probe_isolation()
        staging = Path(tempfile.mkdtemp(prefix="quadgrader-run-"))
        try:
            launch = plan(self.submission_dir, staging, self.limits, mode=self.isolation,
                          slot=self.slot, cpu=self.cpu, layers=layers, language=language,
                          packages=PACKAGES["flightsim" if flightsim else "python"])
        except BaseException:
            import shutil
            shutil.rmtree(staging, ignore_errors=True)
            raise
        if launch.weakened:
            warnings.warn("the sandbox is WEAK on this host (no filesystem or network isolation: "
                          + layers.get("bwrap_error", "bwrap unavailable") + ")", RuntimeWarning,
                          stacklevel=2)
        argv_specs = [CLASS_FORM + specs[0], *specs[1:]] if flightsim else specs
        self.child = Child(launch, argv_specs, protocol.params_to_values(params), extra)
        self._pilot = RemotePilot(self.child, specs[0], None if specs[1] == "-" else specs[1],
                                  None if specs[2] == "-" else specs[2], language=language,
                                  form="flightsim" if flightsim else None)
        return self._pilot

    def close(self) -> None:
        if self._pilot is not None:
            self._pilot.close()
        if self.child is not None:
            self.record = self.child.record.as_dict()
            self.stdout = self.child.stdout.text
            self.stderr = self.child.stderr.text
        if self._saved_affinity is not None:
            os.sched_setaffinity(0, self._saved_affinity)
            self._saved_affinity = None

    def __exit__(self, *exc) -> None:
        self.close()
