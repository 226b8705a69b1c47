// Exact reference answers for tessellation (tess/triangulate.hpp), computed
// with CGAL on exact numbers by an algorithm that shares nothing with a
// monotone sweep:
//
//   1. every ring edge (zero-length edges dropped) becomes a constraint of one
//      CGAL Constrained_triangulation_plus_2 over a constrained Delaunay
//      triangulation with Exact_intersections_tag, on the lazy exact kernel
//      (Epeck): crossing and overlapping constraints are split at their exact
//      intersection points, each computed from the two *input* segments
//      (the "plus" hierarchy), so no construction is built on another;
//   2. each finite face gets the winding number of its centroid, counted
//      directly from the input rings (every input edge crossing the
//      horizontal ray to the right of the centroid, +1 upwards, -1
//      downwards, half-open in y, sides decided by the exact orientation;
//      edges are bucketed by y so that a query reads only the edges whose
//      y-span can contain it). The centroid lies in the open face, and no
//      input edge meets an open face, so the count is always defined and
//      never depends on the triangulation's own labels;
//   3. a face is filled iff fills(rule, winding); the result is the number of
//      filled faces, their exact total area and the boundary: every
//      triangulation edge with a filled face on one side and an unfilled one
//      (or the outside) on the other.
// Internal consistency (thrown as std::logic_error, an oracle bug): across an
// edge that is not constrained the winding number must not change.
//
// Rings are open vertex lists (closing edge implied) in any orientation, as
// clipkit::tess::triangulate takes them: self-intersecting, overlapping,
// repeated vertices, collinear runs, zero area, fewer than 3 vertices. The
// winding number is the sum over rings, counter-clockwise +1, rings as given.
// Non-template and CGAL-free in its interface: exact rationals in and out.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "clipkit/core/fill_rule.hpp"
#include "clipkit/core/geometry.hpp"
#include "clipkit/core/polygon.hpp"
#include "clipkit/core/rational.hpp"

namespace clipkit::oracle {

struct TessReference {
  // Filled faces of the constrained triangulation. Its vertices are the
  // input vertices and the crossings of the input edges; for one simple
  // shell with h simple disjoint holes inside it (n distinct vertices) that
  // is n + 2h - 2 (as any triangulation without Steiner points).
  std::size_t triangles = 0;
  Rational area;  // exact area of the region
  // The region's boundary as segments (triangulation edges, each once, in
  // no particular order and direction): what separates a filled face from
  // an unfilled one. Edges between two filled faces (winding 1 beside 2
  // under non-zero) and edges whose input segments cancel are not in it.
  std::vector<std::array<Point2<Rational>, 2>> boundary;
};

TessReference reference_tessellation(const std::vector<Ring<Rational>>& rings, FillRule rule);

}  // namespace clipkit::oracle
