#!/usr/bin/env bash
# Gradescope runs this once, when it builds the autograder image.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
# bubblewrap: the sandbox's namespace layer, where the image allows it; octave and
# octave-control: GNU Octave grades Matlab submissions (lqr and friends come with octave-control)
apt-get install -y -qq --no-install-recommends python3 python3-venv python3-pip bubblewrap octave octave-control
python3 -m venv /autograder/.venv
/autograder/.venv/bin/python -m pip install -q --upgrade pip
/autograder/.venv/bin/python -m pip install -q /autograder/source
# The hidden scenarios are for the grader (root) alone: the student's code runs as another
# uid and must not read them.
chmod -R go-rwx /autograder/source/scenarios/hidden
