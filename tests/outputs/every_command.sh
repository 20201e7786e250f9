#!/usr/bin/env bash
# Runs every command of a built checkout on every bundled case and writes all it prints
# and writes (stdout, stderr, exit code, files) under OUT, so that two checkouts can be
# compared byte for byte, e.g. before and after a change that must not alter outputs:
#   tests/outputs/every_command.sh OLD_CHECKOUT /tmp/old
#   tests/outputs/every_command.sh .            /tmp/new
#   diff -r -I '"time_ms"' -I '"lp": ' -I '"exact": ' -I ' ms$' -I 'time: LPs' /tmp/old /tmp/new
# The checkout's own path and OUT are replaced by SRC and OUT in the outputs. Measured
# times (a plan's time_ms and "... ms" line, a map's "seconds" and "time:" line) differ
# from run to run; the -I patterns above leave them out (the reproduction's times too
# need -I 'seconds' -I ' ms'). Takes about a minute and a half.
set -u
SRC=$(cd "$1" && pwd)
OUT=$(mkdir -p "$2" && cd "$2" && pwd)
P=$SRC/build/pushcert
C=$SRC/cases
if [ "$OUT" = / ] || [ -e "$OUT/.git" ] || [ -e "$OUT/CMakeLists.txt" ]; then
  echo "every_command.sh: $OUT looks like a checkout or the root; give an output folder" >&2
  exit 2
fi
rm -rf "${OUT:?}"/*
run() {  # name command...: stdout, stderr and exit code of one command
  local name=$1
  shift
  (cd "$OUT" && "$@" > "$name.out" 2> "$name.err"; echo $? > "$name.rc")
}
run stable_all "$P" stable "$C"/*.json -o "$OUT/stable"
for f in "$C"/*.json "$C"/library/*.json; do
  n=$(basename "$f" .json)
  run "stable_$n" "$P" stable "$f" --json --svg "$OUT/stable_$n.svg"
  run "stabletxt_$n" "$P" stable "$f"
  run "certify_$n" "$P" certify "$f" --json
  run "certifyall_$n" "$P" certify "$f" --sets all --json
  run "certifyo_$n" "$P" certify "$f" -o "$OUT/certs_$n"
  run "certifytxt_$n" "$P" certify "$f"
  run "design_$n" "$P" design "$f" --json
  run "designtxt_$n" "$P" design "$f"
done
run batch "$P" batch "$C/library" -o "$OUT/batch"
run steer "$P" steer "$C/square.json" --set bottom,top --from 0,0,0 --to=-3,1/2,90
run steer_json "$P" steer "$C/square.json" --set bottom,top --from 0,0,0 --to=-3,1/2,90 --json
for s in "$C"/scenes/*.json; do
  n=$(basename "$s" .json)
  run "plan_$n" "$P" plan "$s" --json --svg "$OUT/plan_$n.svg"
  run "plantxt_$n" "$P" plan "$s"
done
run plan_paper "$P" plan "$C/scenes/gap.json" --search paper --json
run probe_cor "$P" probe "$C/square.json" --contact bottom --cor 0,-3 --sense ccw --json
run probe_translation "$P" probe "$C/square.json" --contact bottom --translation 1,1 --json
run probe_direction "$P" probe "$C/triangle.json" --contact bottom --direction 0,1,1/3 --json --samples 2000 --evaluations 3000
run probe_text "$P" probe "$C/offset_cof.json" --contact bottom --cor 1/2,-2 --sense cw
echo '{"halfspaces": [["1","1","0"],["-1","1","0"],["0","1","3"],["0","1","-3"]]}' > "$OUT/claim_cone.json"
echo '{"rotation_centers": {"ccw": [[0,-3],[1,-3],[0,-5]]}, "translations": [[0,1],[1,1]]}' > "$OUT/claim_centers.json"
echo '{"halfspaces": [["0","1","0"]]}' > "$OUT/claim_bad.json"
run audit_cone "$P" audit "$C/square.json" --contact bottom --claim "$OUT/claim_cone.json" --json --interior 8 --boundary 2
run audit_centers "$P" audit "$C/square.json" --contact bottom --claim "$OUT/claim_centers.json" --json
run audit_bad "$P" audit "$C/square.json" --contact bottom --claim "$OUT/claim_bad.json" --json
run map_two_threads "$P" map "$C/square.json" --contact bottom -o "$OUT/map_square" --grid 60 --threads 2
run map_one_thread "$P" map "$C/triangle.json" --contact bottom -o "$OUT/map_triangle" --grid 40 --threads 1 --samples 3000
run simulate_json "$P" simulate "$C/square.json" --contact bottom --direction 0,3,1 --feet random:6 --seed 2 --json
run simulate_witness "$P" simulate "$C/square.json" --contact bottom --cor=-11/10,-1 --sense ccw -o "$OUT/simulate_square"
run simulate_text "$P" simulate "$C/triangle.json" --contact bottom --translation 0,1 --distance 2
# The reproduction: its records are seeded and exact, but its times (an item's
# "seconds", the planning times in sec4's facts and text) differ from run to run.
run reproduce "$P" reproduce --cases "$C" -o "$OUT/reproduce" --json
run bad_file "$P" stable "$C/nonexistent.json"
run bad_set "$P" certify "$C/square.json" --set nope
grep -rlI . "$OUT" | xargs sed -i "s#$SRC#SRC#g; s#$OUT#OUT#g"
