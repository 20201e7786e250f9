"""pushcert.simulate against `pushcert simulate --json`: the same document, the
trajectory as numpy arrays, a probe's witness as feet, and bad input as InputError."""

from fractions import Fraction
import os

import numpy as np
import pytest

import pushcert
from conftest import CASES_DIR, cli_json

SQUARE = os.path.join(CASES_DIR, "square.json")


def test_the_document_is_the_command_lines_with_numpy_arrays():
    doc = pushcert.simulate(SQUARE, "bottom", direction=(0, 3, 1), random_feet=5, seed=3, distance=1)
    cli = cli_json("simulate", SQUARE, "--contact", "bottom", "--direction", "0,3,1", "--feet", "random:5",
                   "--seed", "3", "--distance", "1", "--json")
    for key in ("stuck", "max_slip", "max_rotation", "max_separation", "max_drift", "steps", "dt", "feet_source"):
        assert doc[key] == cli[key], key
    assert doc["feet"] == [tuple(Fraction(x) for x in f) for f in cli["feet"]]
    assert doc["direction"] == (0, 3, 1)
    t = doc["trajectory"]
    frames = len(cli["trajectory"]["time"])
    assert t["time"].shape == (frames,)
    assert t["slider_pose"].shape == (frames, 3)
    assert t["foot_force"].shape == (frames, 2 * len(doc["feet"]))
    assert t["foot_force_cap"].shape == (len(doc["feet"]),)
    np.testing.assert_array_equal(t["slip"], np.array(cli["trajectory"]["slip"]))
    assert doc["stuck"]


def test_a_probe_witness_slips_and_explicit_feet_stick():
    cert = pushcert.probe(SQUARE, "bottom", cor=(Fraction(-11, 10), -1), sense="ccw", samples=1500, evaluations=3000)
    assert cert["verdict"] == "refuted"
    doc = pushcert.simulate(SQUARE, "bottom", cor=(Fraction(-11, 10), -1), sense="ccw", witness=cert)
    assert not doc["stuck"]
    assert doc["max_drift"] > 10 * doc["tolerance"]
    up = pushcert.simulate(SQUARE, "bottom", translation=(0, 1), feet=[(Fraction(1, 2), 0, 1), ("-1/2", 0, 1)])
    assert up["stuck"]
    assert up["feet"] == [(Fraction(1, 2), 0, 1), (Fraction(-1, 2), 0, 1)]


def test_bad_feet_raise_input_error_naming_the_field():
    with pytest.raises(pushcert.InputError) as e:
        pushcert.simulate(SQUARE, "bottom", translation=(0, 1), feet=[(Fraction(1, 2), 0, 1), (Fraction(-1, 4), 0, 1)])
    assert e.value.path == "feet"
    assert "weighted mean" in e.value.reason
    with pytest.raises(pushcert.InputError) as e:
        pushcert.simulate(SQUARE, "bottom", translation=(0, 0), random_feet=3)
    assert e.value.path == "translation"
    with pytest.raises(pushcert.InputError):
        pushcert.simulate(SQUARE, "bottom", translation=(0, 1), random_feet=3, feet=[(0, 0, 1)])
