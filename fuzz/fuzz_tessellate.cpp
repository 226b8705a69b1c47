// libFuzzer harness for tessellation: the bytes decode into a polygon set
// and a fill rule (clipkit/testing/tess_cases.hpp: random rings on small
// grids, stars with holes, touching cells, grid walks, benchmark-style
// random rings, combs; repeated vertices, spikes, reversals, scaling), and
// every kernel's triangulation (plain, and with Delaunay flips when the first
// byte's top bit is set) and convex partition are checked against the exact
// CGAL reference (clipkit::oracle::reference_tessellation) with the
// independent validity checker (oracle/triangulation_check.hpp).
#include <cstddef>
#include <cstdint>
#include <span>

#include "clipkit/testing/tess_cases.hpp"
#include "fuzz_common.hpp"

namespace ck = clipkit;
namespace ckt = clipkit::testing;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const ckt::TessCase c = ckt::decode_tess_case(std::span<const std::uint8_t>(data, size));
  ck::tess::TessOptions opts;
  opts.delaunay = (data[0] & 0x80) != 0;
  auto describe = [&] { return ckt::text_of(c); };
  const ck::oracle::TessReference ref = ck::oracle::reference_tessellation(c.rings, c.rule);
  ck::fuzz::CaseChecker("fuzz_tessellate", "float", describe)
      .expect(ckt::check_tess<ck::FloatKernel>(c, opts, &ref), "valid triangulation of the region");
  ck::fuzz::CaseChecker("fuzz_tessellate", "fixed", describe)
      .expect(ckt::check_tess<ck::FixedKernel>(c, opts, &ref), "valid triangulation of the region");
  ck::fuzz::CaseChecker("fuzz_tessellate", "exact", describe)
      .expect(ckt::check_tess<ck::ExactKernel>(c, opts, &ref), "valid triangulation of the region");
  return 0;
}
