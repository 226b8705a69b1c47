// The Boost.Geometry anchor of polygon_clip_rect (see polygon_anchors.hpp).
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <vector>

#include "polygon_anchors.hpp"

namespace clipkit_bench {
namespace {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint, /*ClockWise=*/false, /*Closed=*/true>;
using BMultiPolygon = bg::model::multi_polygon<BPolygon>;
using BBox = bg::model::box<BPoint>;

// Window: a BBox (polygon_clip_rect) or a BPolygon (polygon_clip_convex).
template <class Window>
class BoostAnchor final : public PolygonAnchor {
 public:
  BoostAnchor(std::span<const StarPolygon> polygons, Window w) : window_(std::move(w)) {
    polygons_.reserve(polygons.size());
    for (const auto& poly : polygons) {
      BPolygon b;
      auto& outer = b.outer();
      outer.reserve(poly.size() + 1);
      for (const auto& p : poly) outer.emplace_back(p.x, p.y);
      outer.emplace_back(poly.front().x, poly.front().y);  // closed rings
      polygons_.push_back(std::move(b));
    }
  }

  Totals run(std::size_t n) const override {
    Totals t;
    for (std::size_t i = 0; i < n; ++i) {
      BMultiPolygon out;
      bg::intersection(polygons_[i], window_, out);
      t.nonempty += out.size();
      t.checksum += static_cast<double>(bg::num_points(out));
    }
    return t;
  }

  double area(std::size_t n) const override {
    double a = 0;
    for (std::size_t i = 0; i < n; ++i) {
      BMultiPolygon out;
      bg::intersection(polygons_[i], window_, out);
      a += bg::area(out);
    }
    return a;
  }

  std::size_t size() const override { return polygons_.size(); }

 private:
  std::vector<BPolygon> polygons_;
  Window window_;
};

}  // namespace

std::unique_ptr<PolygonAnchor> make_boost_anchor(std::span<const StarPolygon> polygons,
                                                 const clipkit::Box2<double>& window) {
  return std::make_unique<BoostAnchor<BBox>>(
      polygons, BBox(BPoint(window.xmin, window.ymin), BPoint(window.xmax, window.ymax)));
}

std::unique_ptr<PolygonAnchor> make_boost_anchor(std::span<const StarPolygon> polygons,
                                                 std::span<const clipkit::Point2<double>> window) {
  BPolygon w;
  for (const auto& p : window) w.outer().emplace_back(p.x, p.y);
  w.outer().emplace_back(window.front().x, window.front().y);
  return std::make_unique<BoostAnchor<BPolygon>>(polygons, std::move(w));
}

}  // namespace clipkit_bench
