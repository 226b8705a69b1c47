// CGAL-backed reference line clipping. See line_oracle.hpp for the contract.
#include "clipkit/oracle/line_oracle.hpp"

#include <CGAL/Gmpq.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/intersections.h>

#include "cgal_exact.hpp"

#include <boost/variant/get.hpp>
#include <stdexcept>

namespace clipkit::oracle {
namespace {

using cgal::EK;
using cgal::P2;
using cgal::Q;
using S2 = EK::Segment_2;
using L2 = EK::Line_2;

using cgal::from_p;
using cgal::from_q;
using cgal::to_p;
using cgal::to_q;

// Parameter of a point r on the line of s (s not degenerate).
Rational param_of(const Segment2<Rational>& s, const Point2<Rational>& r) {
  const Rational dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  return ((r.x - s.a.x) * dx + (r.y - s.a.y) * dy) / (dx * dx + dy * dy);
}

// Fills the result from the intersection's two endpoints, ordered along s.
SegmentClip from_points(const Segment2<Rational>& s, const Point2<Rational>& u,
                        const Point2<Rational>& v) {
  SegmentClip r;
  r.empty = false;
  if (s.a == s.b) {
    r.a = r.b = s.a;
    r.t0 = 0;
    r.t1 = 1;
    return r;
  }
  Rational tu = param_of(s, u), tv = param_of(s, v);
  if (tu <= tv) {
    r.a = u, r.b = v, r.t0 = tu, r.t1 = tv;
  } else {
    r.a = v, r.b = u, r.t0 = tv, r.t1 = tu;
  }
  return r;
}

}  // namespace

SegmentClip clip_segment_rect(const Segment2<Rational>& s, const Box2<Rational>& w) {
  const EK::Iso_rectangle_2 rect(P2(to_q(w.xmin), to_q(w.ymin)), P2(to_q(w.xmax), to_q(w.ymax)));
  if (s.a == s.b) {
    SegmentClip r;
    if (!rect.has_on_unbounded_side(to_p(s.a))) r = from_points(s, s.a, s.a);
    return r;
  }
  const S2 seg(to_p(s.a), to_p(s.b));
  const auto x = CGAL::intersection(seg, rect);
  if (!x) return {};
  if (const P2* p = boost::get<P2>(&*x)) return from_points(s, from_p(*p), from_p(*p));
  const S2& g = boost::get<S2>(*x);
  return from_points(s, from_p(g.source()), from_p(g.target()));
}

SegmentClip clip_segment_convex(const Segment2<Rational>& s,
                                const std::vector<Point2<Rational>>& window) {
  // Orientation of the window from its signed area (shoelace, exact).
  std::vector<P2> v;
  for (const auto& p : window) v.push_back(to_p(p));
  Q area2 = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const P2& a = v[i];
    const P2& b = v[(i + 1) % v.size()];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  if (area2 == 0) throw std::invalid_argument("oracle: convex window has zero area");
  const bool ccw = area2 > 0;
  // Cut the current piece (a point or a segment) by each edge's closed inner half-plane.
  P2 a = to_p(s.a), b = to_p(s.b);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const P2& e0 = v[i];
    const P2& e1 = v[(i + 1) % v.size()];
    if (e0 == e1) continue;
    const L2 line = ccw ? L2(e0, e1) : L2(e1, e0);  // interior on the positive side
    const auto sa = line.oriented_side(a), sb = line.oriented_side(b);
    if (sa == CGAL::ON_NEGATIVE_SIDE && sb == CGAL::ON_NEGATIVE_SIDE) return {};
    if (sa != CGAL::ON_NEGATIVE_SIDE && sb != CGAL::ON_NEGATIVE_SIDE) continue;
    // Exactly one endpoint strictly outside: replace it by the crossing point.
    const auto x = CGAL::intersection(S2(a, b), line);
    const P2* c = x ? boost::get<P2>(&*x) : nullptr;
    if (!c) throw std::logic_error("oracle: half-plane cut lost its crossing point");
    (sa == CGAL::ON_NEGATIVE_SIDE ? a : b) = *c;
  }
  return from_points(s, from_p(a), from_p(b));
}

bool is_convex_ring(const std::vector<Point2<Rational>>& ring) {
  std::vector<P2> v;
  for (const auto& p : ring) {
    const P2 q = to_p(p);
    if (v.empty() || v.back() != q) v.push_back(q);
  }
  while (v.size() > 1 && v.front() == v.back()) v.pop_back();
  if (v.size() < 3) return false;
  const CGAL::Polygon_2<EK> poly(v.begin(), v.end());
  return poly.is_simple() && poly.is_convex() && poly.area() != 0;
}

HSegmentClip clip_segment_homogeneous(const HSegment<Rational>& s) {
  // Feasible t in [0, 1] of d_k(t) = d_k(a) + t (d_k(b) - d_k(a)) >= 0.
  Rational lo = 0, hi = 1;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {1, -1}) {
      const Rational da = s.a.w + sign * s.a[axis], db = s.b.w + sign * s.b[axis];
      const Rational slope = db - da;
      if (slope == 0) {
        if (da < 0) return {};
      } else if (slope > 0) {
        const Rational t = -da / slope;  // d >= 0 for t >= root
        if (t > lo) lo = t;
      } else {
        const Rational t = -da / slope;  // d >= 0 for t <= root
        if (t < hi) hi = t;
      }
    }
  if (lo > hi) return {};
  HSegmentClip r;
  auto at = [&](const Rational& t) {
    HPoint<Rational> p;
    for (int i = 0; i < 4; ++i) p[i] = s.a[i] + t * (s.b[i] - s.a[i]);
    return p;
  };
  r.a = at(lo);
  r.b = at(hi);
  if (lo == hi && r.a.x == 0 && r.a.y == 0 && r.a.z == 0 && r.a.w == 0) return {};
  r.empty = false;
  r.t0 = lo;
  r.t1 = hi;
  return r;
}

}  // namespace clipkit::oracle
