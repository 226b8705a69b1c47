// The rasterization anchors behind a library-free interface (raster_anchors.cpp
// is the only translation unit that includes Cairo's and OSMesa's headers):
//
//   CairoFill        Cairo image surface (CAIRO_FORMAT_ARGB32), CAIRO_ANTIALIAS_NONE,
//                    CAIRO_FILL_RULE_WINDING, cairo_fill of one polygon path
//   LlvmpipeTriangles  Mesa's llvmpipe through OSMesa: fixed-function GL,
//                    glOrtho window coordinates, depth test, glDrawArrays(GL_TRIANGLES)
//                    from a vertex buffer with per-vertex colour
//
// Both take clipkit's window coordinates (origin lower left, y up) and return
// their pictures bottom row first, so they compare pixel for pixel with a
// clipkit::raster::Framebuffer. Set-up, uploads and read-backs are untimed;
// only fill() / draw() belong in a timed loop.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "clipkit/core/geometry.hpp"

namespace clipkit_bench {

// ---- Cairo ----

class CairoFill {
 public:
  // One polygon (an open vertex list in window coordinates, y up), drawn into
  // a width x height surface as the path through y' = height - y (Cairo's
  // y axis points down), so that the pictures coincide. Opaque colour, the
  // default operator (OVER). Throws std::runtime_error if Cairo fails.
  CairoFill(int width, int height, std::span<const clipkit::Point2<double>> ring);
  ~CairoFill();
  CairoFill(const CairoFill&) = delete;
  CairoFill& operator=(const CairoFill&) = delete;

  // The timed call: cairo_new_path, move_to/line_to over the ring,
  // close_path, cairo_fill.
  void fill();
  // Untimed: clears the surface to transparent, fills once, and returns one
  // byte per pixel (1 = covered: the pixel is not transparent), bottom row
  // first.
  std::vector<std::uint8_t> coverage();
  static std::string version();  // cairo_version_string()

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ---- OSMesa / llvmpipe ----

// One vertex as GL gets it: window coordinates (x, y), depth z in [0, 1] (the
// window depth: glOrtho(0, w, 0, h, 0, -1) maps z to itself), and an RGBA8
// colour.
struct GlVertex {
  float x = 0, y = 0, z = 0;
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

class LlvmpipeTriangles {
 public:
  // Every three vertices are one triangle. The first construction in the
  // process sets LP_NUM_THREADS=0 (single-threaded llvmpipe: rasterization
  // in the calling thread; an existing value is kept) and
  // GALLIUM_DRIVER=llvmpipe (likewise) before creating its context:
  // OSMesaCreateContextExt(OSMESA_RGBA, 24 depth bits, no stencil, no
  // accumulation buffer), bound to a width x height RGBA8 buffer (bottom row
  // first). The vertices go into one GL_STATIC_DRAW vertex buffer
  // (interleaved; glVertexPointer(3, GL_FLOAT) and glColorPointer(4,
  // GL_UNSIGNED_BYTE)); glEnable(GL_DEPTH_TEST), glDepthFunc(GL_LESS),
  // smooth shading, no blending, no dithering. Throws std::runtime_error if
  // OSMesa or GL fails. Do not destroy one during static destruction (exit):
  // Mesa's own exit handler has torn its state down by then.
  LlvmpipeTriangles(int width, int height, std::span<const GlVertex> vertices);
  ~LlvmpipeTriangles();
  LlvmpipeTriangles(const LlvmpipeTriangles&) = delete;
  LlvmpipeTriangles& operator=(const LlvmpipeTriangles&) = delete;

  // The timed call: glClear(colour to (0, 0, 0, 0), depth to 1),
  // glDrawArrays(GL_TRIANGLES, 0, n), glFinish. Makes the context current
  // first if another anchor's context is.
  void draw();
  // Untimed: draw() once, then the colour buffer as R, G, B, A bytes per
  // pixel, bottom row first.
  std::vector<std::uint8_t> picture();
  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string renderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The 3D pipeline anchor: object-space vertices (GlVertex with x, y, z in
// object space) through GL's fixed-function transform, clipping, culling and
// depth test. Same context set-up as LlvmpipeTriangles (single-threaded
// llvmpipe, 24-bit depth).
class LlvmpipeMesh {
 public:
  // mvp: projection * model-view, row-major (clipkit's Mat4 storage), loaded
  // as the projection matrix (glLoadTransposeMatrixd, model-view identity);
  // glViewport(0, 0, width, height); glEnable(GL_CULL_FACE) with
  // glCullFace(GL_BACK) and glFrontFace(GL_CCW) when cull_back; depth test
  // GL_LESS; smooth shading. Triangles: every three indices, uploaded once
  // (GL_STATIC_DRAW vertex and element buffers).
  LlvmpipeMesh(int width, int height, const double (&mvp)[16], bool cull_back,
               std::span<const GlVertex> vertices, std::span<const std::uint32_t> indices);
  ~LlvmpipeMesh();
  LlvmpipeMesh(const LlvmpipeMesh&) = delete;
  LlvmpipeMesh& operator=(const LlvmpipeMesh&) = delete;

  // The timed call: glClear (colour (0, 0, 0, 0), depth 1), glDrawElements, glFinish.
  void draw();
  // Untimed: draw() once, then RGBA bytes per pixel, bottom row first.
  std::vector<std::uint8_t> picture();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace clipkit_bench
