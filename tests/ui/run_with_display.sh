#!/usr/bin/env bash
# Runs "$@" on the current X display, or under a private Xvfb (xvfb-run -a) if there is none.
# If the run on the shared display fails, it is repeated once on a private Xvfb: a shared
# Xvfb that refuses a connection at start-up ("could not connect to display", seen once in
# parallel ctest runs) must not fail the suite, while a real failure fails both runs.
set -uo pipefail
if ! command -v xvfb-run >/dev/null; then
  exec "$@"
fi
if [[ -z "${DISPLAY:-}" ]]; then
  exec xvfb-run -a -s "-screen 0 1600x1000x24" "$@"
fi
"$@" && exit 0
echo "run_with_display: failed on DISPLAY=$DISPLAY; retrying once on a private Xvfb" >&2
exec xvfb-run -a -s "-screen 0 1600x1000x24" "$@"
