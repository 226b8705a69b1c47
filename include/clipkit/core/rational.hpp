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
// the text and what is wrong with it. `where` prefixes the message.
Rational parse_rational(std::string_view text, std::string_view where = {});

// "p/q" for non-integers, "p" for integers (canonical, lowest terms).
std::string to_string(const Rational& v);

// Shortest decimal that round-trips through round_to_double: for --decimal output.
std::string to_decimal_string(const Rational& v);

// The exact value of a finite double. Throws InvalidInput for NaN or infinity.
Rational rational_from_double(double v);

// Correctly rounded conversion (round to nearest, ties to even, gradual
// underflow). Values beyond the double range round to +-infinity.
double round_to_double(const Rational& v);

// Nearest integer to num/den (den != 0), ties to even. Exact for all inputs.
int128 round_div_nearest_even(int128 num, int128 den);

// Nearest integer to v * 2^frac_bits, ties to even; as a Rational (no range check).
mpz_class round_to_grid_mpz(const Rational& v, int frac_bits);

// Shortest decimal string of a double that parses back to the same double.
std::string format_double(double v);

}  // namespace clipkit
