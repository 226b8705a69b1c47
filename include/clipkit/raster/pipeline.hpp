// The fixed-function 3D pipeline, first part (issue 7): model-view-projection
// to clip coordinates, homogeneous frustum clipping with attributes
// (clip/polygon_homogeneous.hpp, float kernel: exact decisions, crack-free
// shared edges), perspective division, the viewport transform with the snap
// to the rasterizer's subpixel grid, back-face culling in window coordinates,
// then the triangle rasterizer (raster/triangle.hpp) with its depth test.
//
// Conventions are OpenGL's: column vectors, p_clip = M p (M = projection *
// model-view), NDC = clip.xyz / clip.w in [-1, 1]^3 after clipping, window
// x = vx + (ndc.x + 1) / 2 * vwidth, y = vy + (ndc.y + 1) / 2 * vheight,
// z = near + (ndc.z + 1) / 2 * (far - near) (glViewport, glDepthRange).
//
// Culling: the window-space polygon (vertices snapped to the subpixel grid,
// exactly what is rasterized) is front-facing iff its signed area
//   A = 1/2 * sum_i (x_i y_{i+1} - x_{i+1} y_i)   (indices mod n, the seed's formula)
// is positive for FrontFace::ccw (negative for cw); computed exactly in
// integers. A = 0 (edge-on) draws nothing (it covers no pixel centre).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "clipkit/core/geometry.hpp"
#include "clipkit/raster/framebuffer.hpp"
#include "clipkit/raster/triangle.hpp"
#include "clipkit/raster/viewport.hpp"

namespace clipkit::raster {

// A 4x4 matrix, row-major storage m[4 * row + col], acting on column vectors.
struct Mat4 {
  std::array<double, 16> m{};

  static Mat4 identity();
  double at(int row, int col) const { return m[static_cast<std::size_t>(4 * row + col)]; }
  double& at(int row, int col) { return m[static_cast<std::size_t>(4 * row + col)]; }
  friend Mat4 operator*(const Mat4& a, const Mat4& b);
  // M (x, y, z, w)^T.
  std::array<double, 4> apply(const std::array<double, 4>& v) const;
  friend bool operator==(const Mat4&, const Mat4&) = default;
};

// The OpenGL / GLU matrices (InvalidInput for degenerate arguments: l == r,
// b == t, n == f; frustum and perspective need 0 < n < f; perspective needs
// 0 < fovy < 180 degrees and aspect > 0).
Mat4 frustum(double l, double r, double b, double t, double n, double f);  // glFrustum
Mat4 ortho(double l, double r, double b, double t, double n, double f);    // glOrtho
Mat4 perspective(double fovy_degrees, double aspect, double n, double f);  // gluPerspective
Mat4 translate(double x, double y, double z);                              // glTranslated
Mat4 scale(double x, double y, double z);                                  // glScaled
Mat4 rotate(double angle_degrees, double x, double y, double z);           // glRotated
Mat4 look_at(const std::array<double, 3>& eye, const std::array<double, 3>& centre,
             const std::array<double, 3>& up);  // gluLookAt

// Viewport (glViewport, glDepthRange): raster/viewport.hpp.

enum class FrontFace : std::uint8_t { ccw, cw };
enum class CullMode : std::uint8_t { none, back, front, both };

// Sign of the seed's signed area of a window-space polygon (subpixel units):
// +1 counter-clockwise, -1 clockwise, 0 zero area. Exact (int128 sums).
int window_orientation(std::span<const Point2<std::int32_t>> pts);

// The object-space (eye-space) equivalent of the window-space test, for
// comparison: for a triangle in eye coordinates (after the model-view
// matrix, before a perspective projection whose centre is the eye-space
// origin), the sign of n . (eye - e0) with n = (e1 - e0) x (e2 - e0) and
// eye = 0: +1 when the eye sees the counter-clockwise side, -1 the other
// side, 0 edge-on. Exact (the doubles' rational values). For triangles in
// front of the eye it equals the sign of the exact (unsnapped) window-space
// signed area; snapping can change the answer only for nearly edge-on
// triangles.
int eye_space_orientation(const std::array<double, 3>& e0, const std::array<double, 3>& e1,
                          const std::array<double, 3>& e2);

struct PipelineOptions {
  Mat4 mvp = Mat4::identity();  // projection * model-view
  Viewport viewport;
  FrontFace front = FrontFace::ccw;
  CullMode cull = CullMode::back;
  // Reverse-Z: window depth near + (w - z) / (2w) * (far - near), so the near
  // plane maps to far (1 with the default range) and the far plane to near
  // (0); pair it with DepthFunc::greater and a depth buffer cleared to 0
  // (Framebuffer::clear_depth_near). With a float32 buffer this spends the
  // float's exponent range where 1/z needs it (far away); the division is
  // done in double from clip coordinates.
  bool reverse_z = false;
  DrawOptions draw;  // tie rule, subpixel bits, interpolation, depth test and function
};

struct PipelineStats {
  std::size_t polygons = 0;      // input polygons
  std::size_t clipped_away = 0;  // nothing left after frustum clipping
  std::size_t culled = 0;        // removed by the cull mode
  std::size_t degenerate = 0;    // zero window-space area (nothing to draw)
  std::size_t triangles = 0;     // triangles handed to the rasterizer
  friend bool operator==(const PipelineStats&, const PipelineStats&) = default;
};

// The window-space triangles of a mesh (see draw_polygons), ready for
// draw_triangles or a depth sort: vertices in subpixel units, triangles
// (indices[3t .. 3t + 2]) counter-clockwise or not as the polygons were,
// source[t] = the input polygon of triangle t.
struct AssembledTriangles {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<std::uint32_t> source;
  PipelineStats stats;
};

// Everything draw_polygons does before rasterization (same checks, same
// errors, with the function's name in them).
AssembledTriangles assemble_triangles(std::span<const std::array<double, 3>> positions,
                                      std::span<const std::array<float, 4>> colors,
                                      std::span<const std::vector<std::uint32_t>> polygons,
                                      const PipelineOptions& options);

// A mesh of convex polygons (each a list of at least 3 indices into the
// vertex arrays, any size; non-convex polygons are not supported: the
// clipped polygon is drawn as a fan) with object-space positions and RGBA
// colours in [0, 1]. Each polygon: transformed, clipped, divided, mapped to
// the viewport and snapped (nearest subpixel, ties to even), culled, drawn
// as a fan of triangles with the clip w kept for perspective-correct colour.
// InvalidInput (naming the polygon and index) for bad indices, non-finite
// positions, colours outside [0, 1], a viewport outside the framebuffer's
// int range or with a non-positive size, window coordinates that do not fit
// the subpixel grid's int32 range. With options.draw.threads > 1 (0: every
// hardware thread) and at least 4,096 polygons the assembly runs on that many
// threads too (the same triangles, errors and picture as on one).
PipelineStats draw_polygons(Framebuffer& fb, std::span<const std::array<double, 3>> positions,
                            std::span<const std::array<float, 4>> colors,
                            std::span<const std::vector<std::uint32_t>> polygons,
                            const PipelineOptions& options);

}  // namespace clipkit::raster
