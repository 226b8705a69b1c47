// Exact reference answers for polygon clipping (and the seed of the boolean-
// operations oracle), computed with CGAL on exact rationals by algorithms
// independent of clipkit's own:
//
//   intersect_convex      CGAL Boolean_set_operations_2 (regularized
//                         intersection of a valid polygon with holes and a
//                         convex polygon), each member of the subject on its
//                         own, the pieces converted back and canonicalized
//                         (clipkit::canonicalize<ExactKernel>);
//   is_valid_polygon_set  strict validity of every member (CGAL Polygon_2
//                         simplicity of every ring, exact segment
//                         intersection tests between rings, bounded-side
//                         tests for containment), plus pairwise empty
//                         regularized intersection of the members;
//   region_areas          an arrangement of every ring edge (and the
//                         window's edges; overlaps cut apart first): the winding number of
//                         each face is propagated from the unbounded face
//                         across every edge, by the number of input segments
//                         lying on that edge and their directions; bounded
//                         face areas are summed exactly. Works for ANY rings:
//                         self-intersecting, overlapping, collinear,
//                         repeated vertices, zero-area rings.
//
// Rings are open vertex lists (the closing edge is implied; a repeated
// closing vertex is harmless), in either orientation. Non-template and
// CGAL-free in its interface: exact rationals in and out.
#pragma once

#include <vector>

#include "clipkit/core/geometry.hpp"
#include "clipkit/core/polygon.hpp"
#include "clipkit/core/rational.hpp"

namespace clipkit::oracle {

// Each member of `valid_subject` intersected with the closed convex window
// (its vertices in either orientation; repeated and collinear vertices
// allowed; nonzero area), as canonical pieces (core/polygon.hpp) of all
// members together, in canonical order. Members are not merged with each
// other (as clip() of a multipolygon). Zero-area rings and consecutive
// repeated vertices are dropped before CGAL sees the rings; the remaining
// rings are oriented as CGAL requires.
// Precondition: is_valid_polygon(member) for every member (throws
// std::invalid_argument otherwise, rather than letting CGAL misbehave).
MultiPolygon<Rational> intersect_convex(const MultiPolygon<Rational>& valid_subject,
                                        const std::vector<Point2<Rational>>& convex_window);
MultiPolygon<Rational> intersect_convex(const MultiPolygon<Rational>& valid_subject,
                                        const Box2<Rational>& window);

// Strict validity of one polygon with holes, after dropping consecutive
// repeated vertices (either orientation): every ring is simple with nonzero
// area; the ring boundaries are pairwise disjoint (a hole touching the outer
// ring or another hole, even at one point, makes the polygon invalid: CGAL's
// relaxed validity accepts holes touching at a vertex and its intersection
// is then wrong); holes lie inside the outer ring and not inside each other.
bool is_valid_polygon(const Polygon<Rational>& p);

// Every member valid, and the interiors of the members pairwise disjoint (they
// may touch along edges and at vertices).
bool is_valid_polygon_set(const MultiPolygon<Rational>& mp);

// Areas of the regions the rings bound, optionally restricted to the closed
// convex window (nullptr: the whole plane). The winding number of a point is
// the sum over rings of the ring's winding number around it.
struct RegionAreas {
  Rational even_odd;  // area of {odd winding number}
  Rational nonzero;   // area of {winding number != 0}
  Rational winding;   // integral of the winding number (= sum of signed ring areas
                      // when there is no window)
};
RegionAreas region_areas(const std::vector<Ring<Rational>>& rings,
                         const std::vector<Point2<Rational>>* convex_window = nullptr);

// Convenience wrappers of region_areas.
Rational even_odd_area(const std::vector<Ring<Rational>>& rings);
Rational even_odd_area_in_window(const std::vector<Ring<Rational>>& rings,
                                 const std::vector<Point2<Rational>>& convex_window);
Rational nonzero_area(const std::vector<Ring<Rational>>& rings);
Rational nonzero_area_in_window(const std::vector<Ring<Rational>>& rings,
                                const std::vector<Point2<Rational>>& convex_window);
// Integral of the winding number over the window: for one ring, what the
// signed area of the ring clipped by the window (Sutherland-Hodgman, exact)
// must be, whatever the ring.
Rational winding_integral_in_window(const std::vector<Ring<Rational>>& rings,
                                    const std::vector<Point2<Rational>>& convex_window);

// The box as a counter-clockwise ring.
std::vector<Point2<Rational>> box_ring(const Box2<Rational>& b);

// All rings of a multipolygon (outer rings and holes), in order.
std::vector<Ring<Rational>> rings_of(const MultiPolygon<Rational>& mp);

}  // namespace clipkit::oracle
