"""Load a submission's modules into this process, for trusted code only (the answer key, debugging).

Student code under grading never goes through here: it runs in the sandbox.
"""
from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

_counter = 0


def load_function(submission: Path, module: str, function: str | None = None):
    """Import submission/<module>.py under a private name and return its function (default: same name)."""
    global _counter
    path = Path(submission) / f"{module}.py"
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such module; a submission needs {module}.py")
    _counter += 1
    name = f"_submission_{_counter}_{module}"
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    sys.path.insert(0, str(path.parent))  # lets a submission import its own helper modules
    try:
        spec.loader.exec_module(mod)
    finally:
        sys.path.remove(str(path.parent))
    fn = getattr(mod, function or module, None)
    if not callable(fn):
        raise AttributeError(f"{path}: defines no function {function or module}()")
    return fn
