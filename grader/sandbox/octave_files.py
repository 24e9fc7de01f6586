"""The Octave child's files written at staging: the stand-ins, and the loop's builtin twin.

Stand-ins for Matlab calls that make no sense under the grader, or would stall it.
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
    programs  system, unix, dos, popen, popen2, fork, exec: an error that says a
              submission starts no program (the filter refuses them anyway: policy.py)
    Java      javaObject, javaMethod and the rest: an error that says Java is not
              available to submissions (and usejava is false), whether or not the host
              has a Java runtime, which the sandbox hides in every layer set
    pkg       pkg load control does nothing (start.m loaded it), and pkg list and
              describe see control alone; loading another package, or installing one,
              is an error that says the control package is the only one

They are the student's conveniences, not a barrier: builtin('exit') still ends the
process, which the grader reports as a crash, builtin('system', ...) is refused by the
filter and builtin('javaMethod', ...) finds no Java runtime to load (grader/sandbox/
policy.py holds all three). The grader turns the "not available" errors into one sentence
(matlab_words.UNAVAILABLE).

The builtin twin of the loop: ``octave/private/serve.m`` calls the few Octave functions
of its common case directly (each builtin() costs a call about a microsecond);
``serve_builtin.m``, written from it here, calls each of them through builtin(). The
bootstrap runs the twin when a file on the path shadows one of them (DIRECT_CALLS).
"""
from __future__ import annotations

import re
from pathlib import Path

from .matlab_words import UNAVAILABLE

DIRECT_CALLS = ("fread", "numel", "isreal", "mat2cell", "cell2struct", "fwrite", "fflush")
_DIRECT = re.compile(r"(?<![\w'.])(" + "|".join(DIRECT_CALLS) + r")\(")

DISPLAY = ("figure", "clf", "close", "clc", "plot", "plot3", "scatter", "scatter3", "line",
           "surf", "mesh", "quiver", "quiver3", "fill", "patch", "area", "bar", "stairs", "stem",
           "hold", "grid", "axis", "box", "view", "xlabel", "ylabel", "zlabel", "title", "legend",
           "subplot", "drawnow", "refresh", "text", "colorbar", "gca", "gcf", "axes", "set",
           "xlim", "ylim", "zlim", "daspect", "comet", "comet3", "animatedline", "addpoints",
           "print", "saveas", "semilogx", "semilogy", "loglog", "polar", "errorbar", "contour",
           "contourf", "image", "imagesc", "imshow", "colormap", "pie", "fplot", "ezplot", "shg",
           "shading", "caxis", "light", "annotation", "graphics_toolkit", "available_graphics_toolkits")
RETURN_AT_ONCE = {"pause": "pause", "keyboard": "keyboard"}  # name -> note kind (matlab_words.NOTE_KINDS)
NO_KEYBOARD = ("input", "ginput", "waitforbuttonpress")
ENDS_PROGRAM = ("exit", "quit")
PROGRAMS = ("system", "unix", "dos", "popen", "popen2", "fork", "exec")
JAVA = ("javaObject", "javaMethod", "javaArray", "javaaddpath", "javarmpath", "javaclasspath", "javamem",
        "java_get", "java_set", "__java_get__", "__java_set__", "__java_init__")
# compiled into Octave: called from Octave's own library (not the student's files), the
# stand-in passes the call on through builtin(), where the layers answer it
COMPILED = {"system", "popen", "popen2", "fork", "exec", "javaObject", "javaMethod", "__java_get__",
            "__java_set__", "__java_init__"}
NO_PROGRAM = "{name} is not available to submissions: a submission is one process and starts no program"
NO_JAVA = "Java is not available to submissions: {name} needs a Java virtual machine, and submissions get none"
ONLY_CONTROL = "the grader gives submissions the control package alone, and loads it for them"

_HEADER = "% Written by the grader (grader/sandbox/octave_files.py): {why}\n"


def _noted(name: str, kind: str, why: str) -> str:
    # builtin(): a file of the submission named like cell or nargout changes nothing here
    return (f"function varargout = {name}(varargin)\n" + _HEADER.format(why=why)
            + f"quadgrader_note('{kind}', '{name}');\nvarargout = builtin('cell', 1, builtin('nargout'));\nend\n")


def _raises(name: str, identifier: str, message: str) -> str:
    return (f"function varargout = {name}(varargin)\n" + _HEADER.format(why=message)
            + f"builtin('error', '{identifier}', '{message}');\nend\n")


def _unavailable(name: str, message: str) -> str:
    """The stand-in for what submissions do not get: an error with the sentence when the
    student's code calls it; for a function compiled into Octave, Octave's own call when
    Octave's library does (its help text formatting runs system, which the filter then
    refuses as it would anyway)."""
    if name not in COMPILED:
        return _raises(name, UNAVAILABLE, message)
    return (f"function varargout = {name}(varargin)\n" + _HEADER.format(why=message)
            + "if quadgrader_called_by_student()\n"
            + f"  builtin('error', '{UNAVAILABLE}', '{message}');\nend\n"
            + f"[varargout{{1:builtin('nargout')}}] = builtin('{name}', varargin{{:}});\nend\n")


_PKG = """function varargout = pkg(varargin)
% Written by the grader (grader/sandbox/octave_files.py): {why}
varargout = builtin('cell', 1, builtin('nargout'));
command = '';
if builtin('numel', varargin) >= 1 && builtin('ischar', varargin{{1}})
  command = varargin{{1}};
end
names = varargin(2:end);
switch command
  case 'load'
    others = names(~builtin('strcmp', names, 'control'));
    if builtin('isempty', others)
      return;
    end
    what = 'a package other than control';
    if builtin('ischar', others{{1}})
      what = ['the ', others{{1}}, ' package'];
    end
  case {{'list', 'describe'}}
    % Octave's own pkg, on control alone: another package is unknown here, as on a host
    % that lacks it (Octave's help and ver ask)
    if builtin('isempty', names)
      names = {{'control'}};
    end
    names = names(builtin('strcmp', names, 'control'));
    if builtin('isempty', names)
      names = {{'quadgrader-no-such-package'}};
    end
    [varargout{{1:builtin('nargout')}}] = quadgrader_pkg(command, names{{:}});
    return;
  otherwise
    what = ['pkg ', command];
end
builtin('error', builtin('struct', 'identifier', '{identifier}', ...
        'message', [what, ' is not available to submissions: {why}']));
end
"""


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
    for name in PROGRAMS:
        out[f"{name}.m"] = _unavailable(name, NO_PROGRAM.format(name=name))
    for name in JAVA:
        out[f"{name}.m"] = _unavailable(name, NO_JAVA.format(name=name))
    out["usejava.m"] = ("function tf = usejava(varargin)\n" + _HEADER.format(why="no Java for submissions")
                        + "tf = false;\nend\n")
    out["pkg.m"] = _PKG.format(why=ONLY_CONTROL, identifier=UNAVAILABLE)
    return out


def builtin_twin(serve_source: str) -> str:
    """serve.m's text with every direct call of DIRECT_CALLS through builtin(), as serve_builtin."""
    twin = _DIRECT.sub(lambda m: f"builtin('{m.group(1)}', ", serve_source)
    twin = twin.replace("function serve(", "function serve_builtin(", 1)
    first, rest = twin.split("\n", 1)
    return (first + "\n% Written by grader/sandbox/octave_files.py from serve.m: every call of "
            + ", ".join(DIRECT_CALLS) + " goes through builtin().\n" + rest)


def write_files(directory: Path) -> None:
    """Write every stand-in, and the loop's builtin twin, into directory (the staged copy
    of grader/sandbox/octave)."""
    directory = Path(directory)
    for name, source in stub_sources().items():
        (directory / name).write_text(source)
    serve = (directory / "private" / "serve.m").read_text()
    (directory / "private" / "serve_builtin.m").write_text(builtin_twin(serve))
