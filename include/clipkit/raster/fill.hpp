// Polygon scan conversion: an edge table and an active edge list walked
// scanline by scanline, under the even-odd, non-zero, positive and negative
// fill rules, for any set of rings (holes, self-intersections, overlaps,
// repeated and collinear vertices, zero-area rings).
//
// COVERAGE. Window coordinates (origin lower left). Pixel (i, j) is covered
// iff its sample s = (i + 1/2, j + 1/2) is inside under the fill rule, where
// the winding number w(s) is the sum over rings of the ring's winding number
// around s (counter-clockwise +1), taken with the rings as given (a hole is a
// hole under non-zero when it runs the other way, as in SVG and PostScript).
//
// TIE RULE. A sample exactly on an edge or at a vertex is settled by moving it
// infinitesimally: s' = s + (eps, eps^2) (TieRule::bottom_left, the default)
// or s' = s + (eps, -eps^2) (TieRule::top_left), eps > 0 infinitesimal; s' is
// never on an edge, so w(s') is always defined. Consequences: a pixel whose
// centre is on the shared edge of two abutting polygons goes to exactly one of
// them (the winding numbers add), so a tiling fills each pixel once; for a
// triangle it is the classic edge rule:
//   bottom_left  includes left edges (interior to the right of a non-horizontal
//                edge) and bottom edges (horizontal, interior above), and a
//                vertex when both its edges are included: what Mesa's
//                llvmpipe does in OpenGL's lower-left-origin window
//                coordinates (measured through OSMesa, docs/ALGORITHMS.md);
//   top_left     includes left edges and top edges: Direct3D's "top-left"
//                rule read in y-up coordinates (equivalently OpenGL's rule
//                for a framebuffer stored top row first).
// Scanline form of the rule: a non-horizontal edge from y_lo to y_hi (y_lo <
// y_hi) meets row j iff y_lo <= j + 1/2 < y_hi (bottom_left) or y_lo < j + 1/2
// <= y_hi (top_left); horizontal edges never do; its crossing x counts for
// pixel i iff x <= i + 1/2, so the first pixel right of it is
// ceil(x - 1/2).
//
// KERNELS. Coordinates are the kernel's (core/kernel.hpp):
//   exact  rationals, exact crossings;
//   float  doubles, the crossing x stepped incrementally in double and every
//          pixel boundary it decides confirmed by the exact orientation
//          predicate (binary search when the estimate is off), so the
//          coverage is exactly that of the double input;
//   fixed  int32 on the subpixel grid, v / 2^subpixel_bits pixels, |v| <=
//          2^31 - 1 (the fixed kernel's range: -2^31 is InvalidInput); the
//          crossing is stepped as an integer quotient and remainder (no
//          division per row), exact. Input snapped to that grid is the
//          fixed kernel's contract, so on grid input all three kernels agree
//          pixel for pixel.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "clipkit/core/fill_rule.hpp"
#include "clipkit/core/kernel.hpp"
#include "clipkit/core/polygon.hpp"
#include "clipkit/raster/framebuffer.hpp"

namespace clipkit::raster {

using ::clipkit::FillRule;
using ::clipkit::fills;
using ::clipkit::parse_fill_rule;
using ::clipkit::to_string;  // FillRule (core/fill_rule.hpp); TieRule below

enum class TieRule : std::uint8_t { bottom_left, top_left };

// "bottom-left", "top-left".
std::string_view to_string(TieRule r);
std::optional<TieRule> parse_tie_rule(std::string_view s);

struct FillOptions {
  FillRule fill = FillRule::nonzero;
  TieRule tie = TieRule::bottom_left;
  // Fixed kernel only: a coordinate v is v / 2^subpixel_bits pixels, 0 <=
  // subpixel_bits <= FixedKernel::kMaxFracBits (24). Default 8, as GL hardware.
  int subpixel_bits = 8;
  // Threads (1: the calling thread; 0: every hardware thread,
  // clipkit::resolve_jobs). With more than one, and at least 128 rows and 512
  // edges, the rows are cut into bands (about 4 per thread, at least 16 rows
  // each), each scan-converted by one thread with the edges that meet it,
  // their crossing steppers set up at the band's first row (exact in every
  // kernel: the same crossings as stepping there). The result is the same
  // for any count (docs/ALGORITHMS.md, scan conversion in bands).
  unsigned threads = 0;
};

// A run of covered pixels (x0 .. x1 - 1) in row y; 0 <= x0 < x1 <= width.
struct Span {
  std::int32_t y = 0, x0 = 0, x1 = 0;
  friend bool operator==(const Span&, const Span&) = default;
};

// One pixel per byte, row-major from the bottom row (row j at j * width),
// 1 = covered, 0 = not: the format the coverage oracle returns.
using CoverageMask = std::vector<std::uint8_t>;

// The spans of the covered pixels inside the width x height framebuffer
// (1 <= width, height <= 65536), rows bottom-up, each row's spans left to
// right, disjoint and not adjacent (maximal). Every vertex is checked against
// the kernel's domain first (InvalidInput naming the ring and vertex).
template <Kernel K>
std::vector<Span> scan_convert(std::span<const Ring<typename K::FT>> rings, int width, int height,
                               const FillOptions& options = {});

template <Kernel K>
CoverageMask coverage(std::span<const Ring<typename K::FT>> rings, int width, int height,
                      const FillOptions& options = {});

// Writes colour c through the framebuffer's logic op into every covered
// pixel (each exactly once).
template <Kernel K>
void fill_rings(Framebuffer& fb, std::span<const Ring<typename K::FT>> rings, Rgba8 c,
                const FillOptions& options = {});

// The same three with the kernel deduced from the coordinates (KernelFor_t:
// double -> float, std::int32_t -> fixed, Rational -> exact).
template <class T, Kernel K = KernelFor_t<T>>
std::vector<Span> scan_convert(std::span<const Ring<T>> rings, int width, int height,
                               const FillOptions& options = {}) {
  return scan_convert<K>(rings, width, height, options);
}
template <class T, Kernel K = KernelFor_t<T>>
CoverageMask coverage(std::span<const Ring<T>> rings, int width, int height,
                      const FillOptions& options = {}) {
  return coverage<K>(rings, width, height, options);
}
template <class T, Kernel K = KernelFor_t<T>>
void fill_rings(Framebuffer& fb, std::span<const Ring<T>> rings, Rgba8 c,
                const FillOptions& options = {}) {
  fill_rings<K>(fb, rings, c, options);
}

namespace detail {
// Tests only (not thread-safe): the smallest fill (rows, edges) that is cut
// into bands on several threads; the defaults are 128 and 512.
void set_fill_band_limits(int min_rows, std::size_t min_edges);
}  // namespace detail

}  // namespace clipkit::raster
