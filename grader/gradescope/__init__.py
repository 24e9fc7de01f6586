"""Gradescope: an autograder zip that grades /autograder/submission on Gradescope's servers.

The zip's root holds ``setup.sh`` and ``run_autograder`` (Gradescope's two required
files), ``harden.sh`` (the modes that make the image's permissions the sandbox's boundary,
run by both), the grader and simulator source, ``pyproject.toml``, the public and hidden
scenarios and ``gradescope_config.json``. ``run_autograder`` runs ``grader.gradescope.run``,
which writes /autograder/results/results.json (see ``grader.gradescope.results``).

Strict by default: inside Gradescope's container bubblewrap is refused its namespaces, and
the container layer set (grader/sandbox/policy.py) isolates the student's code instead,
once its startup probe has proved the modes harden.sh set. Where no strict layer set holds,
every submission's results.json says so and carries no score.
"""
from __future__ import annotations

import json
from pathlib import Path

from ..kit.archive import tree_entries, write_archive
from ..report.redact import HIDDEN_FEEDBACK
from .results import HIDDEN_CHOICES, gradescope_results

PROJECT_ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent

_README = "# quadgrader autograder for Gradescope\n\nBuilt by `grader gradescope build`; see setup.sh and run_autograder.\n"


def build_autograder(out: Path, *, hidden_visibility: str = "after_due_date", allow_weak_isolation: bool = False,
                     root: Path = PROJECT_ROOT, params_file: str = "nanoplus",
                     hidden_feedback: str = "pass_fail", form: str = "functions") -> Path:
    """Write the autograder zip.

    Inputs: out, the .zip to write; hidden_visibility, the Gradescope visibility of hidden
    scenarios' tests ("hidden" or "after_due_date"); allow_weak_isolation, grade even
    where no strict layer set holds (neither bubblewrap, Landlock nor the container set:
    Gradescope's container is then the only boundary, and every report says so); root,
    the project; params_file, the course's parameters file (nanoplus; drone250x, say);
    hidden_feedback, what a hidden scenario's test tells the student ("pass_fail" or "verdict");
    form, "functions" or "flightsim" (then scenarios/flightsim/public and hidden are the
    autograder's scenarios/public and hidden).
    Outputs: out. Raises ValueError for a bad choice, FileNotFoundError for a missing input.
    """
    if hidden_feedback not in HIDDEN_FEEDBACK:
        raise ValueError(f"--hidden-feedback {hidden_feedback}: choose one of {', '.join(HIDDEN_FEEDBACK)}")
    if hidden_visibility not in HIDDEN_CHOICES:
        raise ValueError(f"--hidden-visibility {hidden_visibility}: choose one of {', '.join(HIDDEN_CHOICES)}")
    if not str(out).lower().endswith(".zip"):
        raise ValueError(f"{out}: Gradescope takes a .zip; name the file *.zip")
    root = Path(root)
    entries = []
    for part in ("grader", "reference", "pyproject.toml"):
        entries += tree_entries(root, part, "")
    if form not in ("functions", "flightsim"):
        raise ValueError(f"--form {form}: choose functions or flightsim")
    source = "scenarios/flightsim" if form == "flightsim" else "scenarios"
    for part in ("public", "hidden"):
        for name, data, mode in tree_entries(root, f"{source}/{part}", "",
                                             skip=lambda rel: not rel.endswith((".yaml", ".yml"))):
            entries.append(("scenarios/" + name[len(source) + 1:], data, mode))
    config = {"hidden_visibility": hidden_visibility, "allow_weak_isolation": bool(allow_weak_isolation),
              "params_file": params_file, "hidden_feedback": hidden_feedback}
    entries += [("setup.sh", (HERE / "setup.sh").read_bytes(), 0o755),
                ("run_autograder", (HERE / "run_autograder").read_bytes(), 0o755),
                ("harden.sh", (HERE / "harden.sh").read_bytes(), 0o755),
                ("README.md", _README.encode(), 0o644),
                ("gradescope_config.json", (json.dumps(config, indent=2, sort_keys=True) + "\n").encode(), 0o644)]
    write_archive(Path(out), entries)
    return Path(out)


__all__ = ["build_autograder", "gradescope_results"]
