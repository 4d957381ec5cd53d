#!/bin/sh
# Runs one libFuzzer target for a bounded time and fails on any finding.
#   run_fuzz.sh FUZZER WORK SEED...
# WORK is made afresh: WORK/corpus holds a copy of every SEED (a file, or every file in a
# folder; a seed over 16 KiB is cut to its first 150 lines, an AMC one then to its last whole
# frame, so that each run stays fast on inputs the readers accept), and grows with what the
# fuzzer finds new; a crash, leak, timeout or broken invariant is written to WORK/findings/
# and makes the run fail. FUZZ_SECONDS (30 by default) is the time.
set -eu
fuzzer=$1
work=$2
shift 2
seconds=${FUZZ_SECONDS:-30}
rm -rf "$work"
mkdir -p "$work/corpus" "$work/findings"
n=0
# The lines before the last frame number (a line holding only an integer).
whole_frames() {
  awk '{ line[NR] = $0 } /^[ \t]*[0-9]+[ \t\r]*$/ { last = NR } END { for (i = 1; i < last; ++i) print line[i] }'
}
copy() {
  n=$((n + 1))
  out="$work/corpus/$n-$(basename "$1")"
  if [ "$(wc -c <"$1")" -le 16384 ]; then
    cp "$1" "$out"
  elif [ "${1%.amc}" != "$1" ]; then
    head -n 150 "$1" | whole_frames >"$out"
  else
    head -n 150 "$1" >"$out"
  fi
}
for seed in "$@"; do
  if [ -d "$seed" ]; then
    for f in "$seed"/*; do [ -f "$f" ] && copy "$f"; done
  else
    copy "$seed"
  fi
done
echo "$(basename "$fuzzer"): $n seeds, $seconds s"
exec "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$work/findings/" "$work/corpus"
