// The one-line calls (clipkit/facade.hpp, through clipkit/clipkit.hpp): each
// is the full template it stands for, with the kernel chosen by the
// coordinate type, for every kernel.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "clipkit/clipkit.hpp"

namespace {

using clipkit::BooleanOp;
using clipkit::FillRule;
using clipkit::MultiPolygon;
using clipkit::Polygon;
using clipkit::Rational;
using clipkit::Ring;

template <class T>
T v(int x) {
  return T(x);
}

// Two overlapping squares with a hole in the first, and a bow-tie.
template <class T>
struct Shapes {
  Polygon<T> a{
      Ring<T>{{v<T>(0), v<T>(0)}, {v<T>(6), v<T>(0)}, {v<T>(6), v<T>(6)}, {v<T>(0), v<T>(6)}},
      {Ring<T>{{v<T>(1), v<T>(1)}, {v<T>(1), v<T>(2)}, {v<T>(2), v<T>(2)}, {v<T>(2), v<T>(1)}}}};
  Polygon<T> b{
      Ring<T>{{v<T>(3), v<T>(3)}, {v<T>(9), v<T>(3)}, {v<T>(9), v<T>(9)}, {v<T>(3), v<T>(9)}}};
  Polygon<T> bow{
      Ring<T>{{v<T>(0), v<T>(0)}, {v<T>(8), v<T>(8)}, {v<T>(8), v<T>(0)}, {v<T>(0), v<T>(8)}}};
};

template <class T>
void check_all() {
  using K = clipkit::KernelFor_t<T>;
  const Shapes<T> s;
  const MultiPolygon<T> ma{s.a}, mb{s.b};
  for (const FillRule f : {FillRule::even_odd, FillRule::nonzero}) {
    clipkit::BooleanOptions o;
    o.fill = f;
    EXPECT_EQ(clipkit::intersection(s.a, s.b, f),
              clipkit::boolean_op<K>(BooleanOp::intersection, ma, mb, o).polygons);
    EXPECT_EQ(clipkit::union_(ma, mb, f),
              clipkit::boolean_op<K>(BooleanOp::union_, ma, mb, o).polygons);
    EXPECT_EQ(clipkit::difference(s.a, s.b, f),
              clipkit::boolean_op<K>(BooleanOp::difference, ma, mb, o).polygons);
    EXPECT_EQ(clipkit::xor_(ma, mb, f),
              clipkit::boolean_op<K>(BooleanOp::xor_, ma, mb, o).polygons);
    clipkit::tess::TessOptions to;
    to.fill = f;
    const auto t = clipkit::triangulate(s.bow, f);
    const auto u = clipkit::tess::triangulate<K>(MultiPolygon<T>{s.bow}, to);
    EXPECT_EQ(t.vertices, u.vertices);
    EXPECT_EQ(t.triangles, u.triangles);
    clipkit::raster::FillOptions fo;
    fo.fill = f;
    const std::vector<Ring<T>> rings{s.a.outer(), s.a.holes()[0]};
    EXPECT_EQ(clipkit::rasterize(s.a, 8, 8, f),
              clipkit::raster::coverage<K>(std::span<const Ring<T>>(rings), 8, 8, fo));
  }
  // The default rules: even-odd for the Boolean operations, non-zero for
  // rasterization; and the one-line clip of a polygon.
  EXPECT_EQ(clipkit::intersection(s.a, s.b), clipkit::intersection(s.a, s.b, FillRule::even_odd));
  EXPECT_EQ(clipkit::rasterize(s.bow, 8, 8), clipkit::rasterize(s.bow, 8, 8, FillRule::nonzero));
  const clipkit::Box2<T> box{v<T>(2), v<T>(2), v<T>(4), v<T>(4)};
  EXPECT_EQ(clipkit::clip(s.b, box), clipkit::clip_polygon<K>(s.b, box));
}

TEST(Facade, FloatKernelFromDouble) {
  check_all<double>();
}
TEST(Facade, FixedKernelFromInt32) {
  check_all<std::int32_t>();
}
TEST(Facade, ExactKernelFromRational) {
  check_all<Rational>();
}

// The answer itself, once: two 6 x 6 squares overlapping in 3 x 3.
TEST(Facade, IntersectionOfTwoSquares) {
  const Shapes<double> s;
  const auto r = clipkit::intersection(s.b, Polygon<double>{s.a.outer()});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(clipkit::twice_signed_area<clipkit::FloatKernel>(r[0].outer()) == 18);
}

}  // namespace
