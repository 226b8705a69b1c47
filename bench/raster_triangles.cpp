// Workloads raster_triangles/small and raster_triangles/large: random
// triangles with per-vertex colour drawn with a depth test into a 1024 x 1024
// RGBA8 framebuffer.
//
//   small  100,000 triangles of area 50 pixels each (~5.0e6 fragments per draw)
//   large    1,000 triangles of area 170,000 pixels each (~1.7e8 fragments)
//
// The triangles (make_triangles below; std::mt19937_64, fixed seed per
// workload): centre uniform in the framebuffer, corner k at angle
// phi + 2 pi k / 3 + U(-0.35, 0.35) (phi uniform) and distance U(0.7, 1.3),
// the whole scaled to the workload's area exactly, then rounded to the 8-bit
// subpixel grid; a triangle with a corner outside [0, 1024]^2 is drawn again
// (so nothing is clipped); half of them (at random) clockwise. Colour:
// uniform random RGB bytes per vertex, alpha 255 (Gouraud shading). Depth:
// one z per triangle, (p + 1) / (n + 1) for a random permutation p of
// 0 .. n - 1, so no two triangles tie in depth, at float or at 24-bit
// precision, and the visible triangle at each pixel is unambiguous.
//
//   llvmpipe       Mesa's llvmpipe through OSMesa, single-threaded
//                  (LP_NUM_THREADS=0): glClear, glDrawArrays(GL_TRIANGLES)
//                  from a static vertex buffer, glFinish (raster_anchors.cpp)
//   clipkit_fixed  clipkit::raster::draw_triangles: clear colour and depth,
//                  then the triangles (indices 0 .. 3n - 1, the GL order),
//                  on one thread (DrawOptions::threads = 1); otherwise the
//                  DrawOptions defaults: tie rule bottom-left (llvmpipe's),
//                  8 subpixel bits, depth test GL_LESS and depth writes
//
// The coordinates are the same: GL gets the grid values / 256 as floats
// (exact), glOrtho(0, 1024, 0, 1024, 0, -1) makes them window coordinates
// (exactly: the power-of-two scalings are exact in float) and llvmpipe snaps
// them to its own 8-bit subpixel grid, so both rasterize the same triangles.
//
//   clipkit_fixed_mt  the same on every hardware thread (threads = 0: bands
//                  of rows, bit-identical); compare its wall time ("Time")
//                  with llvmpipe run with LP_NUM_THREADS = the hardware
//                  threads (set in the environment: the anchor only sets 0
//                  when it is absent), docs/BENCHMARKS.md.
//
// Counters: items = triangles (items_per_second = the triangle rate),
// pixels_per_second = fragments (covered pixels summed over the triangles,
// before the depth test) per second, per_draw = time per draw.
//
// Cross-check (untimed, once per implementation, in its benchmark, before
// timing): each draws once; its covered pixels (alpha != 0) must equal the
// union of clipkit::raster::triangle_spans<FixedKernel> over the triangles
// (the reference) exactly, and its picture is compared with llvmpipe's: how
// many pixels differ at all, and by more than 1 in some channel (colour
// rounding aside, a different visible triangle or a wrong interpolation);
// clipkit_fixed fails if more than 0.1% of the covered pixels differ by more
// than 1.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "bench_common.hpp"
#include "clipkit/core/kernel.hpp"
#include "clipkit/raster/framebuffer.hpp"
#include "clipkit/raster/triangle.hpp"
#include "raster_anchors.hpp"

namespace clipkit_bench {
namespace {

using clipkit::FixedKernel;
using clipkit::Point2;
using clipkit::raster::Framebuffer;
using clipkit::raster::Rgba8;

constexpr int kSize = 1024;
constexpr int kSubpixelBits = 8;
constexpr double kGrid = 1 << kSubpixelBits;
constexpr double kPictureTolerance = 1e-3;  // of the covered pixels, differing by > 1
constexpr std::size_t kPixels = std::size_t{kSize} * kSize;

struct Spec {
  const char* name;
  std::size_t triangles;
  double area;  // pixels
  std::uint64_t seed;
};

constexpr Spec kSmall{"small", 100'000, 50.0, 0x736d616c6c747269};     // "smalltri"
constexpr Spec kLarge{"large", 1'000, 170'000.0, 0x6c61726765747269};  // "largetri"

// ---- the input, built once per workload on first use (never timed) ----

struct Triangles {
  std::vector<std::array<Point2<std::int32_t>, 3>> pos;  // subpixel grid
  std::vector<std::array<Rgba8, 3>> color;
  std::vector<float> z;       // per triangle
  std::size_t fragments = 0;  // covered pixels summed over the triangles
};

Triangles make_triangles(const Spec& spec) {
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> byte(0, 255);
  const std::int64_t limit = static_cast<std::int64_t>(kSize * kGrid);
  Triangles t;
  t.pos.reserve(spec.triangles);
  while (t.pos.size() < spec.triangles) {
    const double cx = kSize * unit(rng), cy = kSize * unit(rng);
    const double phi = 2 * std::numbers::pi * unit(rng);
    std::array<Point2<double>, 3> p;
    for (int k = 0; k < 3; ++k) {
      const double a = phi + 2 * std::numbers::pi * k / 3 + 0.7 * (unit(rng) - 0.5);
      const double r = 0.7 + 0.6 * unit(rng);
      p[k] = {r * std::cos(a), r * std::sin(a)};
    }
    // Counter-clockwise: consecutive angles are 2 pi / 3 +- 0.7 apart.
    const double a2 = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
    const double s = std::sqrt(2 * spec.area / a2);
    std::array<Point2<std::int32_t>, 3> g;
    bool inside = true;
    for (int k = 0; k < 3; ++k) {
      const std::int64_t x = std::llround((cx + s * p[k].x) * kGrid);
      const std::int64_t y = std::llround((cy + s * p[k].y) * kGrid);
      inside = inside && x >= 0 && y >= 0 && x <= limit && y <= limit;
      g[k] = {static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)};
    }
    if (!inside) continue;
    if (unit(rng) < 0.5) std::swap(g[1], g[2]);
    std::array<Rgba8, 3> c;
    for (auto& v : c)
      v = {static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng)),
           static_cast<std::uint8_t>(byte(rng)), 255};
    t.pos.push_back(g);
    t.color.push_back(c);
  }
  std::vector<std::size_t> perm(spec.triangles);
  std::iota(perm.begin(), perm.end(), std::size_t{0});
  std::shuffle(perm.begin(), perm.end(), rng);
  t.z.resize(spec.triangles);
  for (std::size_t i = 0; i < spec.triangles; ++i)
    t.z[i] = static_cast<float>(static_cast<double>(perm[i] + 1) /
                                static_cast<double>(spec.triangles + 1));
  for (const auto& g : t.pos)
    for (const auto& sp :
         clipkit::raster::triangle_spans<FixedKernel>(g[0], g[1], g[2], kSize, kSize))
      t.fragments += static_cast<std::size_t>(sp.x1 - sp.x0);
  return t;
}

const Triangles& triangles(const Spec& spec) {
  static std::map<const Spec*, std::unique_ptr<Triangles>> cache;
  auto& t = cache[&spec];
  if (!t) t = std::make_unique<Triangles>(make_triangles(spec));
  return *t;
}

// The union of the triangles' pixels, one byte per pixel, bottom row first.
const std::vector<std::uint8_t>& reference_coverage(const Spec& spec) {
  static std::map<const Spec*, std::vector<std::uint8_t>> cache;
  auto it = cache.find(&spec);
  if (it == cache.end()) {
    std::vector<std::uint8_t> m(kPixels, 0);
    for (const auto& g : triangles(spec).pos)
      for (const auto& sp :
           clipkit::raster::triangle_spans<FixedKernel>(g[0], g[1], g[2], kSize, kSize))
        std::fill(m.begin() + sp.y * kSize + sp.x0, m.begin() + sp.y * kSize + sp.x1,
                  std::uint8_t{1});
    it = cache.emplace(&spec, std::move(m)).first;
  }
  return it->second;
}

std::vector<GlVertex> gl_vertices(const Triangles& t) {
  std::vector<GlVertex> v;
  v.reserve(3 * t.pos.size());
  for (std::size_t i = 0; i < t.pos.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const auto& c = t.color[i][k];
      v.push_back({static_cast<float>(t.pos[i][k].x / kGrid),
                   static_cast<float>(t.pos[i][k].y / kGrid), t.z[i], c.r, c.g, c.b, c.a});
    }
  return v;
}

std::vector<clipkit::raster::Vertex> clipkit_vertices(const Triangles& t) {
  std::vector<clipkit::raster::Vertex> v;
  v.reserve(3 * t.pos.size());
  for (std::size_t i = 0; i < t.pos.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const auto& c = t.color[i][k];
      clipkit::raster::Vertex x;
      x.x = t.pos[i][k].x;
      x.y = t.pos[i][k].y;
      x.z = t.z[i];
      x.w = 1.0f;
      x.attr = {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f};
      v.push_back(x);
    }
  return v;
}

// ---- llvmpipe: one anchor per workload, shared by the cross-checks ----

// The number of threads of this process (/proc/self/task), -1 if unknown.
int thread_count() {
  std::error_code ec;
  int n = 0;
  for (std::filesystem::directory_iterator it("/proc/self/task", ec), end; !ec && it != end;
       it.increment(ec))
    ++n;
  return ec ? -1 : n;
}

// Never destroyed: Mesa registers its own exit handler when the first context
// is created (after this map), which runs first and tears down its state, so
// destroying a context during static destruction crashes.
LlvmpipeTriangles& llvmpipe(const Spec& spec) {
  static auto* cache = new std::map<const Spec*, LlvmpipeTriangles*>;
  auto& a = (*cache)[&spec];
  if (a == nullptr) {
    a = new LlvmpipeTriangles(kSize, kSize, gl_vertices(triangles(spec)));
    std::cerr << "clipkit_bench: raster_triangles/" << spec.name << ": llvmpipe renderer \""
              << a->renderer() << "\", LP_NUM_THREADS=" << std::getenv("LP_NUM_THREADS") << ", "
              << thread_count() << " threads in the process\n";
  }
  return *a;
}

const std::vector<std::uint8_t>& llvmpipe_picture(const Spec& spec) {
  static std::map<const Spec*, std::vector<std::uint8_t>> cache;
  auto it = cache.find(&spec);
  if (it == cache.end()) it = cache.emplace(&spec, llvmpipe(spec).picture()).first;
  return it->second;
}

// ---- the comparison ----

struct Verdict {
  bool ok = true;
  std::size_t covered = 0;        // pixels with alpha != 0
  std::size_t coverage_diff = 0;  // against the reference coverage
  std::size_t picture_diff = 0;   // pixels whose colour differs from llvmpipe's
  std::size_t picture_diff2 = 0;  // ... by more than 1 in some channel
  int max_channel_diff = 0;
  std::string message;
};

// picture: RGBA bytes, bottom row first.
Verdict judge(const Spec& spec, const char* name, const std::vector<std::uint8_t>& picture,
              bool compare_with_llvmpipe) {
  const auto& ref = reference_coverage(spec);
  Verdict v;
  for (std::size_t k = 0; k < kPixels; ++k) {
    const bool covered = picture[4 * k + 3] != 0;
    v.covered += covered;
    v.coverage_diff += covered != (ref[k] != 0);
  }
  if (compare_with_llvmpipe) {
    const auto& gl = llvmpipe_picture(spec);
    for (std::size_t k = 0; k < kPixels; ++k) {
      int m = 0;
      for (int c = 0; c < 4; ++c)
        m = std::max(m, std::abs(int{picture[4 * k + c]} - gl[4 * k + c]));
      v.picture_diff += m != 0;
      v.picture_diff2 += m > 1;
      v.max_channel_diff = std::max(v.max_channel_diff, m);
    }
  }
  const std::size_t ref_count = static_cast<std::size_t>(std::count(ref.begin(), ref.end(), 1));
  v.ok = v.coverage_diff == 0 &&
         static_cast<double>(v.picture_diff2) <= kPictureTolerance * static_cast<double>(ref_count);
  std::ostringstream os;
  os << "raster_triangles/" << spec.name << "/" << name << ": " << spec.triangles << " triangles, "
     << triangles(spec).fragments << " fragments; " << v.covered << " pixels covered, "
     << v.coverage_diff << " differ from the union of triangle_spans<FixedKernel> (" << ref_count
     << " pixels; must be equal)";
  if (compare_with_llvmpipe)
    os << "; picture against llvmpipe's: " << v.picture_diff << " pixels differ, "
       << v.picture_diff2 << " by more than 1 (tolerance " << kPictureTolerance * 100
       << "% of the covered pixels), largest channel difference " << v.max_channel_diff;
  os << (v.ok ? ": ok" : ": MISMATCH");
  v.message = os.str();
  return v;
}

// ---- the implementations ----

struct Prepared {
  std::function<void()> pass;  // timed: one draw
  std::function<Verdict()> check;
};

Prepared llvmpipe_impl(const Spec& spec) {
  LlvmpipeTriangles* a = &llvmpipe(spec);
  return {[a] { a->draw(); },
          [&spec] { return judge(spec, "llvmpipe", llvmpipe_picture(spec), false); }};
}

Prepared clipkit_fixed_impl(const Spec& spec, unsigned threads) {
  struct Data {
    Framebuffer fb{kSize, kSize};
    std::vector<clipkit::raster::Vertex> vertices;
    std::vector<std::uint32_t> indices;
  };
  auto d = std::make_shared<Data>();
  d->vertices = clipkit_vertices(triangles(spec));
  d->indices.resize(d->vertices.size());
  std::iota(d->indices.begin(), d->indices.end(), std::uint32_t{0});
  auto pass = [d, threads] {
    d->fb.clear(Rgba8{});
    d->fb.clear_depth(1.0f);
    clipkit::raster::DrawOptions o;
    o.threads = threads;
    clipkit::raster::draw_triangles(d->fb, d->vertices, d->indices, o);
  };
  return {pass, [d, pass, &spec, threads] {
            pass();
            std::vector<std::uint8_t> picture(4 * kPixels);
            for (std::size_t k = 0; k < kPixels; ++k) {
              const Rgba8 c = d->fb.colors()[k];
              picture[4 * k] = c.r;
              picture[4 * k + 1] = c.g;
              picture[4 * k + 2] = c.b;
              picture[4 * k + 3] = c.a;
            }
            return judge(spec, threads == 1 ? "clipkit_fixed" : "clipkit_fixed_mt", picture, true);
          }};
}

struct Impl {
  const Spec* spec;
  const char* name;
  std::function<Prepared(const Spec&)> prepare;
};

const std::vector<Impl>& impls() {
  static const std::vector<Impl> v = {
      {&kSmall, "clipkit_fixed", [](const Spec& s) { return clipkit_fixed_impl(s, 1); }},
      {&kSmall, "clipkit_fixed_mt", [](const Spec& s) { return clipkit_fixed_impl(s, 0); }},
      {&kSmall, "llvmpipe", llvmpipe_impl},
      {&kLarge, "clipkit_fixed", [](const Spec& s) { return clipkit_fixed_impl(s, 1); }},
      {&kLarge, "clipkit_fixed_mt", [](const Spec& s) { return clipkit_fixed_impl(s, 0); }},
      {&kLarge, "llvmpipe", llvmpipe_impl},
  };
  return v;
}

using State = CheckedState<Prepared, Verdict>;

State& state_of(const Impl& impl) {
  return checked_state<Prepared, Verdict>(
      &impl, std::string("raster_triangles/") + impl.spec->name + "/" + impl.name,
      [&] { return impl.prepare(*impl.spec); });
}

void run(benchmark::State& bstate, const Impl& impl) {
  State& s = state_of(impl);
  if (!run_checked(bstate, s, [&] { s.prepared.pass(); })) return;
  const Triangles& t = triangles(*impl.spec);
  bstate.SetItemsProcessed(static_cast<std::int64_t>(bstate.iterations()) *
                           static_cast<std::int64_t>(t.pos.size()));
  bstate.counters["per_draw"] = benchmark::Counter(
      1, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  bstate.counters["pixels_per_second"] = benchmark::Counter(
      static_cast<double>(t.fragments), benchmark::Counter::kIsIterationInvariantRate);
  bstate.counters["triangles"] = static_cast<double>(t.pos.size());
  bstate.counters["fragments"] = static_cast<double>(t.fragments);
  bstate.counters["covered"] = static_cast<double>(s.verdict.covered);
  if (std::string(impl.name) != "llvmpipe") {
    bstate.counters["diff"] = static_cast<double>(s.verdict.picture_diff);
    bstate.counters["diff_gt1"] = static_cast<double>(s.verdict.picture_diff2);
  }
}

void register_raster_triangles() {
  for (const Impl& impl : impls()) {
    const std::string name = std::string("raster_triangles/") + impl.spec->name + "/" + impl.name;
    benchmark::RegisterBenchmark(name.c_str(), [&impl](benchmark::State& st) { run(st, impl); })
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime();  // CPU time of every thread (a library's helpers too)
  }
}

// Registered before main() runs, so main.cpp needs no change for this workload.
[[maybe_unused]] const bool registered = (register_raster_triangles(), true);

}  // namespace
}  // namespace clipkit_bench
