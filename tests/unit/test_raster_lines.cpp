// DDA and Bresenham lines against an exact rational reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <tuple>
#include <vector>

#include "clipkit/core/error.hpp"
#include "clipkit/core/rational.hpp"
#include "clipkit/raster/line.hpp"
#include "raster_test_util.hpp"

namespace ck = clipkit;
namespace rs = clipkit::raster;
using ck::Rational;
using rs::Pixel;

namespace {

// The nearest integer to v by exact distance comparison; halfway goes to the
// larger integer (the documented tie rule).
std::int64_t nearest_ties_up(const Rational& v) {
  mpz_class f;
  mpz_fdiv_q(f.get_mpz_t(), v.get_num_mpz_t(), v.get_den_mpz_t());
  const Rational lo(f), hi(f + 1);
  const Rational dlo = v - lo, dhi = hi - v;  // both >= 0
  const mpz_class pick = dhi <= dlo ? mpz_class(f + 1) : f;
  return pick.get_si();
}

// The definition: at each major-axis step, the pixel nearest the ideal line.
std::vector<Pixel> reference_line(Pixel p0, Pixel p1) {
  const std::int64_t dx = std::int64_t(p1.x) - p0.x, dy = std::int64_t(p1.y) - p0.y;
  const bool x_major = std::llabs(dx) >= std::llabs(dy);
  const std::int64_t n = std::max(std::llabs(dx), std::llabs(dy));
  std::vector<Pixel> out;
  for (std::int64_t k = 0; k <= n; ++k) {
    const std::int64_t dmaj = x_major ? dx : dy, dmin = x_major ? dy : dx;
    const std::int64_t a = (x_major ? p0.x : p0.y) + (dmaj < 0 ? -k : k);
    Rational ideal = x_major ? Rational(p0.y) : Rational(p0.x);
    if (n > 0)
      ideal += Rational(mpz_class(static_cast<long>(k * dmin)), mpz_class(static_cast<long>(n)));
    const std::int64_t b = nearest_ties_up(ideal);
    out.push_back(x_major ? Pixel{static_cast<std::int32_t>(a), static_cast<std::int32_t>(b)}
                          : Pixel{static_cast<std::int32_t>(b), static_cast<std::int32_t>(a)});
  }
  return out;
}

std::vector<Pixel> dda(Pixel p0, Pixel p1) {
  return rs::dda_line(p0.x, p0.y, p1.x, p1.y);
}

// 8-connected, one pixel per major-axis step, exact endpoints.
void expect_well_formed(const std::vector<Pixel>& px, Pixel p0, Pixel p1) {
  const std::int64_t dx = std::int64_t(p1.x) - p0.x, dy = std::int64_t(p1.y) - p0.y;
  const bool x_major = std::llabs(dx) >= std::llabs(dy);
  ASSERT_EQ(px.size(), static_cast<std::size_t>(std::max(std::llabs(dx), std::llabs(dy)) + 1));
  EXPECT_EQ(px.front(), p0);
  EXPECT_EQ(px.back(), p1);
  for (std::size_t k = 1; k < px.size(); ++k) {
    const std::int64_t sx = std::int64_t(px[k].x) - px[k - 1].x;
    const std::int64_t sy = std::int64_t(px[k].y) - px[k - 1].y;
    EXPECT_LE(std::llabs(sx), 1);
    EXPECT_LE(std::llabs(sy), 1);
    // exactly one step along the major axis, in its direction
    if (x_major)
      EXPECT_EQ(sx, dx < 0 ? -1 : 1);
    else
      EXPECT_EQ(sy, dy < 0 ? -1 : 1);
  }
}

}  // namespace

// The seed's octant (0 <= slope <= 1) by hand: ideal y = 3k/8; k = 4 is the tie
// 1.5, which goes up to 2 (d = 0 is "not negative" in the seed's rule).
TEST(Bresenham, SeedOctantByHand) {
  const std::vector<Pixel> want{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2},
                                {5, 2}, {6, 2}, {7, 3}, {8, 3}};
  EXPECT_EQ(rs::bresenham_line({0, 0}, {8, 3}), want);
  EXPECT_EQ(dda({0, 0}, {8, 3}), want);
}

// Mirrored in y the tie -1.5 goes to the larger pixel, -1: the tie rule is in
// absolute window coordinates, so this is NOT the mirror image of the line above.
TEST(Bresenham, NegativeSlopeTieGoesToLargerY) {
  const std::vector<Pixel> want{{0, 0},  {1, 0},  {2, -1}, {3, -1}, {4, -1},
                                {5, -2}, {6, -2}, {7, -3}, {8, -3}};
  EXPECT_EQ(rs::bresenham_line({0, 0}, {8, -3}), want);
}

TEST(Bresenham, AllEightOctantsAxesAndDiagonals) {
  const std::vector<Pixel> ends{{8, 3},   {3, 8},  {-3, 8}, {-8, 3},   {-8, -3}, {-3, -8},  {3, -8},
                                {8, -3},  {9, 0},  {0, 9},  {-9, 0},   {0, -9},  {7, 7},    {-7, 7},
                                {-7, -7}, {7, -7}, {10, 5}, {-10, -5}, {5, 10},  {-5, -10}, {0, 0}};
  for (const Pixel o : {Pixel{0, 0}, Pixel{5, -3}, Pixel{-100, 37}})
    for (const Pixel e : ends) {
      const Pixel p1{o.x + e.x, o.y + e.y};
      const auto got = rs::bresenham_line(o, p1);
      EXPECT_EQ(got, reference_line(o, p1)) << o.x << "," << o.y << " -> " << p1.x << "," << p1.y;
      expect_well_formed(got, o, p1);
    }
  // axes and diagonals, spelled out
  EXPECT_EQ(rs::bresenham_line({2, 5}, {2, 1}),
            (std::vector<Pixel>{{2, 5}, {2, 4}, {2, 3}, {2, 2}, {2, 1}}));
  EXPECT_EQ(rs::bresenham_line({-1, 0}, {2, 0}),
            (std::vector<Pixel>{{-1, 0}, {0, 0}, {1, 0}, {2, 0}}));
  EXPECT_EQ(rs::bresenham_line({0, 0}, {-3, 3}),
            (std::vector<Pixel>{{0, 0}, {-1, 1}, {-2, 2}, {-3, 3}}));
  EXPECT_EQ(rs::bresenham_line({4, 4}, {4, 4}), (std::vector<Pixel>{{4, 4}}));
}

// Every endpoint pair on a small grid (all octants, all tie patterns).
TEST(Bresenham, ExhaustiveSmallGridMatchesExactReference) {
  for (int x0 = -3; x0 <= 3; x0 += 3)
    for (int y0 = -2; y0 <= 2; y0 += 2)
      for (int x1 = -12; x1 <= 12; ++x1)
        for (int y1 = -12; y1 <= 12; ++y1) {
          const Pixel p0{x0, y0}, p1{x1, y1};
          const auto got = rs::bresenham_line(p0, p1);
          ASSERT_EQ(got, reference_line(p0, p1)) << x0 << "," << y0 << " -> " << x1 << "," << y1;
          expect_well_formed(got, p0, p1);
        }
}

// The tie rule is direction independent, so the pixel set is the same both ways.
TEST(Bresenham, SamePixelSetInBothDirections) {
  std::mt19937 rng(6);
  std::uniform_int_distribution<int> c(-60, 60);
  int ties_seen = 0;
  for (int t = 0; t < 3000; ++t) {
    const Pixel p0{c(rng), c(rng)}, p1{c(rng), c(rng)};
    auto fwd = rs::bresenham_line(p0, p1);
    auto bwd = rs::bresenham_line(p1, p0);
    std::reverse(bwd.begin(), bwd.end());
    ASSERT_EQ(fwd, bwd) << p0.x << "," << p0.y << " -> " << p1.x << "," << p1.y;
    const int dx = std::abs(p1.x - p0.x), dy = std::abs(p1.y - p0.y);
    ties_seen += std::max(dx, dy) % 2 == 0 && std::min(dx, dy) % 2 == 1;
  }
  EXPECT_GT(ties_seen, 100);  // lines with exact halfway points were in the sample
}

TEST(Bresenham, NearTheInt32Limits) {
  const std::int32_t M = std::numeric_limits<std::int32_t>::max();
  const std::int32_t m = std::numeric_limits<std::int32_t>::min();
  const std::vector<std::pair<Pixel, Pixel>> cases{{{M - 1000, m}, {M, m + 777}},
                                                   {{m, M}, {m + 640, M - 1001}},
                                                   {{M, M}, {M - 300, M - 300}},
                                                   {{m, 0}, {m + 9, 0}}};
  for (const auto& [p0, p1] : cases) {
    const auto got = rs::bresenham_line(p0, p1);
    EXPECT_EQ(got, reference_line(p0, p1));
    expect_well_formed(got, p0, p1);
  }
}

// The seed's two figures: slope <= 1 stepped in x, slope > 1 stepped in y
// (with x and y swapped, the large-slope line has no gaps).
TEST(Dda, MatchesBresenhamOnTheSeedFigures) {
  const std::vector<std::pair<Pixel, Pixel>> cases{
      {{0, 0}, {10, 4}}, {{0, 0}, {4, 10}}, {{1, 1}, {12, 6}},  {{1, 1}, {6, 12}},
      {{0, 0}, {10, 1}}, {{0, 0}, {1, 10}}, {{0, 0}, {14, 1}},  {{3, 9}, {-8, 2}},
      {{5, 5}, {5, -5}}, {{-5, 0}, {5, 0}}, {{0, 0}, {-6, -6}}, {{2, -7}, {-4, 13}}};
  for (const auto& [p0, p1] : cases) {
    const auto d = dda(p0, p1);
    EXPECT_EQ(d, rs::bresenham_line(p0, p1))
        << p0.x << "," << p0.y << " -> " << p1.x << "," << p1.y;
    EXPECT_EQ(d, reference_line(p0, p1));
    expect_well_formed(d, p0, p1);
  }
  // slope > 1 really steps in y: one pixel per row
  const auto steep = dda({0, 0}, {4, 10});
  for (std::size_t k = 0; k < steep.size(); ++k) EXPECT_EQ(steep[k].y, static_cast<int>(k));
}

TEST(Dda, ExhaustiveSmallGridEqualsBresenham) {
  for (int x1 = -16; x1 <= 16; ++x1)
    for (int y1 = -16; y1 <= 16; ++y1)
      for (const Pixel p0 : {Pixel{0, 0}, Pixel{1, -1}}) {
        const Pixel p1{x1, y1};
        ASSERT_EQ(dda(p0, p1), rs::bresenham_line(p0, p1)) << x1 << "," << y1;
      }
}

// The textbook incremental DDA (y += m, then round) turns the exact tie at
// k = 7 on (0,0)-(14,1) into 0.4999999999999999 and picks the lower pixel;
// clipkit's DDA evaluates each y with a single rounding and gets the tie right.
TEST(Dda, IncrementalFloatSumWouldMissTheTie) {
  const double m = 1.0 / 14.0;
  double y = 0.0;
  for (int k = 1; k <= 7; ++k) y += m;
  EXPECT_LT(y, 0.5);
  EXPECT_EQ(std::floor(y + 0.5), 0.0);  // the naive loop's pixel
  const auto d = dda({0, 0}, {14, 1});
  EXPECT_EQ(d[7], (Pixel{7, 1}));  // the exact tie 1/2 goes up
  EXPECT_EQ(d, reference_line({0, 0}, {14, 1}));
}

// Long lines across the whole DDA range (|dx| |dy| close to 2^52, where the
// one-rounding argument is tightest), checked step by step against the exact
// definition, tracked as floor((2 k dmin + n) / (2 n)) with an exact remainder.
TEST(Dda, ExactAtTheEdgeOfItsRange) {
  const std::int32_t L = (1 << 25) - 1;
  const std::vector<std::pair<Pixel, Pixel>> cases{{{-L, -L}, {L - 1, L - 2}},
                                                   {{L, -L}, {-L + 2, L}}};
  for (const auto& [p0, p1] : cases) {
    const std::int64_t dx = std::int64_t(p1.x) - p0.x, dy = std::int64_t(p1.y) - p0.y;
    const bool x_major = std::llabs(dx) >= std::llabs(dy);
    const std::int64_t n = std::max(std::llabs(dx), std::llabs(dy));
    const std::int64_t dmin = x_major ? dy : dx, den = 2 * n;
    std::int64_t k = 0, bad = 0, q = 0, r = n;  // 2*0*dmin + n = q*den + r, 0 <= r < den
    const std::int64_t base = x_major ? p0.y : p0.x;
    rs::for_each_dda_pixel(p0.x, p0.y, p1.x, p1.y, [&](Pixel p) {
      bad += (x_major ? p.y : p.x) != base + q;
      r += 2 * dmin;  // next numerator
      while (r >= den) {
        r -= den;
        ++q;
      }
      while (r < 0) {
        r += den;
        --q;
      }
      ++k;
    });
    EXPECT_EQ(k, n + 1);
    EXPECT_EQ(bad, 0);
  }
}

TEST(Dda, RejectsEndpointsItCannotDecideExactly) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(rs::dda_line(nan, 0, 1, 1), ck::InvalidInput);
  EXPECT_THROW(rs::dda_line(0, 0, INFINITY, 1), ck::InvalidInput);
  EXPECT_THROW(rs::dda_line(0, 0.5, 1, 1), ck::InvalidInput);
  EXPECT_THROW(rs::dda_line(0, 0, 33554432.0, 1), ck::InvalidInput);
  try {
    rs::dda_line(0, 0, 1, 2.25);
    FAIL() << "no exception";
  } catch (const ck::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("y1 = 2.25"), std::string::npos) << e.what();
  }
}

// ---- OpenGL diamond-exit rule ----

namespace {

// The nearest-pixel line with the diamond rule's ties (towards the line moved
// left by eps): x-major: up iff dx dy > 0; y-major: towards smaller x.
std::vector<Pixel> reference_diamond_centres(Pixel p0, Pixel p1) {
  const std::int64_t dx = std::int64_t(p1.x) - p0.x, dy = std::int64_t(p1.y) - p0.y;
  const bool x_major = std::llabs(dx) >= std::llabs(dy);
  const std::int64_t n = std::max(std::llabs(dx), std::llabs(dy));
  std::vector<Pixel> out;
  for (std::int64_t k = 0; k < n; ++k) {  // the last pixel is not produced
    const std::int64_t dmaj = x_major ? dx : dy, dmin = x_major ? dy : dx;
    const std::int64_t a = (x_major ? p0.x : p0.y) + (dmaj < 0 ? -k : k);
    const Rational ideal =
        Rational(x_major ? p0.y : p0.x) +
        Rational(mpz_class(static_cast<long>(k * dmin)), mpz_class(static_cast<long>(n)));
    const bool ties_up = x_major && dx * dy > 0;
    mpz_class f;
    mpz_fdiv_q(f.get_mpz_t(), ideal.get_num_mpz_t(), ideal.get_den_mpz_t());
    const int c = cmp(Rational(ideal - Rational(f)), Rational(1, 2));
    const std::int64_t b = f.get_si() + (c > 0 || (c == 0 && ties_up) ? 1 : 0);
    out.push_back(x_major ? Pixel{static_cast<std::int32_t>(a), static_cast<std::int32_t>(b)}
                          : Pixel{static_cast<std::int32_t>(b), static_cast<std::int32_t>(a)});
  }
  return out;
}

Rational abs_q(const Rational& v) {
  return v < 0 ? Rational(-v) : v;
}

// Independent check: substitute a concrete tiny delta for eps and decide with
// rationals whether the perturbed segment meets the open diamond, via the
// minimum of the convex piecewise-linear |x(t) - xc| + |y(t) - yc| over
// t in [0, 1] (attained at an end or where x(t) = xc or y(t) = yc).
std::vector<Pixel> brute_force_diamond(std::int32_t xa, std::int32_t ya, std::int32_t xb,
                                       std::int32_t yb, int F) {
  const Rational unit(mpz_class(1) << F), delta(mpz_class(1), mpz_class(1) << 100);
  const Rational ax = Rational(xa) / unit - delta, ay = Rational(ya) / unit - delta * delta;
  const Rational bx = Rational(xb) / unit - delta, by = Rational(yb) / unit - delta * delta;
  const Rational dx = bx - ax, dy = by - ay, half(1, 2);
  const long x0 = std::min(xa, xb) >> F, x1 = std::max(xa, xb) >> F;
  const long y0 = std::min(ya, yb) >> F, y1 = std::max(ya, yb) >> F;
  std::vector<Pixel> out;
  for (long i = x0 - 2; i <= x1 + 2; ++i)
    for (long j = y0 - 2; j <= y1 + 2; ++j) {
      const Rational cx = Rational(i) + half, cy = Rational(j) + half;
      auto f = [&](const Rational& t) {
        return Rational(abs_q(Rational(ax + t * dx - cx)) + abs_q(Rational(ay + t * dy - cy)));
      };
      std::vector<Rational> ts{Rational(0), Rational(1)};
      if (dx != 0) ts.push_back((cx - ax) / dx);
      if (dy != 0) ts.push_back((cy - ay) / dy);
      bool meets = false;
      for (const Rational& t : ts)
        if (t >= 0 && t <= 1 && f(t) < half) meets = true;
      if (meets && !(f(Rational(1)) < half))
        out.push_back(Pixel{static_cast<std::int32_t>(i), static_cast<std::int32_t>(j)});
    }
  return out;
}

}  // namespace

TEST(DiamondExit, NegativeSlopeTieByHand) {
  // pixel centres (0.5, 0.5) -> (8.5, -2.5) with 4 fractional bits
  const auto got = rs::diamond_exit_line(8, 8, 8 * 16 + 8, -3 * 16 + 8, 4);
  const std::vector<Pixel> want{{0, 0},  {1, 0},  {2, -1}, {3, -1},
                                {4, -2}, {5, -2}, {6, -2}, {7, -3}};
  EXPECT_EQ(got, want);
  // the positive-slope tie goes up, as Bresenham's
  const auto up = rs::diamond_exit_line(8, 8, 8 * 16 + 8, 3 * 16 + 8, 4);
  auto bres = rs::bresenham_line({0, 0}, {8, 3});
  bres.pop_back();
  EXPECT_EQ(up, bres);
}

TEST(DiamondExit, PixelCentresGiveTheNearestLineWithoutItsLastPixel) {
  for (const int F : {1, 4, 8})  // centres (2p + 1) 2^(F-1) need F >= 1
    for (const Pixel p0 : {Pixel{0, 0}, Pixel{-3, 2}})
      for (int x1 = -12; x1 <= 12; ++x1)
        for (int y1 = -12; y1 <= 12; ++y1) {
          const Pixel p1{x1, y1};
          auto centre = [&](std::int32_t p) { return (2 * p + 1) * (1 << (F - 1)); };
          ASSERT_EQ(
              rs::diamond_exit_line(centre(p0.x), centre(p0.y), centre(p1.x), centre(p1.y), F),
              reference_diamond_centres(p0, p1))
              << F << ": " << p0.x << "," << p0.y << " -> " << x1 << "," << y1;
        }
}

TEST(DiamondExit, MatchesAnIndependentExactEvaluation) {
  std::mt19937 rng(31);
  for (const int F : {0, 2, 3}) {
    std::uniform_int_distribution<int> c(-6 << F, 6 << F);
    for (int t = 0; t < 400; ++t) {
      const std::int32_t xa = c(rng), ya = c(rng);
      // every fourth case on a pixel centre / corner / edge midpoint lattice
      const std::int32_t xb = t % 4 == 0 ? xa + (c(rng) & ~((1 << F) - 1)) : c(rng);
      const std::int32_t yb = t % 4 == 0 ? ya + (c(rng) & ~((1 << F) - 1)) : c(rng);
      auto got = rs::diamond_exit_line(xa, ya, xb, yb, F);
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got, brute_force_diamond(xa, ya, xb, yb, F))
          << "F " << F << ": " << xa << "," << ya << " -> " << xb << "," << yb;
    }
  }
}

TEST(DiamondExit, OnePixelPerMajorStepAndSplitSegmentsShareNothing) {
  std::mt19937 rng(77);
  const int F = 8;
  std::uniform_int_distribution<int> c(-5000, 5000);
  for (int t = 0; t < 500; ++t) {
    const std::int32_t xa = c(rng), ya = c(rng);
    const std::int32_t qx = c(rng) / 4, qy = c(rng) / 4;  // C - A = 4 (qx, qy)
    const std::int32_t xc = xa + 4 * qx, yc = ya + 4 * qy;
    const auto whole = rs::diamond_exit_line(xa, ya, xc, yc, F);
    const bool x_major = std::abs(qx) >= std::abs(qy);
    for (std::size_t k = 1; k < whole.size(); ++k) {
      const int dmaj = x_major ? whole[k].x - whole[k - 1].x : whole[k].y - whole[k - 1].y;
      const int dmin = x_major ? whole[k].y - whole[k - 1].y : whole[k].x - whole[k - 1].x;
      ASSERT_EQ(dmaj, (x_major ? qx : qy) < 0 ? -1 : 1) << t;  // one per column / row, in order
      ASSERT_LE(std::abs(dmin), 1) << t;                       // 8-connected
    }
    // split at B = A + k (C - A) / 4: the pieces concatenate to the whole
    const std::int32_t k = 1 + t % 3;
    const std::int32_t xb = xa + k * qx, yb = ya + k * qy;
    auto first = rs::diamond_exit_line(xa, ya, xb, yb, F);
    const auto second = rs::diamond_exit_line(xb, yb, xc, yc, F);
    first.insert(first.end(), second.begin(), second.end());
    ASSERT_EQ(first, whole) << t;
  }
}

TEST(DiamondExit, DegenerateAndBadInput) {
  EXPECT_TRUE(rs::diamond_exit_line(40, 40, 40, 40, 4).empty());  // zero length: nothing
  EXPECT_THROW(rs::diamond_exit_line(0, 0, 1, 1, 17), ck::InvalidInput);
  EXPECT_THROW(rs::diamond_exit_line(0, 0, 1, 1, -1), ck::InvalidInput);
  EXPECT_THROW(rs::diamond_exit_line(std::numeric_limits<std::int32_t>::max(), 0, 0, 0, 0),
               ck::InvalidInput);
  // near the int32 limits the 128-bit predicates still agree with the rationals
  const std::int32_t M = std::numeric_limits<std::int32_t>::max();
  const std::int32_t m = std::numeric_limits<std::int32_t>::min();
  for (const auto& [a, b, F] : {std::tuple{Pixel{M - 2, m + 2}, Pixel{M - 40, m + 30}, 0},
                                std::tuple{Pixel{M, m}, Pixel{M - 1000, m + 300}, 8},
                                std::tuple{Pixel{m, M}, Pixel{m + 77, M - 500}, 4}}) {
    auto got = rs::diamond_exit_line(a.x, a.y, b.x, b.y, F);
    EXPECT_FALSE(got.empty());
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, brute_force_diamond(a.x, a.y, b.x, b.y, F));
  }
}

// ---- styled lines: colour interpolation and stipple ----

TEST(RasterLineStyle, ColourInterpolationIsExactNearestTiesToEven) {
  clipkit::raster::Framebuffer fb(4, 1);
  clipkit::raster::LineStyle st;
  st.c0 = {0, 0, 10, 255};
  st.c1 = {1, 3, 20, 255};
  std::uint32_t counter = 0;
  const std::vector<clipkit::raster::Pixel> three = {{0, 0}, {1, 0}, {2, 0}};
  EXPECT_EQ(clipkit::raster::draw_fragments(fb, three, st, counter), 3u);
  // Middle fragment: r = 1/2 -> 0 (even), g = 3/2 -> 2 (even), b = 15.
  EXPECT_EQ(fb.pixel(0, 0), (clipkit::raster::Rgba8{0, 0, 10, 255}));
  EXPECT_EQ(fb.pixel(1, 0), (clipkit::raster::Rgba8{0, 2, 15, 255}));
  EXPECT_EQ(fb.pixel(2, 0), (clipkit::raster::Rgba8{1, 3, 20, 255}));
  EXPECT_EQ(counter, 3u);
  // A single fragment gets c0.
  const std::vector<clipkit::raster::Pixel> one = {{3, 0}};
  clipkit::raster::draw_fragments(fb, one, st, counter);
  EXPECT_EQ(fb.pixel(3, 0), st.c0);
}

TEST(RasterLineStyle, StippleFollowsGlLineStipple) {
  const auto line = clipkit::raster::bresenham_line({0, 0}, {39, 0});  // 40 fragments
  clipkit::raster::LineStyle st;
  st.c0 = st.c1 = {255, 255, 255, 255};
  st.stipple.pattern = 0x0F0F;  // 4 on, 4 off
  st.stipple.factor = 3;        // 12 on, 12 off
  clipkit::raster::Framebuffer fb(40, 1);
  std::uint32_t counter = 0;
  const std::size_t n = clipkit::raster::draw_fragments(fb, line, st, counter);
  std::size_t on = 0;
  for (int i = 0; i < 40; ++i) {
    const bool want = ((i / 3) % 8) < 4;
    EXPECT_EQ(fb.pixel(i, 0).r == 255, want) << i;
    on += want;
  }
  EXPECT_EQ(n, on);
  // The counter carries over to the next segment of a strip: fragment 40 is
  // bit (40 / 3) % 16 = 13 of 0x0F0F, clear, so it is not drawn; a new strip
  // (counter 0, bit 0, set) draws it.
  clipkit::raster::Framebuffer fb2(1, 1);
  EXPECT_EQ(clipkit::raster::draw_fragments(fb2, {{0, 0}}, st, counter), 0u);
  EXPECT_EQ(counter, 41u);
  std::uint32_t fresh = 0;
  EXPECT_EQ(clipkit::raster::draw_fragments(fb2, {{0, 0}}, st, fresh), 1u);
  // Clipped fragments count for the pattern but are not written.
  std::uint32_t c2 = 0;
  clipkit::raster::Framebuffer fb3(2, 1);
  EXPECT_EQ(clipkit::raster::draw_fragments(fb3, line, st, c2), 2u);  // pixels 0 and 1 only
  EXPECT_EQ(c2, 40u);
  st.stipple.factor = 0;
  EXPECT_THROW(clipkit::raster::draw_fragments(fb3, line, st, c2), clipkit::InvalidInput);
}

TEST(RasterLineStyle, XorTwiceRestores) {
  std::mt19937 rng(7);
  auto fb = clipkit::raster::test::random_framebuffer(16, 16, rng);
  const auto before = fb;
  fb.set_logic_op(clipkit::raster::LogicOp::xor_);
  clipkit::raster::LineStyle st;
  st.c0 = {255, 0, 17, 3};
  st.c1 = {0, 255, 200, 90};
  st.stipple.pattern = 0x3C5A;
  const auto line = clipkit::raster::bresenham_line({-3, 2}, {19, 13});
  for (int pass = 0; pass < 2; ++pass) {
    std::uint32_t counter = 5;
    clipkit::raster::draw_fragments(fb, line, st, counter);
  }
  EXPECT_EQ(fb, before);
}
