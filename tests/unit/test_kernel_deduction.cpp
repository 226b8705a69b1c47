// Every entry point deduces the kernel from the coordinate type
// (KernelFor_t: double -> float, std::int32_t -> fixed, Rational -> exact)
// and gives the explicit kernel's result, value for value.
#include <gtest/gtest.h>

#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "clipkit/clip/boolean.hpp"
#include "clipkit/clip/polygon_clip.hpp"
#include "clipkit/core/kernel.hpp"
#include "clipkit/core/rational.hpp"
#include "clipkit/raster/fill.hpp"
#include "clipkit/raster/framebuffer.hpp"
#include "clipkit/raster/triangle.hpp"
#include "clipkit/tess/triangulate.hpp"

namespace {

using namespace clipkit;
using clipkit::tess::convex_partition;
using clipkit::tess::triangulate;

static_assert(std::is_same_v<KernelFor_t<double>, FloatKernel>);
static_assert(std::is_same_v<KernelFor_t<std::int32_t>, FixedKernel>);
static_assert(std::is_same_v<KernelFor_t<Rational>, ExactKernel>);

template <class T>
T coord(int v) {
  if constexpr (std::is_same_v<T, Rational>)
    return Rational(v, 2);  // halves: exact, and off the integer grid
  else
    return static_cast<T>(v);
}

// A concave subject (an L, open ring) and an overlapping square, in the
// coordinate type T.
template <class T>
MultiPolygon<T> subject() {
  const auto p = [](int x, int y) { return Point2<T>{coord<T>(x), coord<T>(y)}; };
  return {Polygon<T>(Ring<T>{p(0, 0), p(40, 0), p(40, 12), p(12, 12), p(12, 40), p(0, 40)})};
}
template <class T>
MultiPolygon<T> square() {
  const auto p = [](int x, int y) { return Point2<T>{coord<T>(x), coord<T>(y)}; };
  return {Polygon<T>(Ring<T>{p(6, 6), p(30, 6), p(30, 30), p(6, 30)})};
}

template <class T>
void deduced_equals_explicit() {
  using K = KernelFor_t<T>;
  const MultiPolygon<T> a = subject<T>(), b = square<T>();
  const std::vector<Ring<T>> ra{a[0].outer()}, rb{b[0].outer()};
  const std::span<const Ring<T>> sa(ra), sb(rb);

  for (const BooleanOp op :
       {BooleanOp::intersection, BooleanOp::union_, BooleanOp::difference, BooleanOp::xor_}) {
    const auto deduced = boolean_op(op, a, b);
    const auto explicit_k = boolean_op<K>(op, a, b);
    EXPECT_EQ(deduced.polygons, explicit_k.polygons) << to_string(op);
    EXPECT_FALSE(deduced.polygons.empty()) << to_string(op);
    EXPECT_EQ(boolean_op(op, sa, sb).polygons, boolean_op<K>(op, sa, sb).polygons);
  }

  const auto t = triangulate(a);
  const auto tk = triangulate<K>(a);
  EXPECT_EQ(t.vertices, tk.vertices);
  EXPECT_EQ(t.triangles, tk.triangles);
  EXPECT_EQ(t.triangles.size(), 4u);  // n + 2h - 2 on simple input: 6 vertices, no hole
  EXPECT_EQ(triangulate(sa).triangles, triangulate<K>(sa).triangles);
  EXPECT_EQ(convex_partition(a).pieces, convex_partition<K>(a).pieces);
  EXPECT_EQ(convex_partition(sa).pieces, convex_partition<K>(sa).pieces);
  EXPECT_EQ(convex_partition(t).pieces, convex_partition<K>(tk).pieces);
  EXPECT_EQ(convex_partition(t).pieces.size(), 2u);  // the L: two convex pieces

  const Box2<T> window{coord<T>(2), coord<T>(2), coord<T>(20), coord<T>(20)};
  EXPECT_EQ(clip(a[0], window), clip_polygon<K>(a[0], window));

  // Raster entry points (coordinates in pixels: the fixed kernel's grid at 0
  // subpixel bits; the option is ignored by the others).
  raster::FillOptions fo;
  fo.threads = 1;
  fo.subpixel_bits = 0;
  raster::TriangleOptions to;
  to.subpixel_bits = 0;
  const auto spans = raster::scan_convert(sa, 48, 48, fo);
  EXPECT_EQ(spans, raster::scan_convert<K>(sa, 48, 48, fo));
  EXPECT_FALSE(spans.empty());
  EXPECT_EQ(raster::coverage(sa, 48, 48, fo), raster::coverage<K>(sa, 48, 48, fo));
  raster::Framebuffer f1(48, 48), f2(48, 48);
  raster::fill_rings(f1, sa, raster::Rgba8{1, 2, 3, 255}, fo);
  raster::fill_rings<K>(f2, sa, raster::Rgba8{1, 2, 3, 255}, fo);
  EXPECT_EQ(f1.colors(), f2.colors());
  const Point2<T> p0{coord<T>(1), coord<T>(1)}, p1{coord<T>(30), coord<T>(3)},
      p2{coord<T>(9), coord<T>(25)};
  const auto ts = raster::triangle_spans(p0, p1, p2, 48, 48, to);
  EXPECT_EQ(ts, raster::triangle_spans<K>(p0, p1, p2, 48, 48, to));
  EXPECT_FALSE(ts.empty());
  EXPECT_EQ(raster::triangle_coverage(p0, p1, p2, 48, 48, to),
            raster::triangle_coverage<K>(p0, p1, p2, 48, 48, to));
}

TEST(KernelDeduction, DoubleCoordinatesUseTheFloatKernel) {
  deduced_equals_explicit<double>();
}
TEST(KernelDeduction, Int32CoordinatesUseTheFixedKernel) {
  deduced_equals_explicit<std::int32_t>();
}
TEST(KernelDeduction, RationalCoordinatesUseTheExactKernel) {
  deduced_equals_explicit<Rational>();
}

}  // namespace
