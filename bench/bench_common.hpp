// Shared by the bench suites: what a timed pass returns, so that every
// implementation's results are consumed the same way, and the
// prepare-once / check-once / time-many pattern of every workload.
#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>
#include <exception>
#include <iostream>
#include <map>
#include <memory>
#include <string>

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
    for (auto _ : bstate) pass();
  } catch (const std::exception& e) {
    s.error = e.what();
    bstate.SkipWithError(s.error.c_str());
    return false;
  }
  return true;
}

}  // namespace clipkit_bench
