"""pushcert.stable against `pushcert stable --json` on every bundled case: the document
equal as parsed JSON, and every Fraction of the regions equal to the command's exact
string."""

from fractions import Fraction

import pytest

import pushcert
from conftest import CASES, case_id, cli_json


@pytest.mark.parametrize("path", CASES, ids=case_id)
def test_stable_equals_the_command_lines_json(path):
    case = pushcert.load_case(path)
    cli = cli_json("stable", path, "--json")
    assert pushcert.stable_document(case) == cli
    regions = pushcert.stable(case)
    lines = [c for c in cli["contacts"] if c["type"] == "line"]
    assert list(regions) == [c["id"] for c in lines]
    for entry in lines:
        r = regions[entry["id"]]
        assert r.halfspaces == [tuple(Fraction(x) for x in h) for h in entry["halfspaces"]]
        assert all(isinstance(x, Fraction) for h in r.halfspaces for x in h)
        assert all(len(h) == 3 for h in r.halfspaces)
        assert r.sources == entry["halfspace_sources"]
        assert [(e.v, e.kind, e.cor) for e in r.extremal] == [
            (tuple(Fraction(x) for x in e["v"]), e["kind"],
             tuple(Fraction(x) for x in e["cor"]) if "cor" in e else None)
            for e in entry["extremal_directions"]]
        assert r.pure_force == entry["pure_force"] and r.empty == entry["empty"]
        assert r.dimension == entry["dimension"]
        assert r.document == entry


def test_the_square_has_the_papers_region(square):
    # cases/square.json: the 2x2 square, COF at its centre, mu = 1/2, pushed on the
    # bottom edge: the friction-cone-edge translations (-1, 2) and (1, 2) and the apexes
    # (-3, 0) ccw and (3, 0) cw of the step-1 wedges (the case's "expected").
    bottom = pushcert.stable(square)["bottom"]
    assert [e.v for e in bottom.extremal] == [(-1, 2, 0), (0, 3, 1), (1, 2, 0), (0, 3, -1)]
    assert [e.kind for e in bottom.extremal] == ["translation", "ccw", "translation", "cw"]
    assert [e.cor for e in bottom.extremal] == [None, (-3, 0), None, (3, 0)]
    assert bottom.pure_force == "interior" and not bottom.empty
    # Every extreme ray satisfies every half-space, exactly.
    for e in bottom.extremal:
        assert all(a * e.v[0] + b * e.v[1] + c * e.v[2] >= 0 for a, b, c in bottom.halfspaces)


def test_help_explains_the_function():
    assert "halfspaces" in pushcert.stable.__doc__ and "extremal" in pushcert.stable.__doc__
    assert "InputError" in pushcert.stable.__doc__
