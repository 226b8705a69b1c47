// Internal: the budget of the engine's per-thread working storage (src/tess/
// planar.hpp, snap_round.cpp, src/clip/boolean.cpp).
#pragma once

#include <cstddef>
#include <vector>

#include "clipkit/core/workspace.hpp"

namespace clipkit::tess::detail {

// The engine's buffers live in per-thread caches so that repeated calls on
// small inputs do not allocate. When a top-level call returns (normally or by
// an exception), WorkspaceTrim (planar.hpp) gives every buffer back to the
// system except those that fit, in a fixed order, into the thread's budget
// (clipkit::workspace_budget(), include/clipkit/core/workspace.hpp).

// Trims every per-thread buffer of the engine (all kernels, the tessellator's
// and the Boolean operations') to what is left of `budget`
// (src/tess/workspace.cpp).
void trim_all_workspaces(std::size_t& budget);
// The Boolean operations' part of it (src/clip/boolean.cpp).
void trim_boolean_workspaces(std::size_t& budget);

// Keeps v's capacity if it fits into what is left of `budget` (and charges
// it), releases it otherwise.
template <class T>
void keep_within(std::size_t& budget, std::vector<T>& v) {
  const std::size_t bytes = v.capacity() * sizeof(T);
  if (bytes <= budget) {
    budget -= bytes;
  } else {
    std::vector<T>().swap(v);
  }
}
template <class... V>
void keep_within_all(std::size_t& budget, V&... v) {
  (keep_within(budget, v), ...);
}

}  // namespace clipkit::tess::detail
