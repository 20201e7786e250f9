#!/usr/bin/env python3
"""The wall and CPU time of `pushcert enlarge CASE --contact ID` (the default, boundary
method) over every line contact of cases/library: the best of REPEAT runs per contact,
then the medians (docs/performance.md, "Certified regions at the speed of Stable"). The
CPU time is the child's user + system time. Not a test: run it by hand,

    python3 tests/bench/enlarge_time.py build/pushcert [REPEAT]
"""

import glob
import json
import os
import resource
import statistics
import subprocess
import sys
import time

pushcert = os.path.abspath(sys.argv[1])
repeat = int(sys.argv[2]) if len(sys.argv) > 2 else 1
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
rows = []
for case in sorted(glob.glob(os.path.join(root, "cases/library/*.json"))):
    for c in json.load(open(case)).get("contacts", []):
        if c.get("type", "line") != "line":
            continue
        best = None
        for _ in range(repeat):
            r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
            start = time.perf_counter()
            p = subprocess.run([pushcert, "enlarge", case, "--contact", c["id"]], capture_output=True)
            wall = time.perf_counter() - start
            r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
            if p.returncode != 0:
                sys.exit(f"{case} {c['id']}: exit {p.returncode}: {p.stderr.decode()}")
            if best is None or wall < best[0]:
                best = (wall, cpu)
        rows.append(best)
wall = [r[0] for r in rows]
cpu = [r[1] for r in rows]
print(f"{len(rows)} line contacts: wall median {1000 * statistics.median(wall):.0f} ms (max {1000 * max(wall):.0f} ms), "
      f"CPU median {1000 * statistics.median(cpu):.0f} ms")
