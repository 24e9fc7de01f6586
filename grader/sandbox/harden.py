"""Make an image pass the container set's startup probe, deny by default (policy.py,
"probe"): take every other uid's rights from what the child may not read, and give it
passage to the runtime it needs (image_view.harden).

    python -I -m grader.sandbox.harden [--dry-run] [TREE...]

TREE: where to walk, by default / (the whole image: run that in an image's setup, never on
a machine people use). grader/gradescope/harden.sh runs it. Prints each change as the
chmod that makes it.
"""
from __future__ import annotations

import argparse
import os
import sys

from . import policy
from .image_view import ImageView, harden


def image_view() -> ImageView:
    """The child's view of this machine's image, as the probe walks it."""
    return ImageView(policy.image_allowed(), policy.image_denied(), policy.image_passages())


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m grader.sandbox.harden", description=__doc__.split("\n\n")[0])
    p.add_argument("trees", nargs="*", default=["/"], metavar="TREE")
    p.add_argument("--dry-run", action="store_true", help="print the changes without making them")
    args = p.parse_args(argv)
    missing = [t for t in args.trees if not os.path.isdir(t)]
    if missing:
        print(f"harden: no such directory: {', '.join(missing)}", file=sys.stderr)
        return 2
    act = (lambda path, mode: None) if args.dry_run else os.chmod
    trees = [os.path.realpath(t) for t in args.trees]
    for path, mode in harden(image_view(), trees, act=act, skip=policy.IMAGE_NOT_WALKED):
        print(f"chmod {mode:04o} {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
