// The line-clipping chapter's oracle check: every kernel and algorithm on the
// same degenerate-biased random cases, compared with clipkit::oracle.
//
// For each case the exact input is first converted to the kernel (float:
// nearest double; fixed: nearest grid unit), and the oracle is run on the
// converted input, so that every difference is the kernel's own:
//   status:   oracle empty -> rejected; t0 == 0 and t1 == 1 -> accepted; else clipped.
//   exact:    endpoints and parameters must equal the oracle's.
//   fixed:    endpoints must equal the oracle's rounded to the nearest grid
//             unit, ties to even (round_to_grid_mpz with 0 bits: the oracle
//             works in grid units).
//   float:    endpoint error in ulps of M = max |coordinate| of the input
//             segment and window; must be <= 4.
// Inputs that leave a kernel's domain after conversion (out of range, or a
// window that collapses on the fixed grid) are counted as skipped.
#pragma once

#include <vector>

#include "report.hpp"

namespace clipkit::cli {

std::vector<AgreementRow> line_agreement(const DemoOptions& opt);

}  // namespace clipkit::cli
