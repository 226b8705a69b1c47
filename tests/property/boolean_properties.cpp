// Boolean-operation properties. Cases come from the fuzz harness's decoder
// (clipkit/testing/boolean_cases.hpp), so a failure found by either
// reproduces in both; each runs the CGAL reference, so this file is in the
// oracle-heavy binary.
//   - every kernel passes the exact contract (check_boolean: canonical, OGC
//     valid by the independent checker, nesting, exact == oracle, rounded
//     kernels equal off the general path and within the snapping bound on
//     it, every rounded vertex within g/2 of the exact arrangement), and the
//     float kernel also on input with bits finer than its grid;
//   - laws, exact kernel, on the results themselves: A ∪ B = B ∪ A,
//     A ∩ B = B ∩ A, A ∩ A = A ∪ A = A, (A \ B) ∩ B = ∅,
//     area(A ∪ B) + area(A ∩ B) = area(A) + area(B),
//     A xor B = (A ∪ B) \ (A ∩ B);
//   - independence of ring orientation (even-odd, and non-zero with every
//     ring of both operands reversed; positive <-> negative likewise) and of
//     the starting vertex;
//   - the convex-window fast path equals the general machinery.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <vector>

#include "clipkit/testing/boolean_cases.hpp"
#include "raster_property_util.hpp"

namespace ck = clipkit;
namespace ckt = clipkit::testing;

namespace {

using ck::BooleanOp;
using ck::FillRule;
using ck::Rational;
using ckt::expect_ok;
using E = ck::ExactKernel;
using Rings = std::vector<ck::Ring<Rational>>;
using MP = ck::MultiPolygon<Rational>;

ckt::BooleanCase gen_case() {
  const auto bytes = *rc::gen::container<std::vector<std::uint8_t>>(
      *rc::gen::inRange<std::size_t>(8, 200),
      rc::gen::map(rc::gen::inRange(0, 256), [](int v) { return std::uint8_t(v); }));
  return ckt::decode_boolean_case(std::span<const std::uint8_t>(bytes));
}

MP op(BooleanOp o, const Rings& a, const Rings& b, FillRule fa = FillRule::even_odd,
      FillRule fb = FillRule::even_odd, bool fast = true) {
  ck::BooleanOptions opts;
  opts.fill = fa;
  opts.clip_fill = fb;
  opts.convex_fast_path = fast;
  return ck::boolean_op<E>(o, std::span<const ck::Ring<Rational>>(a),
                           std::span<const ck::Ring<Rational>>(b), opts)
      .polygons;
}
// A result's rings as an operand (even-odd region = the result).
Rings rings(const MP& mp) {
  return ck::oracle::rings_of(mp);
}

template <ck::Kernel K>
void valid() {
  const ckt::BooleanCase c = gen_case();
  RC_TAG(c.kind);
  expect_ok(ckt::check_boolean<K>(c), ckt::text_of(c));
}

Rings reversed(Rings r) {
  for (auto& x : r) std::reverse(x.begin(), x.end());
  return r;
}
Rings rotated(Rings r) {
  for (auto& x : r)
    if (!x.empty()) std::rotate(x.begin(), x.begin() + static_cast<long>(x.size() / 3), x.end());
  return r;
}
FillRule mirrored(FillRule f) {
  if (f == FillRule::positive) return FillRule::negative;
  if (f == FillRule::negative) return FillRule::positive;
  return f;
}

}  // namespace

RC_GTEST_PROP(BooleanFloat, valid, ()) {
  valid<ck::FloatKernel>();
}
// The float kernel on input with bits finer than its snap grid
// (testing::with_bits_finer_than_the_float_grid: coordinates near 2^53, odd
// ones off the grid of unit 2). Snap rounding
// must work on the original segments: check_boolean checks, among the rest,
// that every output vertex lies within half a grid unit of an input vertex
// or an exact crossing of two input edges.
RC_GTEST_PROP(BooleanFloat, valid_with_bits_finer_than_the_grid, ()) {
  ckt::BooleanCase c = gen_case();
  ckt::with_bits_finer_than_the_float_grid({&c.a, &c.b}, *rc::gen::arbitrary<std::uint64_t>());
  RC_TAG(c.kind);
  expect_ok(ckt::check_boolean<ck::FloatKernel>(c), ckt::text_of(c));
}
RC_GTEST_PROP(BooleanFixed, valid, ()) {
  valid<ck::FixedKernel>();
}
RC_GTEST_PROP(BooleanExact, valid, ()) {
  valid<ck::ExactKernel>();
}

RC_GTEST_PROP(BooleanLaws, commutative_idempotent_disjoint, ()) {
  const ckt::BooleanCase c = gen_case();
  RC_TAG(c.kind);
  // Both operands as their regions under their rules (the laws are about regions).
  const MP A = op(BooleanOp::union_, c.a, {}, c.fa), B = op(BooleanOp::union_, c.b, {}, c.fb);
  const Rings a = rings(A), b = rings(B);
  const MP uni = op(BooleanOp::union_, a, b), inter = op(BooleanOp::intersection, a, b);
  RC_ASSERT(uni == op(BooleanOp::union_, b, a));
  RC_ASSERT(inter == op(BooleanOp::intersection, b, a));
  RC_ASSERT(op(BooleanOp::xor_, a, b) == op(BooleanOp::xor_, b, a));
  RC_ASSERT(op(BooleanOp::intersection, a, a) == A);
  RC_ASSERT(op(BooleanOp::union_, a, a) == A);
  RC_ASSERT(op(BooleanOp::difference, a, a).empty());
  const MP diff = op(BooleanOp::difference, a, b);
  RC_ASSERT(op(BooleanOp::intersection, rings(diff), b).empty());
  RC_ASSERT(ck::area<E>(uni) + ck::area<E>(inter) == ck::area<E>(A) + ck::area<E>(B));
  RC_ASSERT(op(BooleanOp::xor_, a, b) == op(BooleanOp::difference, rings(uni), rings(inter)));
  // The operation on the raw operands equals the operation on their regions.
  RC_ASSERT(op(c.op, c.a, c.b, c.fa, c.fb) == op(c.op, a, b));
}

RC_GTEST_PROP(BooleanLaws, orientation_and_start_invariance, ()) {
  const ckt::BooleanCase c = gen_case();
  RC_TAG(c.kind);
  const MP base = op(c.op, c.a, c.b, c.fa, c.fb);
  RC_ASSERT(op(c.op, rotated(c.a), rotated(c.b), c.fa, c.fb) == base);
  // Reversing every ring negates every winding number.
  RC_ASSERT(op(c.op, reversed(c.a), reversed(c.b), mirrored(c.fa), mirrored(c.fb)) == base);
  if (c.fa == FillRule::even_odd && c.fb == FillRule::even_odd) {
    Rings a = c.a;
    if (!a.empty()) std::reverse(a.front().begin(), a.front().end());  // one ring only
    RC_ASSERT(op(c.op, a, c.b) == base);
  }
}

RC_GTEST_PROP(BooleanLaws, convex_fast_path_agrees, ()) {
  ckt::BooleanCase c = gen_case();
  RC_TAG(c.kind);
  // Intersection with the case's clip when it is one convex ring (the
  // decoder's convex kind), else with a box over the subject.
  if (c.b.size() != 1 || c.kind.find("convex") == std::string::npos) {
    const ck::Ring<Rational> box{{0, 0}, {5, 1}, {6, 7}, {1, 6}};
    c.b = {box};
  }
  const MP fast = op(BooleanOp::intersection, c.a, c.b, c.fa, c.fb, true);
  const MP slow = op(BooleanOp::intersection, c.a, c.b, c.fa, c.fb, false);
  RC_ASSERT(fast == slow);
  ck::BooleanOptions o;
  o.fill = c.fa;
  o.clip_fill = c.fb;
  const auto r =
      ck::boolean_op<E>(BooleanOp::intersection, std::span<const ck::Ring<Rational>>(c.a),
                        std::span<const ck::Ring<Rational>>(c.b), o);
  RC_ASSERT(r.path == ck::BooleanPath::convex);
}
