// Triangle rasterization with edge functions (Pineda 1988), in the three
// kernels, and a fixed-point renderer with interpolated attributes and a
// depth test.
//
// COVERAGE. Exactly fill.hpp's: pixel (i, j) is covered iff the perturbed
// sample s' = (i + 1/2, j + 1/2) + (eps, +eps^2) (TieRule::bottom_left) or
// + (eps, -eps^2) (TieRule::top_left) is strictly inside the triangle, for
// either orientation; a zero-area triangle (collinear or repeated vertices)
// covers nothing. So triangle_coverage<K>(a, b, c, ...) equals
// coverage<K>({a, b, c}, ..., FillRule::nonzero) pixel for pixel.
//
// EDGE FUNCTIONS. With the vertices ordered counter-clockwise (b and c are
// swapped when orient(a, b, c) < 0), each directed edge p -> q has
//   E(x, y) = (q.x - p.x)(y - p.y) - (q.y - p.y)(x - p.x),
// positive to the left of the edge, i.e. inside. E is linear, so at the
// perturbed sample E(s') = E(s) - dy eps + sigma dx eps^2 (dx = q.x - p.x,
// dy = q.y - p.y, sigma = +1 bottom_left, -1 top_left), and the sample is
// inside the edge iff E(s) > 0, or E(s) = 0 and the edge is INCLUDED:
//   included  <=>  dy < 0, or dy = 0 and sigma dx > 0
// (dy < 0: a left edge, interior to its right; dy = 0, dx > 0: a bottom
// edge, interior above; dy = 0, dx < 0: a top edge). A vertex on the sample
// is settled by the same two edge tests. Pixel (i, j) is covered iff all three
// edges pass.
//
// KERNELS (triangle_spans / triangle_coverage):
//   fixed  int32 vertices on the subpixel grid, v / 2^subpixel_bits pixels
//          (|v| <= 2^31 - 1, 0 <= subpixel_bits <= 24). The FAST path: the
//          integer edge functions below, tiled traversal. Exact.
//   float  double vertices (FloatKernel domain). Per row and edge, the
//          first/last passing pixel is estimated in double and confirmed by
//          the exact orientation predicate (FloatKernel::diff_det_sign:
//          Shewchuk's filter, exact expansion fallback), galloping when the
//          estimate is off: every sample's sign is decided exactly.
//   exact  Rational vertices. Each edge function, scaled by the common
//          denominator, is an integer linear form a i + b j + c; each row's
//          passing pixels are a half-line found by one exact GMP division.
// On grid input (fixed v, float and exact v / 2^B) all three agree exactly.
//
// FIXED PATH. Doubled subpixel units make the samples integers for every B:
// the centre of pixel i is X = (2i + 1) 2^B, a vertex coordinate x is 2x. Let
// (i0, j0) be the lower-left pixel of the traversal box and u = i - i0,
// v = j - j0. Then, exactly,
//   4 E(s) = 2 (G + 2^(B+1) (dx v - dy u)),
//   G = dx ((2 j0 + 1) 2^B - 2 p.y) - dy ((2 i0 + 1) 2^B - 2 p.x)   (int128),
// and with q = floor(G / 2^(B+1)), rem = G - q 2^(B+1) in [0, 2^(B+1)), the
// edge test (with its tie) is the integer test
//   F(u, v) = f0 - dy u + dx v >= 0,   f0 = q - [rem == 0 and not included].
// Per pixel step F changes by -dy (x) and +dx (y), in subpixel units: the edge
// function in units of 2^B subpixel^2, with the tie folded into f0.
// Traversal box: the pixels whose sample can be covered, (2i + 1) 2^B in
// [2 xmin, 2 xmax] (same for y), clipped to the framebuffer, padded to whole
// 8x8 tiles (Wp x Hp pixels). Over the box, each F ranges over [lo, hi] with
// hi - lo = S = |dy| (Wp - 1) + |dx| (Hp - 1). Setup (int128) evaluates F at
// the box corners: hi < 0 -> nothing is covered; lo >= 0 -> the edge passes
// everywhere and is dropped (F := 0); otherwise lo < 0 <= hi, so every value
// F takes in the box has |F| <= S < 2 * 2^32 * 2^17 = 2^50: the int64 path holds
// every input (any int32 vertices, any framebuffer up to 65536^2). The int32
// path is used when S <= 2^31 - 1 for every remaining edge; a sufficient
// condition is a triangle bounding box of at most n pixels on each side with
// 2^(B+1) n (n + 7) <= 2^31 - 1, e.g. n <= 2^((30 - B) / 2) - 8: 2040 pixels at
// B = 8, 8184 at B = 4 (edges that miss the box do not count, so a triangle
// much larger than the framebuffer often qualifies too).
// Tiled traversal: per 8x8 tile, F at the tile's extreme corners rejects the
// tile (some edge < 0 on all 64 pixels) or accepts it (all edges >= 0 on all
// 64 pixels: filled with no per-pixel test); other tiles test each pixel. A
// tile row stops at the first rejected tile after a non-rejected one (the
// tiles meeting a convex region form a run). Scanline traversal (for
// comparison): every row of the box, left to right, until the run ends. Row
// traversal (what draw_triangles and the painter use): each row's run from
// the edges' bounds, floor divisions kept as quotient and remainder and
// stepped per row with no branch; int32 when S <= 2^30, int64 otherwise.
//
// Every entry point validates first (InvalidInput naming the value) and never
// throws afterwards: framebuffer size 1 .. 65536 on each side, the kernel's
// coordinate domain, subpixel_bits in [0, 24], and for vertices z in [0, 1],
// w finite and > 0, attributes finite.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "clipkit/core/kernel.hpp"
#include "clipkit/raster/fill.hpp"
#include "clipkit/raster/framebuffer.hpp"

namespace clipkit::raster {

// Fixed kernel only: how the covered pixels are found (same pixels, the same
// spans in the same order, either way).
enum class Traversal : std::uint8_t { tiled, scanline, rows };
// Fixed kernel only: int32 edge values when the range allows (see above), or
// always int64 (the same pixels either way).
enum class EdgeArithmetic : std::uint8_t { automatic, int64 };

struct TriangleOptions {
  TieRule tie = TieRule::bottom_left;
  int subpixel_bits = 8;                   // fixed kernel only: v / 2^subpixel_bits pixels, 0 .. 24
  Traversal traversal = Traversal::tiled;  // fixed kernel only
  EdgeArithmetic arithmetic = EdgeArithmetic::automatic;  // fixed kernel only
};

// The covered pixels of triangle abc in a width x height framebuffer as
// maximal spans (fill.hpp's Span), one per row at most, rows bottom-up.
template <Kernel K>
std::vector<Span> triangle_spans(const Point2<typename K::FT>& a, const Point2<typename K::FT>& b,
                                 const Point2<typename K::FT>& c, int width, int height,
                                 const TriangleOptions& options = {});
// One rasterizer per kernel, each in its own arithmetic (triangle.cpp).
template <>
std::vector<Span> triangle_spans<FloatKernel>(const Point2<double>&, const Point2<double>&,
                                              const Point2<double>&, int, int,
                                              const TriangleOptions&);
template <>
std::vector<Span> triangle_spans<FixedKernel>(const Point2<std::int32_t>&,
                                              const Point2<std::int32_t>&,
                                              const Point2<std::int32_t>&, int, int,
                                              const TriangleOptions&);
template <>
std::vector<Span> triangle_spans<ExactKernel>(const Point2<Rational>&, const Point2<Rational>&,
                                              const Point2<Rational>&, int, int,
                                              const TriangleOptions&);

// The same pixels as a CoverageMask (row-major from the bottom row, 1 = covered).
template <Kernel K>
CoverageMask triangle_coverage(const Point2<typename K::FT>& a, const Point2<typename K::FT>& b,
                               const Point2<typename K::FT>& c, int width, int height,
                               const TriangleOptions& options = {});

// The same two with the kernel deduced from the coordinates (KernelFor_t).
template <class T, Kernel K = KernelFor_t<T>>
std::vector<Span> triangle_spans(const Point2<T>& a, const Point2<T>& b, const Point2<T>& c,
                                 int width, int height, const TriangleOptions& options = {}) {
  return triangle_spans<K>(a, b, c, width, height, options);
}
template <class T, Kernel K = KernelFor_t<T>>
CoverageMask triangle_coverage(const Point2<T>& a, const Point2<T>& b, const Point2<T>& c,
                               int width, int height, const TriangleOptions& options = {}) {
  return triangle_coverage<K>(a, b, c, width, height, options);
}

// Which fixed-path arithmetic triangle_spans<FixedKernel> uses for these
// arguments: empty (nothing covered, decided in setup), int32 or int64.
enum class FixedPath : std::uint8_t { empty, int32, int64 };
FixedPath fixed_triangle_path(Point2<std::int32_t> a, Point2<std::int32_t> b,
                              Point2<std::int32_t> c, int width, int height,
                              const TriangleOptions& options = {});

// ---------------------------------------------------------------------------
// The fixed-point renderer: attributes and depth.
//
// INTERPOLATION. Every quantity f is a plane over the window, fitted through
// the three vertices: with vertex positions P_k in pixels and
//   D = (x1 - x0)(y2 - y0) - (x2 - x0)(y1 - y0)   (exact in int128, rounded once)
//   f_x = ((f1 - f0)(y2 - y0) - (f2 - f0)(y1 - y0)) / D
//   f_y = ((f2 - f0)(x1 - x0) - (f1 - f0)(x2 - x0)) / D
// f(s) = f0 + f_x (s.x - x0) + f_y (s.y - y0), i.e. the barycentric blend
// sum_k lambda_k(s) f_k with lambda_k = E_k(s) / D (E_k the edge function of
// the edge opposite vertex k). Planes are set up in double relative to the
// traversal box's first sample and evaluated directly at each sample (no
// accumulated increments).
//   screen       f(s) as above (GL's noperspective).
//   perspective  f(s) = (f/w)(s) / (1/w)(s): the planes of f_k / w_k and of
//                1 / w_k, divided per sample (GL's smooth default; equal to
//                the barycentric blend with weights lambda_k / w_k,
//                normalized). When w0 = w1 = w2 the two coincide and the
//                screen planes are used, so the results are identical.
// Depth z is always interpolated in screen space (window z is affine in
// window x, y after the perspective divide, as in GL), then clamped to [0, 1].
//
// DEPTH ALONG A SCANLINE. Two forms (DepthStep), both from the same plane:
//   per_pixel    z_i = zr + dz_du * u_i, evaluated at each sample (default);
//   incremental  the seed's form: with the triangle's plane a x + b y + c z
//                + d = 0, z changes by dz = -(a / c) dx along a row; dz_du
//                (= -a/c, one pixel) is computed once per triangle, z is
//                evaluated at the first pixel of a span as per_pixel does and
//                then accumulated, z_{k+1} = z_k + dz_du, in double.
// They differ only by the accumulated rounding: before the conversion to
// the buffer's format, at the k-th pixel after the span start (k >= 0),
//   |z_inc - z_pp| <= (k + 2) M u + (|u_0| + |u_k|) |dz_du| u,  u = 2^-53,
// with M the largest |z| on the span (<= 1 + 2^-40 at covered pixels: the
// plane's values there are vertex depths' convex combinations up to the set-up
// rounding), to first order; the tests use (1 + 2^-40) times it. After the
// conversion they differ by at most that plus one unit of the format (one
// float ulp below 1, 2^-24; one step of 2^N - 1 for fixed).
// ---------------------------------------------------------------------------

enum class DepthStep : std::uint8_t { per_pixel, incremental };

inline constexpr std::size_t kMaxVaryings = 4;

struct Vertex {
  std::int32_t x = 0, y = 0;               // window position in subpixel units (|v| <= 2^31 - 1)
  double z = 0.0;                          // window depth, [0, 1] (double: fixed32 needs > 24 bits)
  float w = 1.0f;                          // clip-space w, finite and > 0 (perspective division)
  std::array<float, kMaxVaryings> attr{};  // varyings; draw_triangles reads RGBA in [0, 1]
};

enum class Interpolation : std::uint8_t { perspective, screen };

struct RasterOptions {
  TieRule tie = TieRule::bottom_left;
  int subpixel_bits = 8;
  Interpolation interpolation = Interpolation::perspective;
  Traversal traversal = Traversal::tiled;
  EdgeArithmetic arithmetic = EdgeArithmetic::automatic;
  DepthStep depth_step = DepthStep::per_pixel;
};

// What the fragment callback receives for each covered pixel.
struct Fragment {
  float z = 0.0f;   // screen-space depth, clamped to [0, 1], rounded to float
  double zd = 0.0;  // the same before the rounding to float (what fixed formats convert)
  std::array<float, kMaxVaryings> attr{};
};

namespace detail {

// F(u, v) = f0 + a u + b v, u = i - ix0, v = j - jy0; the edge passes iff F >= 0.
struct FixedEdge {
  std::int64_t f0 = 0, a = 0, b = 0;
};

struct FixedSetup {
  int ix0 = 0, jy0 = 0, ix1 = -1, jy1 = -1;  // traversal box clipped to the framebuffer, inclusive
  int ntx = 0, nty = 0;                      // 8x8 tiles covering it
  std::array<FixedEdge, 3> edge;
  bool int32 = false;       // the int32 path is safe (and allowed)
  bool int32_rows = false;  // the int32 row traversal is safe: S <= 2^30 (and allowed)
  int128 area2 = 0;         // orient(a, b, c) of the input order, subpixel^2 units
};

// Validates nothing. False when nothing can be covered (zero area, box empty).
bool setup_fixed(Point2<std::int32_t> a, Point2<std::int32_t> b, Point2<std::int32_t> c, int width,
                 int height, TieRule tie, int subpixel_bits, EdgeArithmetic arithmetic,
                 FixedSetup& out);

// Calls fn(ctx, j, x0, x1) for each row's covered run [x0, x1), rows bottom-up.
using SpanFn = void (*)(void* ctx, int j, int x0, int x1);
void traverse_fixed(const FixedSetup& s, Traversal traversal, SpanFn fn, void* ctx);

// A plane f(u, v) = o + u * du + v * dv over the traversal box.
struct Plane {
  double o = 0, du = 0, dv = 0;
  double row(int v) const { return o + dv * v; }
};

struct VaryingSetup {
  Plane z, q;                         // q: 1 / w (perspective only)
  std::array<Plane, kMaxVaryings> f;  // f or f / w
  bool perspective = false;
};

void setup_varyings(const Vertex& v0, const Vertex& v1, const Vertex& v2, const FixedSetup& s,
                    int subpixel_bits, Interpolation interpolation, VaryingSetup& out);

// The instruction set of draw_triangles' common span loop (GL_LESS, float
// depth, per-pixel depth, writes, COPY): AVX2 (four pixels a step) when the
// CPU has it, else SSE2 (a pixel a step); the same bits either way.
// set_span_isa forces one for tests (avx2 only where the CPU has it;
// automatic restores the choice). Not thread-safe: set it between draws.
enum class SpanIsa : std::uint8_t { automatic, sse2, avx2 };
void set_span_isa(SpanIsa isa);
SpanIsa span_isa();

// InvalidInput unless DrawOptions::bin_size is a multiple of 8 in 8 .. 65536.
void check_bin_size(int bin_size);

// InvalidInput unless the vertex is in range (see the header comment).
void check_vertex(const Vertex& v, std::size_t index);
// The checks of a triangle draw (draw_triangles, the painter's calls), each
// InvalidInput naming `who` and the first bad value: a multiple of 3
// indices, every index below the vertex count, every vertex in range
// (check_vertex) and, with unit_colours, every attribute in [0, 1].
void check_triangles(const char* who, std::span<const Vertex> vertices,
                     std::span<const std::uint32_t> indices, bool unit_colours);
void check_raster_args(int width, int height, int subpixel_bits);

template <class FragmentFn>
void rasterize_unchecked(const Vertex& v0, const Vertex& v1, const Vertex& v2, int width,
                         int height, const RasterOptions& o, FragmentFn& fragment) {
  FixedSetup s;
  if (!setup_fixed({v0.x, v0.y}, {v1.x, v1.y}, {v2.x, v2.y}, width, height, o.tie, o.subpixel_bits,
                   o.arithmetic, s))
    return;
  VaryingSetup vs;
  setup_varyings(v0, v1, v2, s, o.subpixel_bits, o.interpolation, vs);
  const bool incremental = o.depth_step == DepthStep::incremental;
  auto emit = [&](int j, int x0, int x1) {
    const int v = j - s.jy0;
    const double zr = vs.z.row(v);
    std::array<double, kMaxVaryings> fr;
    for (std::size_t k = 0; k < kMaxVaryings; ++k) fr[k] = vs.f[k].row(v);
    Fragment frag;
    double zacc = zr + vs.z.du * double(x0 - s.ix0);  // incremental: z at the span start
    const double qr = vs.q.row(v);
    for (int i = x0; i < x1; ++i) {
      const double u = i - s.ix0;
      const double zu = incremental ? zacc : zr + vs.z.du * u;
      zacc += vs.z.du;
      frag.zd = std::clamp(zu, 0.0, 1.0);
      frag.z = static_cast<float>(frag.zd);
      if (vs.perspective) {
        const double inv = 1.0 / (qr + vs.q.du * u);
        for (std::size_t k = 0; k < kMaxVaryings; ++k)
          frag.attr[k] = static_cast<float>((fr[k] + vs.f[k].du * u) * inv);
      } else {
        for (std::size_t k = 0; k < kMaxVaryings; ++k)
          frag.attr[k] = static_cast<float>(fr[k] + vs.f[k].du * u);
      }
      fragment(i, j, static_cast<const Fragment&>(frag));
    }
  };
  using Emit = decltype(emit);
  traverse_fixed(
      s, o.traversal,
      [](void* ctx, int j, int x0, int x1) { (*static_cast<Emit*>(ctx))(j, x0, x1); }, &emit);
}

}  // namespace detail

// Calls fragment(int i, int j, const Fragment&) once for every covered pixel
// of the triangle (coverage as triangle_spans<FixedKernel>, with
// o.subpixel_bits), rows bottom-up, left to right in a row.
template <class FragmentFn>
void rasterize_triangle(const Vertex& v0, const Vertex& v1, const Vertex& v2, int width, int height,
                        const RasterOptions& options, FragmentFn&& fragment) {
  detail::check_raster_args(width, height, options.subpixel_bits);
  detail::check_vertex(v0, 0);
  detail::check_vertex(v1, 1);
  detail::check_vertex(v2, 2);
  detail::rasterize_unchecked(v0, v1, v2, width, height, options, fragment);
}

enum class Binning : std::uint8_t { automatic, always, never };

struct DrawOptions {
  TieRule tie = TieRule::bottom_left;
  int subpixel_bits = 8;
  Interpolation interpolation = Interpolation::perspective;
  bool depth_test = true;                  // glEnable(GL_DEPTH_TEST)
  DepthFunc depth_func = DepthFunc::less;  // glDepthFunc, compared in the buffer's format
  bool depth_write = true;                 // glDepthMask: store z of passing fragments
  DepthStep depth_step = DepthStep::per_pixel;
  // Coarse depth rejection (with depth_test, depth_func LESS, LEQUAL,
  // GREATER or GEQUAL, per-pixel depth, a float32 buffer, draws of at least
  // 32 triangles, spans of at least 16 pixels): a bound of the stored depth
  // of every 8-pixel row segment is kept (the maximum for LESS / LEQUAL, the
  // minimum for GREATER / GEQUAL, i.e. reverse-Z; computed on first use and
  // after writes); a span part none of whose fragments can pass against it
  // (LESS: smallest z >= the maximum; GREATER: largest z <= the minimum; and
  // so on) is skipped without per-pixel work. Exact: the same fragments pass
  // either way (per-pixel z is monotone along a row, so its extremes over a
  // part are at the ends). Costs width * height / 8 floats per draw.
  bool coarse_depth = true;
  // Screen tiles (sort-middle binning): a binned draw of at least 64
  // triangles is drawn tile by tile, every tile (at least bin_size x bin_size
  // pixels; tiles grow, doubled, while triangles meet more than 1.5 tiles on
  // average and 4 tiles per thread remain, or the bins would hold more than
  // about 4 entries per triangle) with the triangles that can reach it in
  // submission order, so its colour and depth stay in the cache
  // (docs/ALGORITHMS.md, binned drawing). The output is bit-identical to the
  // unbinned loop's, whatever the size, the threads and the choice.
  //   automatic  bin on several threads, and on one thread unless
  //              consecutive triangles mostly share a tile (a mesh in its
  //              own order is already cache-friendly)
  //   always     bin (draws of at least 64 triangles)
  //   never      the unbinned loop, on the calling thread only
  Binning binning = Binning::automatic;
  int bin_size = 128;  // a multiple of 8 in 8 .. 65536
  // Threads that draw the tiles (1: the calling thread only; 0: every
  // hardware thread, clipkit::resolve_jobs), one tile at a time, the tiles
  // with the most triangles first. Only binned draws use more than one
  // thread. The output is bit-identical to one thread's, whatever the count.
  unsigned threads = 0;
};

// Draws the triangles (indices[3t], indices[3t + 1], indices[3t + 2]) in order.
// Each fragment's depth is converted to the framebuffer's format (float32:
// Fragment::z; fixed: depth_to_fixed(Fragment::zd, N)). With depth_test it is
// dropped unless depth_passes(depth_func, z, stored) (when depth_test is off,
// depth is neither tested nor written, as in GL); then the
// depth written if depth_write; then the colour attr[0..3] = RGBA, clamped
// to [0, 1] and rounded as unorm8 (nearest, ties to even), written through the
// framebuffer's logic op. Validates everything first (indices.size() a
// multiple of 3, every index < vertices.size(), every vertex in range, RGBA
// attributes in [0, 1]): on InvalidInput nothing is drawn. The result is that
// of rasterize_triangle's fragments through the steps above (tiled traversal,
// automatic arithmetic); the attributes are interpolated only for fragments
// that pass the depth test, and the next row's depth and colour are
// prefetched while a row is shaded.
void draw_triangles(Framebuffer& fb, std::span<const Vertex> vertices,
                    std::span<const std::uint32_t> indices, const DrawOptions& options = {});

namespace detail {
// draw_triangles without the checks, for callers whose vertices are valid
// by construction (the pipeline's): subpixel_bits in range, indices in
// range, vertices and attributes as draw_triangles requires.
void draw_triangles_unchecked(Framebuffer& fb, std::span<const Vertex> vertices,
                              std::span<const std::uint32_t> indices, const DrawOptions& options);
}  // namespace detail

// The colour draw_triangles writes for interpolated attributes.
Rgba8 fragment_color(const std::array<float, kMaxVaryings>& attr);

}  // namespace clipkit::raster
