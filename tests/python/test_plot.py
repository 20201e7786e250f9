"""pushcert.plot draws Stable's region, a conservatism map and a plan."""

import os

import pytest

import pushcert
from conftest import CASES_DIR

plot = pytest.importorskip("pushcert.plot")


def test_the_three_figures_are_drawn(square, tmp_path):
    ax = plot.stable_region(square, "bottom")
    ax.figure.savefig(tmp_path / "stable.png")
    m = pushcert.map(square, "bottom", grid=10, samples=200, translations=8)
    ax = plot.conservatism_map(m, "cw")
    ax.figure.savefig(tmp_path / "map.png")
    scene = os.path.join(CASES_DIR, "scenes", "fig13.json")
    ax = plot.plan(pushcert.plan(scene), scene)
    ax.figure.savefig(tmp_path / "plan.png")
    for name in ("stable.png", "map.png", "plan.png"):
        assert (tmp_path / name).stat().st_size > 5000
    with pytest.raises(pushcert.InputError):
        plot.stable_region(square, "nowhere")
