// Cohen-Sutherland line clipping with 4-bit outcodes (Angel, sec. 7.4.1).
//
// The seed's four cases: both codes zero -> accept; one zero -> shorten;
// codes sharing a bit -> reject; different outside sides -> intersect with
// one side and re-test. The re-test is where floating-point versions go
// wrong: the outcode of a rounded intersection point can differ from the
// outcode of the true point. Here an intersection point is kept symbolically
// (the original line and the boundary it was cut at) and its outcode is
// computed with exact predicates; coordinates are constructed once, at the end.
#pragma once

#include <cstdint>

#include "clipkit/clip/rect_hit.hpp"

namespace clipkit {

template <Kernel K>
LineClipResult<K> cohen_sutherland(const Segment2<typename K::FT>& s,
                                   const Box2<typename K::FT>& w) {
  using FT = typename K::FT;
  const auto& p = s.a;
  const auto& q = s.b;
  const int dx = K::compare(q.x, p.x), dy = K::compare(q.y, p.y);

  // Exact outcode of the point of line pq on x = xb: its y against the window.
  auto code_at_x = [&](const FT& xb, detail::RectHit<K>& h) -> std::uint8_t {
    h = {&xb, nullptr};
    const int above = K::diff_det_sign(xb, p.x, q.y, p.y, w.ymax, p.y, q.x, p.x) * dx;
    if (above == 0) h.yb = &w.ymax;
    if (above > 0) return kAbove;
    const int below = K::diff_det_sign(xb, p.x, q.y, p.y, w.ymin, p.y, q.x, p.x) * dx;
    if (below == 0) h.yb = &w.ymin;
    return below < 0 ? kBelow : kInside;
  };
  auto code_at_y = [&](const FT& yb, detail::RectHit<K>& h) -> std::uint8_t {
    h = {nullptr, &yb};
    const int right = K::diff_det_sign(yb, p.y, q.x, p.x, w.xmax, p.x, q.y, p.y) * dy;
    if (right == 0) h.xb = &w.xmax;
    if (right > 0) return kRight;
    const int left = K::diff_det_sign(yb, p.y, q.x, p.x, w.xmin, p.x, q.y, p.y) * dy;
    if (left == 0) h.xb = &w.xmin;
    return left < 0 ? kLeft : kInside;
  };

  std::uint8_t c[2] = {outcode<K>(p, w), outcode<K>(q, w)};
  detail::RectHit<K> hit[2];  // empty: still the original endpoint
  for (;;) {
    if ((c[0] | c[1]) == 0) break;                               // case 1: both inside
    if ((c[0] & c[1]) != 0) return detail::rejected_clip<K>(s);  // case 3: same outside side
    // Cases 2 and 4: cut the outside endpoint at one boundary and re-test.
    const int e = c[0] != 0 ? 0 : 1;
    if (c[e] & kAbove)
      c[e] = code_at_y(w.ymax, hit[e]);
    else if (c[e] & kBelow)
      c[e] = code_at_y(w.ymin, hit[e]);
    else if (c[e] & kRight)
      c[e] = code_at_x(w.xmax, hit[e]);
    else
      c[e] = code_at_x(w.xmin, hit[e]);
  }
  // Both cut at the same corner: one point.
  if (hit[0].xb && hit[0].yb && hit[1].xb == hit[0].xb && hit[1].yb == hit[0].yb)
    return detail::finish_rect_clip<K>(s, hit[0], hit[0], w);
  return detail::finish_rect_clip<K>(s, hit[0], hit[1], w);
}

}  // namespace clipkit
