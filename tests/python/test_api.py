"""The Python module's contract: inputs in every form, results in every form,
the three kernels, errors, the GIL (docs/PYTHON.md)."""

import threading
import time
from fractions import Fraction

import numpy as np
import pytest

import clipkit

SQ = [(0, 0), (2, 0), (2, 2), (0, 2)]
SQ2 = np.array([(1, 1), (3, 1), (3, 3), (1, 3)], dtype=float)


def test_version():
    assert clipkit.__version__.count(".") == 2


@pytest.mark.parametrize("kernel", ["float", "fixed", "exact"])
def test_the_four_operations_on_two_squares(kernel):
    expect = {"intersection": 1, "union": 7, "difference": 3, "xor": 6}
    for op, area in expect.items():
        r = clipkit.boolean(op, SQ, SQ2, kernel=kernel)
        assert r.kernel == kernel
        assert r.exact_area() == area
        assert r.area() == area
    assert clipkit.intersection(SQ, SQ2, kernel=kernel).wkt == "POLYGON((1 1,2 1,2 2,1 2,1 1))"
    assert clipkit.union(SQ, SQ2, kernel=kernel).exact_area() == 7
    assert clipkit.difference(SQ, SQ2, kernel=kernel).exact_area() == 3
    assert clipkit.xor(SQ, SQ2, kernel=kernel).exact_area() == 6


def test_every_input_form_gives_the_same_result():
    wkt = "POLYGON((1 1,3 1,3 3,1 3,1 1))"
    geo = {"type": "Polygon", "coordinates": [[(1, 1), (3, 1), (3, 3), (1, 3), (1, 1)]]}
    arrays = clipkit.from_arrays(SQ2, [0, 4], [0, 1])
    previous = clipkit.union(SQ2, SQ2)

    class HasGeoInterface:
        __geo_interface__ = geo

    forms = [wkt, geo, arrays, previous, HasGeoInterface(), SQ2, SQ2.tolist(), [SQ2], clipkit.from_wkt(wkt)]
    results = [clipkit.intersection(SQ, f).wkt for f in forms]
    assert results == ["POLYGON((1 1,2 1,2 2,1 2,1 1))"] * len(forms)


def test_a_list_of_rings_is_a_polygon_with_holes():
    outer = [(0, 0), (10, 0), (10, 10), (0, 10)]
    hole = [(2, 2), (2, 8), (8, 8), (8, 2)]
    r = clipkit.union([outer, hole], "POLYGON EMPTY")
    assert r.exact_area() == 100 - 36
    assert len(r.ring_offsets) == 3 and list(r.polygon_offsets) == [0, 2]


def test_flat_arrays_in_and_out():
    xy = np.array([(0, 0), (2, 0), (2, 2), (0, 2), (5, 5), (6, 5), (6, 6), (5, 6)], dtype=float)
    two = clipkit.from_arrays(xy, [0, 4, 8])  # polygon_offsets None: each ring a polygon
    r = clipkit.union(two, "POLYGON EMPTY")
    assert len(r) == 2
    assert r.xy.shape == (8, 2) and r.xy.dtype == np.float64
    assert list(r.ring_offsets) == [0, 4, 8] and list(r.polygon_offsets) == [0, 1, 2]
    assert r.exact_area() == 5


def test_shapely_interop():
    shapely_geometry = pytest.importorskip("shapely.geometry")
    shapely_wkt = pytest.importorskip("shapely.wkt")
    a, b = shapely_geometry.box(0, 0, 2, 2), shapely_geometry.box(1, 1, 3, 3)
    r = clipkit.union(a, b)
    assert shapely_geometry.shape(r).area == 7
    assert shapely_wkt.loads(r.wkt).equals(a.union(b))
    mp = shapely_geometry.MultiPolygon([a, shapely_geometry.box(5, 5, 6, 6)])
    assert clipkit.intersection(mp, shapely_geometry.box(0, 0, 10, 10)).exact_area() == 5


def test_exact_results_are_fractions():
    a = "POLYGON((0 0,1 0,0 1,0 0))"
    b = "POLYGON((0 0,1 0,1 1/3,0 0))"
    r = clipkit.intersection(a, b, kernel="exact")
    assert r.wkt == "POLYGON((0 0,1 0,3/4 1/4,0 0))"
    assert r.exact_xy() == [(0, 0), (1, 0), (Fraction(3, 4), Fraction(1, 4))]
    assert all(isinstance(v, Fraction) for p in r.exact_xy() for v in p)
    assert r.exact_area() == Fraction(1, 8)
    assert r.to_wkt(decimal=True) == "POLYGON((0 0,1 0,0.75 0.25,0 0))"
    # Fraction coordinates are read exactly (not through doubles).
    third = [(0, 0), (Fraction(1, 3), 0), (0, Fraction(1, 3))]
    assert clipkit.union(third, "POLYGON EMPTY", kernel="exact").exact_area() == Fraction(1, 18)


def test_fixed_kernel_grid():
    r = clipkit.intersection(SQ, SQ2, kernel="fixed", frac_bits=4)
    assert r.frac_bits == 4
    assert r.grid.tolist() == [[16, 16], [32, 16], [32, 32], [16, 32]]
    # 1/3 on the 2^-4 grid: 5/16.
    r = clipkit.union([(0, 0), (1 / 3, 0), (0, 1)], "POLYGON EMPTY", kernel="fixed", frac_bits=4)
    assert sorted(set(r.grid.ravel().tolist())) == [0, 5, 16]


def test_fill_rules():
    # Two copies of one square as separate polygons: even-odd cancels them,
    # nonzero and |w| >= 2 keep the square.
    same = clipkit.from_arrays(np.array(SQ + SQ, float), [0, 4, 8])
    assert clipkit.union(same, "POLYGON EMPTY", fill="even-odd").exact_area() == 0
    assert clipkit.union(same, "POLYGON EMPTY", fill="nonzero").exact_area() == 4
    assert clipkit.union(same, "POLYGON EMPTY", fill="abs-geq-two").exact_area() == 4
    assert clipkit.union(same, "POLYGON EMPTY", fill="negative").exact_area() == 0
    # fill_b: the clip operand's own rule.
    assert clipkit.intersection(SQ, same, fill="even-odd", fill_b="nonzero").exact_area() == 4


def test_clip_splits_a_comb_into_its_teeth():
    comb = [(0, 0), (4, 0), (4, 1), (3, 1), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
    r = clipkit.clip(comb, (0, 2, 4, 4))
    assert r.wkt == "MULTIPOLYGON(((0 2,1 2,1 3,0 3,0 2)),((2 2,3 2,3 3,2 3,2 2)))"


def test_clip_of_a_bow_tie_is_valid():
    bow = "POLYGON((-1 -1, 1 1, 1 -1, -1 1, -1 -1))"
    for kernel in ["float", "fixed", "exact"]:
        r = clipkit.clip(bow, (-1, -1, 1, 0), kernel=kernel)
        assert clipkit.oracle.is_valid(r), r.wkt
        assert r.exact_area() == 1


def test_clip_merges_overlapping_members():
    two = "MULTIPOLYGON(((0 0, 2 0, 2 2, 0 2, 0 0)), ((1 1, 3 1, 3 3, 1 3, 1 1)))"
    for kernel in ["float", "fixed", "exact"]:
        r = clipkit.clip(two, (0, 0, 4, 4), kernel=kernel)
        assert clipkit.oracle.is_valid(r), r.wkt
        assert r.wkt == "POLYGON((0 0,2 0,2 1,3 1,3 3,1 3,1 2,0 2,0 0))"
        assert r.exact_area() == 7


def test_clip_segments():
    seg = np.array([(0, 0, 4, 4), (5, 5, 6, 6), (1.5, 1.5, 2, 2)])
    r = clipkit.clip_segments(seg, (1, 1, 3, 3))
    assert r.status.tolist() == [2, 0, 1]
    assert r.segments[0].tolist() == [1, 1, 3, 3]
    assert r.exact is None
    r = clipkit.clip_segments(seg, (1, 1, 3, 3), kernel="exact")
    assert r.exact[0] == (1, 1, 3, 3) and r.exact[1] is None


def test_triangulate():
    star = [(np.cos(k * np.pi / 5) * (1 + k % 2), np.sin(k * np.pi / 5) * (1 + k % 2)) for k in range(10)]
    t = clipkit.triangulate(star)
    assert t.triangles.shape == (8, 3)  # n - 2
    assert abs(t.area() - clipkit.union(star, "POLYGON EMPTY").area()) < 1e-12
    e = clipkit.triangulate(SQ, kernel="exact")
    assert e.exact_area() == 4
    assert clipkit.triangulate(SQ, delaunay=True).triangles.shape == (2, 3)


def test_scan_convert():
    m = clipkit.scan_convert([(0, 0), (3, 0), (3, 2), (0, 2)], 4, 4)
    assert m.shape == (4, 4) and m.dtype == np.uint8
    assert m.tolist() == [[1, 1, 1, 0], [1, 1, 1, 0], [0, 0, 0, 0], [0, 0, 0, 0]]  # row 0 at the bottom
    # Pixel centres at half-integers: a triangle that covers (0.5, 0.5) only.
    tri = [(0, 0), (1.2, 0), (0, 1.2)]
    assert int(clipkit.scan_convert(tri, 2, 2).sum()) == 1


def test_oracle():
    assert clipkit.oracle.reference_area([(0, 0), (3, 0), (0, 3)]) == Fraction(9, 2)
    r = clipkit.oracle.reference_boolean("intersection", SQ, SQ2)
    assert r.kernel == "exact" and r.exact_area() == 1
    assert clipkit.oracle.reference_boolean_area("union", SQ, SQ2) == 7
    seg, t0, t1 = clipkit.oracle.clip_segment((0, 0, 4, 4), (1, 1, 3, 3))
    assert seg == (1, 1, 3, 3) and (t0, t1) == (Fraction(1, 4), Fraction(3, 4))
    assert clipkit.oracle.clip_segment((5, 5, 6, 6), (1, 1, 3, 3)) is None
    assert clipkit.oracle.invalidity("POLYGON((0 0,1 1,1 0,0 1,0 0))") == "polygon 0 shell: self-intersecting"
    assert clipkit.oracle.is_valid(SQ)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: clipkit.intersection([(0, 0), (float("nan"), 0), (1, 1)], SQ), "a: point 1 x: coordinate nan is not a number"),
        (lambda: clipkit.intersection("POLYGON((0 0,", SQ), "a: column 14: expected a number"),
        (lambda: clipkit.intersection(SQ, SQ, kernel="double"), "kernel 'double' is not one of"),
        (lambda: clipkit.intersection(SQ, SQ, fill="odd"), "fill_a: fill rule 'odd'"),
        (lambda: clipkit.boolean("meet", SQ, SQ), "op 'meet'"),
        (lambda: clipkit.intersection(SQ, SQ, kernel="fixed", frac_bits=99), "frac_bits 99 outside"),
        (lambda: clipkit.intersection([(1e300, 0), (1, 0), (0, 1)], SQ), "exceeds the float kernel limit"),
        (lambda: clipkit.intersection(clipkit.from_arrays(SQ2, [0, 5]), SQ), "ring_offsets must end at the number of points (4), not 5"),
        (lambda: clipkit.intersection(clipkit.from_arrays(SQ2, [0, 4], [0, 0, 1]), SQ), "polygon_offsets[1] = 0 does not increase"),
        (lambda: clipkit.intersection(np.zeros((3, 3)), SQ), "shape (n, 2)"),
        (lambda: clipkit.intersection(42, SQ), "expected polygons"),
        (lambda: clipkit.intersection({"type": "LineString", "coordinates": []}, SQ), "got type 'LineString'"),
        (lambda: clipkit.clip(SQ, (1, 1, 0, 2)), "window"),
        (lambda: clipkit.scan_convert(SQ, 0, 4), "framebuffer size 0x4 outside"),
    ],
)
def test_errors_are_value_errors_with_clipkits_message(call, message):
    with pytest.raises(ValueError) as e:
        call()
    assert message in str(e.value)


def _random_ring(n, seed):
    rng = np.random.default_rng(seed)
    return rng.uniform(0, 1000, size=(n, 2))


def test_the_gil_is_released_during_a_long_call():
    a, b = _random_ring(300, 1), _random_ring(300, 2)
    t0 = time.perf_counter()
    clipkit.intersection(a, b, fill="nonzero")
    single = time.perf_counter() - t0
    # How far this thread counts in that time with the GIL to itself.
    solo = 0
    t0 = time.perf_counter()
    while time.perf_counter() - t0 < single:
        solo += 1
    counter = [0]
    inside = []
    done = threading.Event()

    def worker():
        before = counter[0]
        clipkit.intersection(a, b, fill="nonzero")
        inside.append(counter[0] - before)
        done.set()

    th = threading.Thread(target=worker)
    th.start()
    while not done.is_set():
        counter[0] += 1
        time.perf_counter()  # the same work per step as the solo loop
    th.join()
    # Released: this thread counts through most of the worker's call (two
    # cores). Held for the whole call: it could count only around the call's
    # entry and exit, a few switch intervals (5 ms each) out of `single`.
    assert single > 0.1, "the call is too short to tell"
    assert inside[0] > 0.3 * solo, (inside[0], solo, single)


def test_out_of_memory_is_a_memory_error():
    # In a child process whose address space is limited to what it uses plus
    # 64 MiB, the union of two combs of 1,500 teeth (2.25 million crossings)
    # raises MemoryError with clipkit's message, and the interpreter goes on.
    import subprocess
    import sys

    child = r"""
import resource
import numpy as np
import clipkit
t = 1500
a = [(2.0 * i + d, 0.0 if d == 0 else 4.0 * t) for i in range(t) for d in (0, 1)]
a += [(2.0 * t, -1.0), (0.0, -1.0)]
b = [(y, x) for (x, y) in a]
b = [(x, y + 0.5) for (x, y) in b]
pages = int(open("/proc/self/statm").read().split()[0])
limit = pages * resource.getpagesize() + (64 << 20)
resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
try:
    clipkit.union(a, b, fill="nonzero")
except MemoryError as e:
    print("MemoryError:", e)
"""
    r = subprocess.run([sys.executable, "-c", child], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "MemoryError: memory: out of memory"
