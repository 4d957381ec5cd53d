#!/usr/bin/env bash
# Runs a command with an X display (tests/ui/window/with_display.sh: the current one, or a
# private Xvfb started and stopped around it, as on CI). With --demo and no display the
# viewer cannot be shown, so the bundled demo is processed headless instead and the results
# are listed (GLANCE_XVFB=1 starts the viewer under a private Xvfb anyway).
set -euo pipefail
here=$(dirname "$0")
demo=0
if [ "${1:-}" = "--demo" ]; then demo=1; shift; fi

if [ -z "${DISPLAY:-}" ] && [ "$demo" = 1 ] && [ -z "${GLANCE_XVFB:-}" ]; then
  bin=$(dirname "$1")
  out=${GLANCE_DEMO_OUT:-demo-out}
  mkdir -p "$out"
  echo "No display: running the bundled demo headless into $out/ (GLANCE_XVFB=1 starts the viewer under Xvfb)."
  "$bin/glance-cli" augment --asf assets/demo/glance-demo.asf --amc assets/demo/stick-swing.amc \
    --env assets/demo/stick-ball.environment --out-amc "$out/stick-swing-gaze.amc" --out-eyes "$out/stick-swing-eyes.csv" \
    --out-bvh "$out/stick-swing.bvh" --out-gltf "$out/stick-swing.glb"
  "$bin/glance-cli" render --asf assets/demo/glance-demo.asf --amc assets/demo/stick-swing.amc \
    --env assets/demo/stick-ball.environment --frame 300 --out "$out/stick-swing-300.png"
  ls -l "$out"
  exit 0
fi
exec "$here/ui/window/with_display.sh" "$@"
