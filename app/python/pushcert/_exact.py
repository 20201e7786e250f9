"""Exact numbers between Python and the library: the library's JSON writes exact
numbers as strings ("3", "-1/2"); the package hands them out as fractions.Fraction,
and takes int, Fraction, str (a literal of the case format: "0.25", "1/3") or float
(read as its shortest decimal text, as a JSON number 0.1 in a case file is read as
1/10)."""

from fractions import Fraction
import numbers
from typing import Any, Iterable, List, Tuple


def fraction(text: str) -> Fraction:
    """The exact number of a library string ("3/4", "-2")."""
    return Fraction(text)


def fractions(texts: Iterable[str]) -> Tuple[Fraction, ...]:
    """A tuple of exact numbers from library strings."""
    return tuple(Fraction(t) for t in texts)


def literal(x: Any, name: str) -> str:
    """The case-format literal of an exact number given to a function."""
    if isinstance(x, bool):
        raise TypeError(f"{name}: expected a number, got a bool")
    if isinstance(x, Fraction):
        return f"{x.numerator}/{x.denominator}" if x.denominator != 1 else str(x.numerator)
    if isinstance(x, numbers.Integral):
        return str(int(x))
    if isinstance(x, float):
        return repr(x)
    if isinstance(x, str):
        return x
    if isinstance(x, numbers.Rational):
        return f"{x.numerator}/{x.denominator}"
    raise TypeError(f"{name}: expected an int, Fraction, str or float, got {type(x).__name__}")


def literals(xs: Iterable[Any], name: str) -> List[str]:
    """The literals of a sequence of exact numbers."""
    if isinstance(xs, (str, bytes)):
        raise TypeError(f"{name}: expected a sequence of numbers, got {type(xs).__name__}")
    return [literal(x, f"{name}[{i}]") for i, x in enumerate(xs)]


def to_json(obj: Any) -> Any:
    """The document as the command line writes it: Fractions back to the exact strings
    the library writes, tuples to lists, numpy arrays and other added fields left as
    they are (see pushcert.to_json)."""
    if isinstance(obj, Fraction):
        return str(obj)
    if isinstance(obj, dict):
        return {k: to_json(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [to_json(v) for v in obj]
    return obj
