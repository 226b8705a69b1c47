// RapidCheck generators biased to the inputs where clipping code breaks:
// coordinates on a small grid, endpoints exactly on window edges and corners,
// axis-parallel, zero-length and collinear segments, huge and tiny magnitudes.
// Uniform random doubles almost never produce these; a property that sees
// only them proves little. Public (target clipkit::testing).
#pragma once

#include <rapidcheck.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "clipkit/clip/line_clip.hpp"
#include "clipkit/testing/hull.hpp"

namespace clipkit::testing {

// ---- scalar values per kernel ----

// Small-grid values most of the time, some fractions, some extreme magnitudes.
template <Kernel K>
rc::Gen<typename K::FT> gen_value();

template <>
inline rc::Gen<double> gen_value<FloatKernel>() {
  return rc::gen::weightedOneOf<double>({
      {10, rc::gen::map(rc::gen::inRange(-6, 7), [](int v) { return double(v); })},
      {4, rc::gen::map(rc::gen::inRange(-64, 65), [](int v) { return v / 8.0; })},
      {2, rc::gen::map(rc::gen::inRange(-1000, 1001), [](int v) { return v / 10.0; })},
      {1,
       rc::gen::map(rc::gen::pair(rc::gen::inRange(-1000000, 1000001), rc::gen::inRange(-180, 181)),
                    [](std::pair<int, int> v) {
                      const double d = std::ldexp(double(v.first), v.second);
                      return FloatKernel::in_domain(d) ? d : 0.0;
                    })},
      {1, rc::gen::map(rc::gen::pair(rc::gen::inRange(1, 1 << 30), rc::gen::inRange(0, 2)),
                       [](std::pair<int, int> v) {
                         // a double with a full 53-bit mantissa near 1
                         const double d = 1.0 + std::ldexp(double(v.first), -30) +
                                          std::ldexp(double(v.first % 977), -52);
                         return v.second ? d : -d;
                       })},
  });
}

template <>
inline rc::Gen<std::int32_t> gen_value<FixedKernel>() {
  return rc::gen::weightedOneOf<std::int32_t>({
      {10, rc::gen::inRange<std::int32_t>(-6, 7)},
      {4, rc::gen::inRange<std::int32_t>(-300, 301)},
      {1, rc::gen::inRange<std::int32_t>(-2147483647, 2147483647)},
      {1, rc::gen::element<std::int32_t>(2147483647, -2147483647, 1 << 30, -(1 << 30))},
  });
}

template <>
inline rc::Gen<Rational> gen_value<ExactKernel>() {
  return rc::gen::weightedOneOf<Rational>({
      {10, rc::gen::map(rc::gen::inRange(-6, 7), [](int v) { return Rational(v); })},
      {4, rc::gen::map(rc::gen::pair(rc::gen::inRange(-40, 41), rc::gen::inRange(1, 8)),
                       [](std::pair<int, int> v) {
                         Rational r(mpz_class(v.first), mpz_class(v.second));
                         r.canonicalize();
                         return r;
                       })},
      {1, rc::gen::map(
              rc::gen::pair(rc::gen::inRange(-1000000, 1000001), rc::gen::inRange(1, 1000000)),
              [](std::pair<int, int> v) {
                Rational r(mpz_class(v.first) * mpz_class("1000000000000"), mpz_class(v.second));
                r.canonicalize();
                return r;
              })},
  });
}

// ---- windows ----

// The lazy exact kernel: the float kernel's doubles (inline, no node) and
// the exact kernel's rationals (leaves), mixed.
template <>
inline rc::Gen<Lazy> gen_value<LazyKernel>() {
  return rc::gen::weightedOneOf<Lazy>({
      {3, rc::gen::map(gen_value<FloatKernel>(), [](double v) { return Lazy(v); })},
      {2, rc::gen::map(gen_value<ExactKernel>(), [](const Rational& v) { return Lazy(v); })},
  });
}

template <Kernel K>
rc::Gen<Box2<typename K::FT>> gen_box() {
  return rc::gen::exec([] {
    auto v = gen_value<K>();
    typename K::FT a = *v, b = *v, c = *v, d = *v;
    RC_PRE(K::compare(a, b) != 0 && K::compare(c, d) != 0);
    if (K::compare(a, b) > 0) std::swap(a, b);
    if (K::compare(c, d) > 0) std::swap(c, d);
    return Box2<typename K::FT>{a, c, b, d};
  });
}

// A value related to the window: one of its bounds (often), or a free value.
template <Kernel K>
rc::Gen<typename K::FT> gen_coordinate_near(typename K::FT lo, typename K::FT hi) {
  return rc::gen::weightedOneOf<typename K::FT>({
      {3, rc::gen::element(lo, hi)},
      {4, gen_value<K>()},
  });
}

template <Kernel K>
rc::Gen<Point2<typename K::FT>> gen_point_near(const Box2<typename K::FT>& w) {
  return rc::gen::exec([w] {
    return Point2<typename K::FT>{*gen_coordinate_near<K>(w.xmin, w.xmax),
                                  *gen_coordinate_near<K>(w.ymin, w.ymax)};
  });
}

// Segments around a window: free endpoints, endpoints on edges/corners,
// zero-length, axis-parallel, and lines through a window corner.
template <Kernel K>
rc::Gen<Segment2<typename K::FT>> gen_segment_near(const Box2<typename K::FT>& w) {
  using FT = typename K::FT;
  using Seg = Segment2<FT>;
  return rc::gen::exec([w] {
    const int kind = *rc::gen::inRange(0, 10);
    const auto p = *gen_point_near<K>(w);
    switch (kind) {
      case 0:
        return Seg{p, p};  // zero length
      case 1:
        return Seg{p, {p.x, *gen_coordinate_near<K>(w.ymin, w.ymax)}};  // vertical
      case 2:
        return Seg{p, {*gen_coordinate_near<K>(w.xmin, w.xmax), p.y}};  // horizontal
      case 3: {
        // Through a corner c: p and its mirror image about c (when representable).
        const Point2<FT> c{*rc::gen::element(w.xmin, w.xmax), *rc::gen::element(w.ymin, w.ymax)};
        const auto qx = K::exactly(2 * K::exact_value(c.x) - K::exact_value(p.x));
        const auto qy = K::exactly(2 * K::exact_value(c.y) - K::exact_value(p.y));
        if (!qx || !qy) return Seg{p, c};
        return Seg{p, {*qx, *qy}};
      }
      default:
        return Seg{p, *gen_point_near<K>(w)};
    }
  });
}

// A window and a segment related to it.
template <Kernel K>
rc::Gen<std::pair<Box2<typename K::FT>, Segment2<typename K::FT>>> gen_rect_case() {
  return rc::gen::exec([] {
    const auto w = *gen_box<K>();
    return std::make_pair(w, *gen_segment_near<K>(w));
  });
}

// A convex window: the hull of a few biased points, sometimes with an extra
// collinear or repeated vertex and sometimes clockwise (make() must cope).
template <Kernel K>
rc::Gen<ConvexWindow<K>> gen_convex_window() {
  return rc::gen::exec([] {
    const int n = *rc::gen::inRange(3, 9);
    std::vector<typename K::Point> pts;
    for (int i = 0; i < n; ++i) pts.push_back({*gen_value<K>(), *gen_value<K>()});
    auto hull = convex_hull<K>(pts);
    RC_PRE(hull.size() >= 3);
    if (*rc::gen::inRange(0, 4) == 0) hull.insert(hull.begin() + 1, hull[1]);  // repeated
    if (*rc::gen::inRange(0, 2) == 0) std::reverse(hull.begin(), hull.end());  // clockwise
    return ConvexWindow<K>::make(hull);
  });
}

template <Kernel K>
rc::Gen<Segment2<typename K::FT>> gen_segment_near(const ConvexWindow<K>& w) {
  return rc::gen::exec([w] {
    auto end = [&] {
      const int kind = *rc::gen::inRange(0, 5);
      const auto& v = w.vertices();
      const auto& a = v[std::size_t(*rc::gen::inRange<int>(0, int(v.size())))];
      if (kind == 0) return a;  // a window vertex
      if (kind == 1) {          // the midpoint of an edge (exact in float for grid values)
        const auto& b = v[(std::size_t(&a - v.data()) + 1) % v.size()];
        const auto mx = K::exactly((K::exact_value(a.x) + K::exact_value(b.x)) / 2);
        const auto my = K::exactly((K::exact_value(a.y) + K::exact_value(b.y)) / 2);
        if (!mx || !my) return a;
        return typename K::Point{*mx, *my};
      }
      return typename K::Point{*gen_value<K>(), *gen_value<K>()};
    };
    const auto p = end();
    return *rc::gen::inRange(0, 8) == 0 ? Segment2<typename K::FT>{p, p}
                                        : Segment2<typename K::FT>{p, end()};
  });
}

// Homogeneous points: small integer coordinates, often exactly on a clip
// plane (coord = +-w); never the 4D origin.
template <Kernel K>
rc::Gen<HPoint<typename K::FT>> gen_hpoint() {
  using FT = typename K::FT;
  return rc::gen::exec([] {
    HPoint<FT> p;
    p.w = FT(*rc::gen::inRange(-2, 6));
    for (int i = 0; i < 3; ++i) {
      const int kind = *rc::gen::inRange(0, 4);
      p[i] = kind == 0 ? p.w : kind == 1 ? K::neg(p.w) : FT(*rc::gen::inRange(-7, 8));
    }
    if (*rc::gen::inRange(0, 6) == 0) {  // a non-integer coordinate (none in fixed)
      const int i = *rc::gen::inRange(0, 4);
      if (auto v = K::exactly(K::exact_value(p[i]) + Rational(1, 4))) p[i] = *v;
    }
    RC_PRE(!(K::sign(p.x) == 0 && K::sign(p.y) == 0 && K::sign(p.z) == 0 && K::sign(p.w) == 0));
    return p;
  });
}

template <Kernel K>
rc::Gen<HSegment<typename K::FT>> gen_hsegment() {
  return rc::gen::exec([] {
    const auto a = *gen_hpoint<K>();
    const int kind = *rc::gen::inRange(0, 8);
    if (kind == 0) return HSegment<typename K::FT>{a, a};
    if (kind == 1) {  // antipodal: passes through the 4D origin
      HPoint<typename K::FT> b;
      for (int i = 0; i < 4; ++i) b[i] = K::neg(a[i]);
      return HSegment<typename K::FT>{a, b};
    }
    return HSegment<typename K::FT>{a, *gen_hpoint<K>()};
  });
}

}  // namespace clipkit::testing
