// The three number kernels. An algorithm is written once over a kernel K and
// gets its predicates (exact signs) and constructions (rounded per kernel) here.
//
//   kernel        FT          predicates                       constructions
//   FloatKernel   double      exact: fast filter + expansions  error-bounded (docs/ALGORITHMS.md)
//   FixedKernel   int32 grid  exact in int64 / int128        exact, then nearest grid unit, ties to
//   even ExactKernel   Rational    exact (GMP)                      exact
//
// Construction preconditions (callers guarantee them; nothing here throws):
//   y_at_x(p, q, x)   p.x != q.x and x lies in [min(p.x,q.x), max(p.x,q.x)]
//   intersect_lines(p, q, a, b)  lines pq and ab cross at a point of segment pq
//   crossing_point(p, q, a, b)   the same; the polygon clipper's vertex, within the
//                                kernel's construction bound (float: < 4 ulp of the
//                                largest magnitude of p, q, a, b, by a filtered fast path;
//                                fixed and exact: intersect_lines itself)
//   hpoint(p, q, plane) p and q lie strictly on opposite sides of `plane`, or one on it
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "clipkit/core/error.hpp"
#include "clipkit/core/expansion.hpp"
#include "clipkit/core/geometry.hpp"
#include "clipkit/core/rational.hpp"

namespace clipkit {

// Clip-space half-spaces: plane k keeps w + s_k * coord[axis_k] >= 0, with
// axis_k = k / 2 and s_k = +1 for even k (coord >= -w), -1 for odd k (coord <= w).
inline constexpr int kNumClipPlanes = 6;
constexpr int plane_axis(int plane) {
  return plane / 2;
}
constexpr int plane_sign(int plane) {
  return plane % 2 == 0 ? 1 : -1;
}

namespace detail {
template <class P>
bool lex_less(const P& a, const P& b) {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}
template <class H>
bool hlex_less(const H& a, const H& b) {
  for (int i = 0; i < 4; ++i) {
    if (a[i] < b[i]) return true;
    if (b[i] < a[i]) return false;
  }
  return false;
}
// In-circle determinant sign (> 0: d strictly inside the circle through the
// counter-clockwise a, b, c) of doubles by Shewchuk's static filter,
// |error| <= (10 + 96u) u * permanent with u = 2^-53; 0 when the filter
// cannot decide (also when the permanent is below 2^-800, where underflow
// could spoil the bound, or not finite). incircle_exact decides in rationals.
inline int incircle_filter(double ax, double ay, double bx, double by, double cx, double cy,
                           double px, double py) {
  const double adx = ax - px, ady = ay - py;
  const double bdx = bx - px, bdy = by - py;
  const double cdx = cx - px, cdy = cy - py;
  const double bc = bdx * cdy - cdx * bdy, ca = cdx * ady - adx * cdy, ab = adx * bdy - bdx * ady;
  const double al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy, cl = cdx * cdx + cdy * cdy;
  const double det = al * bc + bl * ca + cl * ab;
  const double perm = (std::fabs(bdx * cdy) + std::fabs(cdx * bdy)) * al +
                      (std::fabs(cdx * ady) + std::fabs(adx * cdy)) * bl +
                      (std::fabs(adx * bdy) + std::fabs(bdx * ady)) * cl;
  constexpr double u = 0x1p-53;
  const double bound = (10.0 + 96.0 * u) * u * perm;
  if (perm > 0x1p-800 && std::isfinite(perm)) {
    if (det > bound) return 1;
    if (-det > bound) return -1;
  }
  return 0;
}
int incircle_exact(const Rational& ax, const Rational& ay, const Rational& bx, const Rational& by,
                   const Rational& cx, const Rational& cy, const Rational& px, const Rational& py);
// 1 or -1 when |v| > err certifies the sign of v (err bounds the error of
// v), else 0: undecided, the caller evaluates exactly.
inline int certified_sign(double v, double err) {
  return v > err ? 1 : (-v > err ? -1 : 0);
}
[[noreturn]] inline void out_of_domain(std::string_view where, const std::string& value,
                                       const char* limit) {
  std::string msg;
  if (!where.empty()) {
    msg.append(where);
    msg.append(": ");
  }
  msg += "coordinate " + value + " " + limit;
  throw InvalidInput(msg);
}
// A value for an error message: exact when short, else its nearest double,
// or (beyond the double range, where that is 0 or inf) 6 significant digits
// and a decimal exponent, e.g. "~1e-400".
inline std::string describe_value(const Rational& v) {
  if (mpz_sizeinbase(v.get_num_mpz_t(), 10) + mpz_sizeinbase(v.get_den_mpz_t(), 10) <= 41) {
    std::string s = to_string(v);
    if (s.size() <= 40) return s;
  }
  const double d = round_to_double(v);
  std::string approx(1, '~');
  if (std::isfinite(d) && (d != 0 || sgn(v) == 0)) return approx + format_double(d);
  mpf_class f(0, 64);
  f = v;
  mp_exp_t exp = 0;
  char* digits = mpf_get_str(nullptr, &exp, 10, 6, f.get_mpf_t());
  std::string m(digits);
  void (*free_fn)(void*, std::size_t) = nullptr;
  mp_get_memory_functions(nullptr, nullptr, &free_fn);
  free_fn(digits, m.size() + 1);
  if (!m.empty() && m[0] == '-') {
    approx += '-';
    m.erase(0, 1);
  }
  approx += m.substr(0, 1);
  if (m.size() > 1) {  // (appended, not "." + m: GCC 12 -O3 warns falsely on that)
    approx += '.';
    approx.append(m, 1);
  }
  const long e10 = static_cast<long>(exp) - 1;
  return approx + (e10 < 0 ? "e-" : "e+") + std::to_string(e10 < 0 ? -e10 : e10);
}
// Twice the signed area of the ring r (fan from r[0]) in rationals, each
// coordinate converted by q.
template <class P, class Q>
Rational twice_area_rational(std::span<const P> r, Q q) {
  Rational sum(0);
  if (r.size() < 3) return sum;
  const Rational x0 = q(r[0].x), y0 = q(r[0].y);
  Rational a, b, c, d;
  for (std::size_t i = 1; i + 1 < r.size(); ++i) {
    a = q(r[i].x) - x0;
    b = q(r[i + 1].y) - y0;
    c = q(r[i].y) - y0;
    d = q(r[i + 1].x) - x0;
    sum += a * b - c * d;
  }
  return sum;
}
}  // namespace detail

// ---------------------------------------------------------------------------
// FloatKernel
// ---------------------------------------------------------------------------
struct FloatKernel {
  using FT = double;
  using Param = double;
  using Point = Point2<double>;
  using HP = HPoint<double>;
  static constexpr std::string_view name = "float";

  // Domain: 0 or 2^-200 <= |v| <= 2^200 (see expansion.hpp for why).
  static constexpr double kMaxMagnitude = 0x1p200;
  static constexpr double kMinMagnitude = 0x1p-200;

  static bool in_domain(double v) {
    const double a = std::fabs(v);  // NaN fails both comparisons below
    return (int(a <= kMaxMagnitude) & (int(a >= kMinMagnitude) | int(a == 0))) != 0;
  }
  // Validation of an input value, the API boundary check of every kernel:
  // valid() is the branch-free test, validate() throws InvalidInput naming
  // `where`, the value and the limit when it fails.
  static bool valid(double v) { return in_domain(v); }
  static void validate(double v, std::string_view where) { check(v, where); }
  static double check(double v, std::string_view where = {}) {
    if (std::isnan(v)) detail::out_of_domain(where, "nan", "is not a number");
    if (std::isinf(v)) detail::out_of_domain(where, format_double(v), "is not finite");
    const double a = std::fabs(v);
    if (a > kMaxMagnitude)
      detail::out_of_domain(where, format_double(v), "exceeds the float kernel limit 2^200");
    if (a != 0 && a < kMinMagnitude)
      detail::out_of_domain(where, format_double(v),
                            "is nonzero but below the float kernel limit 2^-200");
    return v;
  }
  static double from_rational(const Rational& v, int /*frac_bits*/, std::string_view where = {},
                              bool require_exact = false) {
    const double d = round_to_double(v);
    // Beyond the double range the nearest double is 0 or inf: report the
    // value, not what it rounds to.
    if (std::isinf(d))
      detail::out_of_domain(where, detail::describe_value(v),
                            "exceeds the float kernel limit 2^200 (it is out of the double range)");
    if (d == 0 && sgn(v) != 0)
      detail::out_of_domain(where, detail::describe_value(v),
                            "is nonzero but below the float kernel limit 2^-200 (it is below the "
                            "double range)");
    if (require_exact && Rational(d) != v)
      detail::out_of_domain(where, detail::describe_value(v),
                            "is not exactly representable as a double");
    return check(d, where);
  }
  static double from_double(double v, int /*frac_bits*/, std::string_view where = {}) {
    return check(v, where);
  }
  static Rational to_rational(double v, int /*frac_bits*/) { return rational_from_double(v); }
  static double to_double(double v, int /*frac_bits*/) { return v; }
  static double param_to_double(double t) { return t; }

  // Exact values as kernel values, in the kernel's own units (grid units for
  // the fixed kernel), for decoders, generators and the oracle contracts:
  //   exact_value(x)    x as a rational;
  //   nearest(v)        the kernel value nearest v, rounded as the kernel
  //                     rounds a construction (no domain check);
  //   exactly(v)        v itself when it is a valid kernel value, else none;
  //   nearest_valid(v)  the valid kernel value nearest v (saturated at the
  //                     domain's ends; ties between 0 and the smallest
  //                     magnitude go to 0).
  static Rational exact_value(double v) { return rational_from_double(v); }

  // A kernel value carries what its conversions between numbers and kernel
  // coordinates need: the fixed kernel its grid (FixedKernel{F}, units of
  // 2^-F); the float and exact kernels nothing. io/convert.hpp builds on
  // these; the algorithms never need a kernel value.
  //   read(v, where, exact)  a number as a coordinate (validated; rounded
  //                          to the grid unless `exact`, which rejects a
  //                          value the grid cannot hold)
  //   value(x)               a coordinate as the exact number it stands for
  //   approx(x)              the same, rounded to the nearest double
  //   grid_bits()            F for the fixed kernel, 0 otherwise
  double read(const Rational& v, std::string_view where = {}, bool exact = false) const {
    return from_rational(v, 0, where, exact);
  }
  double read(double v, std::string_view where = {}) const { return check(v, where); }
  // The kernel value for a grid of `bits` fractional bits (the CLI's
  // --frac-bits; only a gridded kernel uses it).
  static FloatKernel with_grid(int /*bits*/) { return {}; }
  Rational value(double v) const { return rational_from_double(v); }
  double approx(double v) const { return v; }
  int grid_bits() const { return 0; }
  // Coordinates are units of a grid chosen per kernel value (grid_bits()
  // fractional bits; the CLI's --frac-bits). Not here.
  static constexpr bool kGridded = false;
  static double nearest(const Rational& v) { return round_to_double(v); }
  // x as a float kernel value when it is one exactly (the cheap test an
  // algorithm uses to hand a kernel's input to the float kernel's exact
  // predicates), else none.
  static std::optional<double> as_float(double v) { return v; }
  static std::optional<double> exactly(const Rational& v) {
    const double d = round_to_double(v);
    if (!valid(d) || rational_from_double(d) != v) return std::nullopt;
    return d;
  }
  static double nearest_valid(const Rational& v) {
    const double d = round_to_double(v);
    if (valid(d)) return d;
    if (std::fabs(d) > kMaxMagnitude) return std::copysign(kMaxMagnitude, d);
    // Below the smallest magnitude: 0 or +-2^-200, whichever is nearer.
    return abs(v) > Rational(rational_from_double(kMinMagnitude)) / 2
               ? std::copysign(kMinMagnitude, d)
               : 0.0;
  }
  // The error bound of a constructed coordinate (crossing, clipped point)
  // whose inputs have largest magnitude m: |x - exact| <= 4 ulp(m)
  // (docs/ALGORITHMS.md, "Float kernel constructions").
  // The same bound as a double, with a factor 2 to spare (4 ulp(m) <=
  // 2^-50 m), for an algorithm's filters.
  static double construction_error(double m) { return 0x1p-49 * m; }
  static Rational construction_bound(double m) {
    return m == 0 ? Rational(0)
                  : Rational(4) * rational_from_double(std::ldexp(1.0, std::ilogb(m) - 52));
  }
  // Constructed coordinates are the exact value correctly rounded (nearest),
  // and so are constructed parameters. Not here: both carry a bounded error.
  static constexpr bool kNearestConstructions = false;
  static constexpr bool kNearestParams = false;
  // Snap rounding's grid unit for input of largest magnitude mag:
  // 2^(E - 52), 2^E the smallest power of two above mag (1 for mag = 0).
  static double snap_unit(double mag) {
    int e = 0;
    if (mag > 0) std::frexp(mag, &e);
    return std::ldexp(1.0, e - 52);
  }
  // Snap rounding's grid (tess/planar.hpp, docs/ALGORITHMS.md "Snap
  // rounding"): the unit snap_unit(mag) for points of largest magnitude mag.
  // A grid point is a pair of int64 grid units; a value v lies at
  // v * 2^shift() units. to_grid rounds to the nearest unit (ties up:
  // floor(v / unit + 1/2), exactly); from_grid is exact.
  class SnapGrid {
   public:
    using GridPoint = std::array<std::int64_t, 2>;
    static constexpr bool kOnGrid = false;  // every kernel point is a grid point
    static SnapGrid for_points(std::span<const Point> pts) {
      double mag = 0;
      for (const auto& p : pts) mag = std::max({mag, std::fabs(p.x), std::fabs(p.y)});
      int e = 0;  // mag in [2^(e - 1), 2^e)
      if (mag > 0) std::frexp(mag, &e);
      SnapGrid g;
      g.set_exp(e);
      return g;
    }
    int shift() const { return 52 - exp_; }
    GridPoint to_grid(const Point& p) const { return {round(p.x), round(p.y)}; }
    Point from_grid(const GridPoint& g) const {
      return {scale_down(static_cast<double>(g[0])), scale_down(static_cast<double>(g[1]))};
    }

   private:
    // The factors 2^(52 - exp) and 2^(exp - 52) as doubles when both
    // exponents lie in [-1000, 1000]. A product with an exact power of two is
    // rounded once, correctly, so it equals std::ldexp's result (exact for
    // every value of the kernel's range), without a libm call. Otherwise
    // ldexp.
    void set_exp(int e) {
      exp_ = e;
      by_factor_ = 52 - e >= -1000 && 52 - e <= 1000;
      up_ = by_factor_ ? std::ldexp(1.0, 52 - e) : 0;
      down_ = by_factor_ ? std::ldexp(1.0, e - 52) : 0;
    }
    double scale_down(double v) const { return by_factor_ ? v * down_ : std::ldexp(v, exp_ - 52); }
    std::int64_t round(double v) const {  // floor(v / unit + 1/2), exactly
      const double s = by_factor_ ? v * up_ : std::ldexp(v, 52 - exp_);
      const double f = std::floor(s);
      return static_cast<std::int64_t>(s - f >= 0.5 ? f + 1 : f);
    }
    int exp_ = 0;
    bool by_factor_ = true;
    double up_ = 0x1p52, down_ = 0x1p-52;  // exp = 0
  };

  static int sign(double v) { return (v > 0) - (v < 0); }
  static int compare(double a, double b) { return (a > b) - (a < b); }
  static double neg(double v) { return -v; }

  // sign((a0 - a1)(b0 - b1) - (c0 - c1)(d0 - d1)), exact.
  static int diff_det_sign(double a0, double a1, double b0, double b1, double c0, double c1,
                           double d0, double d1) {
    return fp::diff_det_sign(a0, a1, b0, b1, c0, c1, d0, d1);
  }

  static double y_at_x(Point p, Point q, double x) { return coord_at(p.x, p.y, q.x, q.y, x); }
  static double x_at_y(Point p, Point q, double y) { return coord_at(p.y, p.x, q.y, q.x, y); }
  static double param_x(Point p, Point q, double x) { return param_at(p.x, q.x, x); }
  static double param_y(Point p, Point q, double y) { return param_at(p.y, q.y, y); }

  static Point intersect_lines(Point p, Point q, Point a, Point b);
  static Point crossing_point(Point p, Point q, Point a, Point b);
  static double param_line(Point p, Point q, Point a, Point b);

  static HP hpoint(const HP& p, const HP& q, int plane);
  static double hparam(const HP& p, const HP& q, int plane);

  // The v-coordinate at u on the line through (u1, v1), (u2, v2) (u1 != u2,
  // u between them): y_at_x with the points as given, x_at_y with their
  // coordinates swapped. (src/clip/line_batch.cpp repeats it on vectors.)
  static double coord_at(double u1, double v1, double u2, double v2, double u) {
    // Canonical order (direction-independent result), then interpolate from the
    // end nearer to u (|t| <= 1/2; t = 0 exactly at an endpoint). Selects, not
    // branches: on random data these choices are coin flips.
    const bool swap = u1 > u2 || (u1 == u2 && v1 > v2);
    const double au = swap ? u2 : u1, av = swap ? v2 : v1;
    const double bu = swap ? u1 : u2, bv = swap ? v1 : v2;
    const bool from_a = u - au <= bu - u;
    const double ou = from_a ? au : bu, ov = from_a ? av : bv;
    const double fu = from_a ? bu : au, fv = from_a ? bv : av;
    const double t = (u - ou) / (fu - ou);
    const double p = t * (fv - ov);
    const double vt = ov + p;
    // Error (ALGORITHMS.md §2): |vt - v| <= 5.01u|p| + 1.01u|vt|. Since
    // ulp(m) > u m, a bound <= 4u m certifies an error below 4 ulp(m).
    const double m = std::max(
        std::max(std::max(std::fabs(u1), std::fabs(u2)), std::max(std::fabs(v1), std::fabs(v2))),
        std::fabs(u));
    const double bound = 5.01 * fp::kEps * std::fabs(p) + 1.01 * fp::kEps * std::fabs(vt);
    if (bound <= 4.0 * fp::kEps * m) [[likely]]
      return clamp_between(vt, v1, v2);
    return clamp_between(coord_at_exact(au, av, bu, bv, u), v1, v2);
  }
  // (x - a) / (b - a) with three roundings: |error| <= 3u|t| + O(u^2).
  static double param_at(double a, double b, double x) { return (x - a) / (b - a); }
  // Predicates and constructions are a few machine operations, allocation-free:
  // an algorithm may evaluate one it might not need rather than branch on
  // data to skip it.
  static constexpr bool kCheapPredicates = true;
  // Constructions (crossings, clipped points) are rounded to the kernel's
  // grid, so the algorithms' rounded paths (snap rounding) apply.
  // Side of the crossing X of the lines (a0, a1) and (b0, b1) relative to
  // the line (c0, c1): sign(orient(c0, c1, X)), X never constructed (0 when
  // the lines are parallel). Degree 4: with o_k = orient(b0, b1, a_k) and
  // r_k = orient(c0, c1, a_k), X = a0 + t (a1 - a0), t = o0 / (o0 - o1), so
  // orient(c0, c1, X) = (o0 r1 - o1 r0) / (o0 - o1). Filtered, exact.
  static int orient_crossing(const Point& a0, const Point& a1, const Point& b0, const Point& b1,
                             const Point& c0, const Point& c1);
  static constexpr bool kExactConstructions = false;
  // A constructed coordinate is the exact value rounded to the nearest grid
  // value (monotone: distinct rounded values order as the exact ones, and a
  // rounded value off a grid value c is on the exact one's side of c). Not
  // here: float constructions carry a bounded error instead.
  static constexpr bool kMonotoneRounding = false;
  // In-circle sign: > 0 iff d lies strictly inside the circle through the
  // counter-clockwise a, b, c (filtered, exact; docs/ALGORITHMS.md "Delaunay").
  static int incircle(const Point& a, const Point& b, const Point& c, const Point& d) {
    if (const int s = detail::incircle_filter(a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y)) return s;
    return detail::incircle_exact(to_rational(a.x, 0), to_rational(a.y, 0), to_rational(b.x, 0),
                                  to_rational(b.y, 0), to_rational(c.x, 0), to_rational(c.y, 0),
                                  to_rational(d.x, 0), to_rational(d.y, 0));
  }
  // Twice a ring's signed area (counter-clockwise positive), exactly, in the
  // kernel's units squared; and its sign (0 for fewer than 3 vertices).
  static Rational twice_area(std::span<const Point> r) {
    return detail::twice_area_rational(r, [](double v) { return rational_from_double(v); });
  }
  static int area_sign(std::span<const Point> r) {
    if (r.size() < 3) return 0;
    // Filter: the n - 2 fan terms summed in doubles. Each term (a b - c d) of
    // rounded differences carries |error| <= 3u(|ab| + |cd|) + O(u^2); the
    // sum of m terms adds <= (m - 1) u sum|t_i| + O(u^2). The bound covers
    // both with room to spare for n u << 1; otherwise decide exactly.
    const double x0 = r[0].x, y0 = r[0].y;
    double s = 0, mag = 0;
    for (std::size_t i = 1; i + 1 < r.size(); ++i) {
      const double l = (r[i].x - x0) * (r[i + 1].y - y0);
      const double q = (r[i].y - y0) * (r[i + 1].x - x0);
      s += l - q;
      mag += std::fabs(l) + std::fabs(q);
    }
    const double n = static_cast<double>(r.size());
    const double bound = (n + 8.0) * 1.01 * fp::kEps * mag;
    if (n * fp::kEps < 0.01) {
      if (s > bound) return 1;
      if (-s > bound) return -1;
    }
    return sgn(twice_area(r));
  }

 private:
  static double clamp_between(double v, double a, double b) {
    return std::clamp(v, std::min(a, b), std::max(a, b));
  }
  // v1 + (u - u1)(v2 - v1)/(u2 - u1) from exact expansions, one final rounding.
  static double coord_at_exact(double u1, double v1, double u2, double v2, double u);
};

// ---------------------------------------------------------------------------
// FixedKernel: int32 grid units with F fractional bits (0 <= F <= 24). The
// algorithms never see F; it matters only when converting to and from numbers.
// Range: |v| <= 2^31 - 1 (symmetric, so negation never overflows). Predicates
// use int64 differences (|d| < 2^32) and int128 products (< 2^66).
// ---------------------------------------------------------------------------
struct FixedKernel {
  using FT = std::int32_t;
  using Param = double;
  using Point = Point2<std::int32_t>;
  using HP = HPoint<std::int32_t>;
  using i64 = std::int64_t;
  using i128 = clipkit::int128;
  static constexpr std::string_view name = "fixed";
  static constexpr int kMaxFracBits = 24;
  static constexpr int kDefaultFracBits = 8;
  static constexpr std::int64_t kMaxUnits = 2147483647;  // 2^31 - 1

  // Input validation (see FloatKernel::valid): every int32 but -2^31.
  static constexpr bool valid(std::int32_t v) { return v >= -kMaxUnits; }
  static void validate(std::int32_t v, std::string_view where) {
    if (!valid(v))
      detail::out_of_domain(where, std::to_string(v),
                            "is outside the fixed kernel range |v| <= 2^31 - 1");
  }
  static void check_frac_bits(int f) {
    if (f < 0 || f > kMaxFracBits)
      throw InvalidInput("frac-bits " + std::to_string(f) + " outside [0, 24]");
  }
  static std::int32_t from_rational(const Rational& v, int frac_bits, std::string_view where = {},
                                    bool require_exact = false) {
    check_frac_bits(frac_bits);
    const mpz_class g = round_to_grid_mpz(v, frac_bits);
    if (require_exact && Rational(g, mpz_class(1) << frac_bits) != v)
      detail::out_of_domain(where, detail::describe_value(v),
                            ("is not a multiple of 2^-" + std::to_string(frac_bits)).c_str());
    if (abs(g) > kMaxUnits)
      detail::out_of_domain(
          where, detail::describe_value(v),
          ("exceeds the fixed kernel limit (2^31 - 1) * 2^-" + std::to_string(frac_bits)).c_str());
    return static_cast<std::int32_t>(g.get_si());
  }
  static std::int32_t from_double(double v, int frac_bits, std::string_view where = {}) {
    if (!std::isfinite(v)) detail::out_of_domain(where, format_double(v), "is not finite");
    return from_rational(rational_from_double(v), frac_bits, where);
  }
  static Rational to_rational(std::int32_t v, int frac_bits) {
    Rational r(mpz_class(v), mpz_class(1) << frac_bits);
    r.canonicalize();
    return r;
  }
  static double to_double(std::int32_t v, int frac_bits) {
    return std::ldexp(static_cast<double>(v), -frac_bits);
  }
  static double param_to_double(double t) { return t; }

  // The kernel value (see FloatKernel::read): a grid of frac_bits
  // fractional bits, kDefaultFracBits unless given.
  int frac_bits = kDefaultFracBits;
  constexpr FixedKernel() = default;
  explicit FixedKernel(int f) : frac_bits(f) { check_frac_bits(f); }
  static FixedKernel with_grid(int bits) { return FixedKernel(bits); }
  std::int32_t read(const Rational& v, std::string_view where = {}, bool exact = false) const {
    return from_rational(v, frac_bits, where, exact);
  }
  std::int32_t read(double v, std::string_view where = {}) const {
    return from_double(v, frac_bits, where);
  }
  Rational value(std::int32_t v) const { return to_rational(v, frac_bits); }
  double approx(std::int32_t v) const { return to_double(v, frac_bits); }
  int grid_bits() const { return frac_bits; }
  static constexpr bool kGridded = true;  // see FloatKernel

  // Exact values as grid units (see FloatKernel::exact_value).
  static Rational exact_value(std::int32_t v) { return Rational(v); }
  static std::optional<double> as_float(std::int32_t v) { return double(v); }  // (exact)
  static std::int32_t nearest(const Rational& v) {  // ties to even; |v| < 2^31 + 1/2
    return static_cast<std::int32_t>(round_to_grid_mpz(v, 0).get_si());
  }
  static std::optional<std::int32_t> exactly(const Rational& v) {
    if (v.get_den() != 1 || abs(v.get_num()) > kMaxUnits) return std::nullopt;
    return static_cast<std::int32_t>(v.get_num().get_si());
  }
  static std::int32_t nearest_valid(const Rational& v) {
    mpz_class g = round_to_grid_mpz(v, 0);
    if (g > kMaxUnits) g = kMaxUnits;
    if (g < -kMaxUnits) g = -kMaxUnits;
    return static_cast<std::int32_t>(g.get_si());
  }
  // A constructed coordinate is the exact one rounded to the nearest grid
  // unit: within 1/2, whatever the magnitude.
  static Rational construction_bound(double /*m*/) { return Rational(1, 2); }
  static double construction_error(double /*m*/) { return 0.5; }
  static constexpr bool kNearestConstructions = true;      // see FloatKernel
  static constexpr bool kNearestParams = true;             // the nearest double
  static double snap_unit(double /*mag*/) { return 1.0; }  // one grid unit
  // Snap rounding's grid (see FloatKernel::SnapGrid): the kernel's own grid
  // units, so every point is already on it.
  struct SnapGrid {
    using GridPoint = std::array<std::int64_t, 2>;
    static constexpr bool kOnGrid = true;
    static SnapGrid for_points(std::span<const Point>) { return {}; }
    static int shift() { return 0; }
    static GridPoint to_grid(const Point& p) { return {p.x, p.y}; }
    static Point from_grid(const GridPoint& g) {
      return {static_cast<std::int32_t>(g[0]), static_cast<std::int32_t>(g[1])};
    }
  };

  static int sign(std::int32_t v) { return (v > 0) - (v < 0); }
  static int compare(std::int32_t a, std::int32_t b) { return (a > b) - (a < b); }
  static std::int32_t neg(std::int32_t v) { return -v; }

  static int diff_det_sign(i64 a0, i64 a1, i64 b0, i64 b1, i64 c0, i64 c1, i64 d0, i64 d1) {
    const i128 v = i128(a0 - a1) * (b0 - b1) - i128(c0 - c1) * (d0 - d1);
    return (v > 0) - (v < 0);
  }

  static std::int32_t y_at_x(Point p, Point q, std::int32_t x) {
    return coord_at(p.x, p.y, q.x, q.y, x);
  }
  static std::int32_t x_at_y(Point p, Point q, std::int32_t y) {
    return coord_at(p.y, p.x, q.y, q.x, y);
  }
  static double param_x(Point p, Point q, std::int32_t x) { return param_at(p.x, q.x, x); }
  static double param_y(Point p, Point q, std::int32_t y) { return param_at(p.y, q.y, y); }
  // (x - a) / (b - a): both differences are exact doubles, so one rounding.
  static double param_at(i64 a, i64 b, i64 x) { return double(x - a) / double(b - a); }
  static Point intersect_lines(Point p, Point q, Point a, Point b);
  static Point crossing_point(Point p, Point q, Point a, Point b) {
    return intersect_lines(p, q, a, b);
  }
  static double param_line(Point p, Point q, Point a, Point b);
  static HP hpoint(const HP& p, const HP& q, int plane);
  static double hparam(const HP& p, const HP& q, int plane);

  // Correctly rounded n/d for any int128 pair.
  static double ratio_to_double(i128 n, i128 d);

  // The v-coordinate at u on the line through (u1, v1), (u2, v2) (u1 != u2,
  // u between them), rounded to the nearest grid unit, ties to even.
  static std::int32_t coord_at(i64 u1, i64 v1, i64 u2, i64 v2, i64 u) {
    const bool swap = u1 > u2;  // on random data a coin flip
    const i64 a = select(swap, u2, u1), av = select(swap, v2, v1);
    const i64 b = select(swap, u1, u2), bv = select(swap, v1, v2);
    const i64 den = b - a;  // in (0, 2^32)
    // 0 <= u - a <= den. With den < 2^30 and |av|, |bv - av| < 2^31 both
    // products are below 2^61 and the numerator fits int64.
    const i64 du = u - a, dv = bv - av;
    constexpr i64 k30 = i64(1) << 30, k31 = i64(1) << 31;
    if ((den < k30) & (dv < k31) & (dv > -k31) & (av < k31) & (av > -k31)) [[likely]]
      return static_cast<std::int32_t>(round_div_nearest_even_i64(av * den + du * dv, den));
    const i128 num = i128(av) * den + i128(du) * dv;
    return static_cast<std::int32_t>(round_div_nearest_even(num, den));
  }
  static constexpr bool kCheapPredicates = true;      // see FloatKernel
  static constexpr bool kExactConstructions = false;  // see FloatKernel
  static constexpr bool kMonotoneRounding = true;     // see FloatKernel
  static int orient_crossing(const Point& a0, const Point& a1, const Point& b0, const Point& b1,
                             const Point& c0, const Point& c1);  // see FloatKernel
  // In-circle sign (see FloatKernel): int32 values and their differences are
  // exact doubles, so the same filter holds.
  static int incircle(const Point& a, const Point& b, const Point& c, const Point& d) {
    if (const int s = detail::incircle_filter(a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y)) return s;
    return detail::incircle_exact(a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y);
  }  // Twice the signed area (see FloatKernel) in int128: each fan term is
  // below 2^65 in magnitude, so no overflow below 2^62 vertices.
  static i128 twice_area_units(std::span<const Point> r) {
    i128 s = 0;
    if (r.size() < 3) return s;
    const i64 x0 = r[0].x, y0 = r[0].y;
    for (std::size_t i = 1; i + 1 < r.size(); ++i)
      s += i128(r[i].x - x0) * (r[i + 1].y - y0) - i128(r[i].y - y0) * (r[i + 1].x - x0);
    return s;
  }
  static Rational twice_area(std::span<const Point> r) {
    return Rational(mpz_from_int128(twice_area_units(r)));
  }
  static int area_sign(std::span<const Point> r) {
    const i128 s = twice_area_units(r);
    return (s > 0) - (s < 0);
  }
};

// ---------------------------------------------------------------------------
// ExactKernel: GMP rationals; everything exact.
// ---------------------------------------------------------------------------
struct ExactKernel {
  using FT = Rational;
  using Param = Rational;
  using Point = Point2<Rational>;
  using HP = HPoint<Rational>;
  static constexpr std::string_view name = "exact";

  // Input validation (see FloatKernel::valid): every rational is valid.
  static bool valid(const Rational& /*v*/) { return true; }
  static void validate(const Rational& /*v*/, std::string_view /*where*/) {}
  static Rational from_rational(const Rational& v, int /*frac_bits*/, std::string_view = {},
                                bool = false) {
    return v;
  }
  static Rational from_double(double v, int /*frac_bits*/, std::string_view where = {}) {
    if (!std::isfinite(v)) detail::out_of_domain(where, format_double(v), "is not finite");
    return rational_from_double(v);
  }
  static Rational to_rational(const Rational& v, int /*frac_bits*/) { return v; }
  static double to_double(const Rational& v, int /*frac_bits*/) { return round_to_double(v); }
  static double param_to_double(const Rational& t) { return round_to_double(t); }

  // The kernel value (see FloatKernel::read): nothing to carry.
  Rational read(const Rational& v, std::string_view = {}, bool = false) const { return v; }
  Rational read(double v, std::string_view where = {}) const { return from_double(v, 0, where); }
  static ExactKernel with_grid(int /*bits*/) { return {}; }
  Rational value(const Rational& v) const { return v; }
  double approx(const Rational& v) const { return round_to_double(v); }
  // A double by a monotone rounding (a <= b implies monotone_approx(a) <=
  // monotone_approx(b)), cheaper than the nearest: mpq_get_d truncates toward
  // zero. For filters that only rule comparisons out (planar.hpp's noding).
  static double monotone_approx(const Rational& v) { return v.get_d(); }
  // A double d and a bound e with |v - d| <= e, with slack for the
  // roundings of d +- e (e >= 8u|d|, u = 2^-53, where the conversion errs by
  // less than 3u|d|): from the limbs for small numerators and denominators
  // (homogeneous.hpp), else mpq_get_d.
  static void approx_with_error(const Rational& v, double& d, double& e);
  int grid_bits() const { return 0; }
  // Coordinates are units of a grid chosen per kernel value (grid_bits()
  // fractional bits; the CLI's --frac-bits). Not here.
  static constexpr bool kGridded = false;

  // Exact values (see FloatKernel::exact_value): every rational is one.
  static Rational exact_value(const Rational& v) { return v; }
  static Rational nearest(const Rational& v) { return v; }
  static std::optional<double> as_float(const Rational& v) {
    double d = 0;
    if (!as_double(v, d)) return std::nullopt;
    return d;
  }
  static std::optional<Rational> exactly(const Rational& v) { return v; }
  static Rational nearest_valid(const Rational& v) { return v; }
  static Rational construction_bound(double /*m*/) { return Rational(0); }
  static double construction_error(double /*m*/) { return 0; }
  static constexpr bool kNearestConstructions = true;  // (exact)
  static constexpr bool kNearestParams = true;
  static double snap_unit(double /*mag*/) { return 0.0; }  // never snaps

  static int sign(const Rational& v) { return sgn(v); }
  static int compare(const Rational& a, const Rational& b) {
    const int c = cmp(a, b);
    return (c > 0) - (c < 0);
  }
  static Rational neg(const Rational& v) { return -v; }

  static int diff_det_sign(const Rational& a0, const Rational& a1, const Rational& b0,
                           const Rational& b1, const Rational& c0, const Rational& c1,
                           const Rational& d0, const Rational& d1) {
    // Inputs that are exactly doubles in the float domain (all data that came
    // from doubles, before any division) are decided by the exact float
    // predicate: the same sign, without allocating a single rational.
    double v[8];
    if (as_double(a0, v[0]) && as_double(a1, v[1]) && as_double(b0, v[2]) && as_double(b1, v[3]) &&
        as_double(c0, v[4]) && as_double(c1, v[5]) && as_double(d0, v[6]) && as_double(d1, v[7]))
      return fp::diff_det_sign(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]);
    const Rational r = (a0 - a1) * (b0 - b1) - (c0 - c1) * (d0 - d1);
    return sgn(r);
  }
  // True (and d set) when v = n / 2^k with |n| < 2^53 and k <= 200: then v is a
  // double in the float kernel's domain.
  static bool as_double(const Rational& v, double& d) {
    mpz_srcptr n = v.get_num_mpz_t();
    mpz_srcptr den = v.get_den_mpz_t();
    if (mpz_sizeinbase(n, 2) > 53) return false;
    const mp_bitcnt_t k = mpz_scan1(den, 0);
    if (k > 200 || mpz_sizeinbase(den, 2) != k + 1) return false;
    d = std::ldexp(mpz_get_d(n), -static_cast<int>(k));
    return true;
  }
  static Rational y_at_x(const Point& p, const Point& q, const Rational& x) {
    return coord_at(p.x, p.y, q.x, q.y, x);
  }
  static Rational x_at_y(const Point& p, const Point& q, const Rational& y) {
    return coord_at(p.y, p.x, q.y, q.x, y);
  }
  static Rational param_x(const Point& p, const Point& q, const Rational& x) {
    return param_at(p.x, q.x, x);
  }
  static Rational param_y(const Point& p, const Point& q, const Rational& y) {
    return param_at(p.y, q.y, y);
  }
  // v1 + (u - u1)(v2 - v1)/(u2 - u1), and (u - u1)/(u2 - u1). When every input
  // is dyadic (n / 2^k: all data that came from doubles or fixed point), the
  // value is built in integers with one reduction at the end instead of one
  // per rational operation.
  static Rational coord_at(const Rational& u1, const Rational& v1, const Rational& u2,
                           const Rational& v2, const Rational& u);
  static Rational param_at(const Rational& a, const Rational& b, const Rational& x);
  // Every predicate may allocate: algorithms evaluate only those they need.
  static constexpr bool kCheapPredicates = false;
  // Constructions are exact (the algorithms' exact paths: exact noding).
  static constexpr bool kExactConstructions = true;
  static constexpr bool kMonotoneRounding = true;  // (nothing is rounded)
  static int orient_crossing(const Point& a0, const Point& a1, const Point& b0, const Point& b1,
                             const Point& c0, const Point& c1);  // see FloatKernel
  // In-circle sign (see FloatKernel), in rationals.
  static int incircle(const Point& a, const Point& b, const Point& c, const Point& d) {
    return detail::incircle_exact(a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y);
  }  // Twice the signed area and its sign (see FloatKernel), in rationals.
  static Rational twice_area(std::span<const Point> r) {
    return detail::twice_area_rational(r, [](const Rational& v) -> const Rational& { return v; });
  }
  static int area_sign(std::span<const Point> r) { return sgn(twice_area(r)); }

  static Point intersect_lines(const Point& p, const Point& q, const Point& a, const Point& b);
  static Point crossing_point(const Point& p, const Point& q, const Point& a, const Point& b) {
    return intersect_lines(p, q, a, b);
  }
  static Rational param_line(const Point& p, const Point& q, const Point& a, const Point& b);
  static HP hpoint(const HP& p, const HP& q, int plane);
  static Rational hparam(const HP& p, const HP& q, int plane);
};

// ---------------------------------------------------------------------------
// orient_crossing (declared in each kernel): sign(o0 r1 - o1 r0) times
// sign(o0 - o1) = sign(cross(a1 - a0, b1 - b0)).
// ---------------------------------------------------------------------------

inline int FloatKernel::orient_crossing(const Point& a0, const Point& a1, const Point& b0,
                                        const Point& b1, const Point& c0, const Point& c1) {
  // Filter. Each orient o = t1 - t2 is off by at most e = (3u + 16u^2)(|t1| +
  // |t2|) (Shewchuk's orient2d bound); the products and difference add
  // 2.01u(|o0 r1| + |o1 r0|). An absolute 2^-1000 covers the subnormal range.
  auto approx = [](const Point& a, const Point& b, const Point& c, double& e) {
    const double t1 = (b.x - a.x) * (c.y - a.y);
    const double t2 = (b.y - a.y) * (c.x - a.x);
    e = (3.0 + 16.0 * fp::kEps) * fp::kEps * (std::fabs(t1) + std::fabs(t2));
    return t1 - t2;
  };
  double ea, eb, ec, ed;
  const double oa = approx(b0, b1, a0, ea), ob = approx(c0, c1, a1, eb),
               oc = approx(b0, b1, a1, ec), od = approx(c0, c1, a0, ed);
  const double l = oa * ob, r = oc * od;
  const double v = l - r;
  const double err =
      (std::fabs(oa) * eb + std::fabs(ob) * ea + ea * eb + std::fabs(oc) * ed + std::fabs(od) * ec +
       ec * ed + 2.01 * fp::kEps * (std::fabs(l) + std::fabs(r))) *
          (1.0 + 1e-6) +
      0x1p-1000;
  int num = detail::certified_sign(v, err);
  if (num == 0) {
    auto o = [](const Point& a, const Point& b, const Point& c) {
      const Rational ax = to_rational(a.x, 0), ay = to_rational(a.y, 0);
      return Rational((to_rational(b.x, 0) - ax) * (to_rational(c.y, 0) - ay) -
                      (to_rational(b.y, 0) - ay) * (to_rational(c.x, 0) - ax));
    };
    num = sgn(Rational(o(b0, b1, a0) * o(c0, c1, a1) - o(b0, b1, a1) * o(c0, c1, a0)));
  }
  return num * diff_det_sign(a1.x, a0.x, b1.y, b0.y, a1.y, a0.y, b1.x, b0.x);
}

inline int FixedKernel::orient_crossing(const Point& a0, const Point& a1, const Point& b0,
                                        const Point& b1, const Point& c0, const Point& c1) {
  auto o = [](const Point& a, const Point& b, const Point& c) {
    return int128(i64(b.x) - a.x) * (i64(c.y) - a.y) - int128(i64(b.y) - a.y) * (i64(c.x) - a.x);
  };
  const int128 oa = o(b0, b1, a0), ob = o(c0, c1, a1), oc = o(b0, b1, a1),
               od = o(c0, c1, a0);  // exact, |.| < 2^66
  const double da = double(oa), db = double(ob), dc = double(oc), dd = double(od);
  const double l = da * db, r = dc * dd, v = l - r;
  const double err = 5.0 * fp::kEps * (std::fabs(l) + std::fabs(r));
  int num = detail::certified_sign(v, err);
  if (num == 0) {
    num = sgn(mpz_class(mpz_from_int128(oa) * mpz_from_int128(ob) -
                        mpz_from_int128(oc) * mpz_from_int128(od)));
  }
  return num * diff_det_sign(a1.x, a0.x, b1.y, b0.y, a1.y, a0.y, b1.x, b0.x);
}

inline int ExactKernel::orient_crossing(const Point& a0, const Point& a1, const Point& b0,
                                        const Point& b1, const Point& c0, const Point& c1) {
  auto o = [](const Point& a, const Point& b, const Point& c) {
    return Rational((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  };
  const int num = sgn(Rational(o(b0, b1, a0) * o(c0, c1, a1) - o(b0, b1, a1) * o(c0, c1, a0)));
  return num * diff_det_sign(a1.x, a0.x, b1.y, b0.y, a1.y, a0.y, b1.x, b0.x);
}

// What an algorithm may rely on.
template <class K>
concept Kernel = requires(const K k, typename K::FT a, typename K::Point p, typename K::HP h) {
  typename K::Param;
  { K::compare(a, a) } -> std::same_as<int>;
  { K::sign(a) } -> std::same_as<int>;
  { K::diff_det_sign(a, a, a, a, a, a, a, a) } -> std::same_as<int>;
  { K::y_at_x(p, p, a) } -> std::convertible_to<typename K::FT>;
  { K::x_at_y(p, p, a) } -> std::convertible_to<typename K::FT>;
  { K::param_x(p, p, a) } -> std::convertible_to<typename K::Param>;
  { K::kCheapPredicates } -> std::convertible_to<bool>;
  { K::kExactConstructions } -> std::convertible_to<bool>;
  { K::kMonotoneRounding } -> std::convertible_to<bool>;
  { K::incircle(p, p, p, p) } -> std::same_as<int>;
  { K::orient_crossing(p, p, p, p, p, p) } -> std::same_as<int>;
  { K::twice_area(std::span<const typename K::Point>{}) } -> std::same_as<Rational>;
  { K::area_sign(std::span<const typename K::Point>{}) } -> std::same_as<int>;
  { K::valid(a) } -> std::same_as<bool>;
  K::validate(a, std::string_view{});
  { K::exact_value(a) } -> std::same_as<Rational>;
  { K::nearest(Rational{}) } -> std::same_as<typename K::FT>;
  { K::as_float(a) } -> std::same_as<std::optional<double>>;
  { K::exactly(Rational{}) } -> std::same_as<std::optional<typename K::FT>>;
  { K::nearest_valid(Rational{}) } -> std::same_as<typename K::FT>;
  { K::construction_bound(0.0) } -> std::same_as<Rational>;
  { K::construction_error(0.0) } -> std::same_as<double>;
  { K::kNearestConstructions } -> std::convertible_to<bool>;
  { K::kNearestParams } -> std::convertible_to<bool>;
  { K::snap_unit(0.0) } -> std::same_as<double>;
  // The kernel value (conversions; see FloatKernel::read).
  requires std::default_initializable<K>;
  { k.read(Rational{}) } -> std::same_as<typename K::FT>;
  { k.read(0.0) } -> std::same_as<typename K::FT>;
  { k.value(a) } -> std::same_as<Rational>;
  { k.approx(a) } -> std::same_as<double>;
  { k.grid_bits() } -> std::same_as<int>;
  { K::with_grid(0) } -> std::same_as<K>;
  { K::kGridded } -> std::convertible_to<bool>;
  { K::intersect_lines(p, p, p, p) } -> std::convertible_to<typename K::Point>;
  { K::param_line(p, p, p, p) } -> std::convertible_to<typename K::Param>;
  { K::hpoint(h, h, 0) } -> std::convertible_to<typename K::HP>;
  { K::hparam(h, h, 0) } -> std::convertible_to<typename K::Param>;
};

// Derived predicates, the same for every kernel.

// Sign of the turn a -> b -> c: > 0 left (counter-clockwise), 0 collinear.
template <Kernel K>
int orient(const typename K::Point& a, const typename K::Point& b, const typename K::Point& c) {
  return K::diff_det_sign(b.x, a.x, c.y, a.y, b.y, a.y, c.x, a.x);
}

// Sign of the dot product (b - a) . (d - c).
template <Kernel K>
int dot_sign(const typename K::Point& a, const typename K::Point& b, const typename K::Point& c,
             const typename K::Point& d) {
  return K::diff_det_sign(b.x, a.x, d.x, c.x, a.y, b.y, d.y, c.y);
}

// Sign of the clip-plane distance w + s * coord of p (>= 0 is inside).
template <Kernel K>
int plane_side(const typename K::HP& p, int plane) {
  const int axis = plane_axis(plane);
  return plane_sign(plane) > 0 ? K::compare(p.w, K::neg(p[axis])) : K::compare(p.w, p[axis]);
}

// Sign of t_i - t_j scaled by (d_i(p) - d_i(q)) (d_j(p) - d_j(q)): the sign of
// d_j(p) d_i(q) - d_i(p) d_j(q), where t_k is where segment pq crosses plane k.
template <Kernel K>
int plane_param_det(const typename K::HP& p, const typename K::HP& q, int i, int j) {
  auto off = [](const typename K::HP& h, int k) {  // d_k = w - off, off = -s_k * coord
    return plane_sign(k) > 0 ? K::neg(h[plane_axis(k)]) : h[plane_axis(k)];
  };
  return K::diff_det_sign(p.w, off(p, j), q.w, off(q, i), p.w, off(p, i), q.w, off(q, j));
}

// The kernel of a coordinate type: double -> FloatKernel, std::int32_t ->
// FixedKernel, Rational -> ExactKernel. Every entry point that takes a
// kernel as a template argument also has a form that deduces it from the
// coordinates through this (clip, boolean_op, triangulate, convex_partition,
// scan_convert, coverage, fill_rings, triangle_spans, triangle_coverage).
template <class T>
struct KernelFor;
template <>
struct KernelFor<double> {
  using type = FloatKernel;
};
template <>
struct KernelFor<std::int32_t> {
  using type = FixedKernel;
};
template <>
struct KernelFor<Rational> {
  using type = ExactKernel;
};
template <class T>
using KernelFor_t = typename KernelFor<T>::type;

}  // namespace clipkit
