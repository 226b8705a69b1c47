// Triangle rasterization (raster/triangle.hpp): tie-rule pictures, kernel,
// traversal and arithmetic agreement, watertight meshes and fans, clipping,
// degeneracies, attribute interpolation and the depth test.
#include "clipkit/raster/triangle.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "clipkit/core/error.hpp"
#include "clipkit/core/rational.hpp"
#include "clipkit/oracle/raster_oracle.hpp"
#include "clipkit/raster/fill.hpp"
#include "clipkit/testing/hull.hpp"

namespace {

using clipkit::ExactKernel;
using clipkit::FixedKernel;
using clipkit::FloatKernel;
using clipkit::InvalidInput;
using clipkit::Point2;
using clipkit::Rational;
using clipkit::Ring;
using clipkit::raster::CoverageMask;
using clipkit::raster::EdgeArithmetic;
using clipkit::raster::FillRule;
using clipkit::raster::FixedPath;
using clipkit::raster::Span;
using clipkit::raster::TieRule;
using clipkit::raster::Traversal;
using clipkit::raster::TriangleOptions;
namespace raster = clipkit::raster;

using P32 = Point2<std::int32_t>;
using PD = Point2<double>;
using PQ = Point2<Rational>;
using i64 = std::int64_t;
using i128 = clipkit::int128;

constexpr TieRule kTies[] = {TieRule::bottom_left, TieRule::top_left};

// Rows top-down, '#' covered.
std::string picture(const CoverageMask& m, int w, int h) {
  std::string s;
  for (int j = h - 1; j >= 0; --j) {
    for (int i = 0; i < w; ++i) s += m[static_cast<std::size_t>(j * w + i)] ? '#' : '.';
    s += '\n';
  }
  return s;
}

std::int32_t to_fixed(double px, int bits) {
  const double v = std::ldexp(px, bits);
  EXPECT_EQ(v, std::floor(v)) << px << " is not on the 2^-" << bits << " grid";
  return static_cast<std::int32_t>(v);
}
PD to_pixels(P32 p, int bits) {
  return {std::ldexp(double(p.x), -bits), std::ldexp(double(p.y), -bits)};
}
PQ to_rational(P32 p, int bits) {
  return {FixedKernel::to_rational(p.x, bits), FixedKernel::to_rational(p.y, bits)};
}

TriangleOptions opts(TieRule tie, int bits = 8) {
  TriangleOptions o;
  o.tie = tie;
  o.subpixel_bits = bits;
  return o;
}

// Coverage of a triangle given in pixel units, in kernel K (fixed: 2^-bits grid).
template <class K>
CoverageMask cover_px(PD a, PD b, PD c, int w, int h, TieRule tie, int bits = 8) {
  if constexpr (std::is_same_v<K, FixedKernel>) {
    return raster::triangle_coverage<FixedKernel>(
        {to_fixed(a.x, bits), to_fixed(a.y, bits)}, {to_fixed(b.x, bits), to_fixed(b.y, bits)},
        {to_fixed(c.x, bits), to_fixed(c.y, bits)}, w, h, opts(tie, bits));
  } else if constexpr (std::is_same_v<K, FloatKernel>) {
    return raster::triangle_coverage<FloatKernel>(a, b, c, w, h, opts(tie));
  } else {
    auto q = [](PD p) {
      return PQ{clipkit::rational_from_double(p.x), clipkit::rational_from_double(p.y)};
    };
    return raster::triangle_coverage<ExactKernel>(q(a), q(b), q(c), w, h, opts(tie));
  }
}

// The definition, by brute force in int128 doubled units (sample (2i + 1)
// 2^bits, vertex 2v): is s' = s + (eps, sigma eps^2) strictly left of p -> q?
bool left_of_edge(P32 p, P32 q, int i, int j, TieRule tie, int bits) {
  const i128 X = i128(2 * i64(i) + 1) << bits, Y = i128(2 * i64(j) + 1) << bits;
  const i128 dx = i128(q.x) - p.x, dy = i128(q.y) - p.y;
  const i128 v = dx * (Y - 2 * i128(p.y)) - dy * (X - 2 * i128(p.x));
  if (v != 0) return v > 0;
  // v(s') = v(s) + eps * d/dx + sigma eps^2 * d/dy, gradient (-dy, dx).
  if (dy != 0) return -dy > 0;
  return (tie == TieRule::bottom_left ? dx : -dx) > 0;
}

// s' strictly inside triangle abc (either orientation; zero area: never).
bool reference_covered(P32 a, P32 b, P32 c, int i, int j, TieRule tie, int bits) {
  const i128 o = (i128(b.x) - a.x) * (i128(c.y) - a.y) - (i128(b.y) - a.y) * (i128(c.x) - a.x);
  if (o == 0) return false;
  if (o < 0) std::swap(b, c);
  return left_of_edge(a, b, i, j, tie, bits) && left_of_edge(b, c, i, j, tie, bits) &&
         left_of_edge(c, a, i, j, tie, bits);
}

CoverageMask reference_coverage(P32 a, P32 b, P32 c, int w, int h, TieRule tie, int bits) {
  CoverageMask m(static_cast<std::size_t>(w * h), 0);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      m[static_cast<std::size_t>(j * w + i)] = reference_covered(a, b, c, i, j, tie, bits) ? 1 : 0;
  return m;
}

CoverageMask polygon_coverage_fixed(const std::vector<P32>& ring, int w, int h, TieRule tie,
                                    int bits) {
  const std::vector<Ring<std::int32_t>> rings{ring};
  raster::FillOptions fo;
  fo.fill = FillRule::nonzero;
  fo.tie = tie;
  fo.subpixel_bits = bits;
  return raster::coverage<FixedKernel>(rings, w, h, fo);
}

// ---------------------------------------------------------------------------
// Hand pictures pinning the tie rule.
// ---------------------------------------------------------------------------

// Legs on the sample row y = 1/2 and column x = 1/2, hypotenuse x + y = 5
// through the samples with i + j = 4. Bottom-left: left and bottom edges are
// included, the hypotenuse (a right edge) is not; the corner sample (0, 0)
// lies on two included edges. Top-left: the bottom edge goes too.
template <class K>
void expect_legs_picture() {
  const PD a{0.5, 0.5}, b{4.5, 0.5}, c{0.5, 4.5};
  const std::string bl =
      "......\n"
      "......\n"
      "#.....\n"
      "##....\n"
      "###...\n"
      "####..\n";
  const std::string tl =
      "......\n"
      "......\n"
      "#.....\n"
      "##....\n"
      "###...\n"
      "......\n";
  EXPECT_EQ(picture(cover_px<K>(a, b, c, 6, 6, TieRule::bottom_left), 6, 6), bl);
  EXPECT_EQ(picture(cover_px<K>(a, c, b, 6, 6, TieRule::bottom_left), 6, 6), bl);  // clockwise
  EXPECT_EQ(picture(cover_px<K>(a, b, c, 6, 6, TieRule::top_left), 6, 6), tl);
  EXPECT_EQ(picture(cover_px<K>(c, b, a, 6, 6, TieRule::top_left), 6, 6), tl);
}

// A top edge y = 9/2, a left edge x = 1/2 and the diagonal y = x through the
// samples (i, i). The diagonal is a right edge; the top edge is included by
// top-left only, so the corner sample (0, 4) is covered only there.
template <class K>
void expect_top_picture() {
  const PD a{0.5, 0.5}, b{4.5, 4.5}, c{0.5, 4.5};
  const std::string bl =
      "......\n"
      "......\n"
      "###...\n"
      "##....\n"
      "#.....\n"
      "......\n";
  const std::string tl =
      "......\n"
      "####..\n"
      "###...\n"
      "##....\n"
      "#.....\n"
      "......\n";
  EXPECT_EQ(picture(cover_px<K>(a, b, c, 6, 6, TieRule::bottom_left), 6, 6), bl);
  EXPECT_EQ(picture(cover_px<K>(b, a, c, 6, 6, TieRule::bottom_left), 6, 6), bl);
  EXPECT_EQ(picture(cover_px<K>(a, b, c, 6, 6, TieRule::top_left), 6, 6), tl);
  EXPECT_EQ(picture(cover_px<K>(c, a, b, 6, 6, TieRule::top_left), 6, 6), tl);
}

TEST(RasterTriangle, TieRuleLegsPictureAllKernels) {
  expect_legs_picture<FixedKernel>();
  expect_legs_picture<FloatKernel>();
  expect_legs_picture<ExactKernel>();
}

TEST(RasterTriangle, TieRuleTopEdgePictureAllKernels) {
  expect_top_picture<FixedKernel>();
  expect_top_picture<FloatKernel>();
  expect_top_picture<ExactKernel>();
}

TEST(RasterTriangle, TieRuleWithOneAndZeroSubpixelBits) {
  // B = 1: the same picture with half-pixel units.
  const std::string bl =
      "......\n"
      "......\n"
      "#.....\n"
      "##....\n"
      "###...\n"
      "####..\n";
  EXPECT_EQ(picture(cover_px<FixedKernel>({0.5, 0.5}, {4.5, 0.5}, {0.5, 4.5}, 6, 6,
                                          TieRule::bottom_left, 1),
                    6, 6),
            bl);
  // B = 0: integer vertices; the diagonal y = x runs through samples (i, i).
  // (0,0)-(4,4)-(0,4): the diagonal is a right edge: samples on it are out.
  const std::string diag =
      "......\n"
      "......\n"
      "###...\n"
      "##....\n"
      "#.....\n"
      "......\n";
  for (TieRule t : kTies)
    EXPECT_EQ(picture(cover_px<FixedKernel>({0, 0}, {4, 4}, {0, 4}, 6, 6, t, 0), 6, 6), diag);
  // (0,0)-(4,0)-(4,4): the diagonal is a left edge now: samples on it are in.
  const std::string diag2 =
      "......\n"
      "......\n"
      "...#..\n"
      "..##..\n"
      ".###..\n"
      "####..\n";
  for (TieRule t : kTies)
    EXPECT_EQ(picture(cover_px<FixedKernel>({0, 0}, {4, 0}, {4, 4}, 6, 6, t, 0), 6, 6), diag2);
}

TEST(RasterTriangle, SharedEdgeSplitsPixelsBetweenTheTwoTriangles) {
  // The square [1/2, 9/2]^2 split along either diagonal (both through samples).
  const PD p00{0.5, 0.5}, p10{4.5, 0.5}, p11{4.5, 4.5}, p01{0.5, 4.5};
  const PD tris[2][2][3] = {{{p00, p10, p11}, {p00, p11, p01}}, {{p00, p10, p01}, {p10, p11, p01}}};
  for (TieRule tie : kTies) {
    const std::string square = tie == TieRule::bottom_left ? "......\n"
                                                             "......\n"
                                                             "####..\n"
                                                             "####..\n"
                                                             "####..\n"
                                                             "####..\n"
                                                           : "......\n"
                                                             "####..\n"
                                                             "####..\n"
                                                             "####..\n"
                                                             "####..\n"
                                                             "......\n";
    for (const auto& split : tris) {
      const CoverageMask m1 =
          cover_px<FixedKernel>(split[0][0], split[0][1], split[0][2], 6, 6, tie);
      const CoverageMask m2 =
          cover_px<FixedKernel>(split[1][0], split[1][1], split[1][2], 6, 6, tie);
      CoverageMask uni(36, 0);
      for (std::size_t k = 0; k < 36; ++k) {
        EXPECT_FALSE(m1[k] && m2[k]) << "pixel " << k << " covered twice";
        uni[k] = m1[k] | m2[k];
      }
      EXPECT_EQ(picture(uni, 6, 6), square);
      EXPECT_EQ(uni, polygon_coverage_fixed({{128, 128}, {1152, 128}, {1152, 1152}, {128, 1152}}, 6,
                                            6, tie, 8));
    }
  }
}

TEST(RasterTriangle, FanAroundAPixelCentreCoversItOnce) {
  // Eight triangles around c = (5.5, 5.5), spokes along the axes and diagonals.
  const PD c{5.5, 5.5};
  const PD ring[8] = {{9.5, 5.5}, {9.5, 9.5}, {5.5, 9.5}, {1.5, 9.5},
                      {1.5, 5.5}, {1.5, 1.5}, {5.5, 1.5}, {9.5, 1.5}};
  for (TieRule tie : kTies) {
    std::vector<int> count(144, 0);
    int owner = -1;
    for (int k = 0; k < 8; ++k) {
      const CoverageMask m = cover_px<FixedKernel>(c, ring[k], ring[(k + 1) % 8], 12, 12, tie);
      for (std::size_t p = 0; p < 144; ++p) count[p] += m[p];
      if (m[5 * 12 + 5]) owner = k;
    }
    EXPECT_EQ(count[5 * 12 + 5], 1);
    // s' leaves c along (1, +eps) or (1, -eps): the triangle just above or below the +x spoke.
    EXPECT_EQ(owner, tie == TieRule::bottom_left ? 0 : 7);
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i) {
        const bool in_x = i >= 1 && i <= 8;
        const bool in_y = tie == TieRule::bottom_left ? (j >= 1 && j <= 8) : (j >= 2 && j <= 9);
        EXPECT_EQ(count[static_cast<std::size_t>(j * 12 + i)], in_x && in_y ? 1 : 0)
            << "pixel " << i << "," << j;
      }
  }
}

TEST(RasterTriangle, DegenerateTrianglesCoverNothing) {
  const P32 cases[][3] = {
      {{300, 300}, {300, 300}, {300, 300}},    // one point (on no sample)
      {{384, 384}, {384, 384}, {384, 384}},    // one point on a sample
      {{128, 128}, {1152, 1152}, {128, 128}},  // repeated vertex, through samples
      {{128, 128}, {640, 640}, {1152, 1152}},  // collinear, along samples
      {{128, 128}, {1152, 128}, {640, 128}},   // horizontal, on a sample row
      {{128, 0}, {128, 1536}, {128, 700}},     // vertical, on a sample column
      {{-5000, -5000}, {90000, 90000}, {1000, 1000}},
  };
  for (const auto& t : cases)
    for (TieRule tie : kTies) {
      const CoverageMask none(64, 0);
      EXPECT_EQ(raster::triangle_coverage<FixedKernel>(t[0], t[1], t[2], 8, 8, opts(tie)), none);
      EXPECT_EQ(raster::triangle_coverage<FloatKernel>(to_pixels(t[0], 8), to_pixels(t[1], 8),
                                                       to_pixels(t[2], 8), 8, 8, opts(tie)),
                none);
      EXPECT_EQ(raster::triangle_coverage<ExactKernel>(to_rational(t[0], 8), to_rational(t[1], 8),
                                                       to_rational(t[2], 8), 8, 8, opts(tie)),
                none);
      EXPECT_EQ(raster::fixed_triangle_path(t[0], t[1], t[2], 8, 8, opts(tie)), FixedPath::empty);
      std::vector<raster::Vertex> vs(3);
      for (int k = 0; k < 3; ++k) {
        vs[static_cast<std::size_t>(k)].x = t[k].x;
        vs[static_cast<std::size_t>(k)].y = t[k].y;
      }
      int fragments = 0;
      raster::rasterize_triangle(vs[0], vs[1], vs[2], 8, 8, raster::RasterOptions{},
                                 [&](int, int, const raster::Fragment&) { ++fragments; });
      EXPECT_EQ(fragments, 0);
    }
}

TEST(RasterTriangle, SpansAreMaximalRowsBottomUp) {
  const auto spans = raster::triangle_spans<FixedKernel>({128, 128}, {1152, 128}, {128, 1152}, 6, 6,
                                                         opts(TieRule::bottom_left));
  const std::vector<Span> expect = {{0, 0, 4}, {1, 0, 3}, {2, 0, 2}, {3, 0, 1}};
  EXPECT_EQ(spans, expect);
}

TEST(RasterTriangle, LargeTrianglesAreClippedToTheFramebuffer) {
  // A triangle much larger than the framebuffer covering all of it.
  const P32 a{-1 << 20, -1 << 20}, b{1 << 22, -1 << 20}, c{-1 << 20, 1 << 22};
  for (TieRule tie : kTies) {
    EXPECT_EQ(raster::triangle_coverage<FixedKernel>(a, b, c, 40, 30, opts(tie)),
              CoverageMask(1200, 1));
  }
  // The extreme int32 range, B = 0 and B = 24, against the exact kernel and the definition.
  const P32 big[][3] = {
      {{-2147483647, -2147483647}, {2147483647, -2147483600}, {-2147483000, 2147483647}},
      {{-2147483647, 5}, {2147483647, 17}, {3, 2147483647}},
      {{-2147483647, 2147483647}, {2147483647, -2147483647}, {2147483647, 2147483647}},
      {{-2000000000, 1}, {2000000000, 3}, {20, 40}},
  };
  for (const auto& t : big)
    for (int bits : {0, 4, 24})
      for (TieRule tie : kTies) {
        const TriangleOptions o = opts(tie, bits);
        const CoverageMask ref = reference_coverage(t[0], t[1], t[2], 48, 40, tie, bits);
        EXPECT_EQ(raster::triangle_coverage<FixedKernel>(t[0], t[1], t[2], 48, 40, o), ref);
        TriangleOptions s = o;
        s.traversal = Traversal::scanline;
        EXPECT_EQ(raster::triangle_coverage<FixedKernel>(t[0], t[1], t[2], 48, 40, s), ref);
        s.traversal = Traversal::rows;
        EXPECT_EQ(raster::triangle_coverage<FixedKernel>(t[0], t[1], t[2], 48, 40, s), ref);
        EXPECT_EQ(
            raster::triangle_coverage<FloatKernel>(to_pixels(t[0], bits), to_pixels(t[1], bits),
                                                   to_pixels(t[2], bits), 48, 40, o),
            ref);
        EXPECT_EQ(
            raster::triangle_coverage<ExactKernel>(to_rational(t[0], bits), to_rational(t[1], bits),
                                                   to_rational(t[2], bits), 48, 40, o),
            ref);
      }
}

TEST(RasterTriangle, Int32AndInt64PathsAgreeAndAreChosenByRange) {
  TriangleOptions o = opts(TieRule::bottom_left);
  // Small: int32. Huge edges crossing the framebuffer: int64.
  EXPECT_EQ(raster::fixed_triangle_path({0, 0}, {5000, 100}, {300, 4000}, 64, 64, o),
            FixedPath::int32);
  const P32 a{-2000000000, 3}, b{2000000000, 700}, c{5, 2000000000};
  EXPECT_EQ(raster::fixed_triangle_path(a, b, c, 64, 64, o), FixedPath::int64);
  // The bound of the header: a 2040-pixel triangle at B = 8 always fits int32.
  const std::int32_t n = 2040 * 256;
  EXPECT_EQ(raster::fixed_triangle_path({0, 0}, {n, 1}, {1, n}, 4096, 4096, o), FixedPath::int32);
  EXPECT_EQ(raster::fixed_triangle_path({0, n}, {n, 0}, {n, n}, 4096, 4096, o), FixedPath::int32);
  o.arithmetic = EdgeArithmetic::int64;
  EXPECT_EQ(raster::fixed_triangle_path({0, 0}, {5000, 100}, {300, 4000}, 64, 64, o),
            FixedPath::int64);
  // Same pixels both ways on a large near-limit int32 triangle.
  for (TieRule tie : kTies) {
    TriangleOptions p32 = opts(tie), p64 = opts(tie);
    p64.arithmetic = EdgeArithmetic::int64;
    const P32 t[3] = {{17, 33}, {n, 1000}, {5000, n - 77}};
    ASSERT_EQ(raster::fixed_triangle_path(t[0], t[1], t[2], 2100, 2100, p32), FixedPath::int32);
    EXPECT_EQ(raster::triangle_spans<FixedKernel>(t[0], t[1], t[2], 2100, 2100, p32),
              raster::triangle_spans<FixedKernel>(t[0], t[1], t[2], 2100, 2100, p64));
    EXPECT_EQ(raster::triangle_spans<FixedKernel>(t[0], t[1], t[2], 2100, 2100, p32),
              raster::triangle_spans<ExactKernel>(to_rational(t[0], 8), to_rational(t[1], 8),
                                                  to_rational(t[2], 8), 2100, 2100, p32));
  }
}

// The row traversal's own int32 bound (S <= 2^30, triangle.cpp, a
// sufficient condition): triangles whose S lies on either side of it, up to
// the tiled traversal's int32 limit (2040 pixels at B = 8, S near 2^31),
// with steep and shallow edges (large per-row steps of the bound, carries of
// the remainder), against the tiled traversal, the int64 arithmetic and the
// exact kernel, span for span.
TEST(RasterTriangle, RowTraversalAroundItsInt32Bound) {
  std::mt19937 rng(1230);
  for (int n = 0; n < 60; ++n) {
    const int side = std::array<int, 6>{1300, 1448, 1460, 1900, 2000, 2040}[n % 6];
    const std::int32_t s = side * 256;
    std::uniform_int_distribution<std::int32_t> any(0, s), edge(0, s / 64);
    // Two corners of the box and a third point anywhere: the box is full size.
    P32 t[3] = {{edge(rng), edge(rng)}, {s - edge(rng), s - edge(rng)}, {any(rng), any(rng)}};
    if (n % 2) std::swap(t[0].x, t[1].x);
    for (TieRule tie : kTies) {
      TriangleOptions rows = opts(tie), rows64 = opts(tie), tiled = opts(tie);
      rows.traversal = Traversal::rows;
      rows64.traversal = Traversal::rows;
      rows64.arithmetic = EdgeArithmetic::int64;
      const auto want = raster::triangle_spans<FixedKernel>(t[0], t[1], t[2], 2100, 2100, tiled);
      ASSERT_EQ(raster::triangle_spans<FixedKernel>(t[0], t[1], t[2], 2100, 2100, rows), want)
          << "case " << n;
      ASSERT_EQ(raster::triangle_spans<FixedKernel>(t[0], t[1], t[2], 2100, 2100, rows64), want)
          << "case " << n;
      if (n % 6 == 0) {
        ASSERT_EQ(raster::triangle_spans<ExactKernel>(to_rational(t[0], 8), to_rational(t[1], 8),
                                                      to_rational(t[2], 8), 2100, 2100, tiled),
                  want)
            << "case " << n;
      }
    }
  }
}

TEST(RasterTriangle, InvalidInputIsRejected) {
  const P32 a{0, 0}, b{100, 0}, c{0, 100};
  EXPECT_THROW(raster::triangle_spans<FixedKernel>(a, b, c, 0, 5), InvalidInput);
  EXPECT_THROW(raster::triangle_spans<FixedKernel>(a, b, c, 5, 65537), InvalidInput);
  EXPECT_THROW(raster::triangle_spans<FixedKernel>(a, b, c, 5, 5, opts(TieRule::top_left, 25)),
               InvalidInput);
  EXPECT_THROW(raster::triangle_spans<FixedKernel>({INT32_MIN, 0}, b, c, 5, 5), InvalidInput);
  EXPECT_THROW(raster::triangle_spans<FloatKernel>({std::nan(""), 0}, {1, 0}, {0, 1}, 5, 5),
               InvalidInput);
  EXPECT_THROW(raster::triangle_spans<FloatKernel>({0, 0}, {1e300, 0}, {0, 1}, 5, 5), InvalidInput);
  raster::Vertex v0, v1, v2;
  v1.x = 1000;
  v2.y = 1000;
  auto nop = [](int, int, const raster::Fragment&) {};
  raster::Vertex bad = v0;
  bad.w = 0.0f;
  EXPECT_THROW(raster::rasterize_triangle(bad, v1, v2, 8, 8, {}, nop), InvalidInput);
  bad = v0;
  bad.z = 1.5f;
  EXPECT_THROW(raster::rasterize_triangle(v0, bad, v2, 8, 8, {}, nop), InvalidInput);
  bad = v0;
  bad.attr[2] = INFINITY;
  EXPECT_THROW(raster::rasterize_triangle(v0, v1, bad, 8, 8, {}, nop), InvalidInput);
  raster::Framebuffer fb(8, 8);
  const std::vector<raster::Vertex> vs = {v0, v1, v2};
  const std::vector<std::uint32_t> idx_bad = {0, 1, 3};
  const std::vector<std::uint32_t> idx_short = {0, 1};
  EXPECT_THROW(raster::draw_triangles(fb, vs, idx_bad), InvalidInput);
  EXPECT_THROW(raster::draw_triangles(fb, vs, idx_short), InvalidInput);
  std::vector<raster::Vertex> vs_colour = vs;
  vs_colour[1].attr[0] = 1.25f;
  const std::vector<std::uint32_t> idx = {0, 1, 2};
  EXPECT_THROW(raster::draw_triangles(fb, vs_colour, idx), InvalidInput);
  EXPECT_EQ(fb, raster::Framebuffer(8, 8));  // nothing drawn
}

// ---------------------------------------------------------------------------
// Attributes and depth.
// ---------------------------------------------------------------------------

struct Frag {
  int i, j;
  raster::Fragment f;
};

std::vector<Frag> fragments(const raster::Vertex& a, const raster::Vertex& b,
                            const raster::Vertex& c, int w, int h, raster::RasterOptions o) {
  std::vector<Frag> out;
  raster::rasterize_triangle(a, b, c, w, h, o, [&](int i, int j, const raster::Fragment& f) {
    out.push_back({i, j, f});
  });
  return out;
}

raster::Vertex vtx(double px, double py, float z, std::array<float, 4> attr, float w = 1.0f,
                   int bits = 8) {
  raster::Vertex v;
  v.x = to_fixed(px, bits);
  v.y = to_fixed(py, bits);
  v.z = z;
  v.w = w;
  v.attr = attr;
  return v;
}

TEST(RasterTriangleAttributes, GradientIsExactAtSamples) {
  for (int bits : {8, 4, 0}) {
    for (auto mode : {raster::Interpolation::screen, raster::Interpolation::perspective}) {
      // Offset triangle: attr0 = (x - 100) / 16, attr1 = (y - 37) / 16, z = (attr0 + attr1) / 2.
      const raster::Vertex a = vtx(100, 37, 0.0f, {0, 0, 0.25f, 1}, 2.5f, bits);
      const raster::Vertex b = vtx(116, 37, 0.5f, {1, 0, 0.25f, 1}, 2.5f, bits);
      const raster::Vertex c = vtx(100, 53, 0.5f, {0, 1, 0.25f, 1}, 2.5f, bits);
      raster::RasterOptions o;
      o.subpixel_bits = bits;
      o.interpolation = mode;
      const auto fr = fragments(a, b, c, 160, 80, o);
      ASSERT_EQ(fr.size(), 120u);  // x + y < 16: 15 + 14 + ... + 1
      for (const Frag& f : fr) {
        const float ex = static_cast<float>((f.i + 0.5 - 100) / 16),
                    ey = static_cast<float>((f.j + 0.5 - 37) / 16);
        EXPECT_EQ(f.f.attr[0], ex) << f.i << "," << f.j;
        EXPECT_EQ(f.f.attr[1], ey) << f.i << "," << f.j;
        EXPECT_EQ(f.f.attr[2], 0.25f);
        EXPECT_EQ(f.f.attr[3], 1.0f);
        EXPECT_EQ(f.f.z, (ex + ey) / 2);
      }
    }
  }
}

TEST(RasterTriangleAttributes, PerspectiveCorrectVersusScreenSpace) {
  // attr0 = 0, 1, 0 at vertices with w = 1, 4, 1.
  const raster::Vertex a = vtx(0, 0, 0.5f, {0, 0, 0, 0}, 1.0f);
  const raster::Vertex b = vtx(32, 0, 0.5f, {1, 0, 0, 0}, 4.0f);
  const raster::Vertex c = vtx(0, 32, 0.5f, {0, 0, 0, 0}, 1.0f);
  raster::RasterOptions ps, sc;
  sc.interpolation = raster::Interpolation::screen;
  const auto p = fragments(a, b, c, 40, 40, ps);
  const auto s = fragments(a, b, c, 40, 40, sc);
  ASSERT_EQ(p.size(), s.size());
  ASSERT_EQ(p.size(), 496u);  // x + y < 32: 31 + 30 + ... + 1
  double max_diff = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    ASSERT_EQ(p[k].i, s[k].i);
    ASSERT_EQ(p[k].j, s[k].j);
    const double l1 = (p[k].i + 0.5) / 32, l2 = (p[k].j + 0.5) / 32, l0 = 1 - l1 - l2;
    EXPECT_EQ(s[k].f.attr[0], static_cast<float>(l1));
    const double persp = (l1 / 4) / (l0 + l1 / 4 + l2);
    EXPECT_NEAR(p[k].f.attr[0], persp, 1e-6);
    EXPECT_EQ(p[k].f.z, 0.5f);  // depth is screen-space either way
    max_diff = std::max(max_diff, std::fabs(double(p[k].f.attr[0]) - s[k].f.attr[0]));
  }
  EXPECT_GT(max_diff, 0.2);  // perspective lags well behind screen space
  // Equal w: the two coincide bit for bit.
  const raster::Vertex a3 = vtx(0.25, 0.75, 0.1f, {0.3f, 0.6f, 0.9f, 0.7f}, 3.7f);
  const raster::Vertex b3 = vtx(29.5, 3.125, 0.9f, {0.8f, 0.2f, 0.1f, 0.3f}, 3.7f);
  const raster::Vertex c3 = vtx(7.75, 31, 0.4f, {0.1f, 0.4f, 0.5f, 0.9f}, 3.7f);
  const auto p3 = fragments(a3, b3, c3, 40, 40, ps), s3 = fragments(a3, b3, c3, 40, 40, sc);
  ASSERT_EQ(p3.size(), s3.size());
  ASSERT_FALSE(p3.empty());
  for (std::size_t k = 0; k < p3.size(); ++k) {
    EXPECT_EQ(p3[k].f.attr, s3[k].f.attr);
    EXPECT_EQ(p3[k].f.z, s3[k].f.z);
  }
}

TEST(RasterTriangleAttributes, AffineAttributesAreReproducedOnGeneralTriangles) {
  // f = 0.25 + x / 64 - y / 128 and z = (x + 2y) / 256 at the vertices: the
  // interpolated values are that plane at every sample (screen space, and
  // perspective with any w: an affine f is only affine in screen space with
  // equal w, so perspective is checked against the w-weighted blend).
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> coord(0, 40 * 256);
  std::uniform_real_distribution<float> wdist(0.5f, 4.0f);
  int checked = 0;
  for (int n = 0; n < 100; ++n) {
    raster::Vertex v[3];
    double px[3], py[3];
    for (int k = 0; k < 3; ++k) {
      v[k].x = coord(rng);
      v[k].y = coord(rng);
      px[k] = v[k].x / 256.0;
      py[k] = v[k].y / 256.0;
      v[k].attr[0] = static_cast<float>(0.25 + px[k] / 64 - py[k] / 128);
      v[k].z = static_cast<float>((px[k] + 2 * py[k]) / 256);
      v[k].w = wdist(rng);
    }
    const double d = (px[1] - px[0]) * (py[2] - py[0]) - (px[2] - px[0]) * (py[1] - py[0]);
    if (std::fabs(d) < 4) continue;  // well-conditioned triangles only (a test choice)
    raster::RasterOptions sc, ps;
    sc.interpolation = raster::Interpolation::screen;
    for (const Frag& f : fragments(v[0], v[1], v[2], 40, 40, sc)) {
      const double x = f.i + 0.5, y = f.j + 0.5;
      EXPECT_NEAR(f.f.attr[0], 0.25 + x / 64 - y / 128, 1e-5);
      EXPECT_NEAR(f.f.z, std::clamp((x + 2 * y) / 256, 0.0, 1.0), 1e-6);
      ++checked;
    }
    for (const Frag& f : fragments(v[0], v[1], v[2], 40, 40, ps)) {
      const double x = f.i + 0.5, y = f.j + 0.5;
      // Screen barycentrics, then the perspective blend.
      const double l1 = ((x - px[0]) * (py[2] - py[0]) - (px[2] - px[0]) * (y - py[0])) / d;
      const double l2 = ((px[1] - px[0]) * (y - py[0]) - (x - px[0]) * (py[1] - py[0])) / d;
      const double l0 = 1 - l1 - l2;
      const double q = l0 / v[0].w + l1 / v[1].w + l2 / v[2].w;
      const double e =
          (l0 * v[0].attr[0] / v[0].w + l1 * v[1].attr[0] / v[1].w + l2 * v[2].attr[0] / v[2].w) /
          q;
      EXPECT_NEAR(f.f.attr[0], e, 1e-5);
      EXPECT_NEAR(f.f.z, std::clamp((x + 2 * y) / 256, 0.0, 1.0), 1e-6);
    }
  }
  EXPECT_GT(checked, 10000);
}

TEST(RasterTriangleAttributes, FragmentsMatchCoverage) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-200, 20 * 256);
  for (int n = 0; n < 200; ++n) {
    raster::Vertex v[3];
    for (auto& x : v) {
      x.x = coord(rng);
      x.y = coord(rng);
    }
    for (auto trav : {Traversal::tiled, Traversal::scanline, Traversal::rows}) {
      raster::RasterOptions o;
      o.traversal = trav;
      o.tie = n % 2 ? TieRule::top_left : TieRule::bottom_left;
      CoverageMask m(400, 0);
      for (const Frag& f : fragments(v[0], v[1], v[2], 20, 20, o))
        m[static_cast<std::size_t>(f.j * 20 + f.i)] += 1;
      EXPECT_EQ(m, raster::triangle_coverage<FixedKernel>({v[0].x, v[0].y}, {v[1].x, v[1].y},
                                                          {v[2].x, v[2].y}, 20, 20, opts(o.tie)));
    }
  }
}

TEST(RasterTriangleAttributes, FragmentColorRoundsAsUnorm8) {
  for (int k = 0; k <= 4096; ++k) {
    const float c = static_cast<float>(k) / 4096.0f;
    EXPECT_EQ(raster::fragment_color({c, 0, 0, 0}).r, raster::unorm8(c)) << c;
  }
  EXPECT_EQ(raster::fragment_color({0.5f, -0.25f, 1.5f, 1.0f}), (raster::Rgba8{128, 0, 255, 255}));
}

TEST(RasterTriangleDepth, NearerTriangleWinsInEitherOrder) {
  // Two overlapping triangles; the red one is nearer (constant z).
  std::vector<raster::Vertex> vs = {
      vtx(1, 1, 0.25f, {1, 0, 0, 1}),  vtx(20, 2, 0.25f, {1, 0, 0, 1}),
      vtx(4, 22, 0.25f, {1, 0, 0, 1}), vtx(23, 23, 0.75f, {0, 1, 0, 1}),
      vtx(2, 12, 0.75f, {0, 1, 0, 1}), vtx(22, 0.5, 0.75f, {0, 1, 0, 1}),
  };
  const std::vector<std::uint32_t> near_first = {0, 1, 2, 3, 4, 5}, far_first = {3, 4, 5, 0, 1, 2};
  raster::Framebuffer f1(24, 24), f2(24, 24);
  raster::draw_triangles(f1, vs, near_first);
  raster::draw_triangles(f2, vs, far_first);
  EXPECT_EQ(f1, f2);
  const CoverageMask red = raster::triangle_coverage<FixedKernel>(
      {vs[0].x, vs[0].y}, {vs[1].x, vs[1].y}, {vs[2].x, vs[2].y}, 24, 24);
  const CoverageMask green = raster::triangle_coverage<FixedKernel>(
      {vs[3].x, vs[3].y}, {vs[4].x, vs[4].y}, {vs[5].x, vs[5].y}, 24, 24);
  int overlap = 0;
  for (int j = 0; j < 24; ++j)
    for (int i = 0; i < 24; ++i) {
      const std::size_t k = static_cast<std::size_t>(j * 24 + i);
      const raster::Rgba8 px = f1.pixel(i, j);
      if (red[k]) {
        EXPECT_EQ(px, (raster::Rgba8{255, 0, 0, 255}));
        EXPECT_EQ(f1.depth(i, j), 0.25f);
        overlap += green[k];
      } else if (green[k]) {
        EXPECT_EQ(px, (raster::Rgba8{0, 255, 0, 255}));
        EXPECT_EQ(f1.depth(i, j), 0.75f);
      } else {
        EXPECT_EQ(px, (raster::Rgba8{0, 0, 0, 0}));
        EXPECT_EQ(f1.depth(i, j), 1.0f);
      }
    }
  EXPECT_GT(overlap, 50);
}

TEST(RasterTriangleDepth, InterpenetratingTrianglesResolvePerPixel) {
  // Sloped depths crossing inside the overlap: each pixel shows the smaller z;
  // where the z are equal the first drawn stays (GL_LESS).
  const std::vector<raster::Vertex> vs = {
      vtx(0.25, 0.75, 0.1f, {1, 0, 0, 1}), vtx(30, 2, 0.9f, {1, 0, 0, 1}),
      vtx(3, 29, 0.5f, {1, 0, 0, 1}),      vtx(31, 30, 0.2f, {0, 0, 1, 1}),
      vtx(1, 15, 0.8f, {0, 0, 1, 1}),      vtx(28, 0.125, 0.3f, {0, 0, 1, 1}),
  };
  std::vector<float> z0(1024, 2.0f), z1(1024, 2.0f);
  raster::RasterOptions o;
  raster::rasterize_triangle(vs[0], vs[1], vs[2], 32, 32, o,
                             [&](int i, int j, const raster::Fragment& f) {
                               z0[static_cast<std::size_t>(j * 32 + i)] = f.z;
                             });
  raster::rasterize_triangle(vs[3], vs[4], vs[5], 32, 32, o,
                             [&](int i, int j, const raster::Fragment& f) {
                               z1[static_cast<std::size_t>(j * 32 + i)] = f.z;
                             });
  for (int order = 0; order < 2; ++order) {
    raster::Framebuffer fb(32, 32);
    const std::vector<std::uint32_t> idx = order == 0
                                               ? std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}
                                               : std::vector<std::uint32_t>{3, 4, 5, 0, 1, 2};
    raster::draw_triangles(fb, vs, idx);
    int red = 0, blue = 0;
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i) {
        const std::size_t k = static_cast<std::size_t>(j * 32 + i);
        const float a = z0[k], b = z1[k];
        raster::Rgba8 expect{0, 0, 0, 0};
        if (a < 2 || b < 2) {
          const bool red_wins = a < b || (a == b && order == 0);
          expect = red_wins ? raster::Rgba8{255, 0, 0, 255} : raster::Rgba8{0, 0, 255, 255};
          (red_wins ? red : blue) += (a < 2 && b < 2);
          EXPECT_EQ(fb.depth(i, j), std::min(a, b));
        }
        EXPECT_EQ(fb.pixel(i, j), expect) << i << "," << j;
      }
    EXPECT_GT(red, 20);
    EXPECT_GT(blue, 20);
  }
}

TEST(RasterTriangleDepth, DrawTrianglesEqualsFragmentsThroughGlLess) {
  // draw_triangles (its own span loop, early depth test) against
  // rasterize_triangle's fragments pushed through GL_LESS by hand.
  std::mt19937 rng(2718);
  std::uniform_int_distribution<int> coord(-400, 33 * 256);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), wd(0.25f, 8.0f);
  for (int n = 0; n < 20; ++n) {
    std::vector<raster::Vertex> vs(24);
    for (auto& v : vs) {
      v.x = coord(rng);
      v.y = coord(rng);
      v.z = unit(rng);
      v.w = wd(rng);
      v.attr = {unit(rng), unit(rng), unit(rng), unit(rng)};
    }
    std::vector<std::uint32_t> idx(vs.size());
    for (std::uint32_t k = 0; k < idx.size(); ++k) idx[k] = k;
    raster::DrawOptions o;
    o.interpolation = n % 2 ? raster::Interpolation::screen : raster::Interpolation::perspective;
    o.tie = n % 4 < 2 ? TieRule::bottom_left : TieRule::top_left;
    o.depth_write = n % 5 != 0;
    raster::Framebuffer got(32, 32), want(32, 32);
    got.set_logic_op(raster::LogicOp::xor_);
    want.set_logic_op(raster::LogicOp::xor_);
    raster::draw_triangles(got, vs, idx, o);
    raster::RasterOptions ro;
    ro.tie = o.tie;
    ro.interpolation = o.interpolation;
    for (std::size_t t = 0; t < vs.size(); t += 3)
      raster::rasterize_triangle(vs[t], vs[t + 1], vs[t + 2], 32, 32, ro,
                                 [&](int i, int j, const raster::Fragment& f) {
                                   if (!(f.z < want.depth(i, j))) return;
                                   if (o.depth_write) want.set_depth(i, j, f.z);
                                   want.write(i, j, raster::fragment_color(f.attr));
                                 });
    EXPECT_EQ(got, want) << "case " << n;
  }
}

// The draw's common case (GL_LESS, float depth, depth writes, COPY) has its
// own branch-free span loops, SSE2 (a pixel a step) and AVX2 (four, masked
// at the run's ends): each against rasterize_triangle's fragments through
// GL_LESS by hand, on draws large enough to be binned, with depths at and
// beyond the clamp (0 and 1 exactly), colours whose interpolation reaches 0
// and 1, and framebuffers whose width is not a multiple of 4 (runs that end
// at the last pixel of the last row).
TEST(RasterTriangleDepth, DrawTrianglesCommonCaseEqualsFragmentsThroughGlLess) {
  std::mt19937 rng(31415);
  std::uniform_int_distribution<int> pick(0, 5);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), wd(0.25f, 8.0f);
  int isas = 0;
  for (const auto isa : {raster::detail::SpanIsa::sse2, raster::detail::SpanIsa::avx2}) {
    raster::detail::set_span_isa(isa);
    if (raster::detail::span_isa() != isa) continue;  // no AVX2 here
    ++isas;
    for (int n = 0; n < 16; ++n) {
      const int w = n % 2 ? 61 : 64, h = n % 2 ? 37 : 64;
      std::uniform_int_distribution<int> cx(-10 * 256, (w + 10) * 256),
          cy(-10 * 256, (h + 10) * 256);
      std::vector<raster::Vertex> vs(3 * 150);
      for (auto& v : vs) {
        v.x = cx(rng);
        v.y = cy(rng);
        const int k = pick(rng);
        v.z = k == 0 ? 0.0 : k == 1 ? 1.0 : unit(rng);
        v.w = n % 4 == 3 ? 1.0f : wd(rng);
        for (auto& a : v.attr) a = k == 2 ? 0.0f : k == 3 ? 1.0f : unit(rng);
      }
      // A third of the triangles at one of three constant depths: equal
      // depths, where GL_LESS keeps the first fragment.
      for (std::size_t t = 0; t < vs.size(); t += 3)
        if (const int k = pick(rng); k < 2 || (k == 2 && n % 2 == 0))
          for (std::size_t m = t; m < t + 3; ++m)
            vs[m].z = std::array<double, 3>{0.0, 0.25, 0.5}[t % 3 == 0 ? (t / 3) % 3 : 0];
      std::vector<std::uint32_t> idx(vs.size());
      for (std::uint32_t k = 0; k < idx.size(); ++k) idx[k] = k;
      raster::DrawOptions o;
      o.interpolation =
          n % 4 < 2 ? raster::Interpolation::screen : raster::Interpolation::perspective;
      o.tie = n % 8 < 4 ? TieRule::bottom_left : TieRule::top_left;
      o.binning = n % 3 == 0 ? raster::Binning::never : raster::Binning::always;
      o.bin_size = 16;
      o.threads = n % 5 == 0 ? 2 : 1;
      raster::Framebuffer got(w, h), want(w, h);
      got.clear(raster::Rgba8{1, 2, 3, 4});
      want.clear(raster::Rgba8{1, 2, 3, 4});
      raster::draw_triangles(got, vs, idx, o);
      raster::RasterOptions ro;
      ro.tie = o.tie;
      ro.interpolation = o.interpolation;
      std::size_t passed = 0;
      for (std::size_t t = 0; t < vs.size(); t += 3)
        raster::rasterize_triangle(vs[t], vs[t + 1], vs[t + 2], w, h, ro,
                                   [&](int i, int j, const raster::Fragment& f) {
                                     if (!(f.z < want.depth(i, j))) return;
                                     want.set_depth(i, j, f.z);
                                     want.write(i, j, raster::fragment_color(f.attr));
                                     ++passed;
                                   });
      EXPECT_GT(passed, 500u) << "case " << n;
      EXPECT_EQ(got, want) << "case " << n << " isa " << int(isa);
    }
  }
  raster::detail::set_span_isa(raster::detail::SpanIsa::automatic);
  EXPECT_GE(isas, 1);
}

TEST(RasterTriangleDepth, EqualDepthKeepsTheFirstFragment) {
  // GL_LESS: the same triangle drawn again at the same depth does not pass.
  const std::vector<raster::Vertex> vs = {
      vtx(1, 1, 0.3f, {1, 0, 0, 1}),   vtx(14, 2, 0.6f, {1, 0, 0, 1}),
      vtx(3, 15, 0.45f, {1, 0, 0, 1}), vtx(1, 1, 0.3f, {0, 1, 0, 1}),
      vtx(14, 2, 0.6f, {0, 1, 0, 1}),  vtx(3, 15, 0.45f, {0, 1, 0, 1}),
  };
  const std::vector<std::uint32_t> idx = {0, 1, 2, 3, 4, 5};
  raster::Framebuffer fb(16, 16);
  raster::draw_triangles(fb, vs, idx);
  int red = 0;
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      EXPECT_NE(fb.pixel(i, j), (raster::Rgba8{0, 255, 0, 255}));
      red += fb.pixel(i, j) == raster::Rgba8{255, 0, 0, 255};
    }
  EXPECT_GT(red, 50);
}

TEST(RasterTriangleDepth, DepthTestOffAndLogicOpXorTwiceRestores) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coord(-300, 17 * 256);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<raster::Vertex> vs(30);
  for (auto& v : vs) {
    v.x = coord(rng);
    v.y = coord(rng);
    v.z = unit(rng);
    v.attr = {unit(rng), unit(rng), unit(rng), unit(rng)};
  }
  std::vector<std::uint32_t> idx(30);
  for (std::uint32_t k = 0; k < 30; ++k) idx[k] = k;
  raster::Framebuffer fb(16, 16);
  fb.clear(raster::Rgba8{10, 20, 30, 40});
  const raster::Framebuffer before = fb;
  fb.set_logic_op(raster::LogicOp::xor_);
  raster::DrawOptions o;
  o.depth_test = false;
  raster::draw_triangles(fb, vs, idx, o);
  EXPECT_NE(fb, before);
  raster::draw_triangles(fb, vs, idx, o);
  EXPECT_EQ(fb.colors(), before.colors());
  EXPECT_EQ(fb.depths(), before.depths());  // depth untouched with the test off
}

// ---------------------------------------------------------------------------
// Property-style loops (deterministic seeds).
// ---------------------------------------------------------------------------

// A coordinate on the 2^-bits grid biased to samples, pixel edges and a few spots.
std::int32_t grid_coord(std::mt19937& rng, int bits, int lo_px, int hi_px) {
  const int kind = std::uniform_int_distribution<int>(0, 3)(rng);
  if (kind <= 1 && bits >= 1) {  // a multiple of half a pixel: samples and pixel edges
    const int h = std::uniform_int_distribution<int>(2 * lo_px, 2 * hi_px)(rng);
    return h << (bits - 1);
  }
  if (kind == 2) return std::uniform_int_distribution<int>(lo_px, hi_px)(rng) << bits;
  return std::uniform_int_distribution<std::int32_t>(lo_px << bits, hi_px << bits)(rng);
}

struct Tri {
  P32 v[3];
};

std::string describe(const Tri& t, int bits, TieRule tie) {
  std::string s = "bits " + std::to_string(bits) + " " + std::string(raster::to_string(tie));
  for (const P32& p : t.v) s += " (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")";
  return s;
}

Tri random_small_triangle(std::mt19937& rng, int bits) {
  Tri t;
  for (auto& p : t.v) p = {grid_coord(rng, bits, -2, 18), grid_coord(rng, bits, -2, 18)};
  const int shape = std::uniform_int_distribution<int>(0, 9)(rng);
  if (shape == 0) t.v[2] = t.v[0];  // repeated vertex
  if (shape == 1) {                 // collinear: c on line ab
    t.v[2] = {static_cast<std::int32_t>(2 * i64(t.v[1].x) - t.v[0].x),
              static_cast<std::int32_t>(2 * i64(t.v[1].y) - t.v[0].y)};
  }
  if (shape == 2) t.v[1].y = t.v[0].y;  // horizontal edge
  if (shape == 3) t.v[2].x = t.v[1].x;  // vertical edge
  return t;
}

// Every fixed path (the three traversals x both arithmetic paths) and the
// float and exact kernels give `ref` for triangle t (case n, for the message).
void expect_every_path(const Tri& t, int w, int h, const TriangleOptions& o, int bits,
                       const CoverageMask& ref, int n) {
  for (auto trav : {Traversal::tiled, Traversal::scanline, Traversal::rows})
    for (auto ar : {EdgeArithmetic::automatic, EdgeArithmetic::int64}) {
      TriangleOptions p = o;
      p.traversal = trav;
      p.arithmetic = ar;
      ASSERT_EQ(raster::triangle_coverage<FixedKernel>(t.v[0], t.v[1], t.v[2], w, h, p), ref)
          << "case " << n << " fixed path " << int(trav) << "/" << int(ar);
    }
  ASSERT_EQ(raster::triangle_coverage<FloatKernel>(to_pixels(t.v[0], bits), to_pixels(t.v[1], bits),
                                                   to_pixels(t.v[2], bits), w, h, o),
            ref)
      << "case " << n << " float";
  ASSERT_EQ(
      raster::triangle_coverage<ExactKernel>(to_rational(t.v[0], bits), to_rational(t.v[1], bits),
                                             to_rational(t.v[2], bits), w, h, o),
      ref)
      << "case " << n << " exact";
}

TEST(RasterTriangleProperty, KernelsTraversalsArithmeticAndScanConverterAgree) {
  std::mt19937 rng(20261216);
  const int bits_choice[] = {0, 1, 2, 4, 8, 8, 8, 24};
  int int32_cases = 0, nonempty = 0;
  for (int n = 0; n < 3000; ++n) {
    const int bits = bits_choice[n % 8];
    const TieRule tie = kTies[(n / 8) % 2];
    const Tri t = random_small_triangle(rng, bits);
    const int w = 16, h = 16;
    const TriangleOptions o = opts(tie, bits);
    const CoverageMask ref = reference_coverage(t.v[0], t.v[1], t.v[2], w, h, tie, bits);
    const CoverageMask fixed =
        raster::triangle_coverage<FixedKernel>(t.v[0], t.v[1], t.v[2], w, h, o);
    ASSERT_EQ(fixed, ref) << "case " << n << " bits " << bits << " (" << t.v[0].x << "," << t.v[0].y
                          << ") (" << t.v[1].x << "," << t.v[1].y << ") (" << t.v[2].x << ","
                          << t.v[2].y << ")\n"
                          << picture(fixed, w, h) << "vs\n"
                          << picture(ref, w, h);
    expect_every_path(t, w, h, o, bits, ref, n);
    if (HasFatalFailure()) return;
    ASSERT_EQ(polygon_coverage_fixed({t.v[0], t.v[1], t.v[2]}, w, h, tie, bits), ref)
        << "scan converter, case " << n;
    int32_cases += raster::fixed_triangle_path(t.v[0], t.v[1], t.v[2], w, h, o) == FixedPath::int32;
    for (auto b : ref) nonempty += b;
  }
  EXPECT_GT(int32_cases, 2000);
  EXPECT_GT(nonempty, 30000);
}

TEST(RasterTriangleProperty, AgreesWithTheCgalOracle) {
  std::mt19937 rng(99);
  for (int n = 0; n < 500; ++n) {
    const int bits = n % 3 == 0 ? 1 : 8;
    const TieRule tie = kTies[n % 2];
    const Tri t = random_small_triangle(rng, bits);
    const std::vector<Ring<Rational>> rings{
        {to_rational(t.v[0], bits), to_rational(t.v[1], bits), to_rational(t.v[2], bits)}};
    const CoverageMask oracle =
        clipkit::oracle::exact_coverage(rings, 16, 16, FillRule::nonzero, tie);
    const CoverageMask fixed =
        raster::triangle_coverage<FixedKernel>(t.v[0], t.v[1], t.v[2], 16, 16, opts(tie, bits));
    ASSERT_EQ(fixed, oracle) << "case " << n << " " << describe(t, bits, tie) << "\n"
                             << picture(fixed, 16, 16) << "vs oracle\n"
                             << picture(oracle, 16, 16);
    ASSERT_EQ(raster::triangle_coverage<ExactKernel>(rings[0][0], rings[0][1], rings[0][2], 16, 16,
                                                     opts(tie)),
              oracle)
        << "case " << n;
  }
}

TEST(RasterTriangleProperty, LargeCoordinatesAllPathsAgree) {
  std::mt19937 rng(4242);
  int wide_cases = 0;
  for (int n = 0; n < 400; ++n) {
    const int bits = std::array<int, 4>{0, 8, 16, 24}[static_cast<std::size_t>(n % 4)];
    const TieRule tie = kTies[(n / 4) % 2];
    Tri t;
    for (auto& p : t.v) {
      const int kind = std::uniform_int_distribution<int>(0, 2)(rng);
      auto coord = [&]() -> std::int32_t {
        if (kind == 0)
          return std::uniform_int_distribution<std::int32_t>(-2147483647, 2147483647)(rng);
        if (kind == 1) return std::uniform_int_distribution<std::int32_t>(-(1 << 27), 1 << 27)(rng);
        return grid_coord(rng, std::min(bits, 6), -3, 70) << (bits - std::min(bits, 6));
      };
      const std::int32_t r = coord();
      p = {r, coord()};
    }
    const int w = 64, h = 48;
    const TriangleOptions o = opts(tie, bits);
    const CoverageMask ref = reference_coverage(t.v[0], t.v[1], t.v[2], w, h, tie, bits);
    expect_every_path(t, w, h, o, bits, ref, n);
    if (HasFatalFailure()) return;
    wide_cases += raster::fixed_triangle_path(t.v[0], t.v[1], t.v[2], w, h, o) == FixedPath::int64;
  }
  EXPECT_GT(wide_cases, 40);
}

// Grid meshes inside an axis-aligned rectangle: the boundary vertices slide
// along the rectangle's sides, interior vertices are jittered, each cell is
// split along a random valid diagonal. The triangles must cover each pixel
// of the rectangle's coverage exactly once and nothing else.
TEST(RasterTriangleProperty, GridMeshesAreWatertight) {
  std::mt19937 rng(31337);
  const int W = 26, H = 22;
  for (int n = 0; n < 200; ++n) {
    const int bits = n % 3 == 0 ? 2 : 8;
    const TieRule tie = kTies[n % 2];
    const int unit = 1 << bits;  // one pixel
    const int half = unit / 2;
    const int nx = std::uniform_int_distribution<int>(2, 5)(rng);
    const int ny = std::uniform_int_distribution<int>(2, 5)(rng);
    const int cell = 4 * unit;
    const int x0 = std::uniform_int_distribution<int>(-2, 4)(rng) * half;
    const int y0 = std::uniform_int_distribution<int>(-2, 4)(rng) * half;
    const int x1 = x0 + nx * cell, y1 = y0 + ny * cell;
    std::vector<P32> g(static_cast<std::size_t>((nx + 1) * (ny + 1)));
    auto at = [&](int a, int b) -> P32& { return g[static_cast<std::size_t>(b * (nx + 1) + a)]; };
    std::uniform_int_distribution<int> jit(-3, 3);  // in half pixels: |jitter| <= 1.5 px
    for (int b = 0; b <= ny; ++b)
      for (int a = 0; a <= nx; ++a) {
        int x = x0 + a * cell, y = y0 + b * cell;
        const bool bx = a == 0 || a == nx, by = b == 0 || b == ny;
        if (!bx) x += jit(rng) * half + (n % 5 == 0 ? jit(rng) : 0);
        if (!by) y += jit(rng) * half + (n % 5 == 0 ? jit(rng) : 0);
        at(a, b) = {x, y};
      }
    std::vector<Tri> tris;
    auto ccw = [](P32 p, P32 q, P32 r) { return clipkit::orient<FixedKernel>(p, q, r) > 0; };
    for (int b = 0; b < ny; ++b)
      for (int a = 0; a < nx; ++a) {
        const P32 p = at(a, b), q = at(a + 1, b), r = at(a + 1, b + 1), s = at(a, b + 1);
        const bool diag1 = ccw(p, q, r) && ccw(p, r, s), diag2 = ccw(p, q, s) && ccw(q, r, s);
        ASSERT_TRUE(diag1 || diag2);
        const bool use1 = diag1 && (!diag2 || (rng() & 1));
        if (use1) {
          tris.push_back({{p, q, r}});
          tris.push_back({{s, r, p}});  // clockwise
        } else {
          tris.push_back({{p, q, s}});
          tris.push_back({{q, r, s}});
        }
      }
    std::vector<int> count(static_cast<std::size_t>(W * H), 0);
    for (std::size_t k = 0; k < tris.size(); ++k) {
      const Tri& t = tris[k];
      const CoverageMask m = k % 3 == 0 ? raster::triangle_coverage<FloatKernel>(
                                              to_pixels(t.v[0], bits), to_pixels(t.v[1], bits),
                                              to_pixels(t.v[2], bits), W, H, opts(tie))
                             : k % 3 == 1
                                 ? raster::triangle_coverage<FixedKernel>(t.v[0], t.v[1], t.v[2], W,
                                                                          H, opts(tie, bits))
                                 : raster::triangle_coverage<ExactKernel>(
                                       to_rational(t.v[0], bits), to_rational(t.v[1], bits),
                                       to_rational(t.v[2], bits), W, H, opts(tie));
      for (std::size_t p = 0; p < m.size(); ++p) count[p] += m[p];
    }
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        // The rectangle's coverage by the perturbation: x in [x0, x1), and y
        // in [y0, y1) (bottom-left) or (y0, y1] (top-left), at the sample.
        const i64 sx = (2 * i64(i) + 1) * half, sy = (2 * i64(j) + 1) * half;
        const bool in_x = sx >= x0 && sx < x1;
        const bool in_y =
            tie == TieRule::bottom_left ? (sy >= y0 && sy < y1) : (sy > y0 && sy <= y1);
        ASSERT_EQ(count[static_cast<std::size_t>(j * W + i)], in_x && in_y ? 1 : 0)
            << "mesh " << n << " pixel " << i << "," << j;
      }
  }
}

// Fans over convex and star-shaped outlines, centred on a lattice point
// (often a pixel centre) or on an outline vertex: each pixel of the
// outline's coverage exactly once, nothing else. The convex outline's
// coverage comes from the definition, the star's from the scan converter.
TEST(RasterTriangleProperty, FansAreWatertight) {
  std::mt19937 rng(8080);
  const int W = 20, H = 20, bits = 8, half = 128;
  int checked[2] = {0, 0};
  for (int n = 0; n < 1000; ++n) {
    const TieRule tie = kTies[n % 2];
    std::vector<P32> outline;
    P32 centre;
    const bool star = n % 2 == 1;
    if (!star) {
      std::vector<P32> pts;
      const int m = std::uniform_int_distribution<int>(3, 12)(rng);
      for (int k = 0; k < m; ++k)
        pts.push_back({grid_coord(rng, bits, -2, 21), grid_coord(rng, bits, -2, 21)});
      outline = clipkit::testing::convex_hull<FixedKernel>(pts);
      if (outline.size() < 3) continue;
      if (n % 4 == 0) {
        centre = outline[0];  // fan from a vertex: triangles (v0, vk, vk+1)
      } else {
        // A lattice point strictly inside (the centroid rounded to half pixels, if inside).
        i64 sx = 0, sy = 0;
        for (auto p : outline) {
          sx += p.x;
          sy += p.y;
        }
        const i64 k = static_cast<i64>(outline.size());
        centre = {static_cast<std::int32_t>((sx / k) / half * half + (n % 8 == 2 ? half : 0)),
                  static_cast<std::int32_t>((sy / k) / half * half)};
        bool inside = true;
        for (std::size_t e = 0; e < outline.size(); ++e)
          inside = inside && clipkit::orient<FixedKernel>(
                                 outline[e], outline[(e + 1) % outline.size()], centre) > 0;
        if (!inside) continue;
      }
    } else {
      // On the half-pixel lattice: a pixel centre, corner or edge midpoint.
      centre = {std::uniform_int_distribution<int>(16, 24)(rng) * half,
                std::uniform_int_distribution<int>(16, 24)(rng) * half};
      const int m = std::uniform_int_distribution<int>(5, 14)(rng);
      for (int k = 0; k < m; ++k) {
        const double ang = 2 * std::numbers::pi *
                           (k + 0.4 * std::uniform_real_distribution<double>(0, 1)(rng)) / m;
        const double rad = std::uniform_real_distribution<double>(1.5, 9.5)(rng) * 256;
        outline.push_back(
            {centre.x + static_cast<std::int32_t>(std::lround(rad * std::cos(ang) / half)) * half,
             centre.y + static_cast<std::int32_t>(std::lround(rad * std::sin(ang) / half)) * half});
      }
      bool ok = true;  // strictly star-shaped around the centre, turning CCW
      for (std::size_t e = 0; e < outline.size(); ++e)
        ok = ok && clipkit::orient<FixedKernel>(centre, outline[e],
                                                outline[(e + 1) % outline.size()]) > 0;
      if (!ok) continue;
    }
    std::vector<int> count(static_cast<std::size_t>(W * H), 0);
    const std::size_t m = outline.size();
    const bool from_vertex = centre == outline[0];
    for (std::size_t k = from_vertex ? 1 : 0; k + (from_vertex ? 1 : 0) < m; ++k) {
      const P32 a = centre, b = outline[k], c = outline[(k + 1) % m];
      const CoverageMask cm =
          n % 3 == 0 ? raster::triangle_coverage<FixedKernel>(a, b, c, W, H, opts(tie, bits))
          : n % 3 == 1
              ? raster::triangle_coverage<FloatKernel>(to_pixels(a, bits), to_pixels(b, bits),
                                                       to_pixels(c, bits), W, H, opts(tie))
              : raster::triangle_coverage<ExactKernel>(to_rational(a, bits), to_rational(b, bits),
                                                       to_rational(c, bits), W, H, opts(tie));
      for (std::size_t p = 0; p < cm.size(); ++p) count[p] += cm[p];
    }
    CoverageMask expect(static_cast<std::size_t>(W * H), 0);
    if (!star) {
      for (int j = 0; j < H; ++j)
        for (int i = 0; i < W; ++i) {
          // Convex CCW outline: s' left of every edge.
          bool in = true;
          for (std::size_t e = 0; e < m && in; ++e)
            in = left_of_edge(outline[e], outline[(e + 1) % m], i, j, tie, bits);
          expect[static_cast<std::size_t>(j * W + i)] = in ? 1 : 0;
        }
      EXPECT_EQ(expect, polygon_coverage_fixed(outline, W, H, tie, bits)) << "convex " << n;
    } else {
      expect = polygon_coverage_fixed(outline, W, H, tie, bits);
    }
    for (std::size_t p = 0; p < count.size(); ++p)
      ASSERT_EQ(count[p], expect[p])
          << (star ? "star " : "convex ") << n << " pixel " << p % W << "," << p / W;
    ++checked[star ? 1 : 0];
  }
  EXPECT_GT(checked[0], 300);
  EXPECT_GT(checked[1], 250);
}

}  // namespace

// Coarse depth rejection is exact: with and without it, draws of many
// overlapping large and small triangles (>= 32 per draw, so it is used)
// give identical colour and depth, and both equal rasterize_triangle's
// fragments pushed through the depth function by hand, in every function
// it applies to (segment maxima for LESS / LEQUAL, minima for GREATER /
// GEQUAL, i.e. reverse-Z, with the buffer cleared to 0), each with constant
// and with sloped depth.
TEST(RasterTriangleDepth, CoarseDepthRejectionChangesNothing) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const int W = 96, H = 64;
  const raster::DepthFunc funcs[4] = {raster::DepthFunc::less, raster::DepthFunc::lequal,
                                      raster::DepthFunc::greater, raster::DepthFunc::gequal};
  std::size_t nonempty = 0;
  for (int n = 0; n < 24; ++n) {
    const raster::DepthFunc func = funcs[n % 4];
    const bool sloped = (n / 4) % 2 == 1, xor_op = (n / 8) % 2 == 1;
    std::vector<raster::Vertex> vs;
    for (int t = 0; t < 60; ++t) {
      // Large triangles (spans of many segments) and small ones; constant or
      // sloped depth, some exactly equal to earlier ones.
      const bool large = t % 3 != 0;
      const int span = large ? 80 * 256 : 6 * 256;
      std::uniform_int_distribution<int> cx(-8 * 256, W * 256), off(-span, span);
      const int x0 = cx(rng), y0 = cx(rng) * H / W;
      const float zc = t % 7 == 0 ? 0.5f : unit(rng);
      for (int k = 0; k < 3; ++k) {
        raster::Vertex v;
        v.x = x0 + off(rng);
        v.y = y0 + off(rng);
        v.z = sloped ? unit(rng) : zc;
        v.w = 1.0f + unit(rng);
        v.attr = {unit(rng), unit(rng), unit(rng), 1.0f};
        vs.push_back(v);
      }
    }
    std::vector<std::uint32_t> idx(vs.size());
    for (std::uint32_t k = 0; k < idx.size(); ++k) idx[k] = k;
    raster::DrawOptions on;
    on.depth_func = func;
    on.depth_write = n % 3 != 2;
    on.interpolation =
        n % 5 == 0 ? raster::Interpolation::screen : raster::Interpolation::perspective;
    raster::DrawOptions off = on;
    off.coarse_depth = false;
    raster::Framebuffer a(W, H), b(W, H), want(W, H);
    for (auto* f : {&a, &b, &want}) {
      if (xor_op) f->set_logic_op(raster::LogicOp::xor_);
      if (func == raster::DepthFunc::greater || func == raster::DepthFunc::gequal)
        f->clear_depth_near();
    }
    raster::draw_triangles(a, vs, idx, on);
    raster::draw_triangles(b, vs, idx, off);
    EXPECT_EQ(a, b) << "case " << n << " " << raster::to_string(func);
    raster::RasterOptions ro;
    ro.interpolation = on.interpolation;
    for (std::size_t t = 0; t < vs.size(); t += 3)
      raster::rasterize_triangle(vs[t], vs[t + 1], vs[t + 2], W, H, ro,
                                 [&](int i, int j, const raster::Fragment& f) {
                                   if (!raster::depth_passes(func, f.z, want.depth(i, j))) return;
                                   if (on.depth_write) want.set_depth(i, j, f.z);
                                   want.write(i, j, raster::fragment_color(f.attr));
                                 });
    EXPECT_EQ(a, want) << "case " << n << " " << raster::to_string(func);
    // Not an empty picture (the comparisons would be vacuous).
    std::size_t covered = 0;
    for (const auto& c : want.colors()) covered += !(c == raster::Rgba8{});
    nonempty += covered > 0;
  }
  EXPECT_EQ(nonempty, 24u);
}

namespace {

// The triangles (v[3t], v[3t + 1], v[3t + 2]) drawn into a cleared W x H
// framebuffer on `threads` threads, in screen tiles of bin_size pixels
// (Binning::always), or by the unbinned loop for bin_size 0.
raster::Framebuffer draw_in_order(int W, int H, int B, const std::vector<raster::Vertex>& v,
                                  unsigned threads, int bin_size) {
  std::vector<std::uint32_t> idx(v.size());
  for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = static_cast<std::uint32_t>(k);
  raster::Framebuffer fb(W, H);
  fb.clear({0, 0, 0, 255});
  raster::DrawOptions o;
  o.subpixel_bits = B;
  o.threads = threads;
  o.binning = bin_size == 0 ? raster::Binning::never : raster::Binning::always;
  o.bin_size = bin_size == 0 ? 128 : bin_size;
  raster::draw_triangles(fb, v, idx, o);
  return fb;
}

// The binned draw cuts each triangle's traversal box to a screen tile. A
// cut's last tile row (or column) can reach up to 7 pixels past the box's
// own padded tiles, where the int32 path's bound (|F| <= S over the padded
// box) does not hold; there the cut must take int64. The case: at 16
// subpixel bits, a triangle much larger than a 256 x 67 framebuffer whose
// only edge in it is nearly horizontal, near the bottom (its edge values
// reach about S at the top), with S just inside the int32 range (its right
// end found by bisection); the box starts at row 3, so with 32-pixel tiles
// the top tile (rows 64..66) is cut 61 rows in and its tile row reaches row
// 71, past the box's padding (66). (With the cut kept on int32, this test
// fails: the wrapped tile test drops the top rows.)
// transposed: x and y swapped (a 67 x 256 framebuffer, the cut in x).
void int32_limit_tiles_case(bool transposed) {
  const int W = transposed ? 67 : 256, H = transposed ? 256 : 67;
  constexpr int B = 16;
  const auto swap_xy = [&](P32 p) { return transposed ? P32{p.y, p.x} : p; };
  TriangleOptions to;
  to.subpixel_bits = B;
  auto px = [](double v) { return static_cast<std::int32_t>(std::lround(v * 65536)); };
  auto tri = [&](std::int32_t x1) {
    // The bottom edge on the line y = 3 + (x + 100) / 400, which crosses the
    // framebuffer's row 3 samples; the other two edges lie left and right
    // of it (dropped: they pass every pixel).
    const double y1 = 3.0 + (x1 / 65536.0 + 100) / 400;
    return std::array<P32, 3>{swap_xy(P32{px(-100), px(3.0)}), swap_xy(P32{x1, px(y1)}),
                              swap_xy(P32{px(130), px(10000)})};
  };
  std::int32_t lo = px(300), hi = px(3000);  // int32 at lo, int64 at hi
  ASSERT_EQ(raster::fixed_triangle_path(tri(lo)[0], tri(lo)[1], tri(lo)[2], W, H, to),
            FixedPath::int32);
  ASSERT_EQ(raster::fixed_triangle_path(tri(hi)[0], tri(hi)[1], tri(hi)[2], W, H, to),
            FixedPath::int64);
  while (hi - lo > 1) {
    const std::int32_t mid = lo + (hi - lo) / 2;
    const auto t = tri(mid);
    (raster::fixed_triangle_path(t[0], t[1], t[2], W, H, to) == FixedPath::int32 ? lo : hi) = mid;
  }
  std::vector<raster::Vertex> v;
  for (const P32& p : tri(lo)) {
    raster::Vertex x;
    x.x = p.x;
    x.y = p.y;
    x.z = 0.25;
    x.attr = {0.9f, 0.5f, 0.25f, 1.0f};
    v.push_back(x);
  }
  std::mt19937_64 rng(11);
  while (v.size() < 3 * 400) {  // enough triangles for the binned path
    const auto cx = static_cast<std::int32_t>(rng() % (W << B)),
               cy = static_cast<std::int32_t>(rng() % (H << B));
    for (int k = 0; k < 3; ++k) {
      raster::Vertex x;
      x.x = cx + static_cast<std::int32_t>(rng() % (2 << B));  // small: few meet two tiles
      x.y = cy + static_cast<std::int32_t>(rng() % (2 << B));
      x.z = static_cast<double>(rng() % 1000) / 1000.0;
      x.attr = {0.2f, 0.3f, static_cast<float>(rng() % 256) / 255.0f, 1.0f};
      v.push_back(x);
    }
  }
  auto draw = [&](unsigned threads, int bin_size) {
    return draw_in_order(W, H, B, v, threads, bin_size);
  };
  const raster::Framebuffer one = draw(1, 0);
  const P32 top = swap_xy(P32{128, 66});
  EXPECT_EQ(one.pixel(top.x, top.y),
            (raster::Rgba8{229, 128, 64, 255}));  // the big one, at the top
  for (const auto& [threads, bin_size] :
       {std::pair{1u, 32}, std::pair{3u, 32}, std::pair{1u, 8}, std::pair{2u, 128}}) {
    const raster::Framebuffer other = draw(threads, bin_size);
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        ASSERT_EQ(one.pixel(i, j), other.pixel(i, j))
            << i << " " << j << ", " << threads << " threads, bins of " << bin_size;
        ASSERT_EQ(one.depth(i, j), other.depth(i, j))
            << i << " " << j << ", " << threads << " threads, bins of " << bin_size;
      }
  }
}

TEST(RasterTriangleBins, TilesOfATriangleAtTheInt32LimitAreTheUnbinnedDraw) {
  int32_limit_tiles_case(false);
}

TEST(RasterTriangleBins, TilesOfATriangleAtTheInt32LimitTransposed) {
  int32_limit_tiles_case(true);
}

// Draws of triangles that each cover the framebuffer many times over: the
// tiles grow (here from 8 pixels) until the bins hold at most about four
// entries per triangle, and the picture is still the unbinned loop's.
TEST(RasterTriangleBins, HugeTrianglesGrowTheTilesAndDrawAsUnbinned) {
  constexpr int W = 300, H = 200, B = 4;
  std::mt19937_64 rng(5);
  std::vector<raster::Vertex> v;
  for (int t = 0; t < 200; ++t)
    for (int k = 0; k < 3; ++k) {
      raster::Vertex x;
      x.x = static_cast<std::int32_t>(rng() % (4 * W << B)) - (2 * W << B);
      x.y = static_cast<std::int32_t>(rng() % (4 * H << B)) - (2 * H << B);
      x.z = static_cast<double>(rng() % 1024) / 1024.0;
      x.attr = {static_cast<float>(rng() % 256) / 255.0f, 0.5f, 0.25f, 1.0f};
      v.push_back(x);
    }
  auto draw = [&](unsigned threads, int bin_size) {
    return draw_in_order(W, H, B, v, threads, bin_size);
  };
  const raster::Framebuffer one = draw(1, 0), binned = draw(1, 8), threaded = draw(4, 8);
  std::size_t drawn = 0;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      ASSERT_EQ(one.pixel(i, j), binned.pixel(i, j)) << i << " " << j;
      ASSERT_EQ(one.pixel(i, j), threaded.pixel(i, j)) << i << " " << j;
      ASSERT_EQ(one.depth(i, j), binned.depth(i, j)) << i << " " << j;
      ASSERT_EQ(one.depth(i, j), threaded.depth(i, j)) << i << " " << j;
      drawn += one.depth(i, j) < 1.0f;
    }
  EXPECT_GT(drawn, std::size_t{W * H / 2});  // not a vacuous comparison
}

TEST(RasterTriangleBins, BinSizeIsValidated) {
  raster::Framebuffer fb(16, 16);
  const std::vector<raster::Vertex> v(3);
  const std::vector<std::uint32_t> idx = {0, 1, 2};
  for (const int bad : {-8, 0, 4, 12, 65544}) {
    raster::DrawOptions o;
    o.bin_size = bad;
    try {
      raster::draw_triangles(fb, v, idx, o);
      ADD_FAILURE() << bad;
    } catch (const InvalidInput& e) {
      EXPECT_EQ(std::string(e.what()), "draw_triangles: bin_size " + std::to_string(bad) +
                                           " is not a multiple of 8 in 8 .. 65536");
    }
  }
  for (const int good : {8, 64, 65536}) {
    raster::DrawOptions o;
    o.bin_size = good;
    EXPECT_NO_THROW(raster::draw_triangles(fb, v, idx, o)) << good;
  }
}

}  // namespace
