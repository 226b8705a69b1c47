// The planar engine's working storage (tessellation and Boolean operations,
// docs/ALGORITHMS.md "Working storage").
//
// Each thread keeps the engine's buffers between calls so that repeated calls
// on small inputs do not allocate. When a call returns (normally or by an
// exception) the thread's buffers are trimmed to its budget: by default
// kDefaultWorkspaceBytes (960 KiB) in all, whatever the call processed (enough
// for the buffers of a simple polygon of about 4,000 vertices), so a program
// that calls clipkit once keeps under 1 MiB. A caller that makes
// many calls on large inputs and wants the buffers kept asks for it:
//
//   {
//     clipkit::KeepWorkspace keep;          // this thread keeps everything
//     for (...) clipkit::boolean_op<K>(...);
//   }                                       // trimmed back to the default here
//
// Budgets are per thread; KeepWorkspace objects nest (each restores the
// budget it found).
#pragma once

#include <cstddef>

namespace clipkit {

inline constexpr std::size_t kDefaultWorkspaceBytes = std::size_t(960) << 10;

// The calling thread's budget: the bytes of working storage it keeps between calls.
std::size_t workspace_budget();

// Trims the calling thread's working storage to its budget now.
void trim_workspace();

// While alive, the calling thread keeps up to `bytes` of working storage
// between calls (default: no limit). The destructor restores the previous
// budget and trims to it.
class KeepWorkspace {
 public:
  explicit KeepWorkspace(std::size_t bytes = static_cast<std::size_t>(-1));
  ~KeepWorkspace();
  KeepWorkspace(const KeepWorkspace&) = delete;
  KeepWorkspace& operator=(const KeepWorkspace&) = delete;

 private:
  std::size_t previous_;
};

}  // namespace clipkit
