// The inputs of the boolean workloads (bench/boolean.cpp): deterministic
// (std::mt19937_64, fixed seeds) and on an integer grid, so that every kernel
// and every anchor gets exactly the same values: the fixed kernel and
// Clipper1 as integers (grid units), the float kernel, Boost.Geometry, GEOS
// and CGAL as doubles (the same integers, exactly), the exact kernel as
// integer rationals. Nothing is rounded on the way in.
//
//   boolean_star/N    two random star-shaped polygons of N vertices each.
//                     Star A around (0, 0), star B around (60, 40) box
//                     units; vertex i at angle 2 pi (i + u_i) / N, u_i
//                     uniform in [0.25, 0.75) (increasing angles, gaps of at
//                     least pi / N), radius uniform in [50, 300] box units,
//                     scaled by 2^16 and rounded to integers (so the
//                     coordinates lie within +-2^25). The radius band is
//                     wide, so the two boundaries are spiky and cross often
//                     (the intersection has 200, 10,174 and 925,952
//                     vertices for N = 100, 1,000, 10,000). Both
//                     counter-clockwise; operation:
//                     A intersection B, even-odd (the same as non-zero for
//                     simple polygons). Each star is verified simple exactly
//                     (tess_shapes.hpp's check_star: every fan triangle
//                     around its centre turns counter-clockwise and the ring
//                     goes around the centre once).
//   boolean_random/N  two rings of N random vertices each, x uniform in
//                     {0 .. 800} and y in {0 .. 600} box units, times
//                     `scale` (1e5 for the timed workloads: coordinates up
//                     to 8e7, well inside int32; 1 for the scale question),
//                     heavily self-intersecting; ring 1 is the subject,
//                     ring 2 the clip; intersection under even-odd and under
//                     non-zero (the same rule for both operands).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "clipkit/core/fill_rule.hpp"
#include "clipkit/core/polygon.hpp"
#include "tess_shapes.hpp"

namespace clipkit_bench::boolean_shapes {

using GridRing = clipkit::Ring<std::int32_t>;
using GridPoint = clipkit::Point2<std::int32_t>;

struct Operands {
  std::vector<GridRing> subject, clip;
  clipkit::FillRule fill = clipkit::FillRule::even_odd;
  double unit = 1;      // grid units per box unit (areas are reported in box units^2)
  bool simple = false;  // each operand one simple, counter-clockwise polygon

  std::size_t vertices() const {
    std::size_t n = 0;
    for (const auto& r : subject) n += r.size();
    for (const auto& r : clip) n += r.size();
    return n;
  }
};

inline constexpr double kStarUnit = 65536.0;  // 2^16 grid units per box unit
inline constexpr GridPoint kStarCentreA{0, 0};
inline constexpr GridPoint kStarCentreB{60 * 65536, 40 * 65536};

// One star around c: n vertices at angles 2 pi (i + u_i) / n, u_i uniform in
// [0.25, 0.75), radii uniform in [rmin, rmax] grid units, rounded. Verified
// simple (throws std::logic_error otherwise).
inline GridRing make_star(std::mt19937_64& rng, std::size_t n, GridPoint c, double rmin,
                          double rmax, const std::string& what) {
  GridRing r = tess_shapes::detail::make_star(rng, n, c, rmin, rmax);
  tess_shapes::detail::check_star(r, c, what);
  return r;
}

inline Operands make_star_pair(std::size_t n, std::uint64_t seed = 0x626f6f6c73746172) {
  std::mt19937_64 rng(seed);
  Operands o;
  o.unit = kStarUnit;
  o.simple = true;
  const std::string name = "boolean_star/" + std::to_string(n);
  o.subject.push_back(
      make_star(rng, n, kStarCentreA, 50 * kStarUnit, 300 * kStarUnit, name + " star A"));
  o.clip.push_back(
      make_star(rng, n, kStarCentreB, 50 * kStarUnit, 300 * kStarUnit, name + " star B"));
  return o;
}

inline Operands make_random_pair(std::size_t n, std::int32_t scale, clipkit::FillRule fill,
                                 std::uint64_t seed = 0x626f6f6c72616e64) {
  if (scale < 1 || scale > 2'500'000) throw std::logic_error("make_random_pair: bad scale");
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::int32_t> x(0, 800), y(0, 600);
  Operands o;
  o.unit = scale;
  o.fill = fill;
  for (auto* ops : {&o.subject, &o.clip}) {
    GridRing r(n);
    for (auto& p : r) {
      p.x = x(rng) * scale;
      p.y = y(rng) * scale;
    }
    ops->push_back(std::move(r));
  }
  return o;
}

}  // namespace clipkit_bench::boolean_shapes
