// The workloads of clipkit_bench. Each registers its benchmarks and has a
// one-time sanity check (run before timing) that the implementations agree.
//
// polygon_clip_rect (polygon_clip_rect.cpp) registers itself from a static
// initializer and checks every implementation's total result area inside its
// own benchmark (state.SkipWithError on a mismatch), so it needs no call here;
// its input generator is below because the anchor translation units share it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "clipkit/core/geometry.hpp"

namespace clipkit_bench {

void register_line_clip_rect();
// Returns false (after printing a warning to stderr) if the counts disagree.
bool check_line_clip_rect();

// ---- polygon_clip_rect inputs ----

// One polygon: an open, counter-clockwise vertex list (the closing edge from
// the last vertex back to the first is implied), as clipkit::Ring<double>.
using StarPolygon = std::vector<clipkit::Point2<double>>;

inline constexpr std::size_t kStarPolygons = 1'000;
inline constexpr std::size_t kStarVertices = 1'000;
inline constexpr std::uint64_t kStarSeed = 0x706f6c79636c6970;  // "polyclip"
inline constexpr clipkit::Box2<double> kStarWindow{250.0, 250.0, 750.0, 750.0};

// Random star-shaped simple polygons (std::mt19937_64, fixed seed): per
// polygon a centre uniform in [0, 1000]^2, then kStarVertices angles uniform
// in [0, 2 pi), sorted ascending, then one radius uniform in [50, 300] per
// vertex; vertex i = centre + radius_i (cos angle_i, sin angle_i). The
// polygon is star-shaped around its centre and simple as long as no two
// angles coincide and no gap between consecutive angles reaches pi (checked:
// the generator throws otherwise). Coordinates lie in [-300, 1300].
inline std::vector<StarPolygon> make_star_polygons(std::size_t count = kStarPolygons,
                                                   std::size_t vertices = kStarVertices,
                                                   std::uint64_t seed = kStarSeed) {
  constexpr double kTwoPi = 2 * std::numbers::pi;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> centre(0.0, 1000.0);
  std::uniform_real_distribution<double> angle(0.0, kTwoPi);
  std::uniform_real_distribution<double> radius(50.0, 300.0);
  std::vector<StarPolygon> out(count);
  std::vector<double> a(vertices);
  for (auto& poly : out) {
    const double cx = centre(rng), cy = centre(rng);
    for (auto& v : a) v = angle(rng);
    std::sort(a.begin(), a.end());
    for (std::size_t i = 0; i < vertices; ++i) {
      const double gap = (i + 1 < vertices ? a[i + 1] : a[0] + kTwoPi) - a[i];
      if (!(gap > 0 && gap < std::numbers::pi))
        throw std::logic_error("make_star_polygons: angle gap not in (0, pi)");
    }
    poly.resize(vertices);
    for (std::size_t i = 0; i < vertices; ++i) {
      const double r = radius(rng);
      poly[i] = {cx + r * std::cos(a[i]), cy + r * std::sin(a[i])};
    }
  }
  return out;
}

// The workload's 1,000 polygons, built once on first use (never inside a
// timed region).
inline const std::vector<StarPolygon>& star_polygons() {
  static const std::vector<StarPolygon> v = make_star_polygons();
  return v;
}

}  // namespace clipkit_bench
