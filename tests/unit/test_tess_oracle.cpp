// The exact tessellation oracle (oracle/tess_oracle.hpp): small regions whose
// triangle counts, areas and boundaries can be checked by hand (each fill
// rule on a bow-tie, overlapping and repeated rings, shared edges that cancel
// or add up), the n + 2h - 2 count for simple input, its boundary segments
// fed to check_triangulation's segment overload, and random self-intersecting
// rings against the arrangement oracle's areas (oracle/polygon_oracle.hpp, a
// different algorithm).
#include "clipkit/oracle/tess_oracle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "clipkit/oracle/polygon_oracle.hpp"
#include "clipkit/oracle/triangulation_check.hpp"

namespace clipkit::oracle {
namespace {

using P = Point2<Rational>;
using Rings = std::vector<Ring<Rational>>;
using Seg = std::array<P, 2>;
using Tri = std::array<std::uint32_t, 3>;

constexpr FillRule kEvenOdd = FillRule::even_odd;
constexpr FillRule kNonzero = FillRule::nonzero;
constexpr FillRule kPositive = FillRule::positive;
constexpr FillRule kNegative = FillRule::negative;

// Segments as an order- and direction-free set (of "x y x y" strings), to
// compare boundaries with what is drawn by hand.
std::set<std::string> segment_set(const std::vector<Seg>& segs) {
  std::set<std::string> s;
  for (auto [a, b] : segs) {
    if (b.x < a.x || (b.x == a.x && b.y < a.y)) std::swap(a, b);
    // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive)
    // on a chain of std::string operator+ here.
    std::string key;
    for (const Rational* c : {&a.x, &a.y, &b.x, &b.y}) {
      key.append(c->get_str());
      key.push_back(' ');
    }
    s.insert(std::move(key));
  }
  return s;
}
std::set<std::string> drawn(std::initializer_list<std::array<int, 4>> segs) {
  std::vector<Seg> v;
  for (const auto& s : segs) v.push_back({P{s[0], s[1]}, P{s[2], s[3]}});
  return segment_set(v);
}

// A triangulation checked against the oracle's boundary and area.
std::string check(const std::vector<P>& v, const std::vector<Tri>& t, const TessReference& ref) {
  const auto r = check_triangulation(v, t, std::span<const Seg>(ref.boundary), ref.area);
  return r ? *r : "ok";
}

const Ring<Rational> kSquare = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};  // ccw, area 4

TEST(TessOracle, Square) {
  for (FillRule rule : {kEvenOdd, kNonzero, kPositive}) {
    const TessReference r = reference_tessellation({kSquare}, rule);
    EXPECT_EQ(r.triangles, 2u) << to_string(rule);
    EXPECT_EQ(r.area, 4) << to_string(rule);
    EXPECT_EQ(segment_set(r.boundary),
              drawn({{0, 0, 2, 0}, {2, 0, 2, 2}, {2, 2, 0, 2}, {0, 2, 0, 0}}));
    EXPECT_EQ(check(kSquare, {{0, 1, 2}, {0, 2, 3}}, r), "ok");
  }
  // A counter-clockwise ring winds +1: nothing is negative.
  const TessReference neg = reference_tessellation({kSquare}, kNegative);
  EXPECT_EQ(neg.triangles, 0u);
  EXPECT_EQ(neg.area, 0);
  EXPECT_TRUE(neg.boundary.empty());
}

TEST(TessOracle, SquareWithAHole) {
  const Ring<Rational> outer = {{0, 0}, {3, 0}, {3, 3}, {0, 3}};
  const Ring<Rational> hole_cw = {{1, 1}, {1, 2}, {2, 2}, {2, 1}};
  for (FillRule rule : {kEvenOdd, kNonzero, kPositive}) {
    const TessReference r = reference_tessellation({outer, hole_cw}, rule);
    EXPECT_EQ(r.triangles, 8u) << to_string(rule);  // n + 2h - 2 = 8 + 2 - 2
    EXPECT_EQ(r.area, 8) << to_string(rule);
    EXPECT_EQ(r.boundary.size(), 8u);
    // The eight triangles around the hole (the checker's own example).
    const std::vector<P> v = {{0, 0}, {3, 0}, {3, 3}, {0, 3}, {1, 1}, {2, 1}, {2, 2}, {1, 2}};
    const std::vector<Tri> t = {{0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5},
                                {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
    EXPECT_EQ(check(v, t, r), "ok");
    // Filling the hole too is caught by the segment overload.
    std::vector<Tri> filled = t;
    filled.push_back({4, 5, 6});
    filled.push_back({4, 6, 7});
    EXPECT_NE(check(v, filled, r).find("outside the region"), std::string::npos);
  }
  // The hole counter-clockwise too: it winds 2, a hole only under even-odd.
  const Ring<Rational> hole_ccw = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};
  EXPECT_EQ(reference_tessellation({outer, hole_ccw}, kEvenOdd).area, 8);
  EXPECT_EQ(reference_tessellation({outer, hole_ccw}, kNonzero).area, 9);
  EXPECT_EQ(reference_tessellation({outer, hole_ccw}, kPositive).area, 9);
  EXPECT_EQ(reference_tessellation({outer, hole_ccw}, kNegative).area, 0);
}

TEST(TessOracle, BowTieUnderEachRule) {
  // Edges cross at (1, 1): the left lobe (0,0)-(1,1)-(0,2) winds +1, the
  // right lobe (1,1)-(2,2)-(2,0) winds -1; each has area 1.
  const Rings bowtie = {{{0, 0}, {2, 2}, {2, 0}, {0, 2}}};
  for (FillRule rule : {kEvenOdd, kNonzero}) {
    const TessReference r = reference_tessellation(bowtie, rule);
    EXPECT_EQ(r.triangles, 2u) << to_string(rule);
    EXPECT_EQ(r.area, 2) << to_string(rule);
    EXPECT_EQ(
        segment_set(r.boundary),
        drawn(
            {{0, 0, 1, 1}, {1, 1, 0, 2}, {0, 2, 0, 0}, {1, 1, 2, 2}, {2, 2, 2, 0}, {2, 0, 1, 1}}));
  }
  const std::vector<P> v = {{0, 0}, {1, 1}, {0, 2}, {2, 0}, {2, 2}};
  const TessReference pos = reference_tessellation(bowtie, kPositive);
  EXPECT_EQ(pos.triangles, 1u);
  EXPECT_EQ(pos.area, 1);
  EXPECT_EQ(segment_set(pos.boundary), drawn({{0, 0, 1, 1}, {1, 1, 0, 2}, {0, 2, 0, 0}}));
  EXPECT_EQ(check(v, {{0, 1, 2}}, pos), "ok");
  EXPECT_NE(check(v, {{1, 3, 4}}, pos).find("outside the region"), std::string::npos);
  const TessReference neg = reference_tessellation(bowtie, kNegative);
  EXPECT_EQ(neg.triangles, 1u);
  EXPECT_EQ(neg.area, 1);
  EXPECT_EQ(segment_set(neg.boundary), drawn({{1, 1, 2, 2}, {2, 2, 2, 0}, {2, 0, 1, 1}}));
  EXPECT_EQ(check(v, {{1, 3, 4}}, neg), "ok");
}

TEST(TessOracle, OverlappingSquares) {
  // [0,2]^2 and [1,3]^2, both counter-clockwise; they cross at (2,1), (1,2).
  const Rings two = {kSquare, {{1, 1}, {3, 1}, {3, 3}, {1, 3}}};
  const auto outline = {std::array<int, 4>{0, 0, 2, 0},
                        {2, 0, 2, 1},
                        {2, 1, 3, 1},
                        {3, 1, 3, 3},
                        {3, 3, 1, 3},
                        {1, 3, 1, 2},
                        {1, 2, 0, 2},
                        {0, 2, 0, 0}};
  const TessReference nz = reference_tessellation(two, kNonzero);
  EXPECT_EQ(nz.area, 7);
  EXPECT_EQ(segment_set(nz.boundary), drawn(outline));
  EXPECT_EQ(reference_tessellation(two, kPositive).area, 7);
  EXPECT_EQ(reference_tessellation(two, kNegative).area, 0);
  // Even-odd: the overlap [1,2]^2 (winding 2) is a hole; its four sides
  // join the boundary.
  const TessReference eo = reference_tessellation(two, kEvenOdd);
  EXPECT_EQ(eo.area, 6);
  std::set<std::string> want = drawn(outline);
  for (const auto& s : drawn({{1, 1, 2, 1}, {2, 1, 2, 2}, {2, 2, 1, 2}, {1, 2, 1, 1}}))
    want.insert(s);
  EXPECT_EQ(segment_set(eo.boundary), want);
  // With the second square clockwise the overlap winds 0 and the union minus
  // the overlap is (+1) and (-1): nonzero 6, positive 3, negative 3.
  const Rings opposite = {kSquare, {{1, 1}, {1, 3}, {3, 3}, {3, 1}}};
  EXPECT_EQ(reference_tessellation(opposite, kNonzero).area, 6);
  EXPECT_EQ(reference_tessellation(opposite, kPositive).area, 3);
  EXPECT_EQ(reference_tessellation(opposite, kNegative).area, 3);
}

TEST(TessOracle, RingListedTwice) {
  // Winding 2 inside: empty under even-odd, full under non-zero, every
  // constraint overlapped by two input edges.
  const Rings twice = {kSquare, kSquare};
  const TessReference eo = reference_tessellation(twice, kEvenOdd);
  EXPECT_EQ(eo.triangles, 0u);
  EXPECT_EQ(eo.area, 0);
  EXPECT_TRUE(eo.boundary.empty());
  const TessReference nz = reference_tessellation(twice, kNonzero);
  EXPECT_EQ(nz.triangles, 2u);
  EXPECT_EQ(nz.area, 4);
  EXPECT_EQ(segment_set(nz.boundary),
            drawn({{0, 0, 2, 0}, {2, 0, 2, 2}, {2, 2, 0, 2}, {0, 2, 0, 0}}));
  // The ring and its reverse cancel everywhere.
  Ring<Rational> rev(kSquare.rbegin(), kSquare.rend());
  EXPECT_EQ(reference_tessellation({kSquare, rev}, kNonzero).area, 0);
}

TEST(TessOracle, DegenerateInput) {
  EXPECT_EQ(reference_tessellation({}, kNonzero).triangles, 0u);
  EXPECT_EQ(reference_tessellation({{}}, kNonzero).triangles, 0u);
  EXPECT_EQ(reference_tessellation({{{1, 1}}}, kNonzero).triangles, 0u);
  EXPECT_EQ(reference_tessellation({{{1, 1}, {1, 1}, {1, 1}}}, kNonzero).area, 0);
  // Collinear: a zero-area ring (the CDT has dimension 1).
  EXPECT_EQ(reference_tessellation({{{0, 0}, {1, 1}, {3, 3}}}, kNonzero).area, 0);
  // A spike (out and back) inside a square, and repeated vertices: the square.
  const Rings spiky = {{{0, 0}, {2, 0}, {2, 0}, {1, 1}, {2, 0}, {2, 2}, {0, 2}, {0, 2}}};
  const TessReference r = reference_tessellation(spiky, kNonzero);
  EXPECT_EQ(r.area, 4);
  EXPECT_EQ(segment_set(r.boundary),
            drawn({{0, 0, 2, 0}, {2, 0, 2, 2}, {2, 2, 0, 2}, {0, 2, 0, 0}}));
  // Non-integer coordinates.
  const Rings thirds = {{{0, 0}, {Rational(1, 3), 0}, {0, Rational(1, 7)}}};
  EXPECT_EQ(reference_tessellation(thirds, kEvenOdd).area, Rational(1, 42));
}

TEST(TessOracle, SimpleInputCountsNPlus2HMinus2) {
  // A plus sign (12 vertices, area 20) with a clockwise triangle hole in its
  // right arm and a clockwise square hole in its centre: n = 19, h = 2.
  const Rings cross = {
      {{-1, -3},
       {1, -3},
       {1, -1},
       {3, -1},
       {3, 1},
       {1, 1},
       {1, 3},
       {-1, 3},
       {-1, 1},
       {-3, 1},
       {-3, -1},
       {-1, -1}},
      {{Rational(3, 2), Rational(-1, 2)}, {Rational(3, 2), Rational(1, 2)}, {Rational(5, 2), 0}},
      {{Rational(-1, 2), Rational(-1, 2)},
       {Rational(-1, 2), Rational(1, 2)},
       {Rational(1, 2), Rational(1, 2)},
       {Rational(1, 2), Rational(-1, 2)}}};
  for (FillRule rule : {kEvenOdd, kNonzero}) {
    const TessReference r = reference_tessellation(cross, rule);
    EXPECT_EQ(r.triangles, 19u + 2 * 2 - 2) << to_string(rule);
    EXPECT_EQ(r.area, Rational(37, 2)) << to_string(rule);
    EXPECT_EQ(r.boundary.size(), 19u);
  }
  // Random star polygons (integer vertices at increasing angles, random
  // radii; many buckets in the winding counter) with a square hole at the
  // centre: n + 2 triangles and the shoelace area.
  std::mt19937_64 rng(5);
  for (int n : {50, 400, 3000}) {
    Ring<Rational> star;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * (i + 0.5 * std::uniform_real_distribution<>(0, 1)(rng)) / n;
      const double rad = std::uniform_real_distribution<>(5000, 100000)(rng);
      star.push_back(
          {Rational(std::lround(rad * std::cos(a))), Rational(std::lround(rad * std::sin(a)))});
    }
    const Ring<Rational> hole = {{-10, -10}, {-10, 10}, {10, 10}, {10, -10}};
    Rational twice = 0;
    for (std::size_t i = 0; i < star.size(); ++i) {
      const P& p = star[i];
      const P& q = star[(i + 1) % star.size()];
      twice += p.x * q.y - p.y * q.x;
    }
    const TessReference r = reference_tessellation({star, hole}, kEvenOdd);
    EXPECT_EQ(r.triangles, static_cast<std::size_t>(n) + 4 + 2 - 2) << n;
    EXPECT_EQ(r.area, Rational(twice / 2 - 400)) << n;
    EXPECT_EQ(r.boundary.size(), static_cast<std::size_t>(n) + 4) << n;
  }
}

TEST(TessOracle, SharedEdgeBoundary) {
  // Two unit squares sharing the edge x = 1, both counter-clockwise: the
  // shared edge runs both ways and cancels, so under non-zero the region is
  // the 2 x 1 rectangle and the shared edge is not on its boundary.
  const Ring<Rational> a = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const Ring<Rational> b = {{1, 0}, {2, 0}, {2, 1}, {1, 1}};
  const auto rect =
      drawn({{0, 0, 1, 0}, {1, 0, 2, 0}, {2, 0, 2, 1}, {2, 1, 1, 1}, {1, 1, 0, 1}, {0, 1, 0, 0}});
  for (FillRule rule : {kNonzero, kEvenOdd, kPositive}) {
    const TessReference r = reference_tessellation({a, b}, rule);
    EXPECT_EQ(r.area, 2) << to_string(rule);
    EXPECT_EQ(r.triangles, 4u) << to_string(rule);
    EXPECT_EQ(segment_set(r.boundary), rect) << to_string(rule);
  }
  // The second square clockwise: the shared edge runs the same way twice,
  // winding +1 on the left, -1 on the right. Non-zero fills both (the edge
  // is between two filled faces: not boundary); positive only the left.
  const Ring<Rational> b_cw(b.rbegin(), b.rend());
  const TessReference nz = reference_tessellation({a, b_cw}, kNonzero);
  EXPECT_EQ(nz.area, 2);
  EXPECT_EQ(segment_set(nz.boundary), rect);
  const TessReference pos = reference_tessellation({a, b_cw}, kPositive);
  EXPECT_EQ(pos.area, 1);
  EXPECT_EQ(segment_set(pos.boundary),
            drawn({{0, 0, 1, 0}, {1, 0, 1, 1}, {1, 1, 0, 1}, {0, 1, 0, 0}}));
}

TEST(TessOracle, AgreesWithTheArrangementOracle) {
  // Random rings on a small grid (so edges overlap, cross at vertices and
  // repeat points often) against region_areas: an arrangement with winding
  // numbers propagated face to face, a different algorithm.
  std::mt19937_64 rng(20261217);
  for (int iter = 0; iter < 60; ++iter) {
    Rings rings(1 + iter % 3);
    for (auto& r : rings) {
      const int n = std::uniform_int_distribution<>(1, 12)(rng);
      for (int i = 0; i < n; ++i)
        r.push_back({std::uniform_int_distribution<>(0, 6)(rng),
                     std::uniform_int_distribution<>(0, 6)(rng)});
    }
    const RegionAreas want = region_areas(rings);
    const TessReference eo = reference_tessellation(rings, kEvenOdd);
    const TessReference nz = reference_tessellation(rings, kNonzero);
    EXPECT_EQ(eo.area, want.even_odd) << "case " << iter;
    EXPECT_EQ(nz.area, want.nonzero) << "case " << iter;
    // positive + negative = non-zero; positive - negative <= integral.
    const Rational pos = reference_tessellation(rings, kPositive).area;
    const Rational neg = reference_tessellation(rings, kNegative).area;
    EXPECT_EQ(pos + neg, want.nonzero) << "case " << iter;
    EXPECT_EQ(eo.boundary.empty(), eo.area == 0) << "case " << iter;
  }
}

// A ring that folds back and forth along one line, in the window's edge: the
// overlaps begin at events inside other segments, which CGAL 5.5's sweep
// mishandles (it aborts with assertions on); the oracle cuts overlapping
// segments apart first (oracle/src/overlap_free.hpp). The fuzz_polygon_clip
// input that found it. Net, the folds cover [A, E] of the line once and
// [E, (-3, -5)] not at all, so the region is the triangle A, E, (-6, -4).
TEST(TessOracle, RegionAreasOfARingFoldingAlongAWindowEdge) {
  const auto q = [](long n, long d) { return Rational(n, d); };
  const Ring<Rational> folds{
      {q(-4, 1), q(-11, 2)},      {q(-3, 1), q(-5, 1)},    {q(-7, 2), q(-21, 4)},
      {q(-13, 4), q(-41, 8)},     {q(-27, 8), q(-83, 16)}, {q(-53, 16), q(-165, 32)},
      {q(-107, 32), q(-331, 64)}, {q(-6, 1), q(-4, 1)},    {q(-6, 1), q(-4, 1)}};
  const Ring<Rational> triangle{folds[0], folds[6], folds[7]};
  const std::vector<P> window{{-6, -4}, {-5, -6}, {-3, -5}};
  const Rational area(105, 128);
  const RegionAreas whole = region_areas({folds});
  EXPECT_EQ(whole.even_odd, area);
  EXPECT_EQ(whole.nonzero, area);
  EXPECT_EQ(whole.winding, area);  // counter-clockwise
  EXPECT_EQ(even_odd_area_in_window({folds}, window), area);
  EXPECT_EQ(winding_integral_in_window({folds}, window), area);
  // With the triangle's reverse the region cancels; with itself it doubles.
  Ring<Rational> back(triangle.rbegin(), triangle.rend());
  EXPECT_EQ(region_areas({folds, back}).nonzero, 0);
  EXPECT_EQ(region_areas({folds, triangle}).winding, 2 * area);
  EXPECT_EQ(region_areas({folds, triangle}).even_odd, 0);
  EXPECT_EQ(reference_tessellation({folds}, kEvenOdd).area, area);
}

// Coordinates beyond CGAL's double-interval filters (oracle/src/magnitude.hpp):
// scaling the input by 2^700 scales the area by 2^1400 and the boundary by
// 2^700, with the same triangles.
TEST(TessOracle, HugeCoordinatesScaleExactly) {
  const Rings rings{{P{0, 0}, P{7, 1}, P{3, 5}, P{Rational(1, 3), 2}}, {P{1, 1}, P{6, 4}, P{2, 4}}};
  const Rational f(mpz_class(1) << 700);
  Rings big = rings;
  for (auto& r : big)
    for (auto& q : r) q.x *= f, q.y *= f;
  for (FillRule rule : {FillRule::even_odd, FillRule::nonzero}) {
    const TessReference small = reference_tessellation(rings, rule);
    const TessReference large = reference_tessellation(big, rule);
    ASSERT_GT(small.triangles, 0u);
    EXPECT_EQ(large.triangles, small.triangles);
    EXPECT_EQ(large.area, small.area * f * f);
    std::vector<Seg> expect = small.boundary;
    for (auto& seg : expect)
      for (auto& q : seg) q.x *= f, q.y *= f;
    auto key = [](std::vector<Seg> v) {
      for (auto& seg : v)
        if (seg[1].x < seg[0].x || (seg[1].x == seg[0].x && seg[1].y < seg[0].y))
          std::swap(seg[0], seg[1]);
      std::sort(v.begin(), v.end(), [](const Seg& a, const Seg& b) {
        for (int k = 0; k < 2; ++k) {
          if (a[k].x != b[k].x) return a[k].x < b[k].x;
          if (a[k].y != b[k].y) return a[k].y < b[k].y;
        }
        return false;
      });
      return v;
    };
    EXPECT_EQ(key(large.boundary), key(expect));
  }
}

}  // namespace
}  // namespace clipkit::oracle
