// The CGAL anchor of polygon_clip_rect (see cgal_polygon_anchor.hpp).
#include "cgal_polygon_anchor.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <iterator>
#include <sstream>
#include <vector>

namespace clipkit_bench {
namespace {

using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Epeck::Point_2;
using Polygon = CGAL::Polygon_2<Epeck>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Epeck>;

class CgalEpeckAnchor final : public CgalPolygonAnchor {
 public:
  CgalEpeckAnchor(std::span<const StarPolygon> polygons,
                  std::span<const clipkit::Point2<double>> window) {
    polygons_.reserve(polygons.size());
    for (const auto& poly : polygons) {
      Polygon p;
      for (const auto& v : poly) p.push_back(Point(v.x, v.y));
      polygons_.push_back(std::move(p));
    }
    for (const auto& v : window) window_.push_back(Point(v.x, v.y));
  }

  Totals run(std::size_t n) const override {
    Totals t;
    std::vector<PolygonWithHoles> out;
    for (std::size_t i = 0; i < n; ++i) {
      out.clear();
      CGAL::intersection(polygons_[i], window_, std::back_inserter(out));
      t.nonempty += out.size();
      for (const auto& pwh : out) {
        std::size_t v = pwh.outer_boundary().size();
        for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) v += h->size();
        t.checksum += static_cast<double>(v);
      }
    }
    return t;
  }

  Epeck::FT lazy_area(std::size_t n) const {
    Epeck::FT a = 0;
    std::vector<PolygonWithHoles> out;
    for (std::size_t i = 0; i < n; ++i) {
      out.clear();
      CGAL::intersection(polygons_[i], window_, std::back_inserter(out));
      for (const auto& pwh : out) {
        a += CGAL::abs(pwh.outer_boundary().area());
        for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) a -= CGAL::abs(h->area());
      }
    }
    return a;
  }

  clipkit::Rational exact_area(std::size_t n) const override {
    // The exact number type prints as "num/den" (or "num"), which GMP parses.
    std::ostringstream os;
    os << CGAL::exact(lazy_area(n));
    clipkit::Rational r(os.str());
    r.canonicalize();
    return r;
  }

  double area(std::size_t n) const override { return CGAL::to_double(lazy_area(n)); }

  std::size_t size() const override { return polygons_.size(); }

 private:
  std::vector<Polygon> polygons_;
  Polygon window_;
};

}  // namespace

std::unique_ptr<CgalPolygonAnchor> make_cgal_epeck_polygon_anchor(
    std::span<const StarPolygon> polygons, const clipkit::Box2<double>& window) {
  return std::make_unique<CgalEpeckAnchor>(polygons, box_ring(window));
}

std::unique_ptr<CgalPolygonAnchor> make_cgal_epeck_polygon_anchor(
    std::span<const StarPolygon> polygons, std::span<const clipkit::Point2<double>> window) {
  return std::make_unique<CgalEpeckAnchor>(polygons, window);
}

}  // namespace clipkit_bench
