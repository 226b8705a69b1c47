// libFuzzer harness for hidden-surface removal: the bytes decode into a small
// scene (clipkit/testing/pipeline_cases.hpp: window-space triangles, or
// object-space triangles through the pipeline's transform, frustum clipping
// and culling), and the z-buffer and the painter's algorithm (depth sort with
// splitting) are checked against the exact per-pixel nearest-surface oracle
// with rational depths (clipkit/testing/depth_oracle.hpp).
#include <cstddef>
#include <cstdint>
#include <span>

#include "clipkit/testing/pipeline_cases.hpp"
#include "fuzz_common.hpp"

namespace ckt = clipkit::testing;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const ckt::HsrScene scene = ckt::decode_hsr_scene(std::span<const std::uint8_t>(data, size));
  if (scene.indices.empty()) return 0;
  const clipkit::fuzz::CaseChecker check("fuzz_pipeline", "fixed",
                                         [&] { return ckt::text_of(scene); });
  check.expect(ckt::check_hsr(scene), "z-buffer and painter == exact nearest surface");
  return 0;
}
