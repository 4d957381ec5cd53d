#!/usr/bin/env bash
# Blender opens glance-cli's glTF files of three real clips (07_05 walk, 135_06 martial arts,
# and a skeleton of another make: tabs, units as words, children listed before parents; natural
# model): at a few frames every joint sits where Glance's forward kinematics of the gazed clip
# puts it and the eyes look along the eye file's gaze (gltf_blender_check.py).
#   gltf_blender.sh GLANCE_CLI SOURCE_DIR SHARED_DIR BLENDER
set -euo pipefail
cli=$1 src=$2 shared=$3 blender=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mocap=$shared/mocap
failed=0
check() {  # name asf amc env frames (env "-": none)
  local name=$1 asf=$mocap/$2 amc=$mocap/$3 frames=$5
  local env=()
  [ "$4" = - ] || env=(--env "$src/$4")
  "$cli" augment --asf "$asf" --amc "$amc" "${env[@]}" --model natural \
    --out-amc "$work/$name.amc" --out-eyes "$work/$name-eyes.csv" --out-gltf "$work/$name.glb"
  "$cli" fk --asf "$asf" --amc "$work/$name.amc" --frames "$frames" >"$work/$name-fk.csv"
  local rc=0
  "$blender" -b --factory-startup --python-exit-code 1 \
    --python "$src/tests/export/gltf_blender_check.py" -- \
    "$work/$name.glb" "$asf" "$work/$name-fk.csv" "$work/$name-eyes.csv" 120 \
    >"$work/$name-blender.log" 2>&1 || rc=$?
  grep -E "^frame |frames, |Error|Traceback" "$work/$name-blender.log" || cat "$work/$name-blender.log"
  if [ "$rc" -ne 0 ]; then
    echo "FAIL: Blender's check of $name.glb exited with $rc"
    failed=1
  fi
}
check 07_05 07-walk.asf 07_05-walk.amc tests/pinned/walk-objects.environment 1,130,260,517
check 135_06 135-martialArts.asf 135_06-martialArts.amc \
  tests/bench/data/five-moving-objects.environment 1,1100,2200,3261
check noncmu nonCMU-tabs.asf nonCMU-tabs.amc - 1,100,200,300
exit $failed
