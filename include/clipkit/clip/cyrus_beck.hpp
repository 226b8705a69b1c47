// Parametric clipping of a segment against a convex polygon window, in the
// manner of Cyrus & Beck (1978): the segment's line enters the window through
// one edge and leaves through another, and the clipped segment is
// [max(0, t_enter), min(1, t_leave)].
//
// Classic Cyrus-Beck finds t_enter as the maximum of the entering-edge
// parameters, which needs comparisons of ratios of degree-2 quantities
// (degree-4 predicates). We find the argmax directly instead: with the window
// counter-clockwise, the line enters through the edge whose endpoints change
// from the left of the directed line to its right, and leaves through the edge
// that changes back (or through a window vertex lying on the line). Then every
// remaining decision is one orientation or dot-product sign (degree 2):
//   t_enter vs 0: the side of the entry edge's line that the start point is on;
//   t_enter vs 1: the side that the end point is on; likewise for the exit.
// Runs in O(n) for an n-vertex window.
#pragma once

#include <optional>

#include "clipkit/clip/rect_hit.hpp"

namespace clipkit {

namespace detail {

// Where the line meets the window boundary: a window vertex on the line, or a
// crossing of edge (i, i+1).
struct CbCrossing {
  std::size_t index = 0;
  bool vertex = false;
};

// sign(t(r) - t(C)) along pq, for the entry or exit crossing C.
template <Kernel K>
int cb_side(const ConvexWindow<K>& w, const typename K::Point& p, const typename K::Point& q,
            const CbCrossing& c, const typename K::Point& r, bool entry) {
  const std::size_t n = w.size();
  if (c.vertex) return dot_sign<K>(w[c.index], r, p, q);
  // Being inside the entry edge's half-plane means being past the entry point;
  // being inside the exit edge's half-plane means being before the exit point.
  const int s = orient<K>(w[c.index], w[(c.index + 1) % n], r);
  return entry ? s : -s;
}

template <Kernel K>
void cb_build(const ConvexWindow<K>& w, const typename K::Point& p, const typename K::Point& q,
              const CbCrossing& c, typename K::Point& out, typename K::Param& t) {
  const std::size_t n = w.size();
  if (c.vertex) {
    out = w[c.index];
    t = param_of_point_on_line<K>(p, q, out);
    return;
  }
  const auto& a = w[c.index];
  const auto& b = w[(c.index + 1) % n];
  if (K::compare(a.x, b.x) == 0) {  // vertical edge: same construction as the rectangle clippers
    out = {a.x, clamp_kernel<K>(K::y_at_x(p, q, a.x), K::compare(a.y, b.y) < 0 ? a.y : b.y,
                                K::compare(a.y, b.y) < 0 ? b.y : a.y)};
    t = K::param_x(p, q, a.x);
  } else if (K::compare(a.y, b.y) == 0) {
    out = {clamp_kernel<K>(K::x_at_y(p, q, a.y), K::compare(a.x, b.x) < 0 ? a.x : b.x,
                           K::compare(a.x, b.x) < 0 ? b.x : a.x),
           a.y};
    t = K::param_y(p, q, a.y);
  } else {
    out = K::intersect_lines(p, q, a, b);
    t = K::param_line(p, q, a, b);
  }
}

}  // namespace detail

template <Kernel K>
LineClipResult<K> cyrus_beck(const Segment2<typename K::FT>& s, const ConvexWindow<K>& w) {
  const auto& p = s.a;
  const auto& q = s.b;
  const std::size_t n = w.size();
  LineClipResult<K> r;
  r.segment = s;
  if (p == q) {  // a point: inside iff left of (or on) every edge
    for (std::size_t i = 0; i < n; ++i)
      if (orient<K>(w[i], w[(i + 1) % n], p) < 0) return r;
    r.status = ClipStatus::accepted;
    r.t1 = typename K::Param(1);
    return r;
  }
  // Side of the directed line pq for every window vertex.
  int pos = 0, neg = 0;
  std::vector<signed char> side_storage;
  signed char side_small[16];
  signed char* side = side_small;
  if (n > 16) {
    side_storage.resize(n);
    side = side_storage.data();
  }
  for (std::size_t i = 0; i < n; ++i) {
    side[i] = static_cast<signed char>(orient<K>(p, q, w[i]));
    pos += side[i] > 0;
    neg += side[i] < 0;
  }
  if (pos == static_cast<int>(n) || neg == static_cast<int>(n)) return r;  // line misses
  detail::CbCrossing enter, leave;
  if (pos > 0 && neg > 0) {
    // Entry: a + -> - change of side along the ring (directly, or through a
    // vertex on the line); exit: a - -> + change.
    for (std::size_t i = 0; i < n; ++i) {
      const int a = side[i], b = side[(i + 1) % n], c = side[(i + 2) % n];
      if (a > 0 && b < 0) enter = {i, false};
      if (a < 0 && b > 0) leave = {i, false};
      if (a > 0 && b == 0 && c < 0) enter = {(i + 1) % n, true};
      if (a < 0 && b == 0 && c > 0) leave = {(i + 1) % n, true};
    }
  } else {
    // The line touches the window along one vertex or one edge (all other
    // vertices strictly on one side).
    std::size_t z0 = n, z1 = n;
    for (std::size_t i = 0; i < n; ++i)
      if (side[i] == 0) (z0 == n ? z0 : z1) = i;
    if (z1 == n) {
      enter = leave = {z0, true};
    } else {
      // Order the two vertices of the touching edge along pq.
      const bool forward = dot_sign<K>(w[z0], w[z1], p, q) > 0;
      enter = {forward ? z0 : z1, true};
      leave = {forward ? z1 : z0, true};
    }
  }
  // t_enter > 1 or t_leave < 0: the segment misses the window's chord.
  if (detail::cb_side<K>(w, p, q, enter, q, true) < 0) return r;
  if (detail::cb_side<K>(w, p, q, leave, p, false) > 0) return r;
  const bool cut_start = detail::cb_side<K>(w, p, q, enter, p, true) < 0;
  const bool cut_end = detail::cb_side<K>(w, p, q, leave, q, false) > 0;
  r.t0 = typename K::Param(0);
  r.t1 = typename K::Param(1);
  if (cut_start) detail::cb_build<K>(w, p, q, enter, r.segment.a, r.t0);
  if (cut_end) {
    if (cut_start && enter.vertex && leave.vertex && enter.index == leave.index) {
      r.segment.b = r.segment.a;
      r.t1 = r.t0;
    } else {
      detail::cb_build<K>(w, p, q, leave, r.segment.b, r.t1);
    }
  }
  r.status = (cut_start || cut_end) ? ClipStatus::clipped : ClipStatus::accepted;
  return r;
}

}  // namespace clipkit
