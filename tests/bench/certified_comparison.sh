#!/bin/sh
# Stable against the certified regions (docs/adversary.md, "What certified directions
# buy"): per scene, the plan's cost and expansions with Stable's cones and with the
# certified regions; per bundled part, the controllable and STLC sets among all subsets
# of its line contacts (parts with at most 8 line contacts) and the friction margin of
# its best minimal STLC set (or controllable set, when none is STLC). Prints Markdown
# tables. Not a test: run it by hand,
#
#   sh tests/bench/certified_comparison.sh [GRID] [SAMPLES] [BITS]
#
# GRID x GRID centers per sense (default 200) and SAMPLES support samples (default
# 10000) for certify and plan; design uses GRID/2 and SAMPLES/2.5 and margins to
# mu/2^BITS (default 6). BUILD (default build) names the build folder.
set -eu
GRID=${1:-200}
SAMPLES=${2:-10000}
BITS=${3:-6}
BUILD=${BUILD:-build}
P="$BUILD/pushcert"
PY=${PYTHON:-/usr/bin/python3}
DGRID=$((GRID / 2))
DSAMPLES=$((SAMPLES * 2 / 5))

echo "| scene | cost (Stable) | cost (certified) | expanded (Stable) | expanded (certified: tier 0 + tier 1) | pushes (Stable) | pushes (certified) |"
echo "|---|---|---|---|---|---|---|"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
for s in cases/scenes/*.json; do
  "$P" plan "$s" --json > "$T/a.json"
  "$P" plan "$s" --json --directions certified --grid "$GRID" --samples "$SAMPLES" > "$T/b.json"
  "$PY" - "$T/a.json" "$T/b.json" <<'PY'
import json, sys
a, b = [json.load(open(f)) for f in sys.argv[1:3]]
assert a["verified"] and b["verified"]
print("| %s | %s | %s | %s | %s (%s) | %d | %d |" % (a["scene"], a["cost"], b["cost"], a["expanded"], b["expanded"],
      " + ".join(str(n) for n in b["expanded_per_tier"]), len(a["segments"]), len(b["segments"])))
PY
done
echo
echo "| part | line contacts | controllable sets (Stable / certified) | STLC sets (Stable / certified) | best margin (Stable / certified) |"
echo "|---|---|---|---|---|"
for f in cases/*.json cases/library/*.json; do
  n=$("$PY" -c 'import json,sys; d=json.load(open(sys.argv[1])); print(sum(1 for c in d.get("contacts", []) if c.get("type", "line") == "line"))' "$f")
  [ "$n" -ge 1 ] && [ "$n" -le 8 ] || continue
  "$P" certify "$f" --sets all --json > "$T/a.json" 2>/dev/null || continue
  "$P" certify "$f" --sets all --json --directions certified --grid "$GRID" --samples "$SAMPLES" > "$T/b.json" 2>/dev/null
  "$P" design "$f" --json --bits "$BITS" > "$T/da.json" 2>/dev/null || echo '{}' > "$T/da.json"
  "$P" design "$f" --json --bits "$BITS" --directions certified --grid "$DGRID" --samples "$DSAMPLES" \
    > "$T/db.json" 2>/dev/null || echo '{}' > "$T/db.json"
  "$PY" - "$T/a.json" "$T/b.json" "$T/da.json" "$T/db.json" <<'PY'
import json, sys
a, b, da, db = [json.load(open(f)) for f in sys.argv[1:5]]
def counts(d):
    return sum(s["controllable"] for s in d["sets"]), sum(s["stlc"] for s in d["sets"]), len(d["sets"])
def best(d):
    for key in ("stlc", "controllable"):
        if d.get(key):
            return "%s %s" % (key if key == "stlc" else "ctrl", d[key][0]["friction_margin"])
    return "none"
ca, cb = counts(a), counts(b)
print("| %s | %d | %d / %d | %d / %d | %s / %s |" % (a["case"], max(len(s["contacts"]) for s in a["sets"]),
      ca[0], cb[0], ca[1], cb[1], best(da), best(db)))
PY
done
