// Error-free transformations and floating-point expansions (Shewchuk 1997,
// "Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric
// Predicates"). These make the FloatKernel's predicates exact: a fast double
// evaluation with a proven error bound decides almost every case, and an
// exact expansion evaluation decides the rest.
//
// Domain (FloatKernel::check): every coordinate is 0 or has magnitude in
// [2^-200, 2^200]. Then every product of two coordinate differences and every
// expansion component below is an exact double: no overflow (|diff| <= 2^201,
// degree-3 terms <= 2^603) and no underflow (all values are multiples of 2^-252,
// degree-3 terms multiples of 2^-756 > 2^-1074).
#pragma once

#include <cmath>
#include <cstddef>

#include "clipkit/core/geometry.hpp"

namespace clipkit::fp {

inline constexpr double kEps = 0x1p-53;  // unit roundoff u of binary64

// s + e == a + b exactly, |e| <= ulp(s)/2.
inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a;
  const double av = s - bv;
  e = (a - av) + (b - bv);
}

// Requires |a| >= |b| (or a == 0).
inline void fast_two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  e = b - (s - a);
}

inline void two_diff(double a, double b, double& d, double& e) {
  d = a - b;
  const double bv = a - d;
  const double av = d + bv;
  e = (a - av) + (bv - b);
}

// p + e == a * b exactly (no underflow/overflow in the domain above).
inline void two_product(double a, double b, double& p, double& e) {
  p = a * b;
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA)
  e = __builtin_fma(a, b, -p);
#else
  constexpr double splitter = 134217729.0;  // 2^27 + 1
  double c = splitter * a;
  const double ahi = c - (c - a), alo = a - ahi;
  c = splitter * b;
  const double bhi = c - (c - b), blo = b - bhi;
  e = alo * blo - (((p - ahi * bhi) - alo * bhi) - ahi * blo);
#endif
}

// A nonoverlapping expansion: components in increasing magnitude, zeros removed;
// its value is the exact sum of the components. Fixed capacity, no allocation.
class Expansion {
 public:
  static constexpr std::size_t kCapacity = 160;

  Expansion() = default;
  explicit Expansion(double v) {
    if (v != 0) c_[n_++] = v;
  }

  // this += b, exactly (Shewchuk's GROW-EXPANSION with zero elimination).
  void add(double b) {
    if (b == 0) return;
    std::size_t out = 0;
    double q = b;
    for (std::size_t i = 0; i < n_; ++i) {
      double s, e;
      two_sum(q, c_[i], s, e);
      q = s;
      if (e != 0) c_[out++] = e;
    }
    if (q != 0) c_[out++] = q;
    n_ = out;
  }
  void add(const Expansion& o) {
    for (std::size_t i = 0; i < o.n_; ++i) add(o.c_[i]);
  }
  void sub(const Expansion& o) {
    for (std::size_t i = 0; i < o.n_; ++i) add(-o.c_[i]);
  }
  // Adds a * b exactly.
  void add_product(double a, double b) {
    double p, e;
    two_product(a, b, p, e);
    add(e);
    add(p);
  }
  // Returns this * b exactly.
  Expansion scaled(double b) const {
    Expansion r;
    for (std::size_t i = 0; i < n_; ++i) r.add_product(c_[i], b);
    return r;
  }
  Expansion negated() const {
    Expansion r = *this;
    for (std::size_t i = 0; i < n_; ++i) r.c_[i] = -r.c_[i];
    return r;
  }

  // Sign of the exact value: the sign of the largest component.
  int sign() const { return n_ == 0 ? 0 : (c_[n_ - 1] > 0 ? 1 : -1); }
  bool is_zero() const { return n_ == 0; }
  std::size_t size() const { return n_; }

  // hi + lo approximates the value with relative error below 2^-100.
  void approx(double& hi, double& lo) const {
    if (n_ == 0) {
      hi = lo = 0;
      return;
    }
    // The top component carries the value to within ulp(top); the rest, summed
    // naively, supplies the next ~50 bits.
    double rest = 0;
    for (std::size_t i = 0; i + 1 < n_; ++i) rest += c_[i];
    fast_two_sum(c_[n_ - 1], rest, hi, lo);
  }
  double estimate() const {
    double hi, lo;
    approx(hi, lo);
    return hi;
  }

 private:
  double c_[kCapacity];
  std::size_t n_ = 0;
};

// (a - b) as an exact expansion.
inline Expansion exact_diff(double a, double b) {
  double d, e;
  two_diff(a, b, d, e);
  Expansion r(e);
  r.add(d);
  return r;
}

// x * y exactly, for expansions of a few components.
inline Expansion exact_mul(const Expansion& x, double hi, double lo) {
  Expansion r = x.scaled(lo);
  r.add(x.scaled(hi));
  return r;
}

// q ~= (nh + nl) / (dh + dl) with relative error below ~2^-100 before the final
// rounding; the returned double is within ulp(q)/2 + 2^-99 |q| of the exact quotient.
inline double dd_div(double nh, double nl, double dh, double dl) {
  const double q1 = nh / dh;
  double ph, pl;
  two_product(q1, dh, ph, pl);
  const double r = (((nh - ph) - pl) + nl) - q1 * dl;
  const double q2 = r / dh;
  return q1 + q2;
}

// Exact expansion quotient rounded: within ulp/2 + 2^-98 relative of num/den.
inline double exp_div(const Expansion& num, const Expansion& den) {
  double nh, nl, dh, dl;
  num.approx(nh, nl);
  den.approx(dh, dl);
  return dd_div(nh, nl, dh, dl);
}

// (a0 - a1)(b0 - b1) - (c0 - c1)(d0 - d1) as an exact expansion (<= 16 terms).
Expansion diff_det_expansion(double a0, double a1, double b0, double b1, double c0, double c1,
                             double d0, double d1);

// Exact sign of (a0 - a1)(b0 - b1) - (c0 - c1)(d0 - d1). The fast path uses
// Shewchuk's orient2d bound: with every difference and product rounded once and
// the final difference rounded once, |error| <= (3u + 16u^2)(|AB| + |CD|).
int diff_det_sign_exact(double a0, double a1, double b0, double b1, double c0, double c1, double d0,
                        double d1);

CLIPKIT_ALWAYS_INLINE int diff_det_sign(double a0, double a1, double b0, double b1, double c0,
                                        double c1, double d0, double d1) {
  const double l = (a0 - a1) * (b0 - b1);
  const double r = (c0 - c1) * (d0 - d1);
  const double det = l - r;
  constexpr double kBound = (3.0 + 16.0 * kEps) * kEps;
  const double err = kBound * (std::fabs(l) + std::fabs(r));
  if (det > err) return 1;
  if (-det > err) return -1;
  return diff_det_sign_exact(a0, a1, b0, b1, c0, c1, d0, d1);
}

}  // namespace clipkit::fp
