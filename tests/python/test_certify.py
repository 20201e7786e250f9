"""pushcert.certify and pushcert.check against `pushcert certify --json` and
pushcert-check: the same documents on every bundled case, every certificate
established by the independent checker, tampered ones rejected."""

import copy
import json

import pytest

import pushcert
from conftest import CASES, case_id, cli_error, cli_json, run_cli


@pytest.mark.parametrize("path", CASES, ids=case_id)
def test_certify_equals_the_command_lines_json_and_every_certificate_checks(path):
    case = pushcert.load_case(path)
    cli = cli_json("certify", path, "--json")
    assert pushcert.certify_document(case) == cli
    verdicts = pushcert.certify(case)
    entries = [("line", s) for s in cli["sets"]] + [("point", s) for s in cli["point_sets"]]
    assert len(verdicts) == len(entries)
    for v, (kind, s) in zip(verdicts, entries):
        assert v.kind == kind
        assert v.contacts == tuple(s["contacts"])
        assert (v.controllable, v.small_time_accessible, v.stlc) == (
            s["controllable"], s["small_time_accessible"], s["stlc"])
        assert v.certificate == s["certificate"]
        result = pushcert.check(v.certificate, case)
        assert result.established, result.message
        assert result.code == 0


@pytest.mark.parametrize("name", ["square.json", "triangle.json", "legs.json", "l_shape.json"])
def test_all_sets_and_one_set_equal_the_command_line(name):
    from conftest import CASES_DIR
    path = f"{CASES_DIR}/{name}"
    case = pushcert.load_case(path)
    assert pushcert.certify_document(case, "all") == cli_json("certify", path, "--sets", "all", "--json")
    ids = case.line_contacts[:2]
    assert pushcert.certify_document(case, [ids]) == cli_json("certify", path, "--set", ",".join(ids), "--json")


def test_the_square_pushed_on_opposite_edges_is_stlc(square):
    # Theorem 7: the interior pure forces of bottom and top positively span the plane of
    # pure forces, so the set is STLC; either edge alone rotates both ways but cannot
    # push back (not STLC).
    by_set = {v.contacts: v for v in pushcert.certify(square)}
    assert by_set[("bottom", "top")].stlc is True
    assert by_set[("bottom",)].controllable is True and by_set[("bottom",)].stlc is False


def test_a_tampered_certificate_is_rejected_by_the_checker(square):
    v = next(v for v in pushcert.certify(square) if v.contacts == ("bottom", "top"))
    assert pushcert.check(v.certificate, square)
    # The controllability witness's first direction replaced by a rotation about the
    # COF, which is not in Stable's region of the bottom edge (its extreme rays are
    # (-1, 2, 0), (1, 2, 0), (0, 3, 1), (0, 3, -1): every one has vy > 0).
    tampered = copy.deepcopy(v.certificate)
    tampered["controllability"]["v1"]["v"] = ["0", "0", "1"]
    result = pushcert.check(tampered, square)
    assert not result and result.code in (2, 3), result
    # The STLC witness's weights changed: the pairs no longer cancel.
    tampered = copy.deepcopy(v.certificate)
    tampered["stlc"]["pairs"][0]["plus"] = ["2", "0", "0", "0"]
    assert pushcert.check(tampered, square).code in (2, 3)
    # The certificate checked against another case: the checker names the wrong case.
    other = pushcert.load_case(square.source.replace("square.json", "triangle.json"))
    assert pushcert.check(v.certificate, other).code == 4
    # Not JSON at all: malformed.
    assert pushcert.check("{", square).code == 2


def test_check_reads_certificate_files(square, tmp_path):
    v = pushcert.certify(square)[0]
    cert = tmp_path / "bottom.cert.json"
    cert.write_text(json.dumps(v.certificate))
    assert pushcert.check(cert, square).established
    code, out, err = run_cli("certify", square.source, "-o", str(tmp_path / "out"))
    assert code == 0, err


def test_bad_sets_raise_input_error_with_the_command_lines_reason(square):
    with pytest.raises(pushcert.InputError) as e:
        pushcert.certify(square, [["bottom", "nowhere"]])
    assert e.value.path == "sets[0]"
    assert e.value.reason == 'no contact with id "nowhere"'
    err = cli_error("certify", square.source, "--set", "bottom,nowhere")
    assert err.endswith(f": --set: {e.value.reason}\n")
    with pytest.raises(pushcert.InputError) as twice:
        pushcert.certify(square, [["top"], ["bottom", "bottom"]])
    assert twice.value.path == "sets[1]" and "listed twice" in twice.value.reason
    with pytest.raises(pushcert.InputError):
        pushcert.certify(square, "some")
    with pytest.raises(pushcert.InputError):
        pushcert.certify(square, ["bottom"])  # a set is a list of ids, not an id
