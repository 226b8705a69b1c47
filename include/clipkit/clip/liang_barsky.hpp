// Liang-Barsky parametric line clipping against an axis-aligned window
// (Liang & Barsky 1984; Angel, Interactive Computer Graphics, sec. 7.4.2).
//
// Every decision is a sign of an undivided quantity: the per-axis tests are
// coordinate comparisons, and the ordering of an x-boundary parameter against
// a y-boundary parameter is the sign of (xb - x1)(y2 - y1) - (yb - y1)(x2 - x1),
// an exact kernel predicate. A division happens only when an endpoint is
// actually moved, inside the kernel's construction.
#pragma once

#include "clipkit/clip/rect_hit.hpp"

namespace clipkit {

template <Kernel K>
LineClipResult<K> liang_barsky(const Segment2<typename K::FT>& s, const Box2<typename K::FT>& w);

namespace detail {

// The per-axis step: which boundary of [lo, hi] constrains entry and exit
// inside (0, 1). Returns false when the axis alone rejects the segment.
template <Kernel K>
bool lb_axis(const typename K::FT& p, const typename K::FT& q, const typename K::FT& lo,
             const typename K::FT& hi, int dir, const typename K::FT*& enter,
             const typename K::FT*& leave) {
  if (dir == 0) return K::compare(p, lo) >= 0 && K::compare(p, hi) <= 0;
  const typename K::FT& in = dir > 0 ? lo : hi;   // boundary crossed on entry
  const typename K::FT& out = dir > 0 ? hi : lo;  // boundary crossed on exit
  auto before = [dir](const typename K::FT& a, const typename K::FT& b) {
    const int c = K::compare(a, b);
    return dir > 0 ? c < 0 : c > 0;
  };
  if (before(q, in) || before(out, p)) return false;  // ends before entry / starts after exit
  if (before(p, in)) enter = &in;
  if (before(out, q)) leave = &out;
  return true;
}

// sign(t(x = xb) - t(y = yb)) for segment pq with dx, dy != 0.
template <Kernel K>
int lb_compare_xy(const typename K::Point& p, const typename K::Point& q, int dx, int dy,
                  const typename K::FT& xb, const typename K::FT& yb) {
  return K::diff_det_sign(xb, p.x, q.y, p.y, yb, p.y, q.x, p.x) * dx * dy;
}

}  // namespace detail

template <Kernel K>
LineClipResult<K> liang_barsky(const Segment2<typename K::FT>& s, const Box2<typename K::FT>& w) {
  using FT = typename K::FT;
  const auto& p = s.a;
  const auto& q = s.b;
  const int dx = K::compare(q.x, p.x), dy = K::compare(q.y, p.y);
  const FT *ex = nullptr, *lx = nullptr, *ey = nullptr, *ly = nullptr;
  if (!detail::lb_axis<K>(p.x, q.x, w.xmin, w.xmax, dx, ex, lx) ||
      !detail::lb_axis<K>(p.y, q.y, w.ymin, w.ymax, dy, ey, ly))
    return detail::rejected_clip<K>(s);

  // Entry: the larger of the entering parameters (ties: a corner).
  detail::RectHit<K> enter, leave;
  if (ex && ey) {
    const int c = detail::lb_compare_xy<K>(p, q, dx, dy, *ex, *ey);
    if (c >= 0) enter.xb = ex;
    if (c <= 0) enter.yb = ey;
  } else {
    enter.xb = ex;
    enter.yb = ey;
  }
  // Exit: the smaller of the leaving parameters.
  if (lx && ly) {
    const int c = detail::lb_compare_xy<K>(p, q, dx, dy, *lx, *ly);
    if (c <= 0) leave.xb = lx;
    if (c >= 0) leave.yb = ly;
  } else {
    leave.xb = lx;
    leave.yb = ly;
  }
  // Entry after exit rejects. Same-axis pairs are ordered by the window
  // (entry boundary strictly before exit boundary); mixed pairs need the predicate.
  if (enter.any() && leave.any() && !(enter.xb && leave.xb) && !(enter.yb && leave.yb)) {
    const int c = enter.xb ? detail::lb_compare_xy<K>(p, q, dx, dy, *enter.xb, *leave.yb)
                           : -detail::lb_compare_xy<K>(p, q, dx, dy, *leave.xb, *enter.yb);
    if (c > 0) return detail::rejected_clip<K>(s);
    if (c == 0) {  // entry and exit coincide: the segment touches a corner
      enter.xb = leave.xb = enter.xb ? enter.xb : leave.xb;
      enter.yb = leave.yb = enter.yb ? enter.yb : leave.yb;
    }
  }
  return detail::finish_rect_clip<K>(s, enter, leave, w);
}

}  // namespace clipkit
