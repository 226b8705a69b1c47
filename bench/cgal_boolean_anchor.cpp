// The CGAL anchor of the boolean workloads (see boolean_anchors.hpp),
// compiled in the clipkit_bench_cgal object library so that CGAL's
// -frounding-math stays out of the translation units that time clipkit.
#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <iterator>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "boolean_anchors.hpp"

namespace clipkit_bench {
namespace {

using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Epeck::Point_2;
using Polygon = CGAL::Polygon_2<Epeck>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Epeck>;
using ET = Epeck::FT::ET;  // the exact number type behind the lazy one

Polygon to_cgal(const BoolRing& ring) {
  Polygon p;
  for (const auto& v : ring) p.push_back(Point(v.x, v.y));
  if (!p.is_simple() || p.orientation() != CGAL::COUNTERCLOCKWISE)
    throw std::invalid_argument("cgal_epeck: an operand is not a simple counter-clockwise polygon");
  return p;
}

static_assert(std::is_same_v<ET, clipkit::Rational>,
              "CGAL_USE_GMPXX: Epeck's exact type is mpq_class");

// sum += twice the signed area of one ring, from the exact coordinates of
// its vertices (each term exact, rounded once: see Area).
void add_twice_area(Area& sum, const Polygon& ring) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = ring[i];
    const Point& b = ring[(i + 1) % n];
    add_shoelace_term(sum, CGAL::exact(a.x()), CGAL::exact(a.y()), CGAL::exact(b.x()),
                      CGAL::exact(b.y()));
  }
}

class CgalEpeckAnchor final : public BooleanAnchor {
 public:
  CgalEpeckAnchor(const BoolRing& a, const BoolRing& b) : a_(to_cgal(a)), b_(to_cgal(b)) {}

  BoolCounts run() override {
    std::vector<PolygonWithHoles> out;
    CGAL::intersection(a_, b_, std::back_inserter(out));
    BoolCounts c;
    c.polygons = out.size();
    for (const auto& pwh : out) {
      c.rings += 1 + pwh.number_of_holes();
      c.vertices += pwh.outer_boundary().size();
      for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) c.vertices += h->size();
    }
    return c;
  }

  Area area() override {
    std::vector<PolygonWithHoles> out;
    CGAL::intersection(a_, b_, std::back_inserter(out));
    // Outer boundaries counter-clockwise, holes clockwise: the signed sum.
    Area twice = zero_area();
    for (const auto& pwh : out) {
      add_twice_area(twice, pwh.outer_boundary());
      for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) add_twice_area(twice, *h);
    }
    mpf_div_2exp(twice.get_mpf_t(), twice.get_mpf_t(), 1);
    return twice;
  }

  bool exact_area() const override { return true; }

 private:
  Polygon a_, b_;
};

}  // namespace

std::unique_ptr<BooleanAnchor> make_cgal_epeck_boolean_anchor(const BoolRing& a,
                                                              const BoolRing& b) {
  return std::make_unique<CgalEpeckAnchor>(a, b);
}

}  // namespace clipkit_bench
