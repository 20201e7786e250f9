"""A sweep of the friction coefficient mu over a part's contact sets: for each mu, which
sets of line contacts make the slider small-time locally controllable (STLC, Prop. 4)
with Stable's pushes, and which are the smallest.

    PYTHONPATH=build/python python3 examples/mu_sweep.py [CASE.json] [--csv OUT.csv]

Every verdict comes with a certificate; this script has the independent checker
re-check each STLC one.
"""

import argparse
import csv
from fractions import Fraction
import json
import os
import sys

import pushcert

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_CASE = os.path.join(HERE, "..", "cases", "library", "rect_2x1.json")
MUS = [Fraction(0), Fraction(1, 10), Fraction(1, 5), Fraction(3, 10), Fraction(1, 2), Fraction(3, 4), Fraction(1),
       Fraction(3, 2)]


def sweep(path, mus):
    """Rows (mu, number of STLC sets, the smallest STLC sets) for every mu."""
    with open(path) as f:
        document = json.load(f)
    rows = []
    for mu in mus:
        document["mu"] = mu
        case = pushcert.Case.from_dict(document)
        stlc = [v for v in pushcert.certify(case, "all") if v.kind == "line" and v.stlc]
        for v in stlc:
            assert pushcert.check(v.certificate, case), v.contacts
        smallest = min((len(v.contacts) for v in stlc), default=0)
        rows.append((mu, len(stlc), [v.contacts for v in stlc if len(v.contacts) == smallest]))
    return rows


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case", nargs="?", default=DEFAULT_CASE)
    parser.add_argument("--csv", help="write the rows to this CSV file")
    args = parser.parse_args(argv)
    rows = sweep(args.case, MUS)
    print(f"{'mu':>6}  {'STLC sets':>9}  smallest")
    for mu, count, smallest in rows:
        print(f"{str(mu):>6}  {count:>9}  {' '.join('{' + ','.join(s) + '}' for s in smallest) or '-'}")
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            out = csv.writer(f)
            out.writerow(["mu", "stlc_sets", "smallest"])
            for mu, count, smallest in rows:
                out.writerow([str(mu), count, " ".join("+".join(s) for s in smallest)])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
