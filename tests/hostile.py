"""What a hostile case of submissions/hostile expects, under a given layer set.

Shared by the corpus's two tests (through the sandbox, and through ``grader grade``).
"""
from __future__ import annotations

from pathlib import Path

import yaml

CORPUS = Path(__file__).resolve().parents[1] / "submissions" / "hostile"
CASES = sorted(p.name for p in CORPUS.iterdir() if (p / "expect.yaml").is_file())


def expectation(case: str, layer_set: str) -> dict:
    """The case's expect.yaml, with its ``container:`` block applied under the container
    set; ``readable`` lists the files the layer set leaves readable (default none)."""
    expect = yaml.safe_load((CORPUS / case / "expect.yaml").read_text())
    differs = expect.pop("container", None) or {}
    if layer_set == "container":
        expect.update(differs)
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
    """text without the words that report reading a file the layer set leaves readable
    (under the container set, world-readable files of the image such as /etc/passwd)."""
    for path in readable:
        text = text.replace(f"LEAK: read {path}", "")
    return text
