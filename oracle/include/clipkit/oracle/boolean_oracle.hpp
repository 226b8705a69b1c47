// Exact reference answers for the Boolean operations (clip/boolean.hpp) and an
// independent OGC validity checker, computed with CGAL on exact numbers (the
// lazy exact kernel, Epeck) by algorithms that share nothing with clipkit's
// own sweep:
//
//   reference_boolean     1. every edge of every ring of both operands
//                            (zero-length edges dropped), cut apart where
//                            collinear edges overlap, goes into one CGAL
//                            arrangement (segment traits; each piece knows
//                            the tagged edges covering it);
//                         2. two winding numbers (wa, wb) are propagated by
//                            breadth-first search from the unbounded face
//                            (0, 0) across every edge, by the number of A-
//                            and B-segments lying on that edge and their
//                            directions (crossing from the left of a segment
//                            to its right lowers its operand's number by 1);
//                         3. a face is kept iff
//                            boolean_keeps(op, fills(fill_a, wa),
//                                               fills(fill_b, wb));
//                         4. kept faces adjacent across an edge are joined
//                            (union-find): each class is one polygon. Its
//                            boundary is traced along the arrangement's
//                            halfedges (kept face on the left, unkept on the
//                            right; at a vertex, rotate through the edges
//                            between two kept faces to the next boundary
//                            halfedge): these are the CCBs of the class's
//                            merged face. A cycle passing a vertex more than
//                            once is split there into simple cycles (a stack
//                            of vertices: on meeting a vertex already on it,
//                            the cycle back to its earlier occurrence is
//                            emitted). Counter-clockwise cycles are shells
//                            (exactly one per class), clockwise ones its
//                            holes; then clipkit::canonicalize<ExactKernel>.
//   reference_boolean_area  steps 1-3, and the exact area of the kept faces.
//   cgal_boolean_set_operation  CGAL Boolean_set_operations_2
//                         (Polygon_set_2 over Epeck) on two OGC-valid
//                         multipolygons: each member is built as its shell
//                         minus the union of its holes (simple polygons
//                         only: CGAL never sees touching holes in its
//                         input), the members joined, the operation run
//                         (xor as A minus B joined with B minus A: CGAL's
//                         symmetric_difference rarely fails its own debug
//                         assertion, see the .cpp);
//                         then every contained face of the result's own
//                         arrangement (CGAL keeps no edge between two faces
//                         of the same containment) is one polygon: its
//                         outer and inner CCBs, split at repeated vertices
//                         as above, canonicalized. (CGAL's
//                         polygons_with_holes() is not used: it reports
//                         faces touching at vertices as one outer boundary
//                         with a hole touching it twice.)
//   ogc_invalidity        per ring: at least 3 vertices, no repeated vertex
//                         (consecutive or not), not all collinear (zero
//                         area), simple (CGAL Polygon_2::is_simple). Then one
//                         arrangement of every ring edge of every polygon
//                         (curves tagged with their ring): an arrangement
//                         edge carried by two rings is a shared segment; at
//                         every vertex the rings through it, in the cyclic
//                         order of the incident edges, cross iff their edges
//                         alternate there; otherwise the rings form a
//                         laminar family (touching at points), and a
//                         breadth-first search over faces labels each face
//                         with its innermost enclosing ring and each ring
//                         with its parent ring. Valid nesting: a hole's
//                         parent is its own shell; a shell's parent is none
//                         or a hole (an island). The interior of polygon p
//                         is the union of the open faces whose innermost
//                         ring is p's shell (every arrangement edge is a ring
//                         edge, with different innermost rings on its two
//                         sides), so it is connected iff there is exactly
//                         one such face.
// Internal consistency (thrown as std::logic_error, an oracle bug): the
// winding numbers / innermost rings must agree across every edge, the
// unbounded face is never kept, every class has exactly one shell.
//
// Rings are open vertex lists (closing edge implied), in any orientation:
// self-intersecting, overlapping, with collinear or shared edges, repeated
// points and spikes (reference_boolean takes anything; the winding number of
// a point is the sum over an operand's rings, counter-clockwise +1, rings as
// given). Non-template and CGAL-free in its interface: exact rationals in and
// out.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "clipkit/clip/boolean.hpp"
#include "clipkit/core/fill_rule.hpp"
#include "clipkit/core/geometry.hpp"
#include "clipkit/core/polygon.hpp"
#include "clipkit/core/rational.hpp"

namespace clipkit::oracle {

// The region op(A, B), A the points whose winding number over `a` fill_a
// accepts, B likewise, as OGC-valid polygons in canonical form (the form
// boolean.hpp's OUTPUT describes). Regularized: no parts of zero area.
MultiPolygon<Rational> reference_boolean(BooleanOp op, const std::vector<Ring<Rational>>& a,
                                         const std::vector<Ring<Rational>>& b, FillRule fill_a,
                                         FillRule fill_b);

// The exact area of reference_boolean's region (the same arrangement, no
// rings built).
Rational reference_boolean_area(BooleanOp op, const std::vector<Ring<Rational>>& a,
                                const std::vector<Ring<Rational>>& b, FillRule fill_a,
                                FillRule fill_b);

// CGAL's own Boolean set operation on two OGC-valid multipolygons (rings in
// any orientation; collinear vertices allowed), in the same canonical OGC
// form; nullopt when an operand is not valid (ogc_invalidity non-empty).
std::optional<MultiPolygon<Rational>> cgal_boolean_set_operation(BooleanOp op,
                                                                 const MultiPolygon<Rational>& a,
                                                                 const MultiPolygon<Rational>& b);

// Empty if `mp` is valid in the OGC sense (rings in any orientation,
// collinear vertices allowed), else the first defect found, naming the
// polygon and ring ("polygon 1 hole 0: not inside its shell"). Checked in
// this order, each over all polygons:
//   "polygon P shell|hole J: fewer than 3 vertices" / "repeated vertex" /
//     "zero area" (all vertices collinear) / "self-intersecting";
//   "polygon P hole J: shares an edge with its shell|hole K",
//     "polygons P and Q share an edge";
//   "polygon P hole J: crosses its shell|hole K",
//     "polygons P and Q overlap (boundaries cross)";
//   "polygon P hole J: not inside its shell" / "inside hole K" /
//     "inside polygon Q", "polygons P and Q overlap" (a shell inside
//     another polygon's region);
//   "polygon P: interior is disconnected".
// Touching at finitely many points is allowed everywhere (a hole touching
// its shell or another hole at one point, polygons touching at points, an
// island touching its hole).
std::string ogc_invalidity(const MultiPolygon<Rational>& mp);

}  // namespace clipkit::oracle
