// One-line calls (issue 18): the Boolean operations, tessellation and
// rasterization with the kernel chosen from the coordinate type (double:
// the float kernel; std::int32_t: the fixed kernel, coordinates in grid
// units; Rational: the exact kernel), in the spirit of Clipper2's clipper.h.
// Each is exactly the full template it names (tests/unit/test_facade.cpp):
//   auto r = clipkit::intersection(a, b);          // boolean_op<K>(intersection, ...)
//   auto t = clipkit::triangulate(polygon);        // tess::triangulate<K>
//   auto m = clipkit::rasterize(polygon, 64, 64);  // raster::coverage<K>
// Polygon clipping and line clipping already have such calls:
// clipkit::clip(polygon, box), clipkit::clip(segment, box). The fill rule
// defaults to even-odd for the Boolean operations and tessellation (as
// BooleanOptions and TessOptions) and to non-zero for rasterization (as
// FillOptions, GL's rule for polygons).
#pragma once

#include "clipkit/clip/boolean.hpp"
#include "clipkit/clip/line_clip.hpp"
#include "clipkit/core/fill_rule.hpp"
#include "clipkit/core/polygon.hpp"
#include "clipkit/raster/fill.hpp"
#include "clipkit/tess/triangulate.hpp"

namespace clipkit {

namespace facade_detail {
template <class T>
MultiPolygon<T> one(const Polygon<T>& p) {
  return MultiPolygon<T>{p};
}
template <class T, Kernel K = KernelFor_t<T>>
MultiPolygon<T> run(BooleanOp op, const MultiPolygon<T>& a, const MultiPolygon<T>& b,
                    FillRule fill) {
  BooleanOptions o;
  o.fill = fill;
  return boolean_op<K>(op, a, b, o).polygons;
}
}  // namespace facade_detail

// The region of a and of b under `fill`, combined: valid polygons (outer
// rings counter-clockwise, holes clockwise), docs/ALGORITHMS.md §27.
template <class T>
MultiPolygon<T> intersection(const MultiPolygon<T>& a, const MultiPolygon<T>& b,
                             FillRule fill = FillRule::even_odd) {
  return facade_detail::run(BooleanOp::intersection, a, b, fill);
}
template <class T>
MultiPolygon<T> union_(const MultiPolygon<T>& a, const MultiPolygon<T>& b,
                       FillRule fill = FillRule::even_odd) {
  return facade_detail::run(BooleanOp::union_, a, b, fill);
}
template <class T>
MultiPolygon<T> difference(const MultiPolygon<T>& a, const MultiPolygon<T>& b,
                           FillRule fill = FillRule::even_odd) {
  return facade_detail::run(BooleanOp::difference, a, b, fill);
}
template <class T>
MultiPolygon<T> xor_(const MultiPolygon<T>& a, const MultiPolygon<T>& b,
                     FillRule fill = FillRule::even_odd) {
  return facade_detail::run(BooleanOp::xor_, a, b, fill);
}
template <class T>
MultiPolygon<T> intersection(const Polygon<T>& a, const Polygon<T>& b,
                             FillRule fill = FillRule::even_odd) {
  return intersection(facade_detail::one(a), facade_detail::one(b), fill);
}
template <class T>
MultiPolygon<T> union_(const Polygon<T>& a, const Polygon<T>& b,
                       FillRule fill = FillRule::even_odd) {
  return union_(facade_detail::one(a), facade_detail::one(b), fill);
}
template <class T>
MultiPolygon<T> difference(const Polygon<T>& a, const Polygon<T>& b,
                           FillRule fill = FillRule::even_odd) {
  return difference(facade_detail::one(a), facade_detail::one(b), fill);
}
template <class T>
MultiPolygon<T> xor_(const Polygon<T>& a, const Polygon<T>& b, FillRule fill = FillRule::even_odd) {
  return xor_(facade_detail::one(a), facade_detail::one(b), fill);
}

// The region of the rings (every ring of every member) under `fill`,
// triangulated (docs/ALGORITHMS.md §26).
template <class T, Kernel K = KernelFor_t<T>>
tess::Triangulation<T> triangulate(const MultiPolygon<T>& mp, FillRule fill = FillRule::even_odd) {
  tess::TessOptions o;
  o.fill = fill;
  return tess::triangulate<K>(mp, o);
}
template <class T, Kernel K = KernelFor_t<T>>
tess::Triangulation<T> triangulate(const Polygon<T>& p, FillRule fill = FillRule::even_odd) {
  return triangulate<T, K>(facade_detail::one(p), fill);
}

// The coverage mask (one byte per pixel, rows from the bottom) of the rings
// under `fill` in a width x height framebuffer, pixel centres at
// half-integers (docs/ALGORITHMS.md §18). The fixed kernel reads its
// coordinates with `subpixel_bits` fractional bits (default 8).
template <class T, Kernel K = KernelFor_t<T>>
raster::CoverageMask rasterize(const MultiPolygon<T>& mp, int width, int height,
                               FillRule fill = FillRule::nonzero, int subpixel_bits = 8) {
  std::vector<Ring<T>> rings;
  for (const Polygon<T>& p : mp)
    for (std::size_t i = 0; i < p.num_rings(); ++i) rings.push_back(p.ring(i));
  raster::FillOptions o;
  o.fill = fill;
  o.subpixel_bits = subpixel_bits;
  return raster::coverage<K>(std::span<const Ring<T>>(rings), width, height, o);
}
template <class T, Kernel K = KernelFor_t<T>>
raster::CoverageMask rasterize(const Polygon<T>& p, int width, int height,
                               FillRule fill = FillRule::nonzero, int subpixel_bits = 8) {
  return rasterize<T, K>(facade_detail::one(p), width, height, fill, subpixel_bits);
}

}  // namespace clipkit
