// Shared by the bench suites: what a timed pass returns, so that every
// implementation's results are consumed the same way.
#pragma once

#include <cstddef>

namespace clipkit_bench {

// One pass over a workload: how many results were non-empty, and a checksum
// over them that keeps the compiler from discarding the work.
struct Totals {
  std::size_t nonempty = 0;
  double checksum = 0;
};

}  // namespace clipkit_bench
