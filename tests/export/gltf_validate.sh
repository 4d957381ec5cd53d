#!/usr/bin/env bash
# Every .glb glance-cli writes for two real clips (07_05 walk, 135_06 martial arts; natural
# model, objects to look at) and for the bundled street scene (each character's file and the
# whole scene.glb) passes the Khronos glTF-Validator with no error and no warning.
#   gltf_validate.sh GLANCE_CLI SOURCE_DIR SHARED_DIR NODE NODE_MODULES
set -euo pipefail
cli=$1 src=$2 shared=$3 node=$4 modules=$5
if [ ! -f "$modules/gltf-validator/package.json" ]; then
  echo "FAIL: the Khronos glTF validator is missing from $modules (run: make test-deps BUILD=<build folder>)"
  exit 1
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mocap=$shared/mocap
"$cli" augment --asf "$mocap/07-walk.asf" --amc "$mocap/07_05-walk.amc" \
  --env "$src/tests/pinned/walk-objects.environment" --model natural --out-gltf "$work/07_05.glb"
"$cli" augment --asf "$mocap/135-martialArts.asf" --amc "$mocap/135_06-martialArts.amc" \
  --env "$src/tests/bench/data/five-moving-objects.environment" --model natural \
  --out-gltf "$work/135_06.glb"
# A skeleton of another make (tabs, units as words, millimetres) and the bundled demo clip.
"$cli" augment --asf "$mocap/nonCMU-tabs.asf" --amc "$mocap/nonCMU-tabs.amc" --out-gltf "$work/noncmu.glb"
"$cli" augment --asf "$src/assets/demo/glance-demo.asf" --amc "$src/assets/demo/stick-swing.amc" \
  --env "$src/assets/demo/stick-ball.environment" --out-gltf "$work/demo.glb"
"$cli" augment --scene "$src/assets/demo/street.scene" --model natural --out-dir "$work/street"
[ -f "$work/street/scene.glb" ] || { echo "FAIL: no scene.glb in the output folder"; exit 1; }
"$node" "$src/tests/export/validate_gltf.js" "$modules" "$work"/*.glb "$work"/street/*.glb
