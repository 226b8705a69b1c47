// Polygons: rings, polygons with holes (with a cached extent), multipolygons,
// exact ring area signs, and the canonical form every polygon result of
// clipkit is returned in.
//
// A Ring is an open vertex list: the closing edge from the last vertex back
// to the first is implied (a WKT ring's repeated closing point is dropped on
// the way in). A Polygon is an outer ring and any number of holes. The
// canonical form (canonicalize()):
//   - no two consecutive vertices equal, no vertex collinear with its two
//     neighbours (this also removes spikes), decided exactly;
//   - rings with fewer than 3 vertices left are dropped; when an outer ring
//     is dropped, its remaining holes become polygons of their own (the
//     even-odd region of the rings is kept; this only happens for invalid
//     input, where a hole is not inside its outer ring);
//   - outer rings counter-clockwise, holes clockwise (exact area sign);
//   - each ring starts at its lexicographically smallest vertex (x, then y;
//     among equal vertices the rotation whose vertex sequence is smallest);
//   - holes sorted, then polygons sorted, by their vertex sequences.
// canonical_order() applies only the last two steps: it reorders without
// changing any vertex, for results whose rounded vertices must be kept as
// they are (see docs/ALGORITHMS.md, "Polygon clipping").
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "clipkit/core/kernel.hpp"

namespace clipkit {

template <class T>
using Ring = std::vector<Point2<T>>;

template <class T>
Box2<T> extent_of(const Ring<T>& r) {
  if constexpr (std::is_trivially_copyable_v<T>) {
    Box2<T> b{r[0].x, r[0].y, r[0].x, r[0].y};
    for (const auto& p : r) {
      if (p.x < b.xmin) b.xmin = p.x;
      if (b.xmax < p.x) b.xmax = p.x;
      if (p.y < b.ymin) b.ymin = p.y;
      if (b.ymax < p.y) b.ymax = p.y;
    }
    return b;
  } else {
    // Numbers that own memory (rationals, lazy numbers): the extremes found
    // by reference and copied once, not assigned at every new extreme.
    const T *x0 = &r[0].x, *x1 = x0, *y0 = &r[0].y, *y1 = y0;
    for (const auto& p : r) {
      if (p.x < *x0) x0 = &p.x;
      if (*x1 < p.x) x1 = &p.x;
      if (p.y < *y0) y0 = &p.y;
      if (*y1 < p.y) y1 = &p.y;
    }
    return Box2<T>{*x0, *y0, *x1, *y1};
  }
}

// An outer ring and its holes, with the extent (axis-aligned bounding box of
// all vertices) computed once at construction, so repeated clips of the same
// polygon do not recompute it.
template <class T>
class Polygon {
 public:
  Polygon() = default;
  explicit Polygon(Ring<T> outer, std::vector<Ring<T>> holes = {})
      : outer_(std::move(outer)), holes_(std::move(holes)) {
    update_extent();
  }

  const Ring<T>& outer() const { return outer_; }
  const std::vector<Ring<T>>& holes() const { return holes_; }
  // Ring i: 0 is the outer ring, 1.. the holes.
  std::size_t num_rings() const { return outer_.empty() && holes_.empty() ? 0 : 1 + holes_.size(); }
  const Ring<T>& ring(std::size_t i) const { return i == 0 ? outer_ : holes_[i - 1]; }
  std::size_t num_vertices() const {
    std::size_t n = outer_.size();
    for (const auto& h : holes_) n += h.size();
    return n;
  }
  bool empty() const { return outer_.empty(); }
  // Precondition: !empty(). Covers the holes too.
  const Box2<T>& extent() const { return extent_; }

  friend bool operator==(const Polygon& a, const Polygon& b) {
    return a.outer_ == b.outer_ && a.holes_ == b.holes_;
  }

 private:
  void update_extent() {
    if (outer_.empty()) return;
    extent_ = extent_of(outer_);
    for (const auto& h : holes_) {
      if (h.empty()) continue;
      const Box2<T> e = extent_of(h);
      if (e.xmin < extent_.xmin) extent_.xmin = e.xmin;
      if (extent_.xmax < e.xmax) extent_.xmax = e.xmax;
      if (e.ymin < extent_.ymin) extent_.ymin = e.ymin;
      if (extent_.ymax < e.ymax) extent_.ymax = e.ymax;
    }
  }

  Ring<T> outer_;
  std::vector<Ring<T>> holes_;
  Box2<T> extent_{};
};

template <class T>
using MultiPolygon = std::vector<Polygon<T>>;

// Geometry with every point replaced by f(point); f may change the
// coordinate type (a kernel's points to exact rationals, rationals to lazy
// numbers). Rings, polygons (outer ring, then holes) and multipolygons keep
// their structure.
template <class T, class F>
auto map_points(const std::vector<Point2<T>>& r, F&& f) {
  std::vector<decltype(f(r.front()))> out;
  out.reserve(r.size());
  for (const auto& p : r) out.push_back(f(p));
  return out;
}
template <class T, class F>
auto map_points(const Polygon<T>& p, F&& f) {
  using U = decltype(f(std::declval<const Point2<T>&>()).x);
  std::vector<Ring<U>> holes;
  holes.reserve(p.holes().size());
  for (const auto& h : p.holes()) holes.push_back(map_points(h, f));
  return Polygon<U>(map_points(p.outer(), f), std::move(holes));
}
template <class T, class F>
auto map_points(const MultiPolygon<T>& mp, F&& f) {
  using U = decltype(f(std::declval<const Point2<T>&>()).x);
  MultiPolygon<U> out;
  out.reserve(mp.size());
  for (const auto& p : mp) out.push_back(map_points(p, f));
  return out;
}

// ---------------------------------------------------------------------------
// Exact area.
// ---------------------------------------------------------------------------

// Twice the signed area of a ring (counter-clockwise positive), exactly, in
// the kernel's units squared (grid units for the fixed kernel).
template <Kernel K>
Rational twice_signed_area(const Ring<typename K::FT>& r) {
  return K::twice_area(std::span<const typename K::Point>(r));
}

// Exact sign of a ring's signed area: +1 counter-clockwise, -1 clockwise, 0
// for zero area (including fewer than 3 vertices).
template <Kernel K>
int ring_area_sign(const Ring<typename K::FT>& r) {
  return K::area_sign(std::span<const typename K::Point>(r));
}

// ---------------------------------------------------------------------------
// Canonical form.
// ---------------------------------------------------------------------------

namespace detail {

template <Kernel K>
int lex_compare(const typename K::Point& a, const typename K::Point& b) {
  const int c = K::compare(a.x, b.x);
  return c != 0 ? c : K::compare(a.y, b.y);
}

template <Kernel K>
bool ring_less(const Ring<typename K::FT>& a, const Ring<typename K::FT>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const int c = lex_compare<K>(a[i], b[i]);
    if (c != 0) return c < 0;
  }
  return a.size() < b.size();
}

// Rotates r to start at its lexicographically smallest rotation.
template <Kernel K>
void rotate_to_min(Ring<typename K::FT>& r) {
  const std::size_t n = r.size();
  if (n < 2) return;
  std::size_t best = 0;
  for (std::size_t i = 1; i < n; ++i) {
    int c = lex_compare<K>(r[i], r[best]);
    for (std::size_t k = 1; c == 0 && k < n; ++k)
      c = lex_compare<K>(r[(i + k) % n], r[(best + k) % n]);
    if (c < 0) best = i;
  }
  std::rotate(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(best), r.end());
}

// Removes repeated consecutive vertices and vertices collinear with their
// neighbours (spikes included), cyclically, until none is left.
template <Kernel K>
void remove_degenerate_vertices(Ring<typename K::FT>& r) {
  using P = typename K::Point;
  std::vector<P> s;
  s.reserve(r.size());
  for (bool changed = true; changed;) {
    changed = false;
    s.clear();
    for (const P& p : r) {
      if (!s.empty() && s.back() == p) {
        changed = true;
        continue;
      }
      while (s.size() >= 2 && orient<K>(s[s.size() - 2], s.back(), p) == 0) {
        s.pop_back();
        changed = true;
        if (s.back() == p) break;
      }
      if (!s.empty() && s.back() == p) continue;
      s.push_back(p);
    }
    // Wrap-around: the seam between the last and the first vertex.
    while (s.size() >= 3) {
      if (s.front() == s.back()) {
        s.pop_back();
      } else if (orient<K>(s[s.size() - 2], s.back(), s.front()) == 0) {
        s.pop_back();
      } else if (orient<K>(s.back(), s.front(), s[1]) == 0) {
        s.erase(s.begin());
      } else {
        break;
      }
      changed = true;
    }
    if (s.size() < 3) {
      r.clear();
      return;
    }
    r.swap(s);
  }
}

}  // namespace detail

// Canonical order of one polygon's rings, in place: each ring rotated to its
// smallest rotation, holes sorted.
template <Kernel K>
void canonical_ring_order(Ring<typename K::FT>& outer, std::vector<Ring<typename K::FT>>& holes) {
  detail::rotate_to_min<K>(outer);
  for (auto& h : holes) detail::rotate_to_min<K>(h);
  std::sort(holes.begin(), holes.end(), detail::ring_less<K>);
}

// Sorts polygons whose rings are already in canonical order.
template <Kernel K>
void sort_polygons(MultiPolygon<typename K::FT>& mp) {
  using FT = typename K::FT;
  std::sort(mp.begin(), mp.end(), [](const Polygon<FT>& a, const Polygon<FT>& b) {
    if (a.outer() != b.outer()) return detail::ring_less<K>(a.outer(), b.outer());
    return std::lexicographical_compare(a.holes().begin(), a.holes().end(), b.holes().begin(),
                                        b.holes().end(), detail::ring_less<K>);
  });
}

// Reorders a multipolygon into canonical order without touching vertices:
// rings rotated to their smallest rotation, holes sorted, polygons sorted.
template <Kernel K>
MultiPolygon<typename K::FT> canonical_order(MultiPolygon<typename K::FT> mp) {
  using FT = typename K::FT;
  MultiPolygon<FT> out;
  out.reserve(mp.size());
  for (auto& p : mp) {
    Ring<FT> outer = p.outer();
    std::vector<Ring<FT>> holes = p.holes();
    canonical_ring_order<K>(outer, holes);
    out.emplace_back(std::move(outer), std::move(holes));
  }
  sort_polygons<K>(out);
  return out;
}

// The canonical form described at the top of this file. Decisions are exact
// predicates on the given coordinates.
template <Kernel K>
MultiPolygon<typename K::FT> canonicalize(const MultiPolygon<typename K::FT>& mp) {
  using FT = typename K::FT;
  MultiPolygon<FT> out;
  for (const auto& p : mp) {
    Ring<FT> outer = p.outer();
    detail::remove_degenerate_vertices<K>(outer);
    std::vector<Ring<FT>> holes;
    for (Ring<FT> h : p.holes()) {
      detail::remove_degenerate_vertices<K>(h);
      if (h.empty()) continue;
      if (ring_area_sign<K>(h) > 0) std::reverse(h.begin(), h.end());
      holes.push_back(std::move(h));
    }
    if (outer.empty()) {
      // The outer ring collapsed: what remains of the holes is, by the
      // even-odd rule, region of its own (only for invalid input).
      for (auto& h : holes) {
        std::reverse(h.begin(), h.end());
        out.emplace_back(std::move(h));
      }
      continue;
    }
    if (ring_area_sign<K>(outer) < 0) std::reverse(outer.begin(), outer.end());
    out.emplace_back(std::move(outer), std::move(holes));
  }
  return canonical_order<K>(std::move(out));
}

template <Kernel K>
MultiPolygon<typename K::FT> canonicalize(const Polygon<typename K::FT>& p) {
  return canonicalize<K>(MultiPolygon<typename K::FT>{p});
}

// Exact area of a multipolygon in the kernel's units squared: outer rings
// count positive and holes negative whatever their orientation.
template <Kernel K>
Rational area(const MultiPolygon<typename K::FT>& mp) {
  Rational twice(0);
  for (const auto& p : mp) {
    twice += abs(twice_signed_area<K>(p.outer()));
    for (const auto& h : p.holes()) twice -= abs(twice_signed_area<K>(h));
  }
  return twice / 2;
}

}  // namespace clipkit
