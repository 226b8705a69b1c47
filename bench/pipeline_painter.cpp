// Workload pipeline/painter: depth sort (Newell, Newell and Sancha) of 10,000
// and 100,000 small random triangles in a 1024 x 1024 window (rows
// pipeline/painter/<implementation>/<triangles>).
//
// The triangles (make_scene below; std::mt19937_64, fixed seed): centre
// uniform in [32, 992]^2, corner k at angle phi + 2 pi k / 3 + U(-0.35, 0.35)
// (phi uniform) and distance U(0.6, 1.0) * r with r uniform in [6, 17]
// pixels (sides of about 1 - 3% of the window), rounded to the 8-bit
// subpixel grid; zero-area results are drawn again. Depth: a base depth
// U(0.05, 0.95) per triangle and z = base + U(-0.02, 0.02) per vertex (as
// float): small slopes, so most z-extent overlaps are settled by the cheap
// tests, and neighbours at similar depths interpenetrate now and then (a
// split).
//
//   clipkit_exact_depth_sort  clipkit::raster::depth_sort (exact tests, swaps,
//                             splits; rationals in, rational pieces out), with
//                             its screen-space bins (the default)
//   clipkit_exact_depth_sort_scan  the same without the bins
//                             (DepthSortOptions::spatial_index = false: every
//                             z-overlapping pair compared; the same pieces)
//   naive_sort_max_z          std::sort of the triangle indices by max z,
//                             farthest first: the painter's algorithm without
//                             the tests (no reordering, no splitting)
//
// One iteration is one sort of the whole scene. Counters: items = triangles
// (items_per_second = triangles sorted per second), per_sort; for clipkit the
// work the tests did: splits, swaps, cycles, comparisons (z-overlapping pairs
// tested), pieces, and per test how many comparisons it decided (test1 ..
// test5).
//
// Cross-check (untimed, once per implementation, in its benchmark, before
// timing): each order is painted (draw_depth_sorted for clipkit's pieces;
// draw_triangles with no depth test for the naive order) and compared with
// the exact nearest-surface oracle (clipkit/testing/depth_oracle.hpp) at
// every pixel whose nearest surface is not an exact tie. clipkit must show the
// nearest surface everywhere (wrong = 0); the naive order's wrong pixels are
// reported (the counter `wrong`), not a failure: that is the point of the tests.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <numbers>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "clipkit/raster/framebuffer.hpp"
#include "clipkit/raster/painter.hpp"
#include "clipkit/raster/triangle.hpp"
#include "clipkit/testing/depth_oracle.hpp"

namespace clipkit_bench {
namespace {

using clipkit::raster::DepthSortStats;
using clipkit::raster::Framebuffer;
using clipkit::raster::PainterPiece;
using clipkit::raster::Rgba8;
using clipkit::raster::Vertex;

constexpr int kSize = 1024;
constexpr int kSubpixelBits = 8;
constexpr std::uint64_t kSeed = 0x7061696e746572;  // "painter"

struct Scene {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
};

// ---- the input, built once on first use (never inside a timed region) ----

Scene make_scene(std::size_t triangles) {
  {
    std::mt19937_64 rng(kSeed);
    std::uniform_real_distribution<double> centre(32, kSize - 32), angle(0, 2 * std::numbers::pi),
        jitter(-0.35, 0.35), dist(0.6, 1.0), radius(6, 17), base(0.05, 0.95), dz(-0.02, 0.02),
        colour(0, 1);
    Scene out;
    while (out.indices.size() < 3 * triangles) {
      const double cx = centre(rng), cy = centre(rng), phi = angle(rng), r = radius(rng);
      const double z0 = base(rng);
      const std::array<float, 4> col = {static_cast<float>(colour(rng)),
                                        static_cast<float>(colour(rng)),
                                        static_cast<float>(colour(rng)), 1.0f};
      std::array<Vertex, 3> t;
      for (int k = 0; k < 3; ++k) {
        const double a = phi + 2 * std::numbers::pi * k / 3 + jitter(rng), d = dist(rng) * r;
        t[k].x =
            static_cast<std::int32_t>(std::lround(std::ldexp(cx + d * std::cos(a), kSubpixelBits)));
        t[k].y =
            static_cast<std::int32_t>(std::lround(std::ldexp(cy + d * std::sin(a), kSubpixelBits)));
        t[k].z = static_cast<float>(z0 + dz(rng));
        t[k].attr = col;
      }
      const std::int64_t area2 = (std::int64_t(t[1].x) - t[0].x) * (std::int64_t(t[2].y) - t[0].y) -
                                 (std::int64_t(t[1].y) - t[0].y) * (std::int64_t(t[2].x) - t[0].x);
      if (area2 == 0) continue;
      for (const Vertex& v : t) {
        out.indices.push_back(static_cast<std::uint32_t>(out.vertices.size()));
        out.vertices.push_back(v);
      }
    }
    return out;
  }
}

const Scene& scene(std::size_t triangles) {
  static std::map<std::size_t, Scene> scenes;
  auto it = scenes.find(triangles);
  if (it == scenes.end()) it = scenes.emplace(triangles, make_scene(triangles)).first;
  return it->second;
}

clipkit::raster::DrawOptions draw_options() {
  clipkit::raster::DrawOptions o;
  o.subpixel_bits = kSubpixelBits;
  o.interpolation = clipkit::raster::Interpolation::screen;
  return o;
}

const clipkit::testing::NearestSurface& oracle(std::size_t triangles) {
  static std::map<std::size_t, clipkit::testing::NearestSurface> oracles;
  auto it = oracles.find(triangles);
  if (it == oracles.end())
    it = oracles
             .emplace(triangles, clipkit::testing::nearest_surface(
                                     scene(triangles).vertices, scene(triangles).indices, kSize,
                                     kSize, kSubpixelBits, clipkit::raster::TieRule::bottom_left))
             .first;
  return it->second;
}

// Pixels (not exactly tied) where fb does not show the nearest surface's colour.
std::size_t wrong_pixels(const Framebuffer& fb, std::size_t triangles, std::size_t* checked) {
  const auto& ns = oracle(triangles);
  const Scene& s = scene(triangles);
  std::size_t wrong = 0, n = 0;
  for (std::size_t p = 0; p < ns.nearest.size(); ++p) {
    if (ns.tied[p]) continue;
    ++n;
    const Rgba8 want =
        ns.nearest[p] < 0
            ? Rgba8{}
            : clipkit::raster::fragment_color(
                  s.vertices[s.indices[3 * static_cast<std::size_t>(ns.nearest[p])]].attr);
    wrong += fb.colors()[p] == want ? 0 : 1;
  }
  *checked = n;
  return wrong;
}

// ---- the implementations ----

struct Verdict {
  bool ok = true;
  std::size_t wrong = 0;
  DepthSortStats stats;  // clipkit only
  std::string message;
};

struct Prepared {
  std::function<void()> pass;  // timed: one sort
  std::function<Verdict()> check;
  bool is_clipkit = false;
};

Prepared clipkit_impl(std::size_t triangles, bool index) {
  Prepared p;
  p.is_clipkit = true;
  clipkit::raster::DepthSortOptions so;
  so.spatial_index = index;
  p.pass = [triangles, so] {
    const Scene& s = scene(triangles);
    std::vector<PainterPiece> pieces =
        clipkit::raster::depth_sort(s.vertices, s.indices, kSubpixelBits, nullptr, so);
    benchmark::DoNotOptimize(pieces.data());
  };
  p.check = [triangles, so] {
    const Scene& s = scene(triangles);
    Verdict v;
    const std::vector<PainterPiece> pieces =
        clipkit::raster::depth_sort(s.vertices, s.indices, kSubpixelBits, &v.stats, so);
    Framebuffer fb(kSize, kSize);
    clipkit::raster::draw_depth_sorted(fb, s.vertices, s.indices, pieces, draw_options());
    std::size_t checked = 0;
    v.wrong = wrong_pixels(fb, triangles, &checked);
    v.ok = v.wrong == 0;
    std::ostringstream os;
    os << "pipeline/painter/clipkit_exact_depth_sort" << (so.spatial_index ? "" : "_scan") << "/"
       << triangles << ": " << triangles << " triangles -> " << v.stats.output << " pieces ("
       << v.stats.splits << " splits, " << v.stats.cycles << " from cycles, " << v.stats.swaps
       << " swaps, " << v.stats.comparisons
       << " comparisons); painted, against the exact nearest surface at " << checked
       << " untied pixels: " << v.wrong << " wrong (must be 0)" << (v.ok ? ": ok" : ": MISMATCH");
    v.message = os.str();
    return v;
  };
  return p;
}

// Triangle indices, farthest max z first (ties by index).
std::vector<std::uint32_t> sort_by_max_z(const Scene& s, std::vector<std::uint32_t> order,
                                         std::vector<float>& key) {
  for (std::size_t t = 0; t < key.size(); ++t)
    key[t] = std::max({s.vertices[s.indices[3 * t]].z, s.vertices[s.indices[3 * t + 1]].z,
                       s.vertices[s.indices[3 * t + 2]].z});
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return key[a] != key[b] ? key[a] > key[b] : a < b;
  });
  return order;
}

Prepared naive_impl(std::size_t triangles) {
  Prepared p;
  auto order = std::make_shared<std::vector<std::uint32_t>>(triangles);
  auto key = std::make_shared<std::vector<float>>(triangles);
  std::iota(order->begin(), order->end(), 0u);
  p.pass = [order, key, triangles] {
    std::vector<std::uint32_t> sorted = sort_by_max_z(scene(triangles), *order, *key);
    benchmark::DoNotOptimize(sorted.data());
  };
  p.check = [order, key, triangles] {
    const Scene& s = scene(triangles);
    const std::vector<std::uint32_t> sorted = sort_by_max_z(s, *order, *key);
    std::vector<std::uint32_t> idx;
    for (const std::uint32_t t : sorted)
      for (std::size_t k = 0; k < 3; ++k) idx.push_back(s.indices[3 * t + k]);
    clipkit::raster::DrawOptions o = draw_options();
    o.depth_test = false;
    Framebuffer fb(kSize, kSize);
    clipkit::raster::draw_triangles(fb, s.vertices, idx, o);
    Verdict v;
    std::size_t checked = 0;
    v.wrong = wrong_pixels(fb, triangles, &checked);
    std::ostringstream os;
    os << "pipeline/painter/naive_sort_max_z/" << triangles
       << ": painted in max-z order, against the exact nearest "
          "surface at "
       << checked << " untied pixels: " << v.wrong << " wrong (reported, not a failure)";
    v.message = os.str();
    return v;
  };
  return p;
}

struct Impl {
  std::string name;
  std::size_t triangles;
  std::function<Prepared()> prepare;
};

const std::vector<Impl>& impls() {
  static const std::vector<Impl> v = [] {
    std::vector<Impl> r;
    for (const std::size_t n : {std::size_t{10'000}, std::size_t{100'000}}) {
      const std::string suffix = "/" + std::to_string(n);
      r.push_back({"clipkit_exact_depth_sort" + suffix, n, [n] { return clipkit_impl(n, true); }});
      r.push_back(
          {"clipkit_exact_depth_sort_scan" + suffix, n, [n] { return clipkit_impl(n, false); }});
      r.push_back({"naive_sort_max_z" + suffix, n, [n] { return naive_impl(n); }});
    }
    return r;
  }();
  return v;
}

using State = CheckedState<Prepared, Verdict>;

void run(benchmark::State& bstate, const Impl& impl) {
  State& s = checked_state<Prepared, Verdict>(&impl, std::string("pipeline/painter/") + impl.name,
                                              [&] { return impl.prepare(); });
  if (!run_checked(bstate, s, [&] { s.prepared.pass(); })) return;
  bstate.SetItemsProcessed(static_cast<std::int64_t>(bstate.iterations()) *
                           static_cast<std::int64_t>(impl.triangles));
  bstate.counters["per_sort"] = benchmark::Counter(
      1, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  bstate.counters["wrong"] = static_cast<double>(s.verdict.wrong);
  if (s.prepared.is_clipkit) {
    const DepthSortStats& st = s.verdict.stats;
    bstate.counters["splits"] = static_cast<double>(st.splits);
    bstate.counters["swaps"] = static_cast<double>(st.swaps);
    bstate.counters["cycles"] = static_cast<double>(st.cycles);
    bstate.counters["comparisons"] = static_cast<double>(st.comparisons);
    bstate.counters["pieces"] = static_cast<double>(st.output);
    for (std::size_t k = 0; k < 5; ++k)
      bstate.counters["test" + std::to_string(k + 1)] = static_cast<double>(st.passed_by_test[k]);
  }
}

void register_pipeline_painter() {
  for (const Impl& impl : impls()) {
    const std::string name = std::string("pipeline/painter/") + impl.name;
    benchmark::RegisterBenchmark(name.c_str(), [&impl](benchmark::State& st) { run(st, impl); })
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime();
  }
}

// Registered before main() runs, so main.cpp needs no change for this workload.
[[maybe_unused]] const bool registered = (register_pipeline_painter(), true);

}  // namespace
}  // namespace clipkit_bench
