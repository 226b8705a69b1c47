// The Boost.Geometry anchor of the boolean workloads (see boolean_anchors.hpp).
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <vector>

#include "boolean_anchors.hpp"

namespace clipkit_bench {
namespace {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint, /*ClockWise=*/false, /*Closed=*/true>;
using BMultiPolygon = bg::model::multi_polygon<BPolygon>;

BPolygon to_boost(const BoolRing& ring) {
  BPolygon b;
  auto& outer = b.outer();
  outer.reserve(ring.size() + 1);
  for (const auto& p : ring) outer.emplace_back(p.x, p.y);
  outer.emplace_back(ring.front().x, ring.front().y);  // closed rings
  return b;
}

class BoostAnchor final : public BooleanAnchor {
 public:
  BoostAnchor(const BoolRing& a, const BoolRing& b) : a_(to_boost(a)), b_(to_boost(b)) {}

  BoolCounts run() override {
    BMultiPolygon out;
    bg::intersection(a_, b_, out);
    BoolCounts c;
    c.polygons = out.size();
    c.rings = out.size() + bg::num_interior_rings(out);
    c.vertices = bg::num_points(out) - c.rings;  // closed rings
    return c;
  }

  Area area() override {
    BMultiPolygon out;
    bg::intersection(a_, b_, out);
    return Area(bg::area(out), kAreaBits);
  }

  bool exact_area() const override { return false; }

 private:
  BPolygon a_, b_;
};

}  // namespace

std::unique_ptr<BooleanAnchor> make_boost_boolean_anchor(const BoolRing& a, const BoolRing& b) {
  return std::make_unique<BoostAnchor>(a, b);
}

}  // namespace clipkit_bench
