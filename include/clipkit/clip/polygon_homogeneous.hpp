// Homogeneous frustum clipping of polygons in clip coordinates, with
// per-vertex attributes (colour, texture coordinates, any vector of doubles),
// before the perspective division: Sutherland-Hodgman (1974) with one stage
// per plane of the view volume -w <= x, y, z <= w (Blinn & Newell 1978;
// Angel, sec. 7.3-7.4). Plane k keeps d_k = w + s_k coord[k / 2] >= 0
// (kernel.hpp: plane_axis, plane_sign); the stages run k = 0..5.
//
//   clip_polygon_homogeneous<K>(polygon)            validates, then clips
//   clip_polygon_homogeneous_unchecked<K>(polygon)  assumes valid input
//   clip(polygon)                                   kernel from the coordinate type
//
// Vertices. Every vertex in the pipeline is known by where it came from
// (HVertexSource): an input vertex; an edge vertex, where input edge i (vertex
// i to vertex i + 1, cyclically) crosses plane k; or an interior vertex, where
// an edge the pipeline itself created (it runs along a clip plane, inside the
// polygon) crosses a later plane.
//
// Decisions. The side of an input or edge vertex with respect to a plane is an
// exact predicate on the INPUT coordinates (plane_side; for an edge vertex the
// sign of d_m at the exact crossing, plane_param_det), never on a rounded
// intermediate point. So which part of every input edge survives, and which
// input and edge vertices appear in which order, is the same in all three
// kernels and equals the exact segment clip (clip_homogeneous). Interior
// vertices are decided exactly on their kernel coordinates (exact kernel: the
// exact point; fixed and float: the rounded point, so a frustum corner may cut
// a polygon's interior slightly differently from the exact kernel). No epsilon
// anywhere.
//
// Constructions, canonical direction (crack-free meshes). An edge vertex is
// constructed once from the input edge's endpoints, K::hpoint(P, Q, k), which
// orders P and Q lexicographically first; it is then put exactly on every
// other plane it lies on exactly (ties at frustum edges and corners). Its
// attributes are interpolated with the parameter of the same canonical
// direction: with (P', Q') = (P, Q) in lexicographic order of the coordinates,
// t = K::hparam(P', Q', k) and a = a(P') + t (a(Q') - a(P')). Everything is a
// function of the unordered edge {P, Q} and its two attribute vectors, so two
// polygons sharing an edge (in either direction, at any position in their
// vertex lists) produce bit-identical edge vertices and attributes, and the
// clipped portion of the shared edge is the same segment from both sides. A
// closed mesh stays crack-free. Interior vertices are built the same way from
// the two pipeline vertices of their edge (K::hpoint and a canonical t).
//
// Attributes. Stored as double, vertex-major: vertex i owns attributes
// [i * attribute_count, (i + 1) * attribute_count). The interpolation is linear
// in the clip-space parameter, which is the perspective-correct interpolation
// once x, y, z and the attributes are divided by w later.
//   exact kernel: computed in exact rationals, rounded once to double at the
//                 end (correctly rounded);
//   fixed, float: double arithmetic with the kernel's double parameter; each
//                 result is clamped between the two endpoint values. For an
//                 edge vertex, |a - a*| <= 2^-50 M + 2^-1072, where a* is the
//                 exact interpolation at the exact crossing parameter and M
//                 the larger magnitude of the edge's two input values (for
//                 the fixed kernel: the crossing of the exact, unrounded edge;
//                 the vertex's coordinates are that point rounded to the
//                 grid). Interior vertices interpolate along rounded pipeline
//                 edges; they lie between the values of their edge's
//                 endpoints, hence within the range of the input values.
//
// The w > 0 guard. The six closed half-spaces imply w >= |x|, |y|, |z| >= 0,
// and w = 0 only at the 4D origin, so no separate w-plane is clipped: a
// polygon crossing w = 0 (a triangle with a vertex behind the eye) is clipped
// by the six planes alone, correctly, including intermediate pipeline vertices
// with w = 0 or w < 0 (points at or beyond infinity), which later stages cut
// away. What can remain with w = 0 is the origin itself, where the polygon's
// plane passes through the eye (e.g. an edge from a to -c a, c > 0); the
// origin is not a homogeneous point, so every output vertex at (0, 0, 0, 0) is
// removed and HPolygonClip::origin_removed is set (the output edge that
// bridges the gap has edge_on = -1). In the fixed kernel this includes
// vertices whose exact position rounds to the origin. Every output vertex has
// w > 0, in every kernel.
//
// Rounded kernels, sealing. A rounded vertex may fall outside a plane it is
// (exactly) inside of. The fixed and float kernels therefore clamp every
// output vertex into the closed volume: w := max(w, 0), then each of x, y, z
// into [-w, w]. This moves a vertex by no more than its rounding error and
// keeps the kernels' coordinate contracts (fixed: edge vertices are the exact
// ones rounded to the nearest grid unit; float: within 4 ulp(M), M the largest
// magnitude among the edge's input coordinates, like clip_homogeneous).
// Every output vertex satisfies all six planes exactly, in every kernel.
//
// Input. Any number of vertices (0, 1 and 2 are valid: the ring is closed
// implicitly), either orientation, planar or not; repeated vertices, vertices
// and edges on the planes, zero-area and self-intersecting polygons are valid.
// A non-planar polygon gets the Sutherland-Hodgman pipeline's output. The
// result may be degenerate (fewer than 3 vertices, zero area, consecutive
// equal vertices in rounded kernels, "bridge" edges along a plane for concave
// input) when the polygon only touches the volume; it is empty only when no
// point of the polygon is in the volume.
//
// Complexity: O(6 (n + c)) time and O(n + c) space for n input vertices and c
// created vertices (c <= 6 for a convex polygon; per stage, each edge adds at
// most one vertex).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "clipkit/clip/line_clip.hpp"

namespace clipkit {

// A polygon in homogeneous clip coordinates with per-vertex attributes.
template <class T>
struct HPolygon {
  std::vector<HPoint<T>> vertices;
  std::size_t attribute_count = 0;  // attributes per vertex
  std::vector<double> attributes;   // vertices.size() * attribute_count, vertex-major

  const double* attributes_of(std::size_t vertex) const {
    return attributes.data() + vertex * attribute_count;
  }
  friend bool operator==(const HPolygon&, const HPolygon&) = default;
};

enum class HVertexKind : std::uint8_t {
  input,     // an input vertex (index: its position)
  edge,      // input edge `index` (vertex index -> index + 1) crossing `plane`
  interior,  // a pipeline-made edge along a plane crossing `plane` (index: -1)
};

std::string_view to_string(HVertexKind k);

struct HVertexSource {
  HVertexKind kind = HVertexKind::input;
  std::int32_t index = -1;
  std::int32_t plane = -1;  // -1 for input vertices
  friend bool operator==(const HVertexSource&, const HVertexSource&) = default;
};

template <class T>
struct HPolygonClip {
  HPolygon<T> polygon;                // the clipped ring; no vertices: nothing remains
  std::vector<HVertexSource> source;  // per output vertex
  // Per output vertex i: the input edge that output edge (i, i + 1 mod m)
  // is part of, or -1 (it runs along a clip plane, or bridges a removed
  // origin vertex).
  std::vector<std::int32_t> edge_on;
  bool origin_removed = false;  // the w > 0 guard removed a vertex

  bool empty() const { return polygon.vertices.empty(); }
};

// Attributes must be finite with magnitude at most 2^1000 (so differences
// never overflow).
inline constexpr double kMaxAttributeMagnitude = 0x1p1000;

// InvalidInput (what, where, why) for: an attribute array whose size is not
// vertices * attribute_count, a coordinate outside the kernel's domain, a
// vertex (0, 0, 0, 0), a non-finite or too large attribute, more than
// 2^31 - 1 vertices.
template <Kernel K>
void validate_hpolygon(const HPolygon<typename K::FT>& p, std::string_view where = "polygon");

// The pipeline; precondition: validate_hpolygon<K>(p) would not throw.
template <Kernel K>
HPolygonClip<typename K::FT> clip_polygon_homogeneous_unchecked(const HPolygon<typename K::FT>& p);

// The facade: validates, then clips.
template <Kernel K>
HPolygonClip<typename K::FT> clip_polygon_homogeneous(const HPolygon<typename K::FT>& p);

template <class T, Kernel K = KernelFor_t<T>>
HPolygonClip<T> clip(const HPolygon<T>& p) {
  return clip_polygon_homogeneous<K>(p);
}

// Compiled once in src/clip/polygon_homogeneous.cpp for the three kernels.
#define CLIPKIT_EXTERN_POLYGON_HOMOGENEOUS(K)                                          \
  extern template void validate_hpolygon<K>(const HPolygon<K::FT>&, std::string_view); \
  extern template HPolygonClip<K::FT> clip_polygon_homogeneous_unchecked<K>(           \
      const HPolygon<K::FT>&);                                                         \
  extern template HPolygonClip<K::FT> clip_polygon_homogeneous<K>(const HPolygon<K::FT>&);
CLIPKIT_EXTERN_POLYGON_HOMOGENEOUS(FloatKernel)
CLIPKIT_EXTERN_POLYGON_HOMOGENEOUS(FixedKernel)
CLIPKIT_EXTERN_POLYGON_HOMOGENEOUS(ExactKernel)
#undef CLIPKIT_EXTERN_POLYGON_HOMOGENEOUS

}  // namespace clipkit
