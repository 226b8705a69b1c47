// Polygon clipping against convex windows: the seed's concave polygon, the
// bounding-box cases, degenerate input, and canonicalize().
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "clipkit/clip/polygon_clip.hpp"
#include "clipkit/clip/simple_rings.hpp"
#include "clipkit/core/workspace.hpp"
#include "clipkit/testing/seed_cases.hpp"
#include "heap_bytes.hpp"

namespace clipkit {
namespace {

template <class K>
struct PolygonClipTest : ::testing::Test {};
using Kernels = ::testing::Types<FloatKernel, FixedKernel, ExactKernel>;
TYPED_TEST_SUITE(PolygonClipTest, Kernels);

template <Kernel K>
typename K::FT num(long v) {
  return typename K::FT(v);
}

template <Kernel K>
Ring<typename K::FT> ring(std::initializer_list<std::pair<long, long>> pts) {
  Ring<typename K::FT> r;
  for (auto [x, y] : pts) r.push_back({num<K>(x), num<K>(y)});
  return r;
}

template <Kernel K>
Box2<typename K::FT> box(long x0, long y0, long x1, long y1) {
  return {num<K>(x0), num<K>(y0), num<K>(x1), num<K>(y1)};
}

// The seed's Figure 7.10: a concave polygon (a comb whose back lies above
// the window) that the window cuts into three pieces.
template <Kernel K>
Polygon<typename K::FT> seed_comb() {
  Ring<typename K::FT> r;
  for (const auto& p : clipkit::testing::seed_concave_comb())
    r.push_back({num<K>(p.x.get_num().get_si()), num<K>(p.y.get_num().get_si())});
  return Polygon<typename K::FT>(std::move(r));
}

TYPED_TEST(PolygonClipTest, SeedConcavePolygonSplitsIntoThreePieces) {
  using K = TypeParam;
  using FT = typename K::FT;
  PolygonPath path{};
  const auto r = clip_polygon<K>(seed_comb<K>(), box<K>(0, 0, 10, 10), {.path = &path});
  EXPECT_EQ(path, PolygonPath::clipped);
  const MultiPolygon<FT> expected = {
      Polygon<FT>(ring<K>({{1, 5}, {2, 5}, {2, 10}, {1, 10}})),
      Polygon<FT>(ring<K>({{4, 5}, {5, 5}, {5, 10}, {4, 10}})),
      Polygon<FT>(ring<K>({{7, 5}, {8, 5}, {8, 10}, {7, 10}})),
  };
  EXPECT_EQ(r, expected);
}

TYPED_TEST(PolygonClipTest, SeedConcavePolygonRawIsOnePolygonWithBridges) {
  using K = TypeParam;
  const auto r =
      clip_polygon<K>(seed_comb<K>(), box<K>(0, 0, 10, 10), {.mode = PolygonClipMode::raw});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].holes().empty());
  const auto& outer = r[0].outer();
  // Three teeth of 4 vertices each, joined along y = 10 by bridge edges that
  // run back and forth: the ring's area is still exactly the pieces' 15.
  EXPECT_EQ(outer.size(), 12u);
  EXPECT_EQ(twice_signed_area<K>(outer), Rational(30));
  int on_top = 0;
  for (const auto& p : outer) on_top += p.y == num<K>(10);
  EXPECT_EQ(on_top, 6);
  // Splitting the raw result gives the split result.
  EXPECT_EQ(clip_polygon<K>(r[0], box<K>(0, 0, 10, 10)),
            clip_polygon<K>(seed_comb<K>(), box<K>(0, 0, 10, 10)));
}

TYPED_TEST(PolygonClipTest, PipelineStageByStage) {
  using K = TypeParam;
  const auto stages = sutherland_hodgman_stages<K>(seed_comb<K>().outer(), box<K>(0, 0, 10, 10));
  ASSERT_EQ(stages.size(), 5u);
  EXPECT_EQ(stages[0], seed_comb<K>().outer());
  // x >= 0 and x <= 10 leave the comb's back cut at x = 10 only; y >= 0
  // changes nothing; y <= 10 cuts the teeth off the back.
  EXPECT_EQ(stages[1].size(), 16u);
  EXPECT_EQ(stages[2].size(), 16u);
  EXPECT_EQ(stages[3], stages[2]);
  EXPECT_EQ(stages[4].size(), 12u);
}

TYPED_TEST(PolygonClipTest, BoundingBoxFastPaths) {
  using K = TypeParam;
  using FT = typename K::FT;
  const auto w = box<K>(0, 0, 10, 10);
  PolygonPath path{};
  // Above the window (the seed's Figure 7.19, left): no per-edge work.
  const Polygon<FT> above(ring<K>({{2, 12}, {6, 11}, {4, 15}}));
  EXPECT_TRUE(clip_polygon<K>(above, w, {.path = &path}).empty());
  EXPECT_EQ(path, PolygonPath::rejected_by_box);
  // Inside: returned as it is, in canonical form (here: counter-clockwise,
  // starting at the smallest vertex).
  const Polygon<FT> inside(ring<K>({{6, 3}, {2, 2}, {4, 8}}));
  const auto r = clip_polygon<K>(inside, w, {.path = &path});
  EXPECT_EQ(path, PolygonPath::accepted_by_box);
  EXPECT_EQ(r, MultiPolygon<FT>{Polygon<FT>(ring<K>({{2, 2}, {6, 3}, {4, 8}}))});
  EXPECT_EQ(r, clip_polygon<K>(inside, w, {.box_fast_paths = false}));
  // Raw mode returns an accepted polygon unchanged.
  EXPECT_EQ(clip_polygon<K>(inside, w, {.mode = PolygonClipMode::raw}), MultiPolygon<FT>{inside});
  // Straddling: clipped in detail.
  const Polygon<FT> straddle(ring<K>({{-5, 2}, {5, 2}, {5, 6}}));
  const auto s = clip_polygon<K>(straddle, w, {.path = &path});
  EXPECT_EQ(path, PolygonPath::clipped);
  EXPECT_EQ(s, clip_polygon<K>(straddle, w, {.box_fast_paths = false}));
  // The extent is cached in the polygon.
  EXPECT_EQ(straddle.extent(), box<K>(-5, 2, 5, 6));
}

TYPED_TEST(PolygonClipTest, PolygonEnclosingTheWindowGivesTheWindow) {
  using K = TypeParam;
  using FT = typename K::FT;
  const Polygon<FT> big(ring<K>({{-20, -20}, {30, -20}, {30, 30}, {-20, 30}}));
  EXPECT_EQ(clip_polygon<K>(big, box<K>(0, 0, 10, 10)),
            MultiPolygon<FT>{Polygon<FT>(ring<K>({{0, 0}, {10, 0}, {10, 10}, {0, 10}}))});
  // A diamond around the window: its edges miss the window entirely.
  const Polygon<FT> diamond(ring<K>({{5, -20}, {30, 5}, {5, 30}, {-20, 5}}));
  EXPECT_EQ(clip_polygon<K>(diamond, box<K>(0, 0, 10, 10)),
            MultiPolygon<FT>{Polygon<FT>(ring<K>({{0, 0}, {10, 0}, {10, 10}, {0, 10}}))});
}

TYPED_TEST(PolygonClipTest, HoleCutByTheWindowEdgeOpensTheOuterRing) {
  using K = TypeParam;
  using FT = typename K::FT;
  // A square with a square hole; the window's right edge runs through the hole.
  const Polygon<FT> p(ring<K>({{0, 0}, {10, 0}, {10, 10}, {0, 10}}),
                      {ring<K>({{3, 3}, {3, 7}, {7, 7}, {7, 3}})});
  const auto r = clip_polygon<K>(p, box<K>(-1, -1, 5, 11));
  EXPECT_EQ(r, MultiPolygon<FT>{Polygon<FT>(
                   ring<K>({{0, 0}, {5, 0}, {5, 3}, {3, 3}, {3, 7}, {5, 7}, {5, 10}, {0, 10}}))});
  // A window that keeps the hole whole.
  const auto whole = clip_polygon<K>(p, box<K>(1, 1, 9, 9));
  EXPECT_EQ(whole, MultiPolygon<FT>{Polygon<FT>(ring<K>({{1, 1}, {9, 1}, {9, 9}, {1, 9}}),
                                                {ring<K>({{3, 3}, {3, 7}, {7, 7}, {7, 3}})})});
  // A window inside the hole: nothing.
  EXPECT_TRUE(clip_polygon<K>(p, box<K>(4, 4, 6, 6)).empty());
  // Split pieces each keep their own hole.
  const Polygon<FT> two_holes(
      ring<K>({{0, 0}, {20, 0}, {20, 4}, {0, 4}}),
      {ring<K>({{1, 1}, {1, 2}, {2, 2}, {2, 1}}), ring<K>({{15, 1}, {15, 2}, {16, 2}, {16, 1}})});
  const ConvexWindow<K> v = ConvexWindow<K>::make(ring<K>({{-1, -10}, {30, -10}, {-1, 21}}));
  const auto pieces = clip_polygon<K>(two_holes, v);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].holes().size(), 2u);
}

TYPED_TEST(PolygonClipTest, DegenerateInput) {
  using K = TypeParam;
  using FT = typename K::FT;
  const auto w = box<K>(0, 0, 10, 10);
  // Repeated and collinear vertices, an edge along the window edge, a vertex
  // on a corner, clockwise orientation: one clean counter-clockwise square.
  const Polygon<FT> messy(ring<K>(
      {{0, 0}, {0, 5}, {0, 5}, {0, 10}, {5, 10}, {12, 10}, {12, 0}, {12, 0}, {6, 0}, {3, 0}}));
  EXPECT_EQ(clip_polygon<K>(messy, w),
            MultiPolygon<FT>{Polygon<FT>(ring<K>({{0, 0}, {10, 0}, {10, 10}, {0, 10}}))});
  // Zero area: nothing in split mode, a degenerate ring in raw mode.
  const Polygon<FT> flat(ring<K>({{-5, 5}, {15, 5}, {5, 5}}));
  EXPECT_TRUE(clip_polygon<K>(flat, w).empty());
  // Only touching the window along an edge or at a point: nothing.
  const Polygon<FT> touch(ring<K>({{10, 0}, {20, 0}, {20, 10}, {10, 10}}));
  EXPECT_TRUE(clip_polygon<K>(touch, w).empty());
  const Polygon<FT> corner(ring<K>({{10, 10}, {20, 10}, {20, 20}}));
  EXPECT_TRUE(clip_polygon<K>(corner, w).empty());
  // Two pieces touching at one point on the window edge stay two pieces.
  const Polygon<FT> bow(ring<K>({{2, 12}, {2, 8}, {5, 10}, {8, 8}, {8, 12}}));
  const auto b = clip_polygon<K>(bow, w);
  EXPECT_EQ(b, (MultiPolygon<FT>{Polygon<FT>(ring<K>({{2, 8}, {5, 10}, {2, 10}})),
                                 Polygon<FT>(ring<K>({{5, 10}, {8, 8}, {8, 10}}))}));
  // An empty polygon: nothing, in both modes.
  EXPECT_TRUE(clip_polygon<K>(Polygon<FT>(), w).empty());
  EXPECT_TRUE(clip_polygon<K>(Polygon<FT>(), w, {.mode = PolygonClipMode::raw}).empty());
}

TYPED_TEST(PolygonClipTest, SelfIntersectingInputGivesValidPieces) {
  using K = TypeParam;
  using FT = typename K::FT;
  // A bow-tie crossing at (5, 5), cut by x <= 8: the even-odd region inside
  // the window is the left triangle and a trapezoid of the right one. The
  // splitter's single piece would cross itself at (5, 5); the Boolean route
  // makes the crossing a vertex and returns two valid pieces (every vertex
  // is on the grid, so all kernels agree).
  const Polygon<FT> bowtie(ring<K>({{0, 0}, {10, 10}, {10, 0}, {0, 10}}));
  PolygonPath path{};
  const auto r = clip_polygon<K>(bowtie, box<K>(-1, -1, 8, 11), {.path = &path});
  EXPECT_EQ(path, PolygonPath::boolean);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].outer(), ring<K>({{0, 0}, {5, 5}, {0, 10}}));
  EXPECT_EQ(r[1].outer(), ring<K>({{5, 5}, {8, 2}, {8, 8}}));
  // Each piece is valid; together they touch at (5, 5), which OGC allows
  // and is_valid_polygon_set (no contact at all) does not.
  EXPECT_TRUE(is_valid_polygon_set<K>(MultiPolygon<FT>{r[0]}));
  EXPECT_TRUE(is_valid_polygon_set<K>(MultiPolygon<FT>{r[1]}));
  EXPECT_FALSE(is_valid_polygon_set<K>(r));
  // The caller who vouches for simple input gets the splitter's piece.
  const auto raw = clip_polygon<K>(bowtie, box<K>(-1, -1, 8, 11), {.assume_simple = true});
  ASSERT_EQ(raw.size(), 1u);
  EXPECT_EQ(raw[0].outer(), ring<K>({{0, 0}, {8, 8}, {8, 2}, {0, 10}}));
  EXPECT_FALSE(is_valid_polygon_set<K>(raw));
  // A hole outside its shell (rings disjoint): two shells.
  const Polygon<FT> apart(ring<K>({{0, 0}, {2, 0}, {2, 2}, {0, 2}}),
                          {ring<K>({{4, 0}, {4, 2}, {6, 2}, {6, 0}})});
  const auto two = clip_polygon<K>(apart, box<K>(-1, -1, 5, 3), {.path = &path});
  EXPECT_EQ(path, PolygonPath::boolean);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_TRUE(two[0].holes().empty());
  EXPECT_EQ(two[1].outer(), ring<K>({{4, 0}, {5, 0}, {5, 2}, {4, 2}}));
}

TYPED_TEST(PolygonClipTest, ConvexWindowClipsLikeTheBox) {
  using K = TypeParam;
  const auto w = box<K>(0, 0, 10, 10);
  const ConvexWindow<K> cw = as_convex_window<K>(w);
  EXPECT_EQ(clip_polygon<K>(seed_comb<K>(), cw), clip_polygon<K>(seed_comb<K>(), w));
  EXPECT_EQ(clip_polygon<K>(seed_comb<K>(), cw, {.mode = PolygonClipMode::raw}),
            clip_polygon<K>(seed_comb<K>(), w, {.mode = PolygonClipMode::raw}));
}

TEST(SimpleRings, RationalContactsAreExact) {
  // A vertex at (1/3, 1/3), not a double, on the other ring's edge from
  // (0, 0) to (1, 1): a contact, which the double filter on the nearest
  // doubles must leave to the exact test; moved off the edge by 10^-30
  // (far below a double's resolution there) it is not one.
  using R = Rational;
  const R third(1, 3);
  const Ring<R> above{{0, 0}, {1, 1}, {0, 1}};
  auto below = [&](const R& eps) { return Ring<R>{{third, third - eps}, {1, 0}, {1, third}}; };
  const R tiny("1/1000000000000000000000000000000");
  const std::vector<Ring<R>> touching{above, below(0)};
  const std::vector<Ring<R>> apart{above, below(tiny)};
  EXPECT_FALSE(rings_are_simple<ExactKernel>(std::span<const Ring<R>>(touching)));
  EXPECT_TRUE(rings_are_simple<ExactKernel>(std::span<const Ring<R>>(apart)));
  const MultiPolygon<R> two{Polygon<R>(above), Polygon<R>(below(tiny))};
  EXPECT_TRUE(is_valid_polygon_set<ExactKernel>(two));
  // Far from the origin a coordinate's rounding error (about 6e-11 at 10^6)
  // is far above the determinant's: the filter must count it. The vertex
  // (10^6 + 1, 10^6 + 1/3 + eps) against the edge (10^6, 10^6) ->
  // (10^6 + 3, 10^6 + 1): on it for eps = 0, just above it for eps > 0,
  // while its nearest doubles may lie on either side.
  const R M(1000000);
  const Ring<R> low{{M, M}, {M + 3, M - 1}, {M + 3, M + 1}};
  auto high = [&](const R& eps) {
    return Ring<R>{{M + 1, M + third + eps}, {M + 2, M + 3}, {M, M + 2}};
  };
  for (const R& eps : std::vector<R>{R(0), tiny, R(-tiny)}) {
    const std::vector<Ring<R>> rings{low, high(eps)};
    EXPECT_EQ(rings_are_simple<ExactKernel>(std::span<const Ring<R>>(rings)), eps > 0)
        << "eps " << eps.get_str();
  }
  // The same point as a hole of the triangle above (outside it): invalid.
  const MultiPolygon<R> hole_outside{Polygon<R>(above, {below(tiny)})};
  EXPECT_FALSE(is_valid_polygon_set<ExactKernel>(hole_outside));
}

TEST(PolygonClipRounding, FixedVerticesAreTheExactOnesRounded) {
  // A triangle whose cut points are not on the grid (frac bits 0 here: the
  // grid is the integers).
  using FT = std::int32_t;
  const Polygon<FT> t(Ring<FT>{{0, 0}, {30, 10}, {0, 20}});
  const auto f = clip_polygon<FixedKernel>(t, Box2<FT>{0, 0, 10, 20});
  const Polygon<Rational> te(Ring<Rational>{{0, 0}, {30, 10}, {0, 20}});
  const auto e = clip_polygon<ExactKernel>(te, Box2<Rational>{0, 0, 10, 20});
  ASSERT_EQ(e.size(), 1u);
  // Exact: (0,0) (10,10/3) (10,50/3) (0,20).
  EXPECT_EQ(e[0].outer()[1], (Point2<Rational>{10, Rational(10, 3)}));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].outer(), (Ring<FT>{{0, 0}, {10, 3}, {10, 17}, {0, 20}}));
}

// Members that overlap are merged by the Boolean union of their pieces. A
// piece vertex constructed next to an axis may lie below the float kernel's
// 2^-200 (here 2.4e-61, the crossing of (7.75, 2^-200)-(0, 0) with x = 3),
// which the Boolean operations reject as input: the union scales the pieces
// into their domain (fuzz_polygon_clip finding, in the seed corpus as
// regression-merge-tiny-crossing-b00a8d7e).
TEST(PolygonClipMembers, TinyConstructedVerticesAreMerged) {
  const double t = std::ldexp(1.0, -200);
  MultiPolygon<double> mp;
  mp.emplace_back(Ring<double>{{-3, 0},
                               {-3, 2},
                               {-6, -3},
                               {-4.5, -0.5},
                               {-5.25, -1.75},
                               {-4.875, -1.125},
                               {-5.0625, -1.4375},
                               {0, 2}});
  mp.emplace_back(Ring<double>{{7.75, t}, {0, 0}, {3, 2}, {-1, 2.5}, {-5, 3}, {-3, -2}, {-6, -6}});
  const Box2<double> w{-3, -2, 3, 2};
  const auto pieces = clip<double, FloatKernel>(mp, w);
  EXPECT_FALSE(pieces.empty());
  EXPECT_TRUE(is_valid_polygon_set<FloatKernel>(pieces));
  bool tiny = false;  // the constructed vertex survives the union, scaled back exactly
  for (const auto& p : pieces)
    for (const auto& v : p.outer()) tiny |= v.y != 0 && std::fabs(v.y) < t;
  EXPECT_TRUE(tiny);
}

TEST(PolygonClipValidation, BadCoordinatesAreNamed) {
  const Polygon<double> p(Ring<double>{{0, 0}, {1, 0}, {std::nan(""), 1}});
  try {
    clip_polygon<FloatKernel>(p, Box2<double>{0, 0, 1, 1});
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("polygon ring 1 vertex 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(clip_polygon<FloatKernel>(Polygon<double>(Ring<double>{{0, 0}, {1, 0}, {0, 1}}),
                                         Box2<double>{1, 0, 0, 1}),
               InvalidInput);
}

TEST(Canonicalize, RemovesDegeneraciesAndOrders) {
  using K = ExactKernel;
  using FT = Rational;
  // Clockwise, repeated vertex, collinear vertex, a spike, starting anywhere.
  const Polygon<FT> p(
      ring<K>({{4, 4}, {4, 0}, {4, 0}, {2, 0}, {0, 0}, {0, 2}, {-3, 2}, {0, 2}, {0, 4}}),
      {ring<K>({{1, 1}, {2, 1}, {2, 2}, {1, 2}})});
  const auto c = canonicalize<K>(p);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].outer(), ring<K>({{0, 0}, {4, 0}, {4, 4}, {0, 4}}));
  EXPECT_EQ(c[0].holes(), std::vector<Ring<FT>>{ring<K>({{1, 1}, {1, 2}, {2, 2}, {2, 1}})});
  EXPECT_EQ(canonicalize<K>(c), c);  // idempotent
  // Pieces sorted; all-collinear rings dropped.
  const MultiPolygon<FT> mp = {Polygon<FT>(ring<K>({{5, 0}, {6, 0}, {5, 1}})),
                               Polygon<FT>(ring<K>({{0, 0}, {1, 0}, {2, 0}})),
                               Polygon<FT>(ring<K>({{0, 0}, {1, 0}, {0, 1}}))};
  const auto cm = canonicalize<K>(mp);
  ASSERT_EQ(cm.size(), 2u);
  EXPECT_EQ(cm[0].outer()[0], (Point2<FT>{0, 0}));
  EXPECT_EQ(cm[1].outer()[0], (Point2<FT>{5, 0}));
  EXPECT_EQ(area<K>(cm), Rational(1));
}

// The per-thread clipper keeps its buffers between calls on small polygons,
// and releases them after a big one (ALGORITHMS.md section 7): after
// clipping a 200,000-vertex comb (several MiB of working arrays) a thread
// holds less than 1 MiB more than before, in split and raw mode; inside a
// KeepWorkspace it keeps them.
TEST(PolygonClipMemory, KeepsLittleAfterTheCall) {
  Ring<std::int32_t> comb;
  const int teeth = 50000;
  for (int i = 0; i < teeth; ++i) {
    comb.push_back({4 * i, 0});
    comb.push_back({4 * i, 1000});
    comb.push_back({4 * i + 2, 1000});
    comb.push_back({4 * i + 2, 10});
  }
  comb.push_back({4 * teeth, 10});
  comb.push_back({4 * teeth, -10});
  std::reverse(comb.begin(), comb.end());  // clockwise as built: any orientation is accepted
  const Polygon<std::int32_t> p(comb, {});
  const Box2<std::int32_t> w{-5, 500, 4 * teeth + 5, 2000};  // cuts every tooth
  for (const auto mode : {PolygonClipMode::split, PolygonClipMode::raw}) {
    std::size_t kept = 0, kept_inside = 0;
    std::thread t([&] {
      const std::size_t before = clipkit_test::allocated_bytes();
      {
        PolygonClipOptions o;
        o.mode = mode;
        o.assume_simple = true;
        const auto r = clip_polygon<FixedKernel>(p, w, o);
        EXPECT_EQ(r.size(), mode == PolygonClipMode::split ? std::size_t(teeth) : 1u);
      }
      const std::size_t after = clipkit_test::allocated_bytes();
      kept = after > before ? after - before : 0;
      {
        KeepWorkspace keep;
        const auto r = clip_polygon<FixedKernel>(p, w);
        kept_inside = clipkit_test::allocated_bytes() - before;
      }
    });
    t.join();
    EXPECT_LE(kept, std::size_t(1) << 20) << to_string(mode);
    EXPECT_GT(kept_inside, std::size_t(4) << 20) << to_string(mode);
  }
}

}  // namespace
}  // namespace clipkit
