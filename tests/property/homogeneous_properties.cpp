// The homogeneous orientation (clipkit/core/homogeneous.hpp) against GMP
// rationals: for points with components of every size up to the bound,
// collinear triples built exactly (a point on the line of two others, the
// crossing of two segments with integer ends), and the round trip from
// canonical rationals (to_hom).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <optional>

#include "clipkit/core/homogeneous.hpp"
#include "clipkit/core/kernel.hpp"

namespace ck = clipkit;

namespace {

// A signed integer of up to `bits` bits (bits <= 125), biased towards both
// extremes and small values.
ck::int128 gen_int(int bits, bool positive) {
  const int b = *rc::gen::inRange(0, bits + 1);
  ck::uint128 m = 0;
  for (int i = 0; i < b; i += 32)
    m = (m << 32) | static_cast<std::uint32_t>(*rc::gen::arbitrary<std::uint32_t>());
  if (b < 128) m &= (static_cast<ck::uint128>(1) << b) - 1;
  if (*rc::gen::inRange(0, 8) == 0) m = b == 0 ? 0 : (static_cast<ck::uint128>(1) << b) - 1;
  auto v = static_cast<ck::int128>(m);
  if (positive) return v == 0 ? 1 : v;
  return *rc::gen::arbitrary<bool>() ? -v : v;
}

ck::HomPoint gen_hom(int bits) {
  return {gen_int(bits, false), gen_int(bits, false), gen_int(bits, true)};
}

ck::Rational q(ck::int128 n, ck::int128 d) {
  ck::Rational r(ck::mpz_from_int128(n), ck::mpz_from_int128(d));
  r.canonicalize();
  return r;
}

ck::Point2<ck::Rational> rational(const ck::HomPoint& p) {
  return {q(p.x, p.d), q(p.y, p.d)};
}

int reference(const ck::HomPoint& a, const ck::HomPoint& b, const ck::HomPoint& c) {
  return ck::orient<ck::ExactKernel>(rational(a), rational(b), rational(c));
}

}  // namespace

RC_GTEST_PROP(Homogeneous, orientation_equals_rationals, ()) {
  const int bits = *rc::gen::element(1, 8, 40, 63, 64, 65, 100, 124, 125);
  const ck::HomPoint a = gen_hom(bits), b = gen_hom(bits), c = gen_hom(bits);
  RC_ASSERT(ck::orient_hom(a, b, c) == reference(a, b, c));
  RC_ASSERT(ck::orient_hom(b, c, a) == reference(a, b, c));
  RC_ASSERT(ck::orient_hom(b, a, c) == -reference(a, b, c));
  // Integer points (the D = 1 paths): all three, and one in each position.
  const ck::HomPoint ia{a.x, a.y, 1}, ib{b.x, b.y, 1}, ic{c.x, c.y, 1};
  RC_ASSERT(ck::orient_hom(ia, ib, ic) == reference(ia, ib, ic));
  RC_ASSERT(ck::orient_hom(ia, b, c) == reference(ia, b, c));
  RC_ASSERT(ck::orient_hom(a, ib, c) == reference(a, ib, c));
  RC_ASSERT(ck::orient_hom(a, b, ic) == reference(a, b, ic));
}

// Exactly collinear: c = a + (n / m)(b - a) in homogeneous form, the
// components scaled to stay within the bound; then one unit off the line.
RC_GTEST_PROP(Homogeneous, collinear_is_zero_and_one_unit_off_is_not, ()) {
  const int bits = *rc::gen::element(8, 20, 30, 40);
  const ck::int128 ax = gen_int(bits, false), ay = gen_int(bits, false);
  const ck::int128 bx = gen_int(bits, false), by = gen_int(bits, false);
  const ck::int128 n = gen_int(bits, false), m = gen_int(bits, true);
  // c = (ax m + n (bx - ax), ay m + n (by - ay)) / m: below 2^(2 bits + 2).
  const ck::HomPoint a{ax, ay, 1}, b{bx, by, 1};
  const ck::HomPoint c{ax * m + n * (bx - ax), ay * m + n * (by - ay), m};
  RC_ASSERT(ck::orient_hom(a, b, c) == 0);
  RC_ASSERT(ck::orient_hom(c, a, b) == 0);
  const ck::HomPoint off{c.x + 1, c.y, c.d};
  RC_ASSERT(ck::orient_hom(a, b, off) == reference(a, b, off));
  RC_ASSERT(ck::orient_hom(a, off, b) == reference(a, off, b));
}

// The crossing of two segments with integer ends below 2^40 (the planar
// engine's int128 construction), then the round trip through canonical
// rationals: to_hom gives a triple with the same value, and the orientation
// of the crossing against either segment is 0.
RC_GTEST_PROP(Homogeneous, crossings_round_trip_and_lie_on_both_segments, ()) {
  const int bits = *rc::gen::element(4, 16, 40);
  auto pt = [&] { return ck::HomPoint{gen_int(bits, false), gen_int(bits, false), 1}; };
  const ck::HomPoint p = pt(), r = pt(), a = pt(), b = pt();
  const ck::int128 dx = r.x - p.x, dy = r.y - p.y, ex = b.x - a.x, ey = b.y - a.y;
  ck::int128 d = dx * ey - dy * ex, t = (a.x - p.x) * ey - (a.y - p.y) * ex;
  RC_PRE(d != 0);
  if (d < 0) d = -d, t = -t;
  const ck::Rational x = q(p.x * d + t * dx, d), y = q(p.y * d + t * dy, d);
  const std::optional<ck::HomPoint> c = ck::to_hom(x, y);
  RC_ASSERT(c.has_value());
  RC_ASSERT(c->d > 0);
  RC_ASSERT(q(c->x, c->d) == x);
  RC_ASSERT(q(c->y, c->d) == y);
  RC_ASSERT(ck::orient_hom(p, r, *c) == 0);
  RC_ASSERT(ck::orient_hom(a, b, *c) == 0);
}

// to_hom declines what does not fit, and keeps what does exactly.
TEST(Homogeneous, ToHomBounds) {
  const ck::Rational big(ck::mpz_from_int128(static_cast<ck::int128>(1) << 125));
  EXPECT_FALSE(ck::to_hom(big, ck::Rational(0)).has_value());
  EXPECT_FALSE(ck::to_hom(ck::Rational(0), -big).has_value());
  const ck::Rational fits(ck::mpz_from_int128(-(static_cast<ck::int128>(1) << 125) + 1));
  ASSERT_TRUE(ck::to_hom(fits, ck::Rational(0)).has_value());
  EXPECT_EQ(ck::to_hom(fits, ck::Rational(0))->x, -(static_cast<ck::int128>(1) << 125) + 1);
  // Denominators 2^70 and 3 * 2^60: lcm 3 * 2^70.
  const ck::HomPoint h =
      *ck::to_hom(q(1, static_cast<ck::int128>(1) << 70), q(5, static_cast<ck::int128>(3) << 60));
  EXPECT_EQ(h.d, static_cast<ck::int128>(3) << 70);
  EXPECT_EQ(h.x, 3);
  EXPECT_EQ(h.y, static_cast<ck::int128>(5) << 10);
  // An lcm beyond the bound: declined.
  EXPECT_FALSE(ck::to_hom(q(1, (static_cast<ck::int128>(1) << 100) + 1),
                          q(1, (static_cast<ck::int128>(1) << 100) + 3))
                   .has_value());
}

// set_reduced writes n / d in lowest terms; approx_with_error's interval
// encloses the value, also after the roundings of d - e and d + e (what the
// noding's sort compares), on small and on large numerators and denominators.
RC_GTEST_PROP(Homogeneous, reduced_ratios_and_enclosing_intervals, ()) {
  const int bits = *rc::gen::element(1, 20, 53, 64, 100, 126);
  const ck::int128 n = gen_int(bits, false), d = gen_int(bits, true);
  ck::Rational r;
  ck::set_reduced(r, n, d);
  RC_ASSERT(r == q(n, d));
  RC_ASSERT(mpz_sgn(r.get_den_mpz_t()) > 0);
  ck::Rational big = r;
  if (*rc::gen::arbitrary<bool>()) {  // beyond two limbs: the mpq_get_d path
    const mpz_class dd = ck::mpz_from_int128(d);
    const mpz_class num = dd * dd + 1, den = dd + 2;
    ck::Rational f(num, den);
    f.canonicalize();
    big *= f;
  }
  for (const ck::Rational& v : {r, big}) {
    double a = 0, e = 0;
    ck::ExactKernel::approx_with_error(v, a, e);
    RC_ASSERT(e >= 0);
    RC_ASSERT(abs(ck::rational_from_double(a) - v) <= ck::rational_from_double(e));
    RC_ASSERT(ck::rational_from_double(a - e) <= v);
    RC_ASSERT(v <= ck::rational_from_double(a + e));
  }
}
