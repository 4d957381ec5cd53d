#!/bin/sh
# Runs a command with an X display: the current $DISPLAY, or a private Xvfb started for it
# (and stopped after), so the viewer's tests run on machines without a screen. With --private
# it always starts its own Xvfb: tests that move the real mouse need a screen where no other
# test's window lies over theirs.
#   with_display.sh [--private] COMMAND [ARGS...]
private=0
if [ "${1:-}" = "--private" ]; then private=1; shift; fi
if [ -n "${DISPLAY:-}" ] && [ $private = 0 ]; then exec "$@"; fi
command -v Xvfb >/dev/null 2>&1 || { echo "with_display.sh: no DISPLAY and no Xvfb" >&2; exit 1; }
fifo_dir=$(mktemp -d) || exit 1
# -displayfd: Xvfb picks a free display number and writes it once it accepts connections.
# -noreset: by default an X server resets when its last client leaves, and a test connecting
# during that reset fails with "Can't open display" (tests run two at a time come and go).
Xvfb -displayfd 1 -screen 0 1600x1000x24 -nolisten tcp -noreset >"$fifo_dir/display" 2>"$fifo_dir/log" &
xvfb=$!
i=0
while [ ! -s "$fifo_dir/display" ] && [ $i -lt 200 ]; do
  kill -0 $xvfb 2>/dev/null || break
  sleep 0.05
  i=$((i + 1))
done
if [ ! -s "$fifo_dir/display" ]; then
  echo "with_display.sh: Xvfb did not start:" >&2
  cat "$fifo_dir/log" >&2
  kill $xvfb 2>/dev/null
  rm -rf "$fifo_dir"
  exit 1
fi
DISPLAY=:$(head -n1 "$fifo_dir/display")
export DISPLAY
"$@"
rc=$?
kill $xvfb 2>/dev/null
wait $xvfb 2>/dev/null
rm -rf "$fifo_dir"
exit $rc
