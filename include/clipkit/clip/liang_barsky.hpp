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

// The boundary of [lo, hi] a point beyond it in one axis lies beyond (its
// outcode bits `below` / `above` for that axis), or none.
template <Kernel K>
CLIPKIT_ALWAYS_INLINE const typename K::FT* lb_side(unsigned code, unsigned below, unsigned above,
                                                    const typename K::FT& lo,
                                                    const typename K::FT& hi) {
  return select<const typename K::FT*>(
      (code & below) != 0, &lo, select<const typename K::FT*>((code & above) != 0, &hi, nullptr));
}

}  // namespace detail

// The per-axis tests of Liang-Barsky are the outcodes: on an axis where the
// segment moves, p beyond a boundary means the entry parameter of that axis
// is the boundary's (and q beyond one, the exit parameter); both beyond the
// same boundary, or a motionless axis outside the window, rejects. The
// remaining decisions order an x-boundary parameter against a y-boundary one:
// sign(t(x = xb) - t(y = yb)) = sign((xb - x1)(y2 - y1) - (yb - y1)(x2 - x1))
// times sign(dx) sign(dy). Kernels with cheap predicates evaluate the four
// orderings a case can need unconditionally and independently, and choose by
// selects; the exact kernel evaluates only those the case needs.
template <Kernel K>
LineClipResult<K> liang_barsky(const Segment2<typename K::FT>& s, const Box2<typename K::FT>& w) {
  using FT = typename K::FT;
  const auto& p = s.a;
  const auto& q = s.b;
  const unsigned cp = outcode<K>(p, w), cq = outcode<K>(q, w);
  if ((cp & cq) != 0) return detail::rejected_clip<K>(s);  // both beyond one boundary
  if ((cp | cq) == 0) return detail::accepted_clip<K>(s);  // both inside
  // Entry boundaries (where p is beyond) and exit boundaries (where q is).
  const FT* ex = detail::lb_side<K>(cp, kLeft, kRight, w.xmin, w.xmax);
  const FT* ey = detail::lb_side<K>(cp, kBelow, kAbove, w.ymin, w.ymax);
  const FT* lx = detail::lb_side<K>(cq, kLeft, kRight, w.xmin, w.xmax);
  const FT* ly = detail::lb_side<K>(cq, kBelow, kAbove, w.ymin, w.ymax);
  const int sxy = K::compare(q.x, p.x) * K::compare(q.y, p.y);
  auto compare_xy = [&](const FT& xb, const FT& yb) {  // sign(t(x = xb) - t(y = yb))
    return K::diff_det_sign(xb, p.x, q.y, p.y, yb, p.y, q.x, p.x) * sxy;
  };
  detail::RectHit<K> enter{ex, ey}, leave{lx, ly};
  int c = -1;  // sign(t(entry) - t(exit)) when they are on different axes
  if constexpr (K::kCheapPredicates) {
    // The four orderings an x-boundary against a y-boundary can need, as
    // independent evaluations (no one waits for another's outcome); a
    // boundary that does not exist reads its window side's other bound, and
    // its ordering is ignored.
    const FT& exv = *select((cp & kLeft) != 0, &w.xmin, &w.xmax);
    const FT& eyv = *select((cp & kBelow) != 0, &w.ymin, &w.ymax);
    const FT& lxv = *select((cq & kLeft) != 0, &w.xmin, &w.xmax);
    const FT& lyv = *select((cq & kBelow) != 0, &w.ymin, &w.ymax);
    const int ce = compare_xy(exv, eyv), cl = compare_xy(lxv, lyv);
    const int c_el = compare_xy(exv, lyv), c_le = compare_xy(lxv, eyv);
    // Entry: the larger entering parameter (ties: a corner); exit: the smaller.
    const bool has_ex = ex != nullptr, has_ey = ey != nullptr;
    const bool has_lx = lx != nullptr, has_ly = ly != nullptr;
    const bool both_e = has_ex & has_ey, both_l = has_lx & has_ly;
    const bool enter_x = has_ex & !(both_e & (ce < 0)), enter_y = has_ey & !(both_e & (ce > 0));
    const bool leave_x = has_lx & !(both_l & (cl > 0)), leave_y = has_ly & !(both_l & (cl < 0));
    const FT* none = nullptr;
    enter = {select(enter_x, ex, none), select(enter_y, ey, none)};
    leave = {select(leave_x, lx, none), select(leave_y, ly, none)};
    // Entry after exit rejects. Same-axis pairs are ordered by the window
    // (entry boundary strictly before exit boundary); mixed pairs need the
    // ordering.
    const bool x_then_y = enter_x & !enter_y & leave_y & !leave_x;
    const bool y_then_x = enter_y & !enter_x & leave_x & !leave_y;
    c = select(x_then_y, c_el, select(y_then_x, -c_le, -1));
  } else {
    if (ex && ey) {
      const int ce = compare_xy(*ex, *ey);
      if (ce < 0) enter.xb = nullptr;
      if (ce > 0) enter.yb = nullptr;
    }
    if (lx && ly) {
      const int cl = compare_xy(*lx, *ly);
      if (cl > 0) leave.xb = nullptr;
      if (cl < 0) leave.yb = nullptr;
    }
    if (enter.any() && leave.any() && !(enter.xb && leave.xb) && !(enter.yb && leave.yb))
      c = enter.xb ? compare_xy(*enter.xb, *leave.yb) : -compare_xy(*leave.xb, *enter.yb);
  }
  if (c > 0) return detail::rejected_clip<K>(s);
  if (c == 0) [[unlikely]] {  // entry and exit coincide: the segment touches a corner
    enter.xb = leave.xb = enter.xb ? enter.xb : leave.xb;
    enter.yb = leave.yb = enter.yb ? enter.yb : leave.yb;
  }
  return detail::finish_rect_clip<K>(s, enter, leave, w);
}

}  // namespace clipkit
