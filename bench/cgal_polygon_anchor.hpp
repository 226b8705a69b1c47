// The CGAL anchor of polygon_clip_rect behind a CGAL-free interface:
// cgal_polygon_anchor.cpp includes CGAL and is compiled in the
// clipkit_bench_cgal object library, so CGAL's -frounding-math stays out of
// the translation units that time clipkit.
#pragma once

#include <memory>
#include <span>

#include "clipkit/core/rational.hpp"
#include "polygon_anchors.hpp"

namespace clipkit_bench {

// CGAL::intersection(Polygon_2, Polygon_2, back_inserter(vector<Polygon_with_holes_2>))
// from Boolean_set_operations_2 on the Epeck kernel, the window as a
// 4-vertex Polygon_2. The input doubles are converted exactly.
class CgalPolygonAnchor : public PolygonAnchor {
 public:
  // The exact total area of the results of the first n polygons: the sum of
  // the outer boundaries' areas minus the holes', evaluated exactly.
  virtual clipkit::Rational exact_area(std::size_t n) const = 0;
};

std::unique_ptr<CgalPolygonAnchor> make_cgal_epeck_polygon_anchor(
    std::span<const StarPolygon> polygons, const clipkit::Box2<double>& window);
// A convex window given as its counter-clockwise vertices.
std::unique_ptr<CgalPolygonAnchor> make_cgal_epeck_polygon_anchor(
    std::span<const StarPolygon> polygons, std::span<const clipkit::Point2<double>> window);

}  // namespace clipkit_bench
