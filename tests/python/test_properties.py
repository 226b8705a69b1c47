"""Properties of the Python module against the CGAL oracle, on clipkit's own
Hypothesis strategies (clipkit.strategies). Cases per property:
CLIPKIT_PY_CASES (default 200)."""

import os
from fractions import Fraction

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import clipkit
from clipkit import oracle
from clipkit import strategies as cks

CASES = int(os.environ.get("CLIPKIT_PY_CASES", "200"))
PROP = settings(
    max_examples=CASES,
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much, HealthCheck.data_too_large],
)
KERNELS = ["float", "fixed", "exact"]


def window_polygon(w):
    xmin, ymin, xmax, ymax = w
    return [(xmin, ymin), (xmax, ymin), (xmax, ymax), (xmin, ymax)]


def exact_of(v):
    return Fraction(v)


@pytest.mark.parametrize("kernel", KERNELS)
@PROP
@given(data=st.data())
def test_valid_polygons_strategy_gives_valid_sets(kernel, data):
    w = data.draw(cks.boxes(kernel))
    p = data.draw(cks.valid_polygons(w, kernel))
    assert oracle.is_valid(p)


@pytest.mark.parametrize("kernel", KERNELS)
@PROP
@given(data=st.data())
def test_clip_is_valid_and_exact_clip_is_the_oracles_region(kernel, data):
    # Members of a multipolygon are clipped one by one (docs/PYTHON.md, as
    # the library): each member's pieces are a valid set for its even-odd
    # region inside the window. Cases drawn in the kernel's own values.
    w, mp = data.draw(cks.polygon_cases(kernel=kernel))
    for member in mp["coordinates"]:
        p = {"type": "Polygon", "coordinates": member}
        try:
            r = clipkit.clip(p, w, kernel=kernel)
        except ValueError as e:
            # Only the rounded kernels reject values, and only with a message.
            assert kernel != "exact" and "coordinate" in str(e)
            continue
        assert oracle.invalidity(r) == "", (p, w, r.wkt)
        expected = oracle.reference_boolean_area("intersection", p, window_polygon(w))
        if kernel == "exact":
            assert r.exact_area() == expected
        elif kernel == "float":
            # Vertices within 4 ulp(M) of the exact ones (docs/ALGORITHMS.md,
            # polygon clipping), or snap rounded on the Boolean route; a loose
            # area check on top of validity.
            scale = max(abs(float(v)) for v in w) + 1
            assert abs(float(r.exact_area() - expected)) <= 1e-6 * scale * scale * max(1, len(r.xy))


@PROP
@given(case=cks.polygon_cases(kernel="exact", valid=True), op=st.sampled_from(["intersection", "union", "difference", "xor"]))
def test_exact_boolean_equals_the_oracle(case, op):
    w, p = case
    q = window_polygon(w)
    r = clipkit.boolean(op, p, q, kernel="exact")
    ref = oracle.reference_boolean(op, p, q)
    assert r.exact_area() == ref.exact_area()
    assert oracle.is_valid(r)
    assert r.wkt == ref.wkt  # both canonical


@pytest.mark.parametrize("fill", ["even-odd", "nonzero"])
@PROP
@given(case=cks.polygon_cases(kernel="exact", valid=False))
def test_exact_union_of_anything_has_the_fill_rules_area(fill, case):
    _, p = case
    r = clipkit.union(p, "POLYGON EMPTY", fill=fill, kernel="exact")
    assert oracle.is_valid(r)
    assert r.exact_area() == oracle.reference_area(p, fill=fill)


@pytest.mark.parametrize("kernel", KERNELS)
@PROP
@given(data=st.data())
def test_segment_clip_decisions_are_exact(kernel, data):
    w, seg = data.draw(cks.rect_cases(kernel))
    r = clipkit.clip_segments([seg], w, kernel=kernel)
    ref = oracle.clip_segment(seg, w)
    status = int(r.status[0])
    if ref is None:
        assert status == 0
        return
    (ex0, ey0, ex1, ey1), t0, t1 = ref
    assert status == (1 if (t0, t1) == (0, 1) else 2)
    if kernel == "exact":
        assert r.exact[0] == (ex0, ey0, ex1, ey1)
    elif status == 1:
        assert [exact_of(v) for v in r.segments[0]] == [exact_of(v) for v in seg]


@PROP
@given(case=cks.polygon_cases(kernel="exact", valid=True))
def test_exact_triangulation_covers_the_region(case):
    _, p = case
    t = clipkit.triangulate(p, kernel="exact")
    assert t.exact_area() == oracle.reference_area(p)
