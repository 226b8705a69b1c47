// Hidden-surface cases shared by fuzz_pipeline, the property tests and the
// demo report: a byte decoder for small scenes and the check of the z-buffer
// and the painter's algorithm against the exact nearest-surface oracle
// (clipkit/testing/depth_oracle.hpp), so a case found by one reproduces in all.
//
// DECODING. Byte 0 picks the kind:
//   even  window-space triangles: 1 .. 10 triangles in a 24 x 20 framebuffer,
//         vertices on the 1/4-pixel grid (subpixel_bits 2) from -1 to 25
//         pixels, shared vertices and exact depth ties frequent (depths from a
//         set of 5 or a 2^-16 grid);
//   odd   object-space triangles through the pipeline (assemble_triangles:
//         perspective camera, near plane 1/4, frustum clipping, culling of
//         back faces or none), so clipped and culled geometry is exercised.
// Every triangle gets a flat colour that identifies it (red = id + 1).
//
// CHECK (check_hsr):
//   z-buffer (draw_triangles, float32 depth, GL_LESS, cleared to 1): at every
//     pixel where the oracle's nearest surface is unique, the gap to the next
//     surface exceeds 2^-20 and so does its distance to the far value 1 (the
//     cleared depth is a surface too), the pixel shows the nearest surface
//     (or the background where nothing covers it). 2^-20 is far above the z-buffer's depth error
//     (float rounding <= 2^-25 below 1 and the double plane evaluation's
//     error, < 2^-40 for these coordinates); below it the z-buffer may show
//     either surface.
//   painter (draw_painter): at every pixel whose nearest surface is unique
//     (exactly, any gap) it shows that surface; the background where nothing
//     covers the pixel.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "clipkit/core/rational.hpp"
#include "clipkit/raster/framebuffer.hpp"
#include "clipkit/raster/painter.hpp"
#include "clipkit/raster/pipeline.hpp"
#include "clipkit/raster/triangle.hpp"
#include "clipkit/testing/depth_oracle.hpp"

namespace clipkit::testing {

struct HsrScene {
  int width = 24, height = 20, subpixel_bits = 2;
  std::vector<raster::Vertex> vertices;
  std::vector<std::uint32_t> indices;
  bool through_pipeline = false;
  raster::PipelineStats stats;  // through_pipeline only
};

namespace hsr_detail {

struct Bytes {
  std::span<const std::uint8_t> b;
  std::size_t at = 0;
  std::uint8_t next() { return at < b.size() ? b[at++] : 0; }
  bool done() const { return at >= b.size(); }
};

inline std::array<float, 4> id_colour(std::size_t t) {
  return {static_cast<float>(t + 1) / 255.0f, 0.0f, 0.0f, 1.0f};
}

}  // namespace hsr_detail

inline HsrScene decode_hsr_scene(std::span<const std::uint8_t> bytes) {
  hsr_detail::Bytes in{bytes};
  HsrScene s;
  const std::uint8_t kind = in.next();
  const std::size_t n = 1 + in.next() % 10;
  if (kind % 2 == 0) {
    const bool coarse_z = (kind & 2) != 0;
    for (std::size_t t = 0; t < n && !in.done(); ++t)
      for (int c = 0; c < 3; ++c) {
        raster::Vertex v;
        const std::uint8_t a = in.next(), b = in.next(), z0 = in.next(), z1 = in.next();
        if (a >= 250 && !s.vertices.empty()) {  // share an earlier vertex
          v = s.vertices[b % s.vertices.size()];
        } else {
          v.x = a % 105 - 4;  // -1 .. 25 pixels in quarter pixels
          v.y = b % 89 - 4;   // -1 .. 21
          v.z = coarse_z ? (z0 % 5) / 4.0 : ((z0 << 8) | z1) / 65536.0;
        }
        v.w = 1.0f;
        v.attr = hsr_detail::id_colour(t);
        s.vertices.push_back(v);
        s.indices.push_back(static_cast<std::uint32_t>(s.indices.size()));
      }
    const std::size_t whole = s.vertices.size() / 3 * 3;
    s.vertices.resize(whole);
    s.indices.resize(whole);
    for (std::size_t k = 0; k < whole; ++k) s.vertices[k].attr = hsr_detail::id_colour(k / 3);
    return s;
  }
  // Object space: coordinates in [-2, 2] x [-2, 2] x [-4, 1] (the eye at the
  // origin looking down -z, near 1/4: some triangles cross the near plane
  // and w = 0).
  s.through_pipeline = true;
  std::vector<std::array<double, 3>> pos;
  std::vector<std::array<float, 4>> col;
  std::vector<std::vector<std::uint32_t>> polys;
  for (std::size_t t = 0; t < n && !in.done(); ++t) {
    std::vector<std::uint32_t> p;
    for (int c = 0; c < 3; ++c) {
      const std::uint8_t a = in.next(), b = in.next(), z = in.next();
      p.push_back(static_cast<std::uint32_t>(pos.size()));
      pos.push_back({(a - 128) / 64.0, (b - 128) / 64.0, 1.0 - z / 51.0});
      col.push_back(hsr_detail::id_colour(t));
    }
    polys.push_back(p);
  }
  raster::PipelineOptions o;
  o.mvp = raster::perspective(70, 24.0 / 20.0, 0.25, 8);
  o.viewport = {0, 0, s.width, s.height, 0.0, 1.0};
  o.cull = (kind & 2) != 0 ? raster::CullMode::back : raster::CullMode::none;
  o.draw.subpixel_bits = s.subpixel_bits;
  const auto a = raster::assemble_triangles(pos, col, polys, o);
  s.stats = a.stats;
  // Triangle colours identify the source polygon; give each triangle its own.
  std::vector<raster::Vertex> flat;
  std::vector<std::uint32_t> idx;
  for (std::size_t t = 0; t * 3 < a.indices.size(); ++t)
    for (int c = 0; c < 3; ++c) {
      raster::Vertex v = a.vertices[a.indices[3 * t + static_cast<std::size_t>(c)]];
      v.attr = hsr_detail::id_colour(t);
      idx.push_back(static_cast<std::uint32_t>(flat.size()));
      flat.push_back(v);
    }
  s.vertices = std::move(flat);
  s.indices = std::move(idx);
  return s;
}

inline std::string text_of(const HsrScene& s) {
  std::string out = std::to_string(s.width) + "x" + std::to_string(s.height) + " bits " +
                    std::to_string(s.subpixel_bits) + (s.through_pipeline ? " (pipeline)" : "") +
                    " triangles:";
  for (std::size_t k = 0; k < s.indices.size(); ++k) {
    const auto& v = s.vertices[s.indices[k]];
    out += (k % 3 == 0 ? " [" : " ") + std::to_string(v.x) + "," + std::to_string(v.y) + "," +
           format_double(v.z) + "," + format_double(v.w) + (k % 3 == 2 ? "]" : "");
  }
  return out;
}

// The first broken contract (see the header comment), or nullopt.
inline std::optional<std::string> check_hsr(const HsrScene& s) {
  const auto oracle = nearest_surface(s.vertices, s.indices, s.width, s.height, s.subpixel_bits,
                                      raster::TieRule::bottom_left);
  raster::DrawOptions o;
  o.subpixel_bits = s.subpixel_bits;
  raster::Framebuffer zb(s.width, s.height), pb(s.width, s.height);
  raster::draw_triangles(zb, s.vertices, s.indices, o);
  raster::DepthSortStats stats;
  raster::draw_painter(pb, s.vertices, s.indices, o, &stats);
  const auto colour_of = [&](std::int32_t t) {
    if (t < 0) return raster::Rgba8{};
    return raster::fragment_color(s.vertices[s.indices[3 * static_cast<std::size_t>(t)]].attr);
  };
  for (int j = 0; j < s.height; ++j)
    for (int i = 0; i < s.width; ++i) {
      const std::size_t p = oracle.at(i, j);
      if (oracle.tied[p]) continue;
      const raster::Rgba8 want = colour_of(oracle.nearest[p]);
      const auto where = [&] {
        return " at pixel (" + std::to_string(i) + ", " + std::to_string(j) +
               "): nearest triangle " + std::to_string(oracle.nearest[p]) + " of " +
               std::to_string(oracle.covering[p]) + " covering, gap " +
               format_double(oracle.gap[p]);
      };
      if (!(pb.pixel(i, j) == want))
        return "painter shows triangle " + std::to_string(int(pb.pixel(i, j).r) - 1) + where() +
               " (splits " + std::to_string(stats.splits) + ", swaps " +
               std::to_string(stats.swaps) + ")";
      if (oracle.gap[p] > 0x1p-20 && !(zb.pixel(i, j) == want)) {
        // The cleared depth 1 is a surface too: a fragment at (or within
        // the bound of) depth 1 may fail GL_LESS against it.
        if (oracle.nearest[p] >= 0 && oracle.depth[p] > 1 - 0x1p-20) continue;
        return "z-buffer shows triangle " + std::to_string(int(zb.pixel(i, j).r) - 1) + where();
      }
    }
  return std::nullopt;
}

}  // namespace clipkit::testing
