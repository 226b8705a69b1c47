// The conversion layer between numbers as read or written (WKT, OBJ, the
// report's rational cases, doubles) and kernel geometry, used by every CLI
// verb, the report, the testing decoders and embedders. A kernel value
// carries what a conversion needs (FixedKernel{F}: the grid of 2^-F; the
// float and exact kernels nothing), so nothing here asks which kernel it is.
//
//   to_kernel(k, x, where)  a point, a ring or rings read into kernel k
//                           (validated and rounded to its grid; an error
//                           names `where` and the value)
//   exact(k, x)             kernel geometry as the exact numbers it stands for
//   approx(k, x)            the same, rounded to doubles (drawing, SVG)
//   format(k, v, style)     a coordinate as text: the float kernel's doubles
//                           by their shortest decimal, the others exactly
//   format_derived(k, v)    a number computed from kernel coordinates (an
//                           area), written the way the kernel writes them
//   grid_unit(k)            the value of one coordinate unit (fixed: 2^-F)
//   kernel_flags(k)         the CLI options that select k ("--kernel fixed
//                           --frac-bits 8")
//
// Rings: WKT's rings are closed as written (io::ClosedRing, last point =
// first); clipkit's rings (clipkit::Ring) are open. open_ring and
// closed_ring convert; to_kernel takes open rings.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "clipkit/core/kernel.hpp"
#include "clipkit/core/polygon.hpp"
#include "clipkit/io/wkt.hpp"

namespace clipkit::io {

// --- open and closed rings -------------------------------------------------

// A closed ring without its repeated last point (unchanged when the last
// point differs from the first or the ring is empty).
template <class T>
clipkit::Ring<T> open_ring(ClosedRing<T> r) {
  if (r.size() >= 2 && r.front() == r.back()) r.pop_back();
  return r;
}
// An open ring closed by repeating its first point (empty stays empty).
template <class T>
ClosedRing<T> closed_ring(clipkit::Ring<T> r) {
  if (!r.empty()) r.push_back(r.front());
  return r;
}

// --- numbers to kernel geometry ---------------------------------------------

template <Kernel K>
Point2<typename K::FT> to_kernel(const K& k, const Point2<Rational>& p, std::string_view where = {},
                                 bool exact = false) {
  return {k.read(p.x, where, exact), k.read(p.y, where, exact)};
}
template <Kernel K>
Point2<typename K::FT> to_kernel(const K& k, const Point2<double>& p, std::string_view where = {}) {
  return {k.read(p.x, where), k.read(p.y, where)};
}
template <Kernel K, class T>
clipkit::Ring<typename K::FT> to_kernel(const K& k, const std::vector<Point2<T>>& r,
                                        std::string_view where = {}) {
  return map_points(r, [&](const Point2<T>& p) { return to_kernel(k, p, where); });
}
template <Kernel K, class T>
std::vector<clipkit::Ring<typename K::FT>> to_kernel(const K& k,
                                                     const std::vector<std::vector<Point2<T>>>& rs,
                                                     std::string_view where = {}) {
  std::vector<clipkit::Ring<typename K::FT>> out;
  out.reserve(rs.size());
  for (const auto& r : rs) out.push_back(to_kernel(k, r, where));
  return out;
}

template <Kernel K, class T>
Polygon<typename K::FT> to_kernel(const K& k, const Polygon<T>& p, std::string_view where = {}) {
  return map_points(p, [&](const Point2<T>& q) { return to_kernel(k, q, where); });
}
template <Kernel K, class T>
MultiPolygon<typename K::FT> to_kernel(const K& k, const MultiPolygon<T>& mp,
                                       std::string_view where = {}) {
  return map_points(mp, [&](const Point2<T>& q) { return to_kernel(k, q, where); });
}
template <Kernel K, class T>
Box2<typename K::FT> to_kernel(const K& k, const Box2<T>& b, std::string_view where = {}) {
  return {k.read(b.xmin, where), k.read(b.ymin, where), k.read(b.xmax, where),
          k.read(b.ymax, where)};
}

// --- kernel geometry to numbers ---------------------------------------------

template <Kernel K>
Point2<Rational> exact(const K& k, const Point2<typename K::FT>& p) {
  return {k.value(p.x), k.value(p.y)};
}
template <Kernel K>
std::vector<Point2<Rational>> exact(const K& k, const std::vector<Point2<typename K::FT>>& r) {
  return map_points(r, [&](const auto& p) { return exact(k, p); });
}
template <Kernel K>
std::vector<std::vector<Point2<Rational>>> exact(
    const K& k, const std::vector<std::vector<Point2<typename K::FT>>>& rs) {
  std::vector<std::vector<Point2<Rational>>> out;
  out.reserve(rs.size());
  for (const auto& r : rs) out.push_back(exact(k, r));
  return out;
}
template <Kernel K>
MultiPolygon<Rational> exact(const K& k, const MultiPolygon<typename K::FT>& mp) {
  return map_points(mp, [&](const auto& p) { return exact(k, p); });
}

template <Kernel K>
Point2<double> approx(const K& k, const Point2<typename K::FT>& p) {
  return {k.approx(p.x), k.approx(p.y)};
}
template <Kernel K>
std::vector<Point2<double>> approx(const K& k, const std::vector<Point2<typename K::FT>>& r) {
  return map_points(r, [&](const auto& p) { return approx(k, p); });
}

// --- text -------------------------------------------------------------------

namespace detail {
// The text of a number by its type: a double by its shortest decimal (the
// style is for exact values), a rational by the style.
inline std::string format_value(double v, NumberStyle) {
  return format_number(v);
}
inline std::string format_value(const Rational& v, NumberStyle style) {
  return format_number(v, style);
}
// A coordinate as the number it is written as: a double coordinate as
// itself, any other as its exact value.
template <Kernel K>
double written(const K&, double v) {
  return v;
}
template <Kernel K, class FT>
Rational written(const K& k, const FT& v) {
  return k.value(v);
}
// A derived number written like coordinates of type FT.
inline std::string format_like(double, const Rational& v, NumberStyle) {
  return format_number(round_to_double(v));
}
template <class FT>
std::string format_like(const FT&, const Rational& v, NumberStyle style) {
  return format_number(v, style);
}
}  // namespace detail

template <Kernel K>
std::string format(const K& k, const typename K::FT& v, NumberStyle style = NumberStyle::exact) {
  return detail::format_value(detail::written(k, v), style);
}
// A parameter (K::Param: double or rational) as text.
template <Kernel K>
std::string format_param(const K&, const typename K::Param& t,
                         NumberStyle style = NumberStyle::exact) {
  return detail::format_value(t, style);
}
template <Kernel K>
std::string format_derived(const K&, const Rational& v, NumberStyle style = NumberStyle::exact) {
  return detail::format_like(typename K::FT{}, v, style);
}

template <Kernel K>
Rational grid_unit(const K& k) {
  return Rational(mpz_class(1), mpz_class(1) << k.grid_bits());
}

template <Kernel K>
std::string kernel_flags(const K& k) {
  std::string s = "--kernel " + std::string(K::name);
  if constexpr (K::kGridded) s += " --frac-bits " + std::to_string(k.grid_bits());
  return s;
}

}  // namespace clipkit::io
