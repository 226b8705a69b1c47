// clipkit_bench: every workload and its anchors in one binary.
//
//   clipkit_bench [--skip_sanity_check] [Google Benchmark flags]
//
// Before timing, each workload runs every implementation once and checks that
// they agree on the result counts (a warning on stderr if not);
// --skip_sanity_check skips that (useful with --benchmark_filter).
#include <benchmark/benchmark.h>

#include <cstring>
#include <iostream>

#include "workloads.hpp"

int main(int argc, char** argv) {
  bool sanity_check = true;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--skip_sanity_check") == 0)
      sanity_check = false;
    else
      argv[kept++] = argv[i];
  }
  argc = kept;
  argv[argc] = nullptr;

  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  clipkit_bench::register_line_clip_rect();
  if (sanity_check) {
    const bool ok = clipkit_bench::check_line_clip_rect();
    benchmark::AddCustomContext("sanity_check",
                                ok ? "counts agree" : "COUNTS DISAGREE (see stderr)");
  } else {
    benchmark::AddCustomContext("sanity_check", "skipped");
  }

  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
