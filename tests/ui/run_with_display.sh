#!/usr/bin/env bash
# Runs "$@" on the current X display, or under a private Xvfb (xvfb-run -a) if there is none.
set -euo pipefail
if [[ -n "${DISPLAY:-}" ]] || ! command -v xvfb-run >/dev/null; then
  exec "$@"
fi
exec xvfb-run -a -s "-screen 0 1600x1000x24" "$@"
