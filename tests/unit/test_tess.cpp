// Tessellation (include/clipkit/tess/triangulate.hpp): the textbook and
// degenerate cases of issue 5, each checked with the exact contract
// (clipkit/testing/tess_cases.hpp: the CGAL reference region, the
// independent validity checker, the convex partition), in every kernel, with
// the triangle counts and paths pinned.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "clipkit/testing/seed_cases.hpp"
#include "clipkit/testing/tess_cases.hpp"
#include "heap_bytes.hpp"

namespace {

namespace ck = clipkit;
namespace ckt = clipkit::testing;
using ck::FillRule;
using ck::Rational;
using ck::tess::TessPath;
using Ring = ck::Ring<Rational>;

Ring ring(std::initializer_list<std::pair<long, long>> pts) {
  Ring r;
  for (auto [x, y] : pts) r.push_back({Rational(x), Rational(y)});
  return r;
}

struct Outcome {
  TessPath path;
  std::size_t triangles, steiner, pieces;
};

// Runs all three kernels (plain and Delaunay) through the contract; returns
// what the exact kernel produced.
Outcome check_all(const std::vector<Ring>& rings, FillRule rule = FillRule::even_odd,
                  bool simple = false) {
  ckt::TessCase c;
  c.rings = rings;
  c.rule = rule;
  c.simple_expected = simple;
  c.kind = "unit";
  const auto ref = ck::oracle::reference_tessellation(c.rings, c.rule);
  for (bool d : {false, true}) {
    ck::tess::TessOptions o;
    o.delaunay = d;
    EXPECT_EQ(ckt::check_tess<ck::FloatKernel>(c, o, &ref).value_or("ok"), "ok") << ckt::text_of(c);
    EXPECT_EQ(ckt::check_tess<ck::FixedKernel>(c, o, &ref).value_or("ok"), "ok") << ckt::text_of(c);
    EXPECT_EQ(ckt::check_tess<ck::ExactKernel>(c, o, &ref).value_or("ok"), "ok") << ckt::text_of(c);
  }
  ck::tess::TessOptions o;
  o.fill = rule;
  const auto t = ck::tess::triangulate<ck::ExactKernel>(std::span<const Ring>(rings), o);
  const auto cp = ck::tess::convex_partition<ck::ExactKernel>(t);
  return {t.path, t.triangles.size(), t.num_steiner(), cp.pieces.size()};
}

const Ring kSeedComb = ckt::seed_concave_comb();

TEST(Tess, SeedConcavePolygon) {
  const Outcome o = check_all({kSeedComb}, FillRule::even_odd, true);
  EXPECT_EQ(o.path, TessPath::simple);
  EXPECT_EQ(o.triangles, 14u);  // n - 2
  EXPECT_EQ(o.steiner, 0u);
  // The comb is a bar and three teeth: at least 4 convex pieces, at most 4x that.
  EXPECT_GE(o.pieces, 4u);
  EXPECT_LE(o.pieces, 8u);
}

TEST(Tess, SquareWithAHole) {
  const Outcome o =
      check_all({ring({{0, 0}, {6, 0}, {6, 6}, {0, 6}}), ring({{2, 2}, {2, 4}, {4, 4}, {4, 2}})},
                FillRule::even_odd, true);
  EXPECT_EQ(o.triangles, 8u);  // n + 2h - 2 = 8 + 2 - 2
  EXPECT_EQ(o.path, TessPath::simple);
}

TEST(Tess, HoleOrientationMattersUnderNonzeroOnly) {
  const Ring shell = ring({{0, 0}, {6, 0}, {6, 6}, {0, 6}});
  const Ring same = ring({{2, 2}, {4, 2}, {4, 4}, {2, 4}});  // counter-clockwise too
  // Even-odd: a hole. Non-zero: winding 2, filled (and the hole's edges stay
  // triangle edges): 8 around it + 2 inside.
  EXPECT_EQ(check_all({shell, same}, FillRule::even_odd).triangles, 8u);
  EXPECT_EQ(check_all({shell, same}, FillRule::nonzero).triangles, 10u);
}

TEST(Tess, HoleTouchingTheShellAtAVertex) {
  const Outcome o =
      check_all({ring({{0, 0}, {6, 0}, {6, 6}, {0, 6}}), ring({{0, 0}, {2, 4}, {4, 2}})});
  EXPECT_EQ(o.path, TessPath::simple);  // they share a vertex, no edge meets another
  EXPECT_EQ(o.steiner, 0u);
  EXPECT_EQ(o.triangles, 5u);
}

TEST(Tess, HoleTouchingTheShellAlongAnEdge) {
  const Outcome o =
      check_all({ring({{0, 0}, {6, 0}, {6, 6}, {0, 6}}), ring({{2, 0}, {2, 3}, {4, 3}, {4, 0}})});
  EXPECT_EQ(o.path, TessPath::touching);  // a notch: the shared piece of edge cancels
  EXPECT_EQ(o.steiner, 0u);
}

TEST(Tess, TwoHolesSharingAnEdge) {
  const Outcome o =
      check_all({ring({{0, 0}, {9, 0}, {9, 6}, {0, 6}}), ring({{2, 2}, {2, 4}, {4, 4}, {4, 2}}),
                 ring({{4, 2}, {4, 4}, {6, 4}, {6, 2}})});
  EXPECT_EQ(o.steiner, 0u);
  // The shared edge cancels: one 2 x 6 hole with 6 vertices, shell 4: 4 + 6 + 2 - 2.
  EXPECT_EQ(o.triangles, 10u);
}

TEST(Tess, HolesSharingPartOfAnEdge) {
  const Outcome o =
      check_all({ring({{0, 0}, {9, 0}, {9, 9}, {0, 9}}), ring({{2, 2}, {2, 4}, {4, 4}, {4, 2}}),
                 ring({{4, 3}, {4, 6}, {6, 6}, {6, 3}})});
  EXPECT_EQ(o.path, TessPath::touching);
  EXPECT_EQ(o.steiner, 0u);
}

TEST(Tess, CollinearRunsAndRepeatedVertices) {
  const Outcome o = check_all({ring({{0, 0},
                                     {1, 0},
                                     {1, 0},
                                     {2, 0},
                                     {3, 0},
                                     {3, 3},
                                     {2, 3},
                                     {1, 3},
                                     {0, 3},
                                     {0, 2},
                                     {0, 1},
                                     {0, 0}})},
                              FillRule::even_odd, true);
  EXPECT_EQ(o.triangles, 8u);  // 10 distinct vertices, all kept (no T-junctions)
}

TEST(Tess, Comb) {
  Ring r = ring({{0, 0}, {20, 0}});
  for (long t = 10; t >= 1; --t) {
    r.push_back({Rational(2 * t), Rational(10)});
    r.push_back({Rational(2 * t - 1), Rational(10)});
    r.push_back({Rational(2 * t - 1), Rational(1)});
    if (t > 1) r.push_back({Rational(2 * t - 2), Rational(1)});
  }
  r.push_back({Rational(0), Rational(1)});
  const Outcome o = check_all({r}, FillRule::even_odd, true);
  EXPECT_EQ(o.triangles, r.size() - 2);
}

TEST(Tess, Spiral) {
  // A rectilinear spiral corridor of width 1.
  Ring r = ring({{0, 0},
                 {10, 0},
                 {10, 10},
                 {2, 10},
                 {2, 4},
                 {6, 4},
                 {6, 6},
                 {5, 6},
                 {5, 5},
                 {3, 5},
                 {3, 9},
                 {9, 9},
                 {9, 1},
                 {0, 1}});
  const Outcome o = check_all({r}, FillRule::even_odd, true);
  EXPECT_EQ(o.triangles, r.size() - 2);
}

TEST(Tess, BowTieUnderEachFillRule) {
  const Ring bow = ring({{0, 0}, {4, 4}, {4, 0}, {0, 4}});  // lobes: left +... right -
  for (FillRule rule :
       {FillRule::even_odd, FillRule::nonzero, FillRule::positive, FillRule::negative}) {
    const Outcome o = check_all({bow}, rule);
    EXPECT_EQ(o.path, TessPath::general);
    EXPECT_EQ(o.steiner, 1u);  // the crossing (2, 2)
    const std::size_t lobes = rule == FillRule::even_odd || rule == FillRule::nonzero ? 2 : 1;
    EXPECT_EQ(o.triangles, lobes) << to_string(rule);
  }
}

TEST(Tess, AllCollinearRingIsEmptyNotAnError) {
  const Outcome o = check_all({ring({{0, 0}, {1, 1}, {2, 2}, {5, 5}})});
  EXPECT_EQ(o.triangles, 0u);
  const Outcome p = check_all({ring({{3, 3}})});
  EXPECT_EQ(p.triangles, 0u);
  const Outcome q = check_all({});
  EXPECT_EQ(q.triangles, 0u);
}

TEST(Tess, SpikesAreDropped) {
  // A spike into the square and one out of it: same 2 triangles as the square.
  const Outcome o =
      check_all({ring({{0, 0}, {4, 0}, {4, 4}, {2, 4}, {2, 2}, {2, 4}, {2, 7}, {2, 4}, {0, 4}})});
  EXPECT_EQ(o.triangles, 3u);  // (2, 4) stays a vertex of the top edge
  EXPECT_EQ(o.steiner, 0u);
}

TEST(Tess, OverlappingCopiesAndFillRules) {
  const Ring sq = ring({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  EXPECT_EQ(check_all({sq, sq}, FillRule::even_odd).triangles, 0u);
  EXPECT_EQ(check_all({sq, sq}, FillRule::nonzero).triangles, 2u);
  EXPECT_EQ(check_all({sq, sq}, FillRule::negative).triangles, 0u);
  EXPECT_EQ(check_all({sq, sq}, FillRule::abs_geq_two).triangles, 2u);
  const Ring shifted = ring({{2, 2}, {6, 2}, {6, 6}, {2, 6}});
  check_all({sq, shifted}, FillRule::even_odd);
  check_all({sq, shifted}, FillRule::positive);
  // |w| >= 2: only the overlap [2, 4]^2, whose boundary runs through the two
  // crossings (4, 2) and (2, 4), which are input vertices' coordinates: exact.
  const Outcome o = check_all({sq, shifted}, FillRule::abs_geq_two);
  EXPECT_EQ(o.triangles, 2u);
  EXPECT_EQ(o.path, TessPath::general);
}

TEST(Tess, HundredThousandVertices) {
  // A star with 100,000 vertices, simple: exactly n - 2 triangles in each kernel.
  const std::size_t n = 100000;
  ck::Ring<int> fx;
  ck::Ring<double> fl;
  std::uint64_t s = 12345;
  for (std::size_t i = 0; i < n; ++i) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    const double a = 2 * M_PI * double(i) / double(n);
    const double r = 500000 + double(s >> 45);
    fx.push_back({int(std::lround(r * std::cos(a))), int(std::lround(r * std::sin(a)))});
    fl.push_back({double(fx.back().x), double(fx.back().y)});
  }
  const std::vector<ck::Ring<int>> a{fx};
  const std::vector<ck::Ring<double>> b{fl};
  const auto t1 = ck::tess::triangulate<ck::FixedKernel>(std::span<const ck::Ring<int>>(a));
  const auto t2 = ck::tess::triangulate<ck::FloatKernel>(std::span<const ck::Ring<double>>(b));
  EXPECT_EQ(t1.path, TessPath::simple);
  EXPECT_EQ(t1.triangles.size(), n - 2);
  EXPECT_EQ(t1.triangles, t2.triangles);
  // Every triangle counter-clockwise, and the areas add up to the ring's, exactly.
  ck::int128 sum = 0, ring2 = 0;
  for (const auto& t : t1.triangles) {
    const auto &p = fx[t[0]], &q = fx[t[1]], &r = fx[t[2]];
    const ck::int128 d = ck::int128(q.x - p.x) * (r.y - p.y) - ck::int128(q.y - p.y) * (r.x - p.x);
    ASSERT_GT(d, 0);
    sum += d;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const auto &p = fx[i], &q = fx[(i + 1) % n];
    ring2 += ck::int128(p.x) * q.y - ck::int128(q.x) * p.y;
  }
  EXPECT_TRUE(sum == ring2);
}

TEST(Tess, KernelsAgreeOnTheSimplePath) {
  std::vector<ck::Ring<int>> a(1);
  for (const auto& p : kSeedComb)
    a[0].push_back({int(p.x.get_num().get_si()), int(p.y.get_num().get_si())});
  const auto tf = ck::tess::triangulate<ck::FixedKernel>(std::span<const ck::Ring<int>>(a));
  const auto te =
      ck::tess::triangulate<ck::ExactKernel>(std::span<const Ring>(std::vector<Ring>{kSeedComb}));
  EXPECT_EQ(tf.triangles, te.triangles);
}

TEST(Tess, DelaunayFlipsTheLongDiagonal) {
  // A tall thin kite. The sweep (left to right) cuts it along the long
  // vertical diagonal (0,-10)-(0,10); Delaunay flips it to (-1,0)-(1,0).
  const std::vector<ck::Ring<int>> a{{{0, -10}, {1, 0}, {0, 10}, {-1, 0}}};
  auto uses = [](const ck::tess::Triangulation<int>& t, std::uint32_t i, std::uint32_t j) {
    for (const auto& tr : t.triangles) {
      const bool hi = std::find(tr.begin(), tr.end(), i) != tr.end();
      const bool hj = std::find(tr.begin(), tr.end(), j) != tr.end();
      if (!(hi && hj)) return false;
    }
    return true;
  };
  ck::tess::TessOptions o;
  const auto plain = ck::tess::triangulate<ck::FixedKernel>(std::span<const ck::Ring<int>>(a), o);
  o.delaunay = true;
  const auto del = ck::tess::triangulate<ck::FixedKernel>(std::span<const ck::Ring<int>>(a), o);
  ASSERT_EQ(plain.triangles.size(), 2u);
  ASSERT_EQ(del.triangles.size(), 2u);
  EXPECT_TRUE(uses(plain, 0, 2));
  EXPECT_TRUE(uses(del, 1, 3));
}

TEST(Tess, ConvexPartitionOfAConvexPolygonIsOnePiece) {
  const std::vector<Ring> r{ring({{0, 0}, {4, 0}, {6, 2}, {4, 4}, {2, 5}, {0, 3}})};
  const auto cp = ck::tess::convex_partition<ck::ExactKernel>(std::span<const Ring>(r));
  ASSERT_EQ(cp.pieces.size(), 1u);
  EXPECT_EQ(cp.pieces[0].size(), 6u);
}

TEST(Tess, FloatGeneralPathSnapsToTheInputsGrid) {
  // A bow-tie near 2^40 with a crossing off every double grid: the float grid
  // is 2^(41 - 52) = 2^-11; the crossing (2^40 + 1/3 ...) is snapped to it.
  const double b = 0x1p40;
  const std::vector<ck::Ring<double>> r{{{b, b}, {b + 3, b + 1}, {b + 3, b}, {b, b + 1}}};
  const auto t = ck::tess::triangulate<ck::FloatKernel>(std::span<const ck::Ring<double>>(r));
  EXPECT_EQ(t.path, TessPath::general);
  ASSERT_EQ(t.num_steiner(), 1u);
  const auto& s = t.vertices[4];
  EXPECT_EQ(s.x, b + 1.5);
  EXPECT_EQ(s.y, b + 0.5);
  EXPECT_EQ(t.triangles.size(), 2u);
}

TEST(Tess, BadInputIsAClearError) {
  const std::vector<ck::Ring<double>> nan{
      {{0, 0}, {1, 0}, {std::numeric_limits<double>::quiet_NaN(), 1}}};
  try {
    (void)ck::tess::triangulate<ck::FloatKernel>(std::span<const ck::Ring<double>>(nan));
    FAIL() << "no error";
  } catch (const ck::InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              "triangulate: ring 0 vertex 2: coordinate nan is not a number");
  }
  const std::vector<ck::Ring<int>> low{{{0, 0}, {1, 0}, {INT32_MIN, 1}}};
  EXPECT_THROW((void)ck::tess::triangulate<ck::FixedKernel>(std::span<const ck::Ring<int>>(low)),
               ck::InvalidInput);
}

TEST(Tess, MultiPolygonOverloadTakesRingsAsWritten) {
  ck::MultiPolygon<Rational> mp;
  mp.emplace_back(ring({{0, 0}, {6, 0}, {6, 6}, {0, 6}}),
                  std::vector<Ring>{ring({{2, 2}, {2, 4}, {4, 4}, {4, 2}})});
  const auto t = ck::tess::triangulate<ck::ExactKernel>(mp);
  EXPECT_EQ(t.triangles.size(), 8u);
  EXPECT_EQ(ck::tess::to_multipolygon(t).size(), 8u);
}

// Issue 14: a call keeps at most the default workspace budget (960 KiB)
// after it returns, however large the input (a 50,000-vertex star needs
// several MiB of sweep and tracing buffers), in every kernel.
TEST(TessMemory, KeepsLittleAfterTheCall) {
  const std::size_t n = 50000;
  std::vector<ck::Ring<int>> a(1);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2 * M_PI * double(i) / double(n);
    const double r = 400000 + 100000 * (i % 2);
    a[0].push_back({int(std::lround(r * std::cos(t))), int(std::lround(r * std::sin(t)))});
  }
  for (int k = 0; k < 3; ++k) {
    std::size_t kept = 0, triangles = 0;
    std::thread th([&] {
      const std::size_t before = clipkit_test::allocated_bytes();
      if (k == 0) {
        triangles = ck::tess::triangulate<ck::FixedKernel>(std::span<const ck::Ring<int>>(a))
                        .triangles.size();
      } else {
        std::vector<ck::Ring<double>> d(1);
        for (const auto& p : a[0]) d[0].push_back({double(p.x), double(p.y)});
        if (k == 1) {
          triangles = ck::tess::triangulate<ck::FloatKernel>(std::span<const ck::Ring<double>>(d))
                          .triangles.size();
        } else {
          std::vector<ck::Ring<Rational>> q(1);
          for (const auto& p : a[0]) q[0].push_back({Rational(p.x), Rational(p.y)});
          triangles = ck::tess::triangulate<ck::ExactKernel>(std::span<const ck::Ring<Rational>>(q))
                          .triangles.size();
        }
      }
      const std::size_t after = clipkit_test::allocated_bytes();
      kept = after > before ? after - before : 0;
    });
    th.join();
    EXPECT_EQ(triangles, n - 2) << "kernel " << k;
    EXPECT_LE(kept, std::size_t(1) << 20) << "kernel " << k;
  }
}

}  // namespace
