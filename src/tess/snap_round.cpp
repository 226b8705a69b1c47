// Snap rounding on an integer grid (src/tess/snap_round.hpp). All decisions
// are exact. Grid segments: orientations by a double filter with an int128
// fallback, pixel membership as exact comparisons of fractions in int128,
// crossing pixels from a long double estimate checked and corrected exactly
// in int128 (|v| <= 2^40) or in 256-bit integers (|v| <= 2^53). Original
// segments off the grid (GridGraph::orig): orientations by the float
// kernel's exact predicate; their end points in grid units are exact doubles
// (v * 2^shift), so pixel membership is decided by exact sign tests of
// products of differences of doubles (fp::diff_det_sign), and crossing pixels
// come from a long double estimate, accepted when it is far from a rounding
// boundary and otherwise checked and corrected by exact expansions; GMP
// rationals only beyond 2^51 grid units (and as the reference arithmetic for
// tests). Doubles only choose which bucket cells to look in, with a margin
// that covers their rounding.
#include "snap_round.hpp"

#include <gmpxx.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "clipkit/core/expansion.hpp"
#include "clipkit/core/geometry.hpp"
#include "clipkit/core/rational.hpp"
#include "workspace.hpp"

namespace clipkit::tess::detail {

namespace {

using i64 = std::int64_t;
using u64 = std::uint64_t;

// Exact orientation of grid points (|v| <= 2^53). The differences are exact
// int64; as doubles each is off by at most u = 2^-53 relative, each product
// by 3u (plus u^2 terms) and the final difference by u of itself, so
// |det - exact| < 2^-50 (|t1| + |t2|) and a larger |det| has the exact sign.
CLIPKIT_ALWAYS_INLINE int orient(const GridPoint& a, const GridPoint& b, const GridPoint& c) {
  const i64 d1 = b[0] - a[0], d2 = c[1] - a[1], d3 = b[1] - a[1], d4 = c[0] - a[0];
  const double t1 = double(d1) * double(d2), t2 = double(d3) * double(d4);
  const double det = t1 - t2;
  const double bound = 0x1p-50 * (std::fabs(t1) + std::fabs(t2));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  const int128 v = int128(d1) * d2 - int128(d3) * d4;
  return (v > 0) - (v < 0);
}

using OrigPoint = std::array<double, 2>;  // an original point off the grid, value units
int orient(const OrigPoint& a, const OrigPoint& b, const OrigPoint& c);  // below

// Grid points below 2^30 in magnitude: the orientation in int64 (products
// below 2^62).
struct SmallOrient {
  CLIPKIT_ALWAYS_INLINE int operator()(const GridPoint& a, const GridPoint& b,
                                       const GridPoint& c) const {
    const i64 v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    return (v > 0) - (v < 0);
  }
};
struct AnyOrient {
  template <class Pt>
  CLIPKIT_ALWAYS_INLINE int operator()(const Pt& a, const Pt& b, const Pt& c) const {
    return orient(a, b, c);
  }
};

// The interiors cross at one point (four strict, alternating orientations).
template <class Pt, class Orient = AnyOrient>
CLIPKIT_ALWAYS_INLINE bool properly_cross(const Pt& p, const Pt& q, const Pt& a, const Pt& b,
                                          Orient o = {}) {
  const int o1 = o(p, q, a), o2 = o(p, q, b);
  if (o1 == 0 || o2 == 0 || o1 == o2) return false;
  const int o3 = o(a, b, p), o4 = o(a, b, q);
  return o3 != 0 && o4 != 0 && o3 != o4;
}

// floor(v) for |v| < 2^62.
CLIPKIT_ALWAYS_INLINE i64 floor_i64(double v) {
  const i64 t = static_cast<i64>(v);  // truncates toward zero
  return t - (static_cast<double>(t) > v);
}

// Signed 256-bit integers (two's complement, little-endian limbs): just what
// the exact check of a crossing pixel needs for coordinates up to 2^53.
struct W256 {
  u64 w[4] = {0, 0, 0, 0};
};

W256 negate(W256 a) {
  W256 r;
  unsigned carry = 1;
  for (int i = 0; i < 4; ++i) {
    const u64 v = ~a.w[i];
    r.w[i] = v + carry;
    carry = carry && r.w[i] == 0;
  }
  return r;
}

W256 add(const W256& a, const W256& b) {
  W256 r;
  unsigned carry = 0;
  for (int i = 0; i < 4; ++i) {
    const u64 s = a.w[i] + b.w[i];
    const unsigned c1 = s < a.w[i];
    r.w[i] = s + carry;
    const unsigned c2 = r.w[i] < s;
    carry = c1 | c2;
  }
  return r;
}

// a * b exactly (|a| < 2^127, |b| < 2^63: |ab| < 2^190).
W256 mul(int128 a, i64 b) {
  const bool neg = (a < 0) != (b < 0);
  const uint128 ua = a < 0 ? uint128(-a) : uint128(a);
  const u64 ub = b < 0 ? u64(-(b + 1)) + 1 : u64(b);
  const uint128 lo = uint128(u64(ua)) * ub, hi = uint128(u64(ua >> 64)) * ub;
  W256 r;
  r.w[0] = u64(lo);
  const uint128 mid = uint128(u64(lo >> 64)) + u64(hi);
  r.w[1] = u64(mid);
  r.w[2] = u64(hi >> 64) + u64(mid >> 64);
  return neg ? negate(r) : r;
}

W256 widen(int128 a) {
  W256 r;
  r.w[0] = u64(uint128(a));
  r.w[1] = u64(uint128(a) >> 64);
  r.w[2] = r.w[3] = a < 0 ? ~u64(0) : 0;
  return r;
}

int compare(const W256& a, const W256& b) {
  if (a.w[3] != b.w[3]) return i64(a.w[3]) < i64(b.w[3]) ? -1 : 1;
  for (int i = 2; i >= 0; --i)
    if (a.w[i] != b.w[i]) return a.w[i] < b.w[i] ? -1 : 1;
  return 0;
}

// floor((2 p d + 2 n e + d) / 2d) for d > 0, starting from the estimate X:
// the exact quotient is found by comparing 2d X with the numerator.
i64 fix_quotient_128(int128 p, int128 d, int128 n, int128 e, i64 X) {
  const int128 num = 2 * p * d + 2 * n * e + d, d2 = 2 * d;
  while (d2 * X > num) --X;
  while (d2 * (X + 1) <= num) ++X;
  return X;
}
i64 fix_quotient_256(i64 p, int128 d, int128 n, i64 e, i64 X) {
  const W256 num = add(add(mul(d, 2 * p), mul(n, 2 * e)), widen(d));
  const int128 d2 = 2 * d;
  while (compare(mul(d2, X), num) > 0) --X;
  while (compare(mul(d2, X + 1), num) <= 0) ++X;
  return X;
}

// The hot pixel of the crossing of pq and ab (which cross properly): the
// grid point nearest to it, halves rounded up (floor(v + 1/2)). With
// t = N / D, v = p + t (q - p): X = floor((2 p.x D + 2 N dx + D) / 2D), D > 0.
// A long double estimate (off by well under one unit), then the exact
// comparison.
GridPoint crossing_pixel(const GridPoint& p, const GridPoint& q, const GridPoint& a,
                         const GridPoint& b, bool small) {
  const i64 dx = q[0] - p[0], dy = q[1] - p[1];
  const i64 ex = b[0] - a[0], ey = b[1] - a[1];
  int128 d = int128(dx) * ey - int128(dy) * ex;
  int128 n = int128(a[0] - p[0]) * ey - int128(a[1] - p[1]) * ex;
  if (d < 0) d = -d, n = -n;
  if (small) {  // |coordinates| <= 2^40: every term is < 2^126; the double
                // estimate is off by far less than a unit (|t dx| < 2^41)
    const double t = double(n) / double(d);
    const i64 X0 = static_cast<i64>(std::floor(double(p[0]) + t * double(dx) + 0.5));
    const i64 Y0 = static_cast<i64>(std::floor(double(p[1]) + t * double(dy) + 0.5));
    return {fix_quotient_128(p[0], d, n, dx, X0), fix_quotient_128(p[1], d, n, dy, Y0)};
  }
  // Up to 2^53: a long double estimate v = p + t dx + 1/2 (64-bit
  // significand, u = 2^-64): n and d convert with relative error u each and
  // the quotient adds u, so |t~ - t| <= 3u (t in [0, 1]); |dx| <= 2^54 makes
  // the product off by at most 2^54 4u = 2^-8; the two sums (|v| < 2^55)
  // round by at most 2^-10 each. So |v~ - v| < 2^-7: farther than 2^-6 from
  // an integer, floor(v~) is the coordinate; otherwise the exact comparison
  // in 256 bits decides.
  const long double t = static_cast<long double>(n) / static_cast<long double>(d);
  auto coordinate = [&](i64 p0, i64 e) {
    const long double v = p0 + t * e + 0.5L;
    const long double f = std::floor(v);
    const i64 X = static_cast<i64>(f);
    if (v - f > 0x1p-6L && v - f < 1 - 0x1p-6L) return X;
    return fix_quotient_256(p0, d, n, e, X);
  };
  return {coordinate(p[0], dx), coordinate(p[1], dy)};
}

// crossing_pixel for grid points below 2^30: D = cross(q - p, b - a) and
// N = cross(a - p, b - a) are exact in int64 (|.| < 2^63). The estimate
// v = p + (N / D) dx + 1/2 in doubles: N and D convert with relative error
// 2^-53 each, the quotient adds 2^-53, the product another (|t dx| < 2^31:
// under 2^-19 absolute), and the two sums (|v| < 2^32) 2^-21 each, so
// |v - exact| < 2^-18. Farther than 2^-12 from an integer, floor(v) is the
// coordinate; otherwise it is settled exactly, r = num - 2D X in int128 with
// 0 <= r < 2D.
GridPoint crossing_pixel_tiny(const GridPoint& p, const GridPoint& q, const GridPoint& a,
                              const GridPoint& b) {
  const i64 dx = q[0] - p[0], dy = q[1] - p[1];
  const i64 ex = b[0] - a[0], ey = b[1] - a[1];
  i64 d = dx * ey - dy * ex;
  i64 n = (a[0] - p[0]) * ey - (a[1] - p[1]) * ex;
  if (d < 0) d = -d, n = -n;
  const double t = double(n) / double(d);
  auto coordinate = [&](i64 p0, i64 e) {
    const double v = double(p0) + t * double(e) + 0.5;
    const double f = std::floor(v);
    const i64 X = static_cast<i64>(f);
    if (v - f > 0x1p-12 && v - f < 1 - 0x1p-12) return X;
    // floor((2 p0 d + 2 n e + d) / 2d): move X until 0 <= num - 2d X < 2d.
    const int128 num = 2 * int128(p0) * d + 2 * int128(n) * e + d, d2 = 2 * int128(d);
    i64 Y = X;
    int128 r = num - d2 * Y;
    while (r < 0) r += d2, --Y;
    while (r >= d2) r -= d2, ++Y;
    return Y;
  };
  return {coordinate(p[0], dx), coordinate(p[1], dy)};
}

// A bound on the segment parameter s: num / den (den > 0), closed or open.
template <class T>
struct Bound {
  T num, den;
  bool closed;
};

template <class T>
int compare(const Bound<T>& a, const Bound<T>& b) {
  const T l = a.num * b.den, r = b.num * a.den;
  return (l > r) - (l < r);
}

// Does segment pq meet the half-open pixel centred at c? Doubled
// coordinates keep the pixel's sides integral: x in [2cx - 1, 2cx + 1).
// T: int128 for grid points (|v| <= 2^53: every product < 2^112), mpq_class
// for original points off the grid (in grid units).
template <class T, class Pt>
bool meets_pixel(const Pt& p, const Pt& q, const GridPoint& c) {
  Bound<T> lo{T(0), T(1), true}, hi{T(1), T(1), true};
  auto tighten_lo = [&](Bound<T> b) {
    const int s = compare(b, lo);
    if (s > 0 || (s == 0 && !b.closed)) lo = b;
  };
  auto tighten_hi = [&](Bound<T> b) {
    const int s = compare(b, hi);
    if (s < 0 || (s == 0 && !b.closed)) hi = b;
  };
  for (int k = 0; k < 2; ++k) {
    const T P = 2 * T(p[k]), D = 2 * (T(q[k]) - T(p[k]));
    const T L = 2 * T(static_cast<long>(c[k])) - 1, H = 2 * T(static_cast<long>(c[k])) + 1;
    if (D == 0) {
      if (P < L || P >= H) return false;
    } else if (D > 0) {
      tighten_lo({L - P, D, true});
      tighten_hi({H - P, D, false});
    } else {
      tighten_hi({P - L, -D, true});
      tighten_lo({P - H, -D, false});
    }
  }
  const int s = compare(lo, hi);
  return s < 0 || (s == 0 && lo.closed && hi.closed);
}

// ---------------------------------------------------------------------------
// Original segments off the grid (GridGraph::orig).
// ---------------------------------------------------------------------------

// Orientation of original points: the float kernel's exact predicate.
int orient(const OrigPoint& a, const OrigPoint& b, const OrigPoint& c) {
  return fp::diff_det_sign(b[0], a[0], c[1], a[1], b[1], a[1], c[0], a[0]);
}

// v * 2^shift exactly (a double's value in grid units).
mpq_class in_grid_units(double v, int shift) {
  mpq_class r(v);  // exact
  if (shift > 0)
    mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(shift));
  else if (shift < 0)
    mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(-shift));
  return r;
}

std::array<mpq_class, 2> in_grid_units(const OrigPoint& p, int shift) {
  return {in_grid_units(p[0], shift), in_grid_units(p[1], shift)};
}

i64 floor_half_up(const mpq_class& v) {  // floor(v + 1/2)
  const mpq_class h = v + mpq_class(1, 2);
  mpz_class f;
  mpz_fdiv_q(f.get_mpz_t(), h.get_num_mpz_t(), h.get_den_mpz_t());
  return f.get_si();
}

// The hot pixel of the crossing of original segments pq and ab (crossing
// properly), exactly.
GridPoint crossing_pixel(const OrigPoint& p0, const OrigPoint& q0, const OrigPoint& a0,
                         const OrigPoint& b0, int shift) {
  const auto p = in_grid_units(p0, shift), q = in_grid_units(q0, shift);
  const auto a = in_grid_units(a0, shift), b = in_grid_units(b0, shift);
  const mpq_class dx = q[0] - p[0], dy = q[1] - p[1], ex = b[0] - a[0], ey = b[1] - a[1];
  const mpq_class t = ((a[0] - p[0]) * ey - (a[1] - p[1]) * ex) / (dx * ey - dy * ex);
  return {floor_half_up(p[0] + t * dx), floor_half_up(p[1] + t * dy)};
}

// ---- the same without GMP: original end points as exact doubles in grid units ----

using GridUnits = std::array<double, 2>;

thread_local bool t_reference_arithmetic = false;

// v * 2^shift exactly: |v * 2^shift| <= 2^53 (the grid's range) and the float
// kernel's values are at least 2^-200, so the result is a normal double.
GridUnits grid_units(const OrigPoint& p, int shift) {
  return {std::ldexp(p[0], shift), std::ldexp(p[1], shift)};
}

// A bound on the segment parameter, (n0 - n1) / (d0 - d1) with d0 > d1.
struct DBound {
  double n0, n1, d0, d1;
  bool closed;
};
// sign(a - b) = sign((a.n0 - a.n1)(b.d0 - b.d1) - (b.n0 - b.n1)(a.d0 - a.d1)), exactly.
int compare(const DBound& a, const DBound& b) {
  return fp::diff_det_sign(a.n0, a.n1, b.d0, b.d1, b.n0, b.n1, a.d0, a.d1);
}

constexpr double kExactHalfLimit = 0x1p51;  // |c| below it: c +- 1/2 is an exact double

// meets_pixel for an original segment off the grid (p, q in grid units):
// the same comparisons, each exact. Pixel sides c +- 1/2 are exact doubles
// for |c| < 2^51; beyond, the rational version.
bool meets_pixel_off(const GridUnits& p, const GridUnits& q, const GridPoint& c) {
  if (t_reference_arithmetic || std::fabs(double(c[0])) >= kExactHalfLimit ||
      std::fabs(double(c[1])) >= kExactHalfLimit) {
    // p and q are exact: their rationals are the originals in grid units.
    const std::array<mpq_class, 2> op{mpq_class(p[0]), mpq_class(p[1])};
    const std::array<mpq_class, 2> oq{mpq_class(q[0]), mpq_class(q[1])};
    return meets_pixel<mpq_class>(op, oq, c);
  }
  DBound lo{0, 0, 1, 0, true}, hi{1, 0, 1, 0, true};
  auto tighten_lo = [&](const DBound& b) {
    const int s = compare(b, lo);
    if (s > 0 || (s == 0 && !b.closed)) lo = b;
  };
  auto tighten_hi = [&](const DBound& b) {
    const int s = compare(b, hi);
    if (s < 0 || (s == 0 && !b.closed)) hi = b;
  };
  for (int k = 0; k < 2; ++k) {
    const double P = p[k], Q = q[k];
    const double L = double(c[k]) - 0.5, H = double(c[k]) + 0.5;
    if (Q == P) {
      if (P < L || P >= H) return false;
    } else if (Q > P) {
      tighten_lo({L, P, Q, P, true});
      tighten_hi({H, P, Q, P, false});
    } else {
      tighten_hi({P, L, P, Q, true});
      tighten_lo({P, H, P, Q, false});
    }
  }
  const int s = compare(lo, hi);
  return s < 0 || (s == 0 && lo.closed && hi.closed);
}

// sign((p - c) D + N dx) for exact expansions D > 0, N and doubles p, c, dx = q - p:
// the sign of D (x - c), x = p + (N / D) dx the crossing's coordinate.
int side_of_crossing(const fp::Expansion& D, const fp::Expansion& N, double p, double q, double c) {
  double eh, el, dh, dl;
  fp::two_diff(p, c, eh, el);
  fp::two_diff(q, p, dh, dl);
  fp::Expansion g = fp::exact_mul(D, eh, el);
  g.add(fp::exact_mul(N, dh, dl));
  return g.sign();
}

// One coordinate of the hot pixel of a crossing: floor(x + 1/2) for
// x = p + (N / D) (q - p), D > 0. The long double estimate v = x + 1/2 is
// off by at most 2^-61 (|p| + |q - p| + 1) (N and D to 2^-64 relative, the
// quotient, the difference, the product and the two sums each one rounding
// of 2^-64 relative, |t| <= 1, |x| <= |p| + |q - p|); 2^-56 of that leaves a
// factor 32. Farther than that from an integer, floor(v) is floor(x + 1/2);
// otherwise X is checked, x in [X - 1/2, X + 1/2), and moved exactly.
bool crossing_coordinate(const fp::Expansion& D, const fp::Expansion& N, long double t, double p,
                         double q, i64& X) {
  const long double lp = p, dx = static_cast<long double>(q) - lp;
  const long double v = lp + t * dx + 0.5L;
  const long double f = std::floor(v);
  if (!(std::fabs(f) < kExactHalfLimit)) return false;
  X = static_cast<i64>(f);
  const long double bound = 0x1p-56L * (std::fabs(lp) + std::fabs(dx) + 1);
  if (v - f > bound && f + 1 - v > bound) return true;
  for (int guard = 0; guard < 4; ++guard) {
    if (side_of_crossing(D, N, p, q, double(X) + 0.5) >= 0) {  // x >= X + 1/2
      ++X;
    } else if (side_of_crossing(D, N, p, q, double(X) - 0.5) < 0) {  // x < X - 1/2
      --X;
    } else {
      return std::fabs(double(X)) < kExactHalfLimit;
    }
  }
  return false;  // not reached: the estimate is off by less than one unit
}

// The hot pixel of the crossing of original segments pq and ab (crossing
// properly), exactly, without GMP when the coordinates allow.
GridPoint crossing_pixel_off(const OrigPoint& p0, const OrigPoint& q0, const OrigPoint& a0,
                             const OrigPoint& b0, int shift) {
  if (!t_reference_arithmetic) {
    const GridUnits p = grid_units(p0, shift), q = grid_units(q0, shift);
    const GridUnits a = grid_units(a0, shift), b = grid_units(b0, shift);
    // t = N / D: D = cross(q - p, b - a), N = cross(a - p, b - a).
    fp::Expansion D = fp::diff_det_expansion(q[0], p[0], b[1], a[1], q[1], p[1], b[0], a[0]);
    fp::Expansion N = fp::diff_det_expansion(a[0], p[0], b[1], a[1], a[1], p[1], b[0], a[0]);
    if (D.sign() < 0) D = D.negated(), N = N.negated();
    double nh, nl, dh, dl;
    N.approx(nh, nl);
    D.approx(dh, dl);
    const long double t = (static_cast<long double>(nh) + nl) / (static_cast<long double>(dh) + dl);
    GridPoint r;
    if (D.sign() > 0 && crossing_coordinate(D, N, t, p[0], q[0], r[0]) &&
        crossing_coordinate(D, N, t, p[1], q[1], r[1]))
      return r;
  }
  return crossing_pixel(p0, q0, a0, b0, shift);
}

// A piece of input edge src's snapped path from a to b (a < b), with the
// edge's multiplicity, negated when the edge runs b -> a there: 12 bytes,
// the multiplicity read from the edge.
struct Fragment {
  std::uint32_t a, b;
  std::uint32_t src_neg;  // src * 2 + (1 if negated)
  std::uint32_t src() const { return src_neg >> 1; }
};

struct ActiveEdge {
  i64 xmax, ymin, ymax;  // widened by one unit for an edge off the grid
  std::uint32_t edge;
};

// Working storage kept per thread between calls (capacity only; trimmed by
// trim_snap_round_space).
struct SnapRoundSpace {
  std::vector<GridPoint> hot, cell_pts;
  std::vector<std::uint32_t> order, cell_start, cell_items, fill, frag_start;
  std::vector<ActiveEdge> active_edges;
  std::vector<Fragment> frags, sorted;
  std::vector<std::pair<int128, std::uint32_t>> hits;
  std::vector<std::pair<i64, std::uint32_t>> hits64;  // grid points below 2^30
  std::vector<u64> keys64, tmp64;
  std::vector<uint128> keys128, tmp128;
};

SnapRoundSpace& snap_round_space() {
  thread_local SnapRoundSpace space;
  return space;
}

// Sorts `keys` (values below 2^bits) by an LSD radix sort of 11-bit digits,
// skipping the digits on which every key agrees; `tmp` is scratch.
template <class Key>
void radix_sort(std::vector<Key>& keys, std::vector<Key>& tmp, int bits) {
  constexpr int kDigit = 11;
  constexpr std::size_t kBuckets = std::size_t(1) << kDigit;
  const int passes = (bits + kDigit - 1) / kDigit;
  const std::size_t n = keys.size();
  std::vector<std::uint32_t> count(kBuckets * static_cast<std::size_t>(passes), 0);
  for (const Key k : keys)
    for (int d = 0; d < passes; ++d)
      ++count[d * kBuckets + static_cast<std::size_t>((k >> (d * kDigit)) & (kBuckets - 1))];
  tmp.resize(n);
  for (int d = 0; d < passes; ++d) {
    std::uint32_t* c = count.data() + d * kBuckets;
    if (c[static_cast<std::size_t>((keys[0] >> (d * kDigit)) & (kBuckets - 1))] == n) continue;
    std::uint32_t sum = 0;
    for (std::size_t b = 0; b < kBuckets; ++b) {
      const std::uint32_t t = c[b];
      c[b] = sum;
      sum += t;
    }
    for (const Key k : keys)
      tmp[c[static_cast<std::size_t>((k >> (d * kDigit)) & (kBuckets - 1))]++] = k;
    keys.swap(tmp);
  }
}

// Below this many crossing pixels a comparison sort is cheaper.
constexpr std::size_t kRadixMinPixels = 512;

// hot[0, first) is sorted and free of repeats (the graph's points); the
// crossing pixels hot[first, end) are sorted (as one integer key per pixel,
// (x - min x) * 2^by + (y - min y), by a radix sort when there are many),
// and made unique in place.
template <class Key>
void sort_crossing_pixels(std::vector<GridPoint>& hot, std::size_t first, std::vector<Key>& keys,
                          std::vector<Key>& tmp, i64 minx, i64 miny, int by, int bits) {
  const auto tail = hot.begin() + static_cast<std::ptrdiff_t>(first);
  keys.clear();
  for (auto it = tail; it != hot.end(); ++it)
    keys.push_back((Key(u64((*it)[0] - minx)) << by) | Key(u64((*it)[1] - miny)));
  if (keys.size() >= kRadixMinPixels)
    radix_sort(keys, tmp, bits);
  else
    std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  const Key ymask = (Key(1) << by) - 1;
  auto out = tail;
  for (const Key k : keys) *out++ = {minx + i64(u64(k >> by)), miny + i64(u64(k & ymask))};
  hot.erase(out, hot.end());
}

// Then merged with the graph's points (a crossing pixel may be a vertex's):
// the hot pixels in lexicographic order, each once. ws.cell_pts is the
// merge's target (swapped in: its contents are rebuilt later).
void sort_hot(std::vector<GridPoint>& hot, std::size_t first, SnapRoundSpace& ws) {
  if (hot.size() == first) return;
  const auto tail = hot.begin() + static_cast<std::ptrdiff_t>(first);
  i64 minx = (*tail)[0], maxx = minx, miny = (*tail)[1], maxy = miny;
  for (auto it = tail; it != hot.end(); ++it) {
    minx = std::min(minx, (*it)[0]), maxx = std::max(maxx, (*it)[0]);
    miny = std::min(miny, (*it)[1]), maxy = std::max(maxy, (*it)[1]);
  }
  // |v| <= 2^53 + 1: each range is below 2^55.
  const int bx = std::bit_width(u64(maxx - minx)), by = std::bit_width(u64(maxy - miny));
  if (bx + by <= 64)
    sort_crossing_pixels(hot, first, ws.keys64, ws.tmp64, minx, miny, by, bx + by);
  else
    sort_crossing_pixels(hot, first, ws.keys128, ws.tmp128, minx, miny, by, bx + by);
  std::vector<GridPoint>& merged = ws.cell_pts;
  merged.resize(hot.size());
  const auto end = std::merge(hot.begin(), hot.begin() + static_cast<std::ptrdiff_t>(first),
                              hot.begin() + static_cast<std::ptrdiff_t>(first), hot.end(),
                              merged.begin(), grid_less);
  merged.erase(std::unique(merged.begin(), end, same_point), merged.end());
  hot.swap(merged);
}

}  // namespace

void set_snap_round_reference_arithmetic(bool on) {
  t_reference_arithmetic = on;
}

void trim_snap_round_space(std::size_t& budget) {
  SnapRoundSpace& ws = snap_round_space();
  keep_within_all(budget, ws.hot, ws.cell_pts, ws.order, ws.cell_start, ws.cell_items, ws.fill,
                  ws.frag_start, ws.active_edges, ws.frags, ws.sorted, ws.hits, ws.hits64,
                  ws.keys64, ws.tmp64, ws.keys128, ws.tmp128);
}

void snap_round(const GridGraph& in, GridGraph& out) {
  const auto& P = in.pts;
  const auto& E = in.edges;
  // Fragments carry an edge index and a sign bit in 32 bits.
  if (E.size() >= (std::size_t(1) << 31))
    throw std::length_error("snap rounding: more than 2^31 - 1 edges");
  const std::size_t first_off = E.size() - in.orig.size();  // edges off the grid from here
  const bool any_off = !in.orig.empty();
  auto off = [&](std::uint32_t e) { return e >= first_off; };
  auto orig_a = [&](std::uint32_t e) -> OrigPoint {
    if (off(e)) return {in.orig[e - first_off][0], in.orig[e - first_off][1]};
    return {std::ldexp(double(P[E[e].a][0]), -in.shift),
            std::ldexp(double(P[E[e].a][1]), -in.shift)};
  };
  auto orig_b = [&](std::uint32_t e) -> OrigPoint {
    if (off(e)) return {in.orig[e - first_off][2], in.orig[e - first_off][3]};
    return {std::ldexp(double(P[E[e].b][0]), -in.shift),
            std::ldexp(double(P[E[e].b][1]), -in.shift)};
  };
  i64 mag = 0;
  for (const auto& p : P) mag = std::max<i64>({mag, std::llabs(p[0]), std::llabs(p[1])});
  const bool small = mag <= (i64(1) << 40), tiny = mag < (i64(1) << 30);

  // 1. Hot pixels: every vertex, every proper crossing (candidate pairs by a
  //    sweep over the edges' x-intervals; vertices are sorted by x already).
  SnapRoundSpace& ws = snap_round_space();
  std::vector<GridPoint>& hot = ws.hot;
  hot.assign(P.begin(), P.end());
  {
    std::vector<std::uint32_t>& order = ws.order;
    order.resize(E.size());
    std::iota(order.begin(), order.end(), 0u);
    auto by_a = [&](std::uint32_t i, std::uint32_t j) {
      return E[i].a < E[j].a;  // a's x is the edge's x minimum
    };
    // Merged edges come sorted by a already (but for the originals off the grid).
    if (!std::is_sorted(order.begin(), order.end(), by_a))
      std::sort(order.begin(), order.end(), by_a);
    // Active edges with their extents inline (no indirection in the scan).
    // An original segment off the grid lies within half a unit of its grid
    // end points' box: its extents are widened by one unit, and an edge is
    // dropped only once no later edge (whose original may start a unit to
    // the left) can reach it.
    const i64 reach = any_off ? 1 : 0;
    std::vector<ActiveEdge>& active = ws.active_edges;
    active.clear();
    for (std::uint32_t i : order) {
      const GridPoint& p = P[E[i].a];
      const GridPoint& q = P[E[i].b];
      const i64 w = off(i) ? 1 : 0;
      const i64 ylo = std::min(p[1], q[1]) - w, yhi = std::max(p[1], q[1]) + w;
      std::size_t keep = 0;
      for (std::size_t k = 0; k < active.size(); ++k) {
        const ActiveEdge& ae = active[k];
        if (ae.xmax < p[0] - reach) continue;  // ended left of every later edge: drop
        if (keep != k) active[keep] = ae;      // (ae stays valid: keep < k)
        ++keep;
        if (ae.ymax < ylo || ae.ymin > yhi) continue;
        const std::uint32_t j = ae.edge;
        if (off(i) || off(j)) {
          const OrigPoint op = orig_a(i), oq = orig_b(i), oa = orig_a(j), ob = orig_b(j);
          if (properly_cross(op, oq, oa, ob))
            hot.push_back(crossing_pixel_off(op, oq, oa, ob, in.shift));
          continue;
        }
        const GridPoint& a = P[E[j].a];
        const GridPoint& b = P[E[j].b];
        if (tiny ? properly_cross(p, q, a, b, SmallOrient{}) : properly_cross(p, q, a, b))
          hot.push_back(tiny ? crossing_pixel_tiny(p, q, a, b) : crossing_pixel(p, q, a, b, small));
      }
      active.resize(keep);
      active.push_back({q[0] + w, ylo, yhi, i});
    }
  }
  sort_hot(hot, P.size(), ws);
  {
    std::size_t budget = workspace_budget();
    keep_within_all(budget, ws.keys64, ws.tmp64, ws.keys128, ws.tmp128);
  }

  // 2. Buckets: one to four cells per hot pixel on average, square cells
  //    whose side is a power of two (cell indices by shifts).
  const i64 minx = hot.front()[0], maxx = hot.back()[0];
  i64 miny = hot.front()[1], maxy = miny;
  for (const auto& h : hot) miny = std::min(miny, h[1]), maxy = std::max(maxy, h[1]);
  const i64 extent = std::max(maxx - minx, maxy - miny) + 1;
  const i64 cells_per_side =
      std::max<i64>(1, static_cast<i64>(std::ceil(std::sqrt(static_cast<double>(hot.size())))));
  int sh = 0;  // cell side 2^sh: the largest power of two <= extent / cells_per_side
  while (sh < 62 && (i64(2) << sh) * cells_per_side <= extent) ++sh;
  const i64 ncx = ((maxx - minx) >> sh) + 1, ncy = ((maxy - miny) >> sh) + 1;
  std::vector<std::uint32_t>& cell_start = ws.cell_start;
  cell_start.assign(static_cast<std::size_t>(ncx * ncy) + 1, 0);
  auto cell_of = [&](const GridPoint& h) {
    return static_cast<std::size_t>(((h[0] - minx) >> sh) * ncy + ((h[1] - miny) >> sh));
  };
  for (const auto& h : hot) ++cell_start[cell_of(h) + 1];
  std::partial_sum(cell_start.begin(), cell_start.end(), cell_start.begin());
  std::vector<std::uint32_t>& cell_items = ws.cell_items;
  cell_items.resize(hot.size());
  {
    std::vector<std::uint32_t>& fill = ws.fill;
    fill.assign(cell_start.begin(), cell_start.end() - 1);
    for (std::uint32_t i = 0; i < hot.size(); ++i) cell_items[fill[cell_of(hot[i])]++] = i;
  }
  // The points themselves in cell order: a column's cells are contiguous,
  // so the scan below reads memory in order.
  std::vector<GridPoint>& cell_pts = ws.cell_pts;
  cell_pts.resize(hot.size());
  for (std::size_t k = 0; k < hot.size(); ++k) cell_pts[k] = hot[cell_items[k]];

  // 3. Each edge through the hot pixels it meets, in order along it (the
  //    order of the pixel centres' projections on the grid direction q - p,
  //    which is the order along the original segment too: rounding keeps
  //    each coordinate's order weakly).
  std::vector<Fragment>& frags = ws.frags;
  frags.clear();
  frags.reserve(E.size() + 2 * (hot.size() - P.size()) + E.size() / 8);  // a crossing: two
  std::vector<std::pair<int128, std::uint32_t>>& hits = ws.hits;
  std::vector<std::pair<i64, std::uint32_t>>& hits64 = ws.hits64;  // tiny: keys < 2^63
  const int shift = in.shift;
  for (std::uint32_t ei = 0; ei < E.size(); ++ei) {
    const GraphEdge& e = E[ei];
    const GridPoint& p = P[e.a];
    const GridPoint& q = P[e.b];
    const bool is_off = off(ei);
    const i64 w = is_off ? 1 : 0;  // an original off the grid: one more unit around
    GridUnits opd{}, oqd{};
    if (is_off) opd = grid_units(orig_a(ei), shift), oqd = grid_units(orig_b(ei), shift);
    const i64 dx = q[0] - p[0], dy = q[1] - p[1];  // dx >= 0 (a < b)
    const i64 l1 = dx + (dy < 0 ? -dy : dy), ylo = std::min(p[1], q[1]), yhi = std::max(p[1], q[1]);
    const double ddx = double(dx), ddy = double(dy);
    const double half_l1 = (std::fabs(ddx) + std::fabs(ddy)) * (0.5 + 0x1p-50);
    hits.clear();
    hits64.clear();
    const double margin =
        2.0 + double(w) +
        1e-12 * (std::fabs(double(p[1])) + std::fabs(double(q[1])) + std::fabs(double(dy)));
    const i64 xa = std::max(p[0] - w, minx), xb = std::min(q[0] + w, maxx);
    for (i64 cx = (xa - minx) >> sh; xa <= xb && cx <= (xb - minx) >> sh; ++cx) {
      const i64 x0 = std::max(xa, minx + (cx << sh)),
                x1 = std::min(xb, minx + ((cx + 1) << sh) - 1);
      double ya, yb;
      if (dx == 0) {
        ya = double(std::min(p[1], q[1]));
        yb = double(std::max(p[1], q[1]));
      } else {
        const double slope = double(dy) / double(dx);
        const double y0 = double(p[1]) + (double(x0 - p[0]) - 0.5) * slope;
        const double y1 = double(p[1]) + (double(x1 - p[0]) + 0.5) * slope;
        ya = std::max(std::min(y0, y1), double(std::min(p[1], q[1])));
        yb = std::min(std::max(y0, y1), double(std::max(p[1], q[1])));
      }
      const i64 lo = std::max(miny, floor_i64(ya - margin));
      const i64 hi = std::min(maxy, -floor_i64(-(yb + margin)));  // the ceiling
      if (lo > hi) continue;
      const i64 cy0 = (lo - miny) >> sh, cy1 = (hi - miny) >> sh;
      const std::size_t c0 = static_cast<std::size_t>(cx * ncy + cy0);
      const std::size_t c1 = static_cast<std::size_t>(cx * ncy + cy1);
      for (std::uint32_t k = cell_start[c0]; k < cell_start[c1 + 1]; ++k) {
        const GridPoint& h = cell_pts[k];
        if (h[0] < x0 || h[0] > x1) continue;
        // Distance filter: the pixel meets the segment's line only if
        // |cross(q - p, h - p)| <= (|dx| + |dy|) / 2 (half the pixel's
        // width projected on the normal); in doubles the cross product is
        // off by at most 2^-50 of its terms' magnitude. An original off the
        // grid is within half a unit of the grid segment's end points: the
        // slack grows by (|dx| + |dy|) + 1.
        {
          const double hx = double(h[0] - p[0]), hy = double(h[1] - p[1]);
          const double t1 = ddx * hy, t2 = ddy * hx;
          const double cr = std::fabs(t1 - t2);
          const double slack = is_off ? 2 * half_l1 + 2 : 0;
          if (cr > half_l1 + slack + 0x1p-50 * (std::fabs(t1) + std::fabs(t2)) + 1) continue;
        }
        // Fast accept (most of an edge's hits: its own crossings): the
        // pixel lies strictly inside the segment's bounding box (by a unit
        // in each axis) and the line passes through the pixel's interior,
        // 2 |cross| < |dx| + |dy|, exactly; then the segment meets the open
        // pixel. Otherwise the exact test decides.
        bool met = same_point(h, p) || same_point(h, q);
        // (Below 2^30 the products are under 2^62: int64.)
        if (!met && !is_off && h[0] > p[0] && h[0] < q[0] && h[1] > ylo && h[1] < yhi) {
          if (tiny) {
            const i64 cr = dx * (h[1] - p[1]) - dy * (h[0] - p[0]);
            met = 2 * (cr < 0 ? -cr : cr) < l1;
          } else {
            const int128 cr = int128(dx) * (h[1] - p[1]) - int128(dy) * (h[0] - p[0]);
            met = 2 * (cr < 0 ? -cr : cr) < int128(l1);
          }
        }
        if (!met && (is_off ? !meets_pixel_off(opd, oqd, h) : !meets_pixel<int128>(p, q, h)))
          continue;
        if (tiny)
          hits64.emplace_back((h[0] - p[0]) * dx + (h[1] - p[1]) * dy, cell_items[k]);
        else
          hits.emplace_back(int128(h[0] - p[0]) * dx + int128(h[1] - p[1]) * dy, cell_items[k]);
      }
    }
    // p's and q's own pixels are hot and met, with the smallest and largest keys.
    auto emit = [&](auto& hv) {
      std::sort(hv.begin(), hv.end());
      for (std::size_t i = 0; i + 1 < hv.size(); ++i) {
        const std::uint32_t u = hv[i].second, v = hv[i + 1].second;
        if (u == v) continue;
        if (u < v)
          frags.push_back({u, v, ei << 1});
        else
          frags.push_back({v, u, (ei << 1) | 1});
      }
    };
    if (tiny)
      emit(hits64);
    else
      emit(hits);
  }

  // The search structures are not needed from here: large ones go back now,
  // which lowers the call's peak (KeepWorkspace keeps them).
  {
    std::size_t budget = workspace_budget();
    keep_within_all(budget, ws.cell_pts, ws.cell_items, ws.cell_start, ws.hits, ws.hits64,
                    ws.active_edges, ws.order);
  }

  // 4. Merge coincident fragments: counting sort by a, then by b within
  //    each a (short runs), summing multiplicities, dropping zeros.
  const std::size_t H = hot.size();
  std::vector<std::uint32_t>& fs = ws.frag_start;
  fs.assign(H + 1, 0);
  for (const Fragment& f : frags) ++fs[f.a + 1];
  std::partial_sum(fs.begin(), fs.end(), fs.begin());
  std::vector<Fragment>& sorted = ws.sorted;
  sorted.resize(frags.size());
  {
    std::vector<std::uint32_t>& fill = ws.fill;
    fill.assign(fs.begin(), fs.end() - 1);
    for (const Fragment& f : frags) sorted[fill[f.a]++] = f;
  }
  {
    std::size_t budget = workspace_budget();
    keep_within_all(budget, frags);
  }
  out.pts.swap(hot);  // hot keeps out.pts's old storage as scratch
  out.edges.clear();
  out.orig.clear();
  out.src.clear();
  out.shift = 0;
  out.edges.reserve(sorted.size());
  out.src.reserve(sorted.size());
  auto weight = [&](const Fragment& f) { return f.src_neg & 1 ? -E[f.src()].w : E[f.src()].w; };
  for (std::size_t v = 0; v < H; ++v) {
    const auto b = sorted.begin() + fs[v], e = sorted.begin() + fs[v + 1];
    if (e - b > 1) std::sort(b, e, [](const Fragment& x, const Fragment& y) { return x.b < y.b; });
    const std::size_t first = out.edges.size();
    for (auto it = b; it != e; ++it) {
      if (out.edges.size() > first && out.edges.back().b == it->b) {
        out.edges.back().w += weight(*it);
        out.src.back() = std::min(out.src.back(), it->src());
      } else {
        out.edges.push_back({it->a, it->b, weight(*it)});
        out.src.push_back(it->src());
      }
    }
  }
  std::size_t n = 0;  // drop the edges whose multiplicities cancel
  for (std::size_t i = 0; i < out.edges.size(); ++i)
    if (out.edges[i].w != 0) out.edges[n] = out.edges[i], out.src[n++] = out.src[i];
  out.edges.resize(n);
  out.src.resize(n);
}

GridGraph snap_round(const GridGraph& in) {
  GridGraph out;
  snap_round(in, out);
  return out;
}

}  // namespace clipkit::tess::detail
