"""Where a submission keeps the API: its language, and which file defines each function.

The handout asks for controller, circle and diamond in files of their own names,
plus an optional nanoplus holding the student's gains. Real submissions bend
that: a Python port keeps circle and diamond together in trajectories.py. The
rule, for each function (controller, circle, diamond, nanoplus):

    1. the file of its own name (circle.py) holds it: that file, whatever is elsewhere;
    2. otherwise exactly one top-level module defines it: that module, with a note;
    3. two or more define it: a sentence naming them all, and the scenarios that
       need it fail with missing_function;
    4. none: for nanoplus nothing (it is optional), else missing_function.

The parameters file is the course's: nanoplus by default, another name where the course
file says ``params_file`` (a sister course's drone250x). A file that is a parameters file
under another name than the course's (a function of no input setting params.mass, ...) is
never called; it gets a note naming both files, and the sentence of a controller that
then misses one of its fields says so (``params_file_hint``).

"Defines" is read from the source text (a ``def circle(`` at the start of a
line), never by importing anything: the grader runs no student code outside the
sandbox. Rules 2 and 3 are Python's: Matlab calls a function only through the file
of its name (other files' functions are local to them), so a Matlab submission
needs circle.m itself, read as Matlab reads it (grader/grade/matlab_files.py):

    - a function file whose first line names the function otherwise (function
      circle5 in circle.m) is called by its file's name, as Matlab calls it, with a
      note;
    - an empty file or a script fails the scenarios that need it (missing_function),
      a file that is not text fails them as import_error, each with a sentence that
      says what to write; a nanoplus.m of that kind fails every scenario;
    - compiled code, builtin.m, PKG_ADD and overloads of built-in classes make the
      directory no gradable submission at all (LayoutError).

Syntax errors are Octave's to find, in the sandbox.

The language is Python when controller.py is present, Matlab when controller.m is
(GNU Octave runs it); both is ambiguous and neither is not a submission.

The form: "python" (the plain functions above), "matlab", or "flightsim", the course's
Python since 2020: se3_control.py holding class SE3Control and waypoint_traj.py holding class
WaypointTraj (reference/flightsim_api.py), told by those two file names. Its roles are
"controller" (se3_control:SE3Control) and "waypoint_traj" (waypoint_traj:WaypointTraj), each
in the file of its own name only, as the course's simulator imports them. A directory that
holds a file of two forms (controller.py beside se3_control.py) is no submission: the
sentence names the files.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from . import matlab_files

API_FUNCTIONS = ("controller", "circle", "diamond")
OPTIONAL_FUNCTIONS = ("nanoplus",)
DEFAULT_PARAMS_FILE = "nanoplus"  # the course's parameters file, which a course file may name otherwise
SUFFIX = {"python": ".py", "matlab": ".m"}
FLIGHTSIM_FILES = ("se3_control.py", "waypoint_traj.py")
FLIGHTSIM_CLASSES = {"controller": ("se3_control", "SE3Control"), "waypoint_traj": ("waypoint_traj", "WaypointTraj")}
CONTROLLER_FILES = (*(f"controller{suffix}" for suffix in SUFFIX.values()), FLIGHTSIM_FILES[0])
FORMS = ("python", "matlab", "flightsim")
WHAT_A_SUBMISSION_IS = ("a directory holding controller.py, circle.py and diamond.py, or controller.m, "
                        "circle.m and diamond.m, or se3_control.py and waypoint_traj.py")
_SCAN_BYTES = 1 << 20  # of each file: a definition further down than 1 MiB is not looked for


class LayoutError(ValueError):
    """The directory is not one submission in one language (the sentence says why and what to do)."""


@dataclass(frozen=True)
class Layout:
    """What the grader found in a submission directory.

    language: "python" | "matlab"
    form: "python" | "matlab" | "flightsim" (see the module's docstring; "" reads as the language)
    functions: API function name -> "module:function" where it lives, for every
        function found (nanoplus only when present)
    problems: API function name -> the sentence for a function that cannot be used
        (missing, or defined in several modules, or a Matlab file that is empty or a
        script): the scenarios that need it fail with missing_function
    broken: API function name -> the sentence for a file that is not source at all
        (a Matlab file that is not text): import_error
    notes: sentences for the report about what was found where
    params_file: the course's name of the parameters file (role "nanoplus"), e.g. "nanoplus"
    stray_params: (file name, fields it sets) of each parameters file under another name,
        which the grader never calls
    signatures: API function name -> (file name, outputs, inputs) of a Matlab function file,
        as its first line declares them
    """

    language: str
    form: str = ""
    functions: dict = field(default_factory=dict)
    problems: dict = field(default_factory=dict)
    broken: dict = field(default_factory=dict)
    notes: tuple = ()
    params_file: str = DEFAULT_PARAMS_FILE
    stray_params: tuple = ()
    signatures: dict = field(default_factory=dict)

    @property
    def suffix(self) -> str:
        return SUFFIX[self.language]

    @property
    def kind(self) -> str:
        """The form: "python", "matlab" or "flightsim"."""
        return self.form or self.language

    def spec(self, name: str) -> str | None:
        return self.functions.get(name)

    def fault(self, needed) -> tuple | None:
        """(verdict, sentence) for the first of the needed functions that cannot be used;
        a nanoplus that is there but unusable is needed by every scenario."""
        for name in [*needed, *OPTIONAL_FUNCTIONS]:
            if name in self.broken:
                return "import_error", self.broken[name]
            if name in self.problems:
                return "missing_function", self.problems[name]
        for name in needed:
            if name not in self.functions:  # a scenario of the other Python form
                return "missing_function", _other_form_sentence(self.kind, name)
        return None


def _other_form_sentence(form: str, role: str) -> str:
    """Why a scenario cannot fly a submission of another form."""
    if role in FLIGHTSIM_CLASSES:
        module, cls = FLIGHTSIM_CLASSES[role]
        return (f"this scenario flies the flightsim form's class {cls} ({module}.py), and this submission is "
                f"of the {form} form: grade it on scenarios of its own form")
    return (f"this scenario flies {role}() of the function form ({role}.py), and this submission is of the "
            f"{form} form: grade it on scenarios of its own form (scenarios/flightsim/)")


def has_controller(directory: Path) -> bool:
    """Whether directory holds a controller file of either language (it is a submission,
    not a directory of submissions)."""
    return any((Path(directory) / name).is_file() for name in CONTROLLER_FILES)


def api_files_missing(directory: Path) -> list[str]:
    """The files of the handout's three that directory lacks, in its language (Python when
    it cannot be told); of the flightsim form's two for that form."""
    try:
        form = form_of(directory)
    except LayoutError:
        form = "python"
    if form == "flightsim":
        return [name for name in FLIGHTSIM_FILES if not (Path(directory) / name).is_file()]
    suffix = SUFFIX["matlab" if form == "matlab" else "python"]
    return [f"{name}{suffix}" for name in API_FUNCTIONS if not (Path(directory) / f"{name}{suffix}").is_file()]


def form_of(submission: Path) -> str:
    """"python", "matlab" or "flightsim" from the files present (LayoutError as language_of's,
    and for a directory that mixes the flightsim form's files with another form's)."""
    submission = Path(submission)
    classes = [name for name in FLIGHTSIM_FILES if (submission / name).is_file()]
    if not classes:
        return language_of(submission)
    others = [name for name in (*CONTROLLER_FILES[:2], *(f"{n}{x}" for n in ("circle", "diamond")
                                                          for x in SUFFIX.values()))
              if (submission / name).is_file()]
    if others:
        raise LayoutError(f"{submission.name} mixes two forms of the assignment: {', '.join(classes)} (the "
                          f"flightsim form's classes) beside {', '.join(others)} (the function form's files); "
                          "a submission is one form: remove the files of the one you do not want graded")
    return "flightsim"


def language_of(submission: Path) -> str:
    """"python" or "matlab" from the files present. Raises LayoutError naming the files
    (and the directory by its name alone: graded, it is a snapshot's temporary copy)."""
    submission = Path(submission)
    if any((submission / name).is_file() for name in FLIGHTSIM_FILES):
        form_of(submission)  # a mixed directory is refused whatever its controller
        return "python"
    py, m = submission / "controller.py", submission / "controller.m"
    has_py, has_m = py.is_file(), m.is_file()
    if has_py and has_m:
        raise LayoutError(f"{submission.name} holds both {py.name} and {m.name}: a submission is Python or "
                          "Matlab, not both; remove the one you do not want graded")
    if has_py:
        return "python"
    if has_m:
        return "matlab"
    names = sorted(p.name for p in submission.iterdir() if p.is_file()) if submission.is_dir() else []
    sources = [n for n in names if n.endswith((".py", ".m"))]
    if any(n.endswith(".m") for n in sources) and not any(n.endswith(".py") for n in sources):
        return "matlab"
    if sources:
        return "python"
    shown = ", ".join(names[:8]) + (", ..." if len(names) > 8 else "") if names else "no files"
    hints = "".join(_MATLAB_FORMAT_HINTS[suffix].format(name=n) for n in names
                    for suffix in _MATLAB_FORMAT_HINTS if n.endswith(suffix))
    raise LayoutError(f"{submission.name} is neither a Python nor a Matlab submission (it holds {shown}): "
                      f"a submission is {WHAT_A_SUBMISSION_IS}{hints}")


# files a Matlab user may hand in instead of .m source
_MATLAB_FORMAT_HINTS = {
    ".mlx": "; {name} is a Live Script, which Octave cannot run: in Matlab, save it as a plain .m file",
    ".p": "; {name} is p-code, which only Matlab can read: submit the .m source",
}


def _python_definition(name: str) -> re.Pattern:
    """A top-level ``def name(``: indented ones are methods or nested functions."""
    return re.compile(rb"^def\s+" + name.encode() + rb"\s*\(", re.M)


def _modules(submission: Path, suffix: str) -> list[Path]:
    return sorted(p for p in submission.iterdir()
                  if p.suffix == suffix and p.is_file() and p.stem.isidentifier())


def _defines(path: Path, pattern: re.Pattern) -> bool:
    try:
        with open(path, "rb") as f:
            return pattern.search(f.read(_SCAN_BYTES)) is not None
    except OSError:
        return False


def inspect(submission: Path, params_file: str = DEFAULT_PARAMS_FILE) -> Layout:
    """The submission's Layout. Raises LayoutError when the language cannot be told.

    params_file: the course's name of the parameters file (the nanoplus role), without suffix.
    """
    submission = Path(submission)
    if form_of(submission) == "flightsim":
        return _inspect_flightsim(submission)
    language = language_of(submission)
    suffix = SUFFIX[language]
    if language == "matlab":
        refused = matlab_files.forbidden(submission)
        if refused:
            raise LayoutError(f"{submission.name} cannot be graded as it is: " + "; ".join(refused))
    # Python may keep a function in another module (rules 2 and 3); Matlab may not
    modules = _modules(submission, suffix) if language == "python" else []
    functions, problems, broken, notes = {}, {}, {}, []
    files = {**{name: name for name in API_FUNCTIONS}, "nanoplus": params_file}
    for role, name in files.items():
        own = submission / f"{name}{suffix}"
        if own.is_file() and language == "matlab":
            _matlab_function(role, name, own, functions, problems, broken, notes)
            continue
        if own.is_file():
            functions[role] = f"{name}:{name}"
            continue
        pattern = _python_definition(name)
        holders = [p for p in modules if _defines(p, pattern)]
        if len(holders) == 1:
            functions[role] = f"{holders[0].stem}:{name}"
            notes.append(f"{name}() was taken from {holders[0].name}, the only file that defines it "
                         f"(there is no {name}{suffix})")
        elif len(holders) > 1:
            listed = ", ".join(p.name for p in holders)
            problems[role] = (f"there is no {name}{suffix}, and {name}() is defined in several files "
                              f"({listed}): keep one definition, best in {name}{suffix}")
        elif role not in OPTIONAL_FUNCTIONS and language == "matlab":
            problems[role] = (f"there is no {name}.m: add {name}.m, starting with the line "
                              f"{matlab_files.SIGNATURES[role]}") + _look_alike(submission, role)
        elif role not in OPTIONAL_FUNCTIONS:
            problems[role] = (f"there is no {name}{suffix}, and no file of the submission defines "
                              f"{name}(): add {name}{suffix} with the function {name}")
    stray = () if "nanoplus" in functions else _stray_parameters_files(submission, language, params_file)
    for filename, _ in stray:
        notes.append(f"{filename} looks like a parameters file, but this course's parameters file is "
                     f"{params_file}{suffix}: the grader calls {params_file}() for your gains and never "
                     f"{Path(filename).stem}(); if your controller reads gains from it, rename it "
                     f"{params_file}{suffix} (and its function {params_file})")
    signatures = {}
    if language == "matlab":
        for role in ("controller", "circle", "diamond"):
            if role in functions:
                try:
                    found = matlab_files.signature_of(submission / f"{role}.m")
                except OSError:
                    found = None
                if found is not None:
                    signatures[role] = (f"{role}.m", found[1], found[2])
    return Layout(language=language, form=language, functions=functions, problems=problems, broken=broken,
                  notes=tuple(notes), params_file=params_file, stray_params=stray, signatures=signatures)


def _inspect_flightsim(submission: Path) -> Layout:
    """The flightsim form's Layout: each class in the file of its own name (the course's simulator
    imports them so), found by a ``class Name`` at the start of a line."""
    functions, problems = {}, {}
    for role, (module, cls) in FLIGHTSIM_CLASSES.items():
        path = submission / f"{module}.py"
        if not path.is_file():
            problems[role] = f"there is no {module}.py: add {module}.py with the class {cls}"
        elif not _defines(path, re.compile(rb"^class\s+" + cls.encode() + rb"\b", re.M)):
            problems[role] = (f"{module}.py defines no class {cls}: the grader builds {cls}(...) as the course's "
                              f"simulator does; name the class {cls}")
        else:
            functions[role] = f"{module}:{cls}"
    return Layout(language="python", form="flightsim", functions=functions, problems=problems)


def _look_alike(submission: Path, role: str) -> str:
    """For a missing API file: the file that has its signature under another name, if one does
    (a controller kept in nonlinearcontroller.m, which the student's own runsim called)."""
    wanted = matlab_files.CALLED_WITH[role]
    for path in sorted(submission.glob("*.m")):
        try:
            found = matlab_files.signature_of(path)
        except OSError:
            continue
        if found is None or path.stem in API_FUNCTIONS:
            continue
        name, outputs, inputs = found
        if len(inputs) == len(wanted) and (role != "controller" or len(outputs) >= 2) and \
                (role == "controller" or role in path.stem.lower()):
            return (f". {path.name} has that signature ({name}({', '.join(inputs)})): the grader calls "
                    f"{role}.m, the name the handout gives it; rename {path.name} to {role}.m")
    return ""


def _stray_parameters_files(submission: Path, language: str, params_file: str) -> tuple:
    """(file name, fields it sets) of each parameters file under another name than the course's.

    Matlab: a function file of no input that sets params.mass and the like (the course's
    nanoplus.m, or a sister course's drone250x.m). Python: a module whose top-level function of
    no argument builds a dict with a 'mass' key.
    """
    found = []
    taken = set(API_FUNCTIONS) | {params_file}
    if language == "matlab":
        for path in sorted(submission.glob("*.m")):
            if path.stem in taken or not path.is_file():
                continue
            try:
                name = matlab_files.parameters_function(path)
            except OSError:
                continue
            if name is not None:
                found.append((path.name, frozenset(matlab_files.fields_set(path))))
        return tuple(found)
    for path in _modules(submission, ".py"):
        if path.stem in taken:
            continue
        try:
            with open(path, "rb") as f:
                text = f.read(_SCAN_BYTES).decode("utf-8", "replace")
        except OSError:
            continue
        if re.search(r"^def\s+\w+\s*\(\s*\)\s*:", text, re.M) and re.search(r"""['"]mass['"]""", text):
            keys = re.findall(r"""\[\s*['"](\w+)['"]\s*\]\s*=|['"](\w+)['"]\s*:""", text)
            found.append((path.name, frozenset(a or b for a, b in keys)))
    return tuple(found)


# the messages of a controller that reads a field params does not have, in Octave and Python
_MISSING_FIELD = (re.compile(r"structure has no member '(\w+)'"), re.compile(r"KeyError: '(\w+)'"),
                  re.compile(r"has no (?:attribute|field|key) '(\w+)'"))


_NUMPY_SCALAR = "only 0-dimensional arrays can be converted to Python scalars"  # NumPy 2's TypeError
_TOO_MANY_INPUTS = re.compile(r"(\w+)\.m: (\w+): function called with too many inputs")


def fault_hint(layout: Layout | None, sentence: str) -> str:
    """A runtime error's sentence with what the layout explains of it: a parameters file under
    another name (``params_file_hint``), or an API function declared with fewer inputs than the
    grader calls it with (another course's controller(qd, t, params))."""
    sentence = params_file_hint(layout, sentence)
    if _NUMPY_SCALAR in sentence:
        sentence += (". NumPy 2 no longer turns an array of one element but one or more dimensions (a (1, 1) "
                     "product such as b3.T @ F) into a number with float() or math functions: take its element, "
                     "x.item() or x[0, 0], or keep vectors 1-D")
    found = _TOO_MANY_INPUTS.search(sentence)
    if layout is None or found is None:
        return sentence
    role = next((r for r, sig in layout.signatures.items() if sig[0] == f"{found.group(1)}.m"), None)
    if role is None:
        return sentence
    filename, _, inputs = layout.signatures[role]
    wanted = matlab_files.CALLED_WITH[role]
    if len(inputs) >= len(wanted) or "varargin" in inputs:
        return sentence  # the call that had too many inputs was another one, inside
    return (f"{sentence}. {filename} declares {role}({', '.join(inputs)}), {len(inputs)} input(s); the grader "
            f"calls {role}({', '.join(wanted)}), as the handout's simulator does: declare all {len(wanted)}, "
            "even those you do not use")


def params_file_hint(layout: Layout | None, sentence: str) -> str:
    """The sentence of a run that failed, with what a parameters file under another name explains:
    the field the code missed is set by that file, which the course never calls."""
    if layout is None or not layout.stray_params:
        return sentence
    field_name = next((m.group(1) for pattern in _MISSING_FIELD if (m := pattern.search(sentence))), None)
    if field_name is None:
        return sentence
    for filename, fields in layout.stray_params:
        if field_name in fields:
            return (f"{sentence}. {filename} sets params.{field_name}, but this course reads your parameters "
                    f"from {layout.params_file}{layout.suffix} and never calls {Path(filename).stem}(): rename "
                    f"{filename} to {layout.params_file}{layout.suffix} (and its function to {layout.params_file})")
    return sentence


def _matlab_function(role: str, name: str, path: Path, functions, problems, broken, notes) -> None:
    """Read name.m as Matlab would: called by its file's name whatever its first line says.
    role: the API function it serves (name differs for a parameters file named by the course)."""
    try:
        found = matlab_files.read_m_file(path)
    except OSError as exc:
        broken[role] = f"{path.name} cannot be read ({exc.strerror}): make it a readable file"
        return
    sentence = matlab_files.problem_sentence(name, path, found, role)
    if sentence is not None:
        (broken if found.kind == "binary" else problems)[role] = sentence
        return
    functions[role] = f"{name}:{name}"
    note = matlab_files.name_note(name, path, found)
    if note:
        notes.append(note)
