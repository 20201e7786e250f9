"""Figures with matplotlib (an optional dependency: importing this module needs it).

    import pushcert, pushcert.plot
    case = pushcert.load_case("cases/square.json")
    ax = pushcert.plot.stable_region(case, "bottom")
    ax.figure.savefig("square_bottom.png")

Every function draws on ``ax`` (a new figure's axes when None) and returns the axes.
Coordinates are converted to floats here only, for drawing.
"""

import json
import os
from typing import Any, Dict, Optional, Union

import matplotlib

if os.environ.get("MPLBACKEND") is None and not os.environ.get("DISPLAY"):
    matplotlib.use("Agg")  # no display: draw to files
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import Case, _case, stable  # noqa: E402


def _axes(ax):
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 6))
    return ax


def _slider_outline(case: Case, cof) -> Optional[np.ndarray]:
    # The polygon of the case file, moved into the slider frame (origin at the COF).
    try:
        doc = json.loads(case.text)
        vertices = doc["slider"]["vertices"]
    except (ValueError, KeyError, TypeError):
        return None
    pts = np.array([[float(_number(x)) for x in v] for v in vertices]) - np.array([float(c) for c in cof])
    return np.vstack([pts, pts[:1]])


def _number(x: Any):
    from fractions import Fraction
    return Fraction(x) if isinstance(x, str) else x


def stable_region(case: Case, contact: str, ax=None, extent: Optional[float] = None):
    """Stable's region of one line contact as rotation centers (after Fig. 11C): the
    slider (slider frame), the contact and its inward normal, the ccw and cw rotation
    centers of the extremal directions joined in their cyclic order and shaded, and the
    translation directions at the border as arrows from the COF."""
    from . import stable_document

    c = _case(case)
    regions = stable(c)
    if contact not in regions:
        from ._errors import InputError
        raise InputError(f"contact: no line contact with id '{contact}'", "contact",
                         f"no line contact with id '{contact}'")
    region = regions[contact]
    ax = _axes(ax)
    cof = stable_document(c)["center_of_friction"]
    outline = _slider_outline(c, (0, 0) if cof is None else (_number(cof[0]), _number(cof[1])))
    if outline is not None:
        ax.fill(outline[:, 0], outline[:, 1], color="0.9", edgecolor="0.3", label="slider")
    (ax_, ay_), (bx_, by_) = [(float(p[0]), float(p[1])) for p in region.endpoints]
    ax.plot([ax_, bx_], [ay_, by_], color="black", linewidth=3, label=f"contact {contact}")
    mx, my = (ax_ + bx_) / 2, (ay_ + by_) / 2
    nx, ny = (float(x) for x in region.normal)
    scale = 0.25 * max(abs(bx_ - ax_), abs(by_ - ay_), 1e-9) / max((nx * nx + ny * ny) ** 0.5, 1e-12)
    ax.annotate("", xy=(mx + nx * scale, my + ny * scale), xytext=(mx, my), arrowprops={"arrowstyle": "->"})
    ax.plot([0], [0], marker="+", color="black", markersize=12, label="COF")
    for sense, colour in (("ccw", "tab:blue"), ("cw", "tab:red")):
        cors = np.array([[float(e.cor[0]), float(e.cor[1])] for e in region.extremal if e.kind == sense])
        if len(cors) == 0:
            continue
        if len(cors) > 2:
            ax.fill(cors[:, 0], cors[:, 1], color=colour, alpha=0.2)
        ax.plot(np.append(cors[:, 0], cors[0, 0]) if len(cors) > 2 else cors[:, 0],
                np.append(cors[:, 1], cors[0, 1]) if len(cors) > 2 else cors[:, 1],
                marker="o", color=colour, label=f"{sense} rotation centers")
    size = extent or 1.0
    for e in region.extremal:
        if e.kind == "translation":
            vx, vy = float(e.v[0]), float(e.v[1])
            n = max((vx * vx + vy * vy) ** 0.5, 1e-12)
            ax.annotate("", xy=(vx / n * size, vy / n * size), xytext=(0, 0),
                        arrowprops={"arrowstyle": "->", "color": "tab:green"})
    if region.empty:
        ax.set_title(f"{c.name}, contact {contact}: no stable pushing direction")
    else:
        ax.set_title(f"{c.name}, contact {contact}: Stable's region (slider frame)")
    if extent is not None:
        ax.set_xlim(-extent, extent)
        ax.set_ylim(-extent, extent)
    ax.set_aspect("equal")
    # Beside the axes: a small region (a few rotation centers) would be hidden behind it.
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1), fontsize="small")
    return ax


_CODES = {"S": 0, "G": 1, "R": 2, "X": 3}


def conservatism_map(result: Dict[str, Any], sense: str = "ccw", ax=None):
    """A map returned by ``pushcert.map``, one sense, as classes over the window of
    rotation centers: in Stable, not refuted but missed by Stable, refuted, in Stable
    and refuted (which would be a finding)."""
    from matplotlib.colors import ListedColormap

    ax = _axes(ax)
    classes = result[f"{sense}_class"]
    codes = np.vectorize(_CODES.get)(classes) if classes.size else np.zeros(classes.shape)
    xmin, ymin, side = (float(x) for x in result["window"])
    cmap = ListedColormap(["tab:blue", "0.85", "black", "tab:red"])
    ax.imshow(codes, origin="lower", extent=(xmin, xmin + side, ymin, ymin + side), cmap=cmap, vmin=-0.5,
              vmax=3.5, interpolation="nearest")
    ax.set_title(f"{result['case']}, contact {result['contact']}, {sense}: "
                 f"Stable finds {result['share_found_by_stable']:.0%} of the not-refuted directions")
    ax.set_xlabel("x (slider frame)")
    ax.set_ylabel("y (slider frame)")
    return ax


def plan(result: Dict[str, Any], scene: Union[None, str, "os.PathLike[str]", Dict[str, Any]] = None, ax=None):
    """A plan returned by ``pushcert.plan``: the path of the COF through its poses with
    the slider's heading, and, given the scene (file or dict), its obstacles, start and
    goal (world frame)."""
    ax = _axes(ax)
    if scene is not None:
        if not isinstance(scene, dict):
            with open(os.fspath(scene), "rb") as f:
                scene = json.load(f)
        for poly in scene.get("obstacles", []):
            p = np.array([[float(_number(x)) for x in v] for v in poly])
            ax.fill(p[:, 0], p[:, 1], color="0.5")
        for key, marker in (("start", "o"), ("goal", "*")):
            if key in scene:
                x, y = (float(_number(v)) for v in scene[key][:2])
                ax.plot([x], [y], marker=marker, markersize=12, color="black", linestyle="none", label=key)
        if "workspace" in scene:
            (x0, y0), (x1, y1) = ([float(_number(v)) for v in scene["workspace"][k]] for k in ("min", "max"))
            ax.set_xlim(x0, x1)
            ax.set_ylim(y0, y1)
    poses = result["poses"]
    if len(poses):
        ax.plot(poses[:, 0], poses[:, 1], color="tab:blue", marker=".", label="plan")
        theta = np.radians(poses[:, 2])
        ax.quiver(poses[:, 0], poses[:, 1], np.cos(theta), np.sin(theta), color="tab:blue", width=0.003)
    ax.set_title(f"{result['scene']}: {result['status']}" + (f", cost {result['cost']}" if "cost" in result else ""))
    ax.set_aspect("equal")
    ax.legend(loc="best", fontsize="small")
    return ax
