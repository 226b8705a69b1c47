// Degenerate-biased random inputs for the demo's oracle check (plain <random>).
//
// Uniform random doubles almost never hit the cases where clippers go wrong,
// so most values come from a small integer grid, endpoints are snapped onto
// window edges, corners and clip planes, segments are made axis-parallel,
// zero-length, along an edge or through a corner, and some cases use
// non-integer decimals, p/q rationals, huge or tiny magnitudes (kept inside
// the float kernel's domain 2^-200..2^200) or one far-away endpoint.
// Deterministic for a given seed on every platform (mt19937_64 plus our own
// bounded draws; no implementation-defined distributions).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "clipkit/core/geometry.hpp"
#include "clipkit/core/rational.hpp"

namespace clipkit::cli {

class CaseRng {
 public:
  explicit CaseRng(std::uint64_t seed) : g_(seed) {}
  // Uniform integer in [lo, hi] (unbiased: rejection sampling).
  long uniform(long lo, long hi);
  bool percent(int p) { return uniform(0, 99) < p; }

 private:
  std::mt19937_64 g_;
};

struct RectCase {
  Box2<Rational> window;
  Segment2<Rational> segment;
};

struct ConvexCase {
  std::vector<Point2<Rational>> window;  // convex, either orientation, maybe
                                         // with repeated/collinear vertices
  Segment2<Rational> segment;
};

struct HomogeneousCase {
  HSegment<Rational> segment;  // never contains the point (0, 0, 0, 0)
};

RectCase random_rect_case(CaseRng& rng);
ConvexCase random_convex_case(CaseRng& rng);
HomogeneousCase random_homogeneous_case(CaseRng& rng);

}  // namespace clipkit::cli
