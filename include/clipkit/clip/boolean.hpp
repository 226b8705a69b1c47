// Boolean operations on polygon sets: intersection, union, difference and
// symmetric difference (xor) of a subject and a clip operand, each any set of
// rings under a fill rule, with valid output in all three kernels
// (docs/ALGORITHMS.md, "Boolean operations").
//
// INPUT. Each operand is any number of rings (open vertex lists, closing edge
// implied), outer rings and holes in any orientation: self-intersecting,
// overlapping, with collinear or shared edges within and between operands,
// touching vertices, duplicate points, zero-area spikes and slivers. None of
// that is an error. The region of an operand is the set of points whose
// winding number (sum over its rings, counter-clockwise +1, rings as given)
// the operand's fill rule accepts (core/fill_rule.hpp). Under even-odd the
// orientation of a ring does not matter; under the others it does (a
// multipolygon's holes count with the orientation they are written in).
// Errors (clipkit::InvalidInput): a float coordinate that is NaN, infinite or
// outside the float kernel's domain; a fixed coordinate of -2^31; more than
// 2^32 - 2 vertices in all.
//
// OUTPUT. The region op(A, B) as polygons with holes, valid in the OGC sense:
// every ring simple; holes inside their shell; interiors of the polygons
// pairwise disjoint and connected; rings touch only at finitely many points
// (a hole touching its shell at a vertex is a separate ring, two shells
// touching at a vertex are separate polygons); in canonical form
// (core/polygon.hpp: no repeated or collinear vertices, shells
// counter-clockwise, holes clockwise, each ring from its smallest vertex,
// holes and polygons sorted). The regularized result: parts of zero area
// (an edge shared by A and B in an intersection, a spike) do not appear.
//
// KERNELS.
//   exact  the exact region; equal, vertex for vertex, to the CGAL oracle
//          (oracle/boolean_oracle.hpp).
//   fixed  snap rounding (Hobby) on the integer grid: every input vertex and
//          every crossing marks its hot pixel, edges are rerouted through the
//          hot pixels' centres, then the operation runs on the snapped
//          rings. Output valid on the grid; every output vertex within half a
//          grid unit (per coordinate) of the exact arrangement; parts
//          thinner than about a grid unit may collapse. Full int32 range,
//          exact int64/int128 intermediate arithmetic.
//   float  exact predicates on the input; when edges cross, the same snap
//          rounding on the grid 2^(E - 52), 2^E the smallest power of two >
//          the largest input magnitude (every grid value is a double; input
//          vertices with finer bits move to the grid).
//   Inputs whose edges do not cross (they may touch and overlap) are never
//   rounded: the rounded kernels then return exactly what the exact kernel
//   returns on the same coordinates.
//
// FAST PATH. Intersection with a clip operand that is one strictly convex
// ring (and a subject that is a valid polygon set, determined by the sweep)
// runs the convex-window clipper (clip/polygon_clip.hpp) on the exact kernel;
// the result is the same.
//
// THREADS AND MEMORY. Calls on different threads are independent. Each
// thread keeps working storage (the graph, the sweep's arrays, the snap
// rounding's buffers, the ring tracing's) between calls, trimmed when the call
// returns to the thread's budget: 960 KiB by default, so small operations do
// not allocate again and large ones leave nothing large behind
// (clipkit/core/workspace.hpp; KeepWorkspace keeps everything for a run of
// calls).
//
// NESTING. BooleanResult::parent[i] is the polygon one of whose holes
// directly contains polygon i (an island in a hole), or -1 at top level;
// parent_hole[i] is that hole's index in the parent's holes(), or -1.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "clipkit/core/fill_rule.hpp"
#include "clipkit/core/kernel.hpp"
#include "clipkit/core/lazy.hpp"
#include "clipkit/core/polygon.hpp"

namespace clipkit {

enum class BooleanOp : std::uint8_t { intersection, union_, difference, xor_ };

// "intersection", "union", "difference", "xor".
std::string_view to_string(BooleanOp op);
std::optional<BooleanOp> parse_boolean_op(std::string_view s);

// Whether a point in the subject region (in_a) and / or the clip region
// (in_b) is in the result.
constexpr bool boolean_keeps(BooleanOp op, bool in_a, bool in_b) {
  switch (op) {
    case BooleanOp::intersection:
      return in_a && in_b;
    case BooleanOp::union_:
      return in_a || in_b;
    case BooleanOp::difference:
      return in_a && !in_b;
    case BooleanOp::xor_:
      return in_a != in_b;
  }
  return false;
}

struct BooleanOptions {
  FillRule fill = FillRule::even_odd;  // the subject's rule (and the clip's, by default)
  std::optional<FillRule> clip_fill;   // the clip operand's own rule
  bool convex_fast_path = true;        // false: always the general machinery (tests)
  // Rounded kernels, general path: remove the bends snap rounding leaves at
  // hot pixels of crossings off the result (docs/ALGORITHMS.md, "Boolean
  // operations"); false keeps the plain snap-rounded boundary (tests).
  bool simplify_snapped = true;
  FillRule subject_rule() const { return fill; }
  FillRule clip_rule() const { return clip_fill.value_or(fill); }
};

// How the result was computed.
enum class BooleanPath : std::uint8_t {
  simple,    // no two edges meet except at shared endpoints
  touching,  // edges touch or overlap, never cross: no new points
  general,   // edges cross: exact crossings (exact) or snap rounding (fixed, float)
  convex,    // the convex-window clipper
};
std::string_view to_string(BooleanPath p);  // "simple", "touching", "general", "convex"

template <class T>
struct BooleanResult {
  MultiPolygon<T> polygons;
  std::vector<std::int32_t> parent, parent_hole;  // see NESTING above
  BooleanPath path = BooleanPath::simple;
};

template <Kernel K>
BooleanResult<typename K::FT> boolean_op(BooleanOp op,
                                         std::span<const Ring<typename K::FT>> subject,
                                         std::span<const Ring<typename K::FT>> clip,
                                         const BooleanOptions& opts = {});
// Every ring of every member (outer, then holes), as written.
template <Kernel K>
BooleanResult<typename K::FT> boolean_op(BooleanOp op, const MultiPolygon<typename K::FT>& subject,
                                         const MultiPolygon<typename K::FT>& clip,
                                         const BooleanOptions& opts = {});

// The lazy exact kernel (core/lazy.hpp; src/clip/boolean_lazy.cpp): for now
// the exact kernel's operation on the exact values of the operands, the
// result read back as lazy numbers (the same polygons, vertex for vertex).
template <>
BooleanResult<Lazy> boolean_op<LazyKernel>(BooleanOp op, std::span<const Ring<Lazy>> subject,
                                           std::span<const Ring<Lazy>> clip,
                                           const BooleanOptions& opts);
template <>
BooleanResult<Lazy> boolean_op<LazyKernel>(BooleanOp op, const MultiPolygon<Lazy>& subject,
                                           const MultiPolygon<Lazy>& clip,
                                           const BooleanOptions& opts);

// The same with the kernel deduced from the coordinates (KernelFor_t:
// double -> float, std::int32_t -> fixed, Rational -> exact), e.g.
// boolean_op(BooleanOp::intersection, a, b) for MultiPolygon<double> a, b.
template <class T, Kernel K = KernelFor_t<T>>
BooleanResult<T> boolean_op(BooleanOp op, std::span<const Ring<T>> subject,
                            std::span<const Ring<T>> clip, const BooleanOptions& opts = {}) {
  return boolean_op<K>(op, subject, clip, opts);
}
template <class T, Kernel K = KernelFor_t<T>>
BooleanResult<T> boolean_op(BooleanOp op, const MultiPolygon<T>& subject,
                            const MultiPolygon<T>& clip, const BooleanOptions& opts = {}) {
  return boolean_op<K>(op, subject, clip, opts);
}

// Open polylines against the region of `rings` under `fill`: the parts of
// each polyline inside the closed region (on its boundary counts as inside)
// and the parts outside, each part in the polyline's own direction, cut at
// every point where the polyline enters or leaves the region, consecutive
// pieces on the same side joined. Computed exactly; the fixed and float
// kernels round the constructed cut points (fixed: nearest grid unit, float:
// nearest double). Polylines with fewer than two distinct points give
// nothing.
template <class T>
using Polyline = std::vector<Point2<T>>;

template <class T>
struct PolylineClipResult {
  std::vector<Polyline<T>> inside, outside;
};

template <Kernel K>
PolylineClipResult<typename K::FT> clip_polylines(std::span<const Polyline<typename K::FT>> lines,
                                                  std::span<const Ring<typename K::FT>> rings,
                                                  FillRule fill = FillRule::even_odd);

}  // namespace clipkit
