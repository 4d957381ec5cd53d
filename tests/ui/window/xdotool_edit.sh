#!/bin/sh
# Edits an environment in the real `glance` window from outside, as a user would: under an X
# display (see with_display.sh), open a clip with a one-object environment, press A over the
# viewport to add an object, Ctrl+drag it with the real mouse, save with Ctrl+S (answering the
# "Replace?" question with Return) and check the saved file: the new object is there, keyed once,
# where the status bar (printed by --print-status) last showed it, and the old one is unchanged.
# usage: xdotool_edit.sh PATH/TO/glance SOURCE_DIR
set -u
glance=$1 src=$2
work=$(mktemp -d) || exit 1
env=$work/objects.environment
printf '# objects for the xdotool editing test\n1 lamp -26 34 42 3\n' >"$env"
"$glance" "$src/assets/demo/glance-demo.asf" "$src/assets/demo/stick-swing.amc" "$env" \
  --print-status --width 800 --height 450 >"$work/status" 2>"$work/stderr" &
pid=$!
fail() {
  echo "xdotool_edit: $*" >&2
  echo "--- status:" >&2; tail -n 5 "$work/status" >&2
  echo "--- file:" >&2; cat "$env" >&2
  echo "--- stderr:" >&2; cat "$work/stderr" >&2
  kill $pid 2>/dev/null; wait $pid 2>/dev/null; rm -rf "$work"; exit 1
}
# Waits up to 10 s for a status line matching $1.
wait_status() {
  i=0
  until grep -q "$1" "$work/status"; do
    i=$((i + 1)); [ $i -lt 100 ] || return 1; sleep 0.1
  done
}
# This process's window (other tests may share the display).
win=$(timeout 20 xdotool search --sync --onlyvisible --pid $pid --name '^Glance' | head -n1)
[ -n "$win" ] || fail "no Glance window appeared"
wait_status "^Frame 1 / 600 .*paused" || fail "no initial status line"
sleep 0.5
xdotool windowfocus --sync "$win" 2>/dev/null || xdotool windowfocus "$win"
# The viewport is the window's top-left 800x450 below the 26-pixel menu bar; its centre:
cx=400 cy=251
# A click in the viewport gives it the keyboard (it selects nothing there: the sky or a bone).
xdotool mousemove --window "$win" $cx $cy click 1
sleep 0.3
# A adds an object under the mouse, selected; press again if the first key came too early.
press=0
until grep -q "selected object1 at" "$work/status"; do
  press=$((press + 1)); [ $press -le 3 ] || fail "A did not add an object"
  xdotool mousemove --window "$win" $cx $cy key --clearmodifiers a
  i=0
  until grep -q "selected object1 at" "$work/status" || [ $i -ge 30 ]; do i=$((i + 1)); sleep 0.1; done
done
added=$(grep "selected object1 at" "$work/status" | tail -n1 | sed 's/.*selected object1 at //')
# Ctrl+left drag from the object (it sits under the mouse) 120 px right and 60 px up.
xdotool mousemove --window "$win" $cx $cy keydown ctrl mousedown 1
x=$cx y=$cy
for step in 1 2 3 4 5 6; do
  x=$((x + 20)); y=$((y - 10))
  xdotool mousemove --window "$win" $x $y
  sleep 0.05
done
xdotool mouseup 1 keyup ctrl
sleep 0.5
moved=$(tail -n1 "$work/status" | sed -n 's/.*selected object1 at //p')
[ -n "$moved" ] || fail "object1 is no longer selected after the drag"
[ "$moved" != "$added" ] || fail "the drag did not move object1 (still at $added)"
# Ctrl+S saves over the loaded environment: the viewer asks first; Return answers Yes.
xdotool key --clearmodifiers ctrl+s
sleep 0.5
# The viewer's dialogs are titled "Glance" (the main window "Glance — <clip>").
ask=
i=0
while [ -z "$ask" ] && [ $i -lt 50 ]; do
  for w in $(xdotool search --onlyvisible --pid $pid --name '^Glance$' 2>/dev/null); do
    [ "$(xdotool getwindowname "$w" 2>/dev/null)" = "Glance" ] && ask=$w
  done
  i=$((i + 1)); [ -n "$ask" ] || sleep 0.1
done
[ -n "$ask" ] || fail "no question before replacing the environment"
xdotool windowfocus "$ask" 2>/dev/null
xdotool key --window "$ask" Return 2>/dev/null || xdotool key Return
i=0
until grep -q "object1" "$env"; do
  i=$((i + 1)); [ $i -lt 100 ] || fail "Ctrl+S did not save object1 into $env"; sleep 0.1
done
grep -q "^# objects for the xdotool editing test$" "$env" || fail "the header comment was lost"
grep -q "^1 lamp -26 34 42 3$" "$env" || fail "the lamp changed"
lines=$(grep -c " object1 " "$env")
[ "$lines" -eq 1 ] || fail "object1 has $lines keys, expected 1"
# The saved position, to the status bar's 4 significant digits.
saved=$(awk '$2 == "object1" { printf "(%.4g, %.4g, %.4g)", $3, $4, $5 }' "$env")
[ "$saved" = "$moved" ] || fail "saved at $saved, the viewer showed $moved"
echo "xdotool_edit: ok (added at $added, dragged to $moved, saved)"
kill $pid 2>/dev/null
wait $pid 2>/dev/null
rm -rf "$work"
exit 0
