// Workload batch/boolean_random100 (issue 18): 64 independent Boolean
// intersections, each of two random rings of 100 vertices (boolean_random/100's
// generator, bench/boolean_shapes.hpp, scale 100,000, even-odd; case k from
// seed k), float kernel, in one clipkit::boolean_batch call on 1 and 2
// threads:
//
//   batch/boolean_random100/clipkit_float/threads:T
//
// Real time per batch (the threads' CPU time is not the point), items = cases.
// The speed-up is threads:1's time over threads:2's (target >= 1.8x on 2
// hardware threads). Cross-check before timing: the batch's results equal
// the one-by-one boolean_op calls' exactly, or the benchmark fails.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "boolean_shapes.hpp"
#include "clipkit/clip/batch.hpp"

namespace clipkit_bench {
namespace {

using clipkit::BooleanCase;
using clipkit::FloatKernel;
using clipkit::MultiPolygon;

constexpr std::size_t kCases = 64;

const std::vector<BooleanCase<double>>& cases() {
  static const std::vector<BooleanCase<double>> v = [] {
    std::vector<BooleanCase<double>> out;
    for (std::size_t k = 0; k < kCases; ++k) {
      const auto ops =
          boolean_shapes::make_random_pair(100, 100'000, clipkit::FillRule::even_odd, k + 1);
      auto to_mp = [](const std::vector<boolean_shapes::GridRing>& rings) {
        MultiPolygon<double> mp;
        for (const auto& r : rings) {
          clipkit::Ring<double> d;
          for (const auto& p : r) d.push_back({double(p.x), double(p.y)});
          mp.emplace_back(std::move(d));
        }
        return mp;
      };
      out.push_back({to_mp(ops.subject), to_mp(ops.clip)});
    }
    return out;
  }();
  return v;
}

void run(benchmark::State& st, unsigned threads) {
  const auto& c = cases();
  {
    const auto batch =
        clipkit::boolean_batch<FloatKernel>(clipkit::BooleanOp::intersection, c, {}, threads);
    for (std::size_t i = 0; i < c.size(); ++i)
      if (batch[i].polygons !=
          clipkit::boolean_op<FloatKernel>(clipkit::BooleanOp::intersection, c[i].a, c[i].b)
              .polygons) {
        st.SkipWithError(("case " + std::to_string(i) + " differs from the single call").c_str());
        return;
      }
  }
  for (auto _ : st) {
    auto r = clipkit::boolean_batch<FloatKernel>(clipkit::BooleanOp::intersection, c, {}, threads);
    benchmark::DoNotOptimize(r.data());
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * c.size()));
  st.counters["cases"] = static_cast<double>(c.size());
  st.counters["threads"] = threads;
}

[[maybe_unused]] const bool registered = [] {
  for (unsigned t : {1u, 2u})
    benchmark::RegisterBenchmark(
        ("batch/boolean_random100/clipkit_float/threads:" + std::to_string(t)).c_str(),
        [t](benchmark::State& st) { run(st, t); })
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace clipkit_bench
