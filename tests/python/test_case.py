"""Reading cases: load_case and Case.from_dict read as the command line reads, and bad
input raises InputError with the command line's path, reason and message."""

from fractions import Fraction
import json
import os

import pytest

import pushcert
from conftest import CASES, CASES_DIR, case_id, cli_error, cli_json


@pytest.mark.parametrize("path", CASES, ids=case_id)
def test_every_bundled_case_reads_and_from_dict_gives_the_same_case(path):
    case = pushcert.load_case(path)
    with open(path) as f:
        again = pushcert.Case.from_dict(json.load(f))
    # The fingerprint is the SHA-256 of the canonical text of the values read: the same
    # case from a file and from a dict.
    assert again.fingerprint == case.fingerprint
    assert again.mu == case.mu and isinstance(case.mu, Fraction)
    assert again.contacts == case.contacts
    doc = cli_json("certify", path, "--json")
    assert case.fingerprint == doc["case_fingerprint"]
    assert case.name == doc["case"]


def test_from_dict_takes_fractions_and_reads_floats_as_their_decimal_text(square):
    with open(os.path.join(CASES_DIR, "square.json")) as f:
        d = json.load(f)
    d["mu"] = Fraction(1, 2)
    assert pushcert.Case.from_dict(d).fingerprint == square.fingerprint
    d["mu"] = 0.1  # read as 1/10, as a JSON number 0.1 in a case file
    assert pushcert.Case.from_dict(d).mu == Fraction(1, 10)


# Bad cases, each with the JSON path the reader names.
BAD = [
    ({"name": "x"}, "slider"),
    ({"name": "x", "slider": {"vertices": [[0, 0], [1, 0], [0, 1]]}, "mu": "-1", "contacts": []}, "mu"),
    ({"name": "x", "slider": {"vertices": [[0, 0], [1, 0], [0, 1]]}, "mu": "1/2",
      "contacts": [{"id": "a", "type": "line", "edge": 7}]}, "contacts[0].edge"),
    ({"name": "x", "slider": {"vertices": [[0, 0], [1, 0], [0, 1]]}, "mu": "1/2", "colour": "red",
      "contacts": []}, "colour"),
    ({"name": "x", "slider": {"vertices": [[0, 0], [1, 0], [0, "1/0"]]}, "mu": "1/2", "contacts": []},
     "slider.vertices[2][1]"),
]


@pytest.mark.parametrize("document,path", BAD, ids=[p for _, p in BAD])
def test_a_bad_case_raises_input_error_with_the_command_lines_path_and_message(document, path, tmp_path):
    file = tmp_path / "bad.json"
    file.write_text(json.dumps(document))
    with pytest.raises(pushcert.InputError) as e:
        pushcert.Case.from_dict(document)
    assert isinstance(e.value, ValueError)
    assert e.value.path == path
    assert str(e.value) == f"{path}: {e.value.reason}"
    # The command line prints the same message after the file name.
    err = cli_error("stable", str(file))
    assert err == f"pushcert: error: {file}: {e.value}\n"
    with pytest.raises(pushcert.InputError) as from_file:
        pushcert.load_case(file)
    assert (from_file.value.path, from_file.value.reason) == (e.value.path, e.value.reason)


def test_a_missing_file_raises_input_error_with_an_empty_path(tmp_path):
    missing = tmp_path / "missing.json"
    with pytest.raises(pushcert.InputError) as e:
        pushcert.load_case(missing)
    assert e.value.path == ""
    assert cli_error("stable", str(missing)) == f"pushcert: error: {missing}: {e.value}\n"


def test_something_that_is_not_a_case_is_a_type_error():
    with pytest.raises(TypeError):
        pushcert.Case.from_dict([1, 2])
    with pytest.raises(TypeError):
        pushcert.stable(42)
