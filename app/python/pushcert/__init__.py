"""pushcert: exact formal analysis of robotic pushing (Lynch and Mason 1996), from Python.

The same library as the ``pushcert`` command line (docs/python.md): every function
reads its input as the command reads it, calls the same C++ functions and returns the
same results as the command's ``--json`` document. Exact numbers are
``fractions.Fraction`` (floats only where a field is documented as one: times, slacks,
poses along a plan); geometry is in the slider frame (origin at the center of
friction) unless said otherwise. Bad input raises ``InputError`` (a ``ValueError``)
with the JSON ``path`` and ``reason`` the command line prints.

    >>> import pushcert
    >>> case = pushcert.load_case("cases/square.json")
    >>> region = pushcert.stable(case)["bottom"]
    >>> region.halfspaces[0]          # a*vx + b*vy + c*w >= 0, exact
    >>> pushcert.certify(case)[-1].stlc

Long computations (certify, design, map, plan, probe, steer) release the GIL, so they
run in parallel from threads.
"""

from dataclasses import dataclass, field
from fractions import Fraction
import json
import os
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple, Union
import warnings

from . import _pushcert
from ._errors import InputError, InternalError, PushcertError
from ._exact import fraction as _fraction, fractions as _fractions, literal as _literal
from ._exact import literals as _literals, to_json as _to_json
from .library import library, query

__all__ = [
    "Case", "load_case", "Region", "Extremal", "stable", "stable_document", "SetVerdicts", "certify",
    "certify_document", "CheckResult", "check", "design", "steer", "probe", "map", "simulate", "plan", "to_json",
    "library", "query", "InputError", "InternalError", "PushcertError",
]

Number = Union[int, Fraction, str, float]
Vec2 = Tuple[Fraction, Fraction]
Vec3 = Tuple[Fraction, Fraction, Fraction]


def to_json(document: Any) -> Any:
    """The document with every Fraction written back as the exact string the library
    writes ("3/4", "-2") and tuples as lists: for a result of ``design``, ``steer``,
    ``probe``, ``map`` or ``plan`` (without the numpy arrays the package adds), what the
    command line prints. ``check`` accepts such documents directly."""
    return _to_json(document)


class Case:
    """A validated case (case format v1, docs/case-format.md).

    Made by ``load_case(path)`` or ``Case.from_dict(d)``; the reader is the command
    line's, so a bad case raises ``InputError`` with the same path and reason.
    Attributes: ``name``, ``comment``, ``mu`` (Fraction), ``fingerprint`` (SHA-256 of
    the canonical text, which certificates name), ``contacts`` (list of
    ``(id, type)``, type one of "line", "point", "point_edge", "boundary"),
    ``line_contacts`` (their ids), ``source`` (the file, or None), ``text`` (the text
    read, which ``check`` gives the independent checker).
    """

    def __init__(self, native: "_pushcert.NativeCase", text: bytes, source: Optional[str]):
        self._native = native
        self.text = text
        self.source = source

    @staticmethod
    def from_dict(document: Dict[str, Any]) -> "Case":
        """A case from a dict in case format v1. Numbers may be int, str literals
        ("1/3", "0.25"), Fractions (written as "p/q"), or floats (read as their
        shortest decimal text, as a JSON number in a file). Raises InputError."""
        if not isinstance(document, dict):
            raise TypeError(f"Case.from_dict: expected a dict, got {type(document).__name__}")
        text = json.dumps(document, default=_json_default, allow_nan=False).encode()
        return Case(_pushcert.read_case_text(text), text, None)

    @property
    def name(self) -> str:
        return self._native.name

    @property
    def comment(self) -> str:
        return self._native.comment

    @property
    def mu(self) -> Fraction:
        return _fraction(self._native.mu)

    @property
    def fingerprint(self) -> str:
        return self._native.fingerprint

    @property
    def contacts(self) -> List[Tuple[str, str]]:
        return list(self._native.contacts)

    @property
    def line_contacts(self) -> List[str]:
        return [i for i, t in self._native.contacts if t == "line"]

    def __repr__(self) -> str:
        where = f" from {self.source!r}" if self.source else ""
        return f"<pushcert.Case {self.name!r}{where}: mu {self.mu}, {len(self.contacts)} contacts>"


def _json_default(x: Any) -> Any:
    if isinstance(x, Fraction):
        return _literal(x, "case")
    raise TypeError(f"Case.from_dict: {type(x).__name__} is not a case-format value")


def load_case(path: Union[str, "os.PathLike[str]"]) -> Case:
    """Reads and validates a case file (format v1). Raises InputError: the path of the
    offending field and the reason, or an empty path for a file that cannot be read."""
    path = os.fspath(path)
    native = _pushcert.read_case_file(path)
    with open(path, "rb") as f:
        text = f.read()
    return Case(native, text, path)


def _case(case: Any) -> Case:
    if isinstance(case, Case):
        return case
    if isinstance(case, dict):
        return Case.from_dict(case)
    if isinstance(case, (str, os.PathLike)):
        return load_case(case)
    raise TypeError(f"expected a pushcert.Case, a case dict or a case file, got {type(case).__name__}")


# --- Stable ---------------------------------------------------------------------------

@dataclass(frozen=True)
class Extremal:
    """An extremal direction of Stable's region: ``v`` the primitive integer twist
    (vx, vy, w) as Fractions, ``kind`` "ccw", "cw" or "translation", ``cor`` its
    rotation center (x, y) in the slider frame, or None for a translation."""
    v: Vec3
    kind: str
    cor: Optional[Vec2]


@dataclass(frozen=True)
class Region:
    """Stable's region of one line contact: an exact polyhedral cone of velocities.

    ``halfspaces``: irredundant (a, b, c) with a*vx + b*vy + c*w >= 0 (Fractions);
    ``sources``: the Stable line of each (docs/cli.md); ``extremal``: the extreme rays
    in cyclic order; ``pure_force``: "interior", "boundary" or "none" (the class of the
    composite friction cone); ``empty``: no stable pushing direction; ``dimension``: of
    the cone, 0 to 3; ``outside_theorem4_strip``; ``endpoints`` (a, b) and ``normal`` of
    the contact; ``document``: the contact's entry of ``stable --json`` as it is.
    """
    contact: str
    halfspaces: List[Vec3]
    sources: List[str]
    extremal: List[Extremal]
    pure_force: str
    empty: bool
    dimension: int
    outside_theorem4_strip: bool
    endpoints: Tuple[Vec2, Vec2]
    normal: Vec2
    document: Dict[str, Any] = field(repr=False, compare=False)


def stable_document(case: Case) -> Dict[str, Any]:
    """The ``pushcert stable --json`` document of the case (docs/cli.md), numbers as
    the exact strings the command prints."""
    return json.loads(_pushcert.stable_document(_case(case)._native))


def stable(case: Case) -> Dict[str, Region]:
    """Stable's region for every line contact of the case, by contact id.

    The procedure Stable (Section 3.3.1 of the paper, docs/stable.md) computed exactly:
    the velocities (vx, vy, w) of the slider, in the slider frame, for which the line
    contact sticks for every support distribution. Point-type contacts have no region
    (Stable is defined for line contacts); ``stable_document`` has their entries.
    Each region's ``halfspaces`` are 3-tuples of Fraction (a*vx + b*vy + c*w >= 0),
    ``extremal`` its extreme rays (``v``, ``kind`` in {"ccw", "cw", "translation"},
    ``cor`` or None), ``pure_force`` and ``empty`` as in ``pushcert stable --json``.
    Raises InputError for a bad case.
    """
    out: Dict[str, Region] = {}
    for entry in stable_document(case)["contacts"]:
        if entry["type"] != "line":
            continue
        out[entry["id"]] = Region(
            contact=entry["id"],
            halfspaces=[_fractions(h) for h in entry["halfspaces"]],
            sources=list(entry["halfspace_sources"]),
            extremal=[Extremal(_fractions(e["v"]), e["kind"], _fractions(e["cor"]) if "cor" in e else None)
                      for e in entry["extremal_directions"]],
            pure_force=entry["pure_force"],
            empty=entry["empty"],
            dimension=entry["dimension"],
            outside_theorem4_strip=entry["outside_theorem4_strip"],
            endpoints=(_fractions(entry["endpoints"][0]), _fractions(entry["endpoints"][1])),
            normal=_fractions(entry["normal"]),
            document=entry)
    return out


# --- certify and check ----------------------------------------------------------------

@dataclass(frozen=True)
class SetVerdicts:
    """The verdicts of one contact set: ``contacts`` (ids), ``kind`` ("line": stable
    pushes, Props. 1-4; "point": point pushing, Prop. 5), ``controllable`` (=
    accessible = small-time accessible, Props. 1-2), ``small_time_accessible``,
    ``stlc`` (Prop. 4; None when undetermined, for point sets whose verdict depends on
    the support distribution), ``theorems`` (the theorem checks as in the JSON) and
    ``certificate``: the certificate document as written to a .cert.json file (its
    numbers exact strings), which ``check`` re-checks."""
    contacts: Tuple[str, ...]
    kind: str
    controllable: bool
    small_time_accessible: bool
    stlc: Optional[bool]
    theorems: Dict[str, Any]
    certificate: Dict[str, Any] = field(repr=False)


SetsArg = Union[None, str, Iterable[Iterable[str]]]


def certify_document(case: Case, sets: SetsArg = None) -> Dict[str, Any]:
    """The ``pushcert certify --json`` document: ``sets=None`` the default sets,
    ``"all"`` as ``--sets all``, a list of sets of ids as ``--set`` once per set."""
    c = _case(case)
    if sets is None or sets == "all":
        text, notes = _pushcert.certify_document(c._native, None, sets == "all")
    elif isinstance(sets, str):
        raise InputError("sets: expected None, 'all' or a list of sets of contact ids", "sets",
                         "expected None, 'all' or a list of sets of contact ids")
    else:
        lists = []
        for k, s in enumerate(sets):
            if isinstance(s, str):
                raise InputError(f"sets[{k}]: a set is a list of contact ids, got the string {s!r}", f"sets[{k}]",
                                 f"a set is a list of contact ids, got the string {s!r}")
            lists.append([str(i) for i in s])
        text, notes = _pushcert.certify_document(c._native, lists, False)
    for note in notes:
        warnings.warn(f"pushcert: {note}", stacklevel=3)
    return json.loads(text)


def certify(case: Case, sets: SetsArg = None) -> List[SetVerdicts]:
    """Verdicts on controllability and small-time local controllability, with exact
    certificates (docs/certificates.md), as ``pushcert certify``.

    ``sets``: None for the default sets (each line contact alone and all line contacts
    together, likewise for point-type contacts when the support is bounded); "all" for
    every nonempty subset of each kind (at most 12 contacts of a kind); or a list of
    sets, each a list of contact ids (line contacts or point-type ones, not mixed).
    Returns the line sets, then the point sets, each a SetVerdicts. Raises InputError
    for a bad set (path "sets[k]") or a case with nothing to certify (path "contacts").
    Releases the GIL while it computes.
    """
    doc = certify_document(case, sets)
    out = []
    for kind, key in (("line", "sets"), ("point", "point_sets")):
        for s in doc[key]:
            out.append(SetVerdicts(tuple(s["contacts"]), kind, s["controllable"], s["small_time_accessible"],
                                   s["stlc"], s["theorems"], s["certificate"]))
    return out


@dataclass(frozen=True)
class CheckResult:
    """The independent checker's verdict: ``code`` its exit code (0 established, 2
    malformed, 3 refuted, 4 wrong case), ``message`` the line it prints; true when
    established."""
    code: int
    message: str

    @property
    def established(self) -> bool:
        return self.code == 0

    def __bool__(self) -> bool:
        return self.established


def check(certificate: Union[Dict[str, Any], str, bytes, "os.PathLike[str]"], case: Case) -> CheckResult:
    """Re-checks a certificate against a case with the independent checker, the code of
    ``pushcert-check`` (app/check/, GMP rationals only, its own JSON and case reader),
    run in this process on the case's own text.

    ``certificate``: a dict (as ``certify`` or ``probe`` return it; Fractions are
    written as exact strings), JSON text, or the path of a .cert.json file. ``case``:
    a Case (its text is what the checker reads) or a case file. A certificate that
    does not hold is a value, not an exception: see ``CheckResult.code``.
    """
    if isinstance(certificate, dict):
        cert_name, cert_text = "<certificate>", json.dumps(_to_json(certificate), indent=2).encode()
    elif isinstance(certificate, (str, bytes)) and not _is_path(certificate):
        cert_name = "<certificate>"
        cert_text = certificate.encode() if isinstance(certificate, str) else certificate
    else:
        cert_name = os.fspath(certificate)
        with open(cert_name, "rb") as f:
            cert_text = f.read()
    c = _case(case)
    code, line = _pushcert.check_texts(cert_name, cert_text, c.source or "<case>", c.text)
    return CheckResult(code, line)


def _is_path(x: Union[str, bytes]) -> bool:
    return isinstance(x, str) and not x.lstrip().startswith("{") and os.path.exists(x)


# --- design and steer -----------------------------------------------------------------

def design(case: Case, bits: int = 12, cap: int = 20) -> Dict[str, Any]:
    """Fixture design (``pushcert design --json``, docs/cli.md): the minimum-size
    controllable and STLC sets, at most ``cap`` per property, ranked by their friction
    margin and COF margin, found by exact bisection to 1/2^bits of their range.

    Returns the document with ``mu``, ``cof_limit`` and every set's
    ``friction_margin``, ``friction_margin_fails_by``, ``cof_margin`` and
    ``cof_margin_fails_by`` as Fractions. Raises InputError (bits outside 1-64, cap
    outside 1-999999, contacts that cannot be designed over). Releases the GIL.
    """
    doc = json.loads(_pushcert.design_document(_case(case)._native, _int(bits, "bits"), _int(cap, "cap")))
    doc["mu"] = _fraction(doc["mu"])
    doc["cof_limit"] = _fraction(doc["cof_limit"])
    for key in ("controllable", "stlc"):
        for s in doc[key]:
            for m in ("friction_margin", "friction_margin_fails_by", "cof_margin", "cof_margin_fails_by"):
                s[m] = _fraction(s[m])
    return doc


def steer(case: Case, set: Sequence[str], start: Sequence[Number], goal: Sequence[Number]) -> Dict[str, Any]:
    """A push sequence from pose ``start`` to pose ``goal`` (x, y of the COF in the
    world, theta in degrees; exact numbers or floats) by the stable pushes of the
    contact ``set`` (line contact ids), built as in the proof of Prop. 2
    (``pushcert steer --json``).

    Returns the document: ``directions`` (the two directions used, ``v`` Fractions),
    ``segments`` (``contact``, ``v`` Fractions, ``t`` float, ``start``/``end`` float
    poses [x, y, theta_deg]), ``landing_error`` (float). Raises InputError for an
    unknown contact (path "set") or a set that is not controllable. Releases the GIL.
    """
    if isinstance(set, str):
        set = [set]
    doc = json.loads(_pushcert.steer_document(_case(case)._native, [str(i) for i in set],
                                              _literals(start, "start"), _literals(goal, "goal")))
    for d in doc["directions"]:
        d["v"] = _fractions(d["v"])
    for s in doc["segments"]:
        s["v"] = _fractions(s["v"])
    return doc


def _int(x: Any, name: str) -> int:
    if isinstance(x, bool) or not isinstance(x, int):
        raise TypeError(f"{name}: expected an int, got {type(x).__name__}")
    return x


# --- the adversary --------------------------------------------------------------------

def probe(case: Case, contact: str, direction: Optional[Sequence[Number]] = None,
          cor: Optional[Sequence[Number]] = None, sense: Optional[str] = None,
          translation: Optional[Sequence[Number]] = None, samples: int = 4000, evaluations: int = 20000,
          seed: int = 1) -> Dict[str, Any]:
    """The support-distribution adversary for one line contact and one velocity
    direction (``pushcert probe --json``, docs/adversary.md).

    Give exactly one of ``direction=(vx, vy, w)``, ``cor=(x, y)`` with
    ``sense="ccw"|"cw"``, or ``translation=(dx, dy)``; exact numbers, slider frame.
    Returns the refutation-certificate document: ``verdict`` "refuted" (with an exactly
    verified witness, re-checked by the independent checker before it is returned) or
    "not_refuted" (the outcome of a search, not a proof); ``direction``,
    ``violated_facet`` and the witness's ``points`` and ``weights`` as Fractions;
    ``slack`` and ``discrete_bound`` floats. ``check(result, case)`` re-checks it.
    Raises InputError (an unknown or point contact: path "contact"; a zero or
    malformed direction). Releases the GIL.
    """
    given = [name for name, x in (("direction", direction), ("cor", cor), ("translation", translation))
             if x is not None]
    if len(given) != 1:
        raise InputError("give exactly one of direction, cor (with sense), translation", "",
                         "give exactly one of direction, cor (with sense), translation")
    if (cor is None) != (sense is None):
        reason = "cor needs sense='ccw' or 'cw'" if cor is not None else "sense goes with cor"
        raise InputError(f"sense: {reason}", "sense", reason)
    kind = given[0]
    numbers = {"direction": direction, "cor": cor, "translation": translation}[kind]
    c = _case(case)
    doc = json.loads(_pushcert.probe_document(c._native, str(contact), kind, _literals(numbers, kind),
                                              sense or "", _int(samples, "samples"),
                                              _int(evaluations, "evaluations"), _int(seed, "seed")))
    if doc["verdict"] == "refuted":
        _establish(doc, c, "the refutation")
    return _exact_refutation(doc)


def _establish(certificate: Dict[str, Any], case: Case, what: str) -> None:
    # As the command line does: every refutation is re-checked by the independent
    # checker before it is shown.
    result = check(certificate, case)
    if not result:
        raise InternalError(f"the checker does not establish {what}: exit {result.code}: {result.message}")


def _exact_refutation(doc: Dict[str, Any]) -> Dict[str, Any]:
    doc["direction"] = _fractions(doc["direction"])
    doc["witness"]["points"] = [_fractions(p) for p in doc["witness"]["points"]]
    doc["witness"]["weights"] = [_fraction(w) for w in doc["witness"]["weights"]]
    if "violated_facet" in doc:
        doc["violated_facet"] = _fractions(doc["violated_facet"])
    return doc


_CLASSES = {"S": "in Stable", "G": "not refuted, missed by Stable", "R": "refuted", "X": "in Stable and refuted"}


def map(case: Case, contact: str, grid: int = 200, samples: int = 4000, translations: int = 360,
        window: Optional[Sequence[Number]] = None, threads: int = 2) -> Dict[str, Any]:
    """The conservatism map of Stable for one line contact (``pushcert map``'s
    map.json, docs/cli.md): a ``grid`` x ``grid`` array of rotation centers over
    ``window`` = (xmin, ymin, side) (slider frame; default: around the slider, the COF
    and Stable's extremal centers), both senses, and ``translations`` translation
    directions, each classified by the discrete adversary with exact witnesses.

    Returns the map.json document (``window`` as Fractions; any refuted Stable
    direction in ``stable_refutations``, each re-checked by the independent checker)
    and numpy arrays of shape (grid, grid), row 0 at the lowest y and column 0 at the
    lowest x (cell (i, j) has its center at (xmin + (j + 1/2) side/grid,
    ymin + (i + 1/2) side/grid)): ``ccw_class`` and ``cw_class`` (one character per
    cell: S in Stable, G not refuted but missed by Stable, R refuted, X in Stable and
    refuted; the rows of ``ccw_rows`` bottom up) and ``ccw_slack``, ``cw_slack`` (the
    discrete LP's smallest slack, float). Raises InputError. Releases the GIL; the map
    itself runs on ``threads`` worker threads.
    """
    import numpy as np

    c = _case(case)
    text, ccw_slack, cw_slack = _pushcert.map_document(
        c._native, str(contact), _int(grid, "grid"), _int(samples, "samples"), _int(translations, "translations"),
        None if window is None else _literals(window, "window"), _int(threads, "threads"))
    doc = json.loads(text)
    for cert in doc["stable_refutations"]:
        _establish(cert, c, f"the refutation of Stable's direction {cert['direction']}")
    doc["window"] = _fractions(doc["window"])
    for sense in ("ccw", "cw"):
        rows = doc[f"{sense}_rows"][::-1]
        doc[f"{sense}_class"] = np.array([list(r) for r in rows], dtype="<U1").reshape(len(rows), grid)
    doc["ccw_slack"] = ccw_slack
    doc["cw_slack"] = cw_slack
    return doc


# --- the physics engine ---------------------------------------------------------------

def simulate(case: Case, contact: str, direction: Optional[Sequence[Number]] = None,
             cor: Optional[Sequence[Number]] = None, sense: Optional[str] = None,
             translation: Optional[Sequence[Number]] = None,
             feet: Optional[Sequence[Sequence[Number]]] = None, random_feet: Optional[int] = None,
             seed: int = 1, witness: Optional[Dict[str, Any]] = None, mu_support: Number = Fraction(1, 2),
             distance: Optional[Number] = None) -> Dict[str, Any]:
    """One push simulated in the Box2D physics engine (``pushcert simulate --json``,
    docs/simulate.md).

    The direction as for ``probe``. The feet: ``feet=[(x, y, weight), ...]`` in the case
    frame (exact numbers; weighted mean the COF, inside the support region),
    ``random_feet=N`` (seeded by ``seed``), or ``witness=`` a refutation certificate
    (``probe``'s result); none of them: the adversary's worst distribution for the
    direction. ``mu_support`` (default 1/2) and ``distance`` (the path of the faster
    contact end point, case units; default the slider's larger bounding-box side) are
    exact. Returns the document: ``stuck``, ``max_slip``, ``max_rotation``,
    ``max_separation``, ``max_drift``, ``tolerance`` and the calibration as floats,
    ``direction`` and ``feet`` as Fractions, and ``trajectory`` as numpy arrays
    (``time`` F, ``slider_pose`` and ``pusher_pose`` F x 3, ``distance``, ``slip``,
    ``rotation``, ``separation`` F, ``foot_force`` and ``foot_velocity`` F x 2n,
    ``foot_force_cap`` n). Raises InputError naming the field and the reason. Releases
    the GIL while it simulates.
    """
    given = [name for name, x in (("direction", direction), ("cor", cor), ("translation", translation))
             if x is not None]
    if len(given) != 1:
        raise InputError("give exactly one of direction, cor (with sense), translation", "",
                         "give exactly one of direction, cor (with sense), translation")
    if (cor is None) != (sense is None):
        reason = "cor needs sense='ccw' or 'cw'" if cor is not None else "sense goes with cor"
        raise InputError(f"sense: {reason}", "sense", reason)
    if sum(x is not None for x in (feet, random_feet, witness)) > 1:
        raise InputError("feet: give feet, random_feet or witness, not several", "feet",
                         "give feet, random_feet or witness, not several")
    kind = given[0]
    numbers = {"direction": direction, "cor": cor, "translation": translation}[kind]
    c = _case(case)
    feet_kind, text, count = "adversary", "", 0
    if feet is not None:
        feet_kind = "file"
        text = json.dumps({"feet": [_literals(f, f"feet[{i}]") for i, f in enumerate(feet)]})
    elif random_feet is not None:
        feet_kind, count = "random", _int(random_feet, "random_feet")
    elif witness is not None:
        feet_kind, text = "witness", json.dumps(_to_json(witness))
    doc_text, arrays = _pushcert.simulate_document(
        c._native, str(contact), kind, _literals(numbers, kind), sense or "", feet_kind, text, count,
        _int(seed, "seed"), _literal(mu_support, "mu_support"),
        "" if distance is None else _literal(distance, "distance"))
    doc = json.loads(doc_text)
    doc["direction"] = _fractions(doc["direction"])
    doc["feet"] = [_fractions(f) for f in doc["feet"]]
    for name in ("mu", "mu_support", "distance"):
        doc[name] = _fraction(doc[name])
    doc["trajectory"] = dict(arrays)
    return doc


# --- planning -------------------------------------------------------------------------

def plan(scene: Union[str, "os.PathLike[str]", Dict[str, Any]], search: str = "astar", exact_goal: bool = False,
         base_dir: Optional[str] = None) -> Dict[str, Any]:
    """A verified stable pushing path among obstacles (Section 4, docs/planning.md), as
    ``pushcert plan --json``: ``scene`` a scene file (docs/scenes.md) or a dict in the
    scene format, whose "case" path is relative to ``base_dir`` (default: the current
    directory). ``search``: "astar" or "paper"; ``exact_goal``: refine the tail onto the
    goal pose (Section 4.5).

    Returns the document (``status`` "found" or "no_path"; ``controls`` and
    ``segments`` with their exact ``direction`` as Fractions; poses and lengths are
    floats) with ``poses``: a numpy array of shape (n + 1, 3), the start of every
    segment and the end of the last, rows [x, y, theta_deg] in the world frame (empty,
    shape (0, 3), without a plan). Raises InputError for a bad scene, and for an
    invalid start or goal (path "start" or "goal"; the document is its ``document``
    attribute); InternalError if the verifier rejects the plan. Releases the GIL.
    """
    import numpy as np

    if isinstance(scene, dict):
        text = json.dumps(scene, default=_json_default, allow_nan=False).encode()
        raw = _pushcert.plan_document(None, text, base_dir or os.getcwd(), search, bool(exact_goal))
    else:
        raw = _pushcert.plan_document(os.fspath(scene), b"", "", search, bool(exact_goal))
    doc = json.loads(raw)
    for entry in doc.get("controls", []) + doc.get("segments", []):
        entry["direction"] = _fractions(entry["direction"])
    segments = doc.get("segments", [])
    poses = [s["start"] for s in segments] + ([segments[-1]["end"]] if segments else [])
    doc["poses"] = np.array(poses, dtype=float).reshape(len(poses), 3)
    if doc["status"] in ("invalid_start", "invalid_goal"):
        where = "start" if doc["status"] == "invalid_start" else "goal"
        error = InputError(f"{where}: {doc.get('reason', '')}", where, doc.get("reason", ""))
        error.document = doc
        raise error
    return doc
