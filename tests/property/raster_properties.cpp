// Rasterization properties without the oracle (full case count): the three
// kernels agree on grid input; even-odd is additive mod 2; meshes are
// watertight (fans and jittered quad grids, filled piece by piece, cover
// each pixel of their outline exactly once and nothing outside). The oracle
// comparisons are in raster_oracle_properties.cpp.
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

}  // namespace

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
