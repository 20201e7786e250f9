"""The two scripts of examples/ run and print what they promise."""

import csv
import os
import subprocess
import sys

from conftest import SOURCE_DIR


def run(script, *args, cwd):
    p = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "examples", script), *args], capture_output=True,
                       text=True, timeout=600, cwd=cwd, env=os.environ)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_the_mu_sweep_finds_stlc_sets_only_with_friction(tmp_path):
    out = run("mu_sweep.py", "--csv", str(tmp_path / "sweep.csv"), cwd=tmp_path)
    with open(tmp_path / "sweep.csv") as f:
        rows = list(csv.DictReader(f))
    assert [r["mu"] for r in rows] == ["0", "1/10", "1/5", "3/10", "1/2", "3/4", "1", "3/2"]
    # Without friction no push is stable in a useful way: nothing is STLC at mu = 0
    # (design says the same: nothing is controllable by Stable's pushes without friction).
    assert rows[0]["stlc_sets"] == "0"
    counts = [int(r["stlc_sets"]) for r in rows]
    assert counts[-1] > 0
    assert "STLC sets" in out


def test_the_library_conservatism_plot_is_written(tmp_path):
    out = run("library_conservatism.py", "--out", str(tmp_path / "c.png"), "--grid", "10", "--samples", "200",
              cwd=tmp_path)
    assert (tmp_path / "c.png").stat().st_size > 10000
    shares = [float(line.split()[-1]) for line in out.splitlines() if not line.startswith("wrote")]
    assert len(shares) >= 20 and all(0 <= s <= 1 for s in shares)
