// Workload capi/boolean_star100 (issue 18): the C API's overhead over the C++
// call it wraps, on boolean_star/100's operands (bench/boolean_shapes.hpp;
// grid coordinates as doubles), float kernel, even-odd intersection:
//
//   capi/boolean_star100/cxx_float   clipkit::boolean_op<FloatKernel> on rings
//                                    already in kernel form, then the result
//                                    copied into flat arrays (xy, offsets):
//                                    what a C caller needs back
//   capi/boolean_star100/c_float     ck_boolean from flat double arrays
//                                    (libclipkit.so) and ck_geometry_free
//
// Both are default calls (workspaces trimmed on return, as a C caller gets).
// The overhead is c_float's time over cxx_float's (target <= 1.1x). Checked
// before timing: the same number of output points and the same coordinates.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <span>
#include <vector>

#include "boolean_shapes.hpp"
#include "clipkit/clip/boolean.hpp"
#include "clipkit/clipkit.h"

namespace clipkit_bench {
namespace {

struct Flat {
  std::vector<double> xy;
  std::vector<std::size_t> rings{0};
  std::vector<clipkit::Ring<double>> kernel_rings;
  ck_polygons view() const {
    return {xy.data(), xy.size() / 2, rings.data(), rings.size() - 1, nullptr, 0};
  }
};

Flat flat(const std::vector<boolean_shapes::GridRing>& rs) {
  Flat f;
  for (const auto& r : rs) {
    clipkit::Ring<double> k;
    for (const auto& p : r) {
      f.xy.push_back(double(p.x));
      f.xy.push_back(double(p.y));
      k.push_back({double(p.x), double(p.y)});
    }
    f.rings.push_back(f.xy.size() / 2);
    f.kernel_rings.push_back(std::move(k));
  }
  return f;
}

struct Data {
  Flat a, b;
};
const Data& data() {
  static const Data d = [] {
    const auto ops = boolean_shapes::make_star_pair(100);
    return Data{flat(ops.subject), flat(ops.clip)};
  }();
  return d;
}

// The C++ call and the flat copy of its result.
std::vector<double> cxx_call(const Data& d, std::vector<std::size_t>& rings) {
  const auto r = clipkit::boolean_op<clipkit::FloatKernel>(
      clipkit::BooleanOp::intersection, std::span<const clipkit::Ring<double>>(d.a.kernel_rings),
      std::span<const clipkit::Ring<double>>(d.b.kernel_rings), clipkit::BooleanOptions{});
  std::vector<double> xy;
  rings.assign(1, 0);
  for (const auto& p : r.polygons)
    for (std::size_t k = 0; k < p.num_rings(); ++k) {
      for (const auto& q : p.ring(k)) {
        xy.push_back(q.x);
        xy.push_back(q.y);
      }
      rings.push_back(xy.size() / 2);
    }
  return xy;
}

void cxx_float(benchmark::State& st) {
  const Data& d = data();
  std::vector<std::size_t> rings;
  for (auto _ : st) {
    auto xy = cxx_call(d, rings);
    benchmark::DoNotOptimize(xy.data());
  }
}

void c_float(benchmark::State& st) {
  const Data& d = data();
  const ck_polygons a = d.a.view(), b = d.b.view();
  {
    ck_geometry g{};
    ck_error err;
    std::vector<std::size_t> rings;
    const auto xy = cxx_call(d, rings);
    if (ck_boolean(nullptr, CK_OP_INTERSECTION, &a, CK_FILL_EVEN_ODD, &b, CK_FILL_EVEN_ODD, &g,
                   &err) != CK_OK ||
        g.num_points * 2 != xy.size() || !std::equal(xy.begin(), xy.end(), g.xy)) {
      st.SkipWithError("ck_boolean differs from the C++ call");
      ck_geometry_free(&g);
      return;
    }
    ck_geometry_free(&g);
  }
  for (auto _ : st) {
    ck_geometry g{};
    ck_error err;
    ck_boolean(nullptr, CK_OP_INTERSECTION, &a, CK_FILL_EVEN_ODD, &b, CK_FILL_EVEN_ODD, &g, &err);
    benchmark::DoNotOptimize(g.xy);
    ck_geometry_free(&g);
  }
}

[[maybe_unused]] const bool registered = [] {
  benchmark::RegisterBenchmark("capi/boolean_star100/cxx_float", cxx_float)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("capi/boolean_star100/c_float", c_float)
      ->Unit(benchmark::kMicrosecond);
  return true;
}();

}  // namespace
}  // namespace clipkit_bench
