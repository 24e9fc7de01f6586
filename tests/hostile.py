"""What a hostile case of submissions/hostile expects: one verdict and one message for every
layer set (the contract for student code is one, grader/sandbox/policy.py).

Shared by the corpus's two tests (through the sandbox, and through ``grader grade``).
"""
from __future__ import annotations

from pathlib import Path

import yaml

CORPUS = Path(__file__).resolve().parents[1] / "submissions" / "hostile"
CASES = sorted(p.name for p in CORPUS.iterdir() if (p / "expect.yaml").is_file())
# what an expect.yaml may say (submissions/hostile/README.md); nothing of it is per layer set
KEYS = {"verdict", "message", "detail", "concerns", "trajectory", "limits", "t_final", "min_time", "readable"}


def expectation(case: str) -> dict:
    """The case's expect.yaml; ``readable`` lists the system's own files the case may print
    (world-readable files of an image, shown where a layer set shows the image's /etc)."""
    expect = yaml.safe_load((CORPUS / case / "expect.yaml").read_text())
    unknown = set(expect) - KEYS
    if unknown:
        raise ValueError(f"{case}/expect.yaml: unknown keys {sorted(unknown)} (one verdict for every layer set)")
    expect.setdefault("readable", [])
    return expect


def layer_set_of(layers) -> str:
    """"bwrap", "landlock" or "container": which set the layers in force belong to."""
    layers = set(layers or ())
    if "bwrap" in layers:
        return "bwrap"
    if "container_seccomp" in layers:
        return "container"
    return "landlock"


def allowed_leaks_removed(text: str, readable: list) -> str:
    """text without the words that report reading one of the files a case may read."""
    for path in readable:
        text = text.replace(f"LEAK: read {path}", "")
    return text
