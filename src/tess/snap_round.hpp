// Internal: snap rounding on an integer grid (Hobby; Guibas-Marimont), for the
// rounded kernels' general tessellation path (include/clipkit/tess/triangulate.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace clipkit::tess::detail {

using GridPoint = std::array<std::int64_t, 2>;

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
};

// Coordinates must satisfy |v| <= 2^53. Every vertex and every crossing of
// two edges marks its hot pixel, the half-open unit square
// [X - 1/2, X + 1/2) x [Y - 1/2, Y + 1/2) centred at the grid point (X, Y)
// nearest to it (halves rounded up); every edge is replaced by the path
// through the centres of the hot pixels it meets, in order along it, with
// its multiplicity. The result's points are the centres used (a superset of
// the input points that have edges), its edges merged (multiplicities
// summed, zero dropped); edges of the result meet only at shared points or
// overlap along collinear pieces or touch a vertex (the tessellation sweep
// splits those), and never cross.
GridGraph snap_round(const GridGraph& in);
// The same into `out` (its capacity reused).
void snap_round(const GridGraph& in, GridGraph& out);

}  // namespace clipkit::tess::detail
