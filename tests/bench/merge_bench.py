#!/usr/bin/env python3
"""The merge and the index at scale (docs/performance.md, "Merging many shards").

Makes the output of a sharded batch of PARTS parts in SHARDS shards written into one
folder, as a Slurm job array leaves it, from a real run: a real `pushcert batch` of a
generated library of 100 parts gives the rows, summaries and database rows, which are
repeated under new part names (part i is real part i mod 100) into the shard records
(shard-K-of-N.json), the part folders (a summary.json each: what merge checks is
there) and the shards' databases (shard-K-of-N.sqlite). Then times `pushcert merge OUT
-o OUT` (wall time and peak memory, from /usr/bin/time), and how long Debian's
chromium (headless) takes to load index.html and a page of rows (which bounds their
first paint). Not a test: run it by hand,

    python3 tests/bench/merge_bench.py build/pushcert PARTS [SHARDS] [WORK]
"""

import json
import os
import re
import shutil
import sqlite3
import subprocess
import sys
import time

pushcert = os.path.abspath(sys.argv[1])
parts = int(sys.argv[2])
shards = int(sys.argv[3]) if len(sys.argv) > 3 else 100
work = sys.argv[4] if len(sys.argv) > 4 else "/tmp/pushcert_merge_bench"
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)

# The real run.
lib = os.path.join(work, "real_lib")
real = os.path.join(work, "real_out")
subprocess.run([pushcert, "generate", lib, "--parts", "100", "--seed", "2026"], check=True, capture_output=True)
subprocess.run([pushcert, "batch", lib, "-o", real], check=True, capture_output=True)
names = sorted(n for n in os.listdir(real) if os.path.isfile(os.path.join(real, n, "summary.json")))
summaries = {n: json.load(open(os.path.join(real, n, "summary.json"))) for n in names}
db = sqlite3.connect(os.path.join(real, "library.sqlite"))
tables = ["parts", "contacts", "contact_sets", "set_members"]
template = {t: {n: db.execute(f"SELECT * FROM {t} WHERE part = ?", (n,)).fetchall() for n in names} for t in tables}
schema = [r[0] for r in db.execute("SELECT sql FROM sqlite_master WHERE type IN ('table', 'index') AND sql IS NOT NULL "
                                   "ORDER BY type DESC")]
db.close()

out = os.path.join(work, "out")
os.makedirs(out)
t0 = time.time()
width = max(7, len(str(parts - 1)))
source = "parts/"
records = {k: [] for k in range(shards)}
dbs = {}
for k in range(shards):
    d = sqlite3.connect(os.path.join(out, f"shard-{k}-of-{shards}.sqlite"))
    for sql in schema:
        d.execute(sql)
    d.execute("PRAGMA journal_mode=OFF")
    d.execute("PRAGMA synchronous=OFF")
    d.executemany("INSERT INTO meta VALUES (?, ?)",
                  [("format", "pushcert-results-v1"), ("source", source), ("shard", f"{k}/{shards}")])
    dbs[k] = d
for i in range(parts):
    name = f"part_{i:0{width}d}"
    real_name = names[i % len(names)]
    s = dict(summaries[real_name])
    s["part"] = name
    s["report"] = name + "/report.html"
    os.makedirs(os.path.join(out, name))
    with open(os.path.join(out, name, "summary.json"), "w") as f:
        json.dump(s, f)
    row = {key: s[key] for key in ("part", "report", "line_contacts", "controllable", "stlc", "minimal_stlc",
                                   "minimal_stlc_size", "margins", "delta_fraction", "epsilon", "all_checked")}
    row["error"] = ""
    row = {key: row[key] for key in ("part", "report", "error", "line_contacts", "controllable", "stlc",
                                     "minimal_stlc", "minimal_stlc_size", "margins", "delta_fraction", "epsilon",
                                     "all_checked")}
    k = i % shards
    records[k].append(row)
    d = dbs[k]
    for t in tables:
        rows = [(name,) + tuple(r[1:]) for r in template[t][real_name]]
        if rows:
            d.executemany(f"INSERT INTO {t} VALUES ({','.join('?' * len(rows[0]))})", rows)
for k in range(shards):
    dbs[k].commit()
    dbs[k].close()
    with open(os.path.join(out, f"shard-{k}-of-{shards}.json"), "w") as f:
        json.dump({"format": "pushcert-batch-shard-v2", "source": source, "shard": k, "shards": shards,
                   "library_parts": parts, "parts": records[k]}, f)
made = time.time() - t0
db_bytes = sum(os.path.getsize(os.path.join(out, f"shard-{k}-of-{shards}.sqlite")) for k in range(shards))
print(f"made {parts} parts in {shards} shards in {made:.1f} s ({db_bytes / 1e6:.0f} MB of shard databases)")

timing = subprocess.run(["/usr/bin/time", "-f", "%e %M", pushcert, "merge", out, "-o", out], capture_output=True,
                        text=True)
if timing.returncode != 0:
    sys.exit("merge failed: " + timing.stderr)
seconds, kb = timing.stderr.strip().splitlines()[-1].split()
pages = sum(1 for n in os.listdir(out) if n.startswith("index-page-"))
size = os.path.getsize(os.path.join(out, "index.html"))
print(f"merge: {seconds} s, peak memory {int(kb) / 1024:.0f} MB; index.html {size / 1024:.0f} KB and {pages} pages; "
      f"library.sqlite {os.path.getsize(os.path.join(out, 'library.sqlite')) / 1e6:.0f} MB")


def load_ms(target):
    """Milliseconds from the start of a page that frames `target` to the frame's load
    event (parsed, laid out, its figures in: the first paint comes before), in headless
    chromium."""
    wrapper = os.path.join(os.path.dirname(target), ".load_timing.html")
    with open(wrapper, "w") as f:
        f.write("<!DOCTYPE html><html><body><script>var t0 = performance.now();</script>"
                "<iframe style='width:1200px;height:900px' src='" + os.path.basename(target) + "' "
                "onload=\"document.body.setAttribute('data-ms', String(performance.now() - t0))\"></iframe>"
                "</body></html>")
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             f"--user-data-dir={work}/chromium", "--dump-dom"]
    dom = subprocess.run(["chromium", *flags, "file://" + wrapper], capture_output=True, text=True).stdout
    os.remove(wrapper)
    found = re.search(r'data-ms="([0-9.]+)"', dom)
    return float(found.group(1)) if found else float("nan")


if shutil.which("chromium"):
    for name in ("index.html", "index-page-0001.html"):
        times = [load_ms(os.path.join(out, name)) for _ in range(3)]
        print(f"chromium: {name} loaded in " + ", ".join(f"{t:.0f}" for t in times) + " ms (three loads)")
