// Depth sort, the painter's algorithm of Newell, Newell and Sancha (1972), as
// the seed chapter (Angel, §7.11.7) and Foley, van Dam, Feiner and Hughes
// (§15.5) describe it, with every decision exact.
//
// INPUT. Window-space triangles, exactly what draw_triangles gets. Triangle t
// (indices 3t, 3t + 1, 3t + 2) defines the exact plane through its points
// (x / 2^B, y / 2^B, z) (B = subpixel_bits, the rational values of the ints
// and doubles): the screen-space depth the z-buffer interpolates. Larger z is
// farther. A triangle of zero area in (x, y) covers no pixel and is dropped
// (counted). depth_sort_polygons takes planar convex polygons with exact
// rational coordinates instead (the seed's configurations).
//
// ALGORITHM. The polygons are sorted by farthest depth (max z, descending).
// The polygon P at the far end is compared with every Q whose z-extent
// overlaps P's (z_max(Q) > z_min(P); equal too when both have constant
// depth, for the tie rule below) by the seed's increasingly expensive
// tests, each an exact predicate; the first that passes shows that P can be
// painted before Q (P is nowhere strictly nearer than Q on a pixel both
// cover):
//   1  the x-extents are disjoint (or touch),
//   2  the y-extents are disjoint (or touch),
//   3  every vertex of P is on the far side of Q's plane, or on it,
//   4  every vertex of Q is on the near side of P's plane, or on it,
//   5  the projections' interiors are disjoint (exact separating axis: an
//      edge line of P or Q with the other polygon on its closed outer side).
// Touching counts as disjoint: under fill.hpp's tie rule a pixel is covered
// iff the perturbed sample s' is strictly inside, and one s' strictly inside
// two convex polygons would be a common interior point. When P passes
// against every such Q it is output and removed. When all five fail, the
// reversed tests 3' (Q behind P's plane) and 4' (P in front of Q's plane) ask
// whether Q can be painted before P: if so, Q is moved ahead of P (a swap, Q
// is marked) and becomes the new P; if Q is already marked, the marked
// polygons form a cycle and one of them is split by the plane of another it
// strictly straddles (one exists: docs/ALGORITHMS.md proves it); if the
// reversed tests fail too, P and Q each straddle the other's plane
// (interpenetration or a two-polygon cycle) and P is split by Q's plane.
// A split cuts a convex polygon by a plane into two convex pieces with
// rational vertices, exactly in the original plane, whose union is exactly
// the original; the pieces go back into the sorted list. It terminates and
// the order is correct (docs/ALGORITHMS.md, "Depth sort").
//
// TIES. Where two polygons lie in the same plane (exactly) and overlap, the
// one with the lower source index is painted last, so it wins, as the
// triangle drawn first wins a tie under GL_LESS. Where different planes meet
// exactly at a pixel centre (a shared edge, a line of intersection through a
// centre) and that depth is the nearest, which of the tied surfaces the
// painter shows is unspecified (no order of whole polygons can always honour
// a per-pixel rule there).
//
// INDEX. P is compared only with the pieces that share a screen-space bin
// with it (a uniform grid over the input's (x, y) extent, cells about the size
// of an average triangle's bounding box; a piece is registered in every cell
// its box meets). A piece in no common cell has an x- or y-extent disjoint
// from P's, so test 1 or 2 would pass: the candidates are taken in list
// order, and the pieces, swaps and splits are exactly those of the full scan
// (DepthSortOptions::spatial_index = false; a test pins the equality). Only
// the counters comparisons and passed_by_test[0..1] differ: they count the
// candidates.
//
// LIMITS. The pieces a depth order needs can grow like the square of the
// input or worse (interpenetrating triangles: a random soup of large
// triangles needs about n^2 pieces), and each comparison costs exact
// arithmetic. DepthSortOptions bounds the pieces and the comparisons;
// beyond either, LimitExceeded names the limit (use the z-buffer, or raise it).
//
// EXACTNESS. Extents are compared as doubles (rounding is monotone) with an
// exact comparison when the doubles are equal; plane sides and orientations
// are evaluated in double with a derived forward error bound and decided by
// GMP rationals when the bound does not settle the sign. No epsilon decides
// anything.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "clipkit/core/rational.hpp"
#include "clipkit/raster/framebuffer.hpp"
#include "clipkit/raster/triangle.hpp"

namespace clipkit::raster {

// (x, y, z): window position in pixels, depth.
using Point3R = std::array<Rational, 3>;

struct DepthSortStats {
  std::size_t input = 0;               // triangles (polygons) given
  std::size_t dropped_degenerate = 0;  // zero area in (x, y): cover no pixel
  std::size_t swaps = 0;               // Q moved ahead of P
  std::size_t splits = 0;              // polygons cut in two by a plane
  std::size_t cycles = 0;              // of the splits: forced by a cycle of moved polygons
  std::size_t output = 0;              // pieces returned
  std::size_t comparisons = 0;         // (P, Q) pairs with overlapping z-extents tested
  // How many of those comparisons test k + 1 decided (the first that passed).
  std::array<std::size_t, 5> passed_by_test{};
};

struct DepthSortOptions {
  // Compare P only with the pieces in P's screen-space bins (see INDEX).
  bool spatial_index = true;
  // Most pieces (the non-degenerate input plus one per split, the counter
  // `output` at the end); 0: 16 * input + 65,536.
  std::size_t max_pieces = 0;
  // Most (P, Q) comparisons (the counter `comparisons`); 0: 2,048 * input +
  // 2^28 (about 6 s). LimitExceeded when the sort needs more of either.
  std::uint64_t max_comparisons = 0;
};

// A convex polygon in its source's plane (exactly), in window pixels and
// depth, with no two consecutive vertices equal, the orientation of its source.
struct PainterPiece {
  std::vector<Point3R> v;
  std::uint32_t source = 0;  // triangle index t, or polygon index
  bool whole = false;        // v is the entire source (not split)
};

// The pieces in painting order, far to near (triangle input). Validates
// first, as draw_triangles does (subpixel_bits in [0, 24], indices a multiple
// of 3 and in range, every vertex in range; colours are not read):
// InvalidInput naming the item.
std::vector<PainterPiece> depth_sort(std::span<const Vertex> vertices,
                                     std::span<const std::uint32_t> indices, int subpixel_bits,
                                     DepthSortStats* stats = nullptr,
                                     const DepthSortOptions& options = {});

// The same for planar convex polygons with exact coordinates (x, y in pixels,
// z any rational): consecutive repeated vertices are dropped; polygons with
// fewer than 3 vertices left or zero area in (x, y) are dropped (counted as
// degenerate); InvalidInput if a polygon is not planar or its projection is
// not convex (a reflex turn, a spike, or winding more than once).
std::vector<PainterPiece> depth_sort_polygons(std::span<const std::vector<Point3R>> polygons,
                                              DepthSortStats* stats = nullptr,
                                              const DepthSortOptions& options = {});

// Paints the pieces (depth_sort's output for these triangles, with
// options.subpixel_bits) in order, with no depth test. Pixels: a whole piece
// those of its triangle (the fixed traversal of draw_triangles), a split piece
// the exact scan conversion of its (x, y) ring (scan_convert<ExactKernel>,
// non-zero, options.tie); the pieces of a triangle tile it exactly, so they
// cover the triangle's pixels, each once. Colour: the source triangle's
// interpolated colour at the pixel, exactly as draw_triangles computes it
// (options.interpolation), written through the framebuffer's logic op; the
// fragment depth (per pixel, as draw_triangles with DepthStep::per_pixel) is
// stored too when options.depth_write, converted to the framebuffer's depth
// format by set_depth (depth_test, depth_func, depth_step and coarse_depth
// are ignored: no depth test). Validates everything first (as draw_triangles,
// and every piece's source and size): on InvalidInput nothing is drawn.
void draw_depth_sorted(Framebuffer& fb, std::span<const Vertex> vertices,
                       std::span<const std::uint32_t> indices, std::span<const PainterPiece> pieces,
                       const DrawOptions& options = {});

// depth_sort with options.subpixel_bits, then draw_depth_sorted (nothing is
// drawn when the sort throws).
void draw_painter(Framebuffer& fb, std::span<const Vertex> vertices,
                  std::span<const std::uint32_t> indices, const DrawOptions& options = {},
                  DepthSortStats* stats = nullptr, const DepthSortOptions& sort_options = {});

}  // namespace clipkit::raster
