// libFuzzer harness for the Boolean operations: the bytes decode into an
// operation, fill rules and two operands (clipkit/testing/boolean_cases.hpp:
// random rings on small grids, stars with holes, cells sharing edges, grid
// walks, benchmark-style random rings, combs, shifted copies, convex
// windows; repeats, spikes, reversals, scaling), and every kernel's result is
// checked: canonical, valid by the independent OGC checker, nesting tree
// consistent, exact == the CGAL reference vertex for vertex, fixed and float
// equal to it off the general path and within the snapping bound on it.
#include <cstddef>
#include <cstdint>
#include <span>

#include "clipkit/testing/boolean_cases.hpp"
#include "fuzz_common.hpp"

namespace ck = clipkit;
namespace ckt = clipkit::testing;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const ckt::BooleanCase c = ckt::decode_boolean_case(std::span<const std::uint8_t>(data, size));
  auto describe = [&] { return ckt::text_of(c); };
  const ck::MultiPolygon<ck::Rational> ref =
      ck::oracle::reference_boolean(c.op, c.a, c.b, c.fa, c.fb);
  ck::fuzz::CaseChecker("fuzz_boolean", "float", describe)
      .expect(ckt::check_boolean<ck::FloatKernel>(c, &ref), "valid result of the operation");
  ck::fuzz::CaseChecker("fuzz_boolean", "fixed", describe)
      .expect(ckt::check_boolean<ck::FixedKernel>(c, &ref), "valid result of the operation");
  ck::fuzz::CaseChecker("fuzz_boolean", "exact", describe)
      .expect(ckt::check_boolean<ck::ExactKernel>(c, &ref), "valid result of the operation");
  return 0;
}
