// Lines clipped to the framebuffer before stepping (issue 17, item 5): the
// clipped lines must give exactly the full lines' fragments inside the
// framebuffer, with the same indices, colours and stipple bits.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "clipkit/core/error.hpp"
#include "clipkit/core/rational.hpp"
#include "clipkit/raster/line.hpp"

namespace ck = clipkit;
namespace rs = clipkit::raster;
using rs::Pixel;

namespace {

enum class Alg { bresenham, dda, diamond };

// The full line restricted to the framebuffer, with indices: the reference.
rs::ClippedLine restrict_full(const std::vector<Pixel>& full, int w, int h) {
  rs::ClippedLine out;
  out.count = full.size();
  for (std::size_t k = 0; k < full.size(); ++k)
    if (full[k].x >= 0 && full[k].y >= 0 && full[k].x < w && full[k].y < h) {
      out.pixels.push_back(full[k]);
      out.index.push_back(k);
    }
  return out;
}

std::vector<Pixel> full_line(Alg alg, Pixel a, Pixel b, int F) {
  switch (alg) {
    case Alg::bresenham:
      return rs::bresenham_line(a, b);
    case Alg::dda:
      return rs::dda_line(a.x, a.y, b.x, b.y);
    case Alg::diamond:
      return rs::diamond_exit_line(a.x, a.y, b.x, b.y, F);
  }
  return {};
}

rs::ClippedLine clipped_line(Alg alg, Pixel a, Pixel b, int F, int w, int h) {
  switch (alg) {
    case Alg::bresenham:
      return rs::bresenham_line_in(a, b, w, h);
    case Alg::dda:
      return rs::dda_line_in(a.x, a.y, b.x, b.y, w, h);
    case Alg::diamond:
      return rs::diamond_exit_line_in(a.x, a.y, b.x, b.y, F, w, h);
  }
  return {};
}

void expect_same(const rs::ClippedLine& want, const rs::ClippedLine& got, const char* what, Pixel a,
                 Pixel b, int F, int w, int h) {
  const auto ctx = [&] {
    return ::testing::Message() << what << " (" << a.x << "," << a.y << ") -> (" << b.x << ","
                                << b.y << ") F=" << F << " fb " << w << "x" << h;
  };
  ASSERT_EQ(got.count, want.count) << ctx();
  ASSERT_EQ(got.pixels, want.pixels) << ctx();
  ASSERT_EQ(got.index, want.index) << ctx();
}

// Endpoints biased to the cases that matter: inside, on the framebuffer's
// border rows and columns (and one outside them), near and far outside,
// sharing a coordinate (horizontal, vertical), diagonals.
struct LineGen {
  std::mt19937_64 rng;
  explicit LineGen(std::uint64_t seed) : rng(seed) {}
  std::int64_t uniform(std::int64_t lo, std::int64_t hi) {
    return std::uniform_int_distribution<std::int64_t>(lo, hi)(rng);
  }
  std::int32_t coord(int size, std::int64_t far) {
    switch (uniform(0, 5)) {
      case 0:
        return static_cast<std::int32_t>(uniform(0, size - 1));
      case 1: {
        const std::int32_t border[] = {-1, 0, size - 1, size};
        return border[uniform(0, 3)];
      }
      case 2:
        return static_cast<std::int32_t>(uniform(-3 * size, 4 * size));
      default:
        return static_cast<std::int32_t>(uniform(-far, far));
    }
  }
  void line(int w, int h, std::int64_t far, Pixel& a, Pixel& b) {
    a = {coord(w, far), coord(h, far)};
    b = {coord(w, far), coord(h, far)};
    switch (uniform(0, 5)) {
      case 0:
        b.y = a.y;  // horizontal
        break;
      case 1:
        b.x = a.x;  // vertical
        break;
      case 2: {  // diagonal through a
        const std::int64_t d = uniform(-far, far);
        const std::int64_t sy = uniform(0, 1) ? 1 : -1;
        b = {static_cast<std::int32_t>(a.x + d), static_cast<std::int32_t>(a.y + sy * d)};
        break;
      }
      default:
        break;
    }
  }
};

void check_random_lines(Alg alg, std::uint64_t seed, int cases, std::int64_t far) {
  LineGen g(seed);
  for (int c = 0; c < cases; ++c) {
    const int w = static_cast<int>(g.uniform(1, 24)), h = static_cast<int>(g.uniform(1, 24));
    const int F = alg == Alg::diamond ? static_cast<int>(g.uniform(0, 6)) : 0;
    Pixel a, b;
    // The diamond rule takes subpixel coordinates: scale the pixel positions
    // and add a random fraction (or none: centres, corners).
    g.line(w, h, far, a, b);
    if (alg == Alg::diamond) {
      const std::int64_t one = std::int64_t(1) << F;
      auto sub = [&](std::int32_t v) {
        const std::int64_t frac[] = {0, one / 2, g.uniform(0, one - 1)};
        return static_cast<std::int32_t>(v * one + frac[g.uniform(0, 2)]);
      };
      a = {sub(a.x), sub(a.y)};
      b = {sub(b.x), sub(b.y)};
    }
    expect_same(restrict_full(full_line(alg, a, b, F), w, h), clipped_line(alg, a, b, F, w, h),
                "random", a, b, F, w, h);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

}  // namespace

TEST(RasterLinesClipped, BresenhamEqualsFullSteppingInsideTheFramebuffer) {
  check_random_lines(Alg::bresenham, 1, 20000, 60);
  check_random_lines(Alg::bresenham, 2, 3000, 100000);
}

TEST(RasterLinesClipped, DdaEqualsFullSteppingInsideTheFramebuffer) {
  check_random_lines(Alg::dda, 3, 20000, 60);
  check_random_lines(Alg::dda, 4, 3000, 100000);
}

TEST(RasterLinesClipped, DiamondExitEqualsFullSteppingInsideTheFramebuffer) {
  check_random_lines(Alg::diamond, 5, 20000, 60);
  check_random_lines(Alg::diamond, 6, 1000, 20000);
}

TEST(RasterLinesClipped, EveryEndpointPairOnASmallGrid) {
  // All segments between points of a grid around a 5 x 4 framebuffer, so
  // every entry and exit through edges and corners is seen, every octant.
  for (const Alg alg : {Alg::bresenham, Alg::dda, Alg::diamond})
    for (int ax = -3; ax <= 8; ++ax)
      for (int ay = -3; ay <= 7; ++ay)
        for (int bx = -3; bx <= 8; ++bx)
          for (int by = -3; by <= 7; ++by) {
            const int F = alg == Alg::diamond ? 1 : 0;  // diamond: half-pixel positions
            const Pixel a{ax, ay}, b{bx, by};
            expect_same(restrict_full(full_line(alg, a, b, F), 5, 4),
                        clipped_line(alg, a, b, F, 5, 4), "grid", a, b, F, 5, 4);
            if (HasFatalFailure()) return;
          }
}

TEST(RasterLinesClipped, LongLinesCostTheirVisiblePixels) {
  // Lines across the whole int32 range: stepping them would take 2^32 steps;
  // the visible pixels are those of the definition (docs/ALGORITHMS.md §11),
  // evaluated here exactly at each visible column without stepping.
  const std::int32_t M = std::numeric_limits<std::int32_t>::max();
  const std::int32_t m = std::numeric_limits<std::int32_t>::min();
  for (const auto& [a, b] :
       {std::pair{Pixel{m, -7}, Pixel{M, 20}}, std::pair{Pixel{M, 3}, Pixel{m, 3}},
        std::pair{Pixel{-1000000000, -999999990}, Pixel{1000000000, 1000000010}},
        std::pair{Pixel{m + 1, m + 1}, Pixel{M, M}}}) {
    const int w = 16, h = 12;
    const auto got = rs::bresenham_line_in(a, b, w, h);
    const std::int64_t dx = std::int64_t(b.x) - a.x, dy = std::int64_t(b.y) - a.y;
    ASSERT_GE(std::llabs(dx), std::llabs(dy));
    const std::int64_t n = std::llabs(dx);
    EXPECT_EQ(got.count, static_cast<std::uint64_t>(n) + 1);
    rs::ClippedLine want;
    for (std::int64_t c = 0; c < w; ++c) {
      const std::int64_t x = dx > 0 ? c : w - 1 - c;  // in drawing order
      const std::int64_t k = dx > 0 ? x - a.x : a.x - x;
      if (k < 0 || k > n) continue;
      // nearest integer to a.y + k dy / n, ties to the larger
      mpz_class num = mpz_class(static_cast<long>(a.y)) * static_cast<long>(n);
      num += mpz_class(static_cast<long>(k)) * static_cast<long>(dy);
      mpz_class y;
      num = 2 * num + n;
      const mpz_class den(static_cast<long>(2 * n));
      mpz_fdiv_q(y.get_mpz_t(), num.get_mpz_t(), den.get_mpz_t());
      if (y >= 0 && y < h) {
        want.pixels.push_back(
            {static_cast<std::int32_t>(x), static_cast<std::int32_t>(y.get_si())});
        want.index.push_back(static_cast<std::uint64_t>(k));
      }
    }
    EXPECT_EQ(got.pixels, want.pixels) << a.x << "," << a.y;
    EXPECT_EQ(got.index, want.index);
  }
  // The diamond rule and the DDA on long lines finish (their full lines are
  // checked against stepping above) and produce one fragment per column.
  const auto d = rs::diamond_exit_line_in(m + 8, 5 * 16 + 3, M - 8, 7 * 16 + 11, 4, 16, 12);
  EXPECT_EQ(d.pixels.size(), 16u);
  const auto dd = rs::dda_line_in(-33554431, 4, 33554431, 6, 16, 12);
  EXPECT_EQ(dd.count, 2u * 33554431 + 1);
  EXPECT_EQ(dd.pixels.size(), 16u);
}

TEST(RasterLinesClipped, StripsDrawAsTheSteppedFragments) {
  // Polylines with colour interpolation and stipple: the clipped strip
  // (append_segment, draw_fragments(ClippedLine)) writes the same pixels,
  // returns the same count and leaves the same stipple counter as drawing
  // every stepped fragment (shared vertices once for Bresenham and DDA).
  LineGen g(11);
  for (int c = 0; c < 3000; ++c) {
    const Alg alg = static_cast<Alg>(g.uniform(0, 2));
    const int w = static_cast<int>(g.uniform(1, 20)), h = static_cast<int>(g.uniform(1, 20));
    const int F = alg == Alg::diamond ? static_cast<int>(g.uniform(0, 3)) : 0;
    const std::int64_t far = g.uniform(0, 1) ? 40 : 3000;
    std::vector<Pixel> pts(static_cast<std::size_t>(g.uniform(2, 5)));
    for (auto& p : pts) {
      p = {g.coord(w, far), g.coord(h, far)};
      if (alg == Alg::diamond) p = {p.x << F, p.y << F};
    }
    std::vector<Pixel> full;
    rs::ClippedLine strip;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const bool drop = alg != Alg::diamond && i > 0;
      const auto seg = full_line(alg, pts[i], pts[i + 1], F);
      full.insert(full.end(), seg.begin() + (drop ? 1 : 0), seg.end());
      rs::append_segment(strip, clipped_line(alg, pts[i], pts[i + 1], F, w, h), drop);
    }
    ASSERT_EQ(strip.count, full.size());
    rs::LineStyle st;
    st.c0 = {static_cast<std::uint8_t>(g.uniform(0, 255)), 0, 255,
             static_cast<std::uint8_t>(g.uniform(0, 255))};
    st.c1 = {7, static_cast<std::uint8_t>(g.uniform(0, 255)), 0, 255};
    st.stipple.pattern = static_cast<std::uint16_t>(g.uniform(0, 0xFFFF));
    st.stipple.factor = static_cast<int>(g.uniform(1, 256));
    // near 2^32 the counter wraps: both must wrap alike
    const std::uint32_t start =
        g.uniform(0, 1) ? 0u : static_cast<std::uint32_t>(g.uniform(0, 0xFFFFFFFF));
    rs::Framebuffer want(w, h), got(w, h);
    std::uint32_t cw = start, cg = start;
    const std::size_t nw = rs::draw_fragments(want, full, st, cw);
    const std::size_t ng = rs::draw_fragments(got, strip, st, cg);
    ASSERT_EQ(ng, nw) << c;
    ASSERT_EQ(cg, cw) << c;
    ASSERT_TRUE(got == want) << c;
  }
}

TEST(RasterLinesClipped, InvalidInputAsTheFullLines) {
  EXPECT_THROW(rs::dda_line_in(0, 0, 33554432.0, 1, 4, 4), ck::InvalidInput);
  EXPECT_THROW(rs::diamond_exit_line_in(0, 0, 1, 1, 17, 4, 4), ck::InvalidInput);
  EXPECT_THROW(rs::diamond_exit_line_in(std::numeric_limits<std::int32_t>::max(), 0, 0, 0, 0, 4, 4),
               ck::InvalidInput);
  EXPECT_TRUE(rs::diamond_exit_line_in(40, 40, 40, 40, 4, 8, 8).pixels.empty());
  EXPECT_EQ(rs::diamond_exit_line_in(40, 40, 40, 40, 4, 8, 8).count, 0u);
  const auto one = rs::bresenham_line_in({2, 2}, {2, 2}, 4, 4);
  EXPECT_EQ(one.count, 1u);
  EXPECT_EQ(one.pixels, (std::vector<Pixel>{{2, 2}}));
  EXPECT_TRUE(rs::bresenham_line_in({9, 9}, {9, 9}, 4, 4).pixels.empty());
}
