// Whether a set of rings is a clean boundary: every ring simple and no two
// rings meeting, decided exactly (a Shamos-Hoey sweep, docs/ALGORITHMS.md
// section 7, "Validity check and the Boolean route"). The polygon clipper
// tests its pieces with is_valid_polygon_set and sends the polygons whose
// pieces fail to the Boolean machinery.
//
//   rings_are_simple<K>(rings | multipolygon)
//   is_valid_polygon_set<K>(multipolygon)
//
// rings_are_simple: repeated consecutive vertices (including a last vertex
// equal to the first) are ignored, and a ring left with one vertex has no
// edges. True when no two edges have a common point other than the shared
// vertex of two consecutive edges of one ring, and consecutive edges do not
// overlap (no spike). A ring of two distinct vertices overlaps itself. A
// vertex repeated anywhere else in its ring or in another ring is a contact.
//
// Method: a uniform grid of about 2n cells chooses the pairs of edges to
// test when that is cheap (short edges, few rings: O(n) work), and a
// Shamos-Hoey sweep decides otherwise; both decide with exact predicates and
// give the same answer (a property test pins it).
// Cost O(n log n) for n vertices, O(n) scratch memory held per thread up to
// a quarter of the workspace budget (core/workspace.hpp).
#pragma once

#include <span>

#include "clipkit/core/lazy.hpp"
#include "clipkit/core/polygon.hpp"

namespace clipkit {

template <Kernel K>
bool rings_are_simple(std::span<const Ring<typename K::FT>> rings);
// Every ring of every polygon (outer rings and holes alike).
template <Kernel K>
bool rings_are_simple(const MultiPolygon<typename K::FT>& mp);

// A valid polygon set in the OGC sense, decided exactly, for results of
// clipkit: every ring at least 3 vertices, no two consecutive equal, no
// spike; all rings together simple and disjoint (rings_are_simple, so no
// touching even at a point); every hole directly inside its own polygon's
// outer ring; every outer ring outside all others or directly inside a hole.
// The nesting comes from the same sweep (at a ring's smallest vertex, from
// the edge just below it), so the cost is that of rings_are_simple.
template <Kernel K>
bool is_valid_polygon_set(const MultiPolygon<typename K::FT>& mp);

// Tests: which method decides, on this thread. automatic (the default): the
// grid where cheap, the sweep otherwise; sweep: always the sweep.
enum class SimpleRingsMethod : unsigned char { automatic, sweep };
void set_simple_rings_method(SimpleRingsMethod m);

#define CLIPKIT_EXTERN_SIMPLE_RINGS(K)                                    \
  extern template bool rings_are_simple<K>(std::span<const Ring<K::FT>>); \
  extern template bool rings_are_simple<K>(const MultiPolygon<K::FT>&);   \
  extern template bool is_valid_polygon_set<K>(const MultiPolygon<K::FT>&);
CLIPKIT_EXTERN_SIMPLE_RINGS(FloatKernel)
CLIPKIT_EXTERN_SIMPLE_RINGS(FixedKernel)
CLIPKIT_EXTERN_SIMPLE_RINGS(ExactKernel)
CLIPKIT_EXTERN_SIMPLE_RINGS(LazyKernel)
#undef CLIPKIT_EXTERN_SIMPLE_RINGS

}  // namespace clipkit
