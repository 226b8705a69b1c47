// Snap rounding of float-kernel input off the grid (src/tess/snap_round.cpp):
// crossing pixels and pixel meets of original segments are computed with
// exact doubles and expansions; the GMP rational arithmetic they replaced is
// kept as the reference (set_snap_round_reference_arithmetic). Both must give
// the same output, edge for edge, on input whose vertices are off the grid:
// random doubles of mixed magnitude, and half-grid-unit coordinates whose
// crossings often fall exactly on pixel boundaries.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "../../src/tess/snap_round.hpp"
#include "clipkit/clip/boolean.hpp"
#include "clipkit/tess/triangulate.hpp"

using namespace clipkit;

namespace {

struct ReferenceArithmetic {
  explicit ReferenceArithmetic(bool on) { tess::detail::set_snap_round_reference_arithmetic(on); }
  ~ReferenceArithmetic() { tess::detail::set_snap_round_reference_arithmetic(false); }
};

template <class F>
void expect_same_both_ways(const std::vector<Ring<double>>& a, const std::vector<Ring<double>>& b,
                           F&& what) {
  for (FillRule fill : {FillRule::even_odd, FillRule::nonzero}) {
    BooleanOptions o;
    o.fill = fill;
    const auto fast = boolean_op<FloatKernel>(BooleanOp::xor_, std::span<const Ring<double>>(a),
                                              std::span<const Ring<double>>(b), o);
    tess::TessOptions to;
    to.fill = fill;
    const auto tfast = tess::triangulate<FloatKernel>(std::span<const Ring<double>>(a), to);
    ReferenceArithmetic ref(true);
    const auto slow = boolean_op<FloatKernel>(BooleanOp::xor_, std::span<const Ring<double>>(a),
                                              std::span<const Ring<double>>(b), o);
    const auto tslow = tess::triangulate<FloatKernel>(std::span<const Ring<double>>(a), to);
    ASSERT_EQ(fast.polygons, slow.polygons) << what();
    ASSERT_EQ(fast.path, slow.path) << what();
    ASSERT_EQ(tfast.vertices, tslow.vertices) << what();
    ASSERT_EQ(tfast.triangles, tslow.triangles) << what();
  }
}

}  // namespace

TEST(SnapRoundOffGrid, RandomDoublesOfMixedMagnitude) {
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> e(-30, 12);
  for (int round = 0; round < 60; ++round) {
    auto ring = [&](int n) {
      Ring<double> r;
      for (int i = 0; i < n; ++i) r.push_back({u(rng) * 300, std::ldexp(u(rng), e(rng)) * 300});
      return r;
    };
    const std::vector<Ring<double>> a{ring(25)}, b{ring(25), ring(6)};
    expect_same_both_ways(a, b, [&] { return "round " + std::to_string(round); });
  }
}

TEST(SnapRoundOffGrid, HalfGridUnitCoordinatesCrossOnPixelBoundaries) {
  // Largest magnitude 1024 (2^10): the grid is 2^-42. Coordinates are odd
  // multiples of 2^-43 plus small integers of grid units: off the grid by half
  // a unit, so crossings land on pixel sides and corners often.
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> k(-40, 40);
  const double h = std::ldexp(1.0, -43);
  for (int round = 0; round < 80; ++round) {
    auto ring = [&](int n) {
      Ring<double> r{{1024, 0}};
      for (int i = 0; i < n; ++i) r.push_back({(2 * k(rng) + 1) * h, (2 * k(rng) + 1) * h});
      return r;
    };
    const std::vector<Ring<double>> a{ring(12)}, b{ring(12)};
    expect_same_both_ways(a, b, [&] { return "round " + std::to_string(round); });
  }
}

// Rounding to the grid keeps the x order of the points but not the
// lexicographic one: here the grid unit is 16 (largest magnitude 2^56), and
// two zero-area rings of points at y = 100 and y = 20, their x interleaved
// in (0, 7), round to (0, 6) and (0, 1) alternately. The rounded points must
// be sorted again before snap rounding (they were merged only where equal
// neighbours, which left duplicates; snap rounding's size estimate then
// underflowed and the call threw std::length_error). The flat rings add no
// area: the Boolean result is the bow-tie's alone (simplify_snapped takes out
// the bends their hot pixels make), and the exact reference arithmetic agrees.
TEST(SnapRoundOffGrid, RoundingThatReordersPointsIsSortedAgain) {
  const double M = std::ldexp(1.0, 56);
  const Ring<double> bow_tie{{-M, -M}, {M, M}, {M, -M}, {-M, M}};
  Ring<double> high, low;
  for (int i = 0; i < 12; ++i) {
    high.push_back({0.5 + 0.5 * i, 100});
    low.push_back({0.75 + 0.5 * i, 20});
  }
  const std::vector<Ring<double>> with_flat{bow_tie, high, low}, alone{bow_tie};
  for (FillRule fill : {FillRule::even_odd, FillRule::nonzero}) {
    BooleanOptions o;
    o.fill = fill;
    const auto got =
        boolean_op<FloatKernel>(BooleanOp::union_, std::span<const Ring<double>>(with_flat), {}, o);
    const auto want =
        boolean_op<FloatKernel>(BooleanOp::union_, std::span<const Ring<double>>(alone), {}, o);
    EXPECT_EQ(got.polygons, want.polygons);
    tess::TessOptions to;
    to.fill = fill;
    const auto t = tess::triangulate<FloatKernel>(std::span<const Ring<double>>(with_flat), to);
    // (The flat rings' hot pixels may bend the bow-tie's edges: one more
    // triangle, same region up to the snapping bound.)
    EXPECT_GE(t.triangles.size(), 2u);
    EXPECT_EQ(t.path, tess::TessPath::general);
  }
  expect_same_both_ways(with_flat, {high}, [] { return std::string("reordered points"); });
}
