#!/usr/bin/env python3
"""Times `pushcert stable` (and optionally `certify`, `design`) end to end on sliders
with many vertices and on sliders with many line contacts.

Usage:
    tests/bench/slider_scale_bench.py [PUSHCERT] [--repeat K] [--sizes 100,1000,...]
                                      [--contacts 8,16,...] [--others] [--keep DIR]

PUSHCERT defaults to build/pushcert beside this checkout. For every size n the script
writes two case files: a convex, nearly regular n-gon with decimal coordinates
("1234567.89") and one with rational coordinates ("p/7", "p/11", "p/13" in turn), each
with four line contacts spread around the outline. It runs `pushcert stable CASE`,
`stable CASE --json` and `stable CASE --svg OUT` on each (best of K runs, wall clock,
the process's whole life: reading, validation, Stable, writing) and prints the times
and the fitted growth exponent (least-squares slope of log time against log n). It
then times `stable` on a 256-gon with 8 ... 256 of its edges as line contacts, and
`stable`, `certify` and `design` on n-gons with every edge a line contact, n = 8 ...
256, with the ratio t(256) / t(16). With
--others it also times `certify` and `design` on the largest slider with 2 and 4 line
contacts.

The polygons are made convex exactly (an integer convex hull of the rounded points),
so every edge is a hull edge; the vertex count printed is the count after that step.
"""

import math
import os
import resource
import subprocess
import sys
import tempfile
import time
from fractions import Fraction


def cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def convex_hull(points):
    """Andrew's monotone chain on exact integer or Fraction points, counterclockwise,
    without collinear points."""
    pts = sorted(set(points))
    if len(pts) < 3:
        return pts
    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def decimal_polygon(n):
    """A nearly regular n-gon of radius ~ 10^7 on the 0.01 grid (integers in cents)."""
    radius = 1.0e7
    pts = [(round(radius * math.cos(2 * math.pi * k / n) * 100),
            round(radius * math.sin(2 * math.pi * k / n) * 100)) for k in range(n)]
    return convex_hull(pts)


def decimal_text(cents):
    sign = "-" if cents < 0 else ""
    cents = abs(cents)
    return '"%s%d.%02d"' % (sign, cents // 100, cents % 100)


DENOMINATORS = (7, 11, 13)


def rational_polygon(n):
    """The same outline (radius ~ 10^9) with x and y rounded to multiples of 1/7, 1/11
    or 1/13 (in turn by vertex)."""
    radius = 1.0e9
    scale = 1
    for q in DENOMINATORS:
        scale *= q
    pts = []
    for k in range(n):
        q = DENOMINATORS[k % len(DENOMINATORS)]
        a = 2 * math.pi * k / n
        # Integer coordinates in units of 1/scale, for a fast exact hull.
        pts.append((round(radius * math.cos(a) * q) * (scale // q),
                    round(radius * math.sin(a) * q) * (scale // q)))
    return [(Fraction(x, scale), Fraction(y, scale)) for x, y in convex_hull(pts)]


def rational_text(f):
    return '"%d"' % f.numerator if f.denominator == 1 else '"%d/%d"' % (f.numerator, f.denominator)


def write_case(path, name, vertices, text, contact_edges):
    with open(path, "w") as out:
        out.write('{"name": "%s",\n "slider": {"vertices": [' % name)
        out.write(",".join("[%s,%s]" % (text(x), text(y)) for x, y in vertices))
        out.write(']},\n "mu": "1/2",\n "contacts": [')
        out.write(",".join('{"id": "e%d", "type": "line", "edge": %d}' % (e, e) for e in contact_edges))
        out.write("]}\n")


def spread(n, k):
    """k edge indices spread evenly around an n-gon."""
    return sorted({(i * n) // k for i in range(k)})


CPU = []  # (wall, cpu) of every best_time call, cpu = user + system of the child


def best_time(cmd, repeat):
    """Best wall-clock time of `repeat` runs; the CPU time (user + system) of the run
    with the least CPU time is recorded in CPU (the machine is shared: wall time
    includes waiting for a core)."""
    best, best_cpu = None, None
    for _ in range(repeat):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        elapsed = time.perf_counter() - start
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        if r.returncode != 0:
            sys.exit("command failed (%d): %s\n%s" % (r.returncode, " ".join(cmd), r.stderr.decode()))
        best = elapsed if best is None else min(best, elapsed)
        best_cpu = cpu if best_cpu is None else min(best_cpu, cpu)
    CPU.append((best, best_cpu))
    return best


def slope(xs, ys):
    if len(set(xs)) < 2:
        return float("nan")  # one size: no growth to fit
    lx = [math.log(x) for x in xs]
    ly = [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    num = sum((a - mx) * (b - my) for a, b in zip(lx, ly))
    den = sum((a - mx) ** 2 for a in lx)
    return num / den


def main():
    args = sys.argv[1:]
    here = os.path.dirname(os.path.abspath(__file__))
    pushcert = os.path.join(here, "..", "..", "build", "pushcert")
    repeat, keep, others = 3, None, False
    sizes = [100, 1000, 10000, 100000]
    contact_counts = [8, 16, 32, 64, 128, 256]
    i = 0
    while i < len(args):
        a = args[i]
        if a == "--repeat":
            repeat = int(args[i + 1]); i += 2
        elif a == "--sizes":
            sizes = [int(s) for s in args[i + 1].split(",")]; i += 2
        elif a == "--contacts":
            contact_counts = [int(s) for s in args[i + 1].split(",")]; i += 2
        elif a == "--keep":
            keep = args[i + 1]; i += 2
        elif a == "--others":
            others = True; i += 1
        else:
            pushcert = a; i += 1
    work = keep or tempfile.mkdtemp(prefix="slider_scale_")
    os.makedirs(work, exist_ok=True)
    svg = os.path.join(work, "out.svg")

    print("pushcert stable, best of %d, seconds (wall clock, whole process)" % repeat)
    print("%-9s %8s %9s %9s %9s %9s   %s" % ("coords", "n", "vertices", "plain", "--json", "--svg",
                                             "cpu (user+sys) plain, --json, --svg"))
    table = {}
    for kind, make, text in (("decimal", decimal_polygon, decimal_text),
                             ("rational", rational_polygon, rational_text)):
        for n in sizes:
            v = make(n)
            path = os.path.join(work, "%s_%d.json" % (kind, n))
            write_case(path, "%s-%d" % (kind, n), v, text, spread(len(v), 4))
            t = [best_time([pushcert, "stable", path], repeat),
                 best_time([pushcert, "stable", path, "--json"], repeat),
                 best_time([pushcert, "stable", path, "--svg", svg], repeat)]
            c = [cpu for _, cpu in CPU[-3:]]
            table[(kind, n)] = (len(v), t, c)
            print("%-9s %8d %9d %9.4f %9.4f %9.4f   cpu %7.4f %7.4f %7.4f" %
                  (kind, n, len(v), t[0], t[1], t[2], c[0], c[1], c[2]))
            sys.stdout.flush()
    for kind in ("decimal", "rational"):
        xs = [table[(kind, n)][0] for n in sizes]
        for col, name in enumerate(("plain", "--json", "--svg")):
            ys = [table[(kind, n)][1][col] for n in sizes]
            big = [(x, y) for x, y in zip(xs, ys) if x >= 1000]
            tail = ""
            if len(big) >= 2:
                tail = ", from 10^3 on %.2f" % slope([x for x, _ in big], [y for _, y in big])
            cs = [table[(kind, n)][2][col] for n in sizes]
            print("growth exponent %-8s %-7s wall %.2f%s; cpu %.2f" % (kind, name, slope(xs, ys), tail, slope(xs, cs)))

    print("\npushcert stable on a 256-gon (decimal), k of its edges line contacts, best of %d" % repeat)
    print("%6s %9s %9s %9s" % ("k", "plain", "--json", "--svg"))
    v = decimal_polygon(256)
    ks, times = [], []
    for k in contact_counts:
        path = os.path.join(work, "contacts_%d.json" % k)
        write_case(path, "contacts-%d" % k, v, decimal_text, spread(len(v), k))
        t = [best_time([pushcert, "stable", path], repeat),
             best_time([pushcert, "stable", path, "--json"], repeat),
             best_time([pushcert, "stable", path, "--svg", svg], repeat)]
        ks.append(k)
        times.append(t)
        c = [cpu for _, cpu in CPU[-3:]]
        print("%6d %9.4f %9.4f %9.4f   cpu %7.4f %7.4f %7.4f" % (k, t[0], t[1], t[2], c[0], c[1], c[2]))
        sys.stdout.flush()
    for col, name in enumerate(("plain", "--json", "--svg")):
        print("growth exponent in k %-7s %.2f" % (name, slope(ks, [t[col] for t in times])))

    print("\npushcert certify and design on an n-gon (decimal), every edge a line contact, best of %d"
          % repeat)
    print("%6s %9s %9s %9s   %s" % ("n", "stable", "certify", "design", "cpu stable, certify, design"))
    ns, rows = [], []
    for n in contact_counts:
        v = decimal_polygon(n)
        path = os.path.join(work, "all_edges_%d.json" % n)
        write_case(path, "all-edges-%d" % n, v, decimal_text, list(range(len(v))))
        t = [best_time([pushcert, "stable", path], repeat),
             best_time([pushcert, "certify", path], repeat),
             best_time([pushcert, "design", path], repeat)]
        c = [cpu for _, cpu in CPU[-3:]]
        ns.append(len(v))
        rows.append((t, c))
        print("%6d %9.4f %9.4f %9.4f   cpu %7.4f %7.4f %7.4f" % (len(v), t[0], t[1], t[2], c[0], c[1], c[2]))
        sys.stdout.flush()
    for col, name in enumerate(("stable", "certify", "design")):
        wall = [r[0][col] for r in rows]
        cpu = [r[1][col] for r in rows]
        ratio = ""
        if 16 in ns and 256 in ns:
            ratio = "; t(256)/t(16) wall %.1f, cpu %.1f" % (wall[ns.index(256)] / wall[ns.index(16)],
                                                            cpu[ns.index(256)] / cpu[ns.index(16)])
        print("growth exponent in n %-8s wall %.2f, cpu %.2f%s" % (name, slope(ns, wall), slope(ns, cpu), ratio))

    if others:
        n = max(sizes)
        print("\ncertify and design on the %d-gon (decimal), best of %d" % (n, repeat))
        v = decimal_polygon(n)
        for k in (2, 4):
            path = os.path.join(work, "others_%d.json" % k)
            write_case(path, "others-%d" % k, v, decimal_text, spread(len(v), k))
            for cmd in (["stable", path], ["certify", path, "--json"], ["design", path, "--json"]):
                wall = best_time([pushcert] + cmd, repeat)
                print("%-8s k=%d %9.4f   cpu %7.4f" % (cmd[0], k, wall, CPU[-1][1]))
                sys.stdout.flush()
    if not keep:
        for f in os.listdir(work):
            os.remove(os.path.join(work, f))
        os.rmdir(work)


if __name__ == "__main__":
    main()
