// The boolean anchors behind a library-free interface: Clipper1
// (libpolyclipping) and GEOS in boolean_anchors.cpp, Boost.Geometry in
// boolean_anchors_boost.cpp, CGAL in cgal_boolean_anchor.cpp (compiled in
// the clipkit_bench_cgal object library). Each converts its operands to the
// library's types once, at construction (untimed); run() is the timed call.
//
//   clipper1    ClipperLib::Clipper: AddPaths(subject, ptSubject),
//               AddPaths(clip, ptClip), Execute(ctIntersection, Paths, fill,
//               fill) with pftEvenOdd or pftNonZero. Integer coordinates:
//               every double is multiplied by 2^scale_bits and rounded to
//               the nearest integer (ties to even); the workloads' inputs
//               are integers already, so scale_bits = 0 is exact.
//   boost       boost::geometry::intersection(polygon, polygon,
//               multi_polygon) on model::polygon<point_xy<double>,
//               counter-clockwise, closed>. Simple polygons only.
//   geos        GEOSIntersection_r(polygon, polygon) (GEOS C API, one
//               context per anchor; OverlayNG). Simple polygons only.
//   cgal_epeck  CGAL::intersection(Polygon_2, Polygon_2,
//               back_inserter(vector<Polygon_with_holes_2>)) from
//               Boolean_set_operations_2 over
//               Exact_predicates_exact_constructions_kernel. Simple,
//               counter-clockwise polygons only.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "clipkit/core/fill_rule.hpp"
#include "clipkit/core/geometry.hpp"
#include "clipkit/core/rational.hpp"

namespace clipkit_bench {

using BoolRing = std::vector<clipkit::Point2<double>>;

// The area of a result, in 256-bit binary floating point (GMP's mpf_class):
// every shoelace term x_i y_i+1 - x_i+1 y_i is computed exactly and
// rounded once, then the terms are summed in that precision. Summing the
// exact rationals instead makes the denominator the product of those of
// the crossings (millions of bits on boolean_star/10000); this keeps the
// relative error below about (terms) 2^-250: two equal regions agree to far
// more than 60 digits, and integer vertices below 2^100 give the exact value.
using Area = mpf_class;
inline constexpr mp_bitcnt_t kAreaBits = 256;
inline Area zero_area() {
  return Area(0, kAreaBits);
}
// sum += x0 y1 - x1 y0, the term computed exactly, rounded once.
inline void add_shoelace_term(Area& sum, const clipkit::Rational& x0, const clipkit::Rational& y0,
                              const clipkit::Rational& x1, const clipkit::Rational& y1) {
  const clipkit::Rational t = x0 * y1 - x1 * y0;
  sum += Area(t, kAreaBits);
}

// What one call returned: polygons (outer boundaries), rings (outer and
// holes) and vertices (of all rings, each ring's closing point counted once).
struct BoolCounts {
  std::size_t polygons = 0, rings = 0, vertices = 0;
  friend bool operator==(const BoolCounts&, const BoolCounts&) = default;
};

class BooleanAnchor {
 public:
  virtual ~BooleanAnchor() = default;
  // Timed: one intersection of the operands given at construction; the
  // result is counted with the library's own accessors and dropped. Throws
  // std::runtime_error if the library reports an error.
  virtual BoolCounts run() = 0;
  // Untimed: one more call and the area of its result in input units^2,
  // holes subtracted. Clipper1 and CGAL: the shoelace area (as Area above)
  // of the library's output vertices (Clipper1's integers: exact; CGAL's
  // exact coordinates); Boost and GEOS: the library's own area (a double).
  virtual Area area() = 0;
  // Whether area() is the shoelace area of the output (Clipper1, CGAL) or
  // the library's double (Boost, GEOS).
  virtual bool exact_area() const = 0;
};

std::unique_ptr<BooleanAnchor> make_clipper1_boolean_anchor(std::span<const BoolRing> subject,
                                                            std::span<const BoolRing> clip,
                                                            clipkit::FillRule fill, int scale_bits);
std::unique_ptr<BooleanAnchor> make_geos_boolean_anchor(const BoolRing& a, const BoolRing& b);
std::unique_ptr<BooleanAnchor> make_boost_boolean_anchor(const BoolRing& a, const BoolRing& b);
std::unique_ptr<BooleanAnchor> make_cgal_epeck_boolean_anchor(const BoolRing& a, const BoolRing& b);

std::string geos_version();  // GEOSversion()

}  // namespace clipkit_bench
