#!/usr/bin/env bash
# SIGKILLs `glance-cli augment` at spread delays while it replaces an AMC and an eye file, and
# checks that every output is then the old file or the new one, never a part, and that no
# temporary is left once the next run has written into the folder. Run twice: with unnamed
# temporaries (O_TMPFILE) and with named ones (GLANCE_NO_TMPFILE=1, as on filesystems without it).
#   kill_test.sh GLANCE_CLI SOURCE_DIR SHARED_DIR [TRIES]
set -u
cli=$1 src=$2 shared=$3 tries=${4:-36}
work=$(mktemp -d) || exit 1
trap 'rm -rf "$work"' EXIT
m=$shared/mocap
clip=(--asf "$m/135-martialArts.asf" --amc "$m/135_06-martialArts.amc"
  --env "$src/tests/bench/data/five-moving-objects.environment")
fail() { echo "kill_test: $*" >&2; exit 1; }

mkdir -p "$work/old" "$work/new" "$work/out"
"$cli" augment "${clip[@]}" --k 0.3 --out-amc "$work/old/o.amc" --out-eyes "$work/old/o.csv" ||
  fail "the old run failed"
"$cli" augment "${clip[@]}" --k 0.9 --out-amc "$work/new/o.amc" --out-eyes "$work/new/o.csv" ||
  fail "the new run failed"
cmp -s "$work/old/o.amc" "$work/new/o.amc" && fail "old and new outputs are the same"

for mode in unnamed named; do
  if [ $mode = named ]; then export GLANCE_NO_TMPFILE=1; else unset GLANCE_NO_TMPFILE; fi
  old=0 new=0
  for i in $(seq 1 "$tries"); do
    cp "$work/old/o.amc" "$work/old/o.csv" "$work/out/"
    "$cli" augment "${clip[@]}" --k 0.9 --out-amc "$work/out/o.amc" --out-eyes "$work/out/o.csv" \
      2>/dev/null &
    pid=$!
    # Delays spread over the run (about 0 to 80 ms).
    sleep "$(printf '0.%03d' $(((i * 2300) % 80000 / 1000)))"
    kill -9 $pid 2>/dev/null
    wait $pid 2>/dev/null
    for f in o.amc o.csv; do
      if cmp -s "$work/out/$f" "$work/old/$f"; then old=$((old + 1))
      elif cmp -s "$work/out/$f" "$work/new/$f"; then new=$((new + 1))
      else fail "$mode try $i: $f is neither the old nor the new file ($(wc -c <"$work/out/$f") bytes)"
      fi
    done
  done
  # The next complete run leaves no temporary behind, whatever the kills left.
  stale=$(ls -A "$work/out" | grep -c glance-tmp)
  "$cli" augment "${clip[@]}" --k 0.9 --out-amc "$work/out/o.amc" --out-eyes "$work/out/o.csv" ||
    fail "$mode: the run after the kills failed"
  left=$(ls -A "$work/out" | grep -c glance-tmp)
  [ "$left" -eq 0 ] || fail "$mode: $left temporaries remain: $(ls -A "$work/out")"
  cmp -s "$work/out/o.amc" "$work/new/o.amc" || fail "$mode: the complete run's AMC differs"
  echo "kill_test: $mode temporaries: $tries kills, outputs old $old times and new $new times," \
    "none partial; $stale temporaries left by the kills, none after the next run"
done
exit 0
