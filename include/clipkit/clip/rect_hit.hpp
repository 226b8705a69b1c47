// Where a clipped endpoint lies on an axis-aligned window, and how its
// coordinates and parameter are built. Shared by Cohen-Sutherland,
// Liang-Barsky and Cyrus-Beck so that every algorithm returns bit-identical
// results in every kernel.
#pragma once

#include <cstdint>

#include "clipkit/clip/line_result.hpp"

namespace clipkit {

// Outcode bits b0 b1 b2 b3 of the seed: above, below, right, left.
enum Outcode : std::uint8_t {
  kInside = 0,
  kAbove = 1,  // y > ymax
  kBelow = 2,  // y < ymin
  kRight = 4,  // x > xmax
  kLeft = 8,   // x < xmin
};

// Four exact comparisons, combined without a branch (on random data each is a
// coin flip).
template <Kernel K>
CLIPKIT_ALWAYS_INLINE std::uint8_t outcode(const typename K::Point& p,
                                           const Box2<typename K::FT>& w) {
  return static_cast<std::uint8_t>(unsigned(K::compare(p.y, w.ymax) > 0) * kAbove |
                                   unsigned(K::compare(p.y, w.ymin) < 0) * kBelow |
                                   unsigned(K::compare(p.x, w.xmax) > 0) * kRight |
                                   unsigned(K::compare(p.x, w.xmin) < 0) * kLeft);
}

}  // namespace clipkit

namespace clipkit::detail {

// An endpoint on the boundary x = *xb and/or y = *yb (both: a window corner).
template <Kernel K>
struct RectHit {
  const typename K::FT* xb = nullptr;
  const typename K::FT* yb = nullptr;
  bool any() const { return (xb != nullptr) | (yb != nullptr); }  // (no short-circuit branch)
};

// v clamped to [lo, hi] (v by value: a constructed coordinate is moved
// through, not copied; that matters for the exact and lazy kernels).
template <Kernel K>
typename K::FT clamp_kernel(typename K::FT v, const typename K::FT& lo, const typename K::FT& hi) {
  if (K::compare(v, lo) < 0) return lo;
  if (K::compare(v, hi) > 0) return hi;
  return v;
}

// Parameter of a point known to lie on the line pq (pq not degenerate).
template <Kernel K>
typename K::Param param_of_point_on_line(const typename K::Point& p, const typename K::Point& q,
                                         const typename K::Point& r) {
  return K::compare(p.x, q.x) != 0 ? K::param_x(p, q, r.x) : K::param_y(p, q, r.y);
}

// The endpoint on boundary h of segment pq and its parameter; a corner (both
// set, rare) is the corner itself. (Selecting the axis's operands instead of
// branching on it measured slower: the branch is cheaper than the longer
// dependency chain.)
template <Kernel K>
CLIPKIT_ALWAYS_INLINE void build_hit(const typename K::Point& p, const typename K::Point& q,
                                     const RectHit<K>& h, const Box2<typename K::FT>& w,
                                     typename K::Point& out, typename K::Param& t) {
  if (h.xb && h.yb) [[unlikely]] {
    out = {*h.xb, *h.yb};
    t = param_of_point_on_line<K>(p, q, out);
    return;
  }
  if (h.xb) {
    out = {*h.xb, clamp_kernel<K>(K::y_at_x(p, q, *h.xb), w.ymin, w.ymax)};
    t = K::param_x(p, q, *h.xb);
  } else {
    out = {clamp_kernel<K>(K::x_at_y(p, q, *h.yb), w.xmin, w.xmax), *h.yb};
    t = K::param_y(p, q, *h.yb);
  }
}

template <Kernel K>
LineClipResult<K> rejected_clip(const Segment2<typename K::FT>& s) {
  LineClipResult<K> r;
  r.segment = s;
  return r;
}

template <Kernel K>
LineClipResult<K> accepted_clip(const Segment2<typename K::FT>& s) {
  LineClipResult<K> r;
  r.status = ClipStatus::accepted;
  r.t0 = typename K::Param(0);
  r.t1 = typename K::Param(1);
  r.segment = s;
  return r;
}

template <Kernel K>
CLIPKIT_ALWAYS_INLINE LineClipResult<K> finish_rect_clip(const Segment2<typename K::FT>& s,
                                                         const RectHit<K>& enter,
                                                         const RectHit<K>& leave,
                                                         const Box2<typename K::FT>& w) {
  LineClipResult<K> r;
  r.t0 = typename K::Param(0);
  r.t1 = typename K::Param(1);
  if (enter.any())
    build_hit<K>(s.a, s.b, enter, w, r.segment.a, r.t0);
  else
    r.segment.a = s.a;
  if (!leave.any()) {
    r.segment.b = s.b;
  } else if (enter.any() && enter.xb == leave.xb && enter.yb == leave.yb) {
    r.segment.b = r.segment.a;  // one point (the same corner)
    r.t1 = r.t0;
  } else {
    build_hit<K>(s.a, s.b, leave, w, r.segment.b, r.t1);
  }
  r.status = (enter.any() || leave.any()) ? ClipStatus::clipped : ClipStatus::accepted;
  return r;
}

}  // namespace clipkit::detail
