"""Exact reference answers (CGAL, exact rational arithmetic), for testing a
clipper against clipkit the way examples/test_your_clipper does in C++.

Inputs are read exactly (floats as the exact value of the double, Fractions
as they are); results are exact: Fractions, or exact-kernel Polygons.
"""

from fractions import Fraction
from typing import Optional, Tuple

from . import _clipkit, _spec
from ._clipkit import Polygons

_o = _clipkit.oracle

__all__ = ["reference_boolean", "reference_boolean_area", "reference_area", "clip_segment", "invalidity", "is_valid"]


def reference_boolean(op, a, b, *, fill="even-odd", fill_b=None) -> Polygons:
    """op(A, B) for A = a's region under `fill`, B = b's under `fill_b`
    (default `fill`), by CGAL's arrangement: OGC-valid polygons in canonical
    form, regularized (no parts of zero area)."""
    return _o.reference_boolean(op, _spec(a, "a"), _spec(b, "b"), fill, fill if fill_b is None else fill_b)


def reference_boolean_area(op, a, b, *, fill="even-odd", fill_b=None) -> Fraction:
    """The exact area of reference_boolean's region."""
    return _o.reference_boolean_area(op, _spec(a, "a"), _spec(b, "b"), fill, fill if fill_b is None else fill_b)


def reference_area(polygons, *, fill="even-odd") -> Fraction:
    """The exact area of the rings' region under `fill`."""
    return _o.reference_boolean_area("union", _spec(polygons, "polygons"), "MULTIPOLYGON EMPTY", fill, fill)


def clip_segment(segment, window) -> Optional[Tuple[tuple, Fraction, Fraction]]:
    """The segment (x0, y0, x1, y1) ∩ the closed window (xmin, ymin, xmax,
    ymax): None when empty, else ((x0, y0, x1, y1), t0, t1) in Fractions,
    endpoints in the input direction, t the parameters on the input."""
    return _o.clip_segment(tuple(segment), tuple(window))


def invalidity(polygons) -> str:
    """'' when the polygons are OGC-valid, else the first defect found
    ("polygon 1 hole 0: not inside its shell")."""
    return _o.invalidity(_spec(polygons, "polygons"))


def is_valid(polygons) -> bool:
    """OGC validity, decided exactly."""
    return invalidity(polygons) == ""
