// Internal to the oracle: magnitudes within CGAL's lazy kernel's reach.
//
// CGAL's lazy kernel (Epeck) first evaluates every predicate in double
// intervals; coordinates of about 2^170 and more overflow them (the
// arrangement's degree-4 constructions reach infinities, then inf - inf),
// and a filter may then certify a wrong sign: the fuzz finding
// fuzz_polygon_clip-crash-0eeba442 (a coordinate near 3e178 next to ones of
// 1e12) made CGAL's sweep assert "an intersection is guaranteed" or crash.
// The oracles that use Epeck (the Boolean and tessellation oracles)
// therefore scale their input by 2^-s, s >= 0 chosen so that every
// coordinate is below 2^64 in magnitude, and scale the answer back: exact
// scaling by a power of two changes neither the arrangement nor the order of
// anything.
#pragma once

#include <gmpxx.h>

#include <algorithm>
#include <climits>
#include <initializer_list>
#include <vector>

#include "clipkit/core/polygon.hpp"
#include "clipkit/core/rational.hpp"

namespace clipkit::oracle::detail {

// About log2 |v| rounded up (bits of the numerator - bits of the denominator + 1).
inline long magnitude_bits(const Rational& v) {
  if (v == 0) return LONG_MIN;
  return static_cast<long>(mpz_sizeinbase(v.get_num_mpz_t(), 2)) -
         static_cast<long>(mpz_sizeinbase(v.get_den_mpz_t(), 2)) + 1;
}

inline constexpr long kSafeBits = 64;

// s >= 0 with every coordinate times 2^-s below 2^kSafeBits.
inline long scale_shift(std::initializer_list<const std::vector<Ring<Rational>>*> sets) {
  long m = LONG_MIN;
  for (const auto* rings : sets)
    for (const auto& r : *rings)
      for (const auto& p : r) m = std::max({m, magnitude_bits(p.x), magnitude_bits(p.y)});
  return m > kSafeBits ? m - kSafeBits : 0;
}
inline long scale_shift(const MultiPolygon<Rational>& mp) {
  long m = LONG_MIN;
  for (const auto& poly : mp)
    for (std::size_t r = 0; r < poly.num_rings(); ++r)
      for (const auto& p : poly.ring(r))
        m = std::max({m, magnitude_bits(p.x), magnitude_bits(p.y)});
  return m > kSafeBits ? m - kSafeBits : 0;
}

inline void scale(Rational& v, long s) {  // v *= 2^s
  if (s > 0) mpq_mul_2exp(v.get_mpq_t(), v.get_mpq_t(), static_cast<mp_bitcnt_t>(s));
  if (s < 0) mpq_div_2exp(v.get_mpq_t(), v.get_mpq_t(), static_cast<mp_bitcnt_t>(-s));
}
inline void scale(Point2<Rational>& p, long s) {
  scale(p.x, s);
  scale(p.y, s);
}

inline std::vector<Ring<Rational>> scaled(std::vector<Ring<Rational>> rings, long s) {
  for (auto& r : rings)
    for (auto& p : r) scale(p, s);
  return rings;
}
inline MultiPolygon<Rational> scaled(const MultiPolygon<Rational>& mp, long s) {
  MultiPolygon<Rational> out;
  out.reserve(mp.size());
  for (const auto& poly : mp) {
    Ring<Rational> outer = poly.outer();
    std::vector<Ring<Rational>> holes = poly.holes();
    for (auto& q : outer) scale(q, s);
    for (auto& h : holes)
      for (auto& q : h) scale(q, s);
    out.emplace_back(std::move(outer), std::move(holes));
  }
  return out;
}

}  // namespace clipkit::oracle::detail
