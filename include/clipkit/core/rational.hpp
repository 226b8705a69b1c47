// Exact rationals (GMP) and the one place that defines how clipkit rounds.
//
// Every rounding in the library goes through these functions:
//   round_to_double       exact rational -> nearest double, ties to even
//   round_to_grid         exact rational -> nearest integer grid unit, ties to even
//   round_div_nearest_even  integer quotient rounded to nearest, ties to even
#pragma once

#include <gmpxx.h>

#include <cstdint>
#include <string>
#include <string_view>

#include "clipkit/core/geometry.hpp"

namespace clipkit {

using Rational = mpq_class;

// Parses an exact decimal ("-12", "0.125", "1e-3", "2.5E+4") or a rational
// token "p/q" (the WKT extension clipkit writes). Throws InvalidInput naming
// the text (at most its first 40 bytes, see excerpt()) and what is wrong
// with it. `where` prefixes the message.
//
// The work per number is bounded before GMP sees it: a decimal has at most
// kMaxNumberDigits digits (integer and fraction part together) and an
// exponent of magnitude at most kMaxDecimalExponent; p and q have at most
// kMaxNumberDigits digits each. So a parsed value's numerator and
// denominator have at most 11,000 decimal digits (under 5 KB each), and a
// number costs time and memory in proportion to its text plus a constant
// (an exponent such as 1e999999 is rejected after reading 9 bytes, not
// after building a 415 KB integer). The limits are far beyond every kernel's
// range (float: 2^-200 .. 2^200; fixed: 2^-24 .. 2^31) and beyond the
// double range (4.9e-324 .. 1.8e308), so any double written in decimal, and
// every p/q clipkit writes for realistic input, reads back.
inline constexpr std::size_t kMaxNumberDigits = 10000;
inline constexpr long kMaxDecimalExponent = 1000;
Rational parse_rational(std::string_view text, std::string_view where = {});
// The common case of parse_rational without its error reporting: a decimal
// [+-]digits[.digits] of at most 19 digits, no exponent. True and `out` set
// (exactly, in lowest terms) when `text` is one; false otherwise (`out`
// unchanged; parse_rational then reads it or reports the error).
bool parse_short_decimal(std::string_view text, Rational& out);

// "p/q" for non-integers, "p" for integers (canonical, lowest terms).
std::string to_string(const Rational& v);

// For --decimal output: a terminating decimal (at most 400 digits after the
// point) exactly; otherwise the shortest decimal of the nearest double, which
// reads back as that double; for a value outside the normal double range
// (where the nearest double is inf, 0 or subnormal) 17 significant digits in
// scientific notation, rounded exactly (relative error <= 5e-17), or the exact
// p/q when its decimal exponent is beyond +-kMaxDecimalExponent. Every result
// reads back with parse_rational.
std::string to_decimal_string(const Rational& v);

// num / den in lowest terms (den != 0). gmpxx's two-argument constructor
// does not canonicalize, and GMP's comparisons and arithmetic assume
// canonical operands: build fractions of integers with this.
inline Rational ratio(long num, long den) {
  Rational q(num, den);
  q.canonicalize();
  return q;
}

// The exact value of a finite double. Throws InvalidInput for NaN or infinity.
Rational rational_from_double(double v);

// Correctly rounded conversion (round to nearest, ties to even, gradual
// underflow). Values beyond the double range round to +-infinity.
double round_to_double(const Rational& v);

// z = v exactly (its limbs written in place: no temporaries).
inline void set_mpz(mpz_ptr z, int128 v) {
  static_assert(sizeof(mp_limb_t) == 8, "64-bit GMP limbs");
  const bool neg = v < 0;
  const uint128 m = neg ? -static_cast<uint128>(v) : static_cast<uint128>(v);
  const auto lo = static_cast<mp_limb_t>(m), hi = static_cast<mp_limb_t>(m >> 64);
  const mp_size_t n = hi != 0 ? 2 : lo != 0 ? 1 : 0;
  // As many limbs as the value needs (at least one): no reallocation of a
  // freshly initialized one-limb number for a value below 2^64.
  mp_limb_t* d = mpz_limbs_write(z, n > 1 ? 2 : 1);
  d[0] = lo;
  if (n > 1) d[1] = hi;
  mpz_limbs_finish(z, neg ? -n : n);
}

// The integer v as a GMP integer, exactly.
inline mpz_class mpz_from_int128(int128 v) {
  mpz_class z;
  set_mpz(z.get_mpz_t(), v);
  return z;
}

// Floor and ceiling of n / d for d > 0 (integers of one type: int, int64,
// int128); C++ division truncates toward zero.
template <class T>
constexpr T floor_div(T n, T d) {
  const T q = n / d;
  return (n % d != 0 && n < 0) ? q - 1 : q;
}
template <class T>
constexpr T ceil_div(T n, T d) {
  const T q = n / d;
  return (n % d != 0 && n > 0) ? q + 1 : q;
}

// Nearest integer to n/d for 0 < d < 2^62 and |n| < 2^63, ties to even.
// Branch-free after the division (on random data the sign of the remainder
// and the rounding direction are coin flips).
inline std::int64_t round_div_nearest_even_i64(std::int64_t n, std::int64_t d) {
  std::int64_t q = n / d, r = n % d;  // truncation toward zero
  const std::int64_t neg = r >> 63;   // -1 when r < 0
  q += neg;
  r += d & neg;  // now floor division: 0 <= r < d
  const std::int64_t twice = 2 * r;
  return q + (std::int64_t(twice > d) | (std::int64_t(twice == d) & (q & 1)));
}

// Nearest integer to num/den (den != 0), ties to even. Exact for all inputs.
inline int128 round_div_nearest_even(int128 num, int128 den) {
  // 64-bit fast path: the common case in the fixed kernel, and much cheaper
  // than a 128-bit division.
  constexpr int128 k62 = int128(1) << 62;
  if (num > -k62 && num < k62 && den > 0 && den < k62)
    return round_div_nearest_even_i64(static_cast<std::int64_t>(num),
                                      static_cast<std::int64_t>(den));
  if (den < 0) {
    num = -num;
    den = -den;
  }
  int128 q = num / den, r = num % den;  // truncation toward zero
  if (r < 0) {
    q -= 1;
    r += den;
  }  // now floor division: 0 <= r < den
  const int128 twice = 2 * r;
  if (twice > den || (twice == den && (q & 1) != 0)) q += 1;
  return q;
}

// Nearest integer to v * 2^frac_bits, ties to even; as a Rational (no range check).
mpz_class round_to_grid_mpz(const Rational& v, int frac_bits);

// Shortest decimal string of a double that parses back to the same double.
std::string format_double(double v);

}  // namespace clipkit
