#!/bin/sh
# Drives the real `glance` window from outside, as a user would: under an X display (see
# with_display.sh), start it on the demo scene, press Space with xdotool, and check that the
# frame in the status bar (printed by --print-status) advances and the title names the clip.
# usage: xdotool_playback.sh PATH/TO/glance
set -u
glance=$1
work=$(mktemp -d) || exit 1
"$glance" --print-status --width 800 --height 450 >"$work/status" 2>"$work/stderr" &
pid=$!
fail() {
  echo "xdotool_playback: $*" >&2
  echo "--- status:" >&2; tail -n 5 "$work/status" >&2
  echo "--- stderr:" >&2; cat "$work/stderr" >&2
  kill $pid 2>/dev/null; wait $pid 2>/dev/null; rm -rf "$work"; exit 1
}
# The window appears with the demo's motion in its title.
# This process's window (other tests may share the display).
win=$(timeout 20 xdotool search --sync --onlyvisible --pid $pid --name '^Glance' | head -n1)
[ -n "$win" ] || fail "no Glance window appeared"
# The title names the clip once it has loaded (the window may show before that).
i=0
title=$(xdotool getwindowname "$win" 2>/dev/null)
until case "$title" in *stick-swing.amc) true ;; *) false ;; esac; do
  i=$((i + 1)); [ $i -lt 100 ] || fail "title is '$title', expected 'Glance — stick-swing.amc'"
  sleep 0.1
  title=$(xdotool getwindowname "$win" 2>/dev/null)
done
# Wait for the first status line: frame 1, paused.
i=0
until grep -q "^Frame 1 / 600 .*paused" "$work/status"; do
  i=$((i + 1)); [ $i -lt 100 ] || fail "no initial status line"; sleep 0.1
done
sleep 0.5
grep -q "playing" "$work/status" && fail "playing before Space was pressed"
# Space: the Playback menu's shortcut. Focus the window first (there is no window manager).
# On a loaded machine the first key can arrive before the window has the focus: press again,
# as a user would, up to three times.
press=0
until grep -q "playing" "$work/status"; do
  press=$((press + 1)); [ $press -le 3 ] || fail "Space did not start playback"
  xdotool windowfocus --sync "$win" 2>/dev/null || xdotool windowfocus "$win"
  xdotool key --clearmodifiers space
  i=0
  until grep -q "playing" "$work/status" || [ $i -ge 30 ]; do i=$((i + 1)); sleep 0.1; done
done
sleep 1
last=$(grep "playing" "$work/status" | tail -n1)
frame=$(echo "$last" | sed -n 's/^Frame \([0-9]*\) .*/\1/p')
[ -n "$frame" ] && [ "$frame" -gt 30 ] || fail "frame did not advance: '$last'"
# Space again pauses; the frame then stays put.
xdotool key --clearmodifiers space
sleep 0.5
paused=$(tail -n1 "$work/status")
echo "$paused" | grep -q "paused" || fail "Space did not pause: '$paused'"
sleep 0.3
[ "$(tail -n1 "$work/status")" = "$paused" ] || fail "frame moved while paused"
echo "xdotool_playback: ok ($last)"
kill $pid 2>/dev/null
wait $pid 2>/dev/null
rm -rf "$work"
exit 0
