// Rasterization against the oracle: every kernel's polygon fill equals the
// CGAL oracle's exact coverage of the kernel's input (all fill rules, both
// tie rules, grid and off-grid input). A CGAL arrangement and a point
// location per pixel per case: this file runs in the oracle-heavy property
// binary with a tenth of the cases.
//
// Cases are decoded from random byte strings by the same decoder as
// fuzz_raster (clipkit/testing/raster_cases.hpp), so a failing case found
// by either is reproduced by both.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <vector>

#include "clipkit/raster/triangle.hpp"
#include "clipkit/testing/raster_cases.hpp"
#include "raster_property_util.hpp"

namespace ck = clipkit;
namespace ckt = clipkit::testing;

namespace {

using ckt::expect_ok;

template <ck::Kernel K>
void coverage_equals_oracle(bool off_grid) {
  const auto bytes = ckt::gen_case_bytes();
  ckt::ByteReader b(bytes.data(), bytes.size());
  const auto c = ckt::decode_raster_case(b, off_grid);
  expect_ok(ckt::check_coverage<K>(c), ckt::text_of(c));
}

}  // namespace

RC_GTEST_PROP(RasterFillExact, coverage_equals_oracle, ()) {
  coverage_equals_oracle<ck::ExactKernel>(true);
}
RC_GTEST_PROP(RasterFillFloat, coverage_equals_oracle_grid, ()) {
  coverage_equals_oracle<ck::FloatKernel>(false);
}
RC_GTEST_PROP(RasterFillFloat, coverage_equals_oracle_off_grid, ()) {
  coverage_equals_oracle<ck::FloatKernel>(true);
}
RC_GTEST_PROP(RasterFillFixed, coverage_equals_oracle_grid, ()) {
  coverage_equals_oracle<ck::FixedKernel>(false);
}
RC_GTEST_PROP(RasterFillFixed, coverage_equals_oracle_snapped, ()) {
  coverage_equals_oracle<ck::FixedKernel>(true);
}

// Triangles (edge functions) equal the oracle's non-zero coverage of the
// ring {a, b, c}, every kernel, on grid and off-grid input; the fixed
// kernel's traversals and arithmetic paths all give it.
template <ck::Kernel K>
void triangle_equals_oracle(bool off_grid) {
  const auto bytes = ckt::gen_case_bytes();
  ckt::ByteReader b(bytes.data(), bytes.size());
  const auto c = ckt::decode_raster_case(b, off_grid);
  for (const auto& r : c.rings) {
    if (r.size() < 3) continue;
    const ckt::RRing tri(r.begin(), r.begin() + 3);
    const auto in = ckt::to_kernel<K>({tri}, 8);
    const auto want = ck::oracle::exact_coverage(in.exact, c.width, c.height,
                                                 ck::raster::FillRule::nonzero, c.tie);
    ck::raster::TriangleOptions o;
    o.tie = c.tie;
    if constexpr (std::is_same_v<K, ck::FixedKernel>) {
      o.traversal = *rc::gen::element(ck::raster::Traversal::tiled, ck::raster::Traversal::scanline,
                                      ck::raster::Traversal::rows);
      o.arithmetic = *rc::gen::element(ck::raster::EdgeArithmetic::automatic,
                                       ck::raster::EdgeArithmetic::int64);
    }
    const auto& q = in.rings.front();
    const auto got = ck::raster::triangle_coverage<K>(q[0], q[1], q[2], c.width, c.height, o);
    if (got != want)
      RC_FAIL(std::string(K::name) + " triangle " + ckt::text_of(tri) + " " +
              std::string(ck::raster::to_string(c.tie)) + "\n  got\n" +
              ckt::picture(got, c.width, c.height) + "  oracle\n" +
              ckt::picture(want, c.width, c.height));
  }
}

RC_GTEST_PROP(RasterTriangleExact, coverage_equals_oracle, ()) {
  triangle_equals_oracle<ck::ExactKernel>(true);
}
RC_GTEST_PROP(RasterTriangleFloat, coverage_equals_oracle, ()) {
  triangle_equals_oracle<ck::FloatKernel>(true);
}
RC_GTEST_PROP(RasterTriangleFixed, coverage_equals_oracle_grid, ()) {
  triangle_equals_oracle<ck::FixedKernel>(false);
}
RC_GTEST_PROP(RasterTriangleFixed, coverage_equals_oracle_snapped, ()) {
  triangle_equals_oracle<ck::FixedKernel>(true);
}
