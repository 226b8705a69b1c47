// Whether a set of rings is a clean boundary: every ring simple and no two
// rings meeting, decided exactly (a Shamos-Hoey sweep, docs/ALGORITHMS.md
// "Simple-boundary test"). The polygon clipper uses it to decide between its
// Sutherland-Hodgman splitter (which needs such a boundary for a valid
// result) and the Boolean machinery (which nodes any rings).
//
//   rings_are_simple<K>(rings [, within])
//   rings_are_simple<K>(polygon [, within])
//
// Precisely: repeated consecutive vertices (including a last vertex equal to
// the first) are ignored, and a ring left with one vertex has no edges. The
// answer is true when no two edges have a common point other than the shared
// vertex of two consecutive edges of one ring, and consecutive edges do not
// overlap (no spike). A ring of two distinct vertices overlaps itself. A
// vertex repeated anywhere else in its ring or in another ring is a contact.
//
// `within`: only edges whose extent meets the closed box are looked at (and
// only their vertices), so contacts far from a clip window cost nothing; the
// answer is then true when those edges are a clean boundary. Contacts of
// such edges outside the box still count (the test is conservative: it may
// report a contact that does not matter inside the box, never miss one that
// does).
//
// Cost O(n log n) for n looked-at vertices, O(n) scratch memory held per
// thread up to the workspace budget (core/workspace.hpp).
#pragma once

#include <span>

#include "clipkit/core/polygon.hpp"

namespace clipkit {

template <Kernel K>
bool rings_are_simple(std::span<const Ring<typename K::FT>> rings,
                      const Box2<typename K::FT>* within = nullptr);
// The rings of a polygon (outer ring and holes alike).
template <Kernel K>
bool rings_are_simple(const Polygon<typename K::FT>& p,
                      const Box2<typename K::FT>* within = nullptr);

// Every ring of every polygon.
template <Kernel K>
bool rings_are_simple(const MultiPolygon<typename K::FT>& mp,
                      const Box2<typename K::FT>* within = nullptr);

// A valid polygon set in the OGC sense, decided exactly, for results of
// clipkit: every ring at least 3 vertices, no two consecutive equal, no
// spike; all rings together simple and disjoint (rings_are_simple, so no
// touching even at a point); every hole directly inside its own polygon's
// outer ring; every outer ring outside all others or directly inside a hole.
// Cost O(n log n) plus one exact point-in-ring test per pair of rings one of
// whose extents contains the other's.
template <Kernel K>
bool is_valid_polygon_set(const MultiPolygon<typename K::FT>& mp);

#define CLIPKIT_EXTERN_SIMPLE_RINGS(K)                                                        \
  extern template bool rings_are_simple<K>(std::span<const Ring<K::FT>>, const Box2<K::FT>*); \
  extern template bool rings_are_simple<K>(const Polygon<K::FT>&, const Box2<K::FT>*);        \
  extern template bool rings_are_simple<K>(const MultiPolygon<K::FT>&, const Box2<K::FT>*);   \
  extern template bool is_valid_polygon_set<K>(const MultiPolygon<K::FT>&);
CLIPKIT_EXTERN_SIMPLE_RINGS(FloatKernel)
CLIPKIT_EXTERN_SIMPLE_RINGS(FixedKernel)
CLIPKIT_EXTERN_SIMPLE_RINGS(ExactKernel)
#undef CLIPKIT_EXTERN_SIMPLE_RINGS

}  // namespace clipkit
