// The polygon_clip_rect anchors behind a library-free interface: Clipper1
// (libpolyclipping) and GEOS in polygon_anchors.cpp, Boost.Geometry in
// polygon_anchors_boost.cpp, CGAL in cgal_polygon_anchor.cpp. Each converts
// the input polygons to its library's types once, at construction (untimed).
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "bench_common.hpp"
#include "clipkit/core/geometry.hpp"
#include "workloads.hpp"

namespace clipkit_bench {

class PolygonAnchor {
 public:
  virtual ~PolygonAnchor() = default;
  // Clips the first n polygons to the window, one library call per polygon,
  // and drops the results: nonempty = result pieces (polygons), checksum =
  // result vertices, counted with the library's own accessors. Throws
  // std::runtime_error if the library reports an error.
  virtual Totals run(std::size_t n) const = 0;
  // The total area of the results of the first n polygons, computed by the
  // library (in input units squared), for the cross-check. Untimed.
  virtual double area(std::size_t n) const = 0;
  virtual std::size_t size() const = 0;
};

// ClipperLib::Clipper::Execute(ctIntersection, ..., pftEvenOdd) with the
// polygon as subject and the window as clip. Clipper1 works on integers:
// every coordinate is multiplied by 2^scale_bits and rounded to the nearest
// integer (ties to even); area() divides by 2^(2 scale_bits).
std::unique_ptr<PolygonAnchor> make_clipper1_anchor(std::span<const StarPolygon> polygons,
                                                    const clipkit::Box2<double>& window,
                                                    int scale_bits);

// boost::geometry::intersection(polygon, box, multi_polygon) on
// model::polygon<point_xy<double>, counter-clockwise, closed>.
std::unique_ptr<PolygonAnchor> make_boost_anchor(std::span<const StarPolygon> polygons,
                                                 const clipkit::Box2<double>& window);

enum class GeosOp {
  clip_by_rect,  // GEOSClipByRect_r(polygon, xmin, ymin, xmax, ymax)
  intersection,  // GEOSIntersection_r(polygon, window polygon)
};
// GEOS C API, one context (GEOS_init_r) per anchor.
std::unique_ptr<PolygonAnchor> make_geos_anchor(std::span<const StarPolygon> polygons,
                                                const clipkit::Box2<double>& window, GeosOp op);

// The same anchors against a convex window given as its counter-clockwise
// vertices (polygon_clip_convex): Clipper1 and GEOSIntersection_r with the
// window as the clip polygon, Boost.Geometry intersection(polygon, polygon).
std::unique_ptr<PolygonAnchor> make_clipper1_anchor(std::span<const StarPolygon> polygons,
                                                    std::span<const clipkit::Point2<double>> window,
                                                    int scale_bits);
std::unique_ptr<PolygonAnchor> make_boost_anchor(std::span<const StarPolygon> polygons,
                                                 std::span<const clipkit::Point2<double>> window);
std::unique_ptr<PolygonAnchor> make_geos_anchor(std::span<const StarPolygon> polygons,
                                                std::span<const clipkit::Point2<double>> window);

// The window ring of a box, counter-clockwise from (xmin, ymin).
inline std::vector<clipkit::Point2<double>> box_ring(const clipkit::Box2<double>& w) {
  return {{w.xmin, w.ymin}, {w.xmax, w.ymin}, {w.xmax, w.ymax}, {w.xmin, w.ymax}};
}

}  // namespace clipkit_bench
