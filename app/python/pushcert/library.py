"""The results database of a part library, as tables (docs/python.md, "Part libraries").

``pushcert batch`` and ``pushcert merge`` write ``OUT/library.sqlite`` beside the index;
its schema is docs/reports.md, "The results database". This reads it read-only with
Python's own sqlite3 module, so it needs nothing of the extension module.
"""

import os
import sqlite3
import urllib.parse
from typing import Any, Dict, List, Optional

from ._errors import InputError

TABLES = ("parts", "contacts", "contact_sets", "set_members", "meta")


def _database(out: str) -> str:
    path = os.path.join(out, "library.sqlite") if os.path.isdir(out) else out
    if not os.path.isfile(path):
        raise InputError(f"{path}: no results database there (pushcert batch or merge writes OUT/library.sqlite)",
                         "out", "no results database")
    return path


def _connect(path: str) -> sqlite3.Connection:
    # Read-only: a library being written is never changed by reading it.
    return sqlite3.connect("file:" + urllib.parse.quote(os.path.abspath(path)) + "?mode=ro", uri=True)


def library(out: str, dataframes: Optional[bool] = None) -> Dict[str, Any]:
    """The tables of the results database of ``out`` (a batch's output folder, or the
    ``.sqlite`` file): a dict from each of "parts", "contacts", "contact_sets",
    "set_members" and "meta" to a pandas DataFrame (``dataframes=True``, or by default
    when pandas can be imported) or to a list of dicts, one per row, column name to
    value (``dataframes=False``, or without pandas). Rows come in the order of the
    tables' keys. Raises ``InputError`` (path "out") when there is no database, and
    ``ImportError`` when ``dataframes=True`` and pandas is missing.

        >>> lib = pushcert.library("out/library")
        >>> parts = lib["parts"]
        >>> parts[parts.stlc == 0].part          # parts whose contacts together are not STLC
    """
    path = _database(out)
    if dataframes is None:
        try:
            import pandas  # noqa: F401
            dataframes = True
        except ImportError:
            dataframes = False
    with _connect(path) as db:
        if dataframes:
            import pandas
            return {t: pandas.read_sql_query(f"SELECT * FROM {t}", db) for t in TABLES}
        db.row_factory = sqlite3.Row
        return {t: [dict(r) for r in db.execute(f"SELECT * FROM {t}")] for t in TABLES}


def query(out: str, sql: str, parameters: Any = ()) -> List[Dict[str, Any]]:
    """The rows of ``sql`` (one statement, with ``?`` parameters) on the results
    database of ``out``, as a list of dicts: what ``pushcert query OUT "SQL" --json``
    prints. Raises ``InputError`` (path "sql") with SQLite's message on a bad query."""
    path = _database(out)
    with _connect(path) as db:
        db.row_factory = sqlite3.Row
        try:
            return [dict(r) for r in db.execute(sql, parameters)]
        except sqlite3.Error as e:
            raise InputError(f"the query: {e}", "sql", str(e)) from None
