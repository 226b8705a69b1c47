// The inputs of the tessellate workloads (bench/tessellate.cpp): deterministic
// (std::mt19937_64, fixed seeds), on an integer grid, so that every kernel
// and every anchor gets exactly the same values (the fixed kernel as int32
// grid units, the float kernel and the anchors as doubles, the exact kernel
// as integers) and nothing is rounded on the way in.
//
//   star1000   one random star polygon of 1,000 vertices: vertex i at angle
//              2 pi (i + u_i) / n, u_i uniform in [0.25, 0.75) (increasing
//              angles with gaps of at least pi / n), radius uniform in
//              [300,000, 1,000,000] around the origin, rounded to integers
//   water      a 10,000-vertex star (radius in [900,000, 1,000,000]) with 500
//              star holes of 20 vertices each (centre placed by rejection so
//              that the holes' discs, radius r in [10,000, 20,000], are
//              pairwise disjoint and inside a disc of radius 800,000 that
//              the shell contains;
//              vertex radii in [r / 2, r - 1]), holes clockwise
//   hilbert    the order-6 Hilbert curve (4,096 points, unit steps scaled by
//              2^14) closed into a polygon: its first and last points are
//              moved one step down, to (0, -s) and (63 s, -s), and the closing
//              edge runs below the curve. A simple path plus a closing path
//              that meets it only at its ends is a simple closed curve; 4,096
//              vertices, about a fifth of them straight (collinear with both
//              neighbours), counter-clockwise
//   star100k   as star1000 with 100,000 vertices
//   random1000 one ring of 1,000 random vertices, x uniform in {0 .. 800}
//              and y in {0 .. 600} (integer box units), scaled by 2^16 (box
//              units in 16 fractional bits: the fixed kernel's snap-rounding
//              grid is 2^-16 of a box unit); heavily self-intersecting;
//              even-odd
//
// Every simple shape is verified exactly when it is built (integer
// arithmetic; std::logic_error if a check fails): a star's consecutive
// vertices turn counter-clockwise around its centre and go around it
// exactly once (so the star's fan triangles tile it: simple); each hole's
// vertices lie in its disc, the discs are pairwise disjoint and inside a
// disc around the shell's centre that no shell edge meets; the Hilbert polygon passes a brute-force
// test of all edge pairs.
#pragma once

#include <algorithm>
#include <array>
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

namespace clipkit_bench::tess_shapes {

using GridRing = clipkit::Ring<std::int32_t>;
using GridPoint = clipkit::Point2<std::int32_t>;

struct Shape {
  std::string name;
  std::vector<GridRing> rings;
  clipkit::FillRule rule = clipkit::FillRule::even_odd;
  // One simple shell with `holes` simple holes inside it, pairwise disjoint,
  // no repeated vertices: every triangulation without Steiner points has
  // n + 2 holes - 2 triangles.
  bool simple = false;
  std::size_t holes = 0;

  std::size_t vertices() const {
    std::size_t n = 0;
    for (const auto& r : rings) n += r.size();
    return n;
  }
};

namespace detail {

inline std::int64_t cross(const GridPoint& o, const GridPoint& a, const GridPoint& b) {
  return (std::int64_t{a.x} - o.x) * (std::int64_t{b.y} - o.y) -
         (std::int64_t{a.y} - o.y) * (std::int64_t{b.x} - o.x);
}

// Exact: the ring is star-shaped around c, counter-clockwise and simple.
// Every fan triangle (c, v_i, v_i+1) turns counter-clockwise, so each angular
// step around c is in (0, pi), and the steps add up to 2 pi times the ring's
// winding number around c, which must be 1: the angles increase through one
// turn and the fan triangles tile the ring. The winding number is the number
// of edges crossing the ray from c in direction +x upwards (half-open: from
// y < cy to y >= cy, with c strictly left of the edge); no edge crosses it
// downwards, since c is left of every edge.
inline void check_star(const GridRing& r, const GridPoint& c, const std::string& what) {
  long crossings = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const GridPoint& a = r[i];
    const GridPoint& b = r[(i + 1) % r.size()];
    if (cross(c, a, b) <= 0) throw std::logic_error(what + ": fan triangle not counter-clockwise");
    if (a.y < c.y && b.y >= c.y && cross(a, b, c) > 0) ++crossings;
  }
  if (crossings != 1) throw std::logic_error(what + ": does not go around its centre once");
}

// |p - c|^2 <= r^2, exactly.
inline bool in_disc(const GridPoint& p, const GridPoint& c, std::int64_t r) {
  const std::int64_t dx = std::int64_t{p.x} - c.x, dy = std::int64_t{p.y} - c.y;
  return dx * dx + dy * dy <= r * r;
}

// A star around c with n vertices at increasing angles 2 pi (i + u_i) / n,
// u_i in [0.25, 0.75), radii uniform in [rmin, rmax], rounded to integers.
inline GridRing make_star(std::mt19937_64& rng, std::size_t n, GridPoint c, double rmin,
                          double rmax) {
  std::uniform_real_distribution<double> u(0.25, 0.75);
  std::uniform_real_distribution<double> radius(rmin, rmax);
  GridRing r(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a =
        2 * std::numbers::pi * (static_cast<double>(i) + u(rng)) / static_cast<double>(n);
    const double rad = radius(rng);
    r[i] = {static_cast<std::int32_t>(c.x + std::lround(rad * std::cos(a))),
            static_cast<std::int32_t>(c.y + std::lround(rad * std::sin(a)))};
  }
  return r;
}

// Hilbert curve index -> cell (the classic iterative rotate-and-flip), on a
// 2^order x 2^order grid; point 0 is (0, 0), the last point (2^order - 1, 0).
inline GridPoint hilbert_point(int order, std::int64_t d) {
  std::int64_t x = 0, y = 0;
  for (std::int64_t s = 1; s < (std::int64_t{1} << order); s *= 2) {
    const std::int64_t rx = 1 & (d / 2), ry = 1 & (d ^ rx);
    if (ry == 0) {
      if (rx == 1) {
        x = s - 1 - x;
        y = s - 1 - y;
      }
      std::swap(x, y);
    }
    x += s * rx;
    y += s * ry;
    d /= 4;
  }
  return {static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)};
}

// Closed segments ab and cd intersect (exact, integer orientation tests).
inline bool segments_meet(const GridPoint& a, const GridPoint& b, const GridPoint& c,
                          const GridPoint& d) {
  const auto sgn = [](std::int64_t v) { return (v > 0) - (v < 0); };
  const int o1 = sgn(cross(a, b, c)), o2 = sgn(cross(a, b, d));
  const int o3 = sgn(cross(c, d, a)), o4 = sgn(cross(c, d, b));
  const auto within = [](const GridPoint& p, const GridPoint& q, const GridPoint& r) {
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) ||
         (o3 == 0 && within(c, d, a)) || (o4 == 0 && within(c, d, b));
}

// Brute force over all edge pairs (O(n^2): for a few thousand vertices):
// adjacent edges meet only at their shared vertex (no fold-back), others not
// at all.
inline void check_simple_bruteforce(const GridRing& r, const std::string& what) {
  const std::size_t n = r.size();
  for (std::size_t i = 0; i < n; ++i) {
    const GridPoint& a = r[i];
    const GridPoint& b = r[(i + 1) % n];
    if (a == b) throw std::logic_error(what + ": repeated vertex");
    // The next edge b -> c must not fold back over a -> b.
    const GridPoint& c = r[(i + 2) % n];
    if (cross(a, b, c) == 0 && (std::int64_t{b.x} - a.x) * (std::int64_t{c.x} - b.x) +
                                       (std::int64_t{b.y} - a.y) * (std::int64_t{c.y} - b.y) <
                                   0)
      throw std::logic_error(what + ": edge folds back");
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (segments_meet(a, b, r[j], r[(j + 1) % n]))
        throw std::logic_error(what + ": edges " + std::to_string(i) + " and " + std::to_string(j) +
                               " meet");
    }
  }
}

}  // namespace detail

inline Shape make_star_shape(const std::string& name, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Shape s;
  s.name = name;
  s.rings.push_back(detail::make_star(rng, n, {0, 0}, 300'000, 1'000'000));
  detail::check_star(s.rings[0], {0, 0}, name);
  s.simple = true;
  return s;
}

inline Shape make_water(std::size_t shell_vertices = 10'000, std::size_t holes = 500,
                        std::size_t hole_vertices = 20, std::uint64_t seed = 0x7761746572) {
  std::mt19937_64 rng(seed);
  Shape s;
  s.name = "water";
  s.rings.push_back(detail::make_star(rng, shell_vertices, {0, 0}, 900'000, 1'000'000));
  const GridRing& shell = s.rings[0];
  detail::check_star(shell, {0, 0}, "water shell");
  // The inscribed disc: radius d0 = 800,000 around the centre, which the
  // star contains, must not meet any shell edge. Exact, per edge ab: both
  // ends outside the disc (|a|^2, |b|^2 > d0^2), and where the point of the
  // line nearest the centre lies inside the segment (a.(b - a) < 0 <
  // b.(b - a)), the line outside the disc (cross(a, b)^2 > d0^2 |b - a|^2;
  // int128, |cross| < 2^41). With radii >= 900,000 this holds with room to
  // spare; checked anyway.
  constexpr std::int64_t d0 = 800'000;
  for (std::size_t i = 0; i < shell.size(); ++i) {
    const GridPoint& a = shell[i];
    const GridPoint& b = shell[(i + 1) % shell.size()];
    if (detail::in_disc(a, {0, 0}, d0) || detail::in_disc(b, {0, 0}, d0))
      throw std::logic_error("water: a shell vertex lies within the inscribed disc");
    const std::int64_t dx = std::int64_t{b.x} - a.x, dy = std::int64_t{b.y} - a.y;
    const bool foot_inside = a.x * dx + a.y * dy < 0 && b.x * dx + b.y * dy > 0;
    const clipkit::int128 c = detail::cross({0, 0}, a, b);
    if (foot_inside && !(c * c > clipkit::int128{d0} * d0 * (clipkit::int128{dx} * dx + dy * dy)))
      throw std::logic_error("water: a shell edge comes within the inscribed disc");
  }
  struct Disc {
    GridPoint c;
    std::int64_t r;
  };
  std::vector<Disc> discs;
  std::uniform_real_distribution<double> coord(-double(d0), double(d0));
  std::uniform_int_distribution<std::int64_t> radius(10'000, 20'000);
  while (discs.size() < holes) {
    const std::int64_t r = radius(rng);
    const GridPoint c{static_cast<std::int32_t>(std::lround(coord(rng))),
                      static_cast<std::int32_t>(std::lround(coord(rng)))};
    // Inside the inscribed disc (|c| < d0 - r) and apart from every other
    // disc (|c - c'| > r + r'): exact in int64 (values < 2^42).
    if (!(detail::in_disc(c, {0, 0}, d0 - r - 1))) continue;
    bool apart = true;
    for (const Disc& o : discs) apart = apart && !detail::in_disc(c, o.c, r + o.r);
    if (!apart) continue;
    discs.push_back({c, r});
  }
  for (const Disc& d : discs) {
    GridRing h = detail::make_star(rng, hole_vertices, d.c, 0.5 * double(d.r), double(d.r - 1));
    detail::check_star(h, d.c, "water hole");
    for (const GridPoint& p : h)
      if (!detail::in_disc(p, d.c, d.r)) throw std::logic_error("water: hole leaves its disc");
    std::reverse(h.begin(), h.end());  // clockwise
    s.rings.push_back(std::move(h));
  }
  s.simple = true;
  s.holes = holes;
  return s;
}

inline Shape make_hilbert(int order = 6, std::int32_t step = 1 << 14) {
  const std::int64_t n = std::int64_t{1} << (2 * order);
  GridRing r;
  r.reserve(static_cast<std::size_t>(n));
  for (std::int64_t d = 0; d < n; ++d) {
    const GridPoint p = detail::hilbert_point(order, d);
    r.push_back({p.x * step, p.y * step});
  }
  // First and last point one step down: the closing edge runs below the curve.
  r.front().y = -step;
  r.back().y = -step;
  // The curve runs left to right above its closing edge: clockwise. Reversed.
  std::reverse(r.begin(), r.end());
  detail::check_simple_bruteforce(r, "hilbert");
  Shape s;
  s.name = "hilbert";
  s.rings.push_back(std::move(r));
  s.simple = true;
  return s;
}

inline Shape make_random_ring(std::size_t n = 1'000, std::uint64_t seed = 0x72616e646f6d) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::int32_t> x(0, 800), y(0, 600);
  Shape s;
  s.name = "random1000";
  GridRing r(n);
  for (auto& p : r) {
    p.x = x(rng) * (1 << 16);
    p.y = y(rng) * (1 << 16);
  }
  s.rings.push_back(std::move(r));
  s.rule = clipkit::FillRule::even_odd;
  return s;
}

}  // namespace clipkit_bench::tess_shapes
