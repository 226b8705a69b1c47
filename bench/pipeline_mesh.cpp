// Workload pipeline/mesh: a 100,000-triangle torus (raster::make_torus(250,
// 200), Gouraud-shaded by raster::shade) rendered at 1024 x 1024 with
// back-face culling and the z-buffer, through the whole pipeline: transform,
// homogeneous clipping, division, viewport, snap, cull, rasterization.
//
//   clipkit   raster::draw_polygons (float32 depth, GL_LESS, perspective-
//             correct colour), after clearing colour and depth, one thread
//   clipkit_mt  the same on every hardware thread (DrawOptions::threads = 0);
//             compare its wall time with llvmpipe under LP_NUM_THREADS = the
//             hardware threads (set in the environment)
//   llvmpipe  Mesa's llvmpipe through OSMesa, single-threaded (LP_NUM_THREADS=0
//             unless the environment sets it):
//             the same object-space vertices (floats) and RGBA8 colours,
//             one projection matrix, GL_CULL_FACE, glDrawElements
//
// Both get identical inputs: positions rounded to float (what GL takes), the
// colour bytes unorm8(c) given to clipkit as byte / 255. Untimed check: the
// pictures are compared pixel for pixel; they are not identical (GL
// transforms in float, clipkit in double, so a few vertices snap to another
// subpixel), and the run fails if more than 0.5% of the covered pixels
// differ in coverage or by more than 2 in a channel.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "clipkit/raster/framebuffer.hpp"
#include "clipkit/raster/pipeline.hpp"
#include "clipkit/raster/scene.hpp"
#include "raster_anchors.hpp"

namespace clipkit_bench {
namespace {

namespace raster = clipkit::raster;

constexpr int kSize = 1024;
constexpr std::size_t kPixels = std::size_t{kSize} * kSize;
constexpr double kTolerance = 0.005;

struct Scene {
  raster::ShadedMesh mesh;             // positions rounded to float, colours byte / 255
  std::vector<GlVertex> gl;            // the same for GL
  std::vector<std::uint32_t> indices;  // triangles
  raster::PipelineOptions options;
  double mvp_rows[16];
};

const Scene& scene() {
  static const Scene s = [] {
    Scene t;
    raster::ShadeOptions so;
    so.base = {0.9, 0.7, 0.3};
    t.mesh = raster::shade(raster::make_torus(250, 200, 1.0, 0.35), so);
    for (std::size_t k = 0; k < t.mesh.positions.size(); ++k) {
      GlVertex g;
      auto& p = t.mesh.positions[k];
      g.x = static_cast<float>(p[0]);
      g.y = static_cast<float>(p[1]);
      g.z = static_cast<float>(p[2]);
      p = {g.x, g.y, g.z};
      auto& c = t.mesh.colors[k];
      const raster::Rgba8 b = raster::rgba_from_unit(c[0], c[1], c[2], c[3]);
      g.r = b.r, g.g = b.g, g.b = b.b, g.a = b.a;
      c = {b.r / 255.0f, b.g / 255.0f, b.b / 255.0f, b.a / 255.0f};
      t.gl.push_back(g);
    }
    for (const auto& poly : t.mesh.polygons)
      for (std::size_t i = 1; i + 1 < poly.size(); ++i)
        t.indices.insert(t.indices.end(), {poly[0], poly[i], poly[i + 1]});
    t.options.mvp = raster::perspective(40, 1, 0.5, 20) *
                    raster::look_at({0.4, 2.2, 3.0}, {0, 0, 0}, {0, 1, 0});
    t.options.viewport = {0, 0, kSize, kSize, 0.0, 1.0};
    t.options.cull = raster::CullMode::back;
    for (int k = 0; k < 16; ++k) t.mvp_rows[k] = t.options.mvp.m[static_cast<std::size_t>(k)];
    return t;
  }();
  return s;
}

// Never destroyed (see raster_triangles.cpp: Mesa's exit handler runs first).
LlvmpipeMesh& llvmpipe() {
  static auto* a =
      new LlvmpipeMesh(kSize, kSize, scene().mvp_rows, true, scene().gl, scene().indices);
  return *a;
}

const std::vector<std::uint8_t>& llvmpipe_picture() {
  static const std::vector<std::uint8_t> p = llvmpipe().picture();
  return p;
}

struct Verdict {
  bool ok = true;
  std::size_t covered = 0, coverage_diff = 0, colour_diff = 0;
  std::string message;
};

struct Prepared {
  std::function<void()> pass;
  std::function<Verdict()> check;
};

Verdict judge(const char* name, const std::vector<std::uint8_t>& pic, bool compare) {
  Verdict v;
  const auto& gl = llvmpipe_picture();
  for (std::size_t k = 0; k < kPixels; ++k) {
    v.covered += pic[4 * k + 3] != 0;
    if (!compare) continue;
    const bool a = pic[4 * k + 3] != 0, b = gl[4 * k + 3] != 0;
    if (a != b) {
      ++v.coverage_diff;
      continue;
    }
    int m = 0;
    for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int{pic[4 * k + c]} - gl[4 * k + c]));
    v.colour_diff += m > 2;
  }
  v.ok = v.covered > 0 && static_cast<double>(v.coverage_diff + v.colour_diff) <=
                              kTolerance * static_cast<double>(v.covered);
  std::ostringstream os;
  os << "pipeline/mesh/" << name << ": " << scene().indices.size() / 3 << " triangles, "
     << v.covered << " pixels covered";
  if (compare)
    os << "; against llvmpipe: " << v.coverage_diff << " pixels differ in coverage, "
       << v.colour_diff << " by more than 2 in a channel (tolerance " << kTolerance * 100
       << "% of the covered pixels together)";
  os << (v.ok ? ": ok" : ": MISMATCH");
  v.message = os.str();
  return v;
}

// threads: DrawOptions::threads (1: the single-thread row "clipkit"; 0:
// every hardware thread, "clipkit_mt", bit-identical).
Prepared clipkit_impl(unsigned threads) {
  struct Data {
    raster::Framebuffer fb{kSize, kSize};
    raster::PipelineStats stats;
  };
  auto d = std::make_shared<Data>();
  auto pass = [d, threads] {
    const Scene& s = scene();
    d->fb.clear(raster::Rgba8{});
    d->fb.clear_depth_far();
    raster::PipelineOptions o = s.options;
    o.draw.threads = threads;
    d->stats = raster::draw_polygons(d->fb, s.mesh.positions, s.mesh.colors, s.mesh.polygons, o);
  };
  return {pass, [d, pass] {
            pass();
            std::vector<std::uint8_t> pic(4 * kPixels);
            for (std::size_t k = 0; k < kPixels; ++k) {
              const raster::Rgba8 c = d->fb.colors()[k];
              pic[4 * k] = c.r, pic[4 * k + 1] = c.g, pic[4 * k + 2] = c.b, pic[4 * k + 3] = c.a;
            }
            Verdict v = judge("clipkit", pic, true);
            std::ostringstream os;
            os << "; stats: " << d->stats.polygons << " polygons, " << d->stats.culled
               << " culled, " << d->stats.clipped_away << " clipped away, " << d->stats.degenerate
               << " degenerate, " << d->stats.triangles << " drawn";
            v.message += os.str();
            return v;
          }};
}

Prepared llvmpipe_impl() {
  LlvmpipeMesh* a = &llvmpipe();
  return {[a] { a->draw(); }, [] { return judge("llvmpipe", llvmpipe_picture(), false); }};
}

struct Impl {
  const char* name;
  Prepared (*prepare)();
};

const Impl kImpls[] = {{"clipkit", [] { return clipkit_impl(1); }},
                       {"clipkit_mt", [] { return clipkit_impl(0); }},
                       {"llvmpipe", llvmpipe_impl}};

void run(benchmark::State& bstate, const Impl& impl) {
  auto& s = checked_state<Prepared, Verdict>(&impl, std::string("pipeline/mesh/") + impl.name,
                                             [&] { return impl.prepare(); });
  if (!run_checked(bstate, s, [&] { s.prepared.pass(); })) return;
  bstate.counters["frames_per_second"] =
      benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
  bstate.counters["triangles"] = static_cast<double>(scene().indices.size() / 3);
  bstate.counters["covered"] = static_cast<double>(s.verdict.covered);
  if (std::string(impl.name) != "llvmpipe") {
    bstate.counters["diff"] = static_cast<double>(s.verdict.coverage_diff + s.verdict.colour_diff);
  }
}

void register_pipeline_mesh() {
  for (const Impl& impl : kImpls) {
    const std::string name = std::string("pipeline/mesh/") + impl.name;
    benchmark::RegisterBenchmark(name.c_str(), [&impl](benchmark::State& st) { run(st, impl); })
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime();
  }
}

[[maybe_unused]] const bool registered = (register_pipeline_mesh(), true);

}  // namespace
}  // namespace clipkit_bench
