"""The DXF drawings of `pushcert certify --dxf` read by an independent reader: ezdxf
(Debian's python3-ezdxf), its recover loader and audit. Each drawing must load with no
audit error, every entity must lie on a layer of the layer table, and the layers must
hold what the export says (docs/export.md). ezdxf's audit also "fixes" the OBJECTS
section that dxflib writes without owner handles; those fixes are counted, not errors.
With a third argument the first drawing is also rendered to a PNG there (ezdxf's
drawing add-on with matplotlib), for a person to look at.

Usage: dxf_ezdxf_audit.py PUSHCERT CASES_DIR WORK_DIR [PNG]
"""
import os
import subprocess
import sys

import ezdxf
from ezdxf import recover


def main():
    pushcert, cases, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    parts = os.path.join(work, "parts")
    subprocess.run([pushcert, "import", os.path.join(cases, "cad", "fixture_parts.dxf"), "--mu", "1/4", "-o", parts],
                   check=True, capture_output=True)
    inputs = [os.path.join(cases, "square.json"), os.path.join(cases, "l_shape.json")]
    inputs += sorted(os.path.join(parts, f) for f in os.listdir(parts) if f.endswith(".json"))
    failures = 0
    for case in inputs:
        out = os.path.join(work, os.path.basename(case)[:-5] + ".dxf")
        subprocess.run([pushcert, "certify", case, "--dxf", out], check=True, capture_output=True)
        doc, auditor = recover.readfile(out)
        layers = {layer.dxf.name for layer in doc.layers}
        off_table = [e for e in doc.modelspace() if e.dxf.layer not in layers]
        outlines = [e for e in doc.modelspace() if e.dxf.layer == "PUSHCERT_PART_OUTLINE" and e.dxftype() != "TEXT"]
        ok = doc.dxfversion == "AC1015" and not auditor.errors and not off_table and len(outlines) == 1
        failures += not ok
        print(f"{'ok' if ok else 'FAILED'} {os.path.basename(out)}: {doc.dxfversion}, {len(auditor.errors)} errors, "
              f"{len(auditor.fixes)} fixes, {len(list(doc.modelspace()))} entities")
        for e in auditor.errors:
            print("  error:", e.message)
    if len(sys.argv) > 4:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from ezdxf.addons.drawing import Frontend, RenderContext
        from ezdxf.addons.drawing.matplotlib import MatplotlibBackend
        doc = ezdxf.readfile(os.path.join(work, os.path.basename(inputs[0])[:-5] + ".dxf"))
        fig = plt.figure(figsize=(16, 6), dpi=110)
        Frontend(RenderContext(doc), MatplotlibBackend(fig.add_axes([0, 0, 1, 1]))).draw_layout(doc.modelspace(), finalize=True)
        fig.savefig(sys.argv[4], facecolor="white")
    print(f"{len(inputs) - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
