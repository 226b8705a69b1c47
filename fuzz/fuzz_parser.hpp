// Shared pieces of the parser harnesses (fuzz_wkt, fuzz_batch, fuzz_obj,
// fuzz_number). The bytes go straight to one parser; the contract is a parse
// result or clipkit::InvalidInput, never a crash, an abort, a hang or
// unbounded memory (CI runs with -timeout and -rss_limit_mb), plus the
// parser's own round-trip properties. Any other exception, or a broken
// property, prints the input and aborts, so libFuzzer keeps it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "clipkit/core/error.hpp"

namespace clipkit::fuzz {

// Inputs above this size are skipped: the parsers are linear, and larger
// inputs only slow the search down.
inline constexpr std::size_t kMaxParserInput = 1 << 16;

[[noreturn]] inline void parser_violation(std::string_view harness, std::string_view input,
                                          const std::string& what) {
  std::fprintf(stderr, "\n==== clipkit %.*s: contract violation ====\n%s\ninput (%zu bytes): %s\n",
               static_cast<int>(harness.size()), harness.data(), what.c_str(), input.size(),
               excerpt(input, 400).c_str());
  std::abort();
}

// Runs parse(); an InvalidInput is a valid answer (the input is bad), and
// must have a message of bounded length on one printable line.
template <class F>
void expect_parse_or_invalid(std::string_view harness, std::string_view input, F&& parse) {
  try {
    parse();
  } catch (const InvalidInput& e) {
    const std::string_view m = e.what();
    if (m.empty()) parser_violation(harness, input, "InvalidInput with an empty message");
    if (m.size() > 4096)
      parser_violation(harness, input,
                       "InvalidInput message of " + std::to_string(m.size()) + " bytes");
    for (const char c : m)
      if (static_cast<unsigned char>(c) < 0x20)
        parser_violation(harness, input,
                         "InvalidInput message with a control byte: " + excerpt(m, 400));
  } catch (const std::exception& e) {
    parser_violation(harness, input, std::string("unexpected exception: ") + e.what());
  }
}

}  // namespace clipkit::fuzz
