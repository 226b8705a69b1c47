// Shared by the bench suites: what a timed pass returns, so that every
// implementation's results are consumed the same way, and the
// prepare-once / check-once / time-many pattern of every workload.
#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "clipkit/core/workspace.hpp"
#include "heap_counter.hpp"

namespace clipkit_bench {

// One pass over a workload: how many results were non-empty, and a checksum
// over them that keeps the compiler from discarding the work.
struct Totals {
  std::size_t nonempty = 0;
  double checksum = 0;
};

// Per implementation, prepared once and checked once (untimed), however many
// times Google Benchmark calls the benchmark function. Verdict has `bool ok`
// and `std::string message` (printed to stderr once).
template <class Prepared, class Verdict>
struct CheckedState {
  Prepared prepared;
  Verdict verdict;
  std::string error;  // an exception from preparing, checking or a pass
};

// The state of `key` (an implementation), made on first use by prepare() and
// prepared.check(); `label` names it in error messages.
template <class Prepared, class Verdict, class Key, class Prepare>
CheckedState<Prepared, Verdict>& checked_state(const Key* key, const std::string& label,
                                               Prepare&& prepare) {
  static std::map<const Key*, std::unique_ptr<CheckedState<Prepared, Verdict>>> states;
  auto& s = states[key];
  if (!s) {
    s = std::make_unique<CheckedState<Prepared, Verdict>>();
    try {
      s->prepared = prepare();
      s->verdict = s->prepared.check();
      std::cerr << "clipkit_bench: " << s->verdict.message << "\n";
    } catch (const std::exception& e) {
      s->error = label + ": " + e.what();
      std::cerr << "clipkit_bench: error: " << s->error << "\n";
    }
  }
  return *s;
}

// The timed loop: pass() per iteration, unless preparing or the check
// failed (the benchmark is skipped with the reason). False if skipped.
template <class State, class Pass>
bool run_checked(benchmark::State& bstate, State& s, Pass&& pass) {
  if (!s.error.empty()) {
    bstate.SkipWithError(s.error.c_str());
    return false;
  }
  if (!s.verdict.ok) {
    bstate.SkipWithError(s.verdict.message.c_str());
    return false;
  }
  try {
    // Repeated calls keep clipkit's working storage between iterations
    // (clipkit::KeepWorkspace), as a program making many calls would ask
    // for; CLIPKIT_BENCH_DEFAULT_WORKSPACE=1 times default calls instead,
    // each of which trims the storage back to the default budget (960 KiB)
    // when it returns, so larger inputs allocate and fault in their buffers
    // on every call.
    const char* mode = std::getenv("CLIPKIT_BENCH_DEFAULT_WORKSPACE");
    const bool keep = mode == nullptr || std::string_view(mode) != "1";
    std::optional<clipkit::KeepWorkspace> workspace;
    if (keep) workspace.emplace();
    for (auto _ : bstate) pass();
  } catch (const std::exception& e) {
    s.error = e.what();
    bstate.SkipWithError(s.error.c_str());
    return false;
  }
  return true;
}

// The heap counters of one measured call (heap_counter.hpp), in bytes (the
// console's k and M are 1000 and 10^6): peak_bytes, the peak heap allocated
// and not yet freed during the call, above the level before it, result
// included; kept_bytes, what stays allocated after the result is freed.
inline void set_heap_counters(benchmark::State& bstate, const HeapUse& h) {
  bstate.counters["peak_bytes"] = static_cast<double>(h.peak);
  bstate.counters["kept_bytes"] = static_cast<double>(h.kept);
}

}  // namespace clipkit_bench
