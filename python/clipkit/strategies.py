"""Hypothesis strategies biased to the inputs where clipping code breaks, with
the distributions of clipkit's C++ generators (clipkit/testing/generators.hpp
and polygon_generators.hpp): coordinates on a small grid, endpoints exactly on
window edges and corners, axis-parallel, zero-length and collinear segments,
huge and tiny magnitudes; polygons with vertices on the window boundary,
combs that split into several pieces, holes, both orientations, and (for
``any_polygons``) self-intersecting rings.

Values are in user units for every kernel: floats for ``"float"``, floats on
the grid 2**-frac_bits for ``"fixed"``, Fractions for ``"exact"``, so each is
exactly representable in the kernel it is drawn for. Polygons come as
GeoJSON-like dicts (``{"type": "MultiPolygon", "coordinates": ...}``) that
every clipkit call and Shapely accept.

    from hypothesis import given
    from clipkit import strategies as cks

    @given(cks.rect_cases())
    def test_my_clipper(case):
        window, seg = case
        ...

Needs Hypothesis (Debian: python3-hypothesis).
"""

import math
from fractions import Fraction

from hypothesis import strategies as st

from . import oracle

__all__ = [
    "values",
    "boxes",
    "coordinates_near",
    "points_near",
    "segments_near",
    "rect_cases",
    "valid_polygons",
    "any_polygons",
    "polygons",
    "polygon_cases",
]

_FLOAT_MAX = 2.0**200  # the float kernel's limits (FloatKernel::in_domain)
_FLOAT_MIN = 2.0**-200


def _weighted(*branches):
    """One of the strategies, chosen with the given integer weights."""
    total = sum(w for w, _ in branches)

    def pick(k):
        for w, s in branches:
            if k < w:
                return s
            k -= w
        raise AssertionError("unreachable")

    return st.integers(0, total - 1).flatmap(pick)


def _in_float_domain(d):
    return d == 0 or (_FLOAT_MIN <= abs(d) <= _FLOAT_MAX)


def values(kernel="float", frac_bits=8):
    """Scalars: small-grid values most of the time, some fractions, some extreme magnitudes."""
    if kernel == "float":
        return _weighted(
            (10, st.integers(-6, 6).map(float)),
            (4, st.integers(-64, 64).map(lambda v: v / 8.0)),
            (2, st.integers(-1000, 1000).map(lambda v: v / 10.0)),
            (
                1,
                st.tuples(st.integers(-1000000, 1000000), st.integers(-180, 180)).map(
                    lambda t: math.ldexp(t[0], t[1]) if _in_float_domain(math.ldexp(t[0], t[1])) else 0.0
                ),
            ),
            (
                1,
                st.tuples(st.integers(1, 2**30 - 1), st.booleans()).map(
                    lambda t: (1 if t[1] else -1) * (1.0 + math.ldexp(t[0], -30) + math.ldexp(t[0] % 977, -52))
                ),
            ),
        )
    if kernel == "fixed":
        unit = 2.0**-frac_bits
        grid = _weighted(
            (10, st.integers(-6, 6)),
            (4, st.integers(-300, 300)),
            (1, st.integers(-(2**31) + 1, 2**31 - 1)),
            (1, st.sampled_from([2**31 - 1, -(2**31) + 1, 2**30, -(2**30)])),
        )
        return grid.map(lambda k: k * unit)
    if kernel == "exact":
        return _weighted(
            (10, st.integers(-6, 6).map(Fraction)),
            (4, st.tuples(st.integers(-40, 40), st.integers(1, 7)).map(lambda t: Fraction(t[0], t[1]))),
            (
                1,
                st.tuples(st.integers(-1000000, 1000000), st.integers(1, 999999)).map(
                    lambda t: Fraction(t[0] * 10**12, t[1])
                ),
            ),
        )
    raise ValueError(f"kernel {kernel!r} is not one of 'float', 'fixed', 'exact'")


def boxes(kernel="float", frac_bits=8):
    """Windows (xmin, ymin, xmax, ymax) with xmin < xmax and ymin < ymax."""
    v = values(kernel, frac_bits)
    return (
        st.tuples(v, v, v, v)
        .filter(lambda t: t[0] != t[1] and t[2] != t[3])
        .map(lambda t: (min(t[0], t[1]), min(t[2], t[3]), max(t[0], t[1]), max(t[2], t[3])))
    )


def coordinates_near(lo, hi, kernel="float", frac_bits=8):
    """A value related to a window: one of its bounds (often), or a free value."""
    return _weighted((3, st.sampled_from([lo, hi])), (4, values(kernel, frac_bits)))


def points_near(box, kernel="float", frac_bits=8):
    xmin, ymin, xmax, ymax = box
    return st.tuples(
        coordinates_near(xmin, xmax, kernel, frac_bits), coordinates_near(ymin, ymax, kernel, frac_bits)
    )


def _representable(v, kernel, frac_bits):
    if kernel == "float":
        return _in_float_domain(v) and math.isfinite(v)
    if kernel == "fixed":
        k = v * 2.0**frac_bits
        return k == int(k) and abs(k) <= 2**31 - 1
    return True


def segments_near(box, kernel="float", frac_bits=8):
    """Segments (x0, y0, x1, y1) around a window: free endpoints, endpoints on
    edges and corners, zero-length, axis-parallel, and lines through a corner."""
    xmin, ymin, xmax, ymax = box
    p = points_near(box, kernel, frac_bits)
    cx = coordinates_near(xmin, xmax, kernel, frac_bits)
    cy = coordinates_near(ymin, ymax, kernel, frac_bits)

    def through_corner(args):
        (px, py), c = args
        qx, qy = 2 * c[0] - px, 2 * c[1] - py  # p mirrored about the corner c
        if not (_representable(qx, kernel, frac_bits) and _representable(qy, kernel, frac_bits)):
            return (px, py, c[0], c[1])
        return (px, py, qx, qy)

    corners = st.sampled_from([(xmin, ymin), (xmax, ymin), (xmax, ymax), (xmin, ymax)])
    return _weighted(
        (1, p.map(lambda q: (q[0], q[1], q[0], q[1]))),
        (1, st.tuples(p, cy).map(lambda t: (t[0][0], t[0][1], t[0][0], t[1]))),
        (1, st.tuples(p, cx).map(lambda t: (t[0][0], t[0][1], t[1], t[0][1]))),
        (1, st.tuples(p, corners).map(through_corner)),
        (6, st.tuples(p, p).map(lambda t: (t[0][0], t[0][1], t[1][0], t[1][1]))),
    )


def rect_cases(kernel="float", frac_bits=8):
    """(window, segment) pairs: a window and a segment related to it."""
    return boxes(kernel, frac_bits).flatmap(lambda w: st.tuples(st.just(w), segments_near(w, kernel, frac_bits)))


# ---- polygons ----


def _exact(v):
    return Fraction(v)


def _as_kernel(v, kernel):
    return v if kernel == "exact" else float(v)


def _related_points(box, kernel, frac_bits):
    """Points related to the window: its corners, points on its edges (at
    simple fractions), combinations of its coordinates, small grid points."""
    xmin, ymin, xmax, ymax = (_exact(v) for v in box)
    fractions = [Fraction(1, 4), Fraction(1, 3), Fraction(1, 2), Fraction(2, 3), Fraction(3, 4)]
    xs = [xmin, xmax, (xmin + xmax) / 2, xmin - (xmax - xmin) / 2, xmax + (xmax - xmin) / 2]
    ys = [ymin, ymax, (ymin + ymax) / 2, ymin - (ymax - ymin) / 2, ymax + (ymax - ymin) / 2]

    def on_edge(t):
        e, f = t
        if e == 0:
            return (xmin + f * (xmax - xmin), ymin)
        if e == 1:
            return (xmax, ymin + f * (ymax - ymin))
        if e == 2:
            return (xmin + f * (xmax - xmin), ymax)
        return (xmin, ymin + f * (ymax - ymin))

    raw = _weighted(
        (2, st.sampled_from([(xmin, ymin), (xmax, ymin), (xmax, ymax), (xmin, ymax)])),
        (3, st.tuples(st.integers(0, 3), st.sampled_from(fractions)).map(on_edge)),
        (3, st.tuples(st.sampled_from(xs), st.sampled_from(ys))),
        (2, st.tuples(st.integers(-6, 6), st.integers(-6, 6)).map(lambda t: (Fraction(t[0]), Fraction(t[1])))),
    )
    return raw.map(lambda q: _round_point(q, kernel, frac_bits)).filter(
        lambda q: all(_representable(float(v), kernel, frac_bits) or kernel == "exact" for v in q)
    )


def _round_point(q, kernel, frac_bits):
    if kernel == "exact":
        return q
    if kernel == "fixed":
        unit = Fraction(1, 2**frac_bits)
        return tuple(float(round(v / unit) * unit) for v in q)
    return (float(q[0]), float(q[1]))


def _closed(ring):
    return list(ring) + [ring[0]]


def _multi(polys, kernel):
    return {
        "type": "MultiPolygon",
        "coordinates": [[_closed([(_as_kernel(x, kernel), _as_kernel(y, kernel)) for x, y in r]) for r in p] for p in polys],
    }


def _orient(a, b, c):
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def _star_ring(points):
    """The distinct points in angular order about their centroid, or None
    when that ring is not strictly star-shaped about it."""
    pts = list(dict.fromkeys((Fraction(x), Fraction(y)) for x, y in points))
    if len(pts) < 3:
        return None
    cx = sum(p[0] for p in pts) / len(pts)
    cy = sum(p[1] for p in pts) / len(pts)
    if (cx, cy) in pts:
        return None
    pts.sort(key=lambda p: math.atan2(float(p[1] - cy), float(p[0] - cx)))
    c = (cx, cy)
    for i in range(len(pts)):
        if _orient(c, pts[i], pts[(i + 1) % len(pts)]) <= 0:
            return None
    return pts


def _comb(box, teeth, depth_index, kernel, frac_bits):
    """A rectilinear comb standing on a base below the window, its teeth
    crossing the bottom edge: inside the window it splits into `teeth`
    pieces (the seed chapter's concave polygon is one of these)."""
    xmin, ymin, xmax, ymax = (_exact(v) for v in box)
    h = ymax - ymin
    step = (xmax - xmin) / (2 * teeth + 1)
    base, notch = ymin - h / 2, ymin - h / 4
    top = [ymin + h / 4, ymin + h / 2, ymax + h / 4][depth_index]
    a = [xmin + step * (2 * k + 1) for k in range(teeth)]  # tooth k spans [a[k], a[k] + step]
    ring = [(a[0], base), (a[-1] + step, base)]
    for k in range(teeth - 1, -1, -1):
        ring += [(a[k] + step, top), (a[k], top)]
        if k > 0:
            ring += [(a[k], notch), (a[k - 1] + step, notch)]
    return [[[_round_point(q, kernel, frac_bits) for q in ring]]]


def valid_polygons(box, kernel="float", frac_bits=8):
    """Valid polygon sets around the window (checked exactly with the oracle):
    star-shaped rings of related points, sometimes with a hole; combs; two
    members side by side; random start vertex and orientation."""
    pts = _related_points(box, kernel, frac_bits)

    def star(args):
        points, hole, reverse = args
        ring = _star_ring(points)
        if ring is None:
            return None
        cx = sum(p[0] for p in ring) / len(ring)
        cy = sum(p[1] for p in ring) / len(ring)
        rings = [ring[::-1] if reverse else ring]
        if hole:
            shrunk = [_round_point((cx + (x - cx) / 2, cy + (y - cy) / 2), kernel, frac_bits) for x, y in ring]
            rings.append(shrunk[::-1])
        return [rings]

    stars = st.tuples(st.lists(pts, min_size=3, max_size=12), st.booleans(), st.booleans()).map(star)
    combs = st.tuples(st.integers(2, 5), st.integers(0, 2)).map(lambda t: _comb(box, t[0], t[1], kernel, frac_bits))
    single = _weighted((3, stars), (1, combs)).filter(lambda p: p is not None)
    pair = st.tuples(single, single).map(lambda t: t[0] + t[1])
    return (
        _weighted((4, single), (1, pair))
        .map(lambda p: _multi(p, kernel))
        .filter(lambda g: oracle.is_valid(g))
    )


def any_polygons(box, kernel="float", frac_bits=8):
    """Rings of any shape: bow-ties, pentagrams, arbitrary vertex orders,
    repeated and collinear vertices, zero-area rings (often invalid; clipkit
    must still give the even-odd region as valid polygons)."""
    pts = _related_points(box, kernel, frac_bits)

    def pentagram(ring):
        n = len(ring)
        return [ring[(2 * i) % n] for i in range(n)] if n % 2 == 1 else ring

    ring = st.lists(pts, min_size=3, max_size=8)
    shaped = _weighted(
        (3, ring),
        (1, st.tuples(pts, pts, pts, pts).map(lambda t: [t[0], t[2], t[1], t[3]])),  # bow-tie order
        (1, ring.map(pentagram)),
    )
    return st.lists(st.lists(shaped, min_size=1, max_size=2), min_size=1, max_size=2).map(
        lambda polys: _multi(polys, kernel)
    )


def polygons(box, kernel="float", frac_bits=8):
    """A mix: mostly valid polygon sets, sometimes anything."""
    return _weighted((3, valid_polygons(box, kernel, frac_bits)), (1, any_polygons(box, kernel, frac_bits)))


def polygon_cases(kernel="float", frac_bits=8, valid=None):
    """(window, polygons) pairs; valid=True only valid sets, False anything, None a mix."""
    make = polygons if valid is None else valid_polygons if valid else any_polygons
    small = _weighted(
        (3, st.tuples(st.integers(-6, 5), st.integers(-6, 5), st.integers(1, 6), st.integers(1, 6)).map(
            lambda t: (t[0], t[1], t[0] + t[2], t[1] + t[3])
        )),
        (1, boxes(kernel, frac_bits)),
    ).map(lambda b: tuple(_as_kernel(Fraction(v), kernel) for v in b))
    return small.flatmap(lambda w: st.tuples(st.just(w), make(w, kernel, frac_bits)))
