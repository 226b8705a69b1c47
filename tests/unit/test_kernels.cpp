// Kernel predicates and constructions on the inputs that break naive code.
#include <gtest/gtest.h>

#include <cmath>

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
