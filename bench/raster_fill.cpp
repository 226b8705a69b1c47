// Workload raster_fill/star1000: one 1,000-vertex random star polygon filled
// into a 2048 x 2048 RGBA8 framebuffer, aliased, non-zero winding.
//
// The star (make_fill_star below; std::mt19937_64, fixed seed): vertex k at
// angle 2 pi k / 1000 around the framebuffer's centre (1024, 1024), radius
// uniform in [620, 1014] per vertex (mean 817: the expected area is
// pi 817^2 ~ 2.10e6 pixels, half the framebuffer; every vertex stays inside
// it), rounded to the 8-bit subpixel grid (multiples of 1/256). It is
// star-shaped around the centre and counter-clockwise, hence simple.
//
//   clipkit_fixed  clipkit::raster::fill_rings<FixedKernel>: the grid integers
//                  (subpixel_bits 8, the default FillOptions: nonzero, tie
//                  rule bottom-left)
//                  on one thread (FillOptions::threads = 1)
//   clipkit_fixed_mt  the same on every hardware thread (threads = 0: bands
//                  of rows); compare its wall time ("Time")
//   clipkit_float  fill_rings<FloatKernel>: the same values as doubles (v / 256),
//                  one thread
//   cairo          Cairo image surface (ARGB32), CAIRO_ANTIALIAS_NONE,
//                  CAIRO_FILL_RULE_WINDING, the same path (y' = 2048 - y)
//                  built and filled per iteration (raster_anchors.cpp)
//   memset         std::memset of the whole framebuffer (16 MiB): the
//                  memory-bandwidth floor
//
// One iteration is one fill into the same framebuffer (no clear between
// fills: every implementation writes an opaque colour). Counters: items =
// covered pixels (items_per_second = pixels per second; memset: all 2048^2
// pixels), per_fill = time per fill.
//
// Cross-check (untimed, once per implementation, in its benchmark, before
// timing): each implementation fills a cleared framebuffer once and its
// covered pixels are compared with clipkit::raster::coverage<FixedKernel>
// (the reference). clipkit_fixed and clipkit_float must match it exactly.
// Cairo does not sample exactly at pixel centres and fills one-pixel gaps
// (see compare() below), so its differing pixels are classified -- in a gap
// of at most 2 pixels of a reference row, or within 2/256 pixel of the
// boundary -- and it fails only if more than 0.1% of the covered pixels
// differ for neither reason. (No sample of this star lies exactly on an
// edge, so the tie rule plays no part.)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "clipkit/core/kernel.hpp"
#include "clipkit/raster/fill.hpp"
#include "clipkit/raster/framebuffer.hpp"
#include "raster_anchors.hpp"

namespace clipkit_bench {
namespace {

using clipkit::FixedKernel;
using clipkit::FloatKernel;
using clipkit::Ring;
using clipkit::raster::CoverageMask;
using clipkit::raster::Framebuffer;
using clipkit::raster::Rgba8;

constexpr int kSize = 2048;
constexpr std::size_t kVertices = 1'000;
constexpr double kRadiusMin = 620.0, kRadiusMax = 1014.0;
constexpr int kSubpixelBits = 8;
constexpr double kGrid = 1 << kSubpixelBits;
constexpr std::uint64_t kSeed = 0x7374617266696c6c;  // "starfill"
constexpr double kCairoTolerance = 1e-3;             // of the covered pixels (unexplained)
constexpr Rgba8 kColor{255, 102, 51, 255};
constexpr std::size_t kPixels = std::size_t{kSize} * kSize;

// ---- the input, built once on first use (never inside a timed region) ----

const Ring<std::int32_t>& fixed_star() {
  static const Ring<std::int32_t> r = [] {
    std::mt19937_64 rng(kSeed);
    std::uniform_real_distribution<double> radius(kRadiusMin, kRadiusMax);
    Ring<std::int32_t> out(kVertices);
    for (std::size_t k = 0; k < kVertices; ++k) {
      const double a = 2 * std::numbers::pi * static_cast<double>(k) / kVertices;
      const double rr = radius(rng);
      const double c = kSize / 2.0;
      out[k] = {static_cast<std::int32_t>(std::lround((c + rr * std::cos(a)) * kGrid)),
                static_cast<std::int32_t>(std::lround((c + rr * std::sin(a)) * kGrid))};
    }
    return out;
  }();
  return r;
}

const Ring<double>& float_star() {
  static const Ring<double> r = [] {
    Ring<double> out;
    for (const auto& p : fixed_star())
      out.push_back({static_cast<double>(p.x) / kGrid, static_cast<double>(p.y) / kGrid});
    return out;
  }();
  return r;
}

// ---- the reference and the comparison ----

const CoverageMask& reference() {
  static const CoverageMask m = [] {
    const std::vector<Ring<std::int32_t>> rings{fixed_star()};
    return clipkit::raster::coverage<FixedKernel>(rings, kSize, kSize);
  }();
  return m;
}

std::size_t count(const CoverageMask& m) {
  std::size_t n = 0;
  for (const auto v : m) n += v;
  return n;
}

CoverageMask coverage_of(const Framebuffer& fb) {
  CoverageMask m(fb.colors().size());
  for (std::size_t k = 0; k < m.size(); ++k) m[k] = fb.colors()[k] == kColor ? 1 : 0;
  return m;
}

// The distance from the centre of pixel k to the star's boundary, in pixels.
double boundary_distance(std::size_t k) {
  const double cx = static_cast<double>(k % kSize) + 0.5, cy = static_cast<double>(k / kSize) + 0.5;
  const auto& r = float_star();
  double best = INFINITY;
  for (std::size_t e = 0; e < r.size(); ++e) {
    const auto& p = r[e];
    const auto& q = r[e + 1 == r.size() ? 0 : e + 1];
    const double dx = q.x - p.x, dy = q.y - p.y;
    const double t =
        std::clamp(((cx - p.x) * dx + (cy - p.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::min(best, std::hypot(p.x + t * dx - cx, p.y + t * dy - cy));
  }
  return best;
}

// The width of the run of uncovered pixels of the reference row containing
// pixel k (uncovered), or 0 if the run reaches the framebuffer's side (not a
// gap between two covered runs).
int gap_width(std::size_t k) {
  const CoverageMask& m = reference();
  const std::size_t row = k / kSize * kSize;
  std::size_t a = k, b = k;
  while (a > row && m[a - 1] == 0) --a;
  while (b + 1 < row + kSize && m[b + 1] == 0) ++b;
  if (a == row || b + 1 == row + kSize) return 0;
  return static_cast<int>(b - a + 1);
}

// Pixels that differ from the reference, and (classify) why. Cairo's
// non-antialiased scan converter (cairo-mono-scan-converter.c, row())
// closes a span only where the next edge's pixel is more than one past the
// current one, so it fills every one-pixel gap between two spans of a row;
// and it samples each row 1/256 pixel off the centre (y + 127/256 in its
// y-down space) with crossings floored to its 24.8 fixed point. Hence:
//   gap       Cairo only, in a gap of at most 2 pixels between two covered
//             runs of the reference row (2: one end moved by the rounding);
//   boundary  the centre is within kNearBoundary of the star's boundary;
//   other     neither: unexplained.
constexpr double kNearBoundary = 2.0 / 256;
struct Diff {
  std::size_t only_impl = 0, only_ref = 0;
  std::size_t gap = 0, boundary = 0, other = 0;  // classify only
  std::size_t total() const { return only_impl + only_ref; }
};

Diff compare(const CoverageMask& got, bool classify) {
  const CoverageMask& want = reference();
  Diff d;
  for (std::size_t k = 0; k < got.size(); ++k) {
    if (got[k] == want[k]) continue;
    (got[k] != 0 ? d.only_impl : d.only_ref) += 1;
    if (!classify) continue;
    const int w = got[k] != 0 ? gap_width(k) : 0;
    if (w >= 1 && w <= 2) {
      ++d.gap;
    } else if (boundary_distance(k) <= kNearBoundary) {
      ++d.boundary;
    } else {
      ++d.other;
    }
  }
  return d;
}

struct Verdict {
  bool ok = true;
  std::size_t covered = 0;  // pixels covered by the implementation
  Diff diff;                // against the reference
  std::string message;
};

std::string describe(const Diff& d, bool classified) {
  std::ostringstream os;
  os << d.total() << " pixels differ (" << d.only_impl << " covered only here, " << d.only_ref
     << " only by clipkit)";
  if (classified)
    os << ": " << d.gap << " in a one- or two-pixel gap of a clipkit row (filled here), "
       << d.boundary << " with the centre within 2/256 pixel of the boundary, " << d.other
       << " otherwise";
  return os.str();
}

// ---- the implementations ----

using Pass = std::function<void()>;      // timed: one fill
using Check = std::function<Verdict()>;  // untimed

struct Prepared {
  Pass pass;
  Check check;
  double items = 0;  // pixels per fill, for items_per_second
};

// threads: FillOptions::threads (1: the single-thread rows; 0: every
// hardware thread, the _mt row, bands of rows).
template <clipkit::Kernel K>
Prepared clipkit_impl(const char* name, const Ring<typename K::FT>& star, unsigned threads) {
  auto fb = std::make_shared<Framebuffer>(kSize, kSize);
  auto rings = std::make_shared<std::vector<Ring<typename K::FT>>>(1, star);
  clipkit::raster::FillOptions o;
  o.threads = threads;
  Prepared p;
  p.pass = [fb, rings, o] { clipkit::raster::fill_rings<K>(*fb, *rings, kColor, o); };
  p.check = [fb, rings, name, o] {
    fb->clear(Rgba8{});
    clipkit::raster::fill_rings<K>(*fb, *rings, kColor, o);
    const CoverageMask m = coverage_of(*fb);
    Verdict v;
    v.covered = count(m);
    v.diff = compare(m, false);
    v.ok = v.diff.total() == 0;
    std::ostringstream os;
    os << "raster_fill/star1000/" << name << ": " << v.covered << " pixels covered of " << kPixels
       << "; against clipkit::raster::coverage<FixedKernel>: " << describe(v.diff, false)
       << " (must be equal)" << (v.ok ? ": ok" : ": MISMATCH");
    v.message = os.str();
    return v;
  };
  p.items = static_cast<double>(count(reference()));
  return p;
}

Prepared cairo_impl() {
  auto cairo = std::make_shared<CairoFill>(kSize, kSize, float_star());
  Prepared p;
  p.pass = [cairo] { cairo->fill(); };
  p.check = [cairo] {
    const CoverageMask m = cairo->coverage();
    Verdict v;
    v.covered = count(m);
    v.diff = compare(m, true);
    const std::size_t ref = count(reference());
    v.ok = static_cast<double>(v.diff.other) <= kCairoTolerance * static_cast<double>(ref);
    std::ostringstream os;
    os << "raster_fill/star1000/cairo (Cairo " << CairoFill::version() << "): " << v.covered
       << " pixels covered, clipkit " << ref << "; " << describe(v.diff, true) << " (tolerance "
       << kCairoTolerance * 100 << "% of " << ref << " for the last)"
       << (v.ok ? ": ok" : ": MISMATCH");
    v.message = os.str();
    return v;
  };
  p.items = static_cast<double>(count(reference()));
  return p;
}

Prepared memset_impl() {
  auto buf = std::make_shared<std::vector<std::uint32_t>>(kPixels);  // one RGBA8 pixel each
  Prepared p;
  p.pass = [buf] {
    std::memset(buf->data(), 0x5a, buf->size() * sizeof(std::uint32_t));
    benchmark::DoNotOptimize(buf->data());
    benchmark::ClobberMemory();
  };
  p.check = [] {
    Verdict v;
    v.covered = kPixels;
    v.message = "raster_fill/star1000/memset: " + std::to_string(kPixels * sizeof(std::uint32_t)) +
                " bytes per pass (no coverage to check)";
    return v;
  };
  p.items = static_cast<double>(kPixels);
  return p;
}

struct Impl {
  const char* name;
  std::function<Prepared()> prepare;
};

const std::vector<Impl>& impls() {
  static const std::vector<Impl> v = {
      {"clipkit_fixed", [] { return clipkit_impl<FixedKernel>("clipkit_fixed", fixed_star(), 1); }},
      {"clipkit_fixed_mt",
       [] { return clipkit_impl<FixedKernel>("clipkit_fixed_mt", fixed_star(), 0); }},
      {"clipkit_float", [] { return clipkit_impl<FloatKernel>("clipkit_float", float_star(), 1); }},
      {"cairo", [] { return cairo_impl(); }},
      {"memset", [] { return memset_impl(); }},
  };
  return v;
}

using State = CheckedState<Prepared, Verdict>;

State& state_of(const Impl& impl) {
  return checked_state<Prepared, Verdict>(&impl, std::string("raster_fill/star1000/") + impl.name,
                                          [&] { return impl.prepare(); });
}

void run(benchmark::State& bstate, const Impl& impl) {
  State& s = state_of(impl);
  if (!run_checked(bstate, s, [&] { s.prepared.pass(); })) return;
  bstate.SetItemsProcessed(static_cast<std::int64_t>(bstate.iterations()) *
                           static_cast<std::int64_t>(s.prepared.items));
  bstate.counters["per_fill"] = benchmark::Counter(
      1, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  bstate.counters["pixels"] = static_cast<double>(s.verdict.covered);
  const std::string name = impl.name;
  if (name != "memset") bstate.counters["diff"] = static_cast<double>(s.verdict.diff.total());
  if (name == "cairo") {
    bstate.counters["diff_gap"] = static_cast<double>(s.verdict.diff.gap);
    bstate.counters["diff_boundary"] = static_cast<double>(s.verdict.diff.boundary);
    bstate.counters["diff_other"] = static_cast<double>(s.verdict.diff.other);
  }
}

void register_raster_fill() {
  for (const Impl& impl : impls()) {
    const std::string name = std::string("raster_fill/star1000/") + impl.name;
    benchmark::RegisterBenchmark(name.c_str(), [&impl](benchmark::State& st) { run(st, impl); })
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime();  // CPU time of every thread (a library's helpers too)
  }
}

// Registered before main() runs, so main.cpp needs no change for this workload.
[[maybe_unused]] const bool registered = (register_raster_fill(), true);

}  // namespace
}  // namespace clipkit_bench
