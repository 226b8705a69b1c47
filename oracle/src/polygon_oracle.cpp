// CGAL-backed reference polygon clipping and region areas. See
// polygon_oracle.hpp for the contract.
#include "clipkit/oracle/polygon_oracle.hpp"

#define CGAL_NO_WARNINGS  // validity checks report through their return value
// CGAL's arrangement handles downcast Arr_face to the arrangement's Face (a
// derived class that adds no members): formally UB, flagged by UBSan's vptr
// check under the fuzz preset, in CGAL's code and wherever a face handle is
// used. Exempt this translation unit's functions from that one check (every
// other sanitizer check stays on); the pop is at the end of the file.
#if defined(__clang__)
#pragma clang diagnostic push
#pragma clang diagnostic ignored "-Wignored-attributes"  // (for already-defined std functions)
#pragma clang attribute push(__attribute__((no_sanitize("vptr"))), apply_to = function)
#endif
#include <CGAL/Arr_curve_data_traits_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Simple_cartesian.h>

#include "cgal_exact.hpp"
#include "overlap_free.hpp"

#include <iterator>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace clipkit::oracle {
namespace {

using cgal::EK;
using cgal::P2;
using cgal::Q;
using Pgn = CGAL::Polygon_2<EK>;
using Pwh = CGAL::Polygon_with_holes_2<EK>;
using SegTraits = CGAL::Arr_segment_traits_2<EK>;
// Each curve is a piece of overlap_free (no two share more than a point:
// overlap_free.hpp says why) and carries the piece's index.
using ArrTraits = CGAL::Arr_curve_data_traits_2<SegTraits, std::size_t>;
using Arr = CGAL::Arrangement_2<ArrTraits>;
using Curve = ArrTraits::Curve_2;

using cgal::from_p;
using cgal::from_q;
using cgal::to_p;
using cgal::to_q;

// The ring without consecutive repeated vertices (cyclically).
std::vector<P2> distinct_vertices(const Ring<Rational>& r) {
  std::vector<P2> v;
  v.reserve(r.size());
  for (const auto& p : r) {
    const P2 q = to_p(p);
    if (v.empty() || v.back() != q) v.push_back(q);
  }
  while (v.size() > 1 && v.front() == v.back()) v.pop_back();
  return v;
}

// The ring as a CGAL polygon with the wanted orientation (+1 ccw, -1 cw);
// nullopt-like empty polygon when it has zero area.
Pgn oriented(const Ring<Rational>& r, int want) {
  const std::vector<P2> v = distinct_vertices(r);
  if (v.size() < 3) return Pgn();
  Pgn p(v.begin(), v.end());
  const Q a = p.area();
  if (a == 0) return Pgn();
  if ((a > 0) != (want > 0)) p.reverse_orientation();
  return p;
}

// The CGAL polygon with holes of a clipkit polygon; zero-area rings dropped.
// `ok` is false when the outer ring has zero area or a ring is not simple.
Pwh to_pwh(const Polygon<Rational>& p, bool* ok) {
  *ok = true;
  Pgn outer = oriented(p.outer(), +1);
  if (outer.is_empty() || !outer.is_simple()) {
    *ok = false;
    return Pwh();
  }
  std::vector<Pgn> holes;
  for (const auto& h : p.holes()) {
    Pgn q = oriented(h, -1);
    if (q.is_empty()) continue;
    if (!q.is_simple()) *ok = false;
    holes.push_back(std::move(q));
  }
  return Pwh(outer, holes.begin(), holes.end());
}

Ring<Rational> from_pgn(const Pgn& p) {
  Ring<Rational> r;
  r.reserve(p.size());
  for (auto it = p.vertices_begin(); it != p.vertices_end(); ++it) r.push_back(from_p(*it));
  return r;
}

Pgn window_polygon(const std::vector<Point2<Rational>>& w) {
  Pgn p = oriented(w, +1);
  if (p.is_empty()) throw std::invalid_argument("oracle: convex window has zero area");
  if (!p.is_convex()) throw std::invalid_argument("oracle: window is not convex");
  return p;
}

}  // namespace

std::vector<Point2<Rational>> box_ring(const Box2<Rational>& b) {
  return {{b.xmin, b.ymin}, {b.xmax, b.ymin}, {b.xmax, b.ymax}, {b.xmin, b.ymax}};
}

std::vector<Ring<Rational>> rings_of(const MultiPolygon<Rational>& mp) {
  std::vector<Ring<Rational>> out;
  for (const auto& p : mp)
    for (std::size_t i = 0; i < p.num_rings(); ++i) out.push_back(p.ring(i));
  return out;
}

// ---------------------------------------------------------------------------
// Boolean set operations
// ---------------------------------------------------------------------------

MultiPolygon<Rational> intersect_convex(const MultiPolygon<Rational>& subject,
                                        const std::vector<Point2<Rational>>& convex_window) {
  const Pgn window = window_polygon(convex_window);
  MultiPolygon<Rational> pieces;
  for (const auto& member : subject) {
    if (!is_valid_polygon(member))
      throw std::invalid_argument("oracle: intersect_convex needs a valid polygon set");
    bool ok = false;
    const Pwh pwh = to_pwh(member, &ok);
    std::vector<Pwh> out;
    CGAL::intersection(pwh, window, std::back_inserter(out));
    for (const Pwh& r : out) {
      if (r.is_unbounded()) throw std::logic_error("oracle: unbounded intersection");
      std::vector<Ring<Rational>> holes;
      for (auto h = r.holes_begin(); h != r.holes_end(); ++h) holes.push_back(from_pgn(*h));
      pieces.emplace_back(from_pgn(r.outer_boundary()), std::move(holes));
    }
  }
  return canonicalize<ExactKernel>(pieces);
}

MultiPolygon<Rational> intersect_convex(const MultiPolygon<Rational>& subject,
                                        const Box2<Rational>& window) {
  return intersect_convex(subject, box_ring(window));
}

bool is_valid_polygon(const Polygon<Rational>& p) {
  // Strict validity: simple rings of nonzero area whose boundaries are
  // pairwise disjoint (no touching at all), holes inside the outer ring and
  // not inside each other. (CGAL's own, relaxed, validity accepts holes that
  // touch each other at a vertex, and its intersection is then wrong.)
  if (p.empty()) return false;
  std::vector<Pgn> rings;
  for (std::size_t i = 0; i < p.num_rings(); ++i) {
    const std::vector<P2> v = distinct_vertices(p.ring(i));
    if (v.size() < 3) return false;
    Pgn g(v.begin(), v.end());
    if (g.area() == 0 || !g.is_simple()) return false;
    rings.push_back(std::move(g));
  }
  for (std::size_t i = 0; i < rings.size(); ++i)
    for (std::size_t j = i + 1; j < rings.size(); ++j)
      for (auto e = rings[i].edges_begin(); e != rings[i].edges_end(); ++e)
        for (auto f = rings[j].edges_begin(); f != rings[j].edges_end(); ++f)
          if (CGAL::do_intersect(*e, *f)) return false;
  for (std::size_t i = 1; i < rings.size(); ++i) {
    if (rings[0].bounded_side(rings[i][0]) != CGAL::ON_BOUNDED_SIDE) return false;
    for (std::size_t j = 1; j < rings.size(); ++j)
      if (j != i && rings[j].bounded_side(rings[i][0]) != CGAL::ON_UNBOUNDED_SIDE) return false;
  }
  return true;
}

bool is_valid_polygon_set(const MultiPolygon<Rational>& mp) {
  std::vector<Pwh> members;
  for (const auto& p : mp) {
    if (!is_valid_polygon(p)) return false;
    bool ok = false;
    members.push_back(to_pwh(p, &ok));
  }
  for (std::size_t i = 0; i < members.size(); ++i)
    for (std::size_t j = i + 1; j < members.size(); ++j) {
      std::vector<Pwh> out;
      CGAL::intersection(members[i], members[j], std::back_inserter(out));
      if (!out.empty()) return false;  // regularized: touching members give nothing
    }
  return true;
}

// ---------------------------------------------------------------------------
// Arrangement-based region areas
// ---------------------------------------------------------------------------

RegionAreas region_areas(const std::vector<Ring<Rational>>& rings,
                         const std::vector<Point2<Rational>>* convex_window) {
  // The window's edges and the rings' edges, made overlap-free; a piece's
  // covers say which of them it carries.
  std::vector<std::pair<Point2<Rational>, Point2<Rational>>> segments;
  std::size_t window_edges = 0;
  if (convex_window) {
    const Pgn w = window_polygon(*convex_window);
    for (auto e = w.edges_begin(); e != w.edges_end(); ++e)
      segments.emplace_back(from_p(e->source()), from_p(e->target()));
    window_edges = segments.size();
  }
  // (overlap_free skips the zero-length edges of repeated vertices.)
  for (const auto& r : rings)
    for (std::size_t i = 0; i < r.size(); ++i) segments.emplace_back(r[i], r[(i + 1) % r.size()]);
  const OverlapFreeSegments pieces = overlap_free(segments);
  Arr arr;
  const auto curves = piece_curves<Curve>(pieces, [](const OverlapFreePiece& p, std::size_t i) {
    return Curve(SegTraits::Curve_2(to_p(p.a), to_p(p.b)), i);
  });
  CGAL::insert(arr, curves.begin(), curves.end());

  // Winding numbers (rings, window) by breadth-first search from the
  // unbounded face. Faces lie to the left of their halfedges, so a segment
  // directed like halfedge h has h's face on its left: crossing from h's face
  // to its twin's face lowers the winding number by 1 for such a segment and
  // raises it by 1 for a segment in the opposite direction.
  struct Winding {
    long ring, window;
  };
  std::unordered_map<const void*, Winding> winding;
  std::vector<Arr::Face_const_handle> queue{arr.unbounded_face()};
  winding[&*arr.unbounded_face()] = {0, 0};
  RegionAreas out{Rational(0), Rational(0), Rational(0)};
  for (std::size_t qi = 0; qi < queue.size(); ++qi) {
    const Arr::Face_const_handle f = queue[qi];
    const Winding wf = winding.at(&*f);
    Q twice_area = 0;
    auto visit_ccb = [&](Arr::Ccb_halfedge_const_circulator start) {
      auto c = start;
      do {
        const Arr::Halfedge_const_handle h = c;
        const P2& s = h->source()->point();
        const P2& t = h->target()->point();
        twice_area += s.x() * t.y() - s.y() * t.x();
        // Pieces run left to right; a covering segment runs along h iff it
        // runs the piece's way and h runs left to right, or neither.
        const OverlapFreePiece& piece = pieces.pieces[h->curve().data()];
        const bool h_right = h->direction() == CGAL::ARR_LEFT_TO_RIGHT;
        Winding delta{0, 0};
        for (std::size_t k = piece.first; k < piece.last; ++k) {
          const CoverEntry& cover = pieces.covers[k];
          const long sgn = cover.forward == h_right ? 1 : -1;
          (cover.segment < window_edges ? delta.window : delta.ring) += sgn;
        }
        const Winding wg{wf.ring - delta.ring, wf.window - delta.window};
        const Arr::Face_const_handle g = h->twin()->face();
        const auto [it, inserted] = winding.emplace(&*g, wg);
        if (inserted) {
          queue.push_back(g);
        } else if (it->second.ring != wg.ring || it->second.window != wg.window) {
          throw std::logic_error("oracle: inconsistent winding numbers in the arrangement");
        }
      } while (++c != start);
    };
    if (!f->is_unbounded()) visit_ccb(f->outer_ccb());
    for (auto ic = f->inner_ccbs_begin(); ic != f->inner_ccbs_end(); ++ic) visit_ccb(*ic);
    if (f->is_unbounded()) {
      if (wf.ring != 0 || wf.window != 0) throw std::logic_error("oracle: unbounded face winds");
      continue;
    }
    if (wf.window < -1 || wf.window > 1) throw std::logic_error("oracle: window winds twice");
    if (convex_window && wf.window == 0) continue;
    const Rational a = from_q(twice_area);
    if (wf.ring % 2 != 0) out.even_odd += a;
    if (wf.ring != 0) out.nonzero += a;
    out.winding += Rational(wf.ring) * a;
  }
  if (winding.size() != arr.number_of_faces())
    throw std::logic_error("oracle: face search missed faces");
  out.even_odd /= 2;
  out.nonzero /= 2;
  out.winding /= 2;
  return out;
}

Rational even_odd_area(const std::vector<Ring<Rational>>& rings) {
  return region_areas(rings).even_odd;
}
Rational even_odd_area_in_window(const std::vector<Ring<Rational>>& rings,
                                 const std::vector<Point2<Rational>>& convex_window) {
  return region_areas(rings, &convex_window).even_odd;
}
Rational nonzero_area(const std::vector<Ring<Rational>>& rings) {
  return region_areas(rings).nonzero;
}
Rational nonzero_area_in_window(const std::vector<Ring<Rational>>& rings,
                                const std::vector<Point2<Rational>>& convex_window) {
  return region_areas(rings, &convex_window).nonzero;
}
Rational winding_integral_in_window(const std::vector<Ring<Rational>>& rings,
                                    const std::vector<Point2<Rational>>& convex_window) {
  return region_areas(rings, &convex_window).winding;
}

}  // namespace clipkit::oracle

#if defined(__clang__)
#pragma clang attribute pop
#pragma clang diagnostic pop
#endif
