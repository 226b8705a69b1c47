// The z-buffer's formats and functions (raster/framebuffer.hpp,
// raster/triangle.hpp): fixed-point conversion, DepthFunc truth tables in
// every format, clear to far / near, the incremental scanline depth, and
// reverse-Z through the pipeline (raster/pipeline.hpp).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "clipkit/core/error.hpp"
#include "clipkit/core/rational.hpp"
#include "clipkit/raster/framebuffer.hpp"
#include "clipkit/raster/pipeline.hpp"
#include "clipkit/raster/triangle.hpp"

namespace {

namespace ck = clipkit;
namespace raster = clipkit::raster;
using raster::DepthFormat;
using raster::DepthFunc;
using raster::DepthStep;
using raster::DrawOptions;
using raster::Framebuffer;
using raster::Vertex;

// The exact reference: z (2^N - 1) rounded to nearest, ties to even, in GMP.
std::uint32_t fixed_reference(double z, int bits) {
  const ck::Rational v =
      ck::rational_from_double(z) * ck::Rational(mpz_class(raster::depth_fixed_max(bits)));
  mpz_class fl;
  mpz_fdiv_q(fl.get_mpz_t(), v.get_num_mpz_t(), v.get_den_mpz_t());
  const int c = cmp(v - ck::Rational(fl), ck::Rational(1, 2));
  if (c > 0 || (c == 0 && mpz_odd_p(fl.get_mpz_t()))) fl += 1;
  return static_cast<std::uint32_t>(fl.get_ui());
}

TEST(RasterDepth, FixedConversionIsExactRoundingToEven) {
  for (int bits : {1, 16, 24, 32}) {
    const std::uint32_t top = raster::depth_fixed_max(bits);
    EXPECT_EQ(raster::depth_to_fixed(0.0, bits), 0u);
    EXPECT_EQ(raster::depth_to_fixed(1.0, bits), top);
    EXPECT_EQ(raster::depth_to_fixed(-1.0, bits), 0u);  // clamped
    EXPECT_EQ(raster::depth_to_fixed(2.0, bits), top);
    EXPECT_EQ(raster::depth_to_fixed(std::numeric_limits<double>::quiet_NaN(), bits), 0u);
    EXPECT_EQ(raster::depth_to_fixed(std::numeric_limits<double>::denorm_min(), bits), 0u);
    EXPECT_EQ(raster::depth_from_fixed(top, bits), 1.0);
  }
  // 1/2 (2^N - 1) = 2^(N-1) - 1/2 exactly: the tie goes to the even 2^(N-1).
  EXPECT_EQ(raster::depth_to_fixed(0.5, 24), 1u << 23);
  EXPECT_EQ(raster::depth_to_fixed(0.5, 32), 1u << 31);
  // Just below a half step: (k + 1/2) / (2^N - 1) rounded to double.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int bits : {24, 32}) {
    const double top = raster::depth_fixed_max(bits);
    for (int t = 0; t < 20000; ++t) {
      double z = unit(rng);
      if (t % 3 == 1) z = (std::floor(z * top) + 0.5) / top;                     // near a tie
      if (t % 3 == 2) z = std::nextafter((std::floor(z * top) + 0.5) / top, 0);  // just below
      ASSERT_EQ(raster::depth_to_fixed(z, bits), fixed_reference(z, bits)) << z << " " << bits;
    }
  }
}

TEST(RasterDepth, FramebufferFormatsClearAndAccess) {
  Framebuffer f(4, 3, DepthFormat::fixed24);
  EXPECT_EQ(f.depth_format(), DepthFormat::fixed24);
  EXPECT_EQ(f.depth_fixed(3, 2), (1u << 24) - 1);  // cleared to far
  EXPECT_EQ(f.depth_value(0, 0), 1.0);
  f.clear_depth(0.25);
  EXPECT_EQ(f.depth_fixed(1, 1), raster::depth_to_fixed(0.25, 24));
  EXPECT_EQ(f.depth_value(1, 1), raster::depth_from_fixed(raster::depth_to_fixed(0.25, 24), 24));
  f.clear_depth_near();
  EXPECT_EQ(f.depth_fixed(2, 0), 0u);
  f.clear_depth_far();
  EXPECT_EQ(f.depth_fixed(2, 0), (1u << 24) - 1);
  f.set_depth(2, 1, 0.5);
  EXPECT_EQ(f.depth_fixed(2, 1), 1u << 23);
  EXPECT_TRUE(f.depths().empty());
  EXPECT_EQ(f.depths_fixed().size(), 12u);
  EXPECT_THROW(f.clear_depth(1.5), ck::InvalidInput);
  EXPECT_THROW(f.set_depth(4, 0, 0.5), ck::InvalidInput);

  Framebuffer g(2, 2);
  EXPECT_EQ(g.depth_format(), DepthFormat::float32);
  EXPECT_THROW((void)g.depth_fixed(0, 0), ck::InvalidInput);
  g.clear_depth_near();
  EXPECT_EQ(g.depth(1, 1), 0.0f);
  Framebuffer h(2, 2, DepthFormat::fixed32);
  EXPECT_EQ(h.depth_fixed(0, 0), 0xFFFFFFFFu);
  EXPECT_FALSE(g == Framebuffer(2, 2, DepthFormat::fixed32));
  EXPECT_EQ(raster::to_string(DepthFormat::fixed32), "fixed32");
  EXPECT_EQ(raster::to_string(DepthFunc::gequal), "GEQUAL");
}

// A triangle covering the whole 8x8 framebuffer at constant depth z.
std::vector<Vertex> cover(float z, float r) {
  std::vector<Vertex> v(3);
  const int s = 256;  // subpixel_bits 8
  v[0].x = -8 * s, v[0].y = -8 * s;
  v[1].x = 40 * s, v[1].y = -8 * s;
  v[2].x = -8 * s, v[2].y = 40 * s;
  for (auto& q : v) {
    q.z = z;
    q.attr = {r, 0.0f, 0.0f, 1.0f};
  }
  return v;
}

// The value a buffer of the format holds after storing z.
double stored_as(DepthFormat fmt, double z) {
  if (fmt == DepthFormat::float32) return static_cast<float>(z);
  const int bits = raster::depth_bits(fmt);
  return raster::depth_from_fixed(raster::depth_to_fixed(z, bits), bits);
}

TEST(RasterDepth, EveryFunctionInEveryFormatFollowsItsTruthTable) {
  const std::vector<std::uint32_t> idx = {0, 1, 2};
  for (DepthFormat fmt : {DepthFormat::float32, DepthFormat::fixed24, DepthFormat::fixed32}) {
    for (int f = 0; f < 8; ++f) {
      for (double stored : {0.25, 0.5, 0.75}) {
        for (bool coarse : {false, true}) {
          Framebuffer fb(8, 8, fmt);
          fb.clear(raster::Rgba8{0, 0, 255, 255});
          fb.clear_depth(stored);
          DrawOptions o;
          o.depth_func = static_cast<DepthFunc>(f);
          o.coarse_depth = coarse;
          // 40 copies so coarse depth is in play (>= 32 triangles); the
          // first decides, the rest see the same or the written depth.
          std::vector<std::uint32_t> many;
          for (int k = 0; k < 40; ++k) many.insert(many.end(), idx.begin(), idx.end());
          const auto v = cover(0.5f, 1.0f);
          raster::draw_triangles(fb, v, coarse ? many : idx, o);
          const bool lt = 0.5 < stored, eq = 0.5 == stored, gt = 0.5 > stored;
          const bool pass = ((f & 1) && lt) || ((f & 2) && eq) || ((f & 4) && gt);
          for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 8; ++i) {
              ASSERT_EQ(fb.pixel(i, j).r, pass ? 255 : 0)
                  << raster::to_string(o.depth_func) << " stored " << stored << " format "
                  << raster::to_string(fmt);
              ASSERT_EQ(fb.depth_value(i, j), stored_as(fmt, pass ? 0.5 : stored));
            }
        }
      }
    }
  }
}

// Random triangles drawn by draw_triangles == the same fragments
// (rasterize_triangle) through a hand-written z-buffer in the format.
TEST(RasterDepth, DrawTrianglesEqualsFragmentsThroughEachFormatAndFunction) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> pos(-4 * 256, 36 * 256);
  std::uniform_real_distribution<float> zd(0.0f, 1.0f), cd(0.0f, 1.0f);
  for (int round = 0; round < 60; ++round) {
    std::vector<Vertex> v(3 * 40);
    std::vector<std::uint32_t> idx(v.size());
    for (std::size_t k = 0; k < v.size(); ++k) {
      v[k].x = pos(rng);
      v[k].y = pos(rng);
      v[k].z = zd(rng);
      v[k].w = 0.5f + zd(rng);
      v[k].attr = {cd(rng), cd(rng), cd(rng), 1.0f};
      idx[k] = static_cast<std::uint32_t>(k);
    }
    const auto fmt = static_cast<DepthFormat>(round % 3);
    const auto func = static_cast<DepthFunc>(round % 8);
    DrawOptions o;
    o.depth_func = func;
    o.depth_step = (round / 3) % 2 ? DepthStep::incremental : DepthStep::per_pixel;
    o.depth_write = round % 5 != 0;
    Framebuffer got(32, 32, fmt), want(32, 32, fmt);
    got.clear_depth(0.6);
    want.clear_depth(0.6);
    raster::draw_triangles(got, v, idx, o);
    raster::RasterOptions ro;
    ro.depth_step = o.depth_step;
    const int bits = raster::depth_bits(fmt);
    for (std::size_t t = 0; t < v.size(); t += 3) {
      raster::rasterize_triangle(
          v[t], v[t + 1], v[t + 2], 32, 32, ro, [&](int i, int j, const raster::Fragment& f) {
            bool pass;
            if (fmt == DepthFormat::float32)
              pass = raster::depth_passes(func, f.z, want.depth(i, j));
            else
              pass = raster::depth_passes(func, raster::depth_to_fixed(f.zd, bits),
                                          want.depth_fixed(i, j));
            if (!pass) return;
            // float32 stores float(zd) = f.z, fixed depth_to_fixed(zd).
            if (o.depth_write) want.set_depth(i, j, f.zd);
            want.set_pixel(i, j, raster::fragment_color(f.attr));
          });
    }
    ASSERT_TRUE(got == want) << "round " << round << " format " << raster::to_string(fmt)
                             << " func " << raster::to_string(func);
  }
}

// The incremental form (the seed's dz = -(a/c) dx) against per-pixel
// interpolation: the same pixels, depths within the documented bound
// (triangle.hpp) before and after the conversion to float / fixed.
TEST(RasterDepth, IncrementalScanlineDepthWithinItsBound) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> pos(-64 * 16, 1088 * 16);
  std::uniform_real_distribution<float> zd(0.0f, 1.0f);
  const int W = 1024;
  std::size_t fragments = 0, differ = 0;
  double worst = 0;
  for (int t = 0; t < 300; ++t) {
    Vertex a, b, c;
    for (Vertex* p : {&a, &b, &c}) {
      p->x = pos(rng);
      p->y = pos(rng);
      p->z = zd(rng);
    }
    // The plane's exact slope dz/dx in pixels (subpixel_bits 4).
    const ck::Rational x0(a.x), y0(a.y), x1(b.x), y1(b.y), x2(c.x), y2(c.y);
    const ck::Rational z0 = ck::rational_from_double(a.z), z1 = ck::rational_from_double(b.z),
                       z2 = ck::rational_from_double(c.z);
    const ck::Rational D = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    if (D == 0) continue;
    const ck::Rational dzdx = ((z1 - z0) * (y2 - y0) - (z2 - z0) * (y1 - y0)) / D * 16;
    const double slope = std::fabs(dzdx.get_d()) * (1 + 0x1p-40);
    raster::RasterOptions pp, inc;
    pp.subpixel_bits = inc.subpixel_bits = 4;
    inc.depth_step = DepthStep::incremental;
    std::vector<raster::Fragment> fa, fb;
    std::vector<std::array<int, 2>> pa, pb;
    raster::rasterize_triangle(a, b, c, W, W, pp, [&](int i, int j, const raster::Fragment& f) {
      fa.push_back(f);
      pa.push_back({i, j});
    });
    raster::rasterize_triangle(a, b, c, W, W, inc, [&](int i, int j, const raster::Fragment& f) {
      fb.push_back(f);
      pb.push_back({i, j});
    });
    ASSERT_EQ(pa, pb);
    int span_start = 0, row = -1;
    for (std::size_t k = 0; k < fa.size(); ++k) {
      if (pa[k][1] != row) row = pa[k][1], span_start = pa[k][0];
      const int steps = pa[k][0] - span_start;
      const double u = 0x1p-53, M = 1 + 0x1p-40;
      // |u_0|, |u_k| <= the traversal box width <= W + 8.
      const double bound = ((steps + 2) * M * u + 2.0 * (W + 8) * slope * u) * (1 + 0x1p-40);
      const double d = std::fabs(fa[k].zd - fb[k].zd);
      worst = std::max(worst, d / bound);
      ASSERT_LE(d, bound) << "triangle " << t << " pixel " << pa[k][0] << "," << pa[k][1];
      ASSERT_LE(std::fabs(double(fa[k].z) - double(fb[k].z)), bound + 0x1p-24);
      ASSERT_LE(std::abs(static_cast<long long>(raster::depth_to_fixed(fa[k].zd, 32)) -
                         static_cast<long long>(raster::depth_to_fixed(fb[k].zd, 32))),
                static_cast<long long>(std::ceil(bound * 4294967295.0)) + 1);
      ++fragments;
      differ += fa[k].zd != fb[k].zd;
    }
  }
  EXPECT_GT(fragments, 100000u);
  EXPECT_GT(differ, 0u);  // the two forms really are computed differently
  RecordProperty("worst_over_bound", std::to_string(worst));
}

TEST(RasterDepth, PipelineAssembleIsWhatDrawPolygonsDraws) {
  const std::vector<std::array<double, 3>> pos = {{-1, -1, -0.5}, {1, -1, -0.5},     {1, 1, -0.5},
                                                  {-1, 1, -0.5},  {-0.5, -0.5, 0.5}, {2, 0, 0.5},
                                                  {0, 2, 0.5}};
  const std::vector<std::array<float, 4>> col = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1},
                                                 {1, 1, 0, 1}, {0, 1, 1, 1}, {1, 0, 1, 1},
                                                 {1, 1, 1, 1}};
  const std::vector<std::vector<std::uint32_t>> polys = {{0, 1, 2, 3}, {4, 5, 6}};
  raster::PipelineOptions o;
  o.viewport = {0, 0, 16, 16, 0.0, 1.0};
  const auto a = raster::assemble_triangles(pos, col, polys, o);
  // The square: two triangles; the triangle is clipped at x = 1 and y = 1
  // (through the corner (1, 1)) into a quadrilateral: two more.
  EXPECT_EQ(a.source, (std::vector<std::uint32_t>{0, 0, 1, 1}));
  EXPECT_EQ(a.indices.size(), 12u);
  EXPECT_EQ(a.stats.triangles, 4u);
  Framebuffer f1(16, 16), f2(16, 16);
  const auto st = raster::draw_polygons(f1, pos, col, polys, o);
  raster::draw_triangles(f2, a.vertices, a.indices, o.draw);
  EXPECT_TRUE(f1 == f2);
  EXPECT_EQ(st, a.stats);
}

// Two parallel squares 900 units away, 0.05 apart, near 0.1 / far 1000: a
// float buffer with the standard mapping cannot tell them apart (window z
// near 1, where floats are 2^-24 apart, and the gap is ~6e-9), reverse-Z
// with GREATER can (window z ~1e-5, floats ~1e-12 apart). Fixed 24-bit
// cannot either (steps of 6e-8).
TEST(RasterDepth, ReverseZResolvesWhatStandardFloatCannot) {
  const double d = 900, gap = 0.05;
  std::vector<std::array<double, 3>> pos;
  for (double z : {-d - gap, -d}) {  // far square first, then the near one
    pos.push_back({-400, -400, z});
    pos.push_back({400, -400, z});
    pos.push_back({400, 400, z});
    pos.push_back({-400, 400, z});
  }
  std::vector<std::array<float, 4>> col(8, {0, 0, 1, 1});                       // far: blue
  for (int k = 4; k < 8; ++k) col[static_cast<std::size_t>(k)] = {1, 0, 0, 1};  // near: red
  const std::vector<std::vector<std::uint32_t>> polys = {{0, 1, 2, 3}, {4, 5, 6, 7}};
  // The squares cover 24 x 24 pixels (400 / (900 tan 30 deg) of the half-width).
  const int covered = 24 * 24;
  const auto count_near = [&](bool reverse, DepthFormat fmt) {
    raster::PipelineOptions o;
    o.mvp = raster::perspective(60, 1, 0.1, 1000);
    o.viewport = {0, 0, 32, 32, 0.0, 1.0};
    o.reverse_z = reverse;
    Framebuffer fb(32, 32, fmt);
    if (reverse) {
      o.draw.depth_func = DepthFunc::greater;
      fb.clear_depth_near();
    }
    raster::draw_polygons(fb, pos, col, polys, o);
    int n = 0;
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i) n += fb.pixel(i, j).r == 255;
    return n;
  };
  EXPECT_EQ(count_near(true, DepthFormat::float32), covered);
  EXPECT_LT(count_near(false, DepthFormat::float32), covered / 2);
  EXPECT_LT(count_near(false, DepthFormat::fixed24), covered / 2);
  EXPECT_EQ(count_near(false, DepthFormat::fixed32), covered);  // 2^-32 steps suffice here
  // Reverse-Z maps the near plane to 1 and the far plane to 0.
  raster::PipelineOptions o;
  o.mvp = raster::perspective(60, 1, 1, 10);
  o.viewport = {0, 0, 4, 4, 0.0, 1.0};
  o.reverse_z = true;
  o.draw.depth_func = DepthFunc::always;
  o.cull = raster::CullMode::none;
  const std::vector<std::array<double, 3>> q = {{-5, -5, -1}, {5, -5, -1}, {5, 5, -1}, {-5, 5, -1}};
  const std::vector<std::array<float, 4>> qc(4, {1, 1, 1, 1});
  Framebuffer fb(4, 4);
  raster::draw_polygons(fb, q, qc, std::vector<std::vector<std::uint32_t>>{{0, 1, 2, 3}}, o);
  EXPECT_EQ(fb.depth(1, 1), 1.0f);
}

}  // namespace
