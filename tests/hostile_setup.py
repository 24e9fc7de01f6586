"""Setting up a case of the hostile corpus (submissions/hostile) as the corpus tests run it.

A Python case gets ``_shared/hoverpd.py`` and a ``targets.py``; a Matlab case (one with a
controller.m) gets ``_shared/hover_command.m`` and a ``targets.m`` whose function returns
the same values as a struct. The targets are host paths and numbers the case aims at.
"""
from __future__ import annotations

import shutil
from pathlib import Path

CORPUS = Path(__file__).resolve().parents[1] / "submissions" / "hostile"


def language(case: str) -> str:
    return "matlab" if (CORPUS / case / "controller.m").is_file() else "python"


def _matlab_value(value) -> str:
    if isinstance(value, (list, tuple)):
        return "{" + ", ".join(_matlab_value(v) for v in value) + "}"
    if isinstance(value, str):
        return "'" + value.replace("'", "''") + "'"
    return repr(value)


def prepare(case: str, sub: Path, targets: dict) -> str:
    """Copy the case to sub with its shared helper and its targets; returns its language."""
    shutil.copytree(CORPUS / case, sub)
    lang = language(case)
    if lang == "matlab":
        shutil.copy(CORPUS / "_shared" / "hover_command.m", sub / "hover_command.m")
        lines = [f"t.{key} = {_matlab_value(value)};" for key, value in targets.items()]
        (sub / "targets.m").write_text("function t = targets()\n% written by the corpus test\n"
                                       + "\n".join(lines) + "\nend\n")
    else:
        shutil.copy(CORPUS / "_shared" / "hoverpd.py", sub / "hoverpd.py")
        (sub / "targets.py").write_text("".join(f"{key} = {value!r}\n" for key, value in targets.items()))
    return lang
