#!/usr/bin/env python3
"""The certified region's two methods side by side (docs/performance.md, "Certified
regions at the speed of Stable").

For every line contact of the cases given (default: cases/library/*.json and the
bundled cases/*.json), runs

    pushcert enlarge CASE --contact ID --json                     (the default: boundary)
    pushcert enlarge CASE --contact ID --json --reference-map     (both, and the coverage)

and prints, per contact: the wall time of the first command (the median of REPEAT
runs), the reference map's share (certified / not refuted, counted cell by cell), the
share of the map's not-refuted directions that the map region's compact cone, the
boundary region's whole cone (before the compact choice) and its compact cone cover, the
extreme directions kept, and the refuted directions inside each cone. Then the medians and the
worst differences. Not a test: run it by hand (the reference maps take about 3 s per
contact),

    python3 tests/bench/region_bench.py build/pushcert [REPEAT] [CASE.json...]
"""

import glob
import json
import os
import statistics
import subprocess
import sys
import time

pushcert = os.path.abspath(sys.argv[1])
repeat = int(sys.argv[2]) if len(sys.argv) > 2 else 3
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
cases = sys.argv[3:] or sorted(glob.glob(os.path.join(root, "cases/library/*.json"))) + sorted(
    glob.glob(os.path.join(root, "cases/*.json")))


def line_contacts(path):
    doc = json.load(open(path))
    return [c["id"] for c in doc.get("contacts", []) if c.get("type", "line") == "line"]


def enlarge(case, contact, *extra):
    start = time.perf_counter()
    r = subprocess.run([pushcert, "enlarge", case, "--contact", contact, "--json", *extra], capture_output=True,
                       text=True)
    return r, time.perf_counter() - start


rows = []
print(f"{'case':24} {'contact':14} {'ms':>6} {'ref share':>9} {'ref cone':>9} {'fast all':>9} {'diff':>7} "
      f"{'fast cone':>9} {'ratio':>6} {'extreme':>8} {'refuted in':>10}")
for case in cases:
    name = os.path.splitext(os.path.basename(case))[0]
    for contact in line_contacts(case):
        times = []
        r = None
        for _ in range(repeat):
            r, t = enlarge(case, contact)
            times.append(t)
        if r.returncode != 0:
            print(f"{name:24} {contact:14} exit {r.returncode}: {r.stderr.strip().splitlines()[-1] if r.stderr else ''}")
            continue
        ms = 1000 * statistics.median(times)
        fast = json.loads(r.stdout)
        ref_run, _ = enlarge(case, contact, "--reference-map")
        if ref_run.returncode != 0:
            print(f"{name:24} {contact:14} reference exit {ref_run.returncode}")
            continue
        ref = json.loads(ref_run.stdout)["reference_map"]
        row = {
            "case": name, "contact": contact, "ms": ms, "ref_share": ref["share_certified"],
            "ref_cone": ref["map_region"]["share"], "fast_full": ref["region_found"]["share"],
            "fast_cone": ref["region"]["share"],
            "extreme": len(fast["directions"]), "found": fast["extreme_found"], "kept": fast["area_kept"],
            "refuted_in": ref["region"]["refuted_inside"], "not_refuted": ref["not_refuted"],
        }
        row["diff"] = row["fast_full"] - row["ref_share"]
        row["ratio"] = row["fast_cone"] / row["fast_full"] if row["fast_full"] > 0 else 1.0
        rows.append(row)
        print(f"{name:24} {contact:14} {ms:6.0f} {row['ref_share']:9.4f} {row['ref_cone']:9.4f} "
              f"{row['fast_full']:9.4f} {row['diff']:+7.4f} {row['fast_cone']:9.4f} {row['ratio']:6.3f} "
              f"{row['extreme']:>3} of {row['found']:<3} {row['refuted_in']:>10}", flush=True)

if rows:
    ms = [r["ms"] for r in rows]
    print(f"\n{len(rows)} line contacts; enlarge wall time median {statistics.median(ms):.0f} ms, "
          f"max {max(ms):.0f} ms")
    worst = min(rows, key=lambda r: r["diff"])
    print(f"the boundary region's coverage (before the compact choice) minus the reference share: worst {worst['diff']:+.4f} "
          f"({worst['case']} {worst['contact']}), median {statistics.median(r['diff'] for r in rows):+.4f}")
    print(f"contacts below the reference share minus 0.01: "
          f"{sum(1 for r in rows if r['diff'] < -0.01 and r['not_refuted'] > 0)}")
    low = min(rows, key=lambda r: r["ratio"])
    print(f"extreme directions: at most {max(r['extreme'] for r in rows)}; the compact cone's coverage over the "
          f"whole region's: min {low['ratio']:.4f} ({low['case']} {low['contact']}); area kept: "
          f"min {min(r['kept'] for r in rows):.4f}")
    print(f"refuted directions inside the fast cone: {sum(r['refuted_in'] for r in rows)} in all")
