"""The scenarios the course-service tests grade with: the public hover, short, and a hidden
twin whose description is a secret no mail or page may show."""
from __future__ import annotations

from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def write_hover_pair(tmp_path: Path, secret: str) -> list[Path]:
    """scen/public/hover.yaml and scen/hidden/hover_hidden.yaml (described by secret) under
    tmp_path, flights of 5 s; returns the two directories."""
    data = yaml.safe_load((ROOT / "scenarios/public/hover.yaml").read_text())
    data["limits"] = {"controller_call_s": 2.0}
    data["termination"]["t_final"] = 5.0
    dirs = []
    for folder, name, visibility in (("public", "hover", "public"), ("hidden", "hover_hidden", "hidden")):
        directory = tmp_path / "scen" / folder
        directory.mkdir(parents=True, exist_ok=True)
        extra = {"description": secret} if visibility == "hidden" else {}
        (directory / f"{name}.yaml").write_text(yaml.safe_dump(dict(data, name=name, visibility=visibility, **extra)))
        dirs.append(directory)
    return dirs
