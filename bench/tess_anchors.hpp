// The tessellate anchors behind a library-free interface: tess_anchors.cpp
// is the only translation unit that includes CGAL's triangulations and GLU's
// header, and it is compiled once in the clipkit_bench_cgal object library
// (CGAL's -frounding-math stays out of the translation units that time
// clipkit).
//
//   glu         the GLU tessellator (SGI's libtess, Mesa GLU): gluNewTess once,
//               normal (0, 0, 1), GLU_TESS_WINDING_RULE from the fill rule
//               (ODD for even-odd, NONZERO, POSITIVE, NEGATIVE); an
//               edge-flag callback, so that only independent GL_TRIANGLES
//               come out (no fans or strips); a combine callback that makes
//               a new vertex for every crossing. One run = one
//               gluTessBeginPolygon .. gluTessEndPolygon, every triangle's
//               vertex indices collected into a vector.
//   cgal_epick  CGAL::Constrained_Delaunay_triangulation_2 on Epick
//               (Exact_predicates_tag), every ring edge a constraint
//               (insert_constraints: points and index pairs, spatially
//               sorted), faces marked by nesting level (the breadth-first
//               search of CGAL's polygon-with-holes example: +1 across each
//               constrained edge from the outside), the region = odd levels
//               (even-odd). With crossings, the triangulation is wrapped in a
//               Constrained_triangulation_plus_2, which splits crossing
//               constraints at their intersections computed in doubles from
//               the input segments (Exact_predicates_tag: exact predicates,
//               rounded constructions). Even-odd only.
//
// Both take the rings as doubles (in the workloads: integers, exactly).
// Set-up is untimed; run() is the timed call. triangles() runs once more
// and returns the result for the (untimed) cross-checks.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "clipkit/core/fill_rule.hpp"
#include "clipkit/core/geometry.hpp"

namespace clipkit_bench {

using DoubleRing = std::vector<clipkit::Point2<double>>;

struct TessCounts {
  std::size_t triangles = 0;
  std::size_t vertices = 0;  // in the output: input vertices and Steiner points
};

struct TessTriangles {
  std::vector<clipkit::Point2<double>> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

class TessAnchor {
 public:
  virtual ~TessAnchor() = default;
  // Timed: one tessellation of the rings given at construction. Throws
  // std::runtime_error if the library reports an error.
  virtual TessCounts run() = 0;
  // Untimed: one tessellation, its triangles as vertex index triples.
  virtual TessTriangles triangles() = 0;
};

std::unique_ptr<TessAnchor> make_glu_anchor(std::span<const DoubleRing> rings,
                                            clipkit::FillRule rule);
// `crossings`: the rings' edges may cross (Constrained_triangulation_plus_2);
// otherwise they must not (a plain constrained Delaunay triangulation).
// Throws std::invalid_argument for a rule other than even-odd.
std::unique_ptr<TessAnchor> make_cgal_epick_anchor(std::span<const DoubleRing> rings,
                                                   clipkit::FillRule rule, bool crossings);

std::string glu_version();  // gluGetString(GLU_VERSION)

}  // namespace clipkit_bench
