// The simple-boundary test (include/clipkit/clip/simple_rings.hpp): a
// Shamos-Hoey sweep over the edges in lexicographic vertex order, with exact
// predicates, stopping at the first contact. The templates, instantiated in
// simple_rings.cpp (float, fixed, exact) and simple_rings_lazy.cpp (lazy: a
// translation unit of its own, so the other kernels compile as before).
// Internal header.
#pragma once

#include "clipkit/clip/simple_rings.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "clipkit/core/expansion.hpp"
#include "clipkit/core/workspace.hpp"

namespace clipkit {
namespace {

// Per-thread scratch, given back when it outgrows a quarter of the
// workspace budget.
template <class P>
struct SimpleScratch {
  using FT = decltype(P::x);
  struct Key {
    FT x, y;
    std::uint32_t v;
  };
  // A vertex as the sweep reads it: the point itself for arithmetic
  // coordinates; for rationals a pointer with the value as a double when it
  // is exactly one (all input data that came from doubles), so most
  // comparisons and orientations run on doubles.
  struct XRef {
    const P* p;
    double x, y;  // nearest doubles
    double err;   // |x - p->x|, |y - p->y| <= err (0: exactly doubles)
    bool ex, ey;  // x, y (each) exactly the rational
    bool exact;   // both
    bool usable;  // x, y and err are in the range the filter takes
  };
  using Ref = std::conditional_t<std::is_arithmetic_v<FT>, P, XRef>;
  // A status entry: edge e with its ends (lexicographically smaller first),
  // by value (the binary search reads one contiguous entry per probe).
  struct Slot {
    Ref a, b;
    std::uint32_t e;
  };
  std::vector<const P*> pts;
  std::vector<Ref> refs;
  // Strict mode: the ring of every vertex, and per ring its polygon, whether
  // it is a hole, its orientation and its immediate container.
  struct RingInfo {
    std::uint32_t poly;
    bool hole;
    bool started = false;
    bool ccw = false;
    std::uint32_t parent = ~std::uint32_t(0);
    std::uint32_t first = 0, count = 0;  // its vertices pts[first, first + count)
  };
  // The grid decision (arithmetic coordinates): an edge's extent and the
  // cell of its lower-left corner; the edges of each cell.
  struct EdgeBox {
    FT xl, xh, yl, yh;
    std::uint32_t cx, cy;
  };
  std::vector<EdgeBox> boxes;
  std::vector<std::uint32_t> cell_start, cell_edges, cell_range;
  std::vector<std::uint64_t> inside_of;
  std::vector<std::uint32_t> prev, next, lo, hi, order, pos, ring_of;
  std::vector<RingInfo> rings;
  std::vector<Slot> status;
  std::vector<Key> keys;  // arithmetic coordinates: events sorted by value
  struct DKey {
    double x, y;
    std::uint32_t v;
  };
  std::vector<DKey> dkeys;  // rationals: events sorted by their nearest doubles first
  void trim() {
    const std::size_t bytes =
        pts.capacity() * sizeof(const P*) + refs.capacity() * sizeof(Ref) +
        keys.capacity() * sizeof(Key) + dkeys.capacity() * sizeof(DKey) +
        status.capacity() * sizeof(Slot) + rings.capacity() * sizeof(RingInfo) +
        boxes.capacity() * sizeof(EdgeBox) + inside_of.capacity() * sizeof(std::uint64_t) +
        (prev.capacity() + next.capacity() + lo.capacity() + hi.capacity() + order.capacity() +
         pos.capacity() + ring_of.capacity() + cell_start.capacity() + cell_edges.capacity() +
         cell_range.capacity()) *
            sizeof(std::uint32_t);
    if (bytes > workspace_budget() / 4) *this = SimpleScratch{};
  }
};

// Whether set_filter's doubles are the nearest doubles of the values
// (monotone: rationals) or midpoints of enclosures (lazy numbers).
template <class FT>
inline constexpr bool kNearestDoubles = true;
template <>
inline constexpr bool kNearestDoubles<Lazy> = false;

// The doubles the sweep's filters read for a vertex of rational (exact
// kernel) or lazy coordinates: each coordinate's nearest double, whether it
// is exactly that double, and a bound on the distance (see XRef).
// (Always inlined, as the code was before it became a function: otherwise
// GCC's inlining across this file changes and the float kernel's sweep
// runs 0.5% more instructions.)
template <class XRef>
CLIPKIT_ALWAYS_INLINE void set_filter(XRef& r, const Point2<Rational>& p) {
  r.ex = ExactKernel::as_double(p.x, r.x);
  r.ey = ExactKernel::as_double(p.y, r.y);
  r.exact = r.ex && r.ey;
  r.err = 0;
  r.usable = true;
  if (r.exact) return;
  // Nearest doubles, within half an ulp of the larger one (both normal and
  // far from overflow, or the filter is not used).
  if (!r.ex) r.x = round_to_double(p.x);
  if (!r.ey) r.y = round_to_double(p.y);
  const double m = std::max(std::fabs(r.x), std::fabs(r.y));
  r.usable = m >= 0x1p-300 && m <= 0x1p300 && (r.x == 0 || std::fabs(r.x) >= 0x1p-300) &&
             (r.y == 0 || std::fabs(r.y) >= 0x1p-300);
  r.err = std::ldexp(1.0, std::ilogb(m) - 52);  // ulp(m) >= each half ulp
  if (!r.usable) r.err = HUGE_VAL;
}
// Lazy: a double in the float kernel's domain is exact; a constructed value
// is its interval's midpoint, within twice the interval's half-width.
template <class XRef>
void set_filter(XRef& r, const Point2<Lazy>& p) {
  double err = 0;
  bool usable = true;
  const auto one = [&](const Lazy& v, double& d) {
    if (v.is_float()) {
      d = v.ref().d;
      return true;
    }
    const auto iv = v.interval();
    d = v.ref().d;  // the midpoint for a node (NaN when unbounded), the double otherwise
    if (v.is_double() || !(std::isfinite(iv.lo) && std::isfinite(iv.hi)) || !std::isfinite(d)) {
      usable = false;
      if (!std::isfinite(d)) d = 0;
      return false;
    }
    // Twice the half-width: the margin lex_less's rounded |u - v| > tol
    // needs (as the rationals' ulp(m) against their half ulp).
    err = std::max(err, lazy_detail::next_up(2 * std::max(iv.hi - d, d - iv.lo)));
    return false;
  };
  r.ex = one(p.x, r.x);
  r.ey = one(p.y, r.y);
  r.exact = r.ex && r.ey;
  if (r.exact) {
    r.err = 0;
    r.usable = true;
    return;
  }
  const double m = std::max(std::fabs(r.x), std::fabs(r.y));
  usable = usable && m >= 0x1p-300 && m <= 0x1p300 && (r.x == 0 || std::fabs(r.x) >= 0x1p-300) &&
           (r.y == 0 || std::fabs(r.y) >= 0x1p-300) && err <= 0x1p300;
  r.usable = usable;
  r.err = usable ? err : HUGE_VAL;
}

// Edge e runs from vertex e to next[e]; lo[e] / hi[e] are its
// lexicographically smaller / larger ends.
template <Kernel K>
class SimpleTest {
 public:
  using FT = typename K::FT;
  using P = typename K::Point;

  // strict (the validity of a polygon set): a repeated consecutive vertex
  // or a ring of fewer than 3 vertices fails instead of being skipped, and
  // the nesting is checked too (every hole directly inside its own outer
  // ring, every outer ring at top level or directly inside a hole).
  SimpleTest(SimpleScratch<P>& s, bool strict) : s_(s), pts_(s.pts), strict_(strict) {}

  // for_each(f) calls f(ring, polygon index, is a hole) for every ring.
  template <class ForEach>
  bool run(ForEach&& for_each, SimpleRingsMethod method) {
    if (!collect(for_each) || !no_spikes()) return false;
    if constexpr (std::is_arithmetic_v<FT>) {
      if (method == SimpleRingsMethod::automatic) {
        const int g = grid_decision();
        if (g >= 0) return g == 1;
      }
    }
    return sorted_distinct_events() && sweep();
  }

 private:
  using Ref = typename SimpleScratch<P>::Ref;
  const Ref& rv(std::uint32_t v) const { return s_.refs[v]; }
  static const P& point(const P& q) { return q; }
  static const P& point(const typename SimpleScratch<P>::XRef& q) { return *q.p; }

  static bool same_point(const P& a, const P& b) {
    return K::compare(a.x, b.x) == 0 && K::compare(a.y, b.y) == 0;
  }
  static bool lex_less(const Ref& a, const Ref& b) {
    if constexpr (!std::is_arithmetic_v<FT>) {
      // Each coordinate by the doubles when both are exact, or apart by
      // more than the two errors; by the rationals otherwise.
      auto cmp = [](double u, double v, bool eu, bool ev, double tol, const FT& ru, const FT& rv) {
        if ((eu && ev) || std::fabs(u - v) > tol) return (u > v) - (u < v);
        return K::compare(ru, rv);
      };
      const double tol = a.usable && b.usable ? a.err + b.err : HUGE_VAL;
      const int c = cmp(a.x, b.x, a.ex, b.ex, tol, a.p->x, b.p->x);
      return c < 0 || (c == 0 && cmp(a.y, b.y, a.ey, b.ey, tol, a.p->y, b.p->y) < 0);
    } else {
      const int c = K::compare(a.x, b.x);
      return c < 0 || (c == 0 && K::compare(a.y, b.y) < 0);
    }
  }
  static bool same(const Ref& a, const Ref& b) {
    if constexpr (!std::is_arithmetic_v<FT>) {
      if (a.exact && b.exact) return a.x == b.x && a.y == b.y;
    }
    return same_point(point(a), point(b));
  }
  // orient<K>: in int64 for fixed coordinates below 2^30 (products < 2^62);
  // by the exact float predicate for rationals that are doubles.
  CLIPKIT_ALWAYS_INLINE int orient3(const Ref& a, const Ref& b, const Ref& c) const {
    // Kernel-type branch: below 2^30 the fixed kernel's orientation fits
    // int64 (no int128), decided once per ring set (small_, below).
    if constexpr (std::is_same_v<K, FixedKernel>) {
      if (small_) {
        const std::int64_t d =
            std::int64_t(b.x - a.x) * (c.y - a.y) - std::int64_t(b.y - a.y) * (c.x - a.x);
        return (d > 0) - (d < 0);
      }
      return K::diff_det_sign(b.x, a.x, c.y, a.y, b.y, a.y, c.x, a.x);
    } else if constexpr (std::is_arithmetic_v<FT>) {
      return K::diff_det_sign(b.x, a.x, c.y, a.y, b.y, a.y, c.x, a.x);
    } else {
      if (a.exact && b.exact && c.exact)
        return fp::diff_det_sign(b.x, a.x, c.y, a.y, b.y, a.y, c.x, a.x);
      if (a.usable && b.usable && c.usable) {
        if (const int s = approx_orient(a, b, c); s != 0) return s;
      }
      return orient<K>(*a.p, *b.p, *c.p);
    }
  }

  // The sign of orient(a, b, c) from the nearest doubles when it is certain,
  // else 0. With d1 = bx - ax, d2 = by - ay, d3 = cx - ax, d4 = cy - ay
  // computed in doubles from coordinates within delta of the true ones, each
  // true difference is within h_i = 2 delta + 1.01 u |d_i| of d_i (u = 2^-53),
  // and the rounded determinant fl(fl(d1 d4) - fl(d2 d3)) is within
  //   E = 4.2 u (|d1 d4| + |d2 d3|) + 2.001 delta (|d1| + |d2| + |d3| + |d4|)
  //       + 8 delta^2
  // of the true one (products of the h_i and the u^2 terms folded into the
  // factors). Every nonzero |d_i| lies in [2^-400, 2^400], so no product
  // underflows or overflows.
  static int approx_orient(const Ref& a, const Ref& b, const Ref& c) {
    const double d1 = b.x - a.x, d2 = b.y - a.y, d3 = c.x - a.x, d4 = c.y - a.y;
    for (const double d : {d1, d2, d3, d4}) {
      const double m = std::fabs(d);
      if (m != 0 && !(m >= 0x1p-400 && m <= 0x1p400)) return 0;
    }
    const double delta = std::max({a.err, b.err, c.err});
    const double p1 = d1 * d4, p2 = d2 * d3;
    const double det = p1 - p2;
    const double bound =
        0x1p-53 * 4.2 * (std::fabs(p1) + std::fabs(p2)) +
        2.001 * delta * (std::fabs(d1) + std::fabs(d2) + std::fabs(d3) + std::fabs(d4)) +
        8 * delta * delta;
    if (det > bound) return 1;
    if (det < -bound) return -1;
    return 0;
  }

  // Vertices (consecutive repeats dropped, or failing when strict), ring
  // neighbours and edge ends. False: a ring of two distinct vertices (it
  // overlaps itself), or a strict failure.
  template <class ForEach>
  bool collect(ForEach& for_each) {
    s_.prev.clear();
    s_.next.clear();
    s_.ring_of.clear();
    s_.rings.clear();
    pts_.clear();
    bool bad = false;
    for_each([&](const Ring<FT>& r, std::size_t poly, bool hole) {
      if (bad) return;
      const auto first = static_cast<std::uint32_t>(pts_.size());
      for (const P& q : r)
        if (pts_.size() == first || !same_point(*pts_.back(), q)) pts_.push_back(&q);
      while (pts_.size() - first >= 2 && same_point(*pts_.back(), *pts_[first])) pts_.pop_back();
      const auto m = static_cast<std::uint32_t>(pts_.size() - first);
      if ((strict_ && (m != r.size() || m < 3)) || m == 2) bad = true;
      if (m <= 2) {  // no edges to sweep
        pts_.resize(first);
        return;
      }
      for (std::uint32_t k = 0; k < m; ++k) {
        s_.prev.push_back(k == 0 ? first + m - 1 : first + k - 1);
        s_.next.push_back(k + 1 == m ? first : first + k + 1);
      }
      if (strict_) {
        s_.ring_of.resize(pts_.size(), static_cast<std::uint32_t>(s_.rings.size()));
        s_.rings.push_back({static_cast<std::uint32_t>(poly), hole});
        s_.rings.back().first = first;
        s_.rings.back().count = m;
      }
    });
    if (bad) return false;
    const auto n = static_cast<std::uint32_t>(pts_.size());
    auto& refs = s_.refs;
    refs.resize(n);
    for (std::uint32_t v = 0; v < n; ++v) {
      if constexpr (std::is_arithmetic_v<FT>) {
        refs[v] = *pts_[v];
      } else {
        auto& r = refs[v];
        r.p = pts_[v];
        set_filter(r, *r.p);
      }
    }
    s_.lo.resize(n);
    s_.hi.resize(n);
    for (std::uint32_t e = 0; e < n; ++e) {
      const std::uint32_t w = s_.next[e];
      const bool fwd = lex_less(rv(e), rv(w));
      s_.lo[e] = fwd ? e : w;
      s_.hi[e] = fwd ? w : e;
    }
    if constexpr (std::is_arithmetic_v<FT>) {
      // For the grid decision: the extent, and the sum of the edges' extent
      // areas.
      ext_ = {HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, 0};
      for (std::uint32_t e = 0; e < n; ++e) {
        const double x = static_cast<double>(rv(e).x), y = static_cast<double>(rv(e).y);
        const Ref& u = rv(s_.next[e]);
        ext_.x0 = std::min(ext_.x0, x);
        ext_.x1 = std::max(ext_.x1, x);
        ext_.y0 = std::min(ext_.y0, y);
        ext_.y1 = std::max(ext_.y1, y);
        ext_.area += std::fabs((static_cast<double>(u.x) - x) * (static_cast<double>(u.y) - y));
      }
    }
    if constexpr (std::is_same_v<K, FixedKernel>) {  // (orient3's int64 range, above)
      constexpr std::int32_t kSmall = std::int32_t(1) << 30;
      small_ = true;
      for (const P& c : refs)
        small_ &= (c.x > -kSmall) & (c.x < kSmall) & (c.y > -kSmall) & (c.y < kSmall);
    }
    return true;
  }

  // ---- the grid decision (docs/ALGORITHMS.md section 7) ----
  // Most sets the clipper tests are a few rings of short edges. The edges go
  // into a uniform grid of about 2n cells by their extents; two edges can
  // only meet when their extents overlap, and then both are in the cell of
  // the overlap's lower-left corner (the cell map is monotone), where the
  // pair is tested, once. Nesting (strict mode) follows from one vertex of
  // each ring tested against the other rings: with no contact anywhere, the
  // rings are disjoint, so containment is a tree and one vertex decides it.
  // Every decision is the exact predicate's; the grid only chooses pairs.
  // Returns 1 (no contact, nesting right), 0 (a contact or a wrong nesting)
  // or -1 when the work would exceed a small multiple of n (long edges over
  // many cells, crowded cells, many rings): the sweep decides then, in
  // O(n log n).
  int grid_decision() {
    const auto n = static_cast<std::uint32_t>(pts_.size());
    if (n == 0) return 1;
    const double x0 = ext_.x0, x1 = ext_.x1, y0 = ext_.y0, y1 = ext_.y1, area = ext_.area;
    const double w = x1 - x0, h = y1 - y0;
    if (!(w < HUGE_VAL && h < HUGE_VAL)) return -1;  // the extent overflows doubles
    // About 2n cells, shaped like the extent.
    const double cells = 2.0 * n;
    std::uint32_t kx = 1, ky = 1;
    if (w > 0 && h > 0) {
      const double r = std::sqrt(cells * w / h);
      kx = static_cast<std::uint32_t>(std::clamp(r, 1.0, cells));
      ky = static_cast<std::uint32_t>(std::clamp(cells / kx, 1.0, cells));
    } else if (w > 0) {
      kx = static_cast<std::uint32_t>(cells);
    } else if (h > 0) {
      ky = static_cast<std::uint32_t>(cells);
    }
    const double sx = w > 0 ? kx / w : 0, sy = h > 0 ? ky / h : 0;
    // An edge covers at least (|dx| sx) (|dy| sy) cells: give up early when
    // the edges' extents alone exceed the budget of entries below.
    const std::uint64_t max_entries = 6 * std::uint64_t(n) + 64;
    if (area * sx * sy > static_cast<double>(max_entries)) return -1;
    // Monotone in x (a difference, a product and a clamp, each monotone).
    auto cell_x = [&](double x) {
      return std::min(kx - 1, static_cast<std::uint32_t>((x - x0) * sx));
    };
    auto cell_y = [&](double y) {
      return std::min(ky - 1, static_cast<std::uint32_t>((y - y0) * sy));
    };
    auto& boxes = s_.boxes;
    auto& range = s_.cell_range;  // per edge: last cell x, last cell y
    boxes.resize(n);
    range.resize(2 * std::size_t(n));
    std::uint64_t entries = 0;
    for (std::uint32_t e = 0; e < n; ++e) {
      const Ref& a = rv(s_.lo[e]);
      const Ref& b = rv(s_.hi[e]);
      auto& bx = boxes[e];
      bx.xl = a.x;
      bx.xh = b.x;
      bx.yl = std::min(a.y, b.y);
      bx.yh = std::max(a.y, b.y);
      bx.cx = cell_x(static_cast<double>(bx.xl));
      bx.cy = cell_y(static_cast<double>(bx.yl));
      range[2 * e] = cell_x(static_cast<double>(bx.xh));
      range[2 * e + 1] = cell_y(static_cast<double>(bx.yh));
      entries += std::uint64_t(range[2 * e] - bx.cx + 1) * (range[2 * e + 1] - bx.cy + 1);
      if (entries > max_entries) return -1;
    }
    // The edges of each cell (a counting sort by cell).
    const std::size_t ncell = std::size_t(kx) * ky;
    auto& start = s_.cell_start;
    start.assign(ncell + 1, 0);
    for (std::uint32_t e = 0; e < n; ++e)
      for (std::uint32_t cy = boxes[e].cy; cy <= range[2 * e + 1]; ++cy)
        for (std::uint32_t cx = boxes[e].cx; cx <= range[2 * e]; ++cx) ++start[cy * kx + cx + 1];
    std::uint64_t pairs = 0;
    for (std::size_t c = 0; c < ncell; ++c) {
      pairs += std::uint64_t(start[c + 1]) * (start[c + 1] - 1) / 2;
      start[c + 1] += start[c];
    }
    if (pairs > 16 * std::uint64_t(n) + 256) return -1;
    auto& items = s_.cell_edges;
    items.resize(entries);
    for (std::uint32_t e = 0; e < n; ++e)
      for (std::uint32_t cy = boxes[e].cy; cy <= range[2 * e + 1]; ++cy)
        for (std::uint32_t cx = boxes[e].cx; cx <= range[2 * e]; ++cx)
          items[start[cy * kx + cx]++] = e;  // start[c] becomes the end of cell c
    for (std::size_t c = 0; c < ncell; ++c) {
      const std::uint32_t b = c == 0 ? 0 : start[c - 1], end = start[c];
      if (end - b < 2) continue;
      const auto cx = static_cast<std::uint32_t>(c % kx), cy = static_cast<std::uint32_t>(c / kx);
      for (std::uint32_t i = b; i < end; ++i) {
        const std::uint32_t e = items[i];
        const auto& be = boxes[e];
        for (std::uint32_t j = i + 1; j < end; ++j) {
          const std::uint32_t f = items[j];
          const auto& bf = boxes[f];
          if (be.xl > bf.xh || bf.xl > be.xh || be.yl > bf.yh || bf.yl > be.yh) continue;
          if (std::max(be.cx, bf.cx) != cx || std::max(be.cy, bf.cy) != cy) continue;
          if (share_vertex(e, f)) continue;
          if (meet(rv(s_.lo[e]), rv(s_.hi[e]), rv(s_.lo[f]), rv(s_.hi[f]))) return 0;
        }
      }
    }
    return strict_ ? grid_nesting(n) : 1;
  }

  // Strict mode after the grid found no contact: ring i is inside ring j
  // when one vertex of i is (no vertex lies on another ring). inside_of[i]
  // holds the rings containing i (at most 64 rings; more go to the sweep).
  int grid_nesting(std::uint32_t n) {
    auto& rings = s_.rings;
    const std::size_t m = rings.size();
    if (m <= 1) return 1;  // one outer ring (strict: ring 0 of a polygon is outer)
    if (m > 64) return -1;
    struct Extent {
      FT xl, xh, yl, yh;
    };
    Extent ext[64];
    for (std::size_t j = 0; j < m; ++j) {
      const Ref& a = rv(rings[j].first);
      Extent x{a.x, a.x, a.y, a.y};
      for (std::uint32_t k = 1; k < rings[j].count; ++k) {
        const Ref& q = rv(rings[j].first + k);
        x.xl = std::min(x.xl, q.x);
        x.xh = std::max(x.xh, q.x);
        x.yl = std::min(x.yl, q.y);
        x.yh = std::max(x.yh, q.y);
      }
      ext[j] = x;
    }
    auto& inside = s_.inside_of;
    inside.assign(m, 0);
    std::uint64_t work = 0;
    for (std::size_t i = 0; i < m; ++i) {
      const Ref& p = rv(rings[i].first);
      for (std::size_t j = 0; j < m; ++j) {
        if (j == i) continue;
        const Extent& x = ext[j];
        if (p.x < x.xl || p.x > x.xh || p.y < x.yl || p.y > x.yh) continue;
        work += rings[j].count;
        if (work > 8 * std::uint64_t(n) + 256) return -1;
        if (ring_contains(rings[j], p)) inside[i] |= std::uint64_t(1) << j;
      }
    }
    for (std::size_t i = 0; i < m; ++i) {
      // The containers form a chain; the immediate one has one fewer.
      const int depth = std::popcount(inside[i]);
      std::uint32_t parent = ~std::uint32_t(0);
      for (std::size_t j = 0; j < m; ++j)
        if ((inside[i] >> j & 1) && std::popcount(inside[j]) == depth - 1)
          parent = static_cast<std::uint32_t>(j);
      const bool top = parent == ~std::uint32_t(0);
      if (top && depth > 0) return -1;  // not a chain: cannot be, the sweep decides
      if (rings[i].hole) {
        if (top || rings[parent].hole || rings[parent].poly != rings[i].poly) return 0;
      } else if (!top && !rings[parent].hole) {
        return 0;
      }
    }
    return 1;
  }

  // Point p (on no edge of ring r) inside ring r: the parity of the edges
  // crossing the ray to the right of p (half-open in y).
  bool ring_contains(const typename SimpleScratch<P>::RingInfo& r, const Ref& p) const {
    bool in = false;
    for (std::uint32_t k = 0; k < r.count; ++k) {
      const std::uint32_t u = r.first + k;
      const Ref& a = rv(u);
      const Ref& b = rv(s_.next[u]);
      const bool ua = a.y > p.y, ub = b.y > p.y;
      if (ua != ub && (orient3(a, b, p) > 0) == ub) in = !in;
    }
    return in;
  }

  // Consecutive edges of a ring overlap when they are collinear and go back.
  bool no_spikes() const {
    for (std::uint32_t v = 0; v < pts_.size(); ++v) {
      const Ref& u = rv(s_.prev[v]);
      const Ref& w = rv(s_.next[v]);
      if (orient3(u, rv(v), w) == 0 &&
          dot_sign<K>(point(rv(v)), point(u), point(rv(v)), point(w)) > 0)
        return false;
    }
    return true;
  }

  // The vertices in lexicographic order; a point at two ring positions is a
  // contact of their edges.
  bool sorted_distinct_events() {
    const auto n = static_cast<std::uint32_t>(pts_.size());
    auto& order = s_.order;
    order.resize(n);
    if constexpr (std::is_arithmetic_v<FT>) {
      auto& keys = s_.keys;
      keys.resize(n);
      for (std::uint32_t v = 0; v < n; ++v) keys[v] = {rv(v).x, rv(v).y, v};
      std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) {
        return a.x < b.x || (a.x == b.x && a.y < b.y);
      });
      for (std::uint32_t i = 0; i < n; ++i) {
        if (i > 0 && keys[i].x == keys[i - 1].x && keys[i].y == keys[i - 1].y) return false;
        order[i] = keys[i].v;
      }
    } else {
      if constexpr (!kNearestDoubles<FT>) {
        // Midpoints of intervals need not be in the values' order: sorted
        // by lex_less itself (doubles where the intervals are apart).
        for (std::uint32_t v = 0; v < n; ++v) order[v] = v;
        std::sort(order.begin(), order.end(),
                  [this](std::uint32_t a, std::uint32_t b) { return lex_less(rv(a), rv(b)); });
        for (std::uint32_t i = 1; i < n; ++i)
          if (same(rv(order[i - 1]), rv(order[i]))) return false;
        return true;
      }
      // Rounding to nearest is monotone, so the order of the nearest doubles
      // is the true order wherever their x differ; runs of equal x are then
      // put in order by the exact comparison.
      auto& keys = s_.dkeys;
      keys.resize(n);
      for (std::uint32_t v = 0; v < n; ++v) keys[v] = {rv(v).x, rv(v).y, v};
      std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) {
        return a.x < b.x || (a.x == b.x && a.y < b.y);
      });
      for (std::uint32_t i = 0; i < n; ++i) order[i] = keys[i].v;
      for (std::uint32_t i = 0; i < n;) {
        std::uint32_t j = i + 1;
        while (j < n && keys[j].x == keys[i].x) ++j;
        if (j - i > 1)
          std::sort(order.begin() + i, order.begin() + j,
                    [this](std::uint32_t a, std::uint32_t b) { return lex_less(rv(a), rv(b)); });
        i = j;
      }
      for (std::uint32_t i = 1; i < n; ++i)
        if (same(rv(order[i - 1]), rv(order[i]))) return false;
    }
    return true;
  }

  using Slot = typename SimpleScratch<P>::Slot;
  Slot slot(std::uint32_t e) const { return {rv(s_.lo[e]), rv(s_.hi[e]), e}; }

  bool share_vertex(std::uint32_t e, std::uint32_t f) const {
    return s_.next[e] == f || s_.next[f] == e;
  }

  // Closed segments ab and cd have a common point.
  bool meet(const Ref& a, const Ref& b, const Ref& c, const Ref& d) const {
    const int o1 = orient3(a, b, c), o2 = orient3(a, b, d);
    if (o1 * o2 > 0) return false;
    const int o3 = orient3(c, d, a), o4 = orient3(c, d, b);
    if (o3 * o4 > 0) return false;
    if (o1 != 0 || o2 != 0 || o3 != 0 || o4 != 0) return true;
    return !lex_less(b, c) && !lex_less(d, a);  // collinear: the intervals overlap
  }

  // Edges without a shared vertex that have a common point.
  bool contact(const Slot& x, const Slot& y) const {
    return !share_vertex(x.e, y.e) && meet(x.a, x.b, y.a, y.b);
  }

  // Side of the event point p against status edge g: > 0 above g, < 0
  // below; 0 when p is on g's line (g spans p, so p is on g).
  int side(const Slot& g, const Ref& p) const { return orient3(g.a, g.b, p); }

  // Status positions: pos[e] for every edge in the status, kept up to date
  // by every insertion and removal (they shift the entries behind).
  void renumber(std::size_t from) {
    auto& st = s_.status;
    for (std::size_t j = from; j < st.size(); ++j) s_.pos[st[j].e] = static_cast<std::uint32_t>(j);
  }

  // The pairs that became adjacent around position i have no contact.
  bool clear_around(std::size_t i) const {
    const auto& st = s_.status;
    return !(i > 0 && contact(st[i - 1], st[i])) &&
           !(i + 1 < st.size() && contact(st[i], st[i + 1]));
  }

  // Edge e ends at v where edge f starts: f takes e's place (no other edge
  // passes through v, so the order around it is the same).
  bool replace(std::uint32_t e, std::uint32_t f) {
    const std::uint32_t i = s_.pos[e];
    s_.status[i] = slot(f);
    s_.pos[f] = i;
    return clear_around(i);
  }

  // Both edges e and f end at v: they are neighbours in the status (an edge
  // between them would pass through v), and their two neighbours become
  // adjacent.
  bool remove_pair(std::uint32_t e, std::uint32_t f) {
    auto& st = s_.status;
    const std::uint32_t i = s_.pos[e], k = s_.pos[f];
    if (i + 1 != k && k + 1 != i) return false;
    const std::size_t lo = std::min(i, k);
    st.erase(st.begin() + static_cast<std::ptrdiff_t>(lo),
             st.begin() + static_cast<std::ptrdiff_t>(lo + 2));
    renumber(lo);
    return !(lo > 0 && lo < st.size() && contact(st[lo - 1], st[lo]));
  }

  // Both edges e and f start at v: e by binary search (the event point on a
  // probed edge is a contact), f next to it on the side its far end lies.
  bool insert_pair(std::uint32_t e, std::uint32_t f, std::uint32_t v) {
    auto& st = s_.status;
    const Ref& p = rv(v);
    std::size_t lo = 0, hi = st.size();
    while (lo < hi) {  // first edge above p
      const std::size_t mid = (lo + hi) / 2;
      const int s = side(st[mid], p);
      if (s == 0) return false;  // p on an edge
      if (s > 0) {
        lo = mid + 1;
      } else {
        hi = mid;
      }
    }
    if (strict_ && !nest(v, lo)) return false;
    const bool f_above = orient3(p, rv(s_.hi[e]), rv(s_.hi[f])) > 0;
    const Slot se = slot(e), sf = slot(f);
    const Slot pair[2] = {f_above ? se : sf, f_above ? sf : se};
    st.insert(st.begin() + static_cast<std::ptrdiff_t>(lo), pair, pair + 2);
    renumber(lo);
    return clear_around(lo) && clear_around(lo + 1);
  }

  // Strict mode, at the first event of vertex v's ring (its smallest vertex,
  // where both edges start), with the ring's edges going in at status
  // position `at`: the ring's immediate container is found from the edge
  // just below. If that edge's ring G has its interior above the edge, G
  // contains the new ring; otherwise the new ring is G's sibling and has
  // G's container. (The rings are disjoint so far: no contact was found.)
  // False when the nesting is not that of a valid polygon set.
  bool nest(std::uint32_t v, std::size_t at) {
    auto& ri = s_.rings[s_.ring_of[v]];
    if (ri.started) return true;
    ri.started = true;
    // At the smallest vertex the ring turns strictly (no spikes): its
    // orientation.
    ri.ccw = orient3(rv(s_.prev[v]), rv(v), rv(s_.next[v])) > 0;
    if (at > 0) {
      const std::uint32_t g = s_.status[at - 1].e;
      const auto& rg = s_.rings[s_.ring_of[g]];
      // Interior on the left of a counter-clockwise ring's edges; edge g
      // runs left to right when it starts at its smaller end.
      const bool interior_above = (s_.lo[g] == g) == rg.ccw;
      ri.parent = interior_above ? s_.ring_of[g] : rg.parent;
    }
    const bool top = ri.parent == ~std::uint32_t(0);
    if (ri.hole) {
      if (top) return false;
      const auto& pr = s_.rings[ri.parent];
      return !pr.hole && pr.poly == ri.poly;
    }
    return top || s_.rings[ri.parent].hole;
  }

  bool sweep() {
    s_.status.clear();
    s_.pos.resize(pts_.size());
    for (const std::uint32_t v : s_.order) {
      const std::uint32_t in = s_.prev[v], out = v;
      const bool in_ends = s_.hi[in] == v, out_ends = s_.hi[out] == v;
      bool ok;
      if (in_ends != out_ends) {
        ok = in_ends ? replace(in, out) : replace(out, in);
      } else if (in_ends) {
        ok = remove_pair(in, out);
      } else {
        ok = insert_pair(in, out, v);
      }
      if (!ok) return false;
    }
    return true;
  }

  SimpleScratch<P>& s_;
  std::vector<const P*>& pts_;
  bool strict_;
  bool small_ = false;  // fixed kernel: every coordinate below 2^30 in magnitude
  struct {
    double x0, x1, y0, y1, area;
  } ext_{};  // arithmetic coordinates: see collect()
};

}  // namespace

namespace detail {
// set_simple_rings_method's choice: one per thread, shared by every
// translation unit that includes this header.
inline thread_local SimpleRingsMethod t_simple_rings_method = SimpleRingsMethod::automatic;
}  // namespace detail

namespace {

template <Kernel K, class ForEach>
bool simple(bool strict, ForEach&& for_each) {
  thread_local SimpleScratch<typename K::Point> scratch;
  SimpleTest<K> t(scratch, strict);
  const bool ok = t.run(for_each, detail::t_simple_rings_method);
  scratch.trim();
  return ok;
}

template <Kernel K>
bool simple_multipolygon(const MultiPolygon<typename K::FT>& mp, bool strict) {
  return simple<K>(strict, [&](auto&& f) {
    for (std::size_t i = 0; i < mp.size(); ++i)
      for (std::size_t r = 0; r < mp[i].num_rings(); ++r) f(mp[i].ring(r), i, r > 0);
  });
}

}  // namespace

template <Kernel K>
bool rings_are_simple(std::span<const Ring<typename K::FT>> rings) {
  return simple<K>(false, [&](auto&& f) {
    for (std::size_t i = 0; i < rings.size(); ++i) f(rings[i], i, false);
  });
}

template <Kernel K>
bool rings_are_simple(const MultiPolygon<typename K::FT>& mp) {
  return simple_multipolygon<K>(mp, false);
}

template <Kernel K>
bool is_valid_polygon_set(const MultiPolygon<typename K::FT>& mp) {
  return simple_multipolygon<K>(mp, true);
}

// The explicit instantiations for kernel K (in namespace clipkit).
#define CLIPKIT_INSTANTIATE_SIMPLE_RINGS(K)                        \
  template bool rings_are_simple<K>(std::span<const Ring<K::FT>>); \
  template bool rings_are_simple<K>(const MultiPolygon<K::FT>&);   \
  template bool is_valid_polygon_set<K>(const MultiPolygon<K::FT>&);

}  // namespace clipkit
