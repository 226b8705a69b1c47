// Homogeneous frustum clipping of polygons with attributes: hand-computed
// cases in every kernel (include/clipkit/clip/polygon_homogeneous.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "clipkit/clip/polygon_homogeneous.hpp"

namespace {

using namespace clipkit;

template <class K>
class PolygonHomogeneousTest : public ::testing::Test {};
using Kernels = ::testing::Types<FloatKernel, FixedKernel, ExactKernel>;
TYPED_TEST_SUITE(PolygonHomogeneousTest, Kernels);

// A value p/q in kernel K (exact in every kernel for the values used here;
// fixed-kernel values are grid units).
template <Kernel K>
typename K::FT val(long p, long q = 1) {
  Rational r{mpz_class(p), mpz_class(q)};
  r.canonicalize();
  return K::from_rational(r, 0, "test", /*require_exact=*/true);
}

template <Kernel K>
HPoint<typename K::FT> hp(long x, long y, long z, long w, long q = 1) {
  return {val<K>(x, q), val<K>(y, q), val<K>(z, q), val<K>(w, q)};
}

template <Kernel K>
HPolygon<typename K::FT> poly(std::vector<HPoint<typename K::FT>> v, std::size_t na = 0,
                              std::vector<double> attrs = {}) {
  HPolygon<typename K::FT> p;
  p.vertices = std::move(v);
  p.attribute_count = na;
  p.attributes = std::move(attrs);
  return p;
}

HVertexSource input(int i) {
  return {HVertexKind::input, i, -1};
}
HVertexSource edge(int e, int plane) {
  return {HVertexKind::edge, e, plane};
}
HVertexSource interior(int plane) {
  return {HVertexKind::interior, -1, plane};
}

template <Kernel K>
void expect_attributes(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    if constexpr (std::is_same_v<K, ExactKernel>)
      EXPECT_EQ(got[i], want[i]) << "attribute " << i;
    else
      EXPECT_DOUBLE_EQ(got[i], want[i]) << "attribute " << i;
  }
}

TYPED_TEST(PolygonHomogeneousTest, InsideIsUnchanged) {
  using K = TypeParam;
  const auto in = poly<K>({hp<K>(0, 0, 0, 4), hp<K>(2, 0, 1, 4), hp<K>(0, -3, 0, 4)}, 1, {1, 2, 3});
  const auto r = clip_polygon_homogeneous<K>(in);
  EXPECT_EQ(r.polygon, in);
  EXPECT_EQ(r.source, (std::vector<HVertexSource>{input(0), input(1), input(2)}));
  EXPECT_EQ(r.edge_on, (std::vector<std::int32_t>{0, 1, 2}));
  EXPECT_FALSE(r.origin_removed);
}

TYPED_TEST(PolygonHomogeneousTest, OutsideIsEmpty) {
  using K = TypeParam;
  // Beyond x = w.
  EXPECT_TRUE(clip_polygon_homogeneous<K>(
                  poly<K>({hp<K>(5, 0, 0, 1), hp<K>(6, 1, 0, 1), hp<K>(5, 2, 0, 2)}))
                  .empty());
  // Entirely behind the eye (w < 0): outside although x/w, y/w are in range.
  const auto behind = clip_polygon_homogeneous<K>(
      poly<K>({hp<K>(0, 0, 0, -1), hp<K>(-1, 0, 0, -2), hp<K>(0, -1, 0, -2)}));
  EXPECT_TRUE(behind.empty());
  EXPECT_TRUE(behind.polygon.attributes.empty());
  EXPECT_TRUE(clip_polygon_homogeneous<K>(poly<K>({})).empty());
}

TYPED_TEST(PolygonHomogeneousTest, CrossingOnePlaneInterpolatesAttributes) {
  using K = TypeParam;
  // x <= w cuts vertex 1 off: edges 0 and 1 cross plane 1 at t = 1/2.
  const auto r = clip_polygon_homogeneous<K>(
      poly<K>({hp<K>(0, 0, 0, 2), hp<K>(4, 0, 0, 2), hp<K>(0, 2, 0, 2)}, 1, {0, 10, 20}));
  EXPECT_EQ(r.polygon.vertices,
            (std::vector<HPoint<typename K::FT>>{hp<K>(0, 0, 0, 2), hp<K>(2, 0, 0, 2),
                                                 hp<K>(2, 1, 0, 2), hp<K>(0, 2, 0, 2)}));
  expect_attributes<K>(r.polygon.attributes, {0, 5, 15, 20});
  EXPECT_EQ(r.source, (std::vector<HVertexSource>{input(0), edge(0, 1), edge(1, 1), input(2)}));
  EXPECT_EQ(r.edge_on, (std::vector<std::int32_t>{0, -1, 1, 2}));
}

TYPED_TEST(PolygonHomogeneousTest, CornerOfTwoPlanesMakesAnInteriorVertex) {
  using K = TypeParam;
  // The triangle x, y >= 0, x + y <= 4 (w = 2 scale) against x, y <= 1: the
  // unit square; its corner (1, 1) is where the cut along x = w meets y = w.
  // Attribute 1 is x + 2y, attribute 2 is 1 - x/2 - y/8 (in x/w, y/w units x 2).
  const auto r = clip_polygon_homogeneous<K>(
      poly<K>({hp<K>(0, 0, 0, 2), hp<K>(8, 0, 0, 2), hp<K>(0, 8, 0, 2)}, 2, {0, 1, 4, -1, 8, 0.5}));
  EXPECT_EQ(r.polygon.vertices,
            (std::vector<HPoint<typename K::FT>>{hp<K>(0, 0, 0, 2), hp<K>(2, 0, 0, 2),
                                                 hp<K>(2, 2, 0, 2), hp<K>(0, 2, 0, 2)}));
  expect_attributes<K>(r.polygon.attributes, {0, 1, 1, 0.5, 3, 0.375, 2, 0.875});
  EXPECT_EQ(r.source, (std::vector<HVertexSource>{input(0), edge(0, 1), interior(3), edge(2, 3)}));
  EXPECT_EQ(r.edge_on, (std::vector<std::int32_t>{0, -1, -1, 2}));
}

TYPED_TEST(PolygonHomogeneousTest, CrossingSeveralPlanesOfAllAxes) {
  using K = TypeParam;
  // A big triangle in the plane z = 0 containing the whole square |x|, |y| <= w:
  // the result is that square, every corner an interior or edge vertex.
  const auto r = clip_polygon_homogeneous<K>(
      poly<K>({hp<K>(-10, -10, 0, 1), hp<K>(30, -10, 0, 1), hp<K>(-10, 30, 0, 1)}));
  ASSERT_EQ(r.polygon.vertices.size(), 4u);
  std::vector<HPoint<typename K::FT>> want = {hp<K>(-1, -1, 0, 1), hp<K>(1, -1, 0, 1),
                                              hp<K>(1, 1, 0, 1), hp<K>(-1, 1, 0, 1)};
  for (const auto& w : want)
    EXPECT_NE(std::find(r.polygon.vertices.begin(), r.polygon.vertices.end(), w),
              r.polygon.vertices.end());
  for (auto s : r.source) EXPECT_EQ(s.kind, HVertexKind::interior);
  for (auto e : r.edge_on) EXPECT_EQ(e, -1);
}

TYPED_TEST(PolygonHomogeneousTest, VertexExactlyOnPlanes) {
  using K = TypeParam;
  // Inside with one vertex on x = w and one on the corner x = y = z = w.
  const auto in = poly<K>({hp<K>(1, 0, 0, 1), hp<K>(0, 0, 0, 1), hp<K>(1, 1, 1, 1)});
  EXPECT_EQ(clip_polygon_homogeneous<K>(in).polygon, in);
  // Touching from outside at one vertex: that vertex alone.
  const auto touch = clip_polygon_homogeneous<K>(
      poly<K>({hp<K>(1, 0, 0, 1), hp<K>(2, 1, 0, 1), hp<K>(2, -1, 0, 1)}, 1, {7, 8, 9}));
  EXPECT_EQ(touch.polygon.vertices, (std::vector<HPoint<typename K::FT>>{hp<K>(1, 0, 0, 1)}));
  expect_attributes<K>(touch.polygon.attributes, {7});
  EXPECT_EQ(touch.edge_on, (std::vector<std::int32_t>{-1}));
  // Touching at a frustum corner.
  const auto corner = clip_polygon_homogeneous<K>(
      poly<K>({hp<K>(3, 3, 3, 3), hp<K>(5, 4, 4, 3), hp<K>(4, 5, 4, 3)}));
  EXPECT_EQ(corner.polygon.vertices, (std::vector<HPoint<typename K::FT>>{hp<K>(3, 3, 3, 3)}));
  // An edge in the plane x = w, the rest outside: that edge, two vertices.
  const auto edge_only = clip_polygon_homogeneous<K>(
      poly<K>({hp<K>(1, 0, 0, 1), hp<K>(1, 1, 0, 1), hp<K>(3, 0, 0, 1)}));
  EXPECT_EQ(edge_only.polygon.vertices,
            (std::vector<HPoint<typename K::FT>>{hp<K>(1, 0, 0, 1), hp<K>(1, 1, 0, 1)}));
  EXPECT_EQ(edge_only.edge_on, (std::vector<std::int32_t>{0, -1}));
  // A crossing exactly at a frustum edge (x = w and y = w at t = 1/2) is one
  // vertex, exactly on both planes.
  const auto tie = clip_polygon_homogeneous<K>(
      poly<K>({hp<K>(0, 0, 0, 2), hp<K>(4, 4, 0, 2), hp<K>(0, 4, 0, 2)}));
  EXPECT_EQ(tie.polygon.vertices[1], hp<K>(2, 2, 0, 2));
  EXPECT_EQ(tie.source[1], edge(0, 1));
}

TYPED_TEST(PolygonHomogeneousTest, TriangleCrossingWZero) {
  using K = TypeParam;
  // Vertex 1 is behind the eye (w = -6). The pipeline passes through
  // (0, 0, 3, 0), a point at infinity on edge 0, which z <= w then cuts away.
  // Parametrised as A + u (B - A) + v (C - A) the result is 0 <= u <= 1/3,
  // 0 <= v <= 1 - 2u; the attribute is 3u + 6v.
  const auto r = clip_polygon_homogeneous<K>(
      poly<K>({hp<K>(0, 0, 0, 6), hp<K>(0, 0, 6, -6), hp<K>(0, 6, 0, 6)}, 1, {0, 3, 6}));
  EXPECT_EQ(r.polygon.vertices,
            (std::vector<HPoint<typename K::FT>>{hp<K>(0, 0, 0, 6), hp<K>(0, 0, 2, 2),
                                                 hp<K>(0, 2, 2, 2), hp<K>(0, 6, 0, 6)}));
  expect_attributes<K>(r.polygon.attributes, {0, 1, 3, 6});
  EXPECT_EQ(r.source, (std::vector<HVertexSource>{input(0), edge(0, 5), interior(5), input(2)}));
  EXPECT_EQ(r.edge_on, (std::vector<std::int32_t>{0, -1, -1, 2}));
  EXPECT_FALSE(r.origin_removed);
  for (const auto& v : r.polygon.vertices) EXPECT_GT(K::sign(v.w), 0);
}

TYPED_TEST(PolygonHomogeneousTest, OriginIsRemovedByTheWGuard) {
  using K = TypeParam;
  // Edge 0 runs from a to -a through the 4D origin; the exact result is the
  // triangle A, origin, C, whose plane contains the eye. The origin goes.
  const auto r = clip_polygon_homogeneous<K>(
      poly<K>({hp<K>(0, 0, 0, 1), hp<K>(0, 0, 0, -1), hp<K>(1, 0, 0, 1)}, 1, {1, 2, 3}));
  EXPECT_TRUE(r.origin_removed);
  EXPECT_EQ(r.polygon.vertices,
            (std::vector<HPoint<typename K::FT>>{hp<K>(0, 0, 0, 1), hp<K>(1, 0, 0, 1)}));
  expect_attributes<K>(r.polygon.attributes, {1, 3});
  EXPECT_EQ(r.edge_on, (std::vector<std::int32_t>{-1, 2}));
  // A polygon that meets the volume only at the origin is empty.
  const auto only = clip_polygon_homogeneous<K>(
      poly<K>({hp<K>(2, 0, 0, 1), hp<K>(-2, 0, 0, -1), hp<K>(3, 1, 0, 1)}));
  EXPECT_TRUE(only.empty());
  EXPECT_TRUE(only.origin_removed);
}

TYPED_TEST(PolygonHomogeneousTest, SharedEdgeIsIdenticalFromBothSides) {
  using K = TypeParam;
  // P -> Q crosses x = w at t = 2/3 (not a dyadic: float and fixed round).
  const auto P = hp<K>(-5, 1, 0, 3), Q = hp<K>(7, 2, 1, 3);
  const auto R = hp<K>(0, -2, 0, 3), S = hp<K>(1, 3, 1, 4);
  const auto t1 = clip_polygon_homogeneous<K>(poly<K>({P, Q, R}, 2, {0.1, 5, 0.7, -3, 9, 9}));
  const auto t2 = clip_polygon_homogeneous<K>(poly<K>({S, Q, P}, 2, {4, 4, 0.7, -3, 0.1, 5}));
  auto crossing = [](const HPolygonClip<typename K::FT>& r, int e) {
    for (std::size_t i = 0; i < r.source.size(); ++i)
      if (r.source[i] == edge(e, 1))
        return std::make_pair(
            r.polygon.vertices[i],
            std::vector<double>(r.polygon.attributes_of(i), r.polygon.attributes_of(i) + 2));
    ADD_FAILURE() << "no crossing on edge " << e;
    return std::make_pair(HPoint<typename K::FT>{}, std::vector<double>{});
  };
  const auto a = crossing(t1, 0), b = crossing(t2, 1);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);  // bit-identical attributes
  EXPECT_EQ(a.first, (HPoint<typename K::FT>{
                         K::from_rational(Rational(3), 0), K::from_rational(Rational(5, 3), 0),
                         K::from_rational(Rational(2, 3), 0), K::from_rational(Rational(3), 0)}));
  // attribute 1 at t = 2/3 from P: 0.1 + 2/3 (0.7 - 0.1) = 0.5.
  EXPECT_NEAR(a.second[0], 0.5, 1e-15);
  EXPECT_NEAR(a.second[1], 5 + 2.0 / 3 * (-8), 1e-14);
}

TYPED_TEST(PolygonHomogeneousTest, DegenerateInputs) {
  using K = TypeParam;
  // One vertex, inside and outside; two vertices (an edge there and back).
  const auto one = poly<K>({hp<K>(0, 0, 0, 1)}, 1, {2});
  EXPECT_EQ(clip_polygon_homogeneous<K>(one).polygon, one);
  EXPECT_TRUE(clip_polygon_homogeneous<K>(poly<K>({hp<K>(2, 0, 0, 1)})).empty());
  const auto two = clip_polygon_homogeneous<K>(poly<K>({hp<K>(0, 0, 0, 1), hp<K>(4, 0, 0, 1)}));
  EXPECT_EQ(two.polygon.vertices, (std::vector<HPoint<typename K::FT>>{
                                      hp<K>(0, 0, 0, 1), hp<K>(1, 0, 0, 1), hp<K>(1, 0, 0, 1)}));
  // Repeated vertices are kept.
  const auto rep = poly<K>({hp<K>(0, 0, 0, 1), hp<K>(0, 0, 0, 1), hp<K>(1, 0, 0, 2)});
  EXPECT_EQ(clip_polygon_homogeneous<K>(rep).polygon, rep);
}

TYPED_TEST(PolygonHomogeneousTest, ValidationNamesWhatWhereWhy) {
  using K = TypeParam;
  auto message = [](const HPolygon<typename K::FT>& p) {
    try {
      clip_polygon_homogeneous<K>(p);
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(poly<K>({hp<K>(0, 0, 0, 1), hp<K>(0, 0, 0, 0)})),
            "polygon vertex 2: (0, 0, 0, 0) is not a homogeneous point (w = 0 with x = y = z = 0)");
  EXPECT_EQ(message(poly<K>({hp<K>(0, 0, 0, 1)}, 2, {1})),
            "polygon: attribute array holds 1 values, expected 1 vertices x 2 attributes = 2");
  EXPECT_EQ(message(poly<K>({hp<K>(0, 0, 0, 1), hp<K>(0, 0, 0, 2)}, 1,
                            {1, std::numeric_limits<double>::quiet_NaN()})),
            "polygon vertex 2: attribute 1 is not a number");
  EXPECT_EQ(message(poly<K>({hp<K>(0, 0, 0, 1)}, 1, {-HUGE_VAL})),
            "polygon vertex 1: attribute 1 = -inf is not finite");
  EXPECT_EQ(message(poly<K>({hp<K>(0, 0, 0, 1)}, 1, {0x1p1001}))
                .rfind("polygon vertex 1: attribute 1 = ", 0),
            0u);
  if constexpr (std::is_same_v<K, FloatKernel>) {
    EXPECT_EQ(message(poly<K>({{0, std::nan(""), 0, 1}})),
              "polygon vertex 1: coordinate nan is not a number");
  }
  if constexpr (std::is_same_v<K, FixedKernel>) {
    EXPECT_EQ(message(poly<K>({{std::numeric_limits<std::int32_t>::min(), 0, 0, 1}})),
              "polygon vertex 1: coordinate -2147483648 is outside the fixed kernel range |v| <= "
              "2^31 - 1");
  }
  // The unchecked entry point is the same pipeline.
  const auto in = poly<K>({hp<K>(0, 0, 0, 2), hp<K>(4, 0, 0, 2), hp<K>(0, 2, 0, 2)});
  EXPECT_EQ(clip_polygon_homogeneous_unchecked<K>(in).polygon,
            clip_polygon_homogeneous<K>(in).polygon);
  EXPECT_EQ(clip(in).polygon, clip_polygon_homogeneous<K>(in).polygon);
}

}  // namespace
