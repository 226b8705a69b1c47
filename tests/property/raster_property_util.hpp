// Shared by the raster property files: random byte strings for the case
// decoders of clipkit/testing/raster_cases.hpp, and failure reporting.
#pragma once

#include <rapidcheck.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace clipkit::testing {

inline std::vector<std::uint8_t> gen_case_bytes() {
  return *rc::gen::container<std::vector<std::uint8_t>>(*rc::gen::inRange<std::size_t>(8, 160),
                                                        rc::gen::arbitrary<std::uint8_t>());
}

inline void expect_ok(const std::optional<std::string>& failure, const std::string& input) {
  if (failure) RC_FAIL(*failure + "\n  input: " + input);
}

}  // namespace clipkit::testing
