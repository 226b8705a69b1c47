// Exact reference answers for polygon scan conversion (raster/fill.hpp),
// computed with CGAL on exact rationals by an algorithm that shares nothing
// with a scanline edge walk:
//
//   1. every ring edge (zero-length edges dropped), cut apart where collinear
//      edges overlap, goes into one CGAL arrangement, which splits crossing
//      edges into the faces, edges and vertices of a planar subdivision;
//   2. each face gets its winding number by a breadth-first search from the
//      unbounded face (winding 0): crossing an arrangement edge changes the
//      winding number by the signed count of input segments lying on it;
//   3. each sample is located in the subdivision with CGAL point location
//      (a batched sweep for a whole framebuffer, a walk along a vertical
//      line for one sample), and the feature it lands on is turned into the
//      face that the perturbed sample s' (TieRule, fill.hpp) lies in:
//        face    that face;
//        edge    the face on the side the direction d = (1, +eps) or
//                (1, -eps) points to;
//        vertex  the face of the angular wedge, between two consecutive
//                edges around the vertex, that contains d.
//      Only exact predicates (coordinate comparisons, orientation) are used.
//
// Rings are open vertex lists in any orientation; they may self-intersect,
// overlap each other, repeat vertices, be collinear or have zero area, and be
// empty or have fewer than 3 vertices (such rings wind 0 everywhere). The
// winding number is the sum over rings, a counter-clockwise ring +1 inside.
// Non-template and CGAL-free in its interface: exact rationals in.
#pragma once

#include <vector>

#include "clipkit/core/geometry.hpp"
#include "clipkit/core/polygon.hpp"
#include "clipkit/core/rational.hpp"
#include "clipkit/raster/fill.hpp"

namespace clipkit::oracle {

// Winding number of s' = sample + (eps, eps^2) (TieRule::bottom_left) or
// sample + (eps, -eps^2) (TieRule::top_left), eps > 0 infinitesimal, around
// the rings. s' is never on an edge, so the answer is always defined.
int perturbed_winding(const std::vector<Ring<Rational>>& rings, const Point2<Rational>& sample,
                      raster::TieRule tie);

// perturbed_winding at every pixel centre (i + 1/2, j + 1/2) of a width x
// height framebuffer, entry j * width + i (rows bottom-up, as CoverageMask),
// from one arrangement and batched point location.
// Throws std::invalid_argument unless 1 <= width, height <= 4096.
std::vector<int> perturbed_windings(const std::vector<Ring<Rational>>& rings, int width, int height,
                                    raster::TieRule tie);

// Byte j * width + i is 1 iff fills(rule, perturbed_winding(rings,
// (i + 1/2, j + 1/2), tie)), else 0: what raster::coverage must return.
// Throws std::invalid_argument unless 1 <= width, height <= 4096.
raster::CoverageMask exact_coverage(const std::vector<Ring<Rational>>& rings, int width, int height,
                                    raster::FillRule rule, raster::TieRule tie);

}  // namespace clipkit::oracle
