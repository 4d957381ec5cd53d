#!/usr/bin/env bash
# Pins the bytes of what glance-cli writes: augment (thesis and natural, a clip and a scene),
# fk and render on two real clips and a bundled scene, plus the messages and exit statuses of a
# few refused runs. The SHA-256 of every output is compared with outputs.sha256 beside this
# script, so a refactoring that changes one byte of any result fails here.
#
#   pinned_outputs.sh GLANCE_CLI SOURCE_DIR SHARED_DIR            check
#   pinned_outputs.sh GLANCE_CLI SOURCE_DIR SHARED_DIR --update   rewrite outputs.sha256
set -euo pipefail
cli=$1 src=$2 shared=$3 mode=${4:-check}
here=$(cd "$(dirname "$0")" && pwd)
mocap=$shared/mocap
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# llvmpipe's vector width follows the CPU; pin it so the renders do not depend on AVX-512.
export LP_NATIVE_VECTOR_WIDTH=128 GALLIUM_DRIVER=llvmpipe

five=$src/tests/bench/data/five-moving-objects.environment
walk_env=$here/walk-objects.environment
m135=(--asf "$mocap/135-martialArts.asf" --amc "$mocap/135_06-martialArts.amc" --env "$five")
m07=(--asf "$mocap/07-walk.asf" --amc "$mocap/07_05-walk.amc" --env "$walk_env")
street=$src/assets/demo/street.scene

# Runs one command; its stdout, stderr and exit status become pinned outputs too.
run() {
  local name=$1
  shift
  local rc=0
  "$@" >"$work/$name.stdout" 2>"$work/$name.stderr" || rc=$?
  echo "$rc" >"$work/$name.status"
}

for model in thesis natural; do
  run augment-135-$model "$cli" augment "${m135[@]}" --model $model \
    --out-amc "$work/135-$model.amc" --out-eyes "$work/135-$model-eyes.csv"
  run augment-07-$model "$cli" augment "${m07[@]}" --model $model --k 0.7 --k3 2 \
    --out-amc "$work/07-$model.amc" --out-eyes "$work/07-$model-eyes.csv"
  run augment-street-$model "$cli" augment --scene "$street" --model $model \
    --out-dir "$work/street-$model"
  run render-135-$model "$cli" render "${m135[@]}" --model $model --frame 400 \
    --out "$work/render-135-$model.png" --width 320 --height 200 --ghost --fov
  run render-street-$model "$cli" render --scene "$street" --model $model --frame 90 \
    --out "$work/render-street-$model.png" --width 320 --height 200
done
run augment-street-no-targets "$cli" augment --scene "$street" --no-character-targets \
  --model natural --out-dir "$work/street-no-targets"
run augment-07-no-env "$cli" augment --asf "$mocap/07-walk.asf" --amc "$mocap/07_05-walk.amc" \
  --out-amc "$work/07-no-env.amc" --out-eyes "$work/07-no-env-eyes.csv"
run render-07-copies "$cli" render "${m07[@]}" --frames 10:12 --copies 4 \
  --out-dir "$work/render-07-copies" --width 256 --height 160
run fk-135 "$cli" fk --asf "$mocap/135-martialArts.asf" --amc "$mocap/135_06-martialArts.amc" \
  --frames 1,100-102,3261
run fk-07 "$cli" fk --asf "$mocap/07-walk.asf" --amc "$mocap/07_05-walk.amc"
# Refused runs: message and status.
run refuse-bad-k "$cli" augment "${m07[@]}" --k 2 --out-amc "$work/x.amc" --out-eyes "$work/x.csv"
run refuse-out-is-input "$cli" augment "${m07[@]}" --out-amc "$walk_env" --out-eyes "$work/x.csv"
run refuse-scene-and-asf "$cli" augment --scene "$street" --asf "$mocap/07-walk.asf" \
  --out-dir "$work/x"
run refuse-missing-amc "$cli" augment --asf "$mocap/07-walk.asf" --amc "$work/none.amc" \
  --out-amc "$work/x.amc" --out-eyes "$work/x.csv"

# Paths inside messages name the temporary folder: make them stable.
for f in "$work"/*.stderr; do sed -i "s|$work|WORK|g; s|$src|SRC|g; s|$shared|SHARED|g" "$f"; done

actual=$work/actual.sha256
(cd "$work" && find . -type f ! -name actual.sha256 | LC_ALL=C sort | xargs sha256sum) >"$actual"
if [ "$mode" = --update ]; then
  cp "$actual" "$here/outputs.sha256"
  echo "pinned $(wc -l <"$actual") outputs"
  exit 0
fi
if ! diff -u "$here/outputs.sha256" "$actual"; then
  echo "FAIL: outputs differ from the pinned SHA-256 (above: - pinned, + now)"
  for f in "$work"/*.stderr; do [ -s "$f" ] && { echo "== $(basename "$f")"; cat "$f"; }; done
  exit 1
fi
echo "all $(wc -l <"$actual") pinned outputs identical"
