#!/usr/bin/env bash
# Runs a command against a private Xvfb display (the window tests; CI has no display of its own).
# Usage: with_xvfb.sh COMMAND [ARGS...]. Xvfb comes from Debian's xvfb package (tools/dev installs it).
set -euo pipefail
command -v Xvfb >/dev/null || { echo "with_xvfb.sh: Xvfb is not installed (Debian package xvfb)" >&2; exit 1; }
# A display number derived from the PID keeps parallel ctest runs apart.
display=":$(( 100 + $$ % 800 ))"
Xvfb "$display" -screen 0 1280x720x24 -nolisten tcp >/dev/null 2>&1 &
xvfb_pid=$!
trap 'kill "$xvfb_pid" 2>/dev/null || true; wait "$xvfb_pid" 2>/dev/null || true' EXIT
for _ in $(seq 1 100); do
  [ -e "/tmp/.X11-unix/X${display#:}" ] && break
  kill -0 "$xvfb_pid" 2>/dev/null || { echo "with_xvfb.sh: Xvfb failed to start on $display" >&2; exit 1; }
  sleep 0.05
done
DISPLAY="$display" "$@"
