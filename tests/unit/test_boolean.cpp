// Boolean operations (include/clipkit/clip/boolean.hpp): the textbook and
// degenerate cases of issue 4 with their exact expected results, in every
// kernel (integer inputs: the three kernels must give the same vertices).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "clipkit/clip/boolean.hpp"
#include "clipkit/core/workspace.hpp"
#include "clipkit/oracle/boolean_oracle.hpp"
#include "clipkit/testing/boolean_cases.hpp"
#include "clipkit/testing/polygon_contracts.hpp"
#include "heap_bytes.hpp"

namespace {

namespace ck = clipkit;
using ck::BooleanOp;
using ck::FillRule;
using ck::Rational;

using Pts = std::initializer_list<std::pair<long, long>>;
template <class K>
using Rings = std::vector<ck::Ring<typename K::FT>>;

template <class K>
ck::Ring<typename K::FT> ring(Pts pts) {
  ck::Ring<typename K::FT> r;
  for (auto [x, y] : pts)
    r.push_back({static_cast<typename K::FT>(x), static_cast<typename K::FT>(y)});
  return r;
}
template <class K>
ck::Ring<typename K::FT> box(long x0, long y0, long x1, long y1) {
  return ring<K>({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}
// Expected results are written as exact rationals.
using RRing = ck::Ring<Rational>;
RRing rr(Pts pts) {
  return ring<ck::ExactKernel>(pts);
}
ck::Polygon<Rational> poly(RRing outer, std::vector<RRing> holes = {}) {
  return ck::Polygon<Rational>(std::move(outer), std::move(holes));
}

template <class K>
ck::MultiPolygon<Rational> as_exact(const ck::MultiPolygon<typename K::FT>& mp) {
  ck::MultiPolygon<Rational> out;
  for (const auto& p : mp) {
    auto conv = [](const ck::Ring<typename K::FT>& r) {
      RRing q;
      for (const auto& v : r) q.push_back({K::to_rational(v.x, 0), K::to_rational(v.y, 0)});
      return q;
    };
    std::vector<RRing> holes;
    for (const auto& h : p.holes()) holes.push_back(conv(h));
    out.emplace_back(conv(p.outer()), std::move(holes));
  }
  return out;
}

template <class K>
ck::BooleanResult<typename K::FT> run(BooleanOp op, const std::vector<ck::Ring<typename K::FT>>& a,
                                      const std::vector<ck::Ring<typename K::FT>>& b,
                                      FillRule fill = FillRule::even_odd) {
  ck::BooleanOptions o;
  o.fill = fill;
  return ck::boolean_op<K>(op, std::span<const ck::Ring<typename K::FT>>(a),
                           std::span<const ck::Ring<typename K::FT>>(b), o);
}

template <class K>
class BooleanUnit : public ::testing::Test {};
using Kernels = ::testing::Types<ck::FloatKernel, ck::FixedKernel, ck::ExactKernel>;
TYPED_TEST_SUITE(BooleanUnit, Kernels);

// The result in exact form, checked canonical; the nesting arrays sized.
template <class K>
ck::MultiPolygon<Rational> result(const ck::BooleanResult<typename K::FT>& r) {
  EXPECT_EQ(r.parent.size(), r.polygons.size());
  EXPECT_EQ(r.parent_hole.size(), r.polygons.size());
  EXPECT_EQ(ck::canonicalize<K>(r.polygons), r.polygons) << "not canonical";
  return as_exact<K>(r.polygons);
}

TYPED_TEST(BooleanUnit, OverlappingSquares) {
  using K = TypeParam;
  const Rings<K> A{box<K>(0, 0, 2, 2)}, B{box<K>(1, 1, 3, 3)};
  using MP = ck::MultiPolygon<Rational>;
  EXPECT_EQ(result<K>(run<K>(BooleanOp::intersection, A, B)),
            MP{poly(rr({{1, 1}, {2, 1}, {2, 2}, {1, 2}}))});
  EXPECT_EQ(result<K>(run<K>(BooleanOp::union_, A, B)),
            MP{poly(rr({{0, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 3}, {1, 3}, {1, 2}, {0, 2}}))});
  EXPECT_EQ(result<K>(run<K>(BooleanOp::difference, A, B)),
            MP{poly(rr({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}))});
  // A xor B: two L-shapes touching at (1, 2) and (2, 1): two polygons.
  EXPECT_EQ(result<K>(run<K>(BooleanOp::xor_, A, B)),
            (MP{poly(rr({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}})),
                poly(rr({{1, 2}, {2, 2}, {2, 1}, {3, 1}, {3, 3}, {1, 3}}))}));
  // The clip is one convex ring: the exact kernel takes the convex-window
  // clipper, the rounded kernels the general path (they would round its
  // crossings before snapping).
  const auto r = run<K>(BooleanOp::intersection, A, B);
  const ck::BooleanPath want =
      std::is_same_v<K, ck::ExactKernel> ? ck::BooleanPath::convex : ck::BooleanPath::general;
  EXPECT_EQ(r.path, want);
}

TYPED_TEST(BooleanUnit, ConvexFastPathOnlyForConvexClips) {
  using K = TypeParam;
  // A spiral turns the same way at every vertex but winds twice: not a
  // window (found by the property tests: the fast path used to take it).
  const Rings<K> A{box<K>(-8, -8, 0, 0), box<K>(0, 0, 8, 8)};
  const Rings<K> spiral{
      ring<K>({{8, 16}, {16, 16}, {16, 4}, {4, 4}, {4, 20}, {20, 20}, {20, 0}, {0, 0}})};
  const auto r = run<K>(BooleanOp::intersection, A, spiral);
  EXPECT_NE(r.path, ck::BooleanPath::convex);
  // Even-odd inside [0, 8]^2: below the diagonal (0,0)-(8,16) and outside
  // the spiral's inner turn [4, 8]^2.
  EXPECT_EQ(result<K>(r),
            (ck::MultiPolygon<Rational>{poly(rr({{0, 0}, {8, 0}, {8, 4}, {4, 4}, {4, 8}}))}));
  // A clockwise window under positive covers nothing; under negative, all.
  const Rings<K> cw{ring<K>({{1, 1}, {1, 3}, {3, 3}, {3, 1}})};
  ck::BooleanOptions o;
  o.fill = FillRule::positive;
  for (bool fast : {true, false}) {
    o.convex_fast_path = fast;
    o.clip_fill = FillRule::positive;
    EXPECT_TRUE(result<K>(ck::boolean_op<K>(BooleanOp::intersection,
                                            std::span<const ck::Ring<typename K::FT>>(A),
                                            std::span<const ck::Ring<typename K::FT>>(cw), o))
                    .empty());
    o.clip_fill = FillRule::negative;
    EXPECT_EQ(result<K>(ck::boolean_op<K>(BooleanOp::intersection,
                                          std::span<const ck::Ring<typename K::FT>>(A),
                                          std::span<const ck::Ring<typename K::FT>>(cw), o)),
              (ck::MultiPolygon<Rational>{poly(rr({{1, 1}, {3, 1}, {3, 3}, {1, 3}}))}));
  }
}

TYPED_TEST(BooleanUnit, HoleCoveredByClip) {
  using K = TypeParam;
  const Rings<K> A{box<K>(0, 0, 10, 10), box<K>(3, 3, 7, 7)}, B{box<K>(2, 2, 8, 8)};
  using MP = ck::MultiPolygon<Rational>;
  const RRing outer = rr({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
  const RRing mid = rr({{2, 2}, {2, 8}, {8, 8}, {8, 2}});  // clockwise: a hole
  const RRing inner = rr({{3, 3}, {3, 7}, {7, 7}, {7, 3}});
  EXPECT_EQ(result<K>(run<K>(BooleanOp::union_, A, B)), MP{poly(outer)});
  EXPECT_EQ(result<K>(run<K>(BooleanOp::intersection, A, B)),
            MP{poly(rr({{2, 2}, {8, 2}, {8, 8}, {2, 8}}), {inner})});
  EXPECT_EQ(result<K>(run<K>(BooleanOp::difference, A, B)), MP{poly(outer, {mid})});
  // xor: the frame outside B, and the old hole as an island inside the new one.
  const auto x = run<K>(BooleanOp::xor_, A, B);
  EXPECT_EQ(result<K>(x), (MP{poly(outer, {mid}), poly(rr({{3, 3}, {7, 3}, {7, 7}, {3, 7}}))}));
  EXPECT_EQ(x.parent, (std::vector<std::int32_t>{-1, 0}));
  EXPECT_EQ(x.parent_hole, (std::vector<std::int32_t>{-1, 0}));
}

TYPED_TEST(BooleanUnit, IdenticalInputs) {
  using K = TypeParam;
  const Rings<K> A{ring<K>({{0, 0}, {4, 0}, {4, 3}, {2, 1}, {0, 3}})};
  const ck::MultiPolygon<Rational> a{poly(rr({{0, 0}, {4, 0}, {4, 3}, {2, 1}, {0, 3}}))};
  EXPECT_EQ(result<K>(run<K>(BooleanOp::intersection, A, A)), a);
  EXPECT_EQ(result<K>(run<K>(BooleanOp::union_, A, A)), a);
  EXPECT_TRUE(result<K>(run<K>(BooleanOp::difference, A, A)).empty());
  EXPECT_TRUE(result<K>(run<K>(BooleanOp::xor_, A, A)).empty());
}

TYPED_TEST(BooleanUnit, TouchingAtVertex) {
  using K = TypeParam;
  const Rings<K> A{box<K>(0, 0, 1, 1)}, B{box<K>(1, 1, 2, 2)};
  using MP = ck::MultiPolygon<Rational>;
  EXPECT_TRUE(result<K>(run<K>(BooleanOp::intersection, A, B)).empty());
  const MP both{poly(rr({{0, 0}, {1, 0}, {1, 1}, {0, 1}})),
                poly(rr({{1, 1}, {2, 1}, {2, 2}, {1, 2}}))};
  EXPECT_EQ(result<K>(run<K>(BooleanOp::union_, A, B)), both);
  EXPECT_EQ(result<K>(run<K>(BooleanOp::xor_, A, B)), both);
  EXPECT_EQ(result<K>(run<K>(BooleanOp::difference, A, B)), MP{both[0]});
}

TYPED_TEST(BooleanUnit, SharedEdge) {
  using K = TypeParam;
  const Rings<K> A{box<K>(0, 0, 1, 1)}, B{box<K>(1, 0, 2, 1)};
  using MP = ck::MultiPolygon<Rational>;
  EXPECT_TRUE(result<K>(run<K>(BooleanOp::intersection, A, B)).empty());
  const MP rect{poly(rr({{0, 0}, {2, 0}, {2, 1}, {0, 1}}))};
  EXPECT_EQ(result<K>(run<K>(BooleanOp::union_, A, B)), rect);
  EXPECT_EQ(result<K>(run<K>(BooleanOp::xor_, A, B)), rect);
  EXPECT_EQ(result<K>(run<K>(BooleanOp::difference, A, B)),
            MP{poly(rr({{0, 0}, {1, 0}, {1, 1}, {0, 1}}))});
  const auto r = run<K>(BooleanOp::union_, A, B);
  EXPECT_EQ(r.path, ck::BooleanPath::touching);
}

TYPED_TEST(BooleanUnit, BowTieUnderEachRule) {
  using K = TypeParam;
  // (0,0) -> (2,2) -> (2,0) -> (0,2): the right lobe turns clockwise (-1),
  // the left lobe counter-clockwise (+1); they meet at (1, 1).
  const Rings<K> A{ring<K>({{0, 0}, {2, 2}, {2, 0}, {0, 2}})};
  const std::vector<ck::Ring<typename K::FT>> none;
  using MP = ck::MultiPolygon<Rational>;
  const auto left = poly(rr({{0, 0}, {1, 1}, {0, 2}}));
  const auto right = poly(rr({{1, 1}, {2, 0}, {2, 2}}));
  for (FillRule f : {FillRule::even_odd, FillRule::nonzero})
    EXPECT_EQ(result<K>(run<K>(BooleanOp::union_, A, none, f)), (MP{left, right})) << to_string(f);
  EXPECT_EQ(result<K>(run<K>(BooleanOp::union_, A, none, FillRule::positive)), MP{left});
  EXPECT_EQ(result<K>(run<K>(BooleanOp::union_, A, none, FillRule::negative)), MP{right});
  // As the clip operand, intersected with a box covering the lower half.
  const Rings<K> lower{box<K>(0, 0, 2, 1)};
  EXPECT_EQ(result<K>(run<K>(BooleanOp::intersection, lower, A, FillRule::positive)),
            (MP{poly(rr({{0, 0}, {1, 1}, {0, 1}}))}));
}

TYPED_TEST(BooleanUnit, NestedIslands) {
  using K = TypeParam;
  const Rings<K> A{box<K>(0, 0, 10, 10), box<K>(2, 2, 8, 8), box<K>(4, 4, 6, 6)};
  const std::vector<ck::Ring<typename K::FT>> none;
  using MP = ck::MultiPolygon<Rational>;
  const auto eo = run<K>(BooleanOp::union_, A, none, FillRule::even_odd);
  EXPECT_EQ(
      result<K>(eo),
      (MP{poly(rr({{0, 0}, {10, 0}, {10, 10}, {0, 10}}), {rr({{2, 2}, {2, 8}, {8, 8}, {8, 2}})}),
          poly(rr({{4, 4}, {6, 4}, {6, 6}, {4, 6}}))}));
  EXPECT_EQ(eo.parent, (std::vector<std::int32_t>{-1, 0}));
  EXPECT_EQ(result<K>(run<K>(BooleanOp::union_, A, none, FillRule::nonzero)),
            (MP{poly(rr({{0, 0}, {10, 0}, {10, 10}, {0, 10}}))}));
  // Winding 3 in the centre, 2 in the frame, 1 outside: positive fills all.
  EXPECT_EQ(result<K>(run<K>(BooleanOp::union_, A, none, FillRule::negative)), MP{});
}

TYPED_TEST(BooleanUnit, HoleTouchingShellAtAPoint) {
  using K = TypeParam;
  // The hole's corner lies inside the shell's left edge: a separate hole ring.
  const Rings<K> A{box<K>(0, 0, 4, 4), ring<K>({{0, 2}, {2, 1}, {2, 3}})};
  const std::vector<ck::Ring<typename K::FT>> none;
  using MP = ck::MultiPolygon<Rational>;
  EXPECT_EQ(result<K>(run<K>(BooleanOp::union_, A, none)),
            (MP{poly(rr({{0, 0}, {4, 0}, {4, 4}, {0, 4}}), {rr({{0, 2}, {2, 3}, {2, 1}})})}));
  // Two shells touching at a point from a figure-eight ring.
  const Rings<K> E{ring<K>({{0, 0}, {2, 0}, {2, 2}, {4, 2}, {4, 4}, {2, 4}, {2, 2}, {0, 2}})};
  EXPECT_EQ(
      result<K>(run<K>(BooleanOp::union_, E, none)),
      (MP{poly(rr({{0, 0}, {2, 0}, {2, 2}, {0, 2}})), poly(rr({{2, 2}, {4, 2}, {4, 4}, {2, 4}}))}));
}

TYPED_TEST(BooleanUnit, SpikesRepeatsAndCancellingEdges) {
  using K = TypeParam;
  // A square with a spike out and back, repeated vertices, and a collinear
  // midpoint; B shares the left half of A's top edge, running the other way.
  const Rings<K> A{ring<K>({{0, 0}, {2, 0}, {2, 0}, {4, 0}, {4, 4}, {6, 6}, {4, 4}, {0, 4}})};
  const Rings<K> B{ring<K>({{0, 4}, {2, 4}, {2, 6}, {0, 6}})};
  using MP = ck::MultiPolygon<Rational>;
  EXPECT_EQ(result<K>(run<K>(BooleanOp::union_, A, B)),
            (MP{poly(rr({{0, 0}, {4, 0}, {4, 4}, {2, 4}, {2, 6}, {0, 6}}))}));
  EXPECT_TRUE(result<K>(run<K>(BooleanOp::intersection, A, B)).empty());
}

TYPED_TEST(BooleanUnit, SeparateFillRulesPerOperand) {
  using K = TypeParam;
  // Subject: two copies of a square (winding 2); clip: one square.
  const Rings<K> A{box<K>(0, 0, 2, 2), box<K>(0, 0, 2, 2)}, B{box<K>(1, 0, 3, 2)};
  ck::BooleanOptions o;
  o.fill = FillRule::even_odd;  // A under even-odd is empty
  auto r = ck::boolean_op<K>(BooleanOp::union_, std::span<const ck::Ring<typename K::FT>>(A),
                             std::span<const ck::Ring<typename K::FT>>(B), o);
  using MP = ck::MultiPolygon<Rational>;
  EXPECT_EQ(result<K>(r), (MP{poly(rr({{1, 0}, {3, 0}, {3, 2}, {1, 2}}))}));
  o.fill = FillRule::nonzero;
  o.clip_fill = FillRule::even_odd;
  r = ck::boolean_op<K>(BooleanOp::union_, std::span<const ck::Ring<typename K::FT>>(A),
                        std::span<const ck::Ring<typename K::FT>>(B), o);
  EXPECT_EQ(result<K>(r), (MP{poly(rr({{0, 0}, {3, 0}, {3, 2}, {0, 2}}))}));
}

TYPED_TEST(BooleanUnit, EmptyAndDegenerateOperands) {
  using K = TypeParam;
  const std::vector<ck::Ring<typename K::FT>> none;
  const Rings<K> line{ring<K>({{0, 0}, {3, 0}, {1, 0}})};
  const Rings<K> A{box<K>(0, 0, 2, 2)};
  EXPECT_TRUE(result<K>(run<K>(BooleanOp::union_, none, none)).empty());
  EXPECT_TRUE(result<K>(run<K>(BooleanOp::union_, line, none)).empty());
  EXPECT_EQ(result<K>(run<K>(BooleanOp::difference, A, line)),
            ck::MultiPolygon<Rational>{poly(rr({{0, 0}, {2, 0}, {2, 2}, {0, 2}}))});
}

TEST(BooleanErrors, NamesOperandRingAndVertex) {
  const std::vector<ck::Ring<double>> a{
      {{0, 0}, {1, 0}, {0, std::numeric_limits<double>::quiet_NaN()}}};
  const std::vector<ck::Ring<double>> b;
  try {
    ck::boolean_op<ck::FloatKernel>(BooleanOp::union_, std::span<const ck::Ring<double>>(b),
                                    std::span<const ck::Ring<double>>(a));
    FAIL() << "no error";
  } catch (const ck::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("boolean: clip ring 0 vertex 2"), std::string::npos)
        << e.what();
  }
  const std::vector<ck::Ring<std::int32_t>> f{{{0, 0}, {INT32_MIN, 0}, {0, 1}}};
  EXPECT_THROW(
      ck::boolean_op<ck::FixedKernel>(BooleanOp::union_, std::span<const ck::Ring<std::int32_t>>(f),
                                      std::span<const ck::Ring<std::int32_t>>()),
      ck::InvalidInput);
}

TYPED_TEST(BooleanUnit, PolylinesInsideAndOutside) {
  using K = TypeParam;
  using FT = typename K::FT;
  const Rings<K> A{box<K>(0, 0, 4, 4), box<K>(1, 1, 3, 3)};                 // a frame (even-odd)
  std::vector<ck::Polyline<FT>> lines{ring<K>({{-1, 2}, {5, 2}}),           // through the hole
                                      ring<K>({{0, 0}, {4, 0}, {4, -1}})};  // along the edge
  const auto r = ck::clip_polylines<K>(std::span<const ck::Polyline<FT>>(lines),
                                       std::span<const ck::Ring<FT>>(A), FillRule::even_odd);
  const std::vector<ck::Polyline<FT>> in{ring<K>({{0, 2}, {1, 2}}), ring<K>({{3, 2}, {4, 2}}),
                                         ring<K>({{0, 0}, {4, 0}})};
  const std::vector<ck::Polyline<FT>> out{ring<K>({{-1, 2}, {0, 2}}), ring<K>({{1, 2}, {3, 2}}),
                                          ring<K>({{4, 2}, {5, 2}}), ring<K>({{4, 0}, {4, -1}})};
  EXPECT_EQ(r.inside, in);
  EXPECT_EQ(r.outside, out);
}

}  // namespace

namespace {

// The fixed kernel's full range: crossings of edges spanning +-(2^31 - 1)
// need int128 intermediates (products near 2^126); the snapped result is
// valid (the independent OGC checker) and its area within the snapping bound.
TEST(BooleanFixedRange, FullInt32RangeCrossings) {
  constexpr std::int32_t M = 2147483647;
  using FR = ck::Ring<std::int32_t>;
  const std::vector<FR> a{{{-M, -M}, {M, -M + 3}, {M - 7, M}, {-M + 1, M - 2}}};
  const std::vector<FR> b{{{-M, 0}, {0, -M}, {M, 1}, {3, M}},
                          {{-M / 3, -M / 5}, {M / 7, -M / 2}, {M / 2, M / 3}}};
  std::vector<ck::Ring<Rational>> ea, eb;
  for (const auto* in : {&a, &b})
    for (const auto& r : *in) {
      ck::Ring<Rational> q;
      for (const auto& p : r) q.push_back({Rational(p.x), Rational(p.y)});
      (in == &a ? ea : eb).push_back(std::move(q));
    }
  for (BooleanOp op :
       {BooleanOp::intersection, BooleanOp::union_, BooleanOp::difference, BooleanOp::xor_}) {
    const auto r =
        ck::boolean_op<ck::FixedKernel>(op, std::span<const FR>(a), std::span<const FR>(b));
    EXPECT_EQ(r.path, ck::BooleanPath::general);
    const auto got = as_exact<ck::FixedKernel>(r.polygons);
    EXPECT_EQ(ck::oracle::ogc_invalidity(got), "") << to_string(op);
    // Every vertex moved by at most half a unit: the area changes by at most
    // the tube around the input edges (8 edges of length < 2^33 here).
    const Rational exact =
        ck::oracle::reference_boolean_area(op, ea, eb, FillRule::even_odd, FillRule::even_odd);
    const Rational diff = abs(ck::area<ck::ExactKernel>(got) - exact);
    EXPECT_LE(diff, Rational(11 * 4) * Rational(mpz_class(1) << 33)) << to_string(op);
    EXPECT_GT(exact, 0);
  }
}

// Issue 14: a country border clipped to a 10-degree tile. The float grid is
// 2^-44 (largest magnitude 130), and the input's coordinates have finer bits.
// Snapping used to compute the steep edge's crossing with x = -130 from end
// points already rounded, 3.6 grid units from the exact crossing
// (55.739161267098346...); every output vertex must lie within half a grid
// unit of an input vertex or an exact crossing.
TEST(BooleanFloatGrid, CrossingsOfInputWithFinerBitsStayWithinHalfAUnit) {
  using FR = ck::Ring<double>;
  const std::vector<FR> a{
      {{-129.98, 55.285000000000004}, {-130.00778000000003, 55.915830000000085}, {-129, 56}}};
  const std::vector<FR> b{{{-130, 50}, {-120, 50}, {-120, 60}, {-130, 60}}};
  const auto r = ck::boolean_op<ck::FloatKernel>(BooleanOp::intersection, std::span<const FR>(a),
                                                 std::span<const FR>(b));
  ASSERT_EQ(r.path, ck::BooleanPath::general);
  const auto got = as_exact<ck::FloatKernel>(r.polygons);
  EXPECT_EQ(ck::oracle::ogc_invalidity(got), "");
  std::vector<RRing> input;
  for (const auto* in : {&a, &b})
    for (const auto& ring : *in) {
      RRing q;
      for (const auto& v : ring) q.push_back({Rational(v.x), Rational(v.y)});
      input.push_back(std::move(q));
    }
  const Rational half(std::ldexp(1.0, -45));
  EXPECT_EQ(ck::testing::vertex_off_arrangement(got, input, half), std::nullopt);
  // The crossing with x = -130 itself.
  const auto& p = input[0][0];
  const auto& q = input[0][1];
  const Rational t = (Rational(-130) - p.x) / (q.x - p.x);
  const Rational y = p.y + t * (q.y - p.y);
  bool found = false;
  for (const auto& poly : got)
    for (const auto& v : poly.outer())
      if (v.x == -130 && abs(v.y - y) <= half) found = true;
  EXPECT_TRUE(found) << "no output vertex within half a unit of the crossing at y = " << y.get_d();
}

// Input vertices off the float grid (coordinates near 2^53 with odd low
// bits, grid unit 2 there) and edges crossing at shallow angles, where
// crossings of the rounded edges would move far: valid, within the area
// bound, and every vertex within half a unit of the exact arrangement.
TEST(BooleanFloatGrid, FineBitsEverywhere) {
  using FR = ck::Ring<double>;
  const double s = 0x1p42;  // 2000 s is just below 2^53
  const std::vector<FR> a{{{1, 1}, {2000 * s + 1, 3}, {1000 * s + 3, 40 * s + 1}},
                          {{100 * s + 5, 900 * s + 7},
                           {1900 * s + 1, 100 * s + 1},
                           {1900 * s + 9, 1200 * s + 3},
                           {300 * s + 1, 100 * s + 13}}};
  const std::vector<FR> b{
      {{3, 20 * s + 1}, {2000 * s - 1, 1}, {1999 * s + 1, 50 * s + 3}},
      {{500 * s + 1, -100 * s + 3}, {1500 * s + 7, -100 * s + 1}, {1000 * s + 1, 2000 * s + 5}}};
  for (BooleanOp op :
       {BooleanOp::intersection, BooleanOp::union_, BooleanOp::difference, BooleanOp::xor_}) {
    ck::testing::BooleanCase c;
    for (const auto* in : {&a, &b})
      for (const auto& ring : *in) {
        RRing q;
        for (const auto& v : ring) q.push_back({Rational(v.x), Rational(v.y)});
        (in == &a ? c.a : c.b).push_back(std::move(q));
      }
    c.op = op;
    EXPECT_EQ(ck::testing::check_boolean<ck::FloatKernel>(c), std::nullopt) << to_string(op);
  }
}

using clipkit_test::allocated_bytes;

std::vector<ck::Ring<std::int32_t>> random_ring(std::uint64_t x, int n) {
  std::vector<ck::Ring<std::int32_t>> a(1);
  for (int i = 0; i < n; ++i) {  // xorshift
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    const auto u = static_cast<std::int32_t>(x % 1000000);
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    a[0].push_back({u, static_cast<std::int32_t>(x % 1000000)});
  }
  return a;
}

TEST(BooleanMemory, KeepsLittleAfterTheCall) {
  std::size_t kept = 0;
  std::thread t([&] {
    const std::size_t before = allocated_bytes();
    {
      // 300 random vertices per ring: many crossings, a few MiB of buffers.
      const auto a = random_ring(88172645463325252ull, 300), b = random_ring(12345, 300);
      const auto r = ck::boolean_op<ck::FixedKernel>(BooleanOp::intersection,
                                                     std::span<const ck::Ring<std::int32_t>>(a),
                                                     std::span<const ck::Ring<std::int32_t>>(b));
      EXPECT_GT(r.polygons.size(), 100u);
    }
    const std::size_t after = allocated_bytes();
    kept = after > before ? after - before : 0;
  });
  t.join();
  EXPECT_LE(kept, std::size_t(1) << 20);
}

// KeepWorkspace: while it lives the thread keeps its buffers (the next call
// reuses them); when it ends they are trimmed back to the default budget.
TEST(BooleanMemory, KeepWorkspaceKeepsThenTrims) {
  std::size_t kept_inside = 0, kept_after = 0;
  std::thread t([&] {
    const auto a = random_ring(88172645463325252ull, 300), b = random_ring(12345, 300);
    const std::size_t before = allocated_bytes();
    {
      ck::KeepWorkspace keep;
      EXPECT_EQ(ck::workspace_budget(), static_cast<std::size_t>(-1));
      {
        const auto r = ck::boolean_op<ck::FixedKernel>(BooleanOp::intersection,
                                                       std::span<const ck::Ring<std::int32_t>>(a),
                                                       std::span<const ck::Ring<std::int32_t>>(b));
        EXPECT_GT(r.polygons.size(), 100u);
      }
      kept_inside = allocated_bytes() - before;
    }
    EXPECT_EQ(ck::workspace_budget(), ck::kDefaultWorkspaceBytes);
    const std::size_t now = allocated_bytes();
    kept_after = now > before ? now - before : 0;
  });
  t.join();
  EXPECT_GT(kept_inside, std::size_t(4) << 20);
  EXPECT_LE(kept_after, std::size_t(1) << 20);
}

// Issue 14: under non-zero most crossings of random rings lie inside the
// result; snap rounding bends the result's edges at their hot pixels too,
// and BooleanOptions::simplify_snapped (the default) takes those bends out
// again: about as many vertices as the exact result (here the bends add a
// third under intersection), with every contract check_boolean knows (valid, nesting, every
// vertex within g/2 of the exact arrangement, the area bound), for each
// operation.
template <ck::Kernel K>
std::size_t vertex_count(const ck::BooleanResult<typename K::FT>& r) {
  std::size_t n = 0;
  for (const auto& p : r.polygons) n += p.num_vertices();
  return n;
}

TEST(BooleanSnapSimplify, AboutAsManyVerticesAsTheExactResult) {
  ck::testing::BooleanCase c;
  for (const auto& [seed, into] :
       {std::pair{88172645463325252ull, &c.a}, std::pair{12345ull, &c.b}})
    for (const auto& ring : random_ring(seed, 80)) {
      RRing q;
      for (const auto& v : ring) q.push_back({Rational(v.x), Rational(v.y)});
      into->push_back(std::move(q));
    }
  c.fa = c.fb = FillRule::nonzero;
  for (BooleanOp op :
       {BooleanOp::intersection, BooleanOp::union_, BooleanOp::difference, BooleanOp::xor_}) {
    c.op = op;
    const auto a = ck::testing::rings_in<ck::FixedKernel>(c.a);
    const auto b = ck::testing::rings_in<ck::FixedKernel>(c.b);
    using IR = ck::Ring<std::int32_t>;
    ck::BooleanOptions opts = c.options();
    const auto ea = ck::testing::rings_in<ck::ExactKernel>(c.a);
    const auto eb = ck::testing::rings_in<ck::ExactKernel>(c.b);
    using ER = ck::Ring<Rational>;
    const std::size_t exact = vertex_count<ck::ExactKernel>(ck::boolean_op<ck::ExactKernel>(
        op, std::span<const ER>(ea), std::span<const ER>(eb), opts));
    const auto r =
        ck::boolean_op<ck::FixedKernel>(op, std::span<const IR>(a), std::span<const IR>(b), opts);
    ASSERT_EQ(r.path, ck::BooleanPath::general) << to_string(op);
    opts.simplify_snapped = false;
    const auto bent =
        ck::boolean_op<ck::FixedKernel>(op, std::span<const IR>(a), std::span<const IR>(b), opts);
    EXPECT_LE(vertex_count<ck::FixedKernel>(r), exact + exact / 50) << to_string(op);
    EXPECT_LE(vertex_count<ck::FixedKernel>(r), vertex_count<ck::FixedKernel>(bent));
    // Under intersection the result's edges pass through the crossings of
    // edges inside the other operand (no vertices of the exact result).
    if (op == BooleanOp::intersection) {
      EXPECT_GT(vertex_count<ck::FixedKernel>(bent), exact + exact / 4);
    }
    EXPECT_EQ(ck::testing::check_boolean<ck::FixedKernel>(c), std::nullopt) << to_string(op);
    EXPECT_EQ(ck::testing::check_boolean<ck::FloatKernel>(c), std::nullopt) << to_string(op);
  }
}

// Found by BooleanFixed.valid and the demo: two cycles that meet at two
// vertices, each joined to the other's vertices by a path through one
// removable bend; taking out both bends would make the two rings share an
// edge. Every contract of check_boolean, on these and on the xor case the
// demo reported.
TEST(BooleanSnapSimplify, CyclesMeetingTwiceDoNotComeToShareAnEdge) {
  auto ring = [](Pts pts) {
    RRing r;
    for (const auto& [x, y] : pts) r.push_back({Rational(x), Rational(y)});
    return r;
  };
  ck::testing::BooleanCase c;
  c.a = {ring({{0, 3}, {3, 0}, {0, 0}, {0, 0}, {0, 0}, {-8, -8}, {0, 0}})};
  c.b = {ring({{0, 0}, {3, 2}, {4, 1}, {4, 3}, {2, 2}, {4, 0}, {1, 1}})};
  c.op = BooleanOp::union_;
  EXPECT_EQ(ck::testing::check_boolean<ck::FixedKernel>(c), std::nullopt);
  EXPECT_EQ(ck::testing::check_boolean<ck::FloatKernel>(c), std::nullopt);
  ck::testing::BooleanCase d;
  d.a = {ring({{4, 0}, {7, 7}, {8, 8}, {8, 8}, {4, 2}, {4, 4}, {0, 2}}),
         ring({{0, 5}, {2, 3}, {8, 3}, {1, 8}, {6, 2}}),
         ring({{7, 1}, {7, 1}, {8, 1}, {8, 5}, {7, 5}})};
  d.b = {ring({{1, 8}, {3, 4}, {2, 1}, {7, 0}, {3, 1}, {8, 2}, {4, 0}}),
         ring({{4, 0}, {8, 0}, {8, 6}, {4, 6}}), ring({{6, 5}, {3, 0}, {1, 0}})};
  d.op = BooleanOp::xor_;
  d.fa = FillRule::negative;
  d.fb = FillRule::nonzero;
  EXPECT_EQ(ck::testing::check_boolean<ck::FixedKernel>(d), std::nullopt);
  EXPECT_EQ(ck::testing::check_boolean<ck::FloatKernel>(d), std::nullopt);
}

}  // namespace
