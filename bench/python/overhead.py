#!/usr/bin/env python3
"""The Python module's overhead over the C++ call (issue 18's target: <= 1.2x).

Two random star-shaped polygons of N vertices (default 1,000; angles
2 pi (i + u_i) / N, radii uniform in [50, 300], centres (0, 0) and (60, 40),
as bench/boolean_shapes.hpp's boolean_star), intersected with the float
kernel under even-odd:
  python  clipkit.intersection(a, b) from two (N, 2) NumPy arrays, result
          read back as NumPy arrays (.xy, .ring_offsets, .polygon_offsets)
  c++     the same boolean_op<FloatKernel> on the same operands, already
          converted, plus building the result arrays (timed in C++, in this
          process: clipkit._clipkit._time_cpp_intersection)
Best of R repetitions each, interleaved in rounds; prints both and the ratio.
  PYTHONPATH=build/default/python /usr/bin/python3 bench/python/overhead.py [N] [R]
"""
import math
import sys
import time

import numpy as np

import clipkit
from clipkit import _clipkit


def star(n, cx, cy, rng):
    u = rng.uniform(0, 1, n)
    a = 2 * math.pi * (np.arange(n) + u) / n
    r = rng.uniform(50, 300, n)
    return np.column_stack([cx + r * np.cos(a), cy + r * np.sin(a)])


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
    reps = int(sys.argv[2]) if len(sys.argv) > 2 else 20
    rng = np.random.default_rng(0x626F6F6C)
    a, b = star(n, 0, 0, rng), star(n, 60, 40, rng)
    spec_a = (a, np.array([0, n], dtype=np.int64), None)
    spec_b = (b, np.array([0, n], dtype=np.int64), None)
    best_py = best_cpp = math.inf
    for _ in range(5):  # rounds, interleaved
        best_cpp = min(best_cpp, _clipkit._time_cpp_intersection(spec_a, spec_b, reps))
        for _ in range(reps):
            t0 = time.perf_counter()
            r = clipkit.intersection(a, b)
            xy, ro, po = r.xy, r.ring_offsets, r.polygon_offsets
            best_py = min(best_py, time.perf_counter() - t0)
    print(f"stars of {n} vertices, result {len(po) - 1} polygon(s), {len(xy)} points")
    print(f"c++     {best_cpp * 1e3:.3f} ms")
    print(f"python  {best_py * 1e3:.3f} ms")
    print(f"ratio   {best_py / best_cpp:.3f}x (target <= 1.2x)")


if __name__ == "__main__":
    main()
