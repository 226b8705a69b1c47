// Shared by the oracle translation units (internal, not installed): input
// segments cut into pieces that pairwise overlap nowhere, before they go into
// a CGAL arrangement.
//
// Why: CGAL 5.5's surface sweep (Debian 12's CGAL) mishandles an overlap that
// begins at an event in the interior of another curve (CGAL issue 7235, fixed
// by pull request 7243 in 5.5.2 / 5.6): with CGAL's assertions on it aborts
// (`m_queueEventLess(ctr_min(xc), ...) == EQUAL` in Surface_sweep_2_impl.h),
// with them off the arrangement it builds is not trustworthy. Segments zigzag
// back and forth along one line reach it (a fuzz input: a ring's edges
// folding along a window edge). An oracle must not rest on that path, so no
// two curves the oracle inserts share more than a point: collinear
// overlapping segments are cut at every endpoint on their common line, and
// each elementary piece goes in once, with the list of input segments that
// cover it (and whether each runs the piece's way). Callers sum what they
// need (winding contributions, ring ids) over that list instead of over
// CGAL's originating curves. The arrangement is the same one: its vertices
// are the input endpoints and crossings either way.
#pragma once

#include "clipkit/core/geometry.hpp"
#include "clipkit/core/rational.hpp"

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <utility>
#include <vector>

namespace clipkit::oracle {

struct CoverEntry {
  std::size_t segment;  // index into the input segments
  bool forward;         // the segment runs from the piece's a to its b
};

// A piece from a to b, a lexicographically smaller than b (CGAL's xy order,
// so the piece runs left to right), covered by covers[first, last).
struct OverlapFreePiece {
  Point2<Rational> a, b;
  std::size_t first, last;
};

struct OverlapFreeSegments {
  std::vector<OverlapFreePiece> pieces;
  std::vector<CoverEntry> covers;
};

namespace overlap_free_detail {

inline bool lex_less(const Point2<Rational>& p, const Point2<Rational>& q) {
  return p.x < q.x || (p.x == q.x && p.y < q.y);
}

// The supporting line of a non-degenerate segment a < b, in a canonical form:
// y = slope x + offset (vertical = false), or x = offset (vertical = true).
// Position along the line: x, or y for a vertical line.
struct Line {
  bool vertical;
  Rational slope, offset;
  bool operator<(const Line& o) const {
    if (vertical != o.vertical) return vertical < o.vertical;
    if (slope != o.slope) return slope < o.slope;
    return offset < o.offset;
  }
  bool operator==(const Line& o) const {
    return vertical == o.vertical && slope == o.slope && offset == o.offset;
  }
};

inline Line line_of(const Point2<Rational>& a, const Point2<Rational>& b) {
  if (a.x == b.x) return {true, Rational(0), a.x};
  Rational slope = (b.y - a.y) / (b.x - a.x);
  Rational offset = a.y - slope * a.x;
  return {false, std::move(slope), std::move(offset)};
}

}  // namespace overlap_free_detail

// The pieces of `segments` (pairs of endpoints; zero-length ones are
// skipped). Segments that share no stretch of line with another come out
// whole, as one piece with one cover. Pieces of one line meet only at their
// endpoints; pieces of different lines meet in at most one point. Every point
// of a non-degenerate input segment lies on exactly one piece (or on a shared
// endpoint of two), and each piece lists every segment containing it.
// O(n log n) plus, per line shared by m segments with e distinct endpoints,
// O(m + e * (active segments)).
inline OverlapFreeSegments overlap_free(
    const std::vector<std::pair<Point2<Rational>, Point2<Rational>>>& segments) {
  using overlap_free_detail::lex_less;
  using overlap_free_detail::Line;
  struct Item {
    Line line;
    Point2<Rational> a, b;  // a < b
    std::size_t segment;
    bool forward;
  };
  std::vector<Item> items;
  items.reserve(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const auto& [p, q] = segments[i];
    if (p == q) continue;
    const bool forward = lex_less(p, q);
    const Point2<Rational>& a = forward ? p : q;
    const Point2<Rational>& b = forward ? q : p;
    items.push_back({overlap_free_detail::line_of(a, b), a, b, i, forward});
  }
  std::vector<std::size_t> order(items.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    if (items[i].line == items[j].line) return lex_less(items[i].a, items[j].a);
    return items[i].line < items[j].line;
  });

  OverlapFreeSegments out;
  out.pieces.reserve(items.size());
  out.covers.reserve(items.size());
  // A piece covered by items by[0, n).
  const auto emit = [&](const Point2<Rational>& a, const Point2<Rational>& b, const std::size_t* by,
                        std::size_t n) {
    const std::size_t first = out.covers.size();
    for (std::size_t k = 0; k < n; ++k)
      out.covers.push_back({items[by[k]].segment, items[by[k]].forward});
    out.pieces.push_back({a, b, first, out.covers.size()});
  };

  std::vector<std::size_t> group, active;
  std::vector<Point2<Rational>> stops;
  for (std::size_t g = 0; g < order.size();) {
    // One line's segments, by left endpoint.
    group.clear();
    std::size_t e = g;
    while (e < order.size() && items[order[e]].line == items[order[g]].line)
      group.push_back(order[e++]);
    g = e;
    // Disjoint runs of overlapping segments: a segment whose left end is at or
    // beyond the run's right end starts a new run (touching is not overlap).
    for (std::size_t r = 0; r < group.size();) {
      std::size_t s = r + 1;
      Point2<Rational> right = items[group[r]].b;
      while (s < group.size() && lex_less(items[group[s]].a, right)) {
        if (lex_less(right, items[group[s]].b)) right = items[group[s]].b;
        ++s;
      }
      if (s == r + 1) {
        emit(items[group[r]].a, items[group[r]].b, &group[r], 1);
        r = s;
        continue;
      }
      // Elementary intervals between consecutive distinct endpoints of the
      // run; the run is connected, so every interval is covered.
      stops.clear();
      for (std::size_t k = r; k < s; ++k) {
        stops.push_back(items[group[k]].a);
        stops.push_back(items[group[k]].b);
      }
      std::sort(stops.begin(), stops.end(), lex_less);
      stops.erase(std::unique(stops.begin(), stops.end()), stops.end());
      std::size_t next = r;  // the next segment of the run to start
      active.clear();
      for (std::size_t t = 0; t + 1 < stops.size(); ++t) {
        const Point2<Rational>& lo = stops[t];
        std::erase_if(active, [&](std::size_t k) { return !lex_less(lo, items[k].b); });
        while (next < s && items[group[next]].a == lo) active.push_back(group[next++]);
        emit(lo, stops[t + 1], active.data(), active.size());
      }
      r = s;
    }
  }
  return out;
}

// The pieces as arrangement curves, make(piece, index) -> Curve each, for one
// aggregated CGAL::insert (each caller's curve carries its own data).
template <class Curve, class Make>
std::vector<Curve> piece_curves(const OverlapFreeSegments& s, Make&& make) {
  std::vector<Curve> curves;
  curves.reserve(s.pieces.size());
  for (std::size_t i = 0; i < s.pieces.size(); ++i) curves.push_back(make(s.pieces[i], i));
  return curves;
}

}  // namespace clipkit::oracle
