#!/bin/sh
# Benchmark of the main job as a user runs it (docs/performance.md): a seeded random
# part library from `pushcert generate`, certified by `pushcert batch` with every
# certificate written and re-checked by pushcert-check and every report written.
# Prints parts/s, the output per part (median and max of the part folders, median and
# max of report.html), per-hull-edge-count timings on small libraries of one edge count
# each, and in the same run the verdict kernel's parts/s (build/tests/pipeline_bench).
# Not a test: run it by hand,
#
#   sh tests/bench/batch_bench.sh [PARTS] [SEED] [PER_EDGE_PARTS]
#
# PARTS (default 10000) parts with 8 to 64 hull edges, seed SEED (default 2026);
# PER_EDGE_PARTS (default 5; 0 skips them) parts for each of 8, 16, 32 and 64 hull
# edges. BUILD (default build) names the build folder, WORK (default
# /tmp/pushcert_batch_bench) the scratch folder, emptied first. Needs the targets
# pushcert, pushcert-check and pipeline_bench. Exit code 1 if a run fails or any
# certificate is rejected.
set -eu

PARTS=${1:-10000}
SEED=${2:-2026}
PER_EDGE=${3:-5}
BUILD=${BUILD:-build}
WORK=${WORK:-/tmp/pushcert_batch_bench}
PUSHCERT="$BUILD/pushcert"

for tool in "$PUSHCERT" "$BUILD/pushcert-check" "$BUILD/tests/pipeline_bench"; do
  [ -x "$tool" ] || { echo "batch_bench: $tool is missing (build it first)" >&2; exit 1; }
done
rm -rf "$WORK"
mkdir -p "$WORK"

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }

# Sizes in bytes, one a line, to median and max in KB.
stats() {
  sort -n | awk '{ v[NR] = $1 } END {
    if (NR == 0) { print "none"; exit }
    m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
    printf "median %.1f KB, max %.1f KB\n", m / 1024, v[NR] / 1024 }'
}

# Runs batch on library $1 into $2; prints the seconds taken. Fails on a rejection.
run_batch() {
  start=$(now)
  if ! "$PUSHCERT" batch "$1" -o "$2" >"$2.log" 2>"$2.err"; then
    echo "batch_bench: pushcert batch $1 failed:" >&2
    tail -5 "$2.err" >&2
    exit 1
  fi
  end=$(now)
  if grep -q REJECTED "$2/index.html"; then
    echo "batch_bench: pushcert-check rejected certificates in $2" >&2
    exit 1
  fi
  elapsed "$start" "$end"
}

echo "== pushcert generate: $PARTS parts, seed $SEED, 8 to 64 hull edges"
start=$(now)
"$PUSHCERT" generate "$WORK/lib" --parts "$PARTS" --seed "$SEED" --min-edges 8 --max-edges 64 | tee "$WORK/generate.log"
echo "generated in $(elapsed "$start" "$(now)") s"

echo "== pushcert batch on the $PARTS parts (every certificate written and re-checked, every report written)"
seconds=$(run_batch "$WORK/lib" "$WORK/out")
certificates=$(find "$WORK/out" -name '*.cert.json' | wc -l)
awk -v n="$PARTS" -v s="$seconds" -v c="$certificates" 'BEGIN {
  printf "%d parts in %.1f s: %.2f parts/s; %d certificates, all accepted by pushcert-check\n", n, s, n / s, c }'
for dir in "$WORK/out"/*/; do
  find "$dir" -type f -printf '%s\n' | awk '{ t += $1 } END { print t }'
done | stats | sed 's/^/output per part (its folder): /'
find "$WORK/out" -name report.html -printf '%s\n' | stats | sed 's/^/report.html: /'
find "$WORK/out" -type f -printf '%s\n' | awk -v n="$PARTS" '{ t += $1 } END {
  printf "total output: %.1f MB, %.1f KB per part\n", t / 1048576, t / 1024 / n }'

if [ "$PER_EDGE" -gt 0 ]; then
  echo "== per hull-edge count: $PER_EDGE parts each (same seed, one edge count per library)"
  for edges in 8 16 32 64; do
    lib="$WORK/lib_$edges"
    "$PUSHCERT" generate "$lib" --parts "$PER_EDGE" --seed "$SEED" --min-edges "$edges" --max-edges "$edges" >/dev/null
    s=$(run_batch "$lib" "$WORK/out_$edges")
    kb=$(find "$WORK/out_$edges" -name report.html -printf '%s\n' | stats)
    awk -v e="$edges" -v n="$PER_EDGE" -v s="$s" -v kb="$kb" 'BEGIN {
      printf "%2d edges: %6.2f s per part, %6.2f parts/s; report.html %s\n", e, s / n, n / s, kb }'
  done
fi

echo "== verdict kernel (build/tests/pipeline_bench $PARTS $SEED 3 100)"
"$BUILD/tests/pipeline_bench" "$PARTS" "$SEED" 3 100 | grep -E "parts|filtered|double" || true
