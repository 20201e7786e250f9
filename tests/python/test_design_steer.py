"""pushcert.design and pushcert.steer against `pushcert design --json` and
`pushcert steer --json` on every bundled case."""

from fractions import Fraction

import pytest

import pushcert
from conftest import CASES, case_id, cli_error, cli_json

MARGINS = ("friction_margin", "friction_margin_fails_by", "cof_margin", "cof_margin_fails_by")


@pytest.mark.parametrize("path", CASES, ids=case_id)
def test_design_equals_the_command_lines_json(path):
    case = pushcert.load_case(path)
    cli = cli_json("design", path, "--json")
    result = pushcert.design(case)
    assert pushcert.to_json(result) == cli
    assert result["mu"] == Fraction(cli["mu"]) and isinstance(result["cof_limit"], Fraction)
    for key in ("controllable", "stlc"):
        for got, want in zip(result[key], cli[key]):
            for m in MARGINS:
                assert isinstance(got[m], Fraction) and got[m] == Fraction(want[m])
                # The property holds at the margin and fails beyond it.
            assert got["friction_margin"] < got["friction_margin_fails_by"]


def test_design_with_other_bits_and_cap_equals_the_command_line(square):
    assert pushcert.to_json(pushcert.design(square, bits=5, cap=1)) == cli_json(
        "design", square.source, "--bits", "5", "--cap", "1", "--json")
    with pytest.raises(pushcert.InputError) as e:
        pushcert.design(square, bits=0)
    assert e.value.path == "bits"


# Every bundled case with a controllable pair of line contacts (design's first minimal
# controllable set), steered between the poses of the README's example.
STEERABLE = []
for _path in CASES:
    _doc = cli_json("design", _path, "--json", "--cap", "1", "--bits", "1")
    if _doc["controllable"]:
        STEERABLE.append((_path, _doc["controllable"][0]["contacts"]))


@pytest.mark.parametrize("path,ids", STEERABLE, ids=[case_id(p) for p, _ in STEERABLE])
def test_steer_equals_the_command_lines_json(path, ids):
    case = pushcert.load_case(path)
    cli = cli_json("steer", path, "--set", ",".join(ids), "--from", "0,0,0", "--to=-3,1/2,90", "--json")
    result = pushcert.steer(case, ids, (0, 0, 0), (-3, Fraction(1, 2), 90))
    assert pushcert.to_json(result) == cli
    assert all(isinstance(x, Fraction) for s in result["segments"] for x in s["v"])
    assert result["landing_error"] < 1e-9


def test_steer_rejects_an_unknown_contact_and_a_set_that_is_not_controllable(square):
    with pytest.raises(pushcert.InputError) as e:
        pushcert.steer(square, ["nowhere"], (0, 0, 0), (1, 1, 0))
    assert e.value.path == "set" and e.value.reason == 'no line contact with id "nowhere"'
    assert cli_error("steer", square.source, "--set", "nowhere", "--from", "0,0,0", "--to", "1,1,0").endswith(
        f": --set: {e.value.reason}\n")
    with pytest.raises(pushcert.InputError) as e:
        pushcert.steer(square, ["bottom"], (0, 0, 0), ("1/0", 1, 0))
    assert e.value.path == "goal[0]"
