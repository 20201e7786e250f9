#!/bin/sh
# Builds the libFuzzer targets of tests/fuzz/ with clang, AddressSanitizer and UBSan
# into build-fuzz/, and runs each on its seed corpus for RUNS inputs (default 500000,
# about a minute each on this machine; seed 1, so a run is repeatable). Exit code 1
# when a target crashes, leaks, reports undefined behaviour or takes over 2 s on one
# input; the input is then in build-fuzz/<target>/ as crash-*, leak-* or timeout-*.
# docs/fuzzing.md says more.
#   sh tests/fuzz/run.sh [RUNS] [TARGET...]
# TARGETs (default all): case_reader, scene_reader, claim_reader, checker, dxf_reader,
# svg_reader.
# Installs clang and its runtime (Debian clang, libclang-rt-14-dev) when missing.
# Seed corpora: the bundled cases (cases/, cases/library/) for the case reader, the
# bundled scenes (cases/scenes/) for the scene reader, tests/fuzz/claims/ for the claim
# reader, tests/fuzz/certificates/ (a case, a NUL byte, a certificate) for the checker;
# tests/fuzz/case.dict lists their words; the drawings of tests/reports/drawings/ (and the
# bundled cases/cad/) seed the DXF and SVG readers, with tests/fuzz/drawing.dict.
set -eu
cd "$(dirname "$0")/../.."
RUNS=${1:-500000}
[ $# -gt 0 ] && shift
TARGETS=${*:-case_reader scene_reader claim_reader checker dxf_reader svg_reader}

sh app/install_packages.sh clang libclang-rt-14-dev

OUT=build-fuzz
mkdir -p "$OUT/obj"
FLAGS="-std=c++17 -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined -I."
# The readers and what they use of the geometry (no analysis, no solvers), and the
# checker, which shares nothing with them.
READERS="geometry/exact.cpp geometry/cone_kernel.cpp geometry/polygon.cpp geometry/slider.cpp
geometry/contact.cpp geometry/polygons_meet.cpp reports/case_reader.cpp reports/claim_reader.cpp
reports/scene_reader.cpp reports/json_document.cpp reports/rational_literal.cpp reports/sha256.cpp
reports/output_files.cpp reports/case_writer.cpp"
# The drawing readers and the assembly of parts (geometry, no analysis).
DRAWINGS="geometry/exact.cpp geometry/cone_kernel.cpp geometry/polygon.cpp geometry/polygons_meet.cpp geometry/boundary_piece.cpp
geometry/affine_map.cpp geometry/b_spline.cpp geometry/outward_flattening.cpp geometry/loop_chaining.cpp
geometry/hull_line_contacts.cpp geometry/drawing_assembly.cpp geometry/segment_distance.cpp reports/dxf_reader.cpp reports/svg_reader.cpp
reports/read_drawing.cpp reports/length_unit.cpp reports/rational_literal.cpp"
CHECKER="app/check/checker.cpp app/check/region_check.cpp app/check/case.cpp app/check/json.cpp app/check/sha256.cpp"
SOURCES=$(for s in $READERS $CHECKER $DRAWINGS; do echo "$s"; done | sort -u)
# Two compilers at a time (the machine has two cores).
for src in $SOURCES; do echo "$src"; done |
  xargs -P 2 -I SRC sh -c 'echo "compiling SRC"; clang++ '"$FLAGS"' -fsanitize=fuzzer-no-link -c SRC -o "'"$OUT"'/obj/$(echo SRC | tr / _).o"'
objects() {
  for src in "$@"; do printf ' %s' "$OUT/obj/$(echo "$src" | tr / _).o"; done
}

status=0
for target in $TARGETS; do
  dir="$OUT/$target"
  mkdir -p "$dir/corpus"
  case $target in
    case_reader) seeds="cases cases/library" ; linked=$(objects $READERS) ;;
    scene_reader) seeds="cases/scenes" ; linked=$(objects $READERS) ;;
    claim_reader) seeds="tests/fuzz/claims" ; linked=$(objects $READERS) ;;
    checker) seeds="tests/fuzz/certificates" ; linked=$(objects $CHECKER) ;;
    dxf_reader) seeds="$OUT/dxf_seeds" ; linked=$(objects $DRAWINGS) ;;
    svg_reader) seeds="$OUT/svg_seeds" ; linked=$(objects $DRAWINGS) ;;
    *) echo "run.sh: no target $target" >&2; exit 2 ;;
  esac
  dict=tests/fuzz/case.dict
  case $target in
    dxf_reader|svg_reader)
      # Seeds: the test drawings of that format (only them: a folder per format).
      ext=$(echo "$target" | cut -d_ -f1)
      mkdir -p "$OUT/${ext}_seeds"
      cp tests/reports/drawings/*."$ext" cases/cad/*."$ext" "$OUT/${ext}_seeds/" 2>/dev/null || true
      dict=tests/fuzz/drawing.dict ;;
  esac
  clang++ $FLAGS -fsanitize=fuzzer "tests/fuzz/${target}_fuzz.cpp" $linked -o "$dir/fuzz" -lgmpxx -lgmp -lmpfr -lpugixml
  echo "== $target: $RUNS inputs"
  # The first corpus folder receives what the run finds; the seeds are only read.
  if "$dir/fuzz" -seed=1 -runs="$RUNS" -timeout=2 -rss_limit_mb=2048 -max_len=8192 \
      -dict="$dict" -artifact_prefix="$dir/" -print_final_stats=1 \
      "$dir/corpus" $seeds > "$dir/log.txt" 2>&1; then
    grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^Done" "$dir/log.txt" || true
  else
    status=1
    echo "$target FAILED:"
    tail -40 "$dir/log.txt"
  fi
done
exit $status
