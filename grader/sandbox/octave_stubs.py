"""Stand-ins for Matlab calls that make no sense under the grader, or would stall it.

Written beside ``octave/bootstrap.m`` in every Octave run's staging directory, they
sit after the submission on Octave's path and before Octave's own functions, so the
student's code finds them the way Matlab finds any function (a file of the same name
in the submission still comes first):

    display   figure, plot, hold, drawnow, close, clc, ...: do nothing (a requested
              handle is []), and the grader is told once (a TEXT_NOTE of kind
              "display"): Octave has no display here, and its plot would raise
    pause     pause(...): returns at once; Octave's pause() waits for a key forever
              (stdin is /dev/null); note "pause"
    keyboard  keyboard: returns at once; Octave's debug prompt at the end of input
              prints itself forever; note "keyboard"
    input     input, ginput, waitforbuttonpress: an error that says there is no
              keyboard (Octave's own is "reading user-input failed!")
    exit      exit, quit: an error that says ending the program ends the run, with
              the file and line, instead of a child that vanishes

They are the student's conveniences, not a barrier: builtin('exit') still ends the
process, which the grader reports as a crash (grader/sandbox/policy.py contains it).
"""
from __future__ import annotations

from pathlib import Path

DISPLAY = ("figure", "clf", "close", "clc", "plot", "plot3", "scatter", "scatter3", "line",
           "surf", "mesh", "quiver", "quiver3", "fill", "patch", "area", "bar", "stairs", "stem",
           "hold", "grid", "axis", "box", "view", "xlabel", "ylabel", "zlabel", "title", "legend",
           "subplot", "drawnow", "refresh", "text", "colorbar", "gca", "gcf", "axes", "set",
           "xlim", "ylim", "zlim", "daspect", "comet", "comet3", "animatedline", "addpoints",
           "print", "saveas")
RETURN_AT_ONCE = {"pause": "pause", "keyboard": "keyboard"}  # name -> note kind (matlab_words.NOTE_KINDS)
NO_KEYBOARD = ("input", "ginput", "waitforbuttonpress")
ENDS_PROGRAM = ("exit", "quit")

_HEADER = "% Written by the grader (grader/sandbox/octave_stubs.py): {why}\n"


def _noted(name: str, kind: str, why: str) -> str:
    # builtin(): a file of the submission named like cell or nargout changes nothing here
    return (f"function varargout = {name}(varargin)\n" + _HEADER.format(why=why)
            + f"quadgrader_note('{kind}', '{name}');\nvarargout = builtin('cell', 1, builtin('nargout'));\nend\n")


def _raises(name: str, identifier: str, message: str) -> str:
    return (f"function varargout = {name}(varargin)\n" + _HEADER.format(why=message)
            + f"builtin('error', '{identifier}', '{message}');\nend\n")


def stub_sources() -> dict[str, str]:
    """File name -> Octave source of every stand-in."""
    out = {}
    for name in DISPLAY:
        out[f"{name}.m"] = _noted(name, "display", "the grader has no display; this call does nothing")
    for name, kind in RETURN_AT_ONCE.items():
        out[f"{name}.m"] = _noted(name, kind, f"{name} returns at once under the grader")
    for name in NO_KEYBOARD:
        out[f"{name}.m"] = _raises(name, "Octave:quadgrader-no-keyboard",
                                   f"{name} waits for the keyboard, and the grader has none: remove the call")
    for name in ENDS_PROGRAM:
        out[f"{name}.m"] = _raises(name, "Octave:quadgrader-exit",
                                   f"{name} ends the whole program (in Matlab too), so the grader stopped "
                                   "this run: let the function return instead")
    return out


def write_stubs(directory: Path) -> None:
    """Write every stand-in into directory (the staged copy of grader/sandbox/octave)."""
    for name, source in stub_sources().items():
        (Path(directory) / name).write_text(source)
