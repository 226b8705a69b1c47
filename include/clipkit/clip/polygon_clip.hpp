// Polygon clipping against a convex window: Sutherland-Hodgman as a pipeline
// of single-edge clippers, with exact decisions, single-rounding
// constructions, bounding-box fast paths and splitting of concave results.
//
//   clip(polygon, box [, options])             rectangle window
//   clip(polygon, convex_window [, options])   any strictly convex window
//   clip(multipolygon, window [, options])     each member polygon in turn;
//                                              overlapping members merged
//   sutherland_hodgman_stages(ring, window)    the pipeline, stage by stage
//
// Modes (PolygonClipOptions::mode):
//   split (default)  the true pieces of polygon ∩ window as a multipolygon
//                    with holes, in canonical form (core/polygon.hpp) for the
//                    exact kernel; see "Rounded kernels" below.
//   raw              what the pipeline produces: per input polygon one
//                    polygon whose rings are the pipeline's output for each
//                    input ring, in input orientation, possibly running along
//                    the window boundary with overlapping "bridge" edges
//                    (signed areas still add up to the exact area).
//
// Decisions. Every vertex that passes through the pipeline is known
// symbolically: an input vertex, a window corner, or the intersection of a
// supporting line (an input edge or a window edge) with a window edge line.
// Every in/out decision, every equality and collinearity test and every
// ordering along the window boundary is an exact predicate on the input and
// window coordinates, never on a rounded intermediate point. So the three
// kernels make identical decisions and produce the same pieces, holes and
// vertex sequences.
//
// Rounded kernels. Each output vertex is constructed once from input data
// (input edge x window edge line) with the kernel's rounding (fixed: exact,
// then nearest grid unit, ties to even; float: within 4 ulp(M), M the largest
// input magnitude involved). The fixed and float results are the exact result
// with each vertex rounded, put in canonical order; rounding may make two
// consecutive vertices coincide or a sliver collapse, and that is kept (the
// topology stays the exact one's). canonicalize() removes such leftovers.
//
// Input. Any rings, either orientation; repeated and collinear vertices,
// vertices and edges on the window boundary, zero-area rings are valid. The
// split result is the even-odd region of the polygon's rings inside the
// window, always a valid polygon set (OGC). The pipeline and the splitter
// described here run first; their pieces are tested exactly
// (is_valid_polygon_set, clip/simple_rings.hpp: rings simple, disjoint and
// properly nested, by one sweep over the pieces' vertices). Pieces fail when
// the rings cross, touch, overlap or nest wrongly inside the window (a
// bow-tie, a hole outside its shell), or when rounding made two pieces touch
// (rounded kernels). The polygon is then clipped by the Boolean machinery
// instead (boolean_op<K>(intersection, rings, window, even-odd),
// clip/boolean.hpp; PolygonPath::boolean): exact in the exact kernel (equal
// to the oracle), snap rounded in the rounded kernels with that contract
// (valid on the grid, every vertex within g/2 of the exact arrangement; a
// vertex may then lie up to g/2 outside the window). Pieces that touch at a
// single point are valid but take that route too (the test accepts no
// contact at all).
// PolygonClipOptions::assume_simple skips the test for callers that know
// their rings are simple and disjoint (a tiler clipping one valid polygon
// against many tiles); on input that breaks that promise the pieces are
// unspecified and may be invalid (never undefined behaviour).
// Members of a multipolygon are clipped one by one. The result stands for the
// union of the members' regions: when the pieces of all members together are
// not a valid set (members that overlap or touch inside the window), the
// members' pieces are merged by the Boolean union (non-zero rule over the
// pieces, whose winding number counts the members covering a point;
// exact in the exact kernel, snap rounded in the rounded kernels with the
// Boolean contract relative to those pieces). So split mode always returns
// a valid polygon set, whatever the input.
// Raw mode is the pipeline's output for any input, with no test (members'
// raw polygons listed in input order, never merged).
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "clipkit/clip/line_clip.hpp"
#include "clipkit/clip/simple_rings.hpp"
#include "clipkit/core/polygon.hpp"

namespace clipkit {

enum class PolygonClipMode : std::uint8_t { split, raw };

std::string_view to_string(PolygonClipMode m);

// Which path decided a polygon: its extent outside the window (rejected, no
// per-edge work), inside it (accepted: returned as it is, in canonical form
// for split mode), or straddling it (clipped by the pipeline).
// `boolean`: the splitter's pieces were not a valid set (see Input above):
// the Boolean intersection.
enum class PolygonPath : std::uint8_t { rejected_by_box, accepted_by_box, clipped, boolean };

std::string_view to_string(PolygonPath p);

struct PolygonClipOptions {
  PolygonClipMode mode = PolygonClipMode::split;
  bool box_fast_paths = true;   // false: always run the pipeline (for tests)
  PolygonPath* path = nullptr;  // if set, receives the path taken (one polygon)
  // Split mode: the caller vouches that the rings are simple and meet
  // nowhere, so the pieces' validity test is skipped (see Input above).
  bool assume_simple = false;
  // Exact kernel: evaluate through the lazy exact kernel (core/lazy.hpp:
  // decisions on filtered doubles, rationals only where a filter cannot
  // decide); the result is the same, vertex for vertex. false: eager
  // rationals throughout (the tests compare the two).
  bool lazy = true;
};

// Validation of a polygon's coordinates for kernel K (what, where, why).
template <Kernel K>
void validate_polygon(const Polygon<typename K::FT>& p, std::string_view where = "polygon");

// The facade: validates, then clips.
template <Kernel K>
MultiPolygon<typename K::FT> clip_polygon(const Polygon<typename K::FT>& p,
                                          const Box2<typename K::FT>& window,
                                          const PolygonClipOptions& opt = {});
template <Kernel K>
MultiPolygon<typename K::FT> clip_polygon(const Polygon<typename K::FT>& p,
                                          const ConvexWindow<K>& window,
                                          const PolygonClipOptions& opt = {});

template <class T, Kernel K = KernelFor_t<T>>
MultiPolygon<T> clip(const Polygon<T>& p, const Box2<T>& window,
                     const PolygonClipOptions& opt = {}) {
  return clip_polygon<K>(p, window, opt);
}
template <class T, Kernel K = KernelFor_t<T>>
MultiPolygon<T> clip(const Polygon<T>& p, const ConvexWindow<K>& window,
                     const PolygonClipOptions& opt = {}) {
  return clip_polygon<K>(p, window, opt);
}
// Each member clipped on its own; the pieces of all members, in canonical
// order (split mode; merged by the union where members overlap or touch, see
// "Members" above) or in input order (raw mode). opt.path is not set.
template <class T, Kernel K = KernelFor_t<T>>
MultiPolygon<T> clip(const MultiPolygon<T>& mp, const Box2<T>& window,
                     const PolygonClipOptions& opt = {});
template <class T, Kernel K = KernelFor_t<T>>
MultiPolygon<T> clip(const MultiPolygon<T>& mp, const ConvexWindow<K>& window,
                     const PolygonClipOptions& opt = {});

// The pipeline on one ring, stage by stage: element k is the ring after the
// k-th single-edge clipper (rectangle: x >= xmin, x <= xmax, y >= ymin,
// y <= ymax; convex window: its counter-clockwise edges in order). Element 0
// is the input ring itself, so there are stages + 1 elements.
template <Kernel K>
std::vector<Ring<typename K::FT>> sutherland_hodgman_stages(const Ring<typename K::FT>& r,
                                                            const Box2<typename K::FT>& window);
template <Kernel K>
std::vector<Ring<typename K::FT>> sutherland_hodgman_stages(const Ring<typename K::FT>& r,
                                                            const ConvexWindow<K>& window);

// The union of polygon sets given as pieces (every piece valid, outer rings
// counter-clockwise and holes clockwise, as clip returns them): the Boolean
// union under the non-zero rule, in canonical form. Used by clip of a
// multipolygon whose members' pieces overlap.
template <Kernel K>
MultiPolygon<typename K::FT> union_of_pieces(const MultiPolygon<typename K::FT>& pieces);

namespace detail {
// union_of_pieces computes on the pieces scaled by 2^e. Float kernel:
// constructed piece vertices may lie below the kernel's 2^-200 (a crossing
// next to an axis), which the Boolean operations reject; so the largest
// magnitude is brought to [2^100, 2^101) and values then below 2^-200 (below
// 2^-300 of the largest, far inside the kernel's 4-ulp rounding bound) are
// set to 0. Other kernels: e = 0, nothing changes. Returns e; the result is
// scaled back by 2^-e (exact). Public for the contract checker.
template <Kernel K>
int scale_for_union(MultiPolygon<typename K::FT>& pieces);
}  // namespace detail

// Compiled once in src/clip/polygon_clip.cpp for the three kernels.
#define CLIPKIT_EXTERN_POLYGON_CLIP(K)                                                           \
  extern template void validate_polygon<K>(const Polygon<K::FT>&, std::string_view);             \
  extern template MultiPolygon<K::FT> clip_polygon<K>(const Polygon<K::FT>&, const Box2<K::FT>&, \
                                                      const PolygonClipOptions&);                \
  extern template MultiPolygon<K::FT> clip_polygon<K>(                                           \
      const Polygon<K::FT>&, const ConvexWindow<K>&, const PolygonClipOptions&);                 \
  extern template std::vector<Ring<K::FT>> sutherland_hodgman_stages<K>(const Ring<K::FT>&,      \
                                                                        const Box2<K::FT>&);     \
  extern template std::vector<Ring<K::FT>> sutherland_hodgman_stages<K>(const Ring<K::FT>&,      \
                                                                        const ConvexWindow<K>&); \
  extern template MultiPolygon<K::FT> union_of_pieces<K>(const MultiPolygon<K::FT>&);            \
  extern template int detail::scale_for_union<K>(MultiPolygon<K::FT>&);
CLIPKIT_EXTERN_POLYGON_CLIP(FloatKernel)
CLIPKIT_EXTERN_POLYGON_CLIP(FixedKernel)
CLIPKIT_EXTERN_POLYGON_CLIP(ExactKernel)
CLIPKIT_EXTERN_POLYGON_CLIP(LazyKernel)
#undef CLIPKIT_EXTERN_POLYGON_CLIP

namespace detail {
// The exact kernel's polygons and members clipped through the lazy exact
// kernel (PolygonClipOptions::lazy; src/clip/polygon_clip_lazy.cpp).
MultiPolygon<Rational> clip_polygon_lazy(const Polygon<Rational>& p, const Box2<Rational>& w,
                                         const PolygonClipOptions& opt);
MultiPolygon<Rational> clip_polygon_lazy(const Polygon<Rational>& p,
                                         const ConvexWindow<ExactKernel>& w,
                                         const PolygonClipOptions& opt);
MultiPolygon<Rational> clip_each_lazy(const MultiPolygon<Rational>& mp, const Box2<Rational>& w,
                                      const PolygonClipOptions& opt);
MultiPolygon<Rational> clip_each_lazy(const MultiPolygon<Rational>& mp,
                                      const ConvexWindow<ExactKernel>& w,
                                      const PolygonClipOptions& opt);

template <Kernel K, class Window>
MultiPolygon<typename K::FT> clip_each(const MultiPolygon<typename K::FT>& mp, const Window& window,
                                       const PolygonClipOptions& opt) {
  if constexpr (kEvaluatesLazily<K>) {
    if (opt.lazy) return clip_each_lazy(mp, window, opt);
  }
  PolygonClipOptions o = opt;
  o.path = nullptr;
  auto each = [&] {
    MultiPolygon<typename K::FT> out;
    for (const auto& p : mp) {
      auto r = clip_polygon<K>(p, window, o);
      for (auto& q : r) out.push_back(std::move(q));
    }
    return out;
  };
  if (opt.mode == PolygonClipMode::raw) return each();
  if (opt.assume_simple || mp.size() < 2) return canonical_order<K>(each());
  // Every member's pieces and the members together tested by one sweep;
  // only when that fails is each member tested on its own (and sent to the
  // Boolean machinery if its own pieces fail), and the pieces merged when
  // the members still meet.
  o.assume_simple = true;
  auto out = canonical_order<K>(each());
  if (is_valid_polygon_set<K>(out)) return out;
  o.assume_simple = false;
  out = canonical_order<K>(each());
  if (is_valid_polygon_set<K>(out)) return out;
  return union_of_pieces<K>(out);
}
}  // namespace detail

template <class T, Kernel K>
MultiPolygon<T> clip(const MultiPolygon<T>& mp, const Box2<T>& window,
                     const PolygonClipOptions& opt) {
  return detail::clip_each<K>(mp, window, opt);
}
template <class T, Kernel K>
MultiPolygon<T> clip(const MultiPolygon<T>& mp, const ConvexWindow<K>& window,
                     const PolygonClipOptions& opt) {
  return detail::clip_each<K>(mp, window, opt);
}

}  // namespace clipkit
