// Rasterization properties without the oracle (full case count): the three
// kernels agree on grid input; even-odd is additive mod 2; meshes are
// watertight (fans and jittered quad grids, filled piece by piece or drawn
// as triangles, cover each pixel of their outline exactly once and nothing
// outside); lines step once per major-axis pixel, are 8-connected, the same
// in both directions and in DDA and Bresenham; diamond-exit segments split
// at a point give the whole; XOR twice restores. The oracle
// comparisons are in raster_oracle_properties.cpp.
//
// Cases are decoded from random byte strings by the same decoder as
// fuzz_raster (clipkit/testing/raster_cases.hpp), so a failing case found
// by either is reproduced by both.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <type_traits>
#include <vector>

#include "clipkit/core/rational.hpp"
#include "clipkit/raster/fill.hpp"
#include "clipkit/raster/framebuffer.hpp"
#include "clipkit/raster/line.hpp"
#include "clipkit/raster/triangle.hpp"
#include "clipkit/testing/raster_cases.hpp"
#include "raster_property_util.hpp"

namespace ck = clipkit;
namespace ckt = clipkit::testing;

namespace {

using ckt::expect_ok;

template <ck::Kernel K>
void even_odd_is_xor() {
  const auto bytes = ckt::gen_case_bytes();
  ckt::ByteReader b(bytes.data(), bytes.size());
  const auto c = ckt::decode_raster_case(b, true);
  expect_ok(ckt::check_even_odd_xor<K>(c), ckt::text_of(c));
}

template <ck::Kernel K>
void fill_is_watertight() {
  const auto bytes = ckt::gen_case_bytes();
  ckt::ByteReader b(bytes.data(), bytes.size());
  const auto m = ckt::decode_raster_mesh(b);
  ck::raster::FillOptions o;
  o.tie = m.tie;
  auto cover = [&](const ckt::RRing& r) {
    const auto in = ckt::to_kernel<K>({r}, o.subpixel_bits);
    return ck::raster::coverage<K>(in.rings, m.width, m.height, o);
  };
  expect_ok(ckt::check_watertight(m, cover, std::string(K::name) + " fill"), "mesh");
}

// Scan conversion in bands of rows on several threads (FillOptions::threads)
// gives the spans of the one-thread walk, and fill_rings the same picture
// through a logic op: dense random rings (2-4 rings of 32-120 vertices, 24-48
// for the exact kernel, whose GMP crossings cost the most), vertices on the
// 1/8 grid in and around the framebuffer (half-integer rows: edge ends on
// sample rows, the tie rule), any fill rule, either tie rule, every kernel, 2, 3 or 7 threads.
template <ck::Kernel K>
void banded_fill_is_the_one_band_fill() {
  // Bands from 32 rows and 64 edges here (the library's limits are 128 and
  // 512), so that these small cases take the banded path.
  ck::raster::detail::set_fill_band_limits(32, 64);
  struct Restore {
    ~Restore() { ck::raster::detail::set_fill_band_limits(128, 512); }
  } restore;
  constexpr bool kExact = std::is_same_v<K, ck::ExactKernel>;
  const int w = *rc::gen::inRange(8, 81);
  const int h = kExact ? *rc::gen::inRange(32, 81) : *rc::gen::inRange(32, 151);
  std::vector<ckt::RRing> rings(static_cast<std::size_t>(*rc::gen::inRange(2, 5)));
  for (auto& r : rings) {
    const int n = kExact ? *rc::gen::inRange(24, 49) : *rc::gen::inRange(32, 121);
    for (int k = 0; k < n; ++k)
      // (At full size: rapidcheck scales inRange down in early cases, which
      // would put every vertex near the lower bound, outside the framebuffer.)
      r.push_back({ck::Rational(*rc::gen::resize(100, rc::gen::inRange(-32, 8 * w + 33)), 8),
                   ck::Rational(*rc::gen::resize(100, rc::gen::inRange(-32, 8 * h + 33)), 8)});
  }
  ck::raster::FillOptions o;
  o.fill = *rc::gen::element(ck::FillRule::nonzero, ck::FillRule::even_odd, ck::FillRule::positive,
                             ck::FillRule::abs_geq_two);
  o.tie = *rc::gen::element(ck::raster::TieRule::bottom_left, ck::raster::TieRule::top_left);
  const auto in = ckt::to_kernel<K>(rings, o.subpixel_bits);
  o.threads = 1;
  const auto one = ck::raster::scan_convert<K>(in.rings, w, h, o);
  RC_CLASSIFY(one.empty(), "nothing covered");
  o.threads = *rc::gen::element(2u, 3u, 7u);
  RC_ASSERT(ck::raster::scan_convert<K>(in.rings, w, h, o) == one);
  const auto picture = [&](unsigned threads) {
    ck::raster::Framebuffer fb(w, h);
    fb.clear({10, 20, 30, 255});
    fb.set_logic_op(ck::raster::LogicOp::xor_);
    o.threads = threads;
    ck::raster::fill_rings<K>(fb, in.rings, {200, 100, 50, 255}, o);
    return fb.colors();
  };
  RC_ASSERT(picture(o.threads) == picture(1));
}

}  // namespace

RC_GTEST_PROP(RasterFillBands, exact, ()) {
  banded_fill_is_the_one_band_fill<ck::ExactKernel>();
}
RC_GTEST_PROP(RasterFillBands, float_kernel, ()) {
  banded_fill_is_the_one_band_fill<ck::FloatKernel>();
}
RC_GTEST_PROP(RasterFillBands, fixed, ()) {
  banded_fill_is_the_one_band_fill<ck::FixedKernel>();
}

// On grid input the three kernels agree pixel for pixel (each equals the
// oracle on the same exact input; this checks it directly, without CGAL).
RC_GTEST_PROP(RasterFillKernels, agree_on_grid_input, ()) {
  const auto bytes = ckt::gen_case_bytes();
  ckt::ByteReader b(bytes.data(), bytes.size());
  const auto c = ckt::decode_raster_case(b, false);
  ck::raster::FillOptions o;
  o.fill = c.fill;
  o.tie = c.tie;
  const auto e = ck::raster::coverage<ck::ExactKernel>(
      ckt::to_kernel<ck::ExactKernel>(c.rings, 8).rings, c.width, c.height, o);
  const auto f = ck::raster::coverage<ck::FloatKernel>(
      ckt::to_kernel<ck::FloatKernel>(c.rings, 8).rings, c.width, c.height, o);
  const auto x = ck::raster::coverage<ck::FixedKernel>(
      ckt::to_kernel<ck::FixedKernel>(c.rings, 8).rings, c.width, c.height, o);
  RC_ASSERT(f == e);
  RC_ASSERT(x == e);
}

RC_GTEST_PROP(RasterFillExact, even_odd_is_xor, ()) {
  even_odd_is_xor<ck::ExactKernel>();
}
RC_GTEST_PROP(RasterFillFloat, even_odd_is_xor, ()) {
  even_odd_is_xor<ck::FloatKernel>();
}
RC_GTEST_PROP(RasterFillFixed, even_odd_is_xor, ()) {
  even_odd_is_xor<ck::FixedKernel>();
}

RC_GTEST_PROP(RasterFillExact, watertight, ()) {
  fill_is_watertight<ck::ExactKernel>();
}
RC_GTEST_PROP(RasterFillFloat, watertight, ()) {
  fill_is_watertight<ck::FloatKernel>();
}
RC_GTEST_PROP(RasterFillFixed, watertight, ()) {
  fill_is_watertight<ck::FixedKernel>();
}

// ---- triangles ----

// Meshes drawn triangle by triangle (the edge-function rasterizer) cover
// each pixel of their outline exactly once, in every kernel.
template <ck::Kernel K>
void triangles_are_watertight() {
  const auto bytes = ckt::gen_case_bytes();
  ckt::ByteReader b(bytes.data(), bytes.size());
  const auto m = ckt::decode_raster_mesh(b);
  ck::raster::FillOptions fo;
  fo.tie = m.tie;
  ck::raster::TriangleOptions to;
  to.tie = m.tie;
  if constexpr (std::is_same_v<K, ck::FixedKernel>)
    to.traversal = *rc::gen::element(ck::raster::Traversal::tiled, ck::raster::Traversal::scanline,
                                     ck::raster::Traversal::rows);
  auto cover = [&](const ckt::RRing& r) {
    const auto in = ckt::to_kernel<K>({r}, 8);
    const auto& q = in.rings.front();
    if (q.size() != 3) return ck::raster::coverage<K>(in.rings, m.width, m.height, fo);
    return ck::raster::triangle_coverage<K>(q[0], q[1], q[2], m.width, m.height, to);
  };
  expect_ok(ckt::check_watertight(m, cover, std::string(K::name) + " triangles"), "mesh");
}

RC_GTEST_PROP(RasterTriangleExact, watertight, ()) {
  triangles_are_watertight<ck::ExactKernel>();
}
RC_GTEST_PROP(RasterTriangleFloat, watertight, ()) {
  triangles_are_watertight<ck::FloatKernel>();
}
RC_GTEST_PROP(RasterTriangleFixed, watertight, ()) {
  triangles_are_watertight<ck::FixedKernel>();
}

// ---- lines ----

namespace {

ck::raster::Pixel gen_endpoint() {
  const int r = *rc::gen::element(4, 40, 5000, 1 << 20);
  return {*rc::gen::inRange(-r, r + 1), *rc::gen::inRange(-r, r + 1)};
}

}  // namespace

// Bresenham: max(|dx|, |dy|) + 1 pixels, one per major-axis step, 8-connected,
// the same set in either direction; the DDA gives the same pixels in order.
RC_GTEST_PROP(RasterLines, bresenham_steps_connectivity_symmetry_and_dda, ()) {
  const auto a = gen_endpoint();
  auto b = gen_endpoint();
  if (*rc::gen::inRange(0, 4) == 0) b = {a.x + *rc::gen::inRange(-3, 4), a.y};  // near-axis
  const std::int64_t dx = std::int64_t(b.x) - a.x, dy = std::int64_t(b.y) - a.y;
  RC_PRE(std::max(std::abs(dx), std::abs(dy)) <= (1 << 16));
  const auto fwd = ck::raster::bresenham_line(a, b);
  const std::size_t n = static_cast<std::size_t>(std::max(std::abs(dx), std::abs(dy))) + 1;
  RC_ASSERT(fwd.size() == n);
  RC_ASSERT(fwd.front() == a);
  RC_ASSERT(fwd.back() == b);
  const bool x_major = std::abs(dx) >= std::abs(dy);
  for (std::size_t k = 1; k < fwd.size(); ++k) {
    const std::int64_t sx = std::int64_t(fwd[k].x) - fwd[k - 1].x,
                       sy = std::int64_t(fwd[k].y) - fwd[k - 1].y;
    RC_ASSERT(std::abs(sx) <= 1);
    RC_ASSERT(std::abs(sy) <= 1);
    RC_ASSERT((x_major ? std::abs(sx) : std::abs(sy)) == 1);  // one pixel per major step
  }
  auto rev = ck::raster::bresenham_line(b, a);
  std::reverse(rev.begin(), rev.end());
  RC_ASSERT(rev == fwd);
  RC_ASSERT(ck::raster::dda_line(a.x, a.y, b.x, b.y) == fwd);
}

// Diamond exit: splitting a segment at a point on it gives the same pixels
// as the whole, each once (what lets polylines draw shared vertices once).
RC_GTEST_PROP(RasterLines, diamond_exit_split_is_the_whole, ()) {
  const int bits = *rc::gen::element(0, 2, 8);
  const int r = (*rc::gen::inRange(2, 40)) << bits;
  const std::int32_t xa = *rc::gen::inRange(-r, r), ya = *rc::gen::inRange(-r, r);
  const std::int32_t dx = *rc::gen::inRange(-r, r), dy = *rc::gen::inRange(-r, r);
  const int k = *rc::gen::inRange(1, 4), n = 4;  // split at k/n of the way (on the grid)
  const std::int32_t xm = xa + (dx / n) * k, ym = ya + (dy / n) * k;
  const std::int32_t xb = xa + (dx / n) * n, yb = ya + (dy / n) * n;
  const auto whole = ck::raster::diamond_exit_line(xa, ya, xb, yb, bits);
  auto parts = ck::raster::diamond_exit_line(xa, ya, xm, ym, bits);
  const auto second = ck::raster::diamond_exit_line(xm, ym, xb, yb, bits);
  parts.insert(parts.end(), second.begin(), second.end());
  RC_ASSERT(parts == whole);
}

// XOR twice restores any framebuffer, through a styled line.
RC_GTEST_PROP(RasterLines, xor_twice_restores, ()) {
  ck::raster::Framebuffer fb(12, 9);
  for (int j = 0; j < 9; ++j)
    for (int i = 0; i < 12; ++i)
      fb.set_pixel(i, j,
                   {*rc::gen::arbitrary<std::uint8_t>(), *rc::gen::arbitrary<std::uint8_t>(),
                    *rc::gen::arbitrary<std::uint8_t>(), *rc::gen::arbitrary<std::uint8_t>()});
  const auto before = fb;
  fb.set_logic_op(ck::raster::LogicOp::xor_);
  ck::raster::LineStyle st;
  st.c0 = {*rc::gen::arbitrary<std::uint8_t>(), 1, 2, 3};
  st.c1 = {9, *rc::gen::arbitrary<std::uint8_t>(), 7, 200};
  st.stipple.pattern = *rc::gen::arbitrary<std::uint16_t>();
  st.stipple.factor = *rc::gen::inRange(1, 5);
  const auto line =
      ck::raster::bresenham_line({*rc::gen::inRange(-5, 17), *rc::gen::inRange(-5, 14)},
                                 {*rc::gen::inRange(-5, 17), *rc::gen::inRange(-5, 14)});
  for (int pass = 0; pass < 2; ++pass) {
    std::uint32_t counter = 0;
    ck::raster::draw_fragments(fb, line, st, counter);
  }
  RC_ASSERT(fb == before);
}
