"""``grader scenario import``: the course's flightsim test files (JSON) as scenario YAML."""
from __future__ import annotations

import sys
from pathlib import Path

from .common import EXIT_OK, EXIT_USAGE


def register(sub) -> None:
    p = sub.add_parser("scenario", help="scenario files: import the course's flightsim tests")
    verbs = p.add_subparsers(dest="verb", required=True)
    imp = verbs.add_parser("import", help="turn course test files (test_*.json) into flightsim scenarios")
    imp.add_argument("files", nargs="+", type=Path, metavar="FILE.json")
    imp.add_argument("--out", type=Path, default=Path("scenarios/flightsim/public"), metavar="DIR",
                     help="where the YAML files go (default: scenarios/flightsim/public)")
    imp.add_argument("--radius", type=float, default=0.5, metavar="R",
                     help="how close the trajectory must pass each waypoint, m (default 0.5, the course's since "
                          "2021; 1.0 in 2020)")
    imp.set_defaults(func=run)


def run(args) -> int:
    from ..scenarios import ScenarioError, load_scenario
    from ..scenarios.course_import import ImportProblem, _name, scenario_yaml
    if not 0 < args.radius <= 10:
        print(f"grader scenario import: --radius is in m, above 0 and at most 10, not {args.radius:g}", file=sys.stderr)
        return EXIT_USAGE
    texts = []
    for path in args.files:
        try:
            texts.append((path, scenario_yaml(path, args.radius,
                                              "hidden" if args.out.name.lower() == "hidden" else "public")))
        except ImportProblem as exc:
            print(f"grader scenario import: {exc}", file=sys.stderr)
            return EXIT_USAGE
    args.out.mkdir(parents=True, exist_ok=True)
    for path, text in texts:
        target = args.out / f"{_name(path)}.yaml"
        target.write_text(text, encoding="utf-8")
        try:
            load_scenario(target)
        except ScenarioError as exc:  # the import wrote something the loader refuses: say so
            print(f"grader scenario import: {target} was written but does not load:\n{exc}", file=sys.stderr)
            return EXIT_USAGE
        print(f"{path} -> {target}")
    return EXIT_OK
