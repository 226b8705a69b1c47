// Internal: snap rounding on an integer grid (Hobby; Guibas-Marimont), for the
// rounded kernels' general tessellation path (include/clipkit/tess/triangulate.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace clipkit::tess::detail {

using GridPoint = std::array<std::int64_t, 2>;

// Equality and lexicographic order of grid points, inline (std::array's
// operator== is an out-of-line memcmp call).
inline bool same_point(const GridPoint& a, const GridPoint& b) {
  return a[0] == b[0] && a[1] == b[1];
}
inline bool grid_less(const GridPoint& a, const GridPoint& b) {
  return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]);
}

// An undirected edge between vertices a < b (indices into a lexicographically
// sorted, duplicate-free point array) with net multiplicity w: the number of
// ring edges running a -> b minus those running b -> a.
struct GraphEdge {
  std::uint32_t a = 0, b = 0;
  std::int64_t w = 0;
};

struct GridGraph {
  std::vector<GridPoint> pts;  // sorted (x, then y), unique
  std::vector<GraphEdge> edges;
  // Optional (the float kernel, whose input may have bits finer than the
  // grid): the last orig.size() edges are original segments whose end points
  // are not on the grid. orig[i] = (ax, ay, bx, by) holds the original end
  // points of edges[edges.size() - orig.size() + i] in value units, a first;
  // a value v lies at v * 2^shift grid units. Their grid end points are
  // those originals rounded to the nearest grid point.
  std::vector<std::array<double, 4>> orig;
  int shift = 0;
  // Output of snap_round: per edge, the smallest index of an input edge
  // whose snapped path runs along it (every point of the edge lies within
  // g/sqrt2 of that input edge's segment, its original if off the grid).
  std::vector<std::uint32_t> src;
};

// Coordinates must satisfy |v| <= 2^53. Every vertex and every crossing of
// two edges marks its hot pixel, the half-open unit square
// [X - 1/2, X + 1/2) x [Y - 1/2, Y + 1/2) centred at the grid point (X, Y)
// nearest to it (halves rounded up); every edge is replaced by the path
// through the centres of the hot pixels it meets, in order along it, with
// its multiplicity. For the edges of `orig`, "vertex", "crossing" and
// "meets" are those of the original segments (Hobby's snap rounding of the
// original arrangement): every output vertex lies in the hot pixel of an
// original vertex or of an exact crossing of two original segments. The result's points are the
// centres used (a superset of the input points that have edges), its edges merged (multiplicities
// summed, zero dropped); edges of the result meet only at shared points or
// overlap along collinear pieces or touch a vertex (the tessellation sweep
// splits those), and never cross.
GridGraph snap_round(const GridGraph& in);
// The same into `out` (its capacity reused). Working storage is kept per
// thread between calls.
void snap_round(const GridGraph& in, GridGraph& out);
// Tests only: while on (per thread), original segments off the grid use GMP
// rationals for crossing pixels and pixel meets (the reference arithmetic)
// instead of exact doubles and expansions; the output must be identical.
void set_snap_round_reference_arithmetic(bool on);
// Releases the calling thread's snap-rounding storage beyond what fits into
// `budget` bytes (and charges what is kept).
void trim_snap_round_space(std::size_t& budget);

}  // namespace clipkit::tess::detail
