// The 3D pipeline's first part: matrices, viewport and snap, back-face
// culling, frustum clipping into the rasterizer.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "clipkit/core/error.hpp"
#include "clipkit/raster/pipeline.hpp"
#include "clipkit/raster/scene.hpp"

namespace ck = clipkit;
namespace raster = clipkit::raster;
using raster::CullMode;
using raster::FrontFace;
using raster::Mat4;
using P3 = std::array<double, 3>;
using C4 = std::array<float, 4>;

namespace {

std::array<double, 3> ndc(const Mat4& m, const P3& p) {
  const auto c = m.apply({p[0], p[1], p[2], 1.0});
  return {c[0] / c[3], c[1] / c[3], c[2] / c[3]};
}

void expect_near3(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], 1e-12) << i;
}

int covered(const raster::Framebuffer& fb, raster::Rgba8 background) {
  int n = 0;
  for (const auto& c : fb.colors()) n += !(c == background);
  return n;
}

}  // namespace

TEST(RasterPipeline, MatricesMapTheirVolumesToTheNdcCube) {
  const Mat4 o = raster::ortho(-2, 6, -1, 3, 1, 5);
  expect_near3(ndc(o, {-2, -1, -1}), {-1, -1, -1});
  expect_near3(ndc(o, {6, 3, -5}), {1, 1, 1});
  const Mat4 f = raster::frustum(-1, 1, -0.5, 0.5, 1, 10);
  expect_near3(ndc(f, {-1, -0.5, -1}), {-1, -1, -1});  // near-plane corner
  expect_near3(ndc(f, {10, 5, -10}), {1, 1, 1});       // far-plane corner
  // gluPerspective == glFrustum with top = near * tan(fovy / 2).
  const double t = 2 * std::tan(30.0 * std::numbers::pi / 180.0);
  const Mat4 p = raster::perspective(60, 1.5, 2, 50),
             q = raster::frustum(-1.5 * t, 1.5 * t, -t, t, 2, 50);
  for (std::size_t i = 0; i < 16; ++i) EXPECT_NEAR(p.m[i], q.m[i], 1e-12) << i;
  // rotate 90 degrees about z: x -> y; translate, scale; look_at puts the eye
  // at the origin looking down -z.
  expect_near3(ndc(raster::rotate(90, 0, 0, 1), {1, 0, 0}), {0, 1, 0});
  expect_near3(ndc(raster::translate(1, 2, 3) * raster::scale(2, 2, 2), {1, 1, 1}), {3, 4, 5});
  const Mat4 v = raster::look_at({3, 4, 5}, {3, 4, 0}, {0, 1, 0});
  expect_near3(ndc(v, {3, 4, 5}), {0, 0, 0});
  expect_near3(ndc(v, {3, 4, 0}), {0, 0, -5});
  expect_near3(ndc(v, {3, 5, 5}), {0, 1, 0});
}

TEST(RasterPipeline, BadMatrixArgumentsAreRejected) {
  EXPECT_THROW(raster::ortho(1, 1, 0, 1, 0, 1), ck::InvalidInput);
  EXPECT_THROW(raster::frustum(-1, 1, -1, 1, 0, 1), ck::InvalidInput);
  EXPECT_THROW(raster::frustum(-1, 1, -1, 1, 2, 1), ck::InvalidInput);
  EXPECT_THROW(raster::perspective(180, 1, 1, 2), ck::InvalidInput);
  EXPECT_THROW(raster::perspective(60, 0, 1, 2), ck::InvalidInput);
  EXPECT_THROW(raster::rotate(10, 0, 0, 0), ck::InvalidInput);
  EXPECT_THROW(raster::look_at({0, 0, 0}, {0, 0, 0}, {0, 1, 0}), ck::InvalidInput);
  EXPECT_THROW(raster::look_at({0, 0, 0}, {0, 1, 0}, {0, 1, 0}), ck::InvalidInput);
}

TEST(RasterPipeline, WindowOrientationIsTheSeedsSignedArea) {
  const std::vector<ck::Point2<std::int32_t>> ccw = {{0, 0}, {10, 0}, {0, 10}};
  const std::vector<ck::Point2<std::int32_t>> cw = {{0, 0}, {0, 10}, {10, 0}};
  const std::vector<ck::Point2<std::int32_t>> flat = {{0, 0}, {5, 5}, {10, 10}, {5, 5}};
  EXPECT_EQ(raster::window_orientation(ccw), 1);
  EXPECT_EQ(raster::window_orientation(cw), -1);
  EXPECT_EQ(raster::window_orientation(flat), 0);
  // int32 extremes: the products need more than 64 bits.
  const std::int32_t M = 2147483647;
  const std::vector<ck::Point2<std::int32_t>> big = {{-M, -M}, {M, -M}, {M, M}, {-M, M}};
  EXPECT_EQ(raster::window_orientation(big), 1);
}

// A quad covering the NDC square, identity matrix: the viewport's pixels
// exactly (window coordinates [0, 8]^2: every centre inside).
TEST(RasterPipeline, FullViewportQuad) {
  raster::Framebuffer fb(8, 8);
  const std::vector<P3> pos = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  const std::vector<C4> col(4, C4{1, 0, 0, 1});
  const std::vector<std::vector<std::uint32_t>> polys = {{0, 1, 2, 3}};
  raster::PipelineOptions o;
  o.viewport = {0, 0, 8, 8};
  const auto st = raster::draw_polygons(fb, pos, col, polys, o);
  EXPECT_EQ(st.triangles, 2u);
  EXPECT_EQ(st.culled, 0u);
  EXPECT_EQ(covered(fb, {0, 0, 0, 0}), 64);
  EXPECT_EQ(fb.pixel(3, 3), (raster::Rgba8{255, 0, 0, 255}));
  EXPECT_FLOAT_EQ(fb.depth(3, 3), 0.5f);  // ndc z 0 -> window z 0.5
}

TEST(RasterPipeline, CullModesAndFrontFace) {
  const std::vector<P3> pos = {{-0.5, -0.5, 0}, {0.5, -0.5, 0}, {0, 0.5, 0}};
  const std::vector<C4> col(3, C4{1, 1, 1, 1});
  const std::vector<std::vector<std::uint32_t>> ccw = {{0, 1, 2}}, cw = {{0, 2, 1}};
  struct Case {
    CullMode cull;
    FrontFace front;
    bool ccw_drawn, cw_drawn;
  };
  for (const Case c : {Case{CullMode::none, FrontFace::ccw, true, true},
                       Case{CullMode::back, FrontFace::ccw, true, false},
                       Case{CullMode::front, FrontFace::ccw, false, true},
                       Case{CullMode::both, FrontFace::ccw, false, false},
                       Case{CullMode::back, FrontFace::cw, false, true}}) {
    raster::PipelineOptions o;
    o.viewport = {0, 0, 16, 16};
    o.cull = c.cull;
    o.front = c.front;
    raster::Framebuffer a(16, 16), b(16, 16);
    const auto sa = raster::draw_polygons(a, pos, col, ccw, o);
    const auto sb = raster::draw_polygons(b, pos, col, cw, o);
    EXPECT_EQ(covered(a, {0, 0, 0, 0}) > 0, c.ccw_drawn);
    EXPECT_EQ(covered(b, {0, 0, 0, 0}) > 0, c.cw_drawn);
    EXPECT_EQ(sa.culled, c.ccw_drawn ? 0u : 1u);
    EXPECT_EQ(sb.culled, c.cw_drawn ? 0u : 1u);
    if (c.ccw_drawn && c.cw_drawn) {
      EXPECT_EQ(a, b);  // same pixels either way round
    }
  }
}

// Perspective: a triangle reaching behind the eye is clipped (near plane and
// w > 0), one entirely behind is clipped away, one edge-on is degenerate.
TEST(RasterPipeline, FrustumClippingBeforeTheDivision) {
  const Mat4 mvp = raster::perspective(90, 1, 1, 100);
  const std::vector<P3> pos = {{-1, -1, -5}, {1, -1, -5}, {0, 1, 10},    // crosses z = 0
                               {-1, -1, 5},  {1, -1, 5},  {0, 1, 5},     // behind the eye
                               {0, -1, -5},  {0, 1, -5},  {0, 0, -10}};  // edge-on (x = 0 plane)
  const std::vector<C4> col(pos.size(), C4{0.25f, 0.5f, 1, 1});
  const std::vector<std::vector<std::uint32_t>> polys = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
  raster::PipelineOptions o;
  o.mvp = mvp;
  o.viewport = {0, 0, 32, 32};
  o.cull = CullMode::none;
  raster::Framebuffer fb(32, 32);
  fb.clear_depth(1.0f);
  const auto st = raster::draw_polygons(fb, pos, col, polys, o);
  EXPECT_EQ(st.polygons, 3u);
  EXPECT_EQ(st.clipped_away, 1u);
  EXPECT_EQ(st.degenerate, 1u);
  EXPECT_GE(st.triangles, 2u);  // the clipped triangle became a polygon (a fan)
  // What is left of the first triangle in front of the near plane z = -1 is
  // the trapezoid with NDC corners (+-0.2, -0.2) and (+-11/15, -7/15): about
  // 0.245 of the NDC square's area 4, i.e. ~63 of the 1024 pixels, all below
  // the middle row.
  const int n = covered(fb, {0, 0, 0, 0});
  EXPECT_GE(n, 50);
  EXPECT_LE(n, 76);
  for (int j = 16; j < 32; ++j)
    for (int i = 0; i < 32; ++i) EXPECT_EQ(fb.pixel(i, j), (raster::Rgba8{0, 0, 0, 0}));
  // Every drawn depth is inside [0, 1] and nearer than the clear value.
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i)
      if (!(fb.pixel(i, j) == raster::Rgba8{0, 0, 0, 0})) {
        EXPECT_GE(fb.depth(i, j), 0.0f);
        EXPECT_LT(fb.depth(i, j), 1.0f);
      }
}

// A cube (faces counter-clockwise seen from outside) under perspective and a
// rotation: with back faces culled and no depth test, every pixel is drawn
// at most once (XOR == OR), and the front faces cover the same pixels as all
// six faces with the depth test.
TEST(RasterPipeline, CubeBackFaceCullingDrawsEachPixelOnce) {
  const std::vector<P3> pos = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                               {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  const std::vector<C4> col(8, C4{1, 1, 1, 1});
  const std::vector<std::vector<std::uint32_t>> faces = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                         {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  for (int k = 0; k < 6; ++k) {
    raster::PipelineOptions o;
    o.mvp = raster::perspective(50, 1, 1, 20) * raster::translate(0.1 * k, -0.2, -6) *
            raster::rotate(17 + 31 * k, 1, 2 - k, 0.5) * raster::rotate(11 * k, 0, 0, 1);
    o.viewport = {0, 0, 48, 48};
    o.draw.depth_test = false;
    raster::Framebuffer x(48, 48), y(48, 48);
    x.set_logic_op(raster::LogicOp::xor_);
    y.set_logic_op(raster::LogicOp::or_);
    const auto sx = raster::draw_polygons(x, pos, col, faces, o);
    raster::draw_polygons(y, pos, col, faces, o);
    EXPECT_EQ(x, y) << "a pixel was drawn twice, case " << k;
    EXPECT_EQ(sx.culled + sx.degenerate, 6u - (sx.triangles / 2)) << k;
    EXPECT_GE(sx.culled, 3u);  // a convex body shows at most three faces of a cube
    raster::PipelineOptions all = o;
    all.cull = CullMode::none;
    all.draw.depth_test = true;
    raster::Framebuffer z(48, 48);
    raster::draw_polygons(z, pos, col, faces, all);
    for (int j = 0; j < 48; ++j)
      for (int i = 0; i < 48; ++i)
        EXPECT_EQ(x.pixel(i, j).r != 0, z.pixel(i, j).r != 0) << i << "," << j << " case " << k;
  }
}

TEST(RasterPipeline, BadInputIsRejected) {
  raster::Framebuffer fb(4, 4);
  const std::vector<P3> pos = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<C4> col(3, C4{1, 1, 1, 1});
  raster::PipelineOptions o;
  o.viewport = {0, 0, 4, 4};
  const std::vector<std::vector<std::uint32_t>> bad_index = {{0, 1, 7}}, short_poly = {{0, 1}};
  EXPECT_THROW(raster::draw_polygons(fb, pos, col, bad_index, o), ck::InvalidInput);
  EXPECT_THROW(raster::draw_polygons(fb, pos, col, short_poly, o), ck::InvalidInput);
  const std::vector<C4> bad_col = {C4{1, 1, 1, 1}, C4{2, 0, 0, 1}, C4{0, 0, 0, 1}};
  const std::vector<std::vector<std::uint32_t>> tri = {{0, 1, 2}};
  EXPECT_THROW(raster::draw_polygons(fb, pos, bad_col, tri, o), ck::InvalidInput);
  o.viewport = {0, 0, 0, 4};
  EXPECT_THROW(raster::draw_polygons(fb, pos, col, tri, o), ck::InvalidInput);
}

// The eye-space culling test agrees with the window-space one (on the
// snapped vertices) for random triangles in front of the eye, except where
// snapping may flip a nearly edge-on triangle.
TEST(RasterPipeline, EyeSpaceAndWindowSpaceCullingAgree) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> xy(-3, 3), z(-12, -2);
  const Mat4 proj = raster::perspective(60, 1, 1, 20);
  int compared = 0, front = 0;
  for (int n = 0; n < 2000; ++n) {
    const Mat4 mv = raster::rotate(xy(rng) * 30, xy(rng), xy(rng), 1.0);
    std::array<P3, 3> obj, eye;
    for (int k = 0; k < 3; ++k) {
      obj[k] = {xy(rng), xy(rng), z(rng)};
      const auto e = mv.apply({obj[k][0], obj[k][1], obj[k][2], 1.0});
      eye[k] = {e[0], e[1], e[2]};
    }
    if (eye[0][2] > -1.5 || eye[1][2] > -1.5 || eye[2][2] > -1.5) continue;  // keep all in front
    // Window-space orientation of the snapped, projected triangle (a 1024
    // pixel viewport, 8 subpixel bits), from the pipeline's own steps.
    std::vector<ck::Point2<std::int32_t>> win;
    for (const auto& e : eye) {
      const auto c = proj.apply({e[0], e[1], e[2], 1.0});
      win.push_back({static_cast<std::int32_t>(std::nearbyint((c[0] / c[3] + 1) * 512 * 256)),
                     static_cast<std::int32_t>(std::nearbyint((c[1] / c[3] + 1) * 512 * 256))});
    }
    const int ws = raster::window_orientation(win),
              es = raster::eye_space_orientation(eye[0], eye[1], eye[2]);
    // How edge-on: |n . e0| / (|n| |e0|).
    const P3 a = {eye[1][0] - eye[0][0], eye[1][1] - eye[0][1], eye[1][2] - eye[0][2]},
             b = {eye[2][0] - eye[0][0], eye[2][1] - eye[0][1], eye[2][2] - eye[0][2]};
    const P3 nrm = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                    a[0] * b[1] - a[1] * b[0]};
    const double dot = nrm[0] * eye[0][0] + nrm[1] * eye[0][1] + nrm[2] * eye[0][2];
    const double len =
        std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]) *
        std::sqrt(eye[0][0] * eye[0][0] + eye[0][1] * eye[0][1] + eye[0][2] * eye[0][2]);
    if (std::fabs(dot) <= 1e-3 * len) continue;  // nearly edge-on: snapping may decide
    ++compared;
    front += es > 0;
    EXPECT_EQ(ws, es) << "case " << n;
  }
  EXPECT_GT(compared, 500);
  EXPECT_GT(front, compared / 4);
  EXPECT_LT(front, 3 * compared / 4);
  // Exactly edge-on: 0.
  EXPECT_EQ(raster::eye_space_orientation({0, 0, -5}, {1, 0, -5}, {2, 0, -5}), 0);
  EXPECT_EQ(raster::eye_space_orientation({0, 0, -5}, {1, 0, -5}, {0, 1, -5}), 1);
  EXPECT_EQ(raster::eye_space_orientation({0, 0, -5}, {0, 1, -5}, {1, 0, -5}), -1);
}

// Meshes of at least 4,096 polygons are assembled in runs of polygons on
// DrawOptions::threads threads (pipeline.cpp): the picture, the depths and
// the statistics are those of one thread, and an error is the first one in
// polygon order, whatever the thread count.
TEST(RasterPipeline, AssemblyOnSeveralThreadsIsTheOneThreadAssembly) {
  raster::ShadeOptions so;
  so.base = {0.9, 0.7, 0.3};
  auto mesh = raster::shade(raster::make_torus(120, 80, 1.0, 0.35), so);
  ASSERT_GE(mesh.polygons.size(), 4096u);
  raster::PipelineOptions o;
  // The torus reaches past the left, near and bottom planes: clipped
  // polygons in every run.
  o.mvp = raster::perspective(50, 1, 0.5, 20) *
          raster::look_at({-0.6, 1.1, 1.6}, {0.3, 0, 0}, {0, 1, 0});
  o.viewport = {0, 0, 160, 120, 0.0, 1.0};
  for (const CullMode cull : {CullMode::back, CullMode::none}) {
    o.cull = cull;
    auto draw = [&](unsigned threads, raster::PipelineStats& st) {
      raster::PipelineOptions p = o;
      p.draw.threads = threads;
      raster::Framebuffer fb(160, 120);
      st = raster::draw_polygons(fb, mesh.positions, mesh.colors, mesh.polygons, p);
      return fb;
    };
    raster::PipelineStats one, many;
    const raster::Framebuffer want = draw(1, one);
    EXPECT_GT(one.clipped_away + one.culled, 0u);
    EXPECT_GT(covered(want, raster::Rgba8{}), 2000);
    for (unsigned threads : {2u, 3u, 7u}) {
      const raster::Framebuffer got = draw(threads, many);
      EXPECT_TRUE(got == want) << threads << " threads";
      EXPECT_EQ(many, one) << threads << " threads";
    }
  }
  // Bad indices in the second half and near the end: the first is reported.
  auto message = [&](unsigned threads) {
    raster::PipelineOptions p = o;
    p.draw.threads = threads;
    raster::Framebuffer fb(160, 120);
    try {
      raster::draw_polygons(fb, mesh.positions, mesh.colors, mesh.polygons, p);
    } catch (const ck::InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const auto n = static_cast<std::uint32_t>(mesh.positions.size());
  mesh.polygons[9000][1] = n + 5;
  const std::string late = message(1);
  EXPECT_NE(late.find("polygon 9000 index 1"), std::string::npos) << late;
  mesh.polygons[6001][2] = n;
  const std::string first = message(1);
  EXPECT_NE(first.find("polygon 6001 index 2"), std::string::npos) << first;
  for (unsigned threads : {2u, 3u}) EXPECT_EQ(message(threads), first) << threads << " threads";
}
