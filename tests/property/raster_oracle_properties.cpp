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
