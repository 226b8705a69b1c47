// Depth sort / painter's algorithm (raster/painter.hpp): the seed's
// configurations (which test decides), swaps, the cyclic three sticks and
// interpenetrating triangles (splits), the coplanar tie rule, degenerate
// input and errors; images against the z-buffer and the exact
// nearest-surface oracle (testing/depth_oracle.hpp), pieces against the
// coverage of their triangles.
#include "clipkit/raster/painter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "clipkit/core/error.hpp"
#include "clipkit/core/polygon.hpp"
#include "clipkit/core/rational.hpp"
#include "clipkit/raster/fill.hpp"
#include "clipkit/raster/framebuffer.hpp"
#include "clipkit/raster/triangle.hpp"
#include "clipkit/testing/depth_oracle.hpp"

namespace {

using clipkit::ExactKernel;
using clipkit::FixedKernel;
using clipkit::InvalidInput;
using clipkit::LimitExceeded;
using clipkit::Rational;
using clipkit::Ring;
using clipkit::raster::DepthSortOptions;
using clipkit::raster::DepthSortStats;
using clipkit::raster::DrawOptions;
using clipkit::raster::Framebuffer;
using clipkit::raster::PainterPiece;
using clipkit::raster::Point3R;
using clipkit::raster::Rgba8;
using clipkit::raster::TieRule;
using clipkit::raster::Vertex;
namespace raster = clipkit::raster;
namespace ckt = clipkit::testing;

constexpr int kSize = 32;
constexpr Rgba8 kBackground{0, 0, 0, 0};

// Triangles with one flat colour each, vertices given in pixels.
struct Scene {
  int bits = 8;
  std::vector<Vertex> v;
  std::vector<std::uint32_t> idx;
  std::vector<Rgba8> colour;  // per triangle, as draw_triangles writes it

  std::uint32_t vertex(double x, double y, double z, const std::array<float, 4>& c) {
    Vertex p;
    p.x = static_cast<std::int32_t>(std::lround(std::ldexp(x, bits)));
    p.y = static_cast<std::int32_t>(std::lround(std::ldexp(y, bits)));
    p.z = static_cast<float>(z);
    p.attr = c;
    v.push_back(p);
    return static_cast<std::uint32_t>(v.size() - 1);
  }
  // Triangle (x, y, z) x 3 with colour number k.
  void tri(std::array<double, 3> a, std::array<double, 3> b, std::array<double, 3> c, int k) {
    const std::array<float, 4> col = colour_of(k);
    idx.push_back(vertex(a[0], a[1], a[2], col));
    idx.push_back(vertex(b[0], b[1], b[2], col));
    idx.push_back(vertex(c[0], c[1], c[2], col));
    colour.push_back(raster::fragment_color(col));
  }
  // Axis-aligned square [x0, x1] x [y0, y1] at depth z, two triangles.
  void square(double x0, double y0, double x1, double y1, double z, int k) {
    tri({x0, y0, z}, {x1, y0, z}, {x1, y1, z}, k);
    tri({x0, y0, z}, {x1, y1, z}, {x0, y1, z}, k);
  }
  static std::array<float, 4> colour_of(int k) {
    return {static_cast<float>((40 * k + 30) % 256) / 255.0f,
            static_cast<float>((90 * k + 200) % 256) / 255.0f,
            static_cast<float>((150 * k + 70) % 256) / 255.0f, 1.0f};
  }
  std::size_t triangles() const { return idx.size() / 3; }
  // The same triangles in reverse order.
  Scene reversed() const {
    Scene r = *this;
    r.idx.clear();
    r.colour.clear();
    for (std::size_t t = triangles(); t-- > 0;) {
      for (int k = 0; k < 3; ++k) r.idx.push_back(idx[3 * t + k]);
      r.colour.push_back(colour[t]);
    }
    return r;
  }
};

DrawOptions options_for(const Scene& s, TieRule tie = TieRule::bottom_left) {
  DrawOptions o;
  o.tie = tie;
  o.subpixel_bits = s.bits;
  o.interpolation = raster::Interpolation::screen;
  return o;
}

Framebuffer paint(const Scene& s, DepthSortStats* st = nullptr, TieRule tie = TieRule::bottom_left,
                  const DepthSortOptions& so = {}) {
  Framebuffer fb(kSize, kSize);
  raster::draw_painter(fb, s.v, s.idx, options_for(s, tie), st, so);
  return fb;
}

Framebuffer zbuffer(const Scene& s, TieRule tie = TieRule::bottom_left) {
  Framebuffer fb(kSize, kSize);
  raster::draw_triangles(fb, s.v, s.idx, options_for(s, tie));
  return fb;
}

// Pixels where the painter's colour is not the exactly nearest surface's
// (tied pixels: not one of the tied surfaces), as a count and a picture.
std::size_t oracle_mismatches(const Framebuffer& fb, const Scene& s, std::size_t* tied_count,
                              std::string* pic, TieRule tie = TieRule::bottom_left) {
  const ckt::NearestSurface ns = ckt::nearest_surface(s.v, s.idx, kSize, kSize, s.bits, tie);
  std::size_t bad = 0, tied = 0;
  for (int j = kSize - 1; j >= 0; --j) {
    for (int i = 0; i < kSize; ++i) {
      const std::size_t p = ns.at(i, j);
      bool ok;
      if (ns.tied[p]) {
        ++tied;
        ok = false;
        for (const auto t : ns.tied_with[p])
          ok = ok || fb.pixel(i, j) == s.colour[static_cast<std::size_t>(t)];
      } else {
        const Rgba8 want =
            ns.nearest[p] < 0 ? kBackground : s.colour[static_cast<std::size_t>(ns.nearest[p])];
        ok = fb.pixel(i, j) == want;
      }
      bad += ok ? 0 : 1;
      if (pic) *pic += ns.tied[p] ? (ok ? 't' : 'T') : (ok ? (ns.nearest[p] < 0 ? '.' : '#') : 'X');
    }
    if (pic) *pic += '\n';
  }
  if (tied_count) *tied_count = tied;
  return bad;
}

Ring<Rational> ring_of(const PainterPiece& p) {
  Ring<Rational> r;
  for (const Point3R& q : p.v) r.push_back({q[0], q[1]});
  return r;
}

Rational area2(const Ring<Rational>& r) {
  Rational a;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const auto& p = r[i];
    const auto& q = r[(i + 1) % r.size()];
    a += p.x * q.y - p.y * q.x;
  }
  return a;
}

// The pieces of each triangle cover exactly its pixels, each once, and their
// exact areas add up to its area.
void expect_pieces_tile(const Scene& s, const std::vector<PainterPiece>& pieces,
                        TieRule tie = TieRule::bottom_left) {
  raster::FillOptions fo;
  fo.tie = tie;
  raster::TriangleOptions to;
  to.tie = tie;
  to.subpixel_bits = s.bits;
  for (std::size_t t = 0; t < s.triangles(); ++t) {
    const Vertex& a = s.v[s.idx[3 * t]];
    const Vertex& b = s.v[s.idx[3 * t + 1]];
    const Vertex& c = s.v[s.idx[3 * t + 2]];
    const raster::CoverageMask want = raster::triangle_coverage<FixedKernel>(
        {a.x, a.y}, {b.x, b.y}, {c.x, c.y}, kSize, kSize, to);
    std::vector<int> count(want.size(), 0);
    Rational area;
    for (const PainterPiece& p : pieces) {
      if (p.source != t) continue;
      const std::vector<Ring<Rational>> rings{ring_of(p)};
      const raster::CoverageMask m = raster::coverage<ExactKernel>(rings, kSize, kSize, fo);
      for (std::size_t k = 0; k < m.size(); ++k) count[k] += m[k];
      area += abs(area2(rings[0]));
    }
    const Rational px = FixedKernel::to_rational(a.x, s.bits),
                   py = FixedKernel::to_rational(a.y, s.bits);
    const Rational qx = FixedKernel::to_rational(b.x, s.bits),
                   qy = FixedKernel::to_rational(b.y, s.bits);
    const Rational rx = FixedKernel::to_rational(c.x, s.bits),
                   ry = FixedKernel::to_rational(c.y, s.bits);
    const Rational tri_area = abs((qx - px) * (ry - py) - (qy - py) * (rx - px));
    EXPECT_EQ(area, tri_area) << "triangle " << t;
    std::size_t diff = 0;
    for (std::size_t k = 0; k < want.size(); ++k) diff += count[k] != want[k] ? 1 : 0;
    EXPECT_EQ(diff, 0u) << "triangle " << t << ": pixels covered a different number of times";
  }
}

// ---- the z-buffer comparison ----

// Two overlapping squares (two triangles each) at different depths, in both
// input orders: the painter's picture (colour and depth) is the z-buffer's.
TEST(RasterPainter, two_overlapping_squares_match_zbuffer_in_both_orders) {
  Scene s;
  s.square(4, 4, 20, 20, 0.25, 0);
  s.square(10, 9.5, 27, 26.5, 0.75, 1);
  for (const Scene& sc : {s, s.reversed()}) {
    DepthSortStats st;
    const Framebuffer p = paint(sc, &st);
    EXPECT_TRUE(p == zbuffer(sc));
    EXPECT_EQ(st.input, 4u);
    EXPECT_EQ(st.output, 4u);
    EXPECT_EQ(st.splits, 0u);
    std::size_t tied = 0;
    EXPECT_EQ(oracle_mismatches(p, sc, &tied, nullptr), 0u);
    EXPECT_EQ(tied, 0u);
  }
  // The near square is painted last, over the far one.
  const Framebuffer p = paint(s);
  EXPECT_EQ(p.pixel(15, 15), s.colour[0]);
  EXPECT_EQ(p.pixel(25, 25), s.colour[2]);
  EXPECT_EQ(p.pixel(5, 5), s.colour[0]);
  EXPECT_EQ(p.pixel(30, 2), kBackground);
  EXPECT_EQ(p.depth(15, 15), 0.25f);
  EXPECT_EQ(p.depth(25, 25), 0.75f);
}

// ---- the seed's tests, one deciding each time ----

struct OneComparison {
  DepthSortStats st;
  std::size_t mismatches = 0;
};

// The classic scan (no bins), so the counters show which test decided each
// pair, test 1 and 2 included.
OneComparison sort_two(const Scene& s) {
  OneComparison r;
  DepthSortOptions scan;
  scan.spatial_index = false;
  const Framebuffer fb = paint(s, &r.st, TieRule::bottom_left, scan);
  std::string pic;
  r.mismatches = oracle_mismatches(fb, s, nullptr, &pic);
  EXPECT_EQ(r.mismatches, 0u) << pic;
  return r;
}

std::array<std::size_t, 5> only(int test) {
  std::array<std::size_t, 5> a{};
  a[static_cast<std::size_t>(test - 1)] = 1;
  return a;
}

TEST(RasterPainter, z_extents_overlap_but_x_extents_disjoint_test1) {
  Scene s;
  s.tri({2, 2, 0.2}, {10, 4, 0.6}, {4, 20, 0.4}, 0);
  s.tri({14, 2, 0.3}, {22, 6, 0.7}, {16, 22, 0.5}, 1);
  const auto r = sort_two(s);
  EXPECT_EQ(r.st.comparisons, 1u);
  EXPECT_EQ(r.st.passed_by_test, only(1));
  EXPECT_EQ(r.st.swaps, 0u);
}

TEST(RasterPainter, z_extents_overlap_but_y_extents_disjoint_test2) {
  Scene s;
  s.tri({2, 2, 0.2}, {28, 4, 0.6}, {4, 10, 0.4}, 0);
  s.tri({2, 14, 0.3}, {26, 16, 0.7}, {16, 28, 0.5}, 1);
  const auto r = sort_two(s);
  EXPECT_EQ(r.st.comparisons, 1u);
  EXPECT_EQ(r.st.passed_by_test, only(2));
}

// P (farthest z 0.8) lies wholly behind Q's plane z = 0.1 + x / 80, so P can
// be painted first although the projections overlap.
TEST(RasterPainter, p_behind_q_plane_test3) {
  Scene s;
  s.tri({0, 0, 0.1}, {32, 0, 0.5}, {0, 32, 0.1}, 0);   // Q
  s.tri({2, 2, 0.3}, {12, 2, 0.8}, {2, 12, 0.45}, 1);  // P
  const auto r = sort_two(s);
  EXPECT_EQ(r.st.comparisons, 1u);
  EXPECT_EQ(r.st.passed_by_test, only(3));
  EXPECT_EQ(r.st.swaps, 0u);
}

// P (0.1 .. 0.9, tilted) straddles Q's plane z = 0.45, but Q is wholly in
// front of P's plane (0.5 .. 0.7 under Q).
TEST(RasterPainter, q_in_front_of_p_plane_test4) {
  Scene s;
  s.tri({0, 0, 0.1}, {32, 0, 0.9}, {0, 32, 0.1}, 0);      // P
  s.tri({16, 2, 0.45}, {24, 2, 0.45}, {16, 6, 0.45}, 1);  // Q
  const auto r = sort_two(s);
  EXPECT_EQ(r.st.comparisons, 1u);
  EXPECT_EQ(r.st.passed_by_test, only(4));
}

// Overlapping extents, planes crossing, but the projections are disjoint
// (x + y <= 30 and x + y >= 36).
TEST(RasterPainter, projections_disjoint_test5) {
  Scene s;
  s.tri({0, 0, 0.1}, {30, 0, 0.9}, {0, 30, 0.1}, 0);
  s.tri({32, 4, 0.2}, {32, 32, 0.2}, {4, 32, 0.3}, 1);
  const auto r = sort_two(s);
  EXPECT_EQ(r.st.comparisons, 1u);
  EXPECT_EQ(r.st.passed_by_test, only(5));
}

// Touching along an edge counts as disjoint: the two halves of a square
// share the diagonal, and no pixel goes to both.
TEST(RasterPainter, projections_touching_along_an_edge_are_disjoint) {
  Scene s;
  s.tri({4, 4, 0.2}, {28, 4, 0.8}, {28, 28, 0.3}, 0);
  s.tri({4, 4, 0.7}, {28, 28, 0.4}, {4, 28, 0.1}, 1);
  const auto r = sort_two(s);
  EXPECT_EQ(r.st.passed_by_test, only(5));
  EXPECT_EQ(r.st.splits, 0u);
}

// Q must be painted first (P is in front of Q's plane): all five tests
// fail, the reversed test passes, Q moves ahead of P and then passes test 3.
TEST(RasterPainter, reversed_test_moves_q_ahead) {
  Scene s;
  s.tri({0, 0, 0.1}, {32, 0, 0.9}, {0, 32, 0.1}, 0);      // P: farthest z 0.9
  s.tri({16, 2, 0.75}, {24, 2, 0.75}, {16, 6, 0.75}, 1);  // Q: behind P's plane there
  const auto r = sort_two(s);
  EXPECT_EQ(r.st.swaps, 1u);
  EXPECT_EQ(r.st.splits, 0u);
  EXPECT_EQ(r.st.comparisons, 2u);
  EXPECT_EQ(r.st.passed_by_test, only(3));
  // Q is behind P where they overlap: P's colour shows.
  EXPECT_EQ(paint(s).pixel(18, 3), s.colour[0]);
}

// ---- splits ----

// The classic three sticks: A over B, B over C, C over A. Each stick is a
// parallelogram (two coplanar triangles) whose depth varies along its length.
// No order of whole sticks is right: the sort must split.
Scene three_sticks(int bits) {
  Scene s;
  s.bits = bits;
  struct Stick {
    double x0, y0, x1, y1, z0, z1, nx, ny;
  };
  const Stick sticks[3] = {
      {6, 4.5, 18, 25.5, 0.2, 0.8, -1.75, 1},     // A: (8, 8) -> (16, 22)
      {4, 8, 28, 8, 0.55, 0.25, 0, 2},            // B: (8, 8) -> (24, 8)
      {26, 4.5, 14, 25.5, 0.55, 0.25, -1.75, -1}  // C: (24, 8) -> (16, 22)
  };
  int k = 0;
  for (const Stick& t : sticks) {
    const std::array<double, 3> a{t.x0 - t.nx, t.y0 - t.ny, t.z0},
        b{t.x0 + t.nx, t.y0 + t.ny, t.z0};
    const std::array<double, 3> c{t.x1 + t.nx, t.y1 + t.ny, t.z1},
        d{t.x1 - t.nx, t.y1 - t.ny, t.z1};
    s.tri(a, b, c, k);
    s.tri(a, c, d, k);
    ++k;
  }
  return s;
}

TEST(RasterPainter, three_sticks_cycle_is_split) {
  for (const int bits : {4, 8}) {
    for (const bool rev : {false, true}) {
      const Scene s = rev ? three_sticks(bits).reversed() : three_sticks(bits);
      DepthSortStats st;
      const std::vector<PainterPiece> pieces = raster::depth_sort(s.v, s.idx, s.bits, &st);
      EXPECT_GT(st.splits, 0u);
      EXPECT_EQ(st.output, pieces.size());
      EXPECT_EQ(st.output, 6 + st.splits);
      const Framebuffer fb = paint(s);
      std::string pic;
      std::size_t tied = 0;
      EXPECT_EQ(oracle_mismatches(fb, s, &tied, &pic), 0u) << pic;
      expect_pieces_tile(s, pieces);
      // The z-buffer agrees wherever the surfaces are apart.
      EXPECT_TRUE(fb.colors() == zbuffer(s).colors()) << pic;
    }
  }
}

// A cyclic overlap of three triangles (found by a random search, pinned):
// every pair can be ordered by a plane test, but the three orders form a
// cycle. The sort detects it (a marked triangle would move again) and splits
// one triangle by another's plane. No order of the whole triangles is right.
TEST(RasterPainter, cyclic_overlap_of_three_triangles_is_split_at_the_cycle) {
  Scene s;
  s.tri({2, 12, 0.6}, {5, 8, 0.7}, {30, 17, 0.4}, 0);
  s.tri({9, 4, 0.1}, {3, 7, 0.3}, {7, 26, 0.6}, 1);
  s.tri({0, 26, 0.3}, {28, 11, 0.6}, {15, 25, 0.7}, 2);
  DepthSortStats st;
  const std::vector<PainterPiece> pieces = raster::depth_sort(s.v, s.idx, s.bits, &st);
  EXPECT_EQ(st.cycles, 1u);
  EXPECT_EQ(st.splits, 1u);
  EXPECT_EQ(pieces.size(), 4u);
  const Framebuffer fb = paint(s);
  std::string pic;
  EXPECT_EQ(oracle_mismatches(fb, s, nullptr, &pic), 0u) << pic;
  expect_pieces_tile(s, pieces);
  // Every order of the whole triangles (no depth test) is wrong somewhere.
  std::array<std::uint32_t, 3> perm{0, 1, 2};
  do {
    Scene o = s;
    o.idx.clear();
    for (const std::uint32_t t : perm)
      for (std::uint32_t k = 0; k < 3; ++k) o.idx.push_back(s.idx[3 * t + k]);
    DrawOptions opt = options_for(s);
    opt.depth_test = false;
    Framebuffer w(kSize, kSize);
    raster::draw_triangles(w, o.v, o.idx, opt);
    EXPECT_GT(oracle_mismatches(w, s, nullptr, nullptr), 0u) << perm[0] << perm[1] << perm[2];
  } while (std::next_permutation(perm.begin(), perm.end()));
}

// Two triangles that pass through each other along x = 16 (no pixel centre
// on it): each is nearer on one side. Splitting is the only way.
TEST(RasterPainter, interpenetrating_triangles_are_split) {
  Scene s;
  s.tri({2, 4, 0.2}, {30, 4, 0.8}, {16, 28, 0.5}, 0);
  s.tri({2, 24, 0.8}, {30, 24, 0.2}, {16, 2, 0.5}, 1);
  for (const Scene& sc : {s, s.reversed()}) {
    DepthSortStats st;
    const std::vector<PainterPiece> pieces = raster::depth_sort(sc.v, sc.idx, sc.bits, &st);
    EXPECT_GE(st.splits, 1u);
    EXPECT_EQ(st.cycles, 0u);
    const Framebuffer fb = paint(sc);
    std::string pic;
    EXPECT_EQ(oracle_mismatches(fb, sc, nullptr, &pic), 0u) << pic;
    expect_pieces_tile(sc, pieces);
    // Left of x = 16 triangle 0 is nearer, right of it triangle 1.
    EXPECT_EQ(fb.pixel(12, 14), s.colour[0]);
    EXPECT_EQ(fb.pixel(20, 14), s.colour[1]);
    // Every piece lies on one side of the other triangle's plane, so a
    // piece of a split triangle is never split again here.
    for (const PainterPiece& p : pieces) EXPECT_TRUE(p.v.size() >= 3u);
  }
}

// ---- the spatial index and the limits ----

// Random triangles in the 32 x 32 window: `count` of them, sides up to
// `size` pixels (large ones interpenetrate and force splits and cycles).
Scene random_scene(std::uint64_t seed, int count, double size) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0, kSize), off(-size / 2, size / 2), depth(0.05, 0.95),
      dz(-0.3, 0.3);
  Scene s;
  for (int k = 0; k < count; ++k) {
    const double cx = pos(rng), cy = pos(rng), z = depth(rng);
    std::array<std::array<double, 3>, 3> t;
    for (auto& q : t)
      q = {std::clamp(cx + off(rng), 0.0, double(kSize)),
           std::clamp(cy + off(rng), 0.0, double(kSize)), std::clamp(z + dz(rng), 0.0, 1.0)};
    s.tri(t[0], t[1], t[2], k);
  }
  return s;
}

// The bins only skip pairs that tests 1 and 2 decide: the pieces (sources,
// exact vertices, order), swaps, splits and cycles are the full scan's, the
// pairs decided by tests 3 .. 5 are the same, and the comparisons saved are
// exactly the test 1 and 2 decisions saved.
TEST(RasterPainter, spatial_index_gives_the_full_scans_pieces) {
  std::size_t saved = 0, splits = 0;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    const int count = seed % 3 == 0 ? 12 : 120;
    const double size = seed % 3 == 0 ? 30 : (seed % 3 == 1 ? 3 : 8);
    Scene s = random_scene(seed, count, size);
    DepthSortOptions scan;
    scan.spatial_index = false;
    DepthSortStats a, b;
    const std::vector<PainterPiece> pa = raster::depth_sort(s.v, s.idx, s.bits, &a);
    const std::vector<PainterPiece> pb = raster::depth_sort(s.v, s.idx, s.bits, &b, scan);
    ASSERT_EQ(pa.size(), pb.size()) << "seed " << seed;
    for (std::size_t k = 0; k < pa.size(); ++k) {
      EXPECT_EQ(pa[k].source, pb[k].source) << "seed " << seed << " piece " << k;
      EXPECT_EQ(pa[k].whole, pb[k].whole);
      EXPECT_TRUE(pa[k].v == pb[k].v) << "seed " << seed << " piece " << k;
    }
    EXPECT_EQ(a.swaps, b.swaps);
    EXPECT_EQ(a.splits, b.splits);
    EXPECT_EQ(a.cycles, b.cycles);
    for (std::size_t t = 2; t < 5; ++t) EXPECT_EQ(a.passed_by_test[t], b.passed_by_test[t]);
    const std::size_t by12a = a.passed_by_test[0] + a.passed_by_test[1];
    const std::size_t by12b = b.passed_by_test[0] + b.passed_by_test[1];
    ASSERT_LE(a.comparisons, b.comparisons);
    EXPECT_EQ(b.comparisons - a.comparisons, by12b - by12a) << "seed " << seed;
    saved += b.comparisons - a.comparisons;
    splits += a.splits;
    if (count == 12) {
      std::string pic;
      EXPECT_EQ(oracle_mismatches(paint(s), s, nullptr, &pic), 0u) << "seed " << seed << pic;
    }
  }
  EXPECT_GT(saved, 0u);   // the bins did skip pairs
  EXPECT_GT(splits, 0u);  // and the scenes were not trivial
}

// A soup of large triangles needs many pieces: past the limit the sort
// stops with LimitExceeded (a kind of InvalidInput) naming the limit, and
// draw_painter draws nothing.
TEST(RasterPainter, piece_and_comparison_limits_are_errors_naming_the_limit) {
  const Scene s = random_scene(3, 30, 30);
  DepthSortStats full;
  raster::depth_sort(s.v, s.idx, s.bits, &full);
  ASSERT_GT(full.output, 60u);
  ASSERT_GT(full.comparisons, 200u);
  const Framebuffer blank(kSize, kSize);
  auto expect_limit = [&](const DepthSortOptions& o, const std::string& needle) {
    Framebuffer fb(kSize, kSize);
    try {
      raster::draw_painter(fb, s.v, s.idx, options_for(s), nullptr, o);
      ADD_FAILURE() << "no exception for " << needle;
    } catch (const LimitExceeded& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("draw_painter"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fb == blank);
  };
  DepthSortOptions pieces;
  pieces.max_pieces = 60;
  expect_limit(pieces, "more than 60 pieces (DepthSortOptions::max_pieces");
  DepthSortOptions comparisons;
  comparisons.max_comparisons = 200;
  expect_limit(comparisons, "more than 200 comparisons (DepthSortOptions::max_comparisons");
  // At the exact need, both pass.
  DepthSortOptions exact;
  exact.max_pieces = full.output;
  exact.max_comparisons = full.comparisons;
  DepthSortStats st;
  EXPECT_EQ(raster::depth_sort(s.v, s.idx, s.bits, &st, exact).size(), full.output);
  EXPECT_EQ(st.comparisons, full.comparisons);
  exact.max_pieces = full.output - 1;
  EXPECT_THROW(raster::depth_sort(s.v, s.idx, s.bits, &st, exact), LimitExceeded);
  exact.max_pieces = full.output;
  exact.max_comparisons = full.comparisons - 1;
  EXPECT_THROW(raster::depth_sort(s.v, s.idx, s.bits, &st, exact), LimitExceeded);
}

// ---- ties, degenerate input, errors ----

// Two overlapping triangles in one plane: the lower index wins (painted
// last), in either input order, as the first drawn wins a tie under GL_LESS.
TEST(RasterPainter, coplanar_overlap_lower_index_wins_like_gl_less) {
  Scene s;
  s.tri({2, 2, 0.25}, {30, 2, 0.25}, {2, 30, 0.25}, 0);
  s.tri({6, 6, 0.25}, {30, 6, 0.25}, {30, 30, 0.25}, 1);
  for (const Scene& sc : {s, s.reversed()}) {
    const Framebuffer fb = paint(sc);
    EXPECT_TRUE(fb == zbuffer(sc));
    std::size_t tied = 0;
    EXPECT_EQ(oracle_mismatches(fb, sc, &tied, nullptr), 0u);
    EXPECT_GT(tied, 0u);
    const ckt::NearestSurface ns =
        ckt::nearest_surface(sc.v, sc.idx, kSize, kSize, sc.bits, TieRule::bottom_left);
    for (std::size_t p = 0; p < ns.tied.size(); ++p) {
      if (ns.tied[p]) {
        EXPECT_EQ(fb.colors()[p], sc.colour[static_cast<std::size_t>(ns.nearest[p])]);
      }
    }
  }
}

TEST(RasterPainter, degenerate_triangles_are_dropped) {
  Scene s;
  s.tri({2, 2, 0.5}, {10, 10, 0.5}, {20, 20, 0.2}, 0);  // collinear
  s.tri({5, 5, 0.5}, {5, 5, 0.1}, {9, 2, 0.3}, 1);      // repeated position
  s.tri({4, 4, 0.5}, {20, 4, 0.5}, {4, 20, 0.5}, 2);
  DepthSortStats st;
  const std::vector<PainterPiece> pieces = raster::depth_sort(s.v, s.idx, s.bits, &st);
  EXPECT_EQ(st.input, 3u);
  EXPECT_EQ(st.dropped_degenerate, 2u);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].source, 2u);
  EXPECT_TRUE(pieces[0].whole);
  EXPECT_TRUE(paint(s) == zbuffer(s));
}

TEST(RasterPainter, empty_input_draws_nothing) {
  Scene s;
  DepthSortStats st;
  EXPECT_TRUE(raster::depth_sort(s.v, s.idx, 8, &st).empty());
  EXPECT_EQ(st.output, 0u);
  EXPECT_TRUE(paint(s) == Framebuffer(kSize, kSize));
}

TEST(RasterPainter, bad_input_throws_and_draws_nothing) {
  Scene s;
  s.square(4, 4, 20, 20, 0.25, 0);
  const Framebuffer blank(kSize, kSize);
  auto expect_rejected = [&](const Scene& bad, const std::string& needle) {
    Framebuffer fb(kSize, kSize);
    try {
      raster::draw_painter(fb, bad.v, bad.idx, options_for(bad));
      ADD_FAILURE() << "no exception for " << needle;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fb == blank);
  };
  Scene bad_index = s;
  bad_index.idx[4] = 99;
  expect_rejected(bad_index, "index 4 = 99");
  Scene bad_count = s;
  bad_count.idx.pop_back();
  expect_rejected(bad_count, "multiple of 3");
  Scene bad_z = s;
  bad_z.v[2].z = 1.5f;
  expect_rejected(bad_z, "vertex 2");
  Scene nan_z = s;
  nan_z.v[1].z = std::numeric_limits<float>::quiet_NaN();
  expect_rejected(nan_z, "vertex 1");
  Scene bad_colour = s;
  bad_colour.v[3].attr[1] = 2.0f;
  expect_rejected(bad_colour, "vertex 3 green");
  Scene bad_x = s;
  bad_x.v[0].x = std::numeric_limits<std::int32_t>::min();
  expect_rejected(bad_x, "vertex 0");
  // depth_sort itself, and the pieces given to draw_depth_sorted.
  EXPECT_THROW(raster::depth_sort(bad_index.v, bad_index.idx, 8), InvalidInput);
  EXPECT_THROW(raster::depth_sort(s.v, s.idx, 25), InvalidInput);
  std::vector<PainterPiece> pieces = raster::depth_sort(s.v, s.idx, s.bits);
  pieces.back().source = 7;
  Framebuffer fb(kSize, kSize);
  EXPECT_THROW(raster::draw_depth_sorted(fb, s.v, s.idx, pieces, options_for(s)), InvalidInput);
  EXPECT_TRUE(fb == blank);
}

// The colour of a shaded (not flat) triangle is draw_triangles', pixel for
// pixel, also in the pieces of a split triangle and with perspective; so is
// the stored depth, in the float and a fixed-point depth format.
TEST(RasterPainter, split_pieces_keep_the_triangle_colours) {
  Scene s;
  s.tri({2, 4, 0.2}, {30, 4, 0.8}, {16, 28, 0.5}, 0);
  s.tri({2, 24, 0.8}, {30, 24, 0.2}, {16, 2, 0.5}, 1);
  const float cols[6][4] = {{1, 0, 0, 1}, {0, 1, 0, 1},    {0, 0, 1, 1},
                            {1, 1, 0, 1}, {0, 1, 1, 0.5f}, {1, 0, 1, 1}};
  for (std::size_t k = 0; k < 6; ++k)
    for (int c = 0; c < 4; ++c) s.v[k].attr[static_cast<std::size_t>(c)] = cols[k][c];
  s.v[1].w = 2.0f;
  s.v[4].w = 0.5f;
  for (const auto format : {raster::DepthFormat::float32, raster::DepthFormat::fixed24}) {
    for (const auto interp : {raster::Interpolation::screen, raster::Interpolation::perspective}) {
      DrawOptions o = options_for(s);
      o.interpolation = interp;
      DepthSortStats st;
      Framebuffer painter(kSize, kSize, format);
      raster::draw_painter(painter, s.v, s.idx, o, &st);
      EXPECT_GE(st.splits, 1u);
      // Each triangle alone, drawn by draw_triangles, gives the colour at its
      // visible pixels.
      const ckt::NearestSurface ns =
          ckt::nearest_surface(s.v, s.idx, kSize, kSize, s.bits, TieRule::bottom_left);
      Framebuffer single[2] = {Framebuffer(kSize, kSize, format),
                               Framebuffer(kSize, kSize, format)};
      for (std::size_t t = 0; t < 2; ++t)
        raster::draw_triangles(single[t], s.v, std::span(s.idx).subspan(3 * t, 3), o);
      std::size_t checked = 0;
      for (int j = 0; j < kSize; ++j)
        for (int i = 0; i < kSize; ++i) {
          const std::size_t p = ns.at(i, j);
          if (ns.nearest[p] < 0 || ns.tied[p]) continue;
          const auto t = static_cast<std::size_t>(ns.nearest[p]);
          EXPECT_EQ(painter.pixel(i, j), single[t].pixel(i, j)) << i << ", " << j;
          EXPECT_EQ(painter.depth_value(i, j), single[t].depth_value(i, j)) << i << ", " << j;
          ++checked;
        }
      EXPECT_GT(checked, 300u);
    }
  }
}

// The painter writes through the logic op: XOR twice over the same scene
// restores the framebuffer (every covered pixel of a piece written once).
TEST(RasterPainter, writes_go_through_the_logic_op) {
  const Scene s = three_sticks(8);
  Framebuffer fb(kSize, kSize);
  fb.clear(Rgba8{10, 20, 30, 40});
  fb.set_logic_op(raster::LogicOp::xor_);
  DrawOptions o = options_for(s);
  o.depth_write = false;
  raster::draw_painter(fb, s.v, s.idx, o);
  raster::draw_painter(fb, s.v, s.idx, o);
  Framebuffer want(kSize, kSize);
  want.clear(Rgba8{10, 20, 30, 40});
  EXPECT_TRUE(fb.colors() == want.colors());
  EXPECT_TRUE(fb.depths() == want.depths());
}

// ---- convex polygons with exact coordinates ----

Point3R pt(const Rational& x, const Rational& y, const Rational& z) {
  return {x, y, z};
}

// Exact depth of the plane of piece p at (x, y).
Rational plane_depth(const PainterPiece& p, const Rational& x, const Rational& y) {
  // Three vertices not collinear in (x, y).
  const Point3R& a = p.v[0];
  for (std::size_t i = 1; i < p.v.size(); ++i)
    for (std::size_t k = i + 1; k < p.v.size(); ++k) {
      const Point3R &b = p.v[i], &c = p.v[k];
      const Rational d = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      if (sgn(d) == 0) continue;
      const Rational l1 = ((b[0] - x) * (c[1] - y) - (b[1] - y) * (c[0] - x)) / d;
      const Rational l2 = ((c[0] - x) * (a[1] - y) - (c[1] - y) * (a[0] - x)) / d;
      const Rational l3 = 1 - l1 - l2;
      return l1 * a[2] + l2 * b[2] + l3 * c[2];
    }
  ADD_FAILURE() << "degenerate piece";
  return 0;
}

// Pixels where the last piece painted is not (one of) the nearest there.
std::size_t order_violations(const std::vector<PainterPiece>& pieces) {
  const std::size_t npix = std::size_t{kSize} * kSize;
  std::vector<std::vector<std::size_t>> at(npix);
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const std::vector<Ring<Rational>> rings{ring_of(pieces[k])};
    const raster::CoverageMask m = raster::coverage<ExactKernel>(rings, kSize, kSize);
    for (std::size_t p = 0; p < npix; ++p)
      if (m[p]) at[p].push_back(k);
  }
  std::size_t bad = 0;
  for (std::size_t p = 0; p < npix; ++p) {
    if (at[p].empty()) continue;
    const Rational x = Rational(static_cast<long>(p % kSize)) + Rational(1, 2);
    const Rational y = Rational(static_cast<long>(p / kSize)) + Rational(1, 2);
    const Rational last = plane_depth(pieces[at[p].back()], x, y);
    for (const std::size_t k : at[p])
      if (plane_depth(pieces[k], x, y) < last) ++bad;
  }
  return bad;
}

// The three sticks again, as exact quads.
TEST(RasterPainter, polygons_three_sticks_cycle_is_split) {
  auto q = [](long n, long d = 1) { return clipkit::ratio(n, d); };
  std::vector<std::vector<Point3R>> polys = {
      {pt(q(31, 4), q(7, 2), q(1, 5)), pt(q(17, 4), q(11, 2), q(1, 5)),
       pt(q(65, 4), q(53, 2), q(4, 5)), pt(q(79, 4), q(49, 2), q(4, 5))},
      {pt(q(4), q(6), q(11, 20)), pt(q(28), q(6), q(1, 4)), pt(q(28), q(10), q(1, 4)),
       pt(q(4), q(10), q(11, 20))},
      {pt(q(111, 4), q(11, 2), q(11, 20)), pt(q(97, 4), q(7, 2), q(11, 20)),
       pt(q(49, 4), q(49, 2), q(1, 4)), pt(q(63, 4), q(53, 2), q(1, 4))},
  };
  DepthSortStats st;
  const std::vector<PainterPiece> pieces = raster::depth_sort_polygons(polys, &st);
  EXPECT_EQ(st.input, 3u);
  EXPECT_GT(st.splits, 0u);
  EXPECT_EQ(pieces.size(), 3 + st.splits);
  EXPECT_EQ(order_violations(pieces), 0u);
  // Without the splits (whole polygons, any order) some pixel is wrong.
  std::vector<PainterPiece> whole;
  for (std::size_t k = 0; k < polys.size(); ++k)
    whole.push_back({polys[k], static_cast<std::uint32_t>(k), true});
  EXPECT_GT(order_violations(whole), 0u);
  // Every piece is in its polygon's plane.
  for (const PainterPiece& p : pieces)
    for (const Point3R& v : p.v)
      EXPECT_EQ(plane_depth(PainterPiece{polys[p.source], p.source, true}, v[0], v[1]), v[2]);
}

TEST(RasterPainter, polygons_are_validated) {
  auto q = [](long n) { return Rational(n); };
  const std::vector<Point3R> square = {pt(q(0), q(0), q(0)), pt(q(4), q(0), q(0)),
                                       pt(q(4), q(4), q(0)), pt(q(0), q(4), q(0))};
  std::vector<std::vector<Point3R>> polys = {square};
  polys[0][2][2] = 1;  // lifted corner
  EXPECT_THROW(raster::depth_sort_polygons(polys), InvalidInput);
  polys = {{pt(q(0), q(0), q(0)), pt(q(4), q(0), q(0)), pt(q(1), q(1), q(0)),
            pt(q(0), q(4), q(0))}};  // reflex
  EXPECT_THROW(raster::depth_sort_polygons(polys), InvalidInput);
  polys = {{pt(q(0), q(0), q(0)), pt(q(4), q(0), q(0)), pt(q(4), q(4), q(0)), pt(q(0), q(0), q(0)),
            pt(q(4), q(0), q(0)), pt(q(4), q(4), q(0))}};  // twice round
  EXPECT_THROW(raster::depth_sort_polygons(polys), InvalidInput);
  // Repeated vertices are dropped; a vertical polygon is degenerate.
  polys = {{pt(q(0), q(0), q(0)), pt(q(0), q(0), q(0)), pt(q(4), q(0), q(0)), pt(q(4), q(4), q(0)),
            pt(q(0), q(0), q(0))},
           {pt(q(1), q(1), q(0)), pt(q(2), q(2), q(0)), pt(q(2), q(2), q(1))}};
  DepthSortStats st;
  const auto pieces = raster::depth_sort_polygons(polys, &st);
  EXPECT_EQ(st.dropped_degenerate, 1u);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].v.size(), 3u);
}

}  // namespace
