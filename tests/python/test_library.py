"""pushcert.library and pushcert.query: the results database of a batch, as pandas
DataFrames or as lists of dicts, the same rows as ``pushcert query``."""

import json
import os

import pytest

import pushcert
from conftest import CASES_DIR, run_cli


@pytest.fixture(scope="module")
def out(tmp_path_factory):
    d = tmp_path_factory.mktemp("library") / "out"
    code, _, err = run_cli("batch", os.path.join(CASES_DIR, "library"), "-o", str(d))
    assert code == 0, err
    return str(d)


def test_the_tables_come_as_lists_of_dicts_without_pandas(out):
    lib = pushcert.library(out, dataframes=False)
    assert set(lib) == {"parts", "contacts", "contact_sets", "set_members", "meta"}
    assert len(lib["parts"]) == 24
    assert len(lib["contact_sets"]) == 209
    square = [p for p in lib["parts"] if p["part"] == "rect_2x1"][0]
    assert square["status"] == "certified" and square["stlc"] == 1
    meta = {m["key"]: m["value"] for m in lib["meta"]}
    assert meta["format"] == "pushcert-results-v1"


def test_the_tables_come_as_dataframes_with_pandas(out):
    pandas = pytest.importorskip("pandas")
    lib = pushcert.library(out)
    assert isinstance(lib["parts"], pandas.DataFrame)
    assert len(lib["parts"]) == 24
    # The same rows as the lists: the best margin of each part, exactly as text.
    sets = lib["contact_sets"]
    margins = sets[sets.friction_margin.notna()]
    rows = pushcert.library(out, dataframes=False)["contact_sets"]
    assert sorted(margins.friction_margin_exact) == sorted(
        r["friction_margin_exact"] for r in rows if r["friction_margin"] is not None)


def test_a_query_gives_the_command_lines_rows(out):
    sql = "SELECT part, line_contacts, stlc FROM parts ORDER BY part"
    code, text, err = run_cli("query", out, sql, "--json")
    assert code == 0, err
    assert pushcert.query(out, sql) == json.loads(text)
    assert pushcert.query(os.path.join(out, "library.sqlite"), "SELECT count(*) AS n FROM parts WHERE stlc = ?", (1,))[0]["n"] \
        == sum(1 for r in json.loads(text) if r["stlc"] == 1)


def test_a_missing_database_or_a_bad_query_is_an_input_error(out, tmp_path):
    with pytest.raises(pushcert.InputError) as e:
        pushcert.library(str(tmp_path))
    assert e.value.path == "out"
    with pytest.raises(pushcert.InputError) as e:
        pushcert.query(out, "SELEC 1")
    assert e.value.path == "sql" and "syntax error" in e.value.reason
    with pytest.raises(pushcert.InputError):
        pushcert.query(out, "DELETE FROM parts")  # read-only
    assert len(pushcert.library(out, dataframes=False)["parts"]) == 24
