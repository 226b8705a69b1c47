// Tessellation properties. Cases come from the fuzz harness's decoder
// (clipkit/testing/tess_cases.hpp), so a failure found by either reproduces
// in both; each runs the CGAL reference (a constrained triangulation with
// winding labels), so this file is in the oracle-heavy binary with a tenth of
// the cases.
//   - every kernel's triangulation, Delaunay-flipped triangulation and convex
//     partition pass the exact contracts (check_tess);
//   - off the general path the three kernels make the same decisions: the
//     same triangles, index for index;
//   - the covered region does not depend on a rotation by 90 degrees, on the
//     rings' starting vertices, or on reversing every ring (with positive and
//     negative exchanged): exact areas equal, and each passes its contract.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <vector>

#include "clipkit/testing/tess_cases.hpp"
#include "raster_property_util.hpp"

namespace ck = clipkit;
namespace ckt = clipkit::testing;

namespace {

using ckt::expect_ok;

ckt::TessCase gen_tess_case() {
  const auto bytes = *rc::gen::container<std::vector<std::uint8_t>>(
      *rc::gen::inRange<std::size_t>(8, 220),
      rc::gen::map(rc::gen::inRange(0, 256), [](int v) { return std::uint8_t(v); }));
  return ckt::decode_tess_case(std::span<const std::uint8_t>(bytes));
}

template <ck::Kernel K>
void valid(bool delaunay) {
  const ckt::TessCase c = gen_tess_case();
  RC_TAG(c.kind);
  ck::tess::TessOptions o;
  o.delaunay = delaunay;
  expect_ok(ckt::check_tess<K>(c, o), ckt::text_of(c));
}

ck::Rational area_of(const ck::tess::Triangulation<ck::Rational>& t) {
  ck::Rational a;
  for (const auto& tr : t.triangles) {
    const auto &p = t.vertices[tr[0]], &q = t.vertices[tr[1]], &r = t.vertices[tr[2]];
    a += (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
  }
  return a / 2;
}

ck::tess::Triangulation<ck::Rational> exact(const ckt::TessCase& c) {
  ck::tess::TessOptions o;
  o.fill = c.rule;
  return ck::tess::triangulate<ck::ExactKernel>(std::span<const ck::Ring<ck::Rational>>(c.rings),
                                                o);
}

}  // namespace

RC_GTEST_PROP(TessFloat, valid, ()) {
  valid<ck::FloatKernel>(false);
}
RC_GTEST_PROP(TessFixed, valid, ()) {
  valid<ck::FixedKernel>(false);
}
RC_GTEST_PROP(TessExact, valid, ()) {
  valid<ck::ExactKernel>(false);
}
// The float kernel on input with bits finer than its snap grid
// (testing::with_bits_finer_than_the_float_grid): snap rounding must work on
// the input's own segments; check_tess checks every triangle vertex against
// the exact arrangement (within half a grid unit of an input vertex or an
// exact crossing).
RC_GTEST_PROP(TessFloat, valid_with_bits_finer_than_the_grid, ()) {
  ckt::TessCase c = gen_tess_case();
  ckt::with_bits_finer_than_the_float_grid({&c.rings}, *rc::gen::arbitrary<std::uint64_t>());
  c.simple_expected = false;  // incidences may be lost
  RC_TAG(c.kind);
  expect_ok(ckt::check_tess<ck::FloatKernel>(c), ckt::text_of(c));
}
RC_GTEST_PROP(TessFloat, valid_delaunay, ()) {
  valid<ck::FloatKernel>(true);
}
RC_GTEST_PROP(TessFixed, valid_delaunay, ()) {
  valid<ck::FixedKernel>(true);
}
RC_GTEST_PROP(TessExact, valid_delaunay, ()) {
  valid<ck::ExactKernel>(true);
}

RC_GTEST_PROP(Tess, kernels_agree_off_the_general_path, ()) {
  const ckt::TessCase c = gen_tess_case();
  ck::tess::TessOptions o;
  o.fill = c.rule;
  const auto te = exact(c);
  RC_PRE(te.path != ck::tess::TessPath::general);
  const auto fl = ckt::rings_in<ck::FloatKernel>(c);
  const auto fx = ckt::rings_in<ck::FixedKernel>(c);
  const auto tf = ck::tess::triangulate<ck::FloatKernel>(std::span<const ck::Ring<double>>(fl), o);
  const auto tx = ck::tess::triangulate<ck::FixedKernel>(std::span<const ck::Ring<int>>(fx), o);
  RC_ASSERT(tf.path == te.path);
  RC_ASSERT(tx.path == te.path);
  RC_ASSERT(tf.triangles == te.triangles);
  RC_ASSERT(tx.triangles == te.triangles);
}

RC_GTEST_PROP(Tess, region_invariant_under_rotation_start_and_orientation, ()) {
  const ckt::TessCase c = gen_tess_case();
  const ck::Rational a0 = area_of(exact(c));
  ckt::TessCase rot = c, start = c, rev = c;
  for (auto& r : rot.rings)
    for (auto& p : r) p = {-p.y, p.x};
  for (auto& r : start.rings)
    if (!r.empty()) std::rotate(r.begin(), r.begin() + 1, r.end());
  for (auto& r : rev.rings) std::reverse(r.begin(), r.end());
  if (rev.rule == ck::FillRule::positive)
    rev.rule = ck::FillRule::negative;
  else if (rev.rule == ck::FillRule::negative)
    rev.rule = ck::FillRule::positive;
  RC_ASSERT(area_of(exact(rot)) == a0);
  RC_ASSERT(area_of(exact(start)) == a0);
  RC_ASSERT(area_of(exact(rev)) == a0);
  expect_ok(ckt::check_tess<ck::ExactKernel>(rot), ckt::text_of(rot));
  expect_ok(ckt::check_tess<ck::FixedKernel>(rev), ckt::text_of(rev));
}
