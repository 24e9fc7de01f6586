#!/usr/bin/env bash
# Gradescope runs this once, when it builds the autograder image.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
# bubblewrap: the sandbox's namespace layer, where the image allows it (Gradescope's
# container usually does not: the container layer set then isolates, see harden.sh);
# octave and octave-control: GNU Octave grades Matlab submissions (lqr comes with octave-control)
apt-get install -y -qq --no-install-recommends python3 python3-venv python3-pip bubblewrap octave octave-control
python3 -m venv /autograder/.venv
/autograder/.venv/bin/python -m pip install -q --upgrade pip
/autograder/.venv/bin/python -m pip install -q /autograder/source
# The source (hidden scenarios among it), the results and the upload are root's alone; no
# place outside the child's scratch stays world-writable. run_autograder does it again for
# what the container mounts at each run.
bash "$(dirname "$0")/harden.sh" /autograder --system
