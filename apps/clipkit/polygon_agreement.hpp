// The polygon-clipping chapter's oracle check: every kernel, both modes, box
// and convex windows, on the same degenerate-biased random polygons, judged
// by clipkit::testing's polygon contract (include/clipkit/testing/
// polygon_contracts.hpp: the checker the property tests and the fuzzer use).
// Inputs are on an integer grid, so every kernel sees the same input and
// every difference is the kernel's own rounding of the cut points.
#pragma once

#include <vector>

#include "report.hpp"

namespace clipkit::cli {

std::vector<AgreementRow> polygon_agreement(const DemoOptions& opt);

}  // namespace clipkit::cli
