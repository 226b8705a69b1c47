"""clipkit: robust clipping, Boolean operations, tessellation and scan conversion.

Every call takes polygons in any of these forms (docs/PYTHON.md):

* an object with ``__geo_interface__`` (a Shapely Polygon or MultiPolygon),
  or a GeoJSON-like dict (Polygon, MultiPolygon, GeometryCollection, Feature);
* WKT text (POLYGON, MULTIPOLYGON, GEOMETRYCOLLECTION), read exactly;
* an (n, 2) array-like: one ring; a list of such: one polygon, outer ring
  first, then its holes;
* ``clipkit.from_arrays(xy, ring_offsets, polygon_offsets)``: flat NumPy
  arrays, as the C API takes them;
* a ``Polygons`` result of an earlier call.

Coordinates that are ``fractions.Fraction`` (or ints beyond 2**53) are read
exactly. Results are ``Polygons``: ``.xy`` (NumPy (n, 2) float64),
``.ring_offsets``, ``.polygon_offsets``, ``.grid`` (fixed kernel),
``.__geo_interface__`` (so ``shapely.geometry.shape(result)`` works),
``.wkt``, and the exact values as Fractions (``.coordinates(exact=True)``,
``.exact_xy()``, ``.exact_area()``).

The kernel is ``"float"`` (default: doubles, exact decisions), ``"fixed"``
(integers on the grid 2**-frac_bits) or ``"exact"`` (rationals). Bad input
raises ValueError with clipkit's message. The GIL is released while clipkit
computes.
"""

from fractions import Fraction
from numbers import Integral, Real
from typing import NamedTuple, Optional

import numpy as np

from . import _clipkit
from ._clipkit import Polygons

__all__ = [
    "Polygons",
    "Arrays",
    "SegmentClip",
    "from_arrays",
    "from_wkt",
    "boolean",
    "intersection",
    "union",
    "difference",
    "xor",
    "clip",
    "clip_segments",
    "triangulate",
    "scan_convert",
    "oracle",
    "__version__",
]

__version__ = _clipkit.version

class Arrays(NamedTuple):
    """Flat polygon arrays: xy (n, 2), ring_offsets (r + 1), polygon_offsets (p + 1) or None."""

    xy: np.ndarray
    ring_offsets: np.ndarray
    polygon_offsets: Optional[np.ndarray]


class SegmentClip(NamedTuple):
    """clip_segments' result: segments (n, 4) float64, status (n,) uint8
    (0 rejected, 1 accepted whole, 2 clipped), exact (exact kernel: per
    segment a 4-tuple of Fractions, None when rejected; else None)."""

    segments: np.ndarray
    status: np.ndarray
    exact: Optional[list]


def from_arrays(xy, ring_offsets, polygon_offsets=None) -> Arrays:
    """Polygons as flat arrays: ring k is xy[ring_offsets[k]:ring_offsets[k+1]],
    polygon p its rings polygon_offsets[p]..polygon_offsets[p+1] (outer ring
    first); polygon_offsets None makes every ring a polygon of its own."""
    xy = np.ascontiguousarray(xy, dtype=np.float64)
    if xy.size == 0:
        xy = xy.reshape(0, 2)
    ro = np.ascontiguousarray(ring_offsets, dtype=np.int64)
    po = None if polygon_offsets is None else np.ascontiguousarray(polygon_offsets, dtype=np.int64)
    return Arrays(xy, ro, po)


def from_wkt(text: str) -> Polygons:
    """WKT read exactly (decimals and p/q) into an exact-kernel Polygons."""
    return _clipkit.read_exact(text)


# ---- input normalization ----


def _is_exact_number(v) -> bool:
    """A coordinate a double cannot hold exactly (a Fraction, a big int)."""
    if isinstance(v, (float, np.floating)):
        return False
    if isinstance(v, (Integral, np.integer)):
        return abs(int(v)) > 2**53
    return isinstance(v, Real) or hasattr(v, "numerator")


def _number_text(v) -> str:
    if isinstance(v, (float, np.floating)):
        return repr(float(v))
    if isinstance(v, (Integral, np.integer)):
        return str(int(v))
    f = Fraction(v)
    return str(f.numerator) if f.denominator == 1 else f"{f.numerator}/{f.denominator}"


def _point(p, what):
    try:
        x, y = p[0], p[1]
    except (TypeError, IndexError, KeyError):
        raise ValueError(f"{what}: a point must have two coordinates, got {p!r:.60}") from None
    return x, y


def _rings_to_parts(polygons, what):
    """[[ring, ...], ...] -> (flat point list, ring offsets, polygon offsets)."""
    pts, ro, po = [], [0], [0]
    for p_index, rings in enumerate(polygons):
        if isinstance(rings, np.ndarray) and rings.ndim == 2:
            rings = [rings]
        for ring in rings:
            for q in ring:
                pts.append(_point(q, f"{what}: polygon {p_index}"))
            ro.append(len(pts))
        po.append(len(ro) - 1)
    return pts, ro, po


def _parts_spec(pts, ro, po):
    if any(_is_exact_number(v) for q in pts for v in q):
        return _wkt_of_parts(pts, ro, po)
    xy = np.asarray(pts, dtype=np.float64).reshape(len(pts), 2)
    return (xy, np.asarray(ro, dtype=np.int64), np.asarray(po, dtype=np.int64))


def _wkt_of_parts(pts, ro, po):
    polys = []
    for p in range(len(po) - 1):
        rings = []
        for r in range(po[p], po[p + 1]):
            ring = pts[ro[r] : ro[r + 1]]
            if ring and tuple(ring[0]) != tuple(ring[-1]):
                ring = list(ring) + [ring[0]]  # WKT rings are closed
            rings.append("(" + ",".join(f"{_number_text(x)} {_number_text(y)}" for x, y in ring) + ")")
        polys.append("(" + ",".join(rings) + ")")
    return "MULTIPOLYGON(" + ",".join(polys) + ")" if polys else "MULTIPOLYGON EMPTY"


def _geojson_polygons(d, what, depth=0):
    if depth > 100:
        raise ValueError(f"{what}: geometry nested more than 100 levels")
    t = d.get("type")
    if t == "Polygon":
        return [d["coordinates"]]
    if t == "MultiPolygon":
        return list(d["coordinates"])
    if t == "GeometryCollection":
        out = []
        for g in d.get("geometries", []):
            out.extend(_geojson_polygons(g, what, depth + 1))
        return out
    if t == "Feature":
        g = d.get("geometry")
        return [] if g is None else _geojson_polygons(g, what, depth + 1)
    if t == "FeatureCollection":
        out = []
        for f in d.get("features", []):
            out.extend(_geojson_polygons(f, what, depth + 1))
        return out
    raise ValueError(f"{what}: expected a Polygon or MultiPolygon geometry, got type {str(t)[:40]!r}")


def _spec(obj, what):
    """What the native part reads: a Polygons, WKT text or (xy, ring_offsets, polygon_offsets)."""
    if isinstance(obj, Polygons):
        return obj
    if isinstance(obj, Arrays):
        return (obj.xy, obj.ring_offsets, obj.polygon_offsets)
    if isinstance(obj, bytes):
        obj = obj.decode("utf-8")
    if isinstance(obj, str):
        return obj
    gi = getattr(obj, "__geo_interface__", None)
    if gi is not None:
        obj = gi
    if isinstance(obj, dict):
        pts, ro, po = _rings_to_parts(_geojson_polygons(obj, what), what)
        return _parts_spec(pts, ro, po)
    if isinstance(obj, np.ndarray) and obj.dtype != object:
        if obj.ndim == 2 and obj.shape[1] == 2:
            xy = np.ascontiguousarray(obj, dtype=np.float64)
            return (xy, np.array([0, len(xy)], dtype=np.int64), None)
        raise ValueError(f"{what}: a NumPy ring must have shape (n, 2), got {obj.shape}")
    try:
        seq = list(obj)
    except TypeError:
        raise ValueError(
            f"{what}: expected polygons (a __geo_interface__ object, a GeoJSON dict, WKT, "
            f"an (n, 2) ring, a list of rings or clipkit.from_arrays), got {type(obj).__name__}"
        ) from None
    # An (n, 2) ring, or a list of rings (one polygon with holes).
    if seq and all(_looks_like_point(q) for q in seq):
        return _parts_spec(*_rings_to_parts([[seq]], what))
    return _parts_spec(*_rings_to_parts([seq], what))


def _looks_like_point(q):
    if isinstance(q, np.ndarray):
        return q.ndim == 1 and q.shape[0] == 2
    if isinstance(q, (tuple, list)) and len(q) == 2:
        return all(isinstance(v, (Real, np.number)) or hasattr(v, "numerator") for v in q)
    return False


# ---- the operations ----


def boolean(op, a, b, *, fill="even-odd", fill_b=None, kernel="float", frac_bits=8) -> Polygons:
    """op ("intersection", "union", "difference", "xor") of a's region under
    `fill` and b's under `fill_b` (default: `fill`): valid polygons, outer
    rings counter-clockwise and holes clockwise."""
    return _clipkit.boolean(
        op, _spec(a, "a"), _spec(b, "b"), fill, fill if fill_b is None else fill_b, kernel, frac_bits
    )


def intersection(a, b, **kw) -> Polygons:
    """a ∩ b (see boolean)."""
    return boolean("intersection", a, b, **kw)


def union(a, b, **kw) -> Polygons:
    """a ∪ b (see boolean)."""
    return boolean("union", a, b, **kw)


def difference(a, b, **kw) -> Polygons:
    """a − b (see boolean)."""
    return boolean("difference", a, b, **kw)


def xor(a, b, **kw) -> Polygons:
    """Symmetric difference of a and b (see boolean)."""
    return boolean("xor", a, b, **kw)


def clip(polygons, window, *, kernel="float", frac_bits=8, assume_simple=False) -> Polygons:
    """Each polygon clipped to the window (xmin, ymin, xmax, ymax): its pieces
    inside (a concave polygon splits into several, holes kept), always a valid
    polygon set for the polygon's even-odd region. assume_simple=True skips the
    validity test for callers whose rings are simple and disjoint."""
    return _clipkit.clip_polygons(_spec(polygons, "polygons"), tuple(window), kernel, frac_bits, assume_simple)


def clip_segments(segments, window, *, kernel="float", frac_bits=8) -> SegmentClip:
    """Liang-Barsky clipping of an (n, 4) array of segments (x0, y0, x1, y1)
    against the closed window (xmin, ymin, xmax, ymax)."""
    if isinstance(segments, np.ndarray) and segments.dtype != object:
        seg = np.ascontiguousarray(segments, dtype=np.float64)
    else:
        segments = [tuple(s) for s in segments]
        if any(_is_exact_number(v) for s in segments for v in s):
            seg = segments  # read exactly
        else:
            seg = np.asarray(segments, dtype=np.float64)
    if isinstance(seg, np.ndarray) and seg.size == 0:
        seg = seg.reshape(0, 4)
    out, status, exact = _clipkit.clip_segments(seg, tuple(window), kernel, frac_bits)
    return SegmentClip(out, status, exact)


def triangulate(polygons, *, fill="even-odd", delaunay=False, kernel="float", frac_bits=8) -> Polygons:
    """The region of the rings under `fill`, triangulated: ``.xy`` the
    vertices, ``.triangles`` an (t, 3) array of counter-clockwise index
    triples; as geometry (``__geo_interface__``, ``.wkt``) one polygon per
    triangle."""
    return _clipkit.triangulate(_spec(polygons, "polygons"), fill, delaunay, kernel, frac_bits)


def scan_convert(polygons, width, height, *, fill="nonzero", subpixel_bits=8, kernel="float", frac_bits=8):
    """Coverage mask (height, width) uint8 of the rings under `fill`, pixel
    centres at half-integers, the bottom-left tie rule; row 0 is the bottom
    row (y up, as OpenGL's window coordinates)."""
    return _clipkit.scan_convert(
        _spec(polygons, "polygons"), fill, int(width), int(height), subpixel_bits, kernel, frac_bits
    )


from . import oracle  # noqa: E402  (needs _spec)
