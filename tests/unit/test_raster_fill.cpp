// Polygon scan conversion: the tie rule pinned by the pictures llvmpipe
// renders (measured through OSMesa, see docs/ALGORITHMS.md), fill rules,
// kernels on grid input, spans, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "clipkit/core/error.hpp"
#include "clipkit/raster/fill.hpp"

namespace ck = clipkit;
using ck::Point2;
using ck::Rational;
using ck::Ring;
using ck::raster::CoverageMask;
using ck::raster::FillOptions;
using ck::raster::FillRule;
using ck::raster::Span;
using ck::raster::TieRule;

namespace {

using DRing = Ring<double>;

// Top row first, '#' covered.
std::vector<std::string> picture(const CoverageMask& m, int w, int h) {
  std::vector<std::string> rows;
  for (int j = h - 1; j >= 0; --j) {
    std::string row;
    for (int i = 0; i < w; ++i) row += m[static_cast<std::size_t>(j * w + i)] ? '#' : '.';
    rows.push_back(row);
  }
  return rows;
}

// The same rings in all three kernels (fixed: 8 subpixel bits); the pictures
// must agree, and the float one is returned.
std::vector<std::string> fill_all(const std::vector<DRing>& rings, int w, int h,
                                  FillRule f = FillRule::nonzero,
                                  TieRule t = TieRule::bottom_left) {
  FillOptions o;
  o.fill = f;
  o.tie = t;
  std::vector<Ring<std::int32_t>> fixed;
  std::vector<Ring<Rational>> exact;
  for (const auto& r : rings) {
    fixed.emplace_back();
    exact.emplace_back();
    for (const auto& p : r) {
      fixed.back().push_back({static_cast<std::int32_t>(std::ldexp(p.x, 8)),
                              static_cast<std::int32_t>(std::ldexp(p.y, 8))});
      EXPECT_EQ(std::ldexp(double(fixed.back().back().x), -8), p.x) << "not on the 1/256 grid";
      exact.back().push_back({ck::rational_from_double(p.x), ck::rational_from_double(p.y)});
    }
  }
  const auto fl = ck::raster::coverage<ck::FloatKernel>(rings, w, h, o);
  EXPECT_EQ(ck::raster::coverage<ck::FixedKernel>(fixed, w, h, o), fl) << "fixed != float";
  EXPECT_EQ(ck::raster::coverage<ck::ExactKernel>(exact, w, h, o), fl) << "exact != float";
  return picture(fl, w, h);
}

}  // namespace

// What llvmpipe renders (OSMesa, LP_NUM_THREADS=0, glOrtho(0, 8, 0, 8)) for
// the square [1.5, 5.5]^2 as two triangles: left and bottom edges through
// pixel centres are included, right and top edges excluded; the diagonal's
// centres and the shared corner (1.5, 1.5) go to the lower-right triangle.
TEST(RasterFill, LlvmpipeSquareAndTriangles) {
  const std::vector<std::string> square = {"........", "........", "........", ".####...",
                                           ".####...", ".####...", ".####...", "........"};
  EXPECT_EQ(fill_all({{{1.5, 1.5}, {5.5, 1.5}, {5.5, 5.5}, {1.5, 5.5}}}, 8, 8), square);
  const std::vector<std::string> lower_right = {"........", "........", "........", "....#...",
                                                "...##...", "..###...", ".####...", "........"};
  EXPECT_EQ(fill_all({{{1.5, 1.5}, {5.5, 1.5}, {5.5, 5.5}}}, 8, 8), lower_right);
  const std::vector<std::string> upper_left = {"........", "........", "........", ".###....",
                                               ".##.....", ".#......", "........", "........"};
  EXPECT_EQ(fill_all({{{1.5, 1.5}, {5.5, 5.5}, {1.5, 5.5}}}, 8, 8), upper_left);
  // Clockwise, the same pixels (nonzero).
  EXPECT_EQ(fill_all({{{1.5, 1.5}, {1.5, 5.5}, {5.5, 5.5}}}, 8, 8), upper_left);
}

// The other convention: top edges instead of bottom ones.
TEST(RasterFill, TopLeftRule) {
  const std::vector<std::string> square = {"........", "........", ".####...", ".####...",
                                           ".####...", ".####...", "........", "........"};
  EXPECT_EQ(fill_all({{{1.5, 1.5}, {5.5, 1.5}, {5.5, 5.5}, {1.5, 5.5}}}, 8, 8, FillRule::nonzero,
                     TieRule::top_left),
            square);
  // The diagonal's centres: the perturbation (eps, -eps^2) still moves them
  // right, into the lower-right triangle; its corner (1.5, 1.5) is now
  // excluded (its bottom edge is), and (5.5, 5.5) too (the right edge).
  EXPECT_EQ(
      fill_all({{{1.5, 1.5}, {5.5, 1.5}, {5.5, 5.5}}}, 8, 8, FillRule::nonzero, TieRule::top_left),
      std::vector<std::string>({"........", "........", "........", "....#...", "...##...",
                                "..###...", "........", "........"}));
}

// The seed's fill-rule picture: a pentagram's centre has winding number 2.
TEST(RasterFill, PentagramEvenOddVersusNonzero) {
  DRing star;
  const double cx = 8, cy = 8, r = 7.25;
  for (int k = 0; k < 5; ++k) {
    const double a = M_PI / 2 + (2 * M_PI / 5) * ((2 * k) % 5);
    star.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  FillOptions eo;
  eo.fill = FillRule::even_odd;
  const auto even_odd = ck::raster::coverage<ck::FloatKernel>(std::vector<DRing>{star}, 16, 16, eo);
  const auto nonzero = ck::raster::coverage<ck::FloatKernel>(std::vector<DRing>{star}, 16, 16, {});
  EXPECT_EQ(even_odd[8 * 16 + 8], 0) << "even-odd leaves the centre empty";
  EXPECT_EQ(nonzero[8 * 16 + 8], 1) << "non-zero fills it";
  // A point tip (winding 1) is filled under both.
  EXPECT_EQ(even_odd[13 * 16 + 8], 1);
  EXPECT_EQ(nonzero[13 * 16 + 8], 1);
  // Even-odd is a subset of non-zero, and they differ exactly on the pentagon.
  int diff = 0;
  for (std::size_t k = 0; k < even_odd.size(); ++k) {
    EXPECT_LE(even_odd[k], nonzero[k]);
    diff += nonzero[k] - even_odd[k];
  }
  EXPECT_GT(diff, 4);
}

TEST(RasterFill, PositiveNegativeAndHoles) {
  const DRing ccw = {{0.5, 0.5}, {6.5, 0.5}, {6.5, 6.5}, {0.5, 6.5}};
  const DRing cw = {{0.5, 0.5}, {0.5, 6.5}, {6.5, 6.5}, {6.5, 0.5}};
  const DRing hole_cw = {{2.5, 2.5}, {2.5, 4.5}, {4.5, 4.5}, {4.5, 2.5}};
  const DRing hole_ccw = {{2.5, 2.5}, {4.5, 2.5}, {4.5, 4.5}, {2.5, 4.5}};
  const auto full = fill_all({ccw}, 8, 8);
  EXPECT_EQ(fill_all({ccw}, 8, 8, FillRule::positive), full);
  EXPECT_EQ(fill_all({cw}, 8, 8, FillRule::negative), full);
  EXPECT_EQ(fill_all({cw}, 8, 8, FillRule::positive), std::vector<std::string>(8, "........"));
  const std::vector<std::string> ring = {"........", "........", "######..", "######..",
                                         "##..##..", "##..##..", "######..", "######.."};
  EXPECT_EQ(fill_all({ccw, hole_cw}, 8, 8), ring);                       // winding 0 inside
  EXPECT_EQ(fill_all({ccw, hole_ccw}, 8, 8, FillRule::even_odd), ring);  // winding 2
  EXPECT_EQ(fill_all({ccw, hole_ccw}, 8, 8), full);                      // nonzero: filled
  EXPECT_EQ(fill_all({ccw, hole_cw}, 8, 8, FillRule::negative),
            std::vector<std::string>(8, "........"));
}

// Abutting polygons (a square cut along a polyline through pixel centres
// and vertices on centres) fill each pixel exactly once, in every kernel.
TEST(RasterFill, AbuttingPolygonsFillOnce) {
  const DRing a = {{0.5, 0.5}, {7.5, 0.5}, {7.5, 2.5}, {4.5, 4.5}, {2.5, 3.5}, {0.5, 7.5}};
  const DRing b = {{0.5, 7.5}, {2.5, 3.5}, {4.5, 4.5}, {7.5, 2.5}, {7.5, 7.5}};
  const DRing whole = {{0.5, 0.5}, {7.5, 0.5}, {7.5, 7.5}, {0.5, 7.5}};
  for (auto tie : {TieRule::bottom_left, TieRule::top_left}) {
    const auto pa = fill_all({a}, 9, 9, FillRule::nonzero, tie);
    const auto pb = fill_all({b}, 9, 9, FillRule::nonzero, tie);
    const auto pw = fill_all({whole}, 9, 9, FillRule::nonzero, tie);
    for (int r = 0; r < 9; ++r)
      for (int i = 0; i < 9; ++i) {
        const int n = (pa[r][i] == '#') + (pb[r][i] == '#');
        EXPECT_EQ(n, pw[r][i] == '#' ? 1 : 0) << "row " << r << " col " << i;
      }
  }
}

// Repeated and collinear vertices, zero-area rings and rings of fewer than
// three vertices change nothing.
TEST(RasterFill, DegenerateRings) {
  const DRing sq = {{1, 1}, {5, 1}, {5, 5}, {1, 5}};
  const DRing messy = {{1, 1}, {1, 1}, {3, 1}, {5, 1}, {5, 3}, {5, 5}, {5, 5}, {1, 5}, {1, 3}};
  const auto base = fill_all({sq}, 8, 8);
  EXPECT_EQ(fill_all({messy}, 8, 8), base);
  EXPECT_EQ(fill_all({sq, {{2, 2}, {6, 6}}, {{3, 3}}, {}, {{1, 1}, {4, 4}, {7, 7}}}, 8, 8), base);
  // A ring that doubles back on itself (zero area, nonzero length edges).
  EXPECT_EQ(fill_all({{{1.5, 1.5}, {6.5, 2.5}, {1.5, 1.5}, {6.5, 2.5}}}, 8, 8),
            std::vector<std::string>(8, "........"));
}

// Spans are maximal: overlapping rings (winding 2) do not split a run.
TEST(RasterFill, SpansAreMaximalAndClipped) {
  const std::vector<DRing> rings = {{{-3, 0.5}, {5, 0.5}, {5, 1.5}, {-3, 1.5}},
                                    {{2, 0.5}, {20, 0.5}, {20, 1.5}, {2, 1.5}}};
  const auto spans = ck::raster::scan_convert<ck::FloatKernel>(rings, 10, 3);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_EQ(spans[0], (Span{0, 0, 10}));
  // Nothing inside the framebuffer.
  EXPECT_TRUE(ck::raster::scan_convert<ck::FloatKernel>(
                  std::vector<DRing>{{{-5, -5}, {-1, -5}, {-1, 9}}}, 10, 3)
                  .empty());
}

// Huge coordinates: the float kernel's estimate overflows or loses all
// precision; the exact predicate still decides every pixel.
TEST(RasterFill, HugeCoordinatesFloatMatchesExact) {
  const double big = std::ldexp(1.0, 190);
  const std::vector<DRing> rings = {
      {{-big, -3.0}, {big, 5.25}, {4.5, 1e-3}},
      {{3.5, -big}, {3.5 + std::ldexp(1.0, -40), big}, {-big, 2.5}},
  };
  std::vector<Ring<Rational>> exact;
  for (const auto& r : rings) {
    exact.emplace_back();
    for (const auto& p : r)
      exact.back().push_back({ck::rational_from_double(p.x), ck::rational_from_double(p.y)});
  }
  for (auto f : {FillRule::even_odd, FillRule::nonzero, FillRule::positive, FillRule::negative}) {
    FillOptions o;
    o.fill = f;
    EXPECT_EQ(ck::raster::coverage<ck::FloatKernel>(rings, 12, 9, o),
              ck::raster::coverage<ck::ExactKernel>(exact, 12, 9, o))
        << to_string(f);
  }
}

// Fixed kernel: coordinates on the subpixel grid; with 0 bits the grid is
// the pixel corners, with 1 bit the centres are grid points.
TEST(RasterFill, FixedSubpixelBits) {
  FillOptions o;
  o.subpixel_bits = 0;
  const std::vector<Ring<std::int32_t>> sq0 = {{{1, 1}, {3, 1}, {3, 3}, {1, 3}}};
  const auto m0 = ck::raster::coverage<ck::FixedKernel>(sq0, 4, 4, o);
  EXPECT_EQ(picture(m0, 4, 4), (std::vector<std::string>{"....", ".##.", ".##.", "...."}));
  o.subpixel_bits = 1;  // (3, 3) .. (7, 7) halves = [1.5, 3.5]^2
  const std::vector<Ring<std::int32_t>> sq1 = {{{3, 3}, {7, 3}, {7, 7}, {3, 7}}};
  EXPECT_EQ(picture(ck::raster::coverage<ck::FixedKernel>(sq1, 4, 4, o), 4, 4),
            (std::vector<std::string>{"....", ".##.", ".##.", "...."}));
  o.subpixel_bits = 24;  // extreme grid: the same square
  const std::int32_t s = 1 << 23;
  const std::vector<Ring<std::int32_t>> sq24 = {
      {{3 * s, 3 * s}, {7 * s, 3 * s}, {7 * s, 7 * s}, {3 * s, 7 * s}}};
  EXPECT_EQ(picture(ck::raster::coverage<ck::FixedKernel>(sq24, 4, 4, o), 4, 4),
            (std::vector<std::string>{"....", ".##.", ".##.", "...."}));
  // Extreme coordinates of the fixed kernel's range |v| <= 2^31 - 1, 0 bits.
  o.subpixel_bits = 0;
  const std::int32_t m = std::numeric_limits<std::int32_t>::max(), n = -m;
  const std::vector<Ring<std::int32_t>> huge = {{{n, n}, {m, n}, {m, m}, {n, m}}};
  EXPECT_EQ(picture(ck::raster::coverage<ck::FixedKernel>(huge, 3, 2, o), 3, 2),
            (std::vector<std::string>{"###", "###"}));
}

TEST(RasterFill, BadInputIsRejected) {
  const std::vector<DRing> nan = {{{0, 0}, {1, std::nan("")}, {2, 0}}};
  try {
    ck::raster::coverage<ck::FloatKernel>(nan, 4, 4);
    FAIL() << "NaN accepted";
  } catch (const ck::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("ring 0 vertex 1 y"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ck::raster::coverage<ck::FloatKernel>(std::vector<DRing>{}, 0, 4), ck::InvalidInput);
  EXPECT_THROW(ck::raster::coverage<ck::FloatKernel>(std::vector<DRing>{}, 4, 65537),
               ck::InvalidInput);
  FillOptions o;
  o.subpixel_bits = 25;
  EXPECT_THROW(ck::raster::coverage<ck::FixedKernel>(std::vector<Ring<std::int32_t>>{}, 4, 4, o),
               ck::InvalidInput);
  // -2^31 is outside the fixed kernel's range |v| <= 2^31 - 1, as everywhere
  // else in the library (the fill used to accept it).
  o.subpixel_bits = 0;
  const std::int32_t lo = std::numeric_limits<std::int32_t>::min();
  const std::vector<Ring<std::int32_t>> bad = {{{0, 0}, {4, 0}, {4, lo}}};
  try {
    ck::raster::coverage<ck::FixedKernel>(bad, 4, 4, o);
    FAIL() << "-2^31 accepted";
  } catch (const ck::InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              "ring 0 vertex 2 y: coordinate -2147483648 is outside the fixed kernel range |v| "
              "<= 2^31 - 1");
  }
}

TEST(RasterFill, FramebufferFillThroughLogicOp) {
  ck::raster::Framebuffer fb(8, 8);
  fb.clear({255, 255, 0, 255});
  fb.set_logic_op(ck::raster::LogicOp::xor_);
  const std::vector<DRing> sq = {{{1.5, 1.5}, {5.5, 1.5}, {5.5, 5.5}, {1.5, 5.5}}};
  ck::raster::fill_rings<ck::FloatKernel>(fb, sq, {255, 0, 0, 0});
  EXPECT_EQ(fb.pixel(1, 1), (ck::raster::Rgba8{0, 255, 0, 255}));  // red XOR yellow
  EXPECT_EQ(fb.pixel(5, 5), (ck::raster::Rgba8{255, 255, 0, 255}));
  ck::raster::fill_rings<ck::FloatKernel>(fb, sq, {255, 0, 0, 0});  // XOR twice restores
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) EXPECT_EQ(fb.pixel(i, j), (ck::raster::Rgba8{255, 255, 0, 255}));
}

TEST(RasterFill, RuleNames) {
  for (auto f : {FillRule::even_odd, FillRule::nonzero, FillRule::positive, FillRule::negative})
    EXPECT_EQ(ck::raster::parse_fill_rule(to_string(f)), f);
  for (auto t : {TieRule::bottom_left, TieRule::top_left})
    EXPECT_EQ(ck::raster::parse_tie_rule(to_string(t)), t);
  EXPECT_EQ(ck::raster::parse_fill_rule("evenodd"), FillRule::even_odd);
  EXPECT_FALSE(ck::raster::parse_fill_rule("winding").has_value());
}
