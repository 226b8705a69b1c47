// CGAL-backed reference Boolean operations and OGC validity. See
// boolean_oracle.hpp for the contract and the method.
#include "clipkit/oracle/boolean_oracle.hpp"

#define CGAL_NO_WARNINGS  // validity is reported through return values
// CGAL's arrangement handles downcast Arr_face to the arrangement's Face (a
// derived class that adds no members): formally UB, flagged by UBSan's vptr
// check, in CGAL's code and wherever a face handle is used. Exempt this
// translation unit's functions from that one check (see oracle/CMakeLists.txt
// too); the pop is at the end of the file.
#if defined(__clang__)
#pragma clang diagnostic push
#pragma clang diagnostic ignored "-Wignored-attributes"  // (for already-defined std functions)
#pragma clang attribute push(__attribute__((no_sanitize("vptr"))), apply_to = function)
#endif
#include <CGAL/Arr_curve_data_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Arrangement_2/Arr_default_planar_topology.h>
#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Boolean_set_operations_2/Gps_default_dcel.h>
#include <CGAL/Boolean_set_operations_2/Gps_on_surface_base_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Gps_segment_traits_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include "cgal_exact.hpp"
#include "magnitude.hpp"
#include "overlap_free.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cstddef>
#include <initializer_list>
#include <iterator>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace clipkit::oracle {
namespace {

using K = CGAL::Epeck;
using ET = CGAL::Epeck_ft;  // the exact number type behind K::FT (mpq_class or Gmpq)
using Pt = K::Point_2;
using SegTraits = CGAL::Arr_segment_traits_2<K>;
// Every curve is a piece of overlap_free (overlap_free.hpp: no two curves
// share more than a point) and carries the piece's index; its covering
// segments carry the tags, their operand (Boolean operations) or their ring
// (validity). Without overlaps, an edge's curve is a part of exactly one piece.
using Traits = CGAL::Arr_curve_data_traits_2<SegTraits, std::size_t>;
// Vertex, halfedge and face indices.
using Dcel = CGAL::Arr_extended_dcel<Traits, int, int, int>;
using Arr = CGAL::Arrangement_2<Traits, Dcel>;
using Curve = Traits::Curve_2;
using Pgn = CGAL::Polygon_2<K>;
using PSet = CGAL::Polygon_set_2<K>;
using RPoint = Point2<Rational>;

// ---------------------------------------------------------------------------
// Conversions and small exact helpers
// ---------------------------------------------------------------------------

using cgal::from_exact;
using cgal::to_exact;

Pt to_pt(const RPoint& p) {
  return Pt(K::FT(to_exact<ET>(p.x)), K::FT(to_exact<ET>(p.y)));
}

RPoint exact_point(const Pt& p) {
  return {from_exact(CGAL::exact(p.x())), from_exact(CGAL::exact(p.y()))};
}

// Twice the signed area of a closed vertex cycle.
Rational twice_area(const std::vector<RPoint>& r) {
  Rational s = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const RPoint& p = r[i];
    const RPoint& q = r[(i + 1) % r.size()];
    s += p.x * q.y - p.y * q.x;
  }
  return s;
}

bool lex_less(const RPoint& a, const RPoint& b) {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

// The input segments of the rings with their tags, made overlap-free.
class TaggedSegments {
 public:
  // The non-degenerate edges of r, tagged.
  void add_ring(const Ring<Rational>& r, int tag) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const std::size_t j = (i + 1) % r.size();
      if (r[i] == r[j]) continue;
      segments_.emplace_back(r[i], r[j]);
      tags_.push_back(tag);
    }
  }

  // Builds the arrangement of the pieces (one aggregated insertion).
  void insert_into(Arr& arr) {
    pieces_ = overlap_free(segments_);
    const auto curves = piece_curves<Curve>(pieces_, [](const OverlapFreePiece& p, std::size_t i) {
      return Curve(SegTraits::Curve_2(to_pt(p.a), to_pt(p.b)), i);
    });
    CGAL::insert(arr, curves.begin(), curves.end());
  }

  // The segments covering h's edge: visit(tag, along), along = +1 if the
  // segment runs along h in h's direction, -1 if against it.
  template <class Visit>
  void for_each_cover(Arr::Halfedge_const_handle h, Visit&& visit) const {
    const OverlapFreePiece& p = pieces_.pieces[h->curve().data()];
    const int piece_along = h->direction() == CGAL::ARR_LEFT_TO_RIGHT ? 1 : -1;
    for (std::size_t k = p.first; k < p.last; ++k) {
      const CoverEntry& c = pieces_.covers[k];
      visit(tags_[c.segment], c.forward ? piece_along : -piece_along);
    }
  }
  std::size_t cover_count(Arr::Halfedge_const_handle h) const {
    const OverlapFreePiece& p = pieces_.pieces[h->curve().data()];
    return p.last - p.first;
  }

 private:
  std::vector<std::pair<RPoint, RPoint>> segments_;
  std::vector<int> tags_;
  OverlapFreeSegments pieces_;
};

// Numbers the faces, halfedges and vertices of the arrangement (their data).
struct Index {
  std::vector<Arr::Face_handle> faces;
  std::vector<Arr::Halfedge_handle> halfedges;
  std::vector<Arr::Vertex_handle> vertices;
  int unbounded = -1;
};
Index index_arrangement(Arr& arr) {
  Index ix;
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    f->set_data(static_cast<int>(ix.faces.size()));
    ix.faces.push_back(f);
  }
  for (auto h = arr.halfedges_begin(); h != arr.halfedges_end(); ++h) {
    h->set_data(static_cast<int>(ix.halfedges.size()));
    ix.halfedges.push_back(h);
  }
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v) {
    v->set_data(static_cast<int>(ix.vertices.size()));
    ix.vertices.push_back(v);
  }
  ix.unbounded = arr.unbounded_face()->data();
  return ix;
}

// Calls visit(h) for every halfedge on a boundary of face f (outer CCB of a
// bounded face, every inner CCB); f lies to the left of each.
template <class Visit>
void for_each_ccb_halfedge(Arr::Face_handle f, Visit&& visit) {
  const auto walk = [&](Arr::Ccb_halfedge_circulator start) {
    auto c = start;
    do {
      visit(Arr::Halfedge_handle(c));
    } while (++c != start);
  };
  if (!f->is_unbounded()) walk(f->outer_ccb());
  for (auto ic = f->inner_ccbs_begin(); ic != f->inner_ccbs_end(); ++ic) walk(*ic);
}

// Splits a closed walk over vertex ids (0 .. pos.size() - 1) into simple
// cycles at repeated vertices: a stack of the walk's vertices; meeting a
// vertex already on it emits the cycle back to its earlier occurrence. `pos`
// is all -1 on entry and on return.
template <class Emit>
void split_at_repeated_vertices(const std::vector<int>& walk, std::vector<int>& pos, Emit&& emit) {
  if (walk.empty()) return;
  std::vector<int> stack;
  const auto step = [&](int v) {
    if (pos[v] < 0) {
      pos[v] = static_cast<int>(stack.size());
      stack.push_back(v);
      return;
    }
    const auto at = static_cast<std::size_t>(pos[v]);
    std::vector<int> cycle(stack.begin() + static_cast<std::ptrdiff_t>(at), stack.end());
    for (std::size_t k = at + 1; k < stack.size(); ++k) pos[stack[k]] = -1;
    stack.resize(at + 1);
    emit(cycle);
  };
  for (int v : walk) step(v);
  step(walk.front());
  pos[walk.front()] = -1;
}

// Simple cycles sorted into shells (counter-clockwise) and holes.
struct Rings {
  std::vector<Ring<Rational>> shells, holes;
  void add(Ring<Rational> r) {
    if (r.size() < 3) throw std::logic_error("boolean oracle: a boundary cycle of < 3 vertices");
    const int s = sgn(twice_area(r));
    if (s == 0) throw std::logic_error("boolean oracle: a boundary cycle of zero area");
    (s > 0 ? shells : holes).push_back(std::move(r));
  }
};

// ---------------------------------------------------------------------------
// The Boolean arrangement
// ---------------------------------------------------------------------------

struct BooleanArrangement {
  Arr arr;
  Index ix;
  std::vector<char> kept;  // per face

  BooleanArrangement(BooleanOp op, const std::vector<Ring<Rational>>& a,
                     const std::vector<Ring<Rational>>& b, FillRule fill_a, FillRule fill_b) {
    TaggedSegments segments;
    for (const auto& r : a) segments.add_ring(r, 0);
    for (const auto& r : b) segments.add_ring(r, 1);
    segments.insert_into(arr);
    ix = index_arrangement(arr);

    // Winding numbers by breadth-first search from the unbounded face. A
    // segment directed like halfedge h has h's face on its left: crossing
    // from h's face to its twin's lowers the segment's operand's winding
    // number by 1 (raises it for a segment in the opposite direction).
    const std::size_t n = ix.faces.size();
    std::vector<std::array<long, 2>> winding(n, {0, 0});
    std::vector<char> seen(n, 0);
    std::vector<int> queue{ix.unbounded};
    seen[ix.unbounded] = 1;
    for (std::size_t qi = 0; qi < queue.size(); ++qi) {
      const std::array<long, 2> wf = winding[queue[qi]];
      for_each_ccb_halfedge(ix.faces[queue[qi]], [&](Arr::Halfedge_handle h) {
        std::array<long, 2> wg = wf;
        segments.for_each_cover(h, [&](int operand, int along) { wg[operand] -= along; });
        const int g = h->twin()->face()->data();
        if (!seen[g]) {
          seen[g] = 1;
          winding[g] = wg;
          queue.push_back(g);
        } else if (winding[g] != wg) {
          throw std::logic_error("boolean oracle: inconsistent winding numbers");
        }
      });
    }
    if (queue.size() != n) throw std::logic_error("boolean oracle: face search missed faces");
    if (winding[ix.unbounded] != std::array<long, 2>{0, 0})
      throw std::logic_error("boolean oracle: the unbounded face winds");
    kept.resize(n);
    for (std::size_t f = 0; f < n; ++f)
      kept[f] = boolean_keeps(op, fills(fill_a, static_cast<int>(winding[f][0])),
                              fills(fill_b, static_cast<int>(winding[f][1])));
    if (kept[ix.unbounded]) throw std::logic_error("boolean oracle: the unbounded face is kept");
  }

  // Kept face on the left, unkept on the right.
  bool boundary(Arr::Halfedge_const_handle h) const {
    return kept[h->face()->data()] && !kept[h->twin()->face()->data()];
  }

  std::vector<RPoint> vertex_points() const {
    std::vector<RPoint> pts;
    pts.reserve(ix.vertices.size());
    for (const auto& v : ix.vertices) pts.push_back(exact_point(v->point()));
    return pts;
  }
};

struct UnionFind {
  std::vector<int> up;
  explicit UnionFind(std::size_t n) : up(n) { std::iota(up.begin(), up.end(), 0); }
  int find(int x) {
    while (up[x] != x) x = up[x] = up[up[x]];
    return x;
  }
  void join(int a, int b) { up[find(a)] = find(b); }
};

// ---------------------------------------------------------------------------
// CGAL polygon sets
// ---------------------------------------------------------------------------

// A valid ring (distinct vertices, simple) without its collinear vertices,
// counter-clockwise. One pass suffices: a vertex of a simple ring collinear
// with its neighbours lies between them on a straight run, and dropping
// vertices of a run leaves its ends' collinearity unchanged.
Pgn ccw_polygon(const Ring<Rational>& r) {
  std::vector<Pt> v;
  v.reserve(r.size());
  for (const auto& p : r) v.push_back(to_pt(p));
  std::vector<Pt> corners;
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i)
    if (!CGAL::collinear(v[(i + n - 1) % n], v[i], v[(i + 1) % n])) corners.push_back(v[i]);
  Pgn p(corners.begin(), corners.end());
  if (p.orientation() == CGAL::CLOCKWISE) p.reverse_orientation();
  return p;
}

// One valid polygon: its shell minus the union of its holes.
PSet member_set(const Polygon<Rational>& p) {
  PSet s(ccw_polygon(p.outer()));
  if (!p.holes().empty()) {
    std::vector<Pgn> holes;
    for (const auto& h : p.holes()) holes.push_back(ccw_polygon(h));
    PSet hs;
    hs.join(holes.begin(), holes.end());
    s.difference(hs);
  }
  return s;
}

// A valid multipolygon: its members joined pairwise, in a balanced tree.
PSet polygon_set(const MultiPolygon<Rational>& mp) {
  std::vector<PSet> parts;
  parts.reserve(mp.size());
  for (const auto& p : mp) parts.push_back(member_set(p));
  if (parts.empty()) return PSet();
  while (parts.size() > 1) {
    std::vector<PSet> next;
    for (std::size_t i = 0; i + 1 < parts.size(); i += 2) {
      next.push_back(std::move(parts[i]));
      next.back().join(parts[i + 1]);
    }
    if (parts.size() % 2 == 1) next.push_back(std::move(parts.back()));
    parts = std::move(next);
  }
  return std::move(parts.front());
}

// ---------------------------------------------------------------------------
// Validity helpers
// ---------------------------------------------------------------------------

// The defect of one ring on its own, or empty.
std::string ring_defect(const Ring<Rational>& r) {
  if (r.size() < 3) return "fewer than 3 vertices";
  std::vector<RPoint> sorted = r;
  std::sort(sorted.begin(), sorted.end(), lex_less);
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return "repeated vertex";
  bool collinear = true;
  for (std::size_t k = 2; k < r.size() && collinear; ++k)
    collinear = (r[1].x - r[0].x) * (r[k].y - r[0].y) == (r[1].y - r[0].y) * (r[k].x - r[0].x);
  if (collinear) return "zero area";
  std::vector<Pt> v;
  v.reserve(r.size());
  for (const auto& p : r) v.push_back(to_pt(p));
  if (!Pgn(v.begin(), v.end()).is_simple()) return "self-intersecting";
  return {};
}

struct RingRef {
  std::size_t poly, ring;  // ring 0: the shell; ring j + 1: hole j
};

std::string ring_name(const RingRef& r) {
  std::string s = "polygon " + std::to_string(r.poly);
  return r.ring == 0 ? s + " shell" : s + " hole " + std::to_string(r.ring - 1);
}

// "its shell" or "hole K", for the other ring of the same polygon.
std::string other_ring(std::size_t ring) {
  return ring == 0 ? "its shell" : "hole " + std::to_string(ring - 1);
}

// A defect between two rings (global ids i < j): the message for rings of
// the same polygon or of two polygons.
std::string pair_message(const std::vector<RingRef>& refs, int i, int j, const char* same,
                         const char* different) {
  const RingRef& a = refs[i];
  const RingRef& b = refs[j];
  if (a.poly == b.poly) return ring_name(b) + ": " + same + " " + other_ring(a.ring);
  return "polygons " + std::to_string(a.poly) + " and " + std::to_string(b.poly) + " " + different;
}

}  // namespace

// ---------------------------------------------------------------------------
// Reference Boolean operations
// ---------------------------------------------------------------------------

Rational reference_boolean_area(BooleanOp op, const std::vector<Ring<Rational>>& a,
                                const std::vector<Ring<Rational>>& b, FillRule fill_a,
                                FillRule fill_b) {
  if (const long s = detail::scale_shift({&a, &b}); s > 0) {  // magnitude.hpp
    Rational r =
        reference_boolean_area(op, detail::scaled(a, -s), detail::scaled(b, -s), fill_a, fill_b);
    detail::scale(r, 2 * s);
    return r;
  }
  const BooleanArrangement ba(op, a, b, fill_a, fill_b);
  const std::vector<RPoint> pts = ba.vertex_points();
  // The boundary halfedges bound the kept faces; the edges between two kept
  // faces would cancel.
  Rational twice = 0;
  for (const auto& h : ba.ix.halfedges) {
    if (!ba.boundary(h)) continue;
    const RPoint& p = pts[h->source()->data()];
    const RPoint& q = pts[h->target()->data()];
    twice += p.x * q.y - p.y * q.x;
  }
  return twice / 2;
}

MultiPolygon<Rational> reference_boolean(BooleanOp op, const std::vector<Ring<Rational>>& a,
                                         const std::vector<Ring<Rational>>& b, FillRule fill_a,
                                         FillRule fill_b) {
  if (const long s = detail::scale_shift({&a, &b}); s > 0)  // magnitude.hpp
    return detail::scaled(
        reference_boolean(op, detail::scaled(a, -s), detail::scaled(b, -s), fill_a, fill_b), s);
  const BooleanArrangement ba(op, a, b, fill_a, fill_b);
  const std::vector<RPoint> pts = ba.vertex_points();
  const std::size_t nh = ba.ix.halfedges.size();

  // Classes of kept faces adjacent across an edge: the result's polygons.
  UnionFind uf(ba.ix.faces.size());
  for (const auto& h : ba.ix.halfedges) {
    const int f = h->face()->data(), g = h->twin()->face()->data();
    if (ba.kept[f] && ba.kept[g]) uf.join(f, g);
  }

  // Trace every boundary cycle: from a boundary halfedge, the next one
  // leaves its target; rotate around the target through edges between two
  // kept faces (the cycle of the merged face, kept region on the left).
  std::map<int, Rings> classes;  // by class root, in order of the roots
  std::vector<char> visited(nh, 0);
  std::vector<int> pos(pts.size(), -1);
  for (const auto& h0 : ba.ix.halfedges) {
    if (visited[h0->data()] || !ba.boundary(h0)) continue;
    std::vector<int> walk;
    Arr::Halfedge_handle h = h0;
    do {
      visited[h->data()] = 1;
      walk.push_back(h->source()->data());
      Arr::Halfedge_handle c = h->next();
      for (std::size_t steps = 0; !ba.boundary(c); ++steps) {
        if (steps > nh) throw std::logic_error("boolean oracle: boundary trace does not close");
        c = c->twin()->next();
      }
      h = c;
      if (walk.size() > nh) throw std::logic_error("boolean oracle: boundary trace does not close");
    } while (h != h0);
    Rings& rings = classes[uf.find(h0->face()->data())];
    split_at_repeated_vertices(walk, pos, [&](const std::vector<int>& cycle) {
      Ring<Rational> ring;
      ring.reserve(cycle.size());
      for (int v : cycle) ring.push_back(pts[v]);
      rings.add(std::move(ring));
    });
  }

  MultiPolygon<Rational> out;
  for (auto& [root, rings] : classes) {
    if (rings.shells.size() != 1)
      throw std::logic_error("boolean oracle: a kept region without exactly one shell");
    out.emplace_back(std::move(rings.shells.front()), std::move(rings.holes));
  }
  return canonicalize<ExactKernel>(out);
}

// ---------------------------------------------------------------------------
// CGAL's Boolean set operations
// ---------------------------------------------------------------------------

std::optional<MultiPolygon<Rational>> cgal_boolean_set_operation(BooleanOp op,
                                                                 const MultiPolygon<Rational>& a,
                                                                 const MultiPolygon<Rational>& b) {
  if (!ogc_invalidity(a).empty() || !ogc_invalidity(b).empty()) return std::nullopt;
  if (const long s = std::max(detail::scale_shift(a), detail::scale_shift(b)); s > 0) {
    auto r = cgal_boolean_set_operation(op, detail::scaled(a, -s), detail::scaled(b, -s));
    if (r) *r = detail::scaled(*r, s);
    return r;
  }
  PSet sa = polygon_set(a);
  const PSet sb = polygon_set(b);
  switch (op) {
    case BooleanOp::intersection:
      sa.intersection(sb);
      break;
    case BooleanOp::union_:
      sa.join(sb);
      break;
    case BooleanOp::difference:
      sa.difference(sb);
      break;
    case BooleanOp::xor_: {
      // As (A minus B) joined with (B minus A): CGAL's symmetric_difference
      // occasionally fails its own debug-mode assertion (is_valid() after the
      // overlay: a precondition in the walk-along-line point location it
      // uses), depending on allocation addresses (once in ~6000 random
      // operations here; not reproducible with the same input in a fresh
      // process).
      PSet ba = sb;
      ba.difference(sa);
      sa.difference(sb);
      sa.join(ba);
      break;
    }
  }
  // The result's own arrangement: every contained face is one polygon (CGAL
  // removes the edges between two faces of the same containment). Its
  // polygons_with_holes() is not used: it may report faces touching at
  // vertices as one outer boundary with a hole touching it twice.
  const PSet::Arrangement_2& res = sa.arrangement();
  using RArr = PSet::Arrangement_2;
  std::unordered_map<const void*, int> vertex_id;
  std::vector<RPoint> pts;
  for (auto v = res.vertices_begin(); v != res.vertices_end(); ++v) {
    vertex_id.emplace(&*v, static_cast<int>(pts.size()));
    pts.push_back(exact_point(v->point()));
  }
  for (auto e = res.edges_begin(); e != res.edges_end(); ++e)
    if (e->face()->contained() == e->twin()->face()->contained())
      throw std::logic_error("boolean oracle: CGAL result has a redundant edge");
  std::vector<int> pos(pts.size(), -1);
  MultiPolygon<Rational> out;
  for (auto f = res.faces_begin(); f != res.faces_end(); ++f) {
    if (!f->contained()) continue;
    if (f->is_unbounded()) throw std::logic_error("boolean oracle: unbounded CGAL result");
    Rings rings;
    std::size_t outer_shells = 0;
    const auto ccb = [&](RArr::Ccb_halfedge_const_circulator start) {
      std::vector<int> walk;
      auto c = start;
      do {
        walk.push_back(vertex_id.at(&*c->source()));
      } while (++c != start);
      split_at_repeated_vertices(walk, pos, [&](const std::vector<int>& cycle) {
        Ring<Rational> ring;
        ring.reserve(cycle.size());
        for (int v : cycle) ring.push_back(pts[v]);
        rings.add(std::move(ring));
      });
    };
    ccb(f->outer_ccb());
    outer_shells = rings.shells.size();
    for (auto ic = f->inner_ccbs_begin(); ic != f->inner_ccbs_end(); ++ic) ccb(*ic);
    if (outer_shells != 1 || rings.shells.size() != 1)
      throw std::logic_error("boolean oracle: a CGAL face without exactly one shell");
    out.emplace_back(std::move(rings.shells.front()), std::move(rings.holes));
  }
  return canonicalize<ExactKernel>(out);
}

// ---------------------------------------------------------------------------
// OGC validity
// ---------------------------------------------------------------------------

std::string ogc_invalidity(const MultiPolygon<Rational>& mp) {
  if (const long s = detail::scale_shift(mp); s > 0)  // magnitude.hpp
    return ogc_invalidity(detail::scaled(mp, -s));
  // 1. Every ring on its own.
  std::vector<RingRef> refs;
  std::vector<int> shell_of(mp.size());
  std::vector<char> ccw;
  for (std::size_t p = 0; p < mp.size(); ++p) {
    shell_of[p] = static_cast<int>(refs.size());
    for (std::size_t j = 0; j <= mp[p].holes().size(); ++j) {
      const Ring<Rational>& r = mp[p].ring(j);
      const RingRef ref{p, j};
      if (const std::string d = ring_defect(r); !d.empty()) return ring_name(ref) + ": " + d;
      refs.push_back(ref);
      ccw.push_back(sgn(twice_area(r)) > 0);
    }
  }
  if (refs.empty()) return {};

  // One arrangement of every ring edge, each segment tagged with its ring.
  Arr arr;
  TaggedSegments segments;
  for (std::size_t i = 0; i < refs.size(); ++i)
    segments.add_ring(mp[refs[i].poly].ring(refs[i].ring), static_cast<int>(i));
  segments.insert_into(arr);
  const Index ix = index_arrangement(arr);

  // 2. Shared segments: an edge carried by two rings (a simple ring never
  // overlaps itself). The smallest pair of ring ids is reported.
  std::pair<int, int> shared{-1, -1};
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    if (segments.cover_count(e) < 2) continue;
    std::vector<int> ids;
    segments.for_each_cover(e, [&](int ring, int) { ids.push_back(ring); });
    std::sort(ids.begin(), ids.end());
    const std::pair<int, int> pr{ids[0], ids[1]};
    if (shared.first < 0 || pr < shared) shared = pr;
  }
  if (shared.first >= 0)
    return pair_message(refs, shared.first, shared.second, "shares an edge with", "share an edge");

  // 3. Crossings: at each vertex, each ring through it has exactly two of
  // the incident edges; rings r and s cross there iff exactly one of s's
  // edges lies strictly between r's two in the cyclic order.
  // (Each edge now has one covering segment.)
  const auto ring_of = [&](Arr::Halfedge_const_handle h) {
    int ring = -1;
    segments.for_each_cover(h, [&](int r, int) { ring = r; });
    return ring;
  };
  std::pair<int, int> crossing{-1, -1};
  for (const auto& v : ix.vertices) {
    std::vector<int> around;
    auto c = v->incident_halfedges();
    const auto start = c;
    do {
      around.push_back(ring_of(c));
    } while (++c != start);
    if (std::all_of(around.begin(), around.end(), [&](int r) { return r == around[0]; })) continue;
    std::vector<std::pair<int, std::array<int, 2>>> at;  // ring, its two positions
    for (std::size_t i = 0; i < around.size(); ++i) {
      auto it =
          std::find_if(at.begin(), at.end(), [&](const auto& e) { return e.first == around[i]; });
      if (it == at.end()) {
        at.push_back({around[i], {static_cast<int>(i), -1}});
      } else if (it->second[1] < 0) {
        it->second[1] = static_cast<int>(i);
      } else {
        throw std::logic_error("boolean oracle: a simple ring passes a vertex twice");
      }
    }
    for (const auto& e : at)
      if (e.second[1] < 0) throw std::logic_error("boolean oracle: a ring ends at a vertex");
    for (std::size_t i = 0; i < at.size(); ++i)
      for (std::size_t j = i + 1; j < at.size(); ++j) {
        const auto [r0, r1] = at[i].second;
        const auto [s0, s1] = at[j].second;
        const bool in0 = r0 < s0 && s0 < r1, in1 = r0 < s1 && s1 < r1;
        if (in0 == in1) continue;
        const std::pair<int, int> pr = std::minmax(at[i].first, at[j].first);
        if (crossing.first < 0 || pr < crossing) crossing = pr;
      }
  }
  if (crossing.first >= 0)
    return pair_message(refs, crossing.first, crossing.second, "crosses",
                        "overlap (boundaries cross)");

  // 4. Nesting. The rings now form a laminar family (pairwise nested or
  // with disjoint interiors, touching at points). Breadth-first search from
  // the unbounded face: inner[f] is the innermost ring containing face f
  // (-1: none), parent[r] the innermost ring containing ring r. Across an
  // edge of ring r, the face inside r has inner == r and the one outside has
  // inner == parent[r].
  constexpr int kUnset = -2;
  const std::size_t nf = ix.faces.size();
  std::vector<int> inner(nf, kUnset), parent(refs.size(), kUnset);
  std::vector<int> queue{ix.unbounded};
  inner[ix.unbounded] = -1;
  const auto inconsistent = [] {
    throw std::logic_error("boolean oracle: inconsistent ring nesting");
  };
  for (std::size_t qi = 0; qi < queue.size(); ++qi) {
    const int f = queue[qi];
    for_each_ccb_halfedge(ix.faces[f], [&](Arr::Halfedge_handle h) {
      int r = -1, along = 0;
      segments.for_each_cover(h, [&](int ring, int a) { r = ring, along = a; });
      // f lies on the left of h: inside r iff r runs along h and is
      // counter-clockwise, or against h and clockwise.
      const bool f_inside = (along > 0) == (ccw[r] != 0);
      int want = r;
      if (f_inside) {
        if (inner[f] != r || parent[r] == kUnset) inconsistent();
        want = parent[r];
      } else if (parent[r] == kUnset) {
        parent[r] = inner[f];
      } else if (parent[r] != inner[f]) {
        inconsistent();
      }
      const int g = h->twin()->face()->data();
      if (inner[g] == kUnset) {
        inner[g] = want;
        queue.push_back(g);
      } else if (inner[g] != want) {
        inconsistent();
      }
    });
  }
  if (queue.size() != nf) throw std::logic_error("boolean oracle: face search missed faces");
  for (int p : parent)
    if (p == kUnset) inconsistent();

  // A hole's parent must be its own shell; a shell's parent none or a hole.
  for (std::size_t p = 0; p < mp.size(); ++p) {
    const int shell = shell_of[p];
    for (std::size_t j = 1; j <= mp[p].holes().size(); ++j) {
      const int hole = shell + static_cast<int>(j);
      const int q = parent[hole];
      if (q == shell) continue;
      int x = q;
      while (x >= 0 && refs[x].poly != p) x = parent[x];
      const std::string name = ring_name(refs[hole]);
      if (x < 0) return name + ": not inside its shell";
      if (refs[x].ring > 0) return name + ": inside hole " + std::to_string(refs[x].ring - 1);
      return name + ": inside polygon " + std::to_string(refs[q].poly);
    }
    const int q = parent[shell];
    if (q >= 0 && refs[q].ring == 0) {
      const auto [p0, p1] = std::minmax(p, refs[q].poly);
      return "polygons " + std::to_string(p0) + " and " + std::to_string(p1) + " overlap";
    }
  }

  // 5. Connected interiors: the interior of polygon p is the union of the
  // open faces whose innermost ring is p's shell (no edge has such a face on
  // both sides: every edge is a ring edge), so it must be one face.
  std::vector<int> faces_in(refs.size(), 0);
  for (int r : inner)
    if (r >= 0) ++faces_in[r];
  for (std::size_t p = 0; p < mp.size(); ++p)
    if (faces_in[shell_of[p]] > 1)
      return "polygon " + std::to_string(p) + ": interior is disconnected";
  return {};
}

}  // namespace clipkit::oracle

#if defined(__clang__)
#pragma clang attribute pop
#pragma clang diagnostic pop
#endif
