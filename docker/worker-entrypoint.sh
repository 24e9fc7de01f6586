#!/usr/bin/env bash
# The worker image's start: the modes again for what the container mounts at each start (/tmp,
# /dev/shm, /run), then `grader worker` with the container's arguments (--broker URL ...).
set -euo pipefail
bash /opt/quadgrader/grader/gradescope/harden.sh /opt/quadgrader --system
cd /opt/quadgrader
exec /opt/quadgrader/.venv/bin/python -I -m grader worker "$@"
