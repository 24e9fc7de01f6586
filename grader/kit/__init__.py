"""The student kit: what an instructor hands out, and nothing that must stay with the instructor.

Contents, under one top directory ``quadgrader-student-kit/``: ``grader/`` and
``reference/`` (the grader and simulator source), ``pyproject.toml``, a short
``README.md``, ``STUDENT_GUIDE.md``, ``scenarios/public/``, the starter submission as
``my_submission/`` and the CI workflow as ``.github/workflows/selftest.yml``. The
language chooses the starter: Python's (``submissions/starter``) or the course's Matlab
(``submissions/starter-matlab``, graded by GNU Octave); the guide covers both.
Never: ``scenarios/hidden/``, ``submissions/reference/``, ``submissions/reference-matlab/``
or any other submission, tests, reports. ``build_kit`` also refuses to write a kit in which
any file has the same bytes as a hidden scenario, a reference-solution file or a file of the
calibration population (whose expectations describe the hidden scenarios), whatever its name.
"""
from __future__ import annotations

import hashlib
from pathlib import Path

from .archive import archive_format, tree_entries, write_archive

PROJECT_ROOT = Path(__file__).resolve().parents[2]
PREFIX = "quadgrader-student-kit/"
GUIDE = Path(__file__).with_name("STUDENT_GUIDE.md")
STUDENT_WORKFLOW = "ci/student-selftest.yml"
SECRET_DIRS = ("scenarios/hidden", "submissions/reference", "submissions/reference-matlab",
               "scenarios/flightsim/hidden", "submissions/reference-flightsim",
               "submissions/population")
STARTERS = {"python": "submissions/starter", "matlab": "submissions/starter-matlab",
            "flightsim": "submissions/starter-flightsim"}
# each form's public scenarios, kept in the kit where the grader's defaults look for them
PUBLIC_SCENARIOS = {"flightsim": "scenarios/flightsim/public"}

_README = """# Quadrotor assignment: student kit

Start with STUDENT_GUIDE.md. In short:

    python -m pip install -e .
    grader selftest my_submission
"""
_README_MATLAB = """# Quadrotor assignment: student kit (Matlab)

Start with STUDENT_GUIDE.md ("Writing Matlab"). In short: install GNU Octave
(`sudo apt-get install --no-install-recommends octave octave-control`), then

    python -m pip install -e .
    grader selftest my_submission

my_submission/ holds the course's files: controller.m, circle.m, diamond.m, nanoplus.m.
"""


class KitError(Exception):
    """The kit cannot be built (a missing input, or it would leak an instructor file)."""


def _secret_digests(root: Path) -> dict[str, str]:
    digests = {}
    for secret in SECRET_DIRS:
        base = root / secret
        if base.is_dir():
            for path in base.rglob("*"):
                if path.is_file() and path.stat().st_size > 0 and "__pycache__" not in path.parts:
                    digests[hashlib.sha256(path.read_bytes()).hexdigest()] = path.relative_to(root).as_posix()
    return digests


def kit_entries(root: Path = PROJECT_ROOT, starter: str = "submissions/starter") -> list[tuple[str, bytes, int]]:
    """Everything that goes into the kit, as (archive name, bytes, mode).

    Inputs: root, the project checkout; starter, the starter submission's directory in it
    (a Matlab starter gets the Matlab README).
    Raises KitError for a missing input or a file that matches an instructor-only file.
    """
    root = Path(root)
    try:
        entries = []
        for part in ("grader", "reference"):
            entries += tree_entries(root, part, PREFIX)
        entries += tree_entries(root, "pyproject.toml", PREFIX)
        flightsim = any((root / starter / name).is_file() for name in ("se3_control.py", "waypoint_traj.py"))
        entries += tree_entries(root, PUBLIC_SCENARIOS["flightsim"] if flightsim else "scenarios/public", PREFIX,
                                skip=lambda rel: not rel.endswith((".yaml", ".yml")))
        for name, data, mode in tree_entries(root, starter, ""):
            entries.append((PREFIX + "my_submission/" + name[len(starter) + 1:], data, mode))
        workflow = (root / STUDENT_WORKFLOW).read_bytes()
    except FileNotFoundError as exc:
        raise KitError(str(exc)) from None
    matlab = any(name.endswith("/controller.m") for name, _, _ in entries)
    entries += [(PREFIX + "STUDENT_GUIDE.md", GUIDE.read_bytes(), 0o644),
                (PREFIX + "README.md", (_README_MATLAB if matlab else _README).encode(), 0o644),
                (PREFIX + ".github/workflows/selftest.yml", workflow, 0o644)]
    secrets = _secret_digests(root)
    for name, data, _ in entries:
        leaked = secrets.get(hashlib.sha256(data).hexdigest()) if data else None
        if leaked:
            raise KitError(f"{name} has the same content as the instructor-only {leaked}; remove it from "
                           "the kit's inputs")
    return entries


def build_kit(out: Path, *, root: Path = PROJECT_ROOT, starter: str = "submissions/starter") -> Path:
    """Write the student kit to out (.zip, .tar.gz or .tgz); returns out.

    Inputs: out, the archive path; root, the project checkout; starter, the starter
    submission directory relative to root.
    Raises KitError (missing input, a leak) or ValueError (an unknown archive suffix).
    """
    archive_format(out)
    write_archive(Path(out), kit_entries(Path(root), starter))
    return Path(out)
