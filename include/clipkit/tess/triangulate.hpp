// Tessellation: triangulation and convex partition of the region a set of
// rings covers under a fill rule (docs/ALGORITHMS.md, "Tessellation").
//
// INPUT. Any rings (open vertex lists, closing edge implied), outer rings and
// holes in any orientation, self-intersecting, overlapping, touching at
// vertices or along edges, with duplicate and collinear points and zero-area
// parts. The region is the set of points whose winding number (sum over the
// rings, counter-clockwise +1, rings as given) the fill rule accepts
// (core/fill_rule.hpp). None of the degeneracies is an error; an empty region
// gives no triangles. Errors (clipkit::InvalidInput): a float coordinate that
// is NaN, infinite or outside the float kernel's domain; a fixed coordinate of
// -2^31; more than 2^32 - 1 vertices.
//
// OUTPUT. Triangles as index triples into `vertices`, every one
// counter-clockwise with positive exact area, interiors pairwise disjoint,
// no T-junctions, union exactly the region (for the rounded kernels' general
// path: the snapped region, see below). vertices[0 .. num_input_vertices) are
// the input vertices in ring order (ring 0 first), duplicates included (a
// triangle uses the first index of a repeated point); Steiner points follow.
// Not every input vertex is used (vertices of parts outside the region, of
// edges that cancel, of isolated points).
//
// PATHS, chosen per input automatically (Triangulation::path):
//   simple    no two edges meet except at shared endpoints: one sweep over the
//             input vertices (monotone decomposition + monotone
//             triangulation), no Steiner points. For one simple shell with h
//             simple holes inside it, pairwise disjoint (n vertices in all,
//             after dropping repeated points and spikes), exactly n + 2h - 2
//             triangles.
//   touching  edges meet at vertices or overlap along collinear pieces, but
//             never cross: edges are split at the vertices lying on them
//             (still no Steiner points, no rounding), then swept.
//   general   edges cross: the crossings become Steiner points. Exact
//             kernel: exact crossings. Fixed and float: snap rounding
//             (Hobby): every vertex and crossing marks its hot pixel on the
//             grid, each edge becomes the path through the centres of the hot
//             pixels it meets, so the output is valid on the grid. Grid: the
//             fixed kernel's unit; for float 2^(E - 52) with 2^E the smallest
//             power of two > the largest input magnitude (so every grid
//             value is a double), which moves input vertices that have finer
//             bits by at most half a grid unit per coordinate (their entries
//             in `vertices` hold the moved position). Hot pixels and the
//             pixels an edge meets are those of the input's own edges (not
//             of edges between moved vertices), so every output vertex lies
//             within half a grid unit, per coordinate, of an input vertex or
//             an exact crossing of two input edges. Winding numbers are
//             taken on the snapped edges: the region is that of the snapped
//             rings, within half a grid unit of the exact one (faces thinner
//             than that may collapse).
// THREADS AND MEMORY. Calls on different threads are independent. Each thread
// keeps working storage (the sweep's arrays and its graph) between calls,
// trimmed when the call returns to the thread's budget (960 KiB by default;
// clipkit/core/workspace.hpp): small inputs do not allocate again, large ones
// leave nothing large behind.
//
// Edges whose net multiplicity is zero (a spike and its return, the shared
// edge of two holes running opposite ways) are dropped. Every other input
// edge (after splitting) is a triangle edge, including edges between two
// filled faces (winding 1 beside 2 under non-zero).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "clipkit/core/fill_rule.hpp"
#include "clipkit/core/kernel.hpp"
#include "clipkit/core/polygon.hpp"

namespace clipkit::tess {

using Triangle = std::array<std::uint32_t, 3>;

enum class TessPath : std::uint8_t { simple, touching, general };
std::string_view to_string(TessPath p);  // "simple", "touching", "general"

struct TessOptions {
  FillRule fill = FillRule::even_odd;
  // Constrained Delaunay: flip every edge that is not an input edge until no
  // vertex lies strictly inside the circumcircle of a neighbouring triangle
  // (exact in-circle test). Same vertices, same count, same region.
  bool delaunay = false;
};

template <class T>
struct Triangulation {
  std::vector<Point2<T>> vertices;
  std::vector<Triangle> triangles;
  std::size_t num_input_vertices = 0;
  TessPath path = TessPath::simple;
  std::size_t num_steiner() const { return vertices.size() - num_input_vertices; }
};

// The region of `rings` under opts.fill, triangulated.
template <Kernel K>
Triangulation<typename K::FT> triangulate(std::span<const Ring<typename K::FT>> rings,
                                          const TessOptions& opts = {});
// The rings of every polygon (outer, then holes), as written.
template <Kernel K>
Triangulation<typename K::FT> triangulate(const MultiPolygon<typename K::FT>& mp,
                                          const TessOptions& opts = {});

// The same with the kernel deduced from the coordinates (KernelFor_t).
template <class T, Kernel K = KernelFor_t<T>>
Triangulation<T> triangulate(std::span<const Ring<T>> rings, const TessOptions& opts = {}) {
  return triangulate<K>(rings, opts);
}
template <class T, Kernel K = KernelFor_t<T>>
Triangulation<T> triangulate(const MultiPolygon<T>& mp, const TessOptions& opts = {}) {
  return triangulate<K>(mp, opts);
}

// Convex pieces: each a counter-clockwise vertex index cycle (weakly convex:
// interior angles <= 180 degrees, a vertex at exactly 180 degrees is kept so
// that pieces meet without T-junctions), interiors disjoint, union the
// region. Hertel-Mehlhorn: triangulate, then delete every diagonal whose
// removal leaves both its endpoints convex; at most 4x the minimum number of
// convex pieces.
template <class T>
struct ConvexPartition {
  std::vector<Point2<T>> vertices;  // as in Triangulation
  std::vector<std::vector<std::uint32_t>> pieces;
  std::size_t num_input_vertices = 0;
  TessPath path = TessPath::simple;
};

template <Kernel K>
ConvexPartition<typename K::FT> convex_partition(std::span<const Ring<typename K::FT>> rings,
                                                 const TessOptions& opts = {});
template <Kernel K>
ConvexPartition<typename K::FT> convex_partition(const MultiPolygon<typename K::FT>& mp,
                                                 const TessOptions& opts = {});
// Hertel-Mehlhorn on an existing triangulation.
template <Kernel K>
ConvexPartition<typename K::FT> convex_partition(const Triangulation<typename K::FT>& t);
// The same three with the kernel deduced from the coordinates (KernelFor_t).
template <class T, Kernel K = KernelFor_t<T>>
ConvexPartition<T> convex_partition(std::span<const Ring<T>> rings, const TessOptions& opts = {}) {
  return convex_partition<K>(rings, opts);
}
template <class T, Kernel K = KernelFor_t<T>>
ConvexPartition<T> convex_partition(const MultiPolygon<T>& mp, const TessOptions& opts = {}) {
  return convex_partition<K>(mp, opts);
}
template <class T, Kernel K = KernelFor_t<T>>
ConvexPartition<T> convex_partition(const Triangulation<T>& t) {
  return convex_partition<K>(t);
}

// Each triangle (piece) as a one-ring polygon, counter-clockwise, in output order.
template <class T>
MultiPolygon<T> to_multipolygon(const Triangulation<T>& t) {
  MultiPolygon<T> mp;
  mp.reserve(t.triangles.size());
  for (const Triangle& tr : t.triangles)
    mp.emplace_back(Ring<T>{t.vertices[tr[0]], t.vertices[tr[1]], t.vertices[tr[2]]});
  return mp;
}
template <class T>
MultiPolygon<T> to_multipolygon(const ConvexPartition<T>& c) {
  MultiPolygon<T> mp;
  mp.reserve(c.pieces.size());
  for (const auto& piece : c.pieces) {
    Ring<T> r;
    r.reserve(piece.size());
    for (std::uint32_t i : piece) r.push_back(c.vertices[i]);
    mp.emplace_back(std::move(r));
  }
  return mp;
}

}  // namespace clipkit::tess
