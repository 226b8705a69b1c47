// Working-storage budgets (include/clipkit/core/workspace.hpp).
#include "clipkit/core/workspace.hpp"

#include "planar.hpp"
#include "workspace.hpp"

namespace clipkit {

namespace {
std::size_t& budget_of_thread() {
  thread_local std::size_t budget = kDefaultWorkspaceBytes;
  return budget;
}
}  // namespace

std::size_t workspace_budget() {
  return budget_of_thread();
}

void trim_workspace() {
  std::size_t budget = budget_of_thread();
  tess::detail::trim_all_workspaces(budget);
}

KeepWorkspace::KeepWorkspace(std::size_t bytes) : previous_(budget_of_thread()) {
  budget_of_thread() = bytes;
}

KeepWorkspace::~KeepWorkspace() {
  budget_of_thread() = previous_;
  trim_workspace();
}

namespace tess::detail {

void trim_all_workspaces(std::size_t& budget) {
  trim_boolean_workspaces(budget);
  trim_shared_spaces(budget);
  trim_kernel_spaces<FloatKernel>(budget);
  trim_kernel_spaces<FixedKernel>(budget);
  trim_kernel_spaces<ExactKernel>(budget);
}

}  // namespace tess::detail

}  // namespace clipkit
