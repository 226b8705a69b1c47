// Exact parsing and the one place that defines rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "clipkit/core/error.hpp"
#include "clipkit/core/kernel.hpp"
#include "clipkit/core/rational.hpp"

using clipkit::Rational;

TEST(ParseRational, DecimalsAreExact) {
  EXPECT_EQ(clipkit::parse_rational("0.1"), Rational(1, 10));
  EXPECT_EQ(clipkit::parse_rational("-12.50"), Rational(-25, 2));
  EXPECT_EQ(clipkit::parse_rational("1e-3"), Rational(1, 1000));
  EXPECT_EQ(clipkit::parse_rational("2.5E+2"), Rational(250));
  EXPECT_EQ(clipkit::parse_rational(".5"), Rational(1, 2));
  EXPECT_EQ(clipkit::parse_rational("7."), Rational(7));
  EXPECT_EQ(clipkit::parse_rational("+3"), Rational(3));
}

TEST(ParseRational, RationalTokens) {
  EXPECT_EQ(clipkit::parse_rational("6/4"), Rational(3, 2));
  EXPECT_EQ(clipkit::parse_rational("-1/3"), Rational(-1, 3));
}

TEST(ParseRational, MalformedInputNamesTheText) {
  for (const char* bad :
       {"", "-", "1.2.3", "abc", "1e", "1/0", "1/-2", "nan", "inf", "0x10", "1e1234567"}) {
    try {
      clipkit::parse_rational(bad, "line 3");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const clipkit::InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("line 3: invalid number '"), std::string::npos)
          << e.what();
    }
  }
}

TEST(RationalRounding, NearestTiesToEven) {
  EXPECT_EQ(clipkit::round_to_double(Rational(1, 10)), 0.1);
  EXPECT_EQ(clipkit::round_to_double(Rational(1, 3)), 1.0 / 3.0);
  // 1 + 2^-53 is a tie between 1 and 1 + 2^-52: even mantissa wins (1).
  Rational tie = Rational(1) + Rational(mpz_class(1), mpz_class(1) << 53);
  EXPECT_EQ(clipkit::round_to_double(tie), 1.0);
  Rational tie2 = Rational(1) + Rational(mpz_class(3), mpz_class(1) << 53);
  EXPECT_EQ(clipkit::round_to_double(tie2), 1.0 + std::ldexp(1.0, -51));
  // Just above the tie rounds up.
  Rational above = tie + Rational(mpz_class(1), mpz_class(1) << 200);
  EXPECT_EQ(clipkit::round_to_double(above), 1.0 + std::ldexp(1.0, -52));
  EXPECT_EQ(clipkit::round_to_double(Rational(-7, 2)), -3.5);
  EXPECT_EQ(clipkit::round_to_double(Rational(0)), 0.0);
}

TEST(RationalRounding, SubnormalsAndOverflow) {
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(clipkit::round_to_double(clipkit::rational_from_double(tiny)), tiny);
  EXPECT_EQ(clipkit::round_to_double(clipkit::rational_from_double(tiny) / 2), 0.0);  // tie -> 0
  EXPECT_EQ(clipkit::round_to_double(clipkit::rational_from_double(tiny) * 3 / 4), tiny);
  Rational huge(mpz_class(1) << 1100);
  EXPECT_TRUE(std::isinf(clipkit::round_to_double(huge)));
}

TEST(RationalRounding, RoundTripsEveryDouble) {
  for (double v : {1.0, -0.1, 3.141592653589793, 1e-300, 1e300, 5e-324, 2.2250738585072014e-308})
    EXPECT_EQ(clipkit::round_to_double(clipkit::rational_from_double(v)), v);
}

TEST(RoundDiv, NearestTiesToEven) {
  EXPECT_EQ(clipkit::round_div_nearest_even(5, 2), 2);
  EXPECT_EQ(clipkit::round_div_nearest_even(7, 2), 4);
  EXPECT_EQ(clipkit::round_div_nearest_even(-5, 2), -2);
  EXPECT_EQ(clipkit::round_div_nearest_even(-7, 2), -4);
  EXPECT_EQ(clipkit::round_div_nearest_even(5, -2), -2);
  EXPECT_EQ(clipkit::round_div_nearest_even(10, 3), 3);
  EXPECT_EQ(clipkit::round_div_nearest_even(-10, 3), -3);
  EXPECT_EQ(clipkit::round_div_nearest_even(11, 3), 4);
}

TEST(FixedConversion, RoundsToGridAndChecksRange) {
  using clipkit::FixedKernel;
  EXPECT_EQ(FixedKernel::from_rational(Rational(1, 2), 8), 128);
  EXPECT_EQ(FixedKernel::from_rational(Rational(1, 512), 8), 0);  // tie -> even 0
  EXPECT_EQ(FixedKernel::from_rational(Rational(3, 512), 8), 2);  // tie -> even 2
  EXPECT_EQ(FixedKernel::from_rational(Rational(-3, 512), 8), -2);
  EXPECT_THROW(FixedKernel::from_rational(Rational(1, 3), 8, "x", true), clipkit::InvalidInput);
  EXPECT_EQ(FixedKernel::from_rational(Rational(2147483647), 0), 2147483647);
  try {
    FixedKernel::from_rational(Rational(1 << 24), 8, "line 4");
    ADD_FAILURE();
  } catch (const clipkit::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("line 4: coordinate 16777216 exceeds"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(FixedKernel::from_rational(Rational(0), 25), clipkit::InvalidInput);
  EXPECT_THROW(FixedKernel::from_double(std::nan(""), 8), clipkit::InvalidInput);
}

TEST(FloatConversion, RejectsNonFiniteAndOutOfDomain) {
  using clipkit::FloatKernel;
  EXPECT_THROW(FloatKernel::check(std::nan("")), clipkit::InvalidInput);
  EXPECT_THROW(FloatKernel::check(INFINITY), clipkit::InvalidInput);
  EXPECT_THROW(FloatKernel::check(std::ldexp(1.0, 201)), clipkit::InvalidInput);
  EXPECT_THROW(FloatKernel::check(std::ldexp(1.0, -201)), clipkit::InvalidInput);
  EXPECT_EQ(FloatKernel::check(0.0), 0.0);
  EXPECT_EQ(FloatKernel::check(std::ldexp(1.0, 200)), std::ldexp(1.0, 200));
  EXPECT_EQ(FloatKernel::from_rational(Rational(1, 10), 0), 0.1);
  EXPECT_THROW(FloatKernel::from_rational(Rational(1, 10), 0, "x", true), clipkit::InvalidInput);
}

// --decimal output beyond the double range used to be "inf" or "0", which do
// not read back (or read back as another value): now 17 significant digits,
// exactly rounded, or p/q beyond the reader's exponent range.
TEST(DecimalString, OutsideTheDoubleRangeReadsBack) {
  using clipkit::parse_rational;
  using clipkit::to_decimal_string;
  auto p10 = [](unsigned long e) {
    mpz_class r;
    mpz_ui_pow_ui(r.get_mpz_t(), 10, e);
    return Rational(r);
  };
  const Rational big = p10(400) / 3;
  EXPECT_EQ(to_decimal_string(big), "3.3333333333333333e399");
  EXPECT_EQ(to_decimal_string(Rational(-2 * big)), "-6.6666666666666667e399");
  const Rational tiny = 1 / (3 * p10(400));
  EXPECT_EQ(to_decimal_string(tiny), "3.3333333333333333e-401");
  // 2^-1030 / 3 ~ 2.9e-311: a subnormal double, so 17 digits too.
  Rational sub(1, 3);
  mpq_div_2exp(sub.get_mpq_t(), sub.get_mpq_t(), 1030);
  EXPECT_NE(to_decimal_string(sub).find("e-311"), std::string::npos) << to_decimal_string(sub);
  for (const Rational& v : {big, Rational(-2 * big), tiny, sub, Rational(big * big / 7)}) {
    const std::string text = to_decimal_string(v);
    EXPECT_EQ(text.find("inf"), std::string::npos) << text;
    const Rational back = parse_rational(text);
    EXPECT_LE(abs(back - v) * p10(16), abs(v)) << text;
  }
  // Beyond 10^1000, the reader's exponent limit: the exact p/q.
  const Rational huge = p10(1200) / 7;
  EXPECT_EQ(to_decimal_string(huge), clipkit::to_string(huge));
  EXPECT_TRUE(parse_rational(to_decimal_string(huge)) == huge);
  // Inside the range nothing changed: the nearest double's shortest form.
  EXPECT_EQ(to_decimal_string(Rational(1, 3)), "0.3333333333333333");
  EXPECT_EQ(to_decimal_string(Rational(5, 4)), "1.25");
}

// parse_short_decimal (the reader's fast path) gives exactly the value of
// the decimal, in lowest terms, and declines everything else.
TEST(ShortDecimal, ExactValueInLowestTerms) {
  std::mt19937_64 rng(99);
  for (int i = 0; i < 20000; ++i) {
    const int n = 1 + static_cast<int>(rng() % 19);
    std::string digits;
    for (int d = 0; d < n; ++d) digits += static_cast<char>('0' + rng() % 10);
    if (rng() % 4 == 0) digits += "000";  // trailing zeros (may exceed 19 digits)
    const std::size_t dot = rng() % (digits.size() + 1);
    std::string text = (rng() % 2 ? "-" : "") + digits.substr(0, dot) +
                       (dot < digits.size() || rng() % 2 ? "." : "") + digits.substr(dot);
    clipkit::Rational got;
    const bool fast = clipkit::parse_short_decimal(text, got);
    ASSERT_EQ(fast, digits.size() <= 19) << text;
    if (!fast) continue;
    const std::size_t k = digits.size() - dot;
    mpz_class den;
    mpz_ui_pow_ui(den.get_mpz_t(), 10, k);
    clipkit::Rational want(mpz_class(digits, 10), den);
    want.canonicalize();
    if (text[0] == '-') want = -want;
    ASSERT_EQ(got, want) << text;
    ASSERT_EQ(mpz_class(gcd(got.get_num(), got.get_den())), 1) << text << " not in lowest terms";
    ASSERT_EQ(clipkit::parse_rational(text), want) << text;
  }
  clipkit::Rational r(7);
  for (const char* t : {"", "-", ".", "1e5", "1/3", "1.2.3", "12a", "+", "0x10"})
    EXPECT_FALSE(clipkit::parse_short_decimal(t, r)) << t;
  EXPECT_EQ(r, 7);
}
