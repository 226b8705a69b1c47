// libFuzzer harness for my::liang_barsky: clipkit's byte decoder turns the
// fuzzer's bytes into a degenerate-biased window and segment; any disagreement
// with the exact oracle aborts (and libFuzzer keeps the input).
//   ./fuzz_my_clipper -max_total_time=60 corpus/
#include <clipkit/testing/fuzz_decoder.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "agrees_with_oracle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  clipkit::testing::ByteReader bytes(data, size);
  const auto decoded = clipkit::testing::decode_rect_case<clipkit::FixedKernel>(bytes);
  if (!decoded || !my::on_small_grid(decoded->first, decoded->second)) return 0;
  const auto& [w, s] = *decoded;
  if (const auto bad = my::disagreement(w, s)) {
    std::fprintf(stderr, "window [%d, %d] x [%d, %d], segment (%d, %d) -> (%d, %d): %s\n", w.xmin,
                 w.xmax, w.ymin, w.ymax, s.a.x, s.a.y, s.b.x, s.b.y, bad->c_str());
    std::abort();
  }
  return 0;
}
