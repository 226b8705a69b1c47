// Exact reference answers for line clipping, computed with CGAL's exact
// rational kernel by algorithms independent of clipkit's own:
//   rectangle:   CGAL::intersection(Segment_2, Iso_rectangle_2)
//   convex:      successive CGAL half-plane cuts (Line_2 oriented sides and
//                Segment_2 / Line_2 intersections)
//   homogeneous: the feasible parameter interval of six linear inequalities,
//                each solved by exact division
// Non-template and CGAL-free in its interface: exact rationals in and out.
#pragma once

#include <vector>

#include "clipkit/core/geometry.hpp"
#include "clipkit/core/rational.hpp"

namespace clipkit::oracle {

struct SegmentClip {
  bool empty = true;
  Rational t0, t1;        // parameters on the input segment (t0 <= t1)
  Point2<Rational> a, b;  // endpoints, in the input direction
};

struct HSegmentClip {
  bool empty = true;
  Rational t0, t1;
  HPoint<Rational> a, b;
};

// Segment ∩ closed rectangle. Precondition: xmin < xmax, ymin < ymax.
SegmentClip clip_segment_rect(const Segment2<Rational>& s, const Box2<Rational>& window);

// Segment ∩ closed convex polygon given by its vertices in either orientation
// (repeated and collinear vertices allowed; at least 3 non-collinear).
SegmentClip clip_segment_convex(const Segment2<Rational>& s,
                                const std::vector<Point2<Rational>>& window);

// Whether a ring (closing vertex optional, consecutive repeats allowed) bounds
// a convex polygon of nonzero area: CGAL Polygon_2::is_simple && is_convex.
bool is_convex_ring(const std::vector<Point2<Rational>>& ring);

// Segment ∩ {-w <= x, y, z <= w}; the single point (0,0,0,0) counts as empty.
HSegmentClip clip_segment_homogeneous(const HSegment<Rational>& s);

}  // namespace clipkit::oracle
