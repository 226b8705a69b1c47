// The line-clipping chapter's oracle check: every kernel and algorithm on the
// same degenerate-biased random cases, compared with clipkit::oracle.
//
// For each case the exact input is first converted to the kernel (float:
// nearest double; fixed: nearest grid unit), and the oracle is run on the
// converted input, so that every difference is the kernel's own. The verdict
// is clipkit::testing's contract (include/clipkit/testing/contracts.hpp: the
// same checkers the property tests and the fuzzer use), counted per part:
// status, endpoints (or a changed accepted segment), parameters t0/t1; the
// float kernel's worst coordinate error is reported in ulps of M.
// Inputs that leave a kernel's domain after conversion (out of range, or a
// window that collapses on the fixed grid) are counted as skipped.
#pragma once

#include <vector>

#include "report.hpp"

namespace clipkit::cli {

std::vector<AgreementRow> line_agreement(const DemoOptions& opt);

}  // namespace clipkit::cli
