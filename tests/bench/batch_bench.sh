#!/usr/bin/env bash
# The parallel speed of glance-cli augment --batch: 40 real clips (the eight of
# ../shared/mocap, five times over, each in a folder of its own with its skeleton and the five
# moving objects of data/five-moving-objects.environment beside it), run with --jobs 1 and
# --jobs 2, each run into a fresh output folder. A benchmark to read, not a test: it prints
# both times and the speed-up, the figure README.md quotes.
#
#   tests/bench/batch_bench.sh build/bin/glance-cli [SHARED_DIR] [RUNS] [-- augment flags]
#
# The clips are copied into a temporary folder (removed at the end). The runs of the two
# settings alternate; a run during which other processes took more than 15 ms of CPU (the
# machine's /proc/stat against the run's own rusage) is not counted and is run again, so the
# figure holds on a shared machine too. Medians of RUNS counted runs (default 15).
set -euo pipefail
cli=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
shared=$(realpath "${2:-$here/../../../shared}")
runs=${3:-15}
shift $(($# < 3 ? $# : 3))
[ "${1:-}" = -- ] && shift
mocap=$shared/mocap
env=$here/data/five-moving-objects.environment
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# clip:skeleton, as ../shared/mocap/README.md pairs them
pairs=(07_05-walk:07-walk 09_06-run:09-run 131_04-dance:131-dance
  135_06-martialArts:135-martialArts 08_04:08 02_01-crlf:12-crlf
  Dance_LinearEuler_15:131-dance nonCMU-tabs:nonCMU-tabs)
for copy in 1 2 3 4 5; do
  for pair in "${pairs[@]}"; do
    clip=${pair%%:*} asf=${pair#*:}
    d=$work/clips/copy$copy/$clip
    mkdir -p "$d"
    cp "$mocap/$clip.amc" "$mocap/$asf.asf" "$d/"
    cp "$env" "$d/$clip.environment"
  done
done
echo "$(find "$work/clips" -name '*.amc' | wc -l) clips," \
  "$(du -cb "$work"/clips/*/*/*.amc | tail -1 | cut -f1 | awk '{printf "%.1f", $1 / 1e6}') MB" \
  "of AMC, $(nproc) cores; flags: ${*:-none}"

python3 - "$runs" "$work" "$cli" "$@" <<'PY'
import os, shutil, statistics, sys, time
runs, work, cli, flags = int(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4:]
hz = os.sysconf("SC_CLK_TCK")

def busy():  # CPU seconds used on the machine so far (user nice system irq softirq steal)
    f = open("/proc/stat").readline().split()
    return sum(int(x) for x in f[1:4] + f[6:9]) / hz

def run(jobs):  # (wall seconds, own CPU seconds, CPU seconds of everything else meanwhile)
    out = os.path.join(work, "out")
    shutil.rmtree(out, ignore_errors=True)
    cmd = [cli, "augment", "--batch", os.path.join(work, "clips"), "--out-dir", out,
           "--jobs", str(jobs)] + flags
    b0, t0 = busy(), time.perf_counter()
    pid = os.fork()
    if pid == 0:
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1)
        os.dup2(null, 2)
        os.execv(cli, cmd)
    _, status, ru = os.wait4(pid, 0)
    wall, b1 = time.perf_counter() - t0, busy()
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(" ".join(cmd) + ": failed")
    own = ru.ru_utime + ru.ru_stime
    return wall, own, (b1 - b0) - own

kept = {1: [], 2: []}
tries = 0
run(1), run(2)  # warm-up: page cache, and the binary
while min(len(k) for k in kept.values()) < runs and tries < 40 * runs:
    for jobs in (1, 2):
        if len(kept[jobs]) >= runs:
            continue
        tries += 1
        wall, own, others = run(jobs)
        if others < 0.015:
            kept[jobs].append((wall, own))
        else:
            time.sleep(0.5)  # someone else is busy: wait a little
for jobs in (1, 2):
    if not kept[jobs]:
        sys.exit("the machine was never quiet enough to count a run")
    w = [k[0] for k in kept[jobs]]
    c = [k[1] for k in kept[jobs]]
    print(f"--jobs {jobs}: {statistics.median(w) * 1000:.1f} ms (median of {len(w)}, "
          f"min {min(w) * 1000:.1f}), CPU {statistics.median(c) * 1000:.1f} ms")
m1 = statistics.median(k[0] for k in kept[1])
m2 = statistics.median(k[0] for k in kept[2])
print(f"speed-up of --jobs 2: {m1 / m2:.2f}x ({tries} runs, {tries - len(kept[1]) - len(kept[2])}"
      " not counted)")
PY
