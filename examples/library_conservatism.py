"""The conservatism of Stable across the part library: for every part of cases/library/
and each of its line contacts, the share of the directions the adversary could not
refute (a small conservatism map) that Stable's region contains, as a bar plot.

    PYTHONPATH=build/python python3 examples/library_conservatism.py [--out FIG.png] [--grid N]

A share of 1 would mean Stable finds every direction the search could not refute; the
rest is what Stable leaves on the table (docs/adversary.md). Not refuted is the outcome
of a search, not a proof.
"""

import argparse
import glob
import os
import sys

import pushcert

HERE = os.path.dirname(os.path.abspath(__file__))
LIBRARY = os.path.join(HERE, "..", "cases", "library")


def shares(library, grid, samples, per_part):
    """(part, contact, share found by Stable) for the first `per_part` line contacts with a
    friction cone of every part."""
    out = []
    for path in sorted(glob.glob(os.path.join(library, "*.json"))):
        case = pushcert.load_case(path)
        mapped = 0
        for contact, region in pushcert.stable(case).items():
            if mapped == per_part:
                break
            if not region.document["composite_friction_cone"]["halfspaces"]:
                continue  # nothing to map against (a contact without friction cone)
            mapped += 1
            m = pushcert.map(case, contact, grid=grid, samples=samples, translations=36)
            assert m["stable_directions_refuted"] == 0, (case.name, contact)
            out.append((case.name, contact, m["share_found_by_stable"]))
    return out


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--library", default=LIBRARY)
    parser.add_argument("--out", default="library_conservatism.png")
    parser.add_argument("--grid", type=int, default=24)
    parser.add_argument("--samples", type=int, default=400)
    parser.add_argument("--contacts", type=int, default=1, help="line contacts per part (default 1)")
    args = parser.parse_args(argv)
    kept = shares(args.library, args.grid, args.samples, args.contacts)
    for part, contact, share in kept:
        print(f"{part:>24} {contact:>8}  {share:.3f}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 0.3 * len(kept) + 1.5))
    labels = [f"{p} / {c}" for p, c, _ in kept]
    ax.barh(range(len(kept)), [s for _, _, s in kept], color="tab:blue")
    for i, (_, _, share) in enumerate(kept):  # the value beside each bar: a share of 0 shows too
        ax.text(min(share, 0.9) + 0.01, i, f"{share:.2f}", va="center", fontsize="x-small")
    ax.set_yticks(range(len(kept)))
    ax.set_yticklabels(labels, fontsize="small")
    ax.invert_yaxis()
    ax.set_xlim(0, 1)
    ax.set_xlabel("share of the not-refuted directions that Stable finds")
    ax.set_title(f"Conservatism of Stable across the part library ({args.grid} x {args.grid} centers per sense)",
                 fontsize="medium")
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
