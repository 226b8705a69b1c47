// Properties of the z-buffer and the 3D pipeline (raster/triangle.hpp,
// raster/pipeline.hpp):
//   - draw_triangles' image and depth plane == per pixel the fragment with
//     the nearest depth in the buffer's format, ties to the first drawn
//     (LESS) or the last drawn (LEQUAL): the documented tie rule; hence the
//     image does not depend on draw order where the nearest depth is unique;
//   - drawing on several threads (DrawOptions::threads, bands of rows) gives
//     the one-thread image and depth plane bit for bit, under every depth
//     function, format, logic op, interpolation and depth step, and the
//     nearest-fragment rule above;
//   - culling removes a polygon iff its snapped window-space signed area
//     (computed here independently, in rationals) is not positive on the
//     front side;
//   - a clipped planar mesh is watertight: a mesh covering the whole view
//     through the side planes covers every pixel exactly once; one crossing
//     the near plane covers each pixel at most once, in one run per row.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "clipkit/core/rational.hpp"
#include "clipkit/raster/framebuffer.hpp"
#include "clipkit/raster/pipeline.hpp"
#include "clipkit/raster/triangle.hpp"

namespace {

namespace ck = clipkit;
namespace raster = clipkit::raster;
using raster::DepthFormat;
using raster::DepthFunc;
using raster::Framebuffer;
using raster::Vertex;

constexpr int kSize = 24;

// Random window-space triangles on a coarse subpixel grid (bits 2) so shared
// vertices, equal depths and edge-on cases come up; depths from a small set
// half of the time (exact ties between triangles).
std::vector<Vertex> gen_triangles() {
  const int n = *rc::gen::inRange(1, 9);
  const bool coarse_z = *rc::gen::arbitrary<bool>();
  std::vector<Vertex> v(static_cast<std::size_t>(3 * n));
  for (std::size_t k = 0; k < v.size(); ++k) {
    v[k].x = *rc::gen::inRange(-8, 4 * kSize + 8);
    v[k].y = *rc::gen::inRange(-8, 4 * kSize + 8);
    v[k].z = coarse_z ? *rc::gen::inRange(0, 5) / 4.0 : *rc::gen::inRange(0, 1 << 20) / 1048576.0;
    v[k].w = 1.0f;
    v[k].attr = {static_cast<float>(k / 3 + 1) / 16.0f, 0.0f, 0.0f, 1.0f};  // triangle id
  }
  return v;
}

RC_GTEST_PROP(RasterZBuffer, image_is_the_nearest_fragment_with_the_tie_rule, ()) {
  const auto v = gen_triangles();
  const auto fmt = static_cast<DepthFormat>(*rc::gen::inRange(0, 3));
  const bool lequal = *rc::gen::arbitrary<bool>();
  std::vector<std::uint32_t> order(v.size() / 3);
  std::iota(order.begin(), order.end(), 0u);
  // A random permutation of the triangles (draw order).
  for (std::size_t k = order.size(); k > 1; --k)
    std::swap(order[k - 1], order[*rc::gen::inRange<std::size_t>(0, k)]);
  std::vector<std::uint32_t> idx;
  for (auto t : order)
    for (std::uint32_t c = 0; c < 3; ++c) idx.push_back(3 * t + c);
  raster::DrawOptions o;
  o.subpixel_bits = 2;
  o.depth_func = lequal ? DepthFunc::lequal : DepthFunc::less;
  Framebuffer fb(kSize, kSize, fmt);
  raster::draw_triangles(fb, v, idx, o);

  // Reference: every fragment, per pixel the nearest in the format's
  // values; among equal ones the first (LESS) or last (LEQUAL) drawn.
  const int bits = raster::depth_bits(fmt);
  const auto value = [&](const raster::Fragment& f) {
    return fmt == DepthFormat::float32 ? static_cast<double>(f.z)
                                       : static_cast<double>(raster::depth_to_fixed(f.zd, bits));
  };
  const double far = fmt == DepthFormat::float32 ? 1.0 : raster::depth_fixed_max(bits);
  std::vector<double> best(kSize * kSize, far);
  std::vector<raster::Rgba8> col(kSize * kSize);
  std::vector<int> count(kSize * kSize, 0);  // fragments at the nearest value
  raster::RasterOptions ro;
  ro.subpixel_bits = 2;
  for (auto t : order)
    raster::rasterize_triangle(v[3 * t], v[3 * t + 1], v[3 * t + 2], kSize, kSize, ro,
                               [&](int i, int j, const raster::Fragment& f) {
                                 const std::size_t p = static_cast<std::size_t>(j * kSize + i);
                                 const double z = value(f);
                                 if (z < best[p] || (lequal && z == best[p])) {
                                   count[p] = z < best[p] ? 1 : count[p] + 1;
                                   best[p] = z;
                                   col[p] = raster::fragment_color(f.attr);
                                 } else if (z == best[p]) {
                                   ++count[p];
                                 }
                               });
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      const std::size_t p = static_cast<std::size_t>(j * kSize + i);
      RC_ASSERT(fb.pixel(i, j) == col[p]);
      const double stored = fmt == DepthFormat::float32 ? static_cast<double>(fb.depth(i, j))
                                                        : static_cast<double>(fb.depth_fixed(i, j));
      RC_ASSERT(stored == best[p]);
    }

  // Draw order: where the nearest value is unique, reversing the order
  // changes nothing.
  std::vector<std::uint32_t> rev;
  for (auto it = order.rbegin(); it != order.rend(); ++it)
    for (std::uint32_t c = 0; c < 3; ++c) rev.push_back(3 * *it + c);
  Framebuffer fb2(kSize, kSize, fmt);
  raster::draw_triangles(fb2, v, rev, o);
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i)
      if (count[static_cast<std::size_t>(j * kSize + i)] <= 1)
        RC_ASSERT(fb2.pixel(i, j) == fb.pixel(i, j));
}

// The binned draw (screen tiles of 8-128 pixels, on 1-7 threads, each tile
// by one thread): equal, colour and depth bit for bit, to the unbinned
// one-thread loop for any options, and the z-buffer contract above holds for
// it. Framebuffers of 8-48 x 65-200 pixels, 64-160 triangles (at least
// kMinBinnedTriangles), triangles crossing tile edges, the framebuffer's
// edges and each other.
RC_GTEST_PROP(RasterZBuffer, binned_threaded_draw_is_the_unbinned_draw, ()) {
  const int w = *rc::gen::inRange(8, 48), h = *rc::gen::inRange(65, 200);
  const int n = *rc::gen::inRange(64, 160);
  const bool coarse_z = *rc::gen::arbitrary<bool>();
  const int reach = *rc::gen::inRange(4, 4 * h);  // triangle size, subpixel units
  std::vector<Vertex> v(static_cast<std::size_t>(3 * n));
  for (std::size_t k = 0; k < v.size(); k += 3) {
    const int cx = *rc::gen::inRange(-8, 4 * w + 8), cy = *rc::gen::inRange(-8, 4 * h + 8);
    for (std::size_t c = 0; c < 3; ++c) {
      v[k + c].x = cx + *rc::gen::inRange(-reach, reach + 1);
      v[k + c].y = cy + *rc::gen::inRange(-reach, reach + 1);
      v[k + c].z =
          coarse_z ? *rc::gen::inRange(0, 5) / 4.0 : *rc::gen::inRange(0, 1 << 20) / 1048576.0;
      v[k + c].w = *rc::gen::element(1.0f, 0.5f, 2.0f);
      v[k + c].attr = {static_cast<float>(k / 3 % 250 + 1) / 256.0f,
                       static_cast<float>(*rc::gen::inRange(0, 256)) / 255.0f, 0.5f, 1.0f};
    }
  }
  std::vector<std::uint32_t> idx(v.size());
  std::iota(idx.begin(), idx.end(), 0u);
  raster::DrawOptions o;
  o.subpixel_bits = 2;
  o.depth_test = *rc::gen::inRange(0, 8) != 0;
  o.depth_func = static_cast<DepthFunc>(*rc::gen::inRange(0, 8));
  o.depth_write = *rc::gen::inRange(0, 6) != 0;
  o.depth_step =
      *rc::gen::arbitrary<bool>() ? raster::DepthStep::incremental : raster::DepthStep::per_pixel;
  o.interpolation = *rc::gen::arbitrary<bool>() ? raster::Interpolation::screen
                                                : raster::Interpolation::perspective;
  o.coarse_depth = *rc::gen::inRange(0, 4) != 0;
  const auto fmt = static_cast<DepthFormat>(*rc::gen::inRange(0, 3));
  const auto op =
      *rc::gen::element(raster::LogicOp::copy, raster::LogicOp::xor_, raster::LogicOp::or_);
  auto draw = [&](unsigned threads, int bin_size, raster::Binning binning) {
    Framebuffer fb(w, h, fmt);
    fb.clear({10, 20, 30, 255});
    fb.set_logic_op(op);
    o.threads = threads;
    o.binning = binning;
    o.bin_size = bin_size;
    raster::draw_triangles(fb, v, idx, o);
    return fb;
  };
  // The unbinned one-thread loop against screen tiles of any size, on one
  // thread or several: Binning::always, or automatic, where a draw whose
  // consecutive triangles share a tile (most draws here with large tiles) is
  // unbinned on one thread and cut into whole-row bands on several.
  const Framebuffer one = draw(1, 128, raster::Binning::never);
  const Framebuffer many =
      draw(*rc::gen::element(1u, 2u, 3u, 4u, 7u), *rc::gen::element(8, 16, 24, 32, 64, 128),
           *rc::gen::element(raster::Binning::always, raster::Binning::automatic));
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      RC_ASSERT(many.pixel(i, j) == one.pixel(i, j));
      if (fmt == DepthFormat::float32)
        RC_ASSERT(std::bit_cast<std::uint32_t>(many.depth(i, j)) ==
                  std::bit_cast<std::uint32_t>(one.depth(i, j)));
      else
        RC_ASSERT(many.depth_fixed(i, j) == one.depth_fixed(i, j));
    }
  // The nearest-fragment contract directly (LESS, writes, COPY).
  if (o.depth_test && o.depth_write && op == raster::LogicOp::copy &&
      o.depth_func == DepthFunc::less && o.depth_step == raster::DepthStep::per_pixel) {
    const int bits = raster::depth_bits(fmt);
    std::vector<double> best(static_cast<std::size_t>(w * h),
                             fmt == DepthFormat::float32 ? 1.0 : raster::depth_fixed_max(bits));
    std::vector<raster::Rgba8> col(static_cast<std::size_t>(w * h), {10, 20, 30, 255});
    raster::RasterOptions ro;
    ro.subpixel_bits = 2;
    ro.interpolation = o.interpolation;
    for (std::size_t t = 0; t < v.size(); t += 3)
      raster::rasterize_triangle(
          v[t], v[t + 1], v[t + 2], w, h, ro, [&](int i, int j, const raster::Fragment& f) {
            const std::size_t p = static_cast<std::size_t>(j * w + i);
            const double z = fmt == DepthFormat::float32
                                 ? static_cast<double>(f.z)
                                 : static_cast<double>(raster::depth_to_fixed(f.zd, bits));
            if (z < best[p]) {
              best[p] = z;
              col[p] = raster::fragment_color(f.attr);
            }
          });
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
        RC_ASSERT(many.pixel(i, j) == col[static_cast<std::size_t>(j * w + i)]);
  }
}

// Culling: a polygon is culled iff the exact signed area of its snapped
// window polygon (here: the sum over its assembled triangles with culling
// off, in rationals) is negative for FrontFace::ccw / positive for cw.
RC_GTEST_PROP(RasterPipeline, culling_removes_exactly_the_back_faces, ()) {
  const int n = *rc::gen::inRange(1, 12);
  std::vector<std::array<double, 3>> pos;
  std::vector<std::vector<std::uint32_t>> polys;
  for (int k = 0; k < n; ++k) {
    std::vector<std::uint32_t> p;
    for (int c = 0; c < 3; ++c) {
      p.push_back(static_cast<std::uint32_t>(pos.size()));
      pos.push_back({*rc::gen::inRange(-300, 300) / 100.0, *rc::gen::inRange(-300, 300) / 100.0,
                     *rc::gen::inRange(-600, 100) / 100.0});
    }
    polys.push_back(p);
  }
  const std::vector<std::array<float, 4>> col(pos.size(), {1, 1, 1, 1});
  raster::PipelineOptions o;
  o.mvp = raster::perspective(70, 1, 0.25, 10);
  o.viewport = {0, 0, 32, 32, 0.0, 1.0};
  o.front = *rc::gen::arbitrary<bool>() ? raster::FrontFace::ccw : raster::FrontFace::cw;
  o.cull = raster::CullMode::none;
  o.draw.subpixel_bits = 4;
  const auto all = raster::assemble_triangles(pos, col, polys, o);
  std::vector<ck::Rational> area(polys.size());
  for (std::size_t t = 0; t < all.source.size(); ++t) {
    const auto& a = all.vertices[all.indices[3 * t]];
    const auto& b = all.vertices[all.indices[3 * t + 1]];
    const auto& c = all.vertices[all.indices[3 * t + 2]];
    area[all.source[t]] += ck::Rational(mpz_class(b.x) - a.x) * (mpz_class(c.y) - a.y) -
                           ck::Rational(mpz_class(c.x) - a.x) * (mpz_class(b.y) - a.y);
  }
  o.cull = raster::CullMode::back;
  const auto kept = raster::assemble_triangles(pos, col, polys, o);
  std::vector<bool> drawn(polys.size(), false);
  for (auto s : kept.source) drawn[s] = true;
  std::size_t culled = 0;
  for (std::size_t k = 0; k < polys.size(); ++k) {
    const bool has = std::find(all.source.begin(), all.source.end(), k) != all.source.end();
    if (!has) {
      RC_ASSERT(!drawn[k]);  // clipped away or degenerate either way
      continue;
    }
    const int s = sgn(area[k]);
    const bool front = o.front == raster::FrontFace::ccw ? s > 0 : s < 0;
    RC_ASSERT(drawn[k] == front);
    culled += !front;
  }
  RC_ASSERT(kept.stats.culled == culled);
}

// Draws a jittered planar grid mesh with XOR (colour 1) and with COPY;
// returns the XOR picture's covered count and whether XOR == COPY (no pixel
// drawn twice).
struct MeshPicture {
  Framebuffer xr{1, 1}, cp{1, 1};
};

MeshPicture draw_mesh(const raster::Mat4& mvp, const std::array<double, 3>& origin,
                      const std::array<double, 3>& du, const std::array<double, 3>& dv, int cells,
                      const std::vector<std::array<int, 2>>& jitter) {
  std::vector<std::array<double, 3>> pos;
  for (int b = 0; b <= cells; ++b)
    for (int a = 0; a <= cells; ++a) {
      const std::size_t k = pos.size();
      // Interior vertices move within their cell (the grid stays a
      // triangulation of the same planar quad).
      const bool interior = a > 0 && b > 0 && a < cells && b < cells;
      const double ja = interior ? jitter[k % jitter.size()][0] / 100.0 : 0.0;
      const double jb = interior ? jitter[k % jitter.size()][1] / 100.0 : 0.0;
      const double s = a + ja, t = b + jb;
      pos.push_back({origin[0] + s * du[0] + t * dv[0], origin[1] + s * du[1] + t * dv[1],
                     origin[2] + s * du[2] + t * dv[2]});
    }
  std::vector<std::vector<std::uint32_t>> polys;
  const auto at = [&](int a, int b) { return static_cast<std::uint32_t>(b * (cells + 1) + a); };
  for (int b = 0; b < cells; ++b)
    for (int a = 0; a < cells; ++a) {
      polys.push_back({at(a, b), at(a + 1, b), at(a + 1, b + 1)});
      polys.push_back({at(a, b), at(a + 1, b + 1), at(a, b + 1)});
    }
  const std::vector<std::array<float, 4>> col(pos.size(), {1.0f / 255, 0, 0, 0});
  raster::PipelineOptions o;
  o.mvp = mvp;
  o.viewport = {0, 0, 40, 30, 0.0, 1.0};
  o.cull = raster::CullMode::none;
  o.draw.depth_test = false;
  MeshPicture m{Framebuffer(40, 30), Framebuffer(40, 30)};
  m.xr.set_logic_op(raster::LogicOp::xor_);
  raster::draw_polygons(m.xr, pos, col, polys, o);
  raster::draw_polygons(m.cp, pos, col, polys, o);
  return m;
}

std::vector<std::array<int, 2>> gen_jitter() {
  return *rc::gen::container<std::vector<std::array<int, 2>>>(
      16, rc::gen::map(rc::gen::pair(rc::gen::inRange(-45, 46), rc::gen::inRange(-45, 46)),
                       [](std::pair<int, int> p) {
                         return std::array<int, 2>{p.first, p.second};
                       }));
}

RC_GTEST_PROP(RasterPipeline, clipped_mesh_through_the_side_planes_covers_each_pixel_once, ()) {
  // A plane in front of the eye, larger than the view, tilted at random.
  const double tilt = *rc::gen::inRange(-60, 61) / 100.0;
  const int cells = *rc::gen::inRange(2, 9);
  const double size = 60.0 / cells;
  const auto mvp = raster::perspective(60, 40.0 / 30.0, 0.5, 100) *
                   raster::rotate(*rc::gen::inRange(0, 360), 0, 0, 1);
  const auto m = draw_mesh(mvp, {-30, -30, -8 - 30 * tilt}, {size, 0, 0}, {0, size, tilt * size},
                           cells, gen_jitter());
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 40; ++i) {
      RC_ASSERT(m.xr.pixel(i, j).r == 1);  // covered, and an odd number of times ...
      RC_ASSERT(m.cp.pixel(i, j).r == 1);
    }
}

RC_GTEST_PROP(RasterPipeline, clipped_mesh_through_the_near_plane_has_no_cracks, ()) {
  // A ground plane y = -h from behind the eye to far in front: the near plane
  // (and w = 0) cut it.
  const double h = *rc::gen::inRange(20, 200) / 100.0;
  const int cells = *rc::gen::inRange(2, 9);
  const double size = 60.0 / cells;
  const auto mvp = raster::perspective(60, 40.0 / 30.0, 0.5, 100) *
                   raster::rotate(*rc::gen::inRange(-20, 21), 0, 1, 0) *
                   raster::rotate(*rc::gen::inRange(-10, 11), 1, 0, 0);
  const auto m = draw_mesh(mvp, {-30, -h, 30}, {size, 0, 0}, {0, 0, -size}, cells, gen_jitter());
  int covered = 0;
  for (int j = 0; j < 30; ++j) {
    int runs = 0;
    bool in = false;
    for (int i = 0; i < 40; ++i) {
      const bool c = m.cp.pixel(i, j).r == 1;
      RC_ASSERT(m.xr.pixel(i, j) == m.cp.pixel(i, j));  // drawn at most once
      runs += c && !in;
      in = c;
      covered += c;
    }
    RC_ASSERT(runs <= 1);  // the visible part of a plane is convex: no gap in a row
  }
  RC_ASSERT(covered > 0);
}

}  // namespace

#include "clipkit/testing/pipeline_cases.hpp"

namespace {

// Hidden-surface removal on random small scenes (the fuzz_pipeline decoder):
// the z-buffer and the painter's algorithm show the exact nearest surface
// (clipkit/testing/pipeline_cases.hpp for the precise contract).
RC_GTEST_PROP(RasterHsr, zbuffer_and_painter_show_the_exact_nearest_surface, ()) {
  const auto bytes = *rc::gen::container<std::vector<std::uint8_t>>(
      *rc::gen::inRange<std::size_t>(24, 200),
      // Uniform bytes (arbitrary<uint8_t> favours small values at small sizes).
      rc::gen::map(rc::gen::inRange(0, 256), [](int v) { return static_cast<std::uint8_t>(v); }));
  const auto scene = clipkit::testing::decode_hsr_scene(bytes);
  RC_PRE(!scene.indices.empty());
  RC_TAG(scene.through_pipeline ? "pipeline" : "window",
         scene.indices.size() / 3 > 3 ? "> 3 triangles" : "<= 3 triangles");
  const auto failure = clipkit::testing::check_hsr(scene);
  if (failure) RC_FAIL(*failure + "\n  scene: " + clipkit::testing::text_of(scene));
}

}  // namespace
