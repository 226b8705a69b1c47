// clipkit::InvalidInput: the single exception type for bad input at the API boundary.
#pragma once

#include <stdexcept>
#include <string>

namespace clipkit {

// Thrown when input violates a documented precondition (NaN, infinity, a value
// outside a kernel's range, an inverted or zero-area window, malformed text).
// The message names the offending value and the limit it broke. Inner loops
// never throw: everything is validated before an algorithm runs.
class InvalidInput : public std::invalid_argument {
 public:
  explicit InvalidInput(const std::string& what) : std::invalid_argument(what) {}
};

}  // namespace clipkit
