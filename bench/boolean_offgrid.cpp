// Workload boolean_offgrid/star1000 (issue 14): the float kernel on doubles
// that are not integers. Two random star-shaped rings of 1,000 vertices
// (angles 2 pi (i + u_i) / n, u_i uniform in [0, 1), radii uniform in
// [50, 300], centres (0, 0) and (60, 40); std::mt19937_64, fixed seed) as raw
// doubles, and the same rings scaled by 2^16 and rounded to integers (the
// kind of input every other boolean row has), even-odd intersection:
//
//   boolean_offgrid/star1000/clipkit_float_raw       the raw doubles
//   boolean_offgrid/star1000/clipkit_float_integral  x 2^16, rounded
//
// With raw doubles most end points lie off the float grid (2^(E-52), 2^E
// above the largest magnitude: every double with a smaller exponent has
// finer bits), so snap rounding works on the original segments. Default
// calls (workspaces trimmed on return).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include "clipkit/clip/boolean.hpp"

namespace clipkit_bench {
namespace {

using clipkit::Ring;

std::vector<Ring<double>> star(std::mt19937_64& rng, double cx, double cy, double scale) {
  constexpr std::size_t n = 1000;
  std::uniform_real_distribution<double> u(0, 1), r(50, 300);
  Ring<double> ring;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * (double(i) + u(rng)) / double(n);
    const double rad = r(rng);
    double x = cx + rad * std::cos(a), y = cy + rad * std::sin(a);
    if (scale != 1) x = std::nearbyint(x * scale), y = std::nearbyint(y * scale);
    ring.push_back({x, y});
  }
  return {ring};
}

void run(benchmark::State& st, double scale) {
  std::mt19937_64 rng(0x6f666667726964);
  const auto a = star(rng, 0, 0, scale), b = star(rng, 60, 40, scale);
  std::size_t vertices = 0;
  for (auto _ : st) {
    auto r = clipkit::boolean_op<clipkit::FloatKernel>(clipkit::BooleanOp::intersection,
                                                       std::span<const Ring<double>>(a),
                                                       std::span<const Ring<double>>(b), {});
    vertices = 0;
    for (const auto& p : r.polygons) vertices += p.num_vertices();
    benchmark::DoNotOptimize(r.polygons.data());
  }
  st.counters["out_vertices"] = static_cast<double>(vertices);
}

[[maybe_unused]] const bool registered = [] {
  benchmark::RegisterBenchmark("boolean_offgrid/star1000/clipkit_float_raw",
                               [](benchmark::State& st) { run(st, 1); })
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("boolean_offgrid/star1000/clipkit_float_integral",
                               [](benchmark::State& st) { run(st, 65536); })
      ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace clipkit_bench
