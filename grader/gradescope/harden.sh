#!/usr/bin/env bash
# Make an autograder image's permissions the sandbox's boundary (the container layer set of
# grader/sandbox/policy.py): inside Gradescope's container bubblewrap gets no namespaces, so
# the student's code, run as an unprivileged slot uid, is kept out by file modes alone, and
# the grader's startup probe refuses the set unless nothing but the system's own trees and
# the child's runtime is readable by that uid (deny by default).
#
#   harden.sh ROOT [--system]
#
# ROOT: the autograder tree (/autograder). Its source (the grader and every scenario, hidden
# ones included), its results and the student's upload become root's alone (mode 0700).
# With the grader installed in ROOT/.venv, everything of ROOT the child may not read loses
# every other uid's rights (python -m grader.sandbox.harden ROOT: the venv's packages but
# numpy, its scripts, the tree's own files), and the way to numpy stays open.
# --system: the same for the whole image (python -m grader.sandbox.harden /: what the
# child may not read anywhere, the Python packages of the system and Java runtimes among
# it), and no place outside the child's scratch stays world-writable: every world-writable
# file or directory of the root filesystem, and what the container mounts at run time (/tmp,
# /var/tmp, /dev/shm, /dev/mqueue, /run, /run/lock). Character devices (/dev/null) keep
# their modes. Never run --system on a machine people use: it is for an image.
# The grader's startup probe checks all of this before grading and refuses if any remains,
# naming each path.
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
  # -I: the installed grader, not the source tree of the working directory
  if [ "$SYSTEM" = "--system" ]; then
    "$ROOT/.venv/bin/python" -I -m grader.sandbox.harden / >/dev/null
  else
    "$ROOT/.venv/bin/python" -I -m grader.sandbox.harden "$ROOT" >/dev/null
  fi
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
