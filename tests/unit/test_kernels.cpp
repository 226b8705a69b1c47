// Kernel predicates and constructions on the inputs that break naive code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "clipkit/core/kernel.hpp"

namespace ck = clipkit;
using ck::Rational;

namespace {
Rational q(double v) {
  return ck::rational_from_double(v);
}

int exact_orient(const ck::Point2<double>& a, const ck::Point2<double>& b,
                 const ck::Point2<double>& c) {
  const Rational v = (q(b.x) - q(a.x)) * (q(c.y) - q(a.y)) - (q(b.y) - q(a.y)) * (q(c.x) - q(a.x));
  return sgn(v);
}
}  // namespace

// Kettner et al.'s classic picture: orient((0.5 + i u, 0.5 + j u), (12, 12),
// (24, 24)) evaluated in plain double gives a noisy mixture of signs.
TEST(FloatOrient, ExactOnTheNearlyCollinearGrid) {
  using K = ck::FloatKernel;
  const double u = std::ldexp(1.0, -53);
  int disagreements_naive = 0;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const K::Point a{0.5 + i * u, 0.5 + j * u}, b{12, 12}, c{24, 24};
      const int want = exact_orient(a, b, c);
      EXPECT_EQ(ck::orient<K>(a, b, c), want) << i << " " << j;
      const double naive = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
      disagreements_naive += ((naive > 0) - (naive < 0)) != want;
    }
  EXPECT_GT(disagreements_naive, 0);  // the grid really is adversarial
}

TEST(FloatOrient, TinyAndHugeMagnitudes) {
  using K = ck::FloatKernel;
  const double t = std::ldexp(1.0, -200), h = std::ldexp(1.0, 200);
  EXPECT_EQ(ck::orient<K>({0, 0}, {t, 0}, {0, t}), 1);
  EXPECT_EQ(ck::orient<K>({0, 0}, {h, 0}, {0, -h}), -1);
  EXPECT_EQ(ck::orient<K>({-h, -h}, {h, h}, {t, t}), 0);
  EXPECT_EQ(ck::orient<K>({-h, -h}, {h, h}, {t, 0}), -1);
  EXPECT_EQ(ck::orient<K>({1, 1}, {1 + std::ldexp(1.0, -52), 1}, {1, 1 + std::ldexp(1.0, -52)}), 1);
}

TEST(FixedOrient, FullInt32RangeIsExact) {
  using K = ck::FixedKernel;
  const std::int32_t M = 2147483647;
  EXPECT_EQ(ck::orient<K>({-M, -M}, {M, M}, {M - 1, M}), 1);
  EXPECT_EQ(ck::orient<K>({-M, -M}, {M, M}, {M, M - 1}), -1);
  EXPECT_EQ(ck::orient<K>({-M, -M}, {M, M}, {0, 0}), 0);
  EXPECT_EQ(ck::orient<K>({-M, M}, {M, -M}, {M, M}), 1);
}

// When the fast interpolation cannot certify its 4-ulp bound, the exact
// expansion path must still be within the bound (it is within 1 ulp).
TEST(FloatConstruction, YAtXFallbackIsAccurate) {
  using K = ck::FloatKernel;
  const double h = std::ldexp(1.0, 100);
  const K::Point p{0, -h}, r{1, h};
  for (double x : {0.3, 0.1, 0.7, 0.49999999999999994, 1.0 / 3}) {
    const double y = K::y_at_x(p, r, x);
    const Rational exact = q(p.y) + (q(x) - q(p.x)) * (q(r.y) - q(p.y)) / (q(r.x) - q(p.x));
    const Rational err = abs(Rational(q(y) - exact));
    EXPECT_LE(err, q(std::ldexp(h, -52))) << x;          // 1 ulp of M
    EXPECT_EQ(K::y_at_x({r.x, r.y}, {p.x, p.y}, x), y);  // direction-independent
  }
}

TEST(FloatConstruction, RepresentableResultsAreExact) {
  using K = ck::FloatKernel;
  // The line through (0, 0) and (3, 1) at x = 1.5 has y = 0.5 exactly.
  EXPECT_EQ(K::y_at_x({0, 0}, {3, 1}, 1.5), 0.5);
  EXPECT_EQ(K::x_at_y({0, 0}, {3, 1}, 0.5), 1.5);
  // General line intersection that lands on a representable point.
  const auto x = K::intersect_lines({0, 0}, {4, 4}, {0, 4}, {4, 0});
  EXPECT_EQ(x, (K::Point{2, 2}));
  EXPECT_EQ(K::param_line({0, 0}, {4, 4}, {0, 4}, {4, 0}), 0.5);
}

// crossing_point (the polygon clipper's convex-window vertices): within
// 4 ulp(m) of the exact crossing, m the largest magnitude of the four points,
// on random segments across random slanted lines at several scales,
// including nearly parallel ones (where the fast path must give up), and
// equal to intersect_lines where the crossing is a double.
TEST(FloatConstruction, CrossingPointIsWithinFourUlps) {
  using K = ck::FloatKernel;
  using E = ck::ExactKernel;
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> unit(-1, 1);
  int checked = 0;
  for (int i = 0; i < 200000; ++i) {
    const double scale = std::ldexp(1.0, static_cast<int>(rng() % 200) - 100);
    K::Point a{unit(rng) * scale, unit(rng) * scale}, b{unit(rng) * scale, unit(rng) * scale};
    K::Point p{unit(rng) * scale, unit(rng) * scale}, q{unit(rng) * scale, unit(rng) * scale};
    if (i % 4 == 0) {  // nearly parallel to ab, across it
      const double e = std::ldexp(unit(rng), -static_cast<int>(rng() % 50));
      p = {a.x + (b.x - a.x) * 0.25, a.y + (b.y - a.y) * 0.25 + e * scale};
      q = {a.x + (b.x - a.x) * 0.75, a.y + (b.y - a.y) * 0.75 - e * scale};
    }
    if (a.x == b.x || a.y == b.y) continue;
    const int sp = ck::orient<K>(a, b, p), sq = ck::orient<K>(a, b, q);
    const int sa = ck::orient<K>(p, q, a), sb = ck::orient<K>(p, q, b);
    // The polygon clipper's use: pq crosses the window edge ab.
    if (sp == 0 || sq == 0 || sp == sq || sa == 0 || sb == 0 || sa == sb) continue;
    auto ex = [](const K::Point& v) { return E::Point{Rational(v.x), Rational(v.y)}; };
    const E::Point want = E::intersect_lines(ex(p), ex(q), ex(a), ex(b));
    const K::Point got = K::crossing_point(p, q, a, b);
    const double m = std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(q.x), std::fabs(q.y),
                               std::fabs(a.x), std::fabs(a.y), std::fabs(b.x), std::fabs(b.y)});
    const Rational lim(4 * (std::nextafter(m, HUGE_VAL) - m));
    ASSERT_LE(abs(Rational(Rational(got.x) - want.x)), lim)
        << i << " p " << p.x << "," << p.y << " q " << q.x << "," << q.y << " a " << a.x << ","
        << a.y << " b " << b.x << "," << b.y << " got " << got.x << "," << got.y << " want "
        << want.x.get_d() << "," << want.y.get_d() << " via intersect_lines "
        << K::intersect_lines(p, q, a, b).x;
    ASSERT_LE(abs(Rational(Rational(got.y) - want.y)), lim) << i;
    ++checked;
  }
  EXPECT_GT(checked, 30000);
  const auto x = K::crossing_point({0, 0}, {4, 4}, {0, 4}, {4, 0});
  EXPECT_EQ(x, (K::Point{2, 2}));
}

TEST(FixedConstruction, RoundsExactValueTiesToEven) {
  using K = ck::FixedKernel;
  // Line (0,0)-(4,1): y at x = 2 is 1/2 -> 0 (even); at x = 6... use (0,0)-(4,3): y(2) = 3/2 -> 2.
  EXPECT_EQ(K::y_at_x({0, 0}, {4, 1}, 2), 0);
  EXPECT_EQ(K::y_at_x({0, 0}, {4, 3}, 2), 2);
  EXPECT_EQ(K::y_at_x({0, 0}, {4, -3}, 2), -2);
  EXPECT_EQ(K::y_at_x({0, 0}, {3, 1}, 1), 0);  // 1/3 -> 0
  EXPECT_EQ(K::y_at_x({0, 0}, {3, 2}, 1), 1);  // 2/3 -> 1
  // Extreme coordinates: intermediate products need 128 bits.
  const std::int32_t M = 2147483647;
  EXPECT_EQ(K::y_at_x({-M, -M}, {M, M}, 5), 5);
  EXPECT_EQ(K::intersect_lines({-M, -M}, {M, M}, {-M, M}, {M, -M}), (K::Point{0, 0}));
}

TEST(Homogeneous, PlaneParameterOrderingIsExact) {
  using K = ck::FloatKernel;
  // Segment crossing x = -w (plane 0) and y = -w (plane 2) at the same t = 1/2.
  const K::HP a{-3, -3, 0, 1}, b{1, 1, 0, 1};
  EXPECT_EQ(ck::plane_param_det<K>(a, b, 0, 2), 0);
  const K::HP c{-3, -3 + std::ldexp(1.0, -50), 0, 1};
  EXPECT_NE(ck::plane_param_det<K>(c, b, 0, 2), 0);
}
