// Kernel predicates and constructions on the inputs that break naive code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <type_traits>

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

// The kernel members added for issue 16: the in-circle sign, the side of a
// line crossing (degree 4), and input validation. Each kernel against a
// direct rational evaluation, on configurations where the filters cannot
// decide (co-circular points, a crossing exactly on the third line, points
// 2^-52 apart) as well as random ones.
namespace {
template <class P>
Rational rq(const P& v) {
  if constexpr (std::is_same_v<P, double>)
    return ck::rational_from_double(v);
  else
    return Rational(v);
}
template <class Pt>
int incircle_reference(const Pt& a, const Pt& b, const Pt& c, const Pt& d) {
  const Rational adx = rq(a.x) - rq(d.x), ady = rq(a.y) - rq(d.y);
  const Rational bdx = rq(b.x) - rq(d.x), bdy = rq(b.y) - rq(d.y);
  const Rational cdx = rq(c.x) - rq(d.x), cdy = rq(c.y) - rq(d.y);
  const Rational det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                       (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                       (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
  return sgn(det);
}
// orient(c0, c1, X) for X = the crossing of the lines (a0, a1), (b0, b1),
// with X constructed in rationals; 0 for parallel lines.
template <class Pt>
int orient_crossing_reference(const Pt& a0, const Pt& a1, const Pt& b0, const Pt& b1, const Pt& c0,
                              const Pt& c1) {
  const ck::Point2<Rational> A0{rq(a0.x), rq(a0.y)}, A1{rq(a1.x), rq(a1.y)}, B0{rq(b0.x), rq(b0.y)},
      B1{rq(b1.x), rq(b1.y)}, C0{rq(c0.x), rq(c0.y)}, C1{rq(c1.x), rq(c1.y)};
  const Rational den = (A1.x - A0.x) * (B1.y - B0.y) - (A1.y - A0.y) * (B1.x - B0.x);
  if (den == 0) return 0;
  const Rational t = ((B0.x - A0.x) * (B1.y - B0.y) - (B0.y - A0.y) * (B1.x - B0.x)) / den;
  const Rational x = A0.x + t * (A1.x - A0.x), y = A0.y + t * (A1.y - A0.y);
  return sgn(Rational((C1.x - C0.x) * (y - C0.y) - (C1.y - C0.y) * (x - C0.x)));
}
}  // namespace

// Random coordinates: in -r..r on odd rounds (many degenerate
// configurations), any int32 but -2^31 on even ones.
class Draw {
 public:
  Draw(std::uint64_t seed, int r) : rng_(seed), small_(-r, r), big_(-2147483647, 2147483647) {}
  std::int32_t operator()(int round) { return round % 2 ? small_(rng_) : big_(rng_); }

 private:
  std::mt19937_64 rng_;
  std::uniform_int_distribution<int> small_;
  std::uniform_int_distribution<std::int32_t> big_;
};

TEST(KernelPredicates, IncircleOfEveryKernelIsExact) {
  Draw draw(16, 20);
  int zeros = 0;
  for (int i = 0; i < 4000; ++i) {
    auto pick = [&](int k) { return i % 2 ? draw(i) * (k + 1) : draw(i); };
    const ck::Point2<std::int32_t> a{pick(0), pick(1)}, b{pick(2), pick(3)}, c{pick(4), pick(5)},
        d{pick(6), pick(7)};
    const int want = incircle_reference(a, b, c, d);
    zeros += want == 0;
    EXPECT_EQ(ck::FixedKernel::incircle(a, b, c, d), want);
    const auto fd = [](const ck::Point2<std::int32_t>& p) {
      return ck::Point2<double>{double(p.x), double(p.y)};
    };
    EXPECT_EQ(ck::FloatKernel::incircle(fd(a), fd(b), fd(c), fd(d)), want);
    const auto er = [](const ck::Point2<std::int32_t>& p) {
      return ck::Point2<Rational>{Rational(p.x), Rational(p.y)};
    };
    EXPECT_EQ(ck::ExactKernel::incircle(er(a), er(b), er(c), er(d)), want);
  }
  EXPECT_GT(zeros, 0);  // the small grid has co-circular and collinear quadruples
  // Co-circular up to 2^-52: the point on the unit circle and its neighbours.
  using P = ck::Point2<double>;
  const P a{1, 0}, b{0, 1}, c{-1, 0};
  for (const P d : {P{0, -1}, P{0, std::nextafter(-1.0, 0.0)}, P{0, std::nextafter(-1.0, -2.0)},
                    P{std::ldexp(1.0, -60), -1}}) {
    EXPECT_EQ(ck::FloatKernel::incircle(a, b, c, d), incircle_reference(a, b, c, d))
        << d.x << " " << d.y;
  }
  EXPECT_EQ(ck::FloatKernel::incircle(a, b, c, P{0, -1}), 0);
  EXPECT_EQ(ck::FloatKernel::incircle(a, b, c, P{0, std::nextafter(-1.0, 0.0)}), 1);
  EXPECT_EQ(ck::FloatKernel::incircle(a, b, c, P{0, std::nextafter(-1.0, -2.0)}), -1);
}

TEST(KernelPredicates, OrientCrossingOfEveryKernelIsExact) {
  Draw draw(17, 6);
  int zeros = 0;
  for (int i = 0; i < 4000; ++i) {
    ck::Point2<std::int32_t> p[6];
    for (auto& v : p) v = {draw(i), draw(i)};
    const int want = orient_crossing_reference(p[0], p[1], p[2], p[3], p[4], p[5]);
    zeros += want == 0;
    EXPECT_EQ(ck::FixedKernel::orient_crossing(p[0], p[1], p[2], p[3], p[4], p[5]), want);
    ck::Point2<double> d[6];
    ck::Point2<Rational> r[6];
    for (int k = 0; k < 6; ++k) {
      d[k] = {double(p[k].x), double(p[k].y)};
      r[k] = {Rational(p[k].x), Rational(p[k].y)};
    }
    EXPECT_EQ(ck::FloatKernel::orient_crossing(d[0], d[1], d[2], d[3], d[4], d[5]), want);
    EXPECT_EQ(ck::ExactKernel::orient_crossing(r[0], r[1], r[2], r[3], r[4], r[5]), want);
  }
  EXPECT_GT(zeros, 0);  // crossings on the third line, and parallel pairs
  // The crossing of x = y and x = -y + 2^-50 tested against lines through
  // it and 2^-100 beside it: only the exact fallback can tell.
  using P = ck::Point2<double>;
  const double e = std::ldexp(1.0, -50);
  const P a0{0, 0}, a1{1, 1}, b0{0, e}, b1{e, 0};
  for (const double off : {0.0, std::ldexp(1.0, -100), -std::ldexp(1.0, -100)}) {
    const P c0{e / 2 + off, -1}, c1{e / 2 + off, 1};  // the vertical line x = e/2 + off
    EXPECT_EQ(ck::FloatKernel::orient_crossing(a0, a1, b0, b1, c0, c1),
              orient_crossing_reference(a0, a1, b0, b1, c0, c1))
        << off;
  }
  EXPECT_EQ(ck::FloatKernel::orient_crossing(a0, a1, b0, b1, P{e / 2, -1}, P{e / 2, 1}), 0);
}

TEST(KernelValidation, EachKernelNamesTheValueAndTheLimit) {
  EXPECT_TRUE(ck::FloatKernel::valid(1.5));
  EXPECT_TRUE(ck::FloatKernel::valid(0.0));
  EXPECT_FALSE(ck::FloatKernel::valid(std::nan("")));
  EXPECT_FALSE(ck::FloatKernel::valid(std::ldexp(1.0, 201)));
  EXPECT_FALSE(ck::FloatKernel::valid(std::ldexp(1.0, -201)));
  EXPECT_TRUE(ck::FixedKernel::valid(-2147483647));
  EXPECT_FALSE(ck::FixedKernel::valid(std::numeric_limits<std::int32_t>::min()));
  EXPECT_TRUE(ck::ExactKernel::valid(Rational(1, 3)));
  auto message = [](auto f) {
    try {
      f();
    } catch (const ck::InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(
      message([] { ck::FixedKernel::validate(std::numeric_limits<std::int32_t>::min(), "p"); }),
      "p: coordinate -2147483648 is outside the fixed kernel range |v| <= 2^31 - 1");
  const std::string big = message([] { ck::FloatKernel::validate(std::ldexp(1.0, 201), "q"); });
  EXPECT_EQ(big.rfind("q: coordinate ", 0), 0u) << big;
  EXPECT_NE(big.find("exceeds the float kernel limit 2^200"), std::string::npos) << big;
  EXPECT_EQ(message([] { ck::FixedKernel::validate(7, "r"); }), "no error");
  EXPECT_EQ(message([] { ck::ExactKernel::validate(Rational(7), "r"); }), "no error");
}

// The exact-value members: nearest rounds as the kernel rounds a
// construction, exactly accepts only valid representable values,
// nearest_valid stays in the domain, and exact_value inverts them.
TEST(KernelValues, RoundingMembersAgreeWithTheKernelsRounding) {
  using FK = ck::FloatKernel;
  using XK = ck::FixedKernel;
  using EK = ck::ExactKernel;
  const Rational third(1, 3), half(5, 2), neg_half(-7, 2);
  EXPECT_EQ(FK::nearest(third), 1.0 / 3.0);
  EXPECT_EQ(XK::nearest(half), 2);  // ties to even
  EXPECT_EQ(XK::nearest(neg_half), -4);
  EXPECT_EQ(EK::nearest(third), third);
  EXPECT_FALSE(FK::exactly(third));
  EXPECT_EQ(FK::exactly(Rational(3, 4)), 0.75);
  EXPECT_FALSE(FK::exactly(ck::rational_from_double(std::ldexp(1.0, 150)) *
                           ck::rational_from_double(std::ldexp(1.0, 60))));  // 2^210: out of range
  EXPECT_FALSE(XK::exactly(half));
  EXPECT_EQ(XK::exactly(Rational(-2147483647)), -2147483647);
  EXPECT_FALSE(XK::exactly(Rational(-2147483647) - 1));  // -2^31 is not valid
  EXPECT_EQ(EK::exactly(third), third);
  EXPECT_EQ(XK::nearest_valid(Rational(mpz_class(1) << 40)), 2147483647);
  EXPECT_EQ(XK::nearest_valid(-Rational(mpz_class(1) << 40)), -2147483647);
  const Rational tiny = ck::rational_from_double(std::ldexp(1.0, -300));
  EXPECT_EQ(FK::nearest_valid(tiny), 0.0);
  EXPECT_EQ(FK::nearest_valid(ck::rational_from_double(std::ldexp(0.75, -200))),
            std::ldexp(1.0, -200));  // nearer 2^-200 than 0
  EXPECT_EQ(FK::nearest_valid(Rational(mpz_class(1) << 300)), std::ldexp(1.0, 200));
  for (double v : {0.0, -1.5, std::ldexp(1.0, 199), std::ldexp(3.0, -190)}) {
    EXPECT_TRUE(FK::valid(FK::nearest_valid(ck::rational_from_double(v))));
    EXPECT_EQ(FK::exact_value(v), ck::rational_from_double(v));
    EXPECT_EQ(FK::exactly(FK::exact_value(v)), v);
    EXPECT_EQ(FK::as_float(v), v);
  }
  EXPECT_EQ(XK::exact_value(-5), Rational(-5));
  EXPECT_EQ(XK::as_float(-5), -5.0);
  EXPECT_EQ(EK::as_float(Rational(3, 8)), 0.375);
  EXPECT_FALSE(EK::as_float(third));
  EXPECT_FALSE(EK::as_float(Rational(mpz_class(1) << 60) + 1));  // 61 significant bits
  // The construction bounds: float 4 ulp(m) (and its double form, twice
  // that), fixed half a unit, exact none.
  EXPECT_EQ(FK::construction_bound(1.5), ck::rational_from_double(std::ldexp(1.0, -50)));
  EXPECT_GE(FK::construction_error(1.5), std::ldexp(1.0, -50));
  EXPECT_EQ(XK::construction_bound(1e9), Rational(1, 2));
  EXPECT_EQ(EK::construction_bound(1e9), Rational(0));
  EXPECT_EQ(FK::snap_unit(3.0), std::ldexp(1.0, 2 - 52));
  EXPECT_EQ(XK::snap_unit(3.0), 1.0);
}

// Twice the signed area and its sign: every kernel against rationals, with
// collinear rings (sign 0) the float filter cannot decide.
TEST(KernelPredicates, AreaOfEveryKernelIsExact) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> small(-4, 4);
  for (int round = 0; round < 3000; ++round) {
    const int n = 3 + round % 6;
    std::vector<ck::Point2<std::int32_t>> ri;
    for (int i = 0; i < n; ++i) {
      const int k = small(rng);  // often on one line: x = k, y = 2k + 1
      ri.push_back(round % 3 == 0 ? ck::Point2<std::int32_t>{k, 2 * k + 1}
                                  : ck::Point2<std::int32_t>{small(rng), small(rng)});
    }
    Rational want(0);
    for (int i = 0; i < n; ++i) {
      const auto& a = ri[std::size_t(i)];
      const auto& b = ri[std::size_t((i + 1) % n)];
      want += Rational(a.x) * b.y - Rational(a.y) * b.x;
    }
    std::vector<ck::Point2<double>> rd;
    std::vector<ck::Point2<Rational>> rq;
    for (const auto& p : ri) {
      // Float: scaled by 2^-40 and shifted by 1 so that the fan terms cancel.
      rd.push_back({1 + std::ldexp(double(p.x), -40), 1 + std::ldexp(double(p.y), -40)});
      rq.push_back({Rational(p.x), Rational(p.y)});
    }
    const Rational scale = Rational(1, mpz_class(1) << 80);
    EXPECT_EQ(ck::FixedKernel::twice_area(ri), want);
    EXPECT_EQ(ck::ExactKernel::twice_area(rq), want);
    EXPECT_EQ(ck::FloatKernel::twice_area(rd), want * scale);
    EXPECT_EQ(ck::FixedKernel::area_sign(ri), sgn(want));
    EXPECT_EQ(ck::ExactKernel::area_sign(rq), sgn(want));
    EXPECT_EQ(ck::FloatKernel::area_sign(rd), sgn(want)) << round;
  }
}
