#!/usr/bin/env bash
# Runs a command with an X display: the current one, or a private Xvfb started (and
# stopped) here when there is none, as on CI. With --demo and no display, the viewer cannot
# be shown, so the bundled demo is processed headless instead and the results are listed.
set -euo pipefail
demo=0
if [ "${1:-}" = "--demo" ]; then demo=1; shift; fi

if [ -z "${DISPLAY:-}" ]; then
  if [ "$demo" = 1 ] && [ -z "${GLANCE_XVFB:-}" ]; then
    bin=$(dirname "$1")
    out=${GLANCE_DEMO_OUT:-demo-out}
    mkdir -p "$out"
    echo "No display: running the bundled demo headless into $out/ (set GLANCE_XVFB=1 to start the viewer under Xvfb)."
    "$bin/glance-cli" augment --asf assets/demo/glance-demo.asf --amc assets/demo/stick-swing.amc \
      --env assets/demo/stick-ball.environment --out-amc "$out/stick-swing-gaze.amc" --out-eyes "$out/stick-swing-eyes.csv"
    "$bin/glance-cli" render --asf assets/demo/glance-demo.asf --amc assets/demo/stick-swing.amc \
      --env assets/demo/stick-ball.environment --frame 300 --out "$out/stick-swing-300.png"
    ls -l "$out"
    exit 0
  fi
  for n in $(seq 90 130); do
    if [ ! -e "/tmp/.X$n-lock" ] && [ ! -e "/tmp/.X11-unix/X$n" ]; then display=":$n"; break; fi
  done
  Xvfb "$display" -screen 0 1600x1000x24 -nolisten tcp >/dev/null 2>&1 &
  xvfb_pid=$!
  trap 'kill $xvfb_pid 2>/dev/null || true' EXIT
  for _ in $(seq 50); do
    [ -e "/tmp/.X11-unix/X${display#:}" ] && break
    sleep 0.1
  done
  export DISPLAY=$display
fi
"$@"
