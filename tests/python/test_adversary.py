"""pushcert.probe and pushcert.map against `pushcert probe --json` and `pushcert map`,
and the GIL released while a map runs."""

from fractions import Fraction
import json
import threading
import time

import numpy as np
import pytest

import pushcert
from conftest import CASES, CASES_DIR, case_id, cli_json, run_cli

FAST = ("--samples", "400", "--evaluations", "300")


def probe_cases():
    # For every bundled case, its first line contact, probed at one extremal
    # direction of Stable's region (in it, so not refuted unless a finding) and at the
    # twist (0, 1, 1) and the translation (1, 0), mostly outside it.
    out = []
    for path in CASES:
        doc = cli_json("stable", path, "--json")
        lines = [c for c in doc["contacts"] if c["type"] == "line" and c["composite_friction_cone"]["halfspaces"]]
        if not lines:
            continue
        c = lines[0]
        out.append((path, c["id"], {"direction": (0, 1, 1)}, ["--direction", "0,1,1"]))
        out.append((path, c["id"], {"translation": (1, 0)}, ["--translation", "1,0"]))
        if c["extremal_directions"]:
            v = c["extremal_directions"][0]["v"]
            out.append((path, c["id"], {"direction": tuple(Fraction(x) for x in v)}, ["--direction", ",".join(v)]))
    return out


PROBES = probe_cases()


@pytest.mark.parametrize("path,contact,kwargs,flags", PROBES,
                         ids=[f"{case_id(p)}-{c}-{f[0][2:]}-{f[1]}" for p, c, _, f in PROBES])
def test_probe_equals_the_command_lines_json(path, contact, kwargs, flags):
    case = pushcert.load_case(path)
    cli = cli_json("probe", path, "--contact", contact, *flags, *FAST, "--json")
    result = pushcert.probe(case, contact, samples=400, evaluations=300, **kwargs)
    assert pushcert.to_json(result) == cli
    assert all(isinstance(w, Fraction) for w in result["witness"]["weights"])
    if result["verdict"] == "refuted":
        assert sum(result["witness"]["weights"]) == 1
        assert pushcert.check(result, case).established


def test_probe_by_rotation_center_is_the_twist_of_the_command_line(square):
    result = pushcert.probe(square, "bottom", cor=(-1, 0), sense="ccw", samples=400, evaluations=300)
    cli = cli_json("probe", square.source, "--contact", "bottom", "--cor=-1,0", "--sense", "ccw", *FAST, "--json")
    assert pushcert.to_json(result) == cli
    assert result["direction"] == (0, 1, 1)  # (y, -x, 1) for the center (-1, 0), ccw


def test_probe_rejects_bad_contacts_and_directions(square):
    with pytest.raises(pushcert.InputError) as e:
        pushcert.probe(square, "nowhere", direction=(1, 0, 0))
    assert e.value.path == "contact" and "no contact with id 'nowhere'" in e.value.reason
    code, _, err = run_cli("probe", square.source, "--contact", "nowhere", "--direction", "1,0,0")
    assert code == 2 and e.value.reason in err
    with pytest.raises(pushcert.InputError) as e:
        pushcert.probe(square, "bottom", direction=(0, 0, 0))
    assert e.value.path == "direction" and e.value.reason == "the zero twist is not a direction"
    with pytest.raises(pushcert.InputError):
        pushcert.probe(square, "bottom", direction=(1, 0, 0), translation=(1, 0))
    with pytest.raises(pushcert.InputError):
        pushcert.probe(square, "bottom", cor=(1, 0))
    with pytest.raises(pushcert.InputError) as e:
        pushcert.probe(square, "bottom", direction=(1, "x", 0))
    assert e.value.path == "direction[1]"
    tip = pushcert.load_case(f"{CASES_DIR}/l_shape.json")
    points = [i for i, t in tip.contacts if t != "line"]
    if points:
        with pytest.raises(pushcert.InputError) as e:
            pushcert.probe(tip, points[0], direction=(1, 0, 0))
        assert "is not a line contact" in e.value.reason


MAP = dict(grid=12, samples=300, translations=16)
MAP_FLAGS = ("--grid", "12", "--samples", "300", "--translations", "16")
# Every bundled case with a line contact that has a friction cone to map against: its
# first such contact.
MAPPED = list(dict.fromkeys((path, contact) for path, contact, _, _ in PROBES))


@pytest.mark.parametrize("path,contact", MAPPED, ids=[f"{case_id(p)}-{c}" for p, c in MAPPED])
def test_map_equals_the_command_lines_map_json(path, contact, tmp_path):
    case = pushcert.load_case(path)
    code, _, err = run_cli("map", path, "--contact", contact, "-o", str(tmp_path), *MAP_FLAGS)
    assert code == 0, err
    with open(tmp_path / "map.json") as f:
        cli = json.load(f)
    result = pushcert.map(case, contact, **MAP)
    got = pushcert.to_json({k: v for k, v in result.items() if not isinstance(v, np.ndarray)})
    # Thread time is measured, not computed: the one field that differs between runs.
    assert got.pop("seconds").keys() == cli.pop("seconds").keys()
    assert got == cli
    for sense in ("ccw", "cw"):
        classes = result[f"{sense}_class"]
        assert classes.shape == (12, 12) and result[f"{sense}_slack"].shape == (12, 12)
        # Row 0 of the array is the lowest y: the last of the JSON's rows.
        assert ["".join(row) for row in classes[::-1]] == cli[f"{sense}_rows"]
    assert int((result["ccw_class"] == "S").sum() + (result["cw_class"] == "S").sum()) + \
        cli["translations"]["in_stable"] == cli["in_stable"]


def test_map_with_a_window_and_bad_arguments(square):
    result = pushcert.map(square, "bottom", grid=4, samples=100, translations=0, window=(-4, -4, 8))
    assert result["window"] == (-4, -4, 8)
    with pytest.raises(pushcert.InputError) as e:
        pushcert.map(square, "bottom", window=(0, 0, -1))
    assert e.value.path == "window"
    with pytest.raises(pushcert.InputError) as e:
        pushcert.map(square, "bottom", grid=0)
    assert e.value.path == "grid"


def test_a_map_in_one_thread_lets_another_thread_run():
    # A map of about a second in a thread; meanwhile the main thread calls stable again
    # and again. Were the GIL held during the map, no call of the main thread could
    # start and end inside the map's call.
    square = pushcert.load_case(f"{CASES_DIR}/square.json")
    window = {}

    def run_map():
        window["start"] = time.monotonic()
        window["result"] = pushcert.map(square, "bottom", grid=100, samples=2000, translations=60, threads=1)
        window["end"] = time.monotonic()

    thread = threading.Thread(target=run_map)
    thread.start()
    done = []
    while thread.is_alive():
        t0 = time.monotonic()
        pushcert.stable(square)
        done.append((t0, time.monotonic()))
    thread.join()
    assert window["result"]["directions"] == 2 * 100 * 100 + 60
    inside = [d for d in done if window["start"] < d[0] and d[1] < window["end"]]
    assert window["end"] - window["start"] > 0.2, "the map was too short to tell"
    assert len(inside) >= 10, f"{len(inside)} calls inside a map of {window['end'] - window['start']:.2f} s"


def test_calls_from_several_threads_give_the_serial_results():
    # The GIL is released while the library computes, so these calls really overlap:
    # the library has no global mutable state, and each result equals the serial one.
    from concurrent.futures import ThreadPoolExecutor
    paths = CASES[:12]

    def work(path):
        case = pushcert.load_case(path)
        return (pushcert.stable_document(case), pushcert.certify_document(case),
                pushcert.to_json(pushcert.design(case, bits=4)))

    serial = [work(p) for p in paths]
    with ThreadPoolExecutor(max_workers=4) as pool:
        threaded = list(pool.map(work, paths))
    assert threaded == serial
