// Rational points as integer homogeneous triples, and their exact
// orientation in fixed-width integer arithmetic (no GMP, no allocation).
//
// A point (x, y) with rational coordinates is (X / D, Y / D) with D > 0 the
// least common denominator. When |X|, |Y| and D are below 2^125, the
// orientation of three such points is the sign of
//
//   | Xp Yp Dp |
//   | Xq Yq Dq |  =  Dp (Xq Yr - Xr Yq) - Dq (Xp Yr - Xr Yp) + Dr (Xp Yq - Xq Yp)
//   | Xr Yr Dr |
//
// (each row scaled by its D > 0, which keeps the sign of the determinant of
// rows (x, y, 1)). Each 2x2 minor is below 2^251, each term below 2^376 and
// the sum below 2^378: 448-bit two's-complement arithmetic holds it exactly.
// When one of the points is an integer point (D = 1, an input vertex), the
// others are translated by it first (in int128, when that does not
// overflow) and one 2x2 determinant of 256-bit products decides.
// Crossings of segments with integer (or common power-of-two grid) ends are
// of this form with small X, Y, D; the planar engine's exact orientation uses
// this where its double filter cannot decide (docs/ALGORITHMS.md, section 1,
// ExactKernel, "The planar engine's orientation"). Also here: small rationals
// written from int128 in lowest terms (set_reduced) and read as doubles with
// an error bound (small_ratio_to_double), both without GMP arithmetic.
#pragma once

#include <gmp.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>

#include "clipkit/core/geometry.hpp"
#include "clipkit/core/rational.hpp"

namespace clipkit {

// (x, y) = (X / D, Y / D), D > 0, every component below 2^125 in magnitude.
struct HomPoint {
  int128 x, y, d;
};

// Every component of a HomPoint is below 2^kHomBits in magnitude.
inline constexpr int kHomBits = 125;

namespace hom_detail {

using Limb = std::uint64_t;

template <std::size_t N>
using Limbs = std::array<Limb, N>;

// |v| as two limbs, and whether v < 0.
CLIPKIT_ALWAYS_INLINE Limbs<2> magnitude(int128 v, bool& neg) {
  neg = v < 0;
  const uint128 m = neg ? -static_cast<uint128>(v) : static_cast<uint128>(v);
  return {static_cast<Limb>(m), static_cast<Limb>(m >> 64)};
}

// Unsigned schoolbook product of an A-limb and a B-limb number.
template <std::size_t A, std::size_t B>
CLIPKIT_ALWAYS_INLINE Limbs<A + B> mul(const Limbs<A>& a, const Limbs<B>& b) {
  Limbs<A + B> r{};
#pragma GCC unroll 4
  for (std::size_t i = 0; i < A; ++i) {
    Limb carry = 0;
#pragma GCC unroll 4
    for (std::size_t j = 0; j < B; ++j) {
      const uint128 t = static_cast<uint128>(a[i]) * b[j] + r[i + j] + carry;
      r[i + j] = static_cast<Limb>(t);
      carry = static_cast<Limb>(t >> 64);
    }
    r[i + B] = carry;
  }
  return r;
}

// The magnitude m (M limbs) as an N-limb two's-complement number, negated
// when neg (N > M, so the top limb holds the sign).
template <std::size_t N, std::size_t M>
CLIPKIT_ALWAYS_INLINE Limbs<N> to_signed(const Limbs<M>& m, bool neg) {
  Limbs<N> r{};
  for (std::size_t i = 0; i < M; ++i) r[i] = m[i];
  if (!neg) return r;
  Limb carry = 1;
#pragma GCC unroll 8
  for (std::size_t i = 0; i < N; ++i) {
    const uint128 t = static_cast<uint128>(~r[i]) + carry;
    r[i] = static_cast<Limb>(t);
    carry = static_cast<Limb>(t >> 64);
  }
  return r;
}

template <std::size_t N>
CLIPKIT_ALWAYS_INLINE Limbs<N> add(const Limbs<N>& a, const Limbs<N>& b) {
  Limbs<N> r{};
  Limb carry = 0;
#pragma GCC unroll 8
  for (std::size_t i = 0; i < N; ++i) {
    const uint128 t = static_cast<uint128>(a[i]) + b[i] + carry;
    r[i] = static_cast<Limb>(t);
    carry = static_cast<Limb>(t >> 64);
  }
  return r;
}

template <std::size_t N>
CLIPKIT_ALWAYS_INLINE bool is_negative(const Limbs<N>& a) {
  return (a[N - 1] >> 63) != 0;
}

// |a| of an N-limb two's-complement number, in its low M limbs (the caller
// knows it fits).
template <std::size_t M, std::size_t N>
CLIPKIT_ALWAYS_INLINE Limbs<M> abs_low(Limbs<N> a, bool& neg) {
  neg = is_negative(a);
  if (neg) a = to_signed<N, N>(a, true);  // negation is its own inverse
  Limbs<M> r{};
  for (std::size_t i = 0; i < M; ++i) r[i] = a[i];
  return r;
}

template <std::size_t N>
CLIPKIT_ALWAYS_INLINE int sign(const Limbs<N>& a) {
  if (is_negative(a)) return -1;
  for (std::size_t i = 0; i < N; ++i)
    if (a[i] != 0) return 1;
  return 0;
}

// a * b - c * d as a 5-limb two's-complement number (below 2^251 in magnitude
// for operands below 2^125).
CLIPKIT_ALWAYS_INLINE Limbs<5> minor(int128 a, int128 b, int128 c, int128 d) {
  bool na, nb, nc, nd;
  const Limbs<2> ma = magnitude(a, na), mb = magnitude(b, nb), mc = magnitude(c, nc),
                 md = magnitude(d, nd);
  const Limbs<5> p = to_signed<5>(mul<2, 2>(ma, mb), na != nb);
  const Limbs<5> q = to_signed<5>(mul<2, 2>(mc, md), nc == nd);  // -(c d)
  return add<5>(p, q);
}

// m * w (w > 0) as a 7-limb two's-complement number.
CLIPKIT_ALWAYS_INLINE Limbs<7> scale(const Limbs<5>& m, int128 w) {
  bool nm, nw;
  const Limbs<4> am = abs_low<4>(m, nm);
  const Limbs<2> aw = magnitude(w, nw);
  return to_signed<7>(mul<4, 2>(am, aw), nm != nw);
}

template <std::size_t N>
CLIPKIT_ALWAYS_INLINE int compare(const Limbs<N>& a, const Limbs<N>& b) {
  for (std::size_t i = N; i-- > 0;)
    if (a[i] != b[i]) return a[i] < b[i] ? -1 : 1;
  return 0;
}

CLIPKIT_ALWAYS_INLINE int sign_of(int128 v) {
  return (v > 0) - (v < 0);
}

// The sign of a * b - c * d for any int128 operands (products below 2^254).
CLIPKIT_ALWAYS_INLINE int diff_products_sign(int128 a, int128 b, int128 c, int128 d) {
  const int s1 = sign_of(a) * sign_of(b), s2 = sign_of(c) * sign_of(d);
  if (s1 != s2) return s1 > s2 ? 1 : -1;
  if (s1 == 0) return 0;
  bool n;
  const int m = compare<4>(mul<2, 2>(magnitude(a, n), magnitude(b, n)),
                           mul<2, 2>(magnitude(c, n), magnitude(d, n)));
  return s1 * m;
}

// Orientation with p an integer point (p.d = 1): q and r translated by p are
// (a / Dq, c / Dq) and (e / Dr, b / Dr), so the sign is that of a b - c e.
// False when a translated component overflows int128 (then the general
// determinant decides).
CLIPKIT_ALWAYS_INLINE bool orient_about_integer(const HomPoint& p, const HomPoint& q,
                                                const HomPoint& r, int& out) {
  int128 pq_x, pq_y, pr_x, pr_y, a, c, e, b;
  if (__builtin_mul_overflow(p.x, q.d, &pq_x) || __builtin_mul_overflow(p.y, q.d, &pq_y) ||
      __builtin_mul_overflow(p.x, r.d, &pr_x) || __builtin_mul_overflow(p.y, r.d, &pr_y) ||
      __builtin_sub_overflow(q.x, pq_x, &a) || __builtin_sub_overflow(q.y, pq_y, &c) ||
      __builtin_sub_overflow(r.x, pr_x, &e) || __builtin_sub_overflow(r.y, pr_y, &b))
    return false;
  out = diff_products_sign(a, b, c, e);
  return true;
}

}  // namespace hom_detail

// Orientation of p, q, r: +1 counter-clockwise, -1 clockwise, 0 collinear.
// Exact for HomPoints (components below 2^125, d > 0).
inline int orient_hom(const HomPoint& p, const HomPoint& q, const HomPoint& r) {
  using namespace hom_detail;
  // About an integer point (a cyclic rotation keeps the orientation): one
  // 2x2 determinant. Crossings are usually tested against input vertices.
  int o = 0;
  if (p.d == 1 && orient_about_integer(p, q, r, o)) return o;
  if (q.d == 1 && orient_about_integer(q, r, p, o)) return o;
  if (r.d == 1 && orient_about_integer(r, p, q, o)) return o;
  const Limbs<7> t1 = scale(minor(q.x, r.y, r.x, q.y), p.d);
  const Limbs<7> t2 = scale(minor(r.x, p.y, p.x, r.y), q.d);  // -(Xp Yr - Xr Yp)
  const Limbs<7> t3 = scale(minor(p.x, q.y, q.x, p.y), r.d);
  return sign(add<7>(add<7>(t1, t2), t3));
}

namespace hom_detail {

// |z| from its low two limbs (the caller knows it has at most two).
inline uint128 low_magnitude(mpz_srcptr z) {
  static_assert(sizeof(mp_limb_t) == 8, "64-bit GMP limbs");
  uint128 m = 0;
  const std::size_t n = mpz_size(z);
  if (n > 0) m = mpz_getlimbn(z, 0);
  if (n > 1) m |= static_cast<uint128>(mpz_getlimbn(z, 1)) << 64;
  return m;
}

// |z| < 2^125 as an int128, or false.
inline bool small_int(mpz_srcptr z, int128& v) {
  if (mpz_sizeinbase(z, 2) > kHomBits) return false;
  const uint128 m = low_magnitude(z);
  v = mpz_sgn(z) < 0 ? -static_cast<int128>(m) : static_cast<int128>(m);
  return true;
}

// Binary gcd of a, b > 0.
inline uint128 gcd(uint128 a, uint128 b) {
  auto ctz = [](uint128 v) {
    const auto lo = static_cast<std::uint64_t>(v);
    return lo != 0 ? __builtin_ctzll(lo)
                   : 64 + __builtin_ctzll(static_cast<std::uint64_t>(v >> 64));
  };
  const int k = std::min(ctz(a), ctz(b));
  a >>= ctz(a);
  while (b != 0) {
    b >>= ctz(b);
    if (a > b) std::swap(a, b);
    b -= a;
  }
  return a << k;
}

inline bool fits(int128 v) {
  const uint128 m = v < 0 ? -static_cast<uint128>(v) : static_cast<uint128>(v);
  return (m >> kHomBits) == 0;
}

}  // namespace hom_detail

// n / d in lowest terms (d > 0) as the rational q, written in place (no GMP
// gcd, no temporaries). Any int128 n, d.
inline void set_reduced(Rational& q, int128 n, int128 d) {
  const uint128 m = n < 0 ? -static_cast<uint128>(n) : static_cast<uint128>(n);
  const uint128 g = m == 0 ? static_cast<uint128>(d) : hom_detail::gcd(m, static_cast<uint128>(d));
  const auto gi = static_cast<int128>(g);
  set_mpz(mpq_numref(q.get_mpq_t()), n / gi);
  set_mpz(mpq_denref(q.get_mpq_t()), d / gi);
}

// A double near v with a bound on its error, |v - d| <= err, when v's
// numerator and denominator have at most two limbs: each converted to the
// nearest double and divided (three roundings: relative error below
// 3u + O(u^2) < 2^-50); false otherwise.
inline bool small_ratio_to_double(const Rational& v, double& d, double& err) {
  mpz_srcptr n = mpq_numref(v.get_mpq_t()), den = mpq_denref(v.get_mpq_t());
  if (mpz_size(n) > 2 || mpz_size(den) > 2) return false;
  // Each magnitude to the nearest double (the conversion rounds correctly).
  const double q = static_cast<double>(hom_detail::low_magnitude(n)) /
                   static_cast<double>(hom_detail::low_magnitude(den));
  d = mpz_sgn(n) < 0 ? -q : q;
  err = q * 0x1p-50;
  return true;
}

// The homogeneous form of (x, y) when it has one within the bound; nothing
// otherwise. Canonical rationals: D = lcm(den x, den y).
inline std::optional<HomPoint> to_hom(const Rational& x, const Rational& y) {
  using namespace hom_detail;
  int128 nx, ny, dx, dy;
  if (!small_int(mpq_denref(x.get_mpq_t()), dx) || !small_int(mpq_denref(y.get_mpq_t()), dy) ||
      !small_int(mpq_numref(x.get_mpq_t()), nx) || !small_int(mpq_numref(y.get_mpq_t()), ny))
    return std::nullopt;
  if (dx == dy) return HomPoint{nx, ny, dx};
  // D = (dx / g) dy; X = nx (D / dx) = nx (dy / g), Y = ny (dx / g).
  const auto g = static_cast<int128>(gcd(static_cast<uint128>(dx), static_cast<uint128>(dy)));
  const int128 fx = dy / g, fy = dx / g;
  int128 d, X, Y;
  if (__builtin_mul_overflow(fy, dy, &d) || !fits(d) || __builtin_mul_overflow(nx, fx, &X) ||
      !fits(X) || __builtin_mul_overflow(ny, fy, &Y) || !fits(Y))
    return std::nullopt;
  return HomPoint{X, Y, d};
}

}  // namespace clipkit
