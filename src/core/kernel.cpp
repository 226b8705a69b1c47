// Out-of-line constructions of the three kernels.
#include "clipkit/core/kernel.hpp"

#include <cmath>
#include <utility>

#include "clipkit/core/gmp_memory.hpp"
#include "clipkit/core/homogeneous.hpp"

namespace clipkit {

int detail::incircle_exact(const Rational& ax, const Rational& ay, const Rational& bx,
                           const Rational& by, const Rational& cx, const Rational& cy,
                           const Rational& px, const Rational& py) {
  const Rational adx = ax - px, ady = ay - py;
  const Rational bdx = bx - px, bdy = by - py;
  const Rational cdx = cx - px, cdy = cy - py;
  const Rational det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                       (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                       (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
  return sgn(det);
}

namespace {

using fp::Expansion;

// (b.x - a.x)(p.y - a.y) - (b.y - a.y)(p.x - a.x) as an exact expansion.
Expansion orient_expansion(const Point2<double>& a, const Point2<double>& b,
                           const Point2<double>& p) {
  return fp::diff_det_expansion(b.x, a.x, p.y, a.y, b.y, a.y, p.x, a.x);
}

double clamp_to(double v, double a, double b) {
  return std::clamp(v, std::min(a, b), std::max(a, b));
}

// Clip-plane distance d_k(h) = h.w + s_k * h[axis] as an exact expansion.
Expansion plane_distance(const HPoint<double>& h, int plane) {
  double s, e;
  fp::two_sum(h.w, plane_sign(plane) * h[plane_axis(plane)], s, e);
  Expansion r(e);
  r.add(s);
  return r;
}

std::int64_t plane_distance(const HPoint<std::int32_t>& h, int plane) {
  return std::int64_t(h.w) + plane_sign(plane) * std::int64_t(h[plane_axis(plane)]);
}

Rational plane_distance(const HPoint<Rational>& h, int plane) {
  return plane_sign(plane) > 0 ? Rational(h.w + h[plane_axis(plane)])
                               : Rational(h.w - h[plane_axis(plane)]);
}

mpz_class mpz_from_i128(int128 v) {
  return mpz_from_int128(v);
}

}  // namespace

// ----- FloatKernel -----

double FloatKernel::coord_at_exact(double u1, double v1, double u2, double v2, double u) {
  double dh, dl, nh, nl, eh, el;
  fp::two_diff(u2, u1, dh, dl);
  fp::two_diff(u, u1, nh, nl);
  fp::two_diff(v2, v1, eh, el);
  Expansion num;
  num.add_product(v1, dl);
  num.add_product(v1, dh);
  num.add_product(nl, el);
  num.add_product(nl, eh);
  num.add_product(nh, el);
  num.add_product(nh, eh);
  Expansion den(dl);
  den.add(dh);
  return fp::exp_div(num, den);
}

FloatKernel::Point FloatKernel::intersect_lines(Point p, Point q, Point a, Point b) {
  if (a.x == b.x) return {a.x, y_at_x(p, q, a.x)};
  if (a.y == b.y) return {x_at_y(p, q, a.y), a.y};
  if (detail::lex_less(q, p)) std::swap(p, q);
  if (detail::lex_less(b, a)) std::swap(a, b);
  const Expansion sp = orient_expansion(a, b, p), sq = orient_expansion(a, b, q);
  Expansion den = sp;
  den.sub(sq);
  Expansion nx = sp.scaled(q.x);
  nx.sub(sq.scaled(p.x));
  Expansion ny = sp.scaled(q.y);
  ny.sub(sq.scaled(p.y));
  double x = clamp_to(fp::exp_div(nx, den), p.x, q.x);
  double y = clamp_to(fp::exp_div(ny, den), p.y, q.y);
  return {clamp_to(x, a.x, b.x), clamp_to(y, a.y, b.y)};
}

// Lines pq and ab in doubles first (docs/ALGORITHMS.md section 2,
// "crossing_point"): s_p = orient(a, b, p), s_q = orient(a, b, q) with
// Shewchuk's bound e = (3u + 16u^2)(|l| + |r|) on each; when both signs are
// certain and opposite, the crossing is interpolated from the nearer end of
// pq (|t| <= 1/2) and returned if its error bound B is at most 4u m (< 4
// ulp(m), m the largest magnitude of p, q, a, b); otherwise intersect_lines.
FloatKernel::Point FloatKernel::crossing_point(Point p, Point q, Point a, Point b) {
  if (a.x == b.x || a.y == b.y) return intersect_lines(p, q, a, b);
  if (detail::lex_less(q, p)) std::swap(p, q);
  if (detail::lex_less(b, a)) std::swap(a, b);
  const double m = std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(q.x), std::fabs(q.y),
                             std::fabs(a.x), std::fabs(a.y), std::fabs(b.x), std::fabs(b.y)});
  if (m <= 0x1p500) [[likely]] {
    constexpr double u = fp::kEps;
    constexpr double tiny = 0x1p-1060;  // absorbs subnormal roundings
    const double bax = b.x - a.x, bay = b.y - a.y;
    const double lp = bax * (p.y - a.y), rp = bay * (p.x - a.x);
    const double lq = bax * (q.y - a.y), rq = bay * (q.x - a.x);
    const double sp = lp - rp, sq = lq - rq;
    const double ep = (3 * u + 16 * u * u) * (std::fabs(lp) + std::fabs(rp)) + tiny;
    const double eq = (3 * u + 16 * u * u) * (std::fabs(lq) + std::fabs(rq)) + tiny;
    if (std::fabs(sp) > ep && std::fabs(sq) > eq && (sp > 0) != (sq > 0)) {
      const bool from_p = std::fabs(sp) <= std::fabs(sq);
      const Point o = from_p ? p : q, f = from_p ? q : p;
      const double n = from_p ? sp : sq, other = from_p ? sq : sp;
      const double en = from_p ? ep : eq, eo = from_p ? eq : ep;
      const double t = n / (n - other);
      const double px = t * (f.x - o.x), py = t * (f.y - o.y);
      const double x = o.x + px, y = o.y + py;
      // |t*/t - 1| <= R with a = en/|n|, b = (en + eo)/(|n| + |other| - en - eo).
      const double ra = en / std::fabs(n);
      const double rb = (en + eo) / (std::fabs(n) + std::fabs(other) - en - eo);
      const double r = ra + rb + ra * rb + 2.01 * u * (1 + ra + rb + ra * rb);
      const double bx = 1.01 * (u * std::fabs(x) + std::fabs(px) * (2.02 * u + r)) + tiny;
      const double by = 1.01 * (u * std::fabs(y) + std::fabs(py) * (2.02 * u + r)) + tiny;
      const double lim = 4 * u * m;
      if (bx <= lim && by <= lim) [[likely]]
        return {clamp_to(clamp_to(x, p.x, q.x), a.x, b.x),
                clamp_to(clamp_to(y, p.y, q.y), a.y, b.y)};
    }
  }
  return intersect_lines(p, q, a, b);
}

double FloatKernel::param_line(Point p, Point q, Point a, Point b) {
  if (a.x == b.x) return param_x(p, q, a.x);
  if (a.y == b.y) return param_y(p, q, a.y);
  const Expansion sp = orient_expansion(a, b, p), sq = orient_expansion(a, b, q);
  Expansion den = sp;
  den.sub(sq);
  return fp::exp_div(sp, den);
}

FloatKernel::HP FloatKernel::hpoint(const HP& p0, const HP& q0, int plane) {
  const bool swap = detail::hlex_less(q0, p0);
  const HP& p = swap ? q0 : p0;
  const HP& q = swap ? p0 : q0;
  const Expansion dp = plane_distance(p, plane), dq = plane_distance(q, plane);
  Expansion den = dp;
  den.sub(dq);
  const int axis = plane_axis(plane);
  HP out;
  for (int m = 0; m < 4; ++m) {
    if (m == axis) continue;
    Expansion num = dp.scaled(q[m]);
    num.sub(dq.scaled(p[m]));
    out[m] = clamp_to(fp::exp_div(num, den), p[m], q[m]);
  }
  out[axis] = -plane_sign(plane) * out.w;  // exactly on the plane
  return out;
}

double FloatKernel::hparam(const HP& p, const HP& q, int plane) {
  const Expansion dp = plane_distance(p, plane), dq = plane_distance(q, plane);
  Expansion den = dp;
  den.sub(dq);
  return fp::exp_div(dp, den);
}

// ----- FixedKernel -----

double FixedKernel::ratio_to_double(i128 n, i128 d) {
  constexpr i128 k53 = i128(1) << 53;
  if (n > -k53 && n < k53 && d > -k53 && d < k53) return double(n) / double(d);
  Rational r(mpz_from_i128(n), mpz_from_i128(d));
  r.canonicalize();  // GMP requires a positive denominator
  return round_to_double(r);
}

FixedKernel::Point FixedKernel::intersect_lines(Point p, Point q, Point a, Point b) {
  if (detail::lex_less(q, p)) std::swap(p, q);
  if (detail::lex_less(b, a)) std::swap(a, b);
  auto orient_value = [&](Point r) {
    return i128(i64(b.x) - a.x) * (i64(r.y) - a.y) - i128(i64(b.y) - a.y) * (i64(r.x) - a.x);
  };
  const i128 sp = orient_value(p), sq = orient_value(q);
  const i128 den = sp - sq;
  const i128 nx = sp * q.x - sq * p.x, ny = sp * q.y - sq * p.y;
  return {static_cast<std::int32_t>(round_div_nearest_even(nx, den)),
          static_cast<std::int32_t>(round_div_nearest_even(ny, den))};
}

double FixedKernel::param_line(Point p, Point q, Point a, Point b) {
  auto orient_value = [&](Point r) {
    return i128(i64(b.x) - a.x) * (i64(r.y) - a.y) - i128(i64(b.y) - a.y) * (i64(r.x) - a.x);
  };
  const i128 sp = orient_value(p), sq = orient_value(q);
  return ratio_to_double(sp, sp - sq);
}

FixedKernel::HP FixedKernel::hpoint(const HP& p0, const HP& q0, int plane) {
  const bool swap = detail::hlex_less(q0, p0);
  const HP& p = swap ? q0 : p0;
  const HP& q = swap ? p0 : q0;
  const i64 dp = plane_distance(p, plane), dq = plane_distance(q, plane);
  const i128 den = i128(dp) - dq;
  const int axis = plane_axis(plane);
  HP out;
  for (int m = 0; m < 4; ++m) {
    if (m == axis) continue;
    const i128 num = i128(dp) * q[m] - i128(dq) * p[m];
    out[m] = static_cast<std::int32_t>(round_div_nearest_even(num, den));
  }
  out[axis] = -plane_sign(plane) * out.w;
  return out;
}

double FixedKernel::hparam(const HP& p, const HP& q, int plane) {
  const i64 dp = plane_distance(p, plane), dq = plane_distance(q, plane);
  return ratio_to_double(dp, i128(dp) - dq);
}

// ----- ExactKernel -----

namespace {

// Every exact construction is a safe point for GMP's failure flag
// (core/gmp_memory.hpp): a value built while GMP was out of memory becomes
// std::bad_alloc here.
template <class T>
T checked(T v) {
  gmp_memory::check();
  return v;
}

// Common-exponent integer images of dyadic rationals: value_i = out_i / 2^K.
template <std::size_t N>
bool dyadic_integers(const Rational* const (&in)[N], mpz_class (&out)[N], mp_bitcnt_t& K) {
  mp_bitcnt_t k[N];
  K = 0;
  for (std::size_t i = 0; i < N; ++i) {
    mpz_srcptr den = in[i]->get_den_mpz_t();
    k[i] = mpz_scan1(den, 0);
    if (mpz_sizeinbase(den, 2) != k[i] + 1) return false;  // not a power of two
    K = std::max(K, k[i]);
  }
  for (std::size_t i = 0; i < N; ++i)
    mpz_mul_2exp(out[i].get_mpz_t(), in[i]->get_num_mpz_t(), K - k[i]);
  return true;
}

// num / (den * 2^shift) in lowest terms.
Rational make_ratio(const mpz_class& num, const mpz_class& den, mp_bitcnt_t shift) {
  Rational r;
  mpz_set(r.get_num_mpz_t(), num.get_mpz_t());
  mpz_mul_2exp(r.get_den_mpz_t(), den.get_mpz_t(), shift);
  if (sgn(den) < 0) {
    mpz_neg(r.get_num_mpz_t(), r.get_num_mpz_t());
    mpz_neg(r.get_den_mpz_t(), r.get_den_mpz_t());
  }
  r.canonicalize();
  return r;
}

}  // namespace

void ExactKernel::approx_with_error(const Rational& v, double& d, double& e) {
  if (small_ratio_to_double(v, d, e)) return;  // e = 2^-50 |d| (3 roundings)
  d = v.get_d();  // truncated: |v - d| < ulp(d), plus the subnormal range
  e = std::fabs(d) * 0x1p-50 + 0x1p-1020;
}

Rational ExactKernel::coord_at(const Rational& u1, const Rational& v1, const Rational& u2,
                               const Rational& v2, const Rational& u) {
  thread_local mpz_class z[5], d, e, n;
  mp_bitcnt_t K;
  if (!dyadic_integers({&u1, &v1, &u2, &v2, &u}, z, K))
    return checked<Rational>(v1 + (u - u1) * (v2 - v1) / (u2 - u1));
  mpz_sub(d.get_mpz_t(), z[2].get_mpz_t(), z[0].get_mpz_t());  // U2 - U1
  mpz_sub(e.get_mpz_t(), z[3].get_mpz_t(), z[1].get_mpz_t());  // V2 - V1
  mpz_mul(n.get_mpz_t(), z[1].get_mpz_t(), d.get_mpz_t());     // V1 (U2 - U1)
  mpz_sub(z[4].get_mpz_t(), z[4].get_mpz_t(), z[0].get_mpz_t());
  mpz_addmul(n.get_mpz_t(), z[4].get_mpz_t(), e.get_mpz_t());  // + (U - U1)(V2 - V1)
  return checked(make_ratio(n, d, K));
}

Rational ExactKernel::param_at(const Rational& a, const Rational& b, const Rational& x) {
  thread_local mpz_class z[3], num, den;
  mp_bitcnt_t K;
  if (!dyadic_integers({&a, &b, &x}, z, K)) return checked<Rational>((x - a) / (b - a));
  mpz_sub(num.get_mpz_t(), z[2].get_mpz_t(), z[0].get_mpz_t());
  mpz_sub(den.get_mpz_t(), z[1].get_mpz_t(), z[0].get_mpz_t());
  return checked(make_ratio(num, den, 0));
}

ExactKernel::Point ExactKernel::intersect_lines(const Point& p, const Point& q, const Point& a,
                                                const Point& b) {
  const Rational t = param_line(p, q, a, b);
  return checked(Point{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
}

Rational ExactKernel::param_line(const Point& p, const Point& q, const Point& a, const Point& b) {
  auto orient_value = [&](const Point& r) -> Rational {
    return (b.x - a.x) * (r.y - a.y) - (b.y - a.y) * (r.x - a.x);
  };
  const Rational sp = orient_value(p), sq = orient_value(q);
  return checked<Rational>(sp / (sp - sq));
}

ExactKernel::HP ExactKernel::hpoint(const HP& p, const HP& q, int plane) {
  const Rational t = hparam(p, q, plane);
  HP out;
  for (int m = 0; m < 4; ++m) out[m] = p[m] + t * (q[m] - p[m]);
  return checked(std::move(out));
}

Rational ExactKernel::hparam(const HP& p, const HP& q, int plane) {
  const Rational dp = plane_distance(p, plane), dq = plane_distance(q, plane);
  return checked<Rational>(dp / (dp - dq));
}

}  // namespace clipkit
