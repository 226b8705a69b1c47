// Chapter 5 of the demo report: the 3D pipeline and hidden-surface removal.
// A cube seen from a corner stage by stage (object, clip, NDC, window,
// snapped) with culling; the built-in scene through the z-buffer and the
// painter's algorithm; a cyclic overlap that forces a split; depth precision
// near and far in each depth format, with and without reverse-Z; the
// incremental scanline depth; and the agreement of both hidden-surface
// methods with the exact nearest-surface oracle on random scenes. Writes
// DIR/pipeline-*.png.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "cases.hpp"
#include "clipkit/core/rational.hpp"
#include "clipkit/raster/painter.hpp"
#include "clipkit/raster/pipeline.hpp"
#include "clipkit/raster/scene.hpp"
#include "clipkit/testing/depth_oracle.hpp"
#include "clipkit/testing/pipeline_cases.hpp"
#include "report.hpp"

namespace clipkit::cli {
namespace {

std::string fmt(double v, int digits = 4) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

raster::Mat4 camera_matrix(const raster::Camera& c, double fov, double aspect, double n, double f) {
  return raster::perspective(fov, aspect, n, f) * raster::look_at(c.eye, c.target, c.up);
}

// ---- 1. the cube, stage by stage ----

void cube_section(Report& r, const DemoOptions& opt, const std::string& n) {
  std::string& h = r.html();
  const raster::Mesh cube = raster::make_cube(1.0);
  raster::ShadeOptions so;
  so.shading = raster::Shading::flat;
  const raster::ShadedMesh sm = raster::shade(cube, so);
  raster::PipelineOptions o;
  const raster::Camera cam{{3.0, 2.5, 4.0}, {0, 0, 0}, {0, 1, 0}};
  o.mvp = camera_matrix(cam, 40, 4.0 / 3.0, 1.0, 20.0);
  o.viewport = {0, 0, 160, 120, 0.0, 1.0};
  h += "<h3>" + n +
       ".1 Stage by stage: a cube seen from a corner</h3>\n"
       "<p>The cube [&minus;1, 1]&sup3; (six quads, counter-clockwise seen from outside, flat "
       "Lambert shading) with <code>gluPerspective(40, 4/3, 1, 20)</code> and "
       "<code>gluLookAt((3, 2.5, 4), (0, 0, 0), (0, 1, 0))</code> into a 160&times;120 "
       "viewport. Each corner goes through M = P&middot;V to clip coordinates "
       "(x, y, z, w), is kept if &minus;w &le; x, y, z &le; w (exact comparisons of the "
       "doubles; a polygon with a corner outside is clipped in homogeneous coordinates before "
       "the division), divided by w (NDC), mapped to the window (glViewport, glDepthRange(0, "
       "1)) and snapped to the rasterizer's 1/256-pixel grid (nearest, ties to even). The "
       "table shows the corners.</p>\n<table><tr><th>corner</th><th>object</th><th>clip (x, y, "
       "z, w)</th><th>NDC</th><th>window (x, y, z)</th><th>snapped (1/256 px)</th></tr>\n";
  const double corners[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  for (int k = 0; k < 8; ++k) {
    const auto* p = corners[k];
    const auto c = o.mvp.apply({p[0], p[1], p[2], 1.0});
    const double nx = c[0] / c[3], ny = c[1] / c[3], nz = c[2] / c[3];
    const double wx = (nx + 1) * 0.5 * 160, wy = (ny + 1) * 0.5 * 120, wz = (nz + 1) * 0.5;
    h += "<tr><td>" + std::to_string(k) + "</td><td>(" + fmt(p[0]) + ", " + fmt(p[1]) + ", " +
         fmt(p[2]) + ")</td><td>(" + fmt(c[0]) + ", " + fmt(c[1]) + ", " + fmt(c[2]) + ", " +
         fmt(c[3]) + ")</td><td>(" + fmt(nx) + ", " + fmt(ny) + ", " + fmt(nz) + ")</td><td>(" +
         fmt(wx, 5) + ", " + fmt(wy, 5) + ", " + fmt(wz, 6) + ")</td><td>(" +
         std::to_string(static_cast<long>(std::nearbyint(wx * 256))) + ", " +
         std::to_string(static_cast<long>(std::nearbyint(wy * 256))) + ")</td></tr>\n";
  }
  h += "</table>\n";
  raster::Framebuffer fb(160, 120);
  fb.clear({24, 24, 32, 255});
  const raster::PipelineStats st =
      raster::draw_polygons(fb, sm.positions, sm.colors, sm.polygons, o);
  o.cull = raster::CullMode::front;
  raster::Framebuffer back(160, 120);
  back.clear({24, 24, 32, 255});
  const raster::PipelineStats st2 =
      raster::draw_polygons(back, sm.positions, sm.colors, sm.polygons, o);
  h += "<div class=\"grid\">" +
       figure(png_svg(opt, "pipeline-cube.png", fb, 320, 240),
              "pipeline-cube.png: back faces culled (the seed's signed area of the snapped "
              "window polygon, exact): " +
                  std::to_string(st.polygons) + " faces, " + std::to_string(st.culled) +
                  " culled, " + std::to_string(st.triangles) + " triangles drawn") +
       figure(png_svg(opt, "pipeline-cube-front.png", back, 320, 240),
              "pipeline-cube-front.png: front faces culled instead: the three far faces, seen "
              "from inside (" +
                  std::to_string(st2.culled) + " culled)") +
       "</div>\n";
  AgreementRow row;
  row.check = "cube from a corner / exactly three faces drawn";
  row.kernel = "float";
  row.algorithm = "signed-area culling";
  row.checked = 1;
  row.status_mismatches = (st.culled == 3 && st.triangles == 6 && st2.culled == 3) ? 0 : 1;
  r.add_agreement(row);
}

// ---- 2. the built-in scene: z-buffer and painter ----

struct SceneImages {
  raster::AssembledTriangles tris;
  raster::Framebuffer zbuf{1, 1}, paint{1, 1};
  raster::DepthSortStats stats;
};

SceneImages render_scene(int w, int hgt) {
  const raster::Mesh scene = raster::builtin_scene();
  const raster::ShadedMesh sm = raster::shade(scene, {});
  raster::PipelineOptions o;
  o.mvp = camera_matrix(raster::builtin_camera(), 45, double(w) / hgt, 1.0, 30.0);
  o.viewport = {0, 0, w, hgt, 0.0, 1.0};
  SceneImages s{raster::assemble_triangles(sm.positions, sm.colors, sm.polygons, o),
                raster::Framebuffer(w, hgt),
                raster::Framebuffer(w, hgt),
                {}};
  s.zbuf.clear({20, 24, 40, 255});
  s.paint.clear({20, 24, 40, 255});
  raster::draw_triangles(s.zbuf, s.tris.vertices, s.tris.indices, o.draw);
  raster::draw_painter(s.paint, s.tris.vertices, s.tris.indices, o.draw, &s.stats);
  return s;
}

void scene_section(Report& r, const DemoOptions& opt, const std::string& n) {
  std::string& h = r.html();
  const int w = 320, hgt = 240;
  SceneImages s = render_scene(w, hgt);
  // Classify the pixels where the two differ by the exact oracle.
  const auto oracle = testing::nearest_surface(s.tris.vertices, s.tris.indices, w, hgt, 8,
                                               raster::TieRule::bottom_left);
  long differ = 0, tied = 0, near_tied = 0, unexplained = 0;
  for (int j = 0; j < hgt; ++j)
    for (int i = 0; i < w; ++i) {
      if (s.zbuf.pixel(i, j) == s.paint.pixel(i, j)) continue;
      ++differ;
      const std::size_t p = oracle.at(i, j);
      if (oracle.tied[p])
        ++tied;
      else if (oracle.gap[p] <= 0x1p-20)
        ++near_tied;
      else
        ++unexplained;
    }
  h +=
      "<h3>" + n +
      ".2 The built-in scene: z-buffer and painter's algorithm</h3>\n"
      "<p>The built-in scene (<code>clipkit render</code> with no file: a checkered ground, a "
      "cube, an icosphere and a torus; Gouraud shading from a directional light), " +
      std::to_string(s.tris.stats.polygons) + " polygons, of which " +
      std::to_string(s.tris.stats.culled) + " are culled and " +
      std::to_string(s.tris.stats.clipped_away) + " clipped away; " +
      std::to_string(s.tris.stats.triangles) +
      " triangles drawn twice: by the z-buffer (float depth, GL_LESS) and by the painter's "
      "algorithm (depth sort far to near with the seed's five tests, exact, then painted "
      "with no depth test). Depth sort: " +
      std::to_string(s.stats.comparisons) +
      " comparisons (pairs sharing a screen-space bin with overlapping z-extents), decided "
      "by tests 1&ndash;5: " +
      std::to_string(s.stats.passed_by_test[0]) + ", " + std::to_string(s.stats.passed_by_test[1]) +
      ", " + std::to_string(s.stats.passed_by_test[2]) + ", " +
      std::to_string(s.stats.passed_by_test[3]) + ", " + std::to_string(s.stats.passed_by_test[4]) +
      "; " + std::to_string(s.stats.swaps) + " swaps, " + std::to_string(s.stats.splits) +
      " splits, " + std::to_string(s.stats.output) + " pieces painted.</p>\n";
  h += "<div class=\"grid\">" +
       figure(png_svg(opt, "pipeline-zbuffer.png", s.zbuf, w, hgt),
              "pipeline-zbuffer.png: z-buffer") +
       figure(png_svg(opt, "pipeline-painter.png", s.paint, w, hgt),
              "pipeline-painter.png: painter's algorithm") +
       "</div>\n<p>The pictures differ in " + std::to_string(differ) + " of " +
       std::to_string(w * hgt) + " pixels: " + std::to_string(tied) +
       " where two surfaces have exactly the same depth at the pixel centre (a shared edge "
       "or vertex; no order of whole polygons can honour GL_LESS's first-drawn rule there), " +
       std::to_string(near_tied) +
       " where the exact depths differ by less than 2<sup>&minus;20</sup> (below the float "
       "z-buffer's resolution), and " +
       std::to_string(unexplained) + " otherwise (must be 0).</p>\n";
  AgreementRow row;
  row.check = "built-in scene / painter == z-buffer where depths are not tied";
  row.kernel = "fixed";
  row.algorithm = "depth sort + z-buffer";
  row.checked = 1;
  row.status_mismatches = unexplained > 0 ? 1 : 0;
  if (unexplained > 0)
    row.examples.push_back(std::to_string(unexplained) + " pixels differ with untied depths");
  r.add_agreement(row);

  // The incremental scanline depth on the same scene.
  raster::DrawOptions inc;
  inc.depth_step = raster::DepthStep::incremental;
  raster::Framebuffer zi(w, hgt);
  zi.clear({20, 24, 40, 255});
  raster::draw_triangles(zi, s.tris.vertices, s.tris.indices, inc);
  long pix = 0, depth_diff = 0;
  double max_ulps = 0;
  for (int j = 0; j < hgt; ++j)
    for (int i = 0; i < w; ++i) {
      pix += !(zi.pixel(i, j) == s.zbuf.pixel(i, j));
      const float a = zi.depth(i, j), b = s.zbuf.depth(i, j);
      if (a != b) {
        ++depth_diff;
        max_ulps =
            std::max(max_ulps, std::fabs(double(a) - double(b)) /
                                   double(std::nextafter(std::max(a, b), 2.0f) - std::max(a, b)));
      }
    }
  h += "<p><b>Incremental depth.</b> The same scene with the seed's scanline form (z "
       "stepped by &Delta;z = &minus;(a/c)&middot;&Delta;x per pixel, computed once per "
       "triangle, instead of evaluating the plane at every pixel): " +
       std::to_string(depth_diff) + " stored depths differ from the per-pixel ones, by at most " +
       fmt(max_ulps, 3) + " float ulp; " + std::to_string(pix) +
       " pixels show a different surface. The bound (raster/triangle.hpp) is (k + 2)&middot;u "
       "+ a slope term in double before the rounding to float, k pixels into a span; the "
       "property tests check it per fragment.</p>\n";
}

// ---- 3. a cyclic overlap ----

void cyclic_section(Report& r, const DemoOptions& opt, const std::string& n) {
  std::string& h = r.html();
  // Three triangles whose pairwise orders form a cycle (each pair can be
  // ordered by a plane test, the three orders cannot all hold; pinned in
  // tests/unit/test_raster_painter.cpp), scaled by 2 into a 64 x 64 window.
  testing::HsrScene s;
  s.width = 64;
  s.height = 64;
  s.subpixel_bits = 2;
  const std::array<std::array<double, 3>, 9> v = {{{2, 12, 0.6},
                                                   {5, 8, 0.7},
                                                   {30, 17, 0.4},
                                                   {9, 4, 0.1},
                                                   {3, 7, 0.3},
                                                   {7, 26, 0.6},
                                                   {0, 26, 0.3},
                                                   {28, 11, 0.6},
                                                   {15, 25, 0.7}}};
  const std::array<std::array<float, 4>, 3> col = {
      {{0.9f, 0.3f, 0.2f, 1}, {0.2f, 0.8f, 0.3f, 1}, {0.3f, 0.4f, 0.95f, 1}}};
  for (std::size_t k = 0; k < v.size(); ++k) {
    raster::Vertex x;
    x.x = static_cast<std::int32_t>(v[k][0] * 8);  // 2 x scale, 4 subpixels per pixel
    x.y = static_cast<std::int32_t>(v[k][1] * 8);
    x.z = v[k][2];
    x.attr = col[k / 3];
    s.vertices.push_back(x);
    s.indices.push_back(static_cast<std::uint32_t>(k));
  }
  raster::DrawOptions o;
  o.subpixel_bits = 2;
  raster::Framebuffer zb(64, 64), pb(64, 64);
  zb.clear({255, 255, 255, 255});
  pb.clear({255, 255, 255, 255});
  raster::draw_triangles(zb, s.vertices, s.indices, o);
  raster::DepthSortStats st;
  raster::draw_painter(pb, s.vertices, s.indices, o, &st);
  long differ = 0;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) differ += !(zb.pixel(i, j) == pb.pixel(i, j));
  h += "<h3>" + n +
       ".3 A cyclic overlap forces a split</h3>\n"
       "<p>Three triangles, each in front of the next where they overlap: every pair can "
       "be ordered, but the three orders form a cycle, so no order of the whole triangles "
       "paints them correctly. The depth sort finds the cycle (a polygon asked to move ahead "
       "a second time) and cuts one by the plane of another, exactly (rational vertices in "
       "the original plane); the pieces go back into the list. Here: " +
       std::to_string(st.swaps) + " swaps, " + std::to_string(st.splits) + " splits (" +
       std::to_string(st.cycles) + " forced by a cycle), " + std::to_string(st.output) +
       " pieces painted. Painter and z-buffer differ in " + std::to_string(differ) +
       " pixels.</p>\n<div class=\"grid\">" +
       figure(png_svg(opt, "pipeline-cyclic-zbuffer.png", zb, 256, 256),
              "pipeline-cyclic-zbuffer.png: z-buffer") +
       figure(png_svg(opt, "pipeline-cyclic-painter.png", pb, 256, 256),
              "pipeline-cyclic-painter.png: painter's algorithm with the split") +
       "</div>\n";
  // The same three with flat identifying colours through the exact check.
  for (std::size_t k = 0; k < s.vertices.size(); ++k)
    s.vertices[k].attr = {static_cast<float>(k / 3 + 1) / 255.0f, 0, 0, 1};
  const auto failure = testing::check_hsr(s);
  AgreementRow row;
  row.check = "cyclic overlap / split, both == exact nearest surface";
  row.kernel = "fixed";
  row.algorithm = "depth sort + z-buffer";
  row.checked = 1;
  row.status_mismatches = (failure || st.cycles == 0) ? 1 : 0;
  if (failure) row.examples.push_back(*failure);
  r.add_agreement(row);
}

// ---- 4. depth precision ----

void precision_section(Report& r, const std::string& n) {
  std::string& h = r.html();
  h += "<h3>" + n +
       ".4 Depth precision near and far</h3>\n"
       "<p>Two parallel squares facing the eye at distance d and d + 0.05, the far one drawn "
       "first, <code>gluPerspective(60, 1, 0.1, 1000)</code>, 32&times;32 pixels: the share of "
       "the covered pixels where the near square wins. Window depth is "
       "&frac12;((f + n)/(f &minus; n) &minus; 2fn/((f &minus; n)&middot;d)) + &frac12;, so "
       "far away the two depths crowd towards 1, where a float has steps of 2<sup>&minus;24</sup> "
       "and a 24-bit buffer steps of 1/(2<sup>24</sup> &minus; 1). Reverse-Z "
       "(<code>PipelineOptions::reverse_z</code>, GREATER, cleared to 0) computes (w &minus; "
       "z)/2w from the clip coordinates instead, so far depths are small numbers, where "
       "floats are dense.</p>\n<table><tr><th>d</th><th>float</th><th>fixed24</th><th>fixed32</"
       "th><th>float, reverse-Z</th></tr>\n";
  for (double d : {2.0, 50.0, 200.0, 300.0, 500.0, 900.0}) {
    std::vector<std::array<double, 3>> pos;
    for (double z : {-d - 0.05, -d})
      for (auto [x, y] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
        pos.push_back({x * d * 0.4, y * d * 0.4, z});
    std::vector<std::array<float, 4>> col(8, {0, 0, 1, 1});
    for (std::size_t k = 4; k < 8; ++k) col[k] = {1, 0, 0, 1};
    const std::vector<std::vector<std::uint32_t>> polys = {{0, 1, 2, 3}, {4, 5, 6, 7}};
    h += "<tr><td>" + fmt(d) + "</td>";
    for (int m = 0; m < 4; ++m) {
      const bool reverse = m == 3;
      const auto format = m == 1   ? raster::DepthFormat::fixed24
                          : m == 2 ? raster::DepthFormat::fixed32
                                   : raster::DepthFormat::float32;
      raster::PipelineOptions o;
      o.mvp = raster::perspective(60, 1, 0.1, 1000);
      o.viewport = {0, 0, 32, 32, 0.0, 1.0};
      o.reverse_z = reverse;
      raster::Framebuffer fb(32, 32, format);
      if (reverse) {
        o.draw.depth_func = raster::DepthFunc::greater;
        fb.clear_depth_near();
      }
      raster::draw_polygons(fb, pos, col, polys, o);
      long nearer = 0, covered = 0;
      for (int j = 0; j < 32; ++j)
        for (int i = 0; i < 32; ++i) {
          covered += fb.pixel(i, j).a != 0;
          nearer += fb.pixel(i, j).r == 255;
        }
      h += "<td>" + fmt(100.0 * double(nearer) / double(std::max(1L, covered)), 4) + "%</td>";
    }
    h += "</tr>\n";
  }
  h += "</table>\n";
}

// ---- 5. agreement on random scenes ----

void agreement_section(Report& r, const DemoOptions& opt, const std::string& n) {
  std::string& h = r.html();
  CaseRng rng(opt.seed * 104729 + 5);
  AgreementRow row;
  row.check = "random scenes / exact nearest surface";
  row.kernel = "fixed";
  row.algorithm = "z-buffer + depth sort";
  const long cases = std::max(50L, opt.cases / 4);
  long pipeline = 0;
  for (long k = 0; k < cases; ++k) {
    std::vector<std::uint8_t> b(static_cast<std::size_t>(rng.uniform(24, 200)));
    for (auto& x : b) x = static_cast<std::uint8_t>(rng.uniform(0, 255));
    const auto scene = testing::decode_hsr_scene(b);
    if (scene.indices.empty()) {
      ++row.skipped;
      continue;
    }
    pipeline += scene.through_pipeline;
    ++row.checked;
    if (const auto f = testing::check_hsr(scene)) {
      ++row.status_mismatches;
      if (row.examples.size() < 3) row.examples.push_back(testing::text_of(scene) + ": " + *f);
    }
  }
  h += "<h3>" + n +
       ".5 Agreement with the exact nearest-surface oracle</h3>\n"
       "<p>Random scenes from the fuzz_pipeline decoder (<code>testing/pipeline_cases.hpp</code>): "
       "up to ten triangles on a quarter-pixel grid with shared vertices and exact depth ties, "
       "or object-space triangles through the transform, frustum clipping and culling (" +
       std::to_string(pipeline) +
       " of the checked scenes). The oracle computes, per pixel centre, the exact rational "
       "depth of every covering triangle. A mismatch is a pixel whose nearest surface is "
       "unique and where the painter shows another, or the z-buffer does with a depth gap "
       "above 2<sup>&minus;20</sup>; \"skipped\" scenes had nothing left to draw.</p>\n";
  append_agreement_table(r, {row});
  r.add_agreement(std::move(row));
}

}  // namespace

void chapter_pipeline(Report& r, const DemoOptions& opt) {
  r.begin_chapter("pipeline", "The 3D pipeline and hidden-surface removal");
  const std::string n = std::to_string(r.chapter_number());
  r.html() +=
      "<p>The seed's black box end to end: vertices in object space, the model-view-"
      "projection matrix, clipping in homogeneous coordinates before the perspective "
      "division, the viewport transform and the snap to the rasterizer's fixed-point grid, "
      "back-face culling by the signed area, then rasterization with a z-buffer "
      "(<code>raster/pipeline.hpp</code>, <code>raster/triangle.hpp</code>) or depth sort "
      "(<code>raster/painter.hpp</code>).</p>\n";
  cube_section(r, opt, n);
  scene_section(r, opt, n);
  cyclic_section(r, opt, n);
  precision_section(r, n);
  agreement_section(r, opt, n);
  r.end_chapter();
}

}  // namespace clipkit::cli
