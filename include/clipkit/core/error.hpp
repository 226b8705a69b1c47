// clipkit::InvalidInput: the single exception type for bad input at the API boundary.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace clipkit {

// Thrown when input violates a documented precondition (NaN, infinity, a value
// outside a kernel's range, an inverted or zero-area window, malformed text).
// The message names the offending value and the limit it broke. Inner loops
// never throw: everything is validated before an algorithm runs.
class InvalidInput : public std::invalid_argument {
 public:
  explicit InvalidInput(const std::string& what) : std::invalid_argument(what) {}
};

// Thrown when valid input needs more work or memory than a documented,
// caller-adjustable limit allows (the message names the limit, its value and
// the option that raises it). A kind of InvalidInput, so one catch serves both;
// nothing is half-written when it is thrown.
class LimitExceeded : public InvalidInput {
 public:
  explicit LimitExceeded(const std::string& what) : InvalidInput(what) {}
};

// Input text quoted in an error message: at most `max_bytes` bytes of it, each
// control byte, DEL and byte >= 0x80 written as \xNN (so a message is one
// printable line, never cut short by a NUL), and "..." when the text was
// longer. Every message that echoes input uses it, so a message stays short
// whatever the input.
inline constexpr std::size_t kExcerptBytes = 40;
inline std::string excerpt(std::string_view text, std::size_t max_bytes = kExcerptBytes) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  const std::size_t n = text.size() < max_bytes ? text.size() : max_bytes;
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c >= 0x7f) {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  if (text.size() > max_bytes) out += "...";
  return out;
}

}  // namespace clipkit
