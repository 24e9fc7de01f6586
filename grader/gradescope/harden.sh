#!/usr/bin/env bash
# Make an autograder image's permissions the sandbox's boundary (the container layer set of
# grader/sandbox/policy.py): inside Gradescope's container bubblewrap gets no namespaces, so
# the student's code, run as an unprivileged slot uid, is kept out by file modes alone.
#
#   harden.sh ROOT [--system]
#
# ROOT: the autograder tree (/autograder). Its source (the grader and every scenario, hidden
# ones included), its results and the student's upload become root's alone (mode 0700),
# and so do the grader's packages installed in ROOT/.venv; ROOT itself and the venv's
# other packages (numpy, which the child imports) stay readable.
# --system: also take the world write away from the image, so that no place outside the
# child's scratch is writable by it: every world-writable file or directory of the root
# filesystem, and what the container mounts at run time (/tmp, /var/tmp, /dev/shm,
# /dev/mqueue, /run, /run/lock). Character devices (/dev/null) keep their modes.
# The grader's startup probe checks all of this before grading and refuses if any remains.
set -euo pipefail
ROOT="${1:?usage: harden.sh ROOT [--system]}"
SYSTEM="${2:-}"

chmod 755 "$ROOT"
for dir in "$ROOT/source" "$ROOT/results" "$ROOT/submission"; do
  mkdir -p "$dir"
  chown root:root "$dir" 2>/dev/null || true  # (a non-root run has no container set anyway)
  chmod 700 "$dir"
done
if [ -x "$ROOT/.venv/bin/python" ]; then
  # -I: the installed packages, not the source tree of the working directory
  "$ROOT/.venv/bin/python" -I - <<'PY'
import glob, os, site
for top in site.getsitepackages():
    for name in ("grader", "reference", "quadgrader-*.dist-info", "__editable__*quadgrader*"):
        for path in glob.glob(os.path.join(top, name)):
            os.chmod(path, 0o700)
PY
fi

if [ "$SYSTEM" = "--system" ]; then
  take_world_write() {  # every world-writable entry below $1 on its own filesystem
    find "$1" -xdev \( -path /proc -o -path /sys \) -prune -o \
      -perm -0002 ! -type l ! -type c -print0 2>/dev/null | xargs -0 -r chmod o-w 2>/dev/null || true
  }
  take_world_write /
  for mounted in /tmp /var/tmp /dev/shm /dev/mqueue /run /run/lock /var/lock; do
    if [ -d "$mounted" ] && [ ! -L "$mounted" ]; then
      take_world_write "$mounted"
    fi
  done
fi
