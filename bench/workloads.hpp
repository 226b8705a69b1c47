// The workloads of clipkit_bench. Each registers its benchmarks and has a
// one-time sanity check (run before timing) that the implementations agree.
#pragma once

namespace clipkit_bench {

void register_line_clip_rect();
// Returns false (after printing a warning to stderr) if the counts disagree.
bool check_line_clip_rect();

}  // namespace clipkit_bench
