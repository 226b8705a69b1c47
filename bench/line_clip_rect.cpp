// Workload line_clip_rect: 4,000,000 segments with endpoints uniform in
// [-2, 2]^2 (std::mt19937_64, fixed seed), clipped to the window [-1, 1]^2.
//
//   clipkit_<kernel>_<algorithm>  the unchecked algorithm entry points, one call per segment
//   clipkit_<kernel>_batch        clipkit::clip(span, box, span): validates, then clips
//   naive_<algorithm>             textbook double versions (naive_line_clip.hpp)
//   cgal_epick, cgal_epeck        CGAL::intersection(Segment_2, Iso_rectangle_2)
//   memcpy                        copying the input segments: the memory limit
//
// Fixed kernel: the same inputs at 16 fractional bits, window [-65536, 65536]^2
// in grid units. The exact kernel and cgal_epeck run the first 200,000
// segments (GMP is slow); items_per_second is per segment throughout, so
// ratios between implementations are per segment.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <iostream>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "cgal_anchor.hpp"
#include "clipkit/clip/line_clip.hpp"
#include "naive_line_clip.hpp"
#include "workloads.hpp"

namespace clipkit_bench {
namespace {

using clipkit::Box2;
using clipkit::ClipStatus;
using clipkit::ExactKernel;
using clipkit::FixedKernel;
using clipkit::FloatKernel;
using clipkit::Rational;
using clipkit::Segment2;

constexpr std::size_t kSegments = 4'000'000;
constexpr std::size_t kSlowSegments = 200'000;     // exact kernel and cgal_epeck: a prefix
constexpr std::uint64_t kSeed = 0x636c69706b6974;  // "clipkit"
constexpr int kFracBits = 16;
constexpr std::int32_t kFixedOne = std::int32_t{1} << kFracBits;

constexpr Box2<double> kFloatWindow{-1.0, -1.0, 1.0, 1.0};
constexpr Box2<std::int32_t> kFixedWindow{-kFixedOne, -kFixedOne, kFixedOne, kFixedOne};

// ---- inputs: built on first use, always outside a timed region ----

const std::vector<Segment2<double>>& float_segments() {
  static const std::vector<Segment2<double>> v = [] {
    std::mt19937_64 rng(kSeed);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    std::vector<Segment2<double>> s(kSegments);
    for (auto& g : s) {
      g.a.x = u(rng);
      g.a.y = u(rng);
      g.b.x = u(rng);
      g.b.y = u(rng);
    }
    return s;
  }();
  return v;
}

std::span<const Segment2<double>> float_prefix() {
  return std::span<const Segment2<double>>(float_segments()).first(kSlowSegments);
}

const std::vector<Segment2<std::int32_t>>& fixed_segments() {
  static const std::vector<Segment2<std::int32_t>> v = [] {
    auto fx = [](double d) { return FixedKernel::from_double(d, kFracBits); };
    std::vector<Segment2<std::int32_t>> s;
    s.reserve(kSegments);
    for (const auto& g : float_segments())
      s.push_back({{fx(g.a.x), fx(g.a.y)}, {fx(g.b.x), fx(g.b.y)}});
    return s;
  }();
  return v;
}

const std::vector<Segment2<Rational>>& exact_segments() {
  static const std::vector<Segment2<Rational>> v = [] {
    auto ex = [](double d) { return ExactKernel::from_double(d, 0); };
    std::vector<Segment2<Rational>> s;
    s.reserve(kSlowSegments);
    for (const auto& g : float_prefix())
      s.push_back({{ex(g.a.x), ex(g.a.y)}, {ex(g.b.x), ex(g.b.y)}});
    return s;
  }();
  return v;
}

const Box2<Rational>& exact_window() {
  static const Box2<Rational> w{Rational(-1), Rational(-1), Rational(1), Rational(1)};
  return w;
}

// The same prefix for the lazy exact kernel: doubles, no node.
const std::vector<Segment2<clipkit::Lazy>>& lazy_segments() {
  static const std::vector<Segment2<clipkit::Lazy>> v = [] {
    auto lz = [](double d) { return clipkit::LazyKernel::from_double(d, 0); };
    std::vector<Segment2<clipkit::Lazy>> s;
    s.reserve(kSlowSegments);
    for (const auto& g : float_prefix())
      s.push_back({{lz(g.a.x), lz(g.a.y)}, {lz(g.b.x), lz(g.b.y)}});
    return s;
  }();
  return v;
}
const Box2<clipkit::Lazy>& lazy_window() {
  static const Box2<clipkit::Lazy> w{clipkit::Lazy(-1), clipkit::Lazy(-1), clipkit::Lazy(1),
                                     clipkit::Lazy(1)};
  return w;
}

// Output buffers for the batch calls and memcpy (allocated and touched once).
std::span<Segment2<double>> float_out() {
  static std::vector<Segment2<double>> v(kSegments);
  return v;
}
std::span<Segment2<std::int32_t>> fixed_out() {
  static std::vector<Segment2<std::int32_t>> v(kSegments);
  return v;
}

const CgalLineClip& cgal_epick() {
  static const CgalLineClip c(CgalKernel::epick, float_segments(), kFloatWindow);
  return c;
}
const CgalLineClip& cgal_epeck() {
  static const CgalLineClip c(CgalKernel::epeck, float_prefix(), kFloatWindow);
  return c;
}

// ---- consuming results: every non-empty result feeds a checksum ----

double checksum(const Segment2<double>& s) {
  return s.a.x + s.a.y + s.b.x + s.b.y;
}
double checksum(const Segment2<std::int32_t>& s) {
  return static_cast<double>(std::int64_t{s.a.x} + s.a.y + s.b.x + s.b.y);
}
// Reads every coordinate without converting it (a conversion would cost more than the clip).
double checksum(const Segment2<Rational>& s) {
  return sgn(s.a.x) + sgn(s.a.y) + sgn(s.b.x) + sgn(s.b.y);
}
// The lazy kernel's approximations (what CGAL's to_double of a lazy number
// reads): no exact value is computed.
double checksum(const Segment2<clipkit::Lazy>& s) {
  return s.a.x.approx() + s.a.y.approx() + s.b.x.approx() + s.b.y.approx();
}

// One clipkit call per segment.
template <class T, class Clip>
Totals clip_each(std::span<const Segment2<T>> in, const Clip& clip) {
  Totals t;
  for (const auto& s : in) {
    const auto r = clip(s);
    if (r.status != ClipStatus::rejected) {
      ++t.nonempty;
      t.checksum += checksum(r.segment);
    }
  }
  return t;
}

// One naive call per segment.
template <class Clip>
Totals clip_each_naive(std::span<const Segment2<double>> in, const Clip& clip) {
  Totals t;
  Segment2<double> out;
  for (const auto& s : in) {
    if (clip(s, kFloatWindow, out)) {
      ++t.nonempty;
      t.checksum += checksum(out);
    }
  }
  return t;
}

// ---- the implementations ----

// Which input an implementation sees: results are comparable within a group.
enum class Group {
  float_input,   // the 4,000,000 double segments
  fixed_input,   // the same, rounded to the 2^-16 grid
  prefix_input,  // the first 200,000 double segments, converted exactly
  memory,        // memcpy: no clipping
};

using Pass = std::function<Totals()>;

struct Impl {
  const char* name;
  Group group;
  std::size_t segments;
  std::function<Pass()> prepare;  // builds the inputs (untimed) and returns the timed pass
};

template <class K, class Algorithm>
Pass per_segment(std::span<const Segment2<typename K::FT>> in, const Box2<typename K::FT>& w,
                 Algorithm algorithm) {
  return [in, &w, algorithm] {
    return clip_each<typename K::FT>(
        in, [&](const Segment2<typename K::FT>& s) { return algorithm(s, w); });
  };
}

template <class K>
Pass cyrus_beck(std::span<const Segment2<typename K::FT>> in, const Box2<typename K::FT>& w) {
  const clipkit::ConvexWindow<K> window = clipkit::as_convex_window<K>(w);
  return [in, window] {
    return clip_each<typename K::FT>(
        in, [&](const Segment2<typename K::FT>& s) { return clipkit::cyrus_beck<K>(s, window); });
  };
}

template <class T>
Pass batch(std::span<const Segment2<T>> in, const Box2<T>& w, std::span<Segment2<T>> out) {
  return [in, &w, out] {
    Totals t;
    t.nonempty = clipkit::clip(in, w, out);
    benchmark::ClobberMemory();
    if (t.nonempty > 0) t.checksum = checksum(out[t.nonempty - 1]);
    return t;
  };
}

const std::vector<Impl>& impls() {
  using F = FloatKernel;
  using X = FixedKernel;
  using E = ExactKernel;
  using L = clipkit::LazyKernel;
  static const std::vector<Impl> v = {
      {"clipkit_float_liang_barsky", Group::float_input, kSegments,
       [] {
         return per_segment<F>(float_segments(), kFloatWindow, [](const auto& s, const auto& w) {
           return clipkit::liang_barsky<F>(s, w);
         });
       }},
      {"clipkit_float_cohen_sutherland", Group::float_input, kSegments,
       [] {
         return per_segment<F>(float_segments(), kFloatWindow, [](const auto& s, const auto& w) {
           return clipkit::cohen_sutherland<F>(s, w);
         });
       }},
      {"clipkit_float_cyrus_beck", Group::float_input, kSegments,
       [] { return cyrus_beck<F>(float_segments(), kFloatWindow); }},
      {"clipkit_float_batch", Group::float_input, kSegments,
       [] { return batch<double>(float_segments(), kFloatWindow, float_out()); }},

      {"clipkit_fixed_liang_barsky", Group::fixed_input, kSegments,
       [] {
         return per_segment<X>(fixed_segments(), kFixedWindow, [](const auto& s, const auto& w) {
           return clipkit::liang_barsky<X>(s, w);
         });
       }},
      {"clipkit_fixed_cohen_sutherland", Group::fixed_input, kSegments,
       [] {
         return per_segment<X>(fixed_segments(), kFixedWindow, [](const auto& s, const auto& w) {
           return clipkit::cohen_sutherland<X>(s, w);
         });
       }},
      {"clipkit_fixed_cyrus_beck", Group::fixed_input, kSegments,
       [] { return cyrus_beck<X>(fixed_segments(), kFixedWindow); }},
      {"clipkit_fixed_batch", Group::fixed_input, kSegments,
       [] { return batch<std::int32_t>(fixed_segments(), kFixedWindow, fixed_out()); }},

      {"clipkit_exact_liang_barsky", Group::prefix_input, kSlowSegments,
       [] {
         return per_segment<E>(exact_segments(), exact_window(), [](const auto& s, const auto& w) {
           return clipkit::liang_barsky<E>(s, w);
         });
       }},
      {"clipkit_exact_cohen_sutherland", Group::prefix_input, kSlowSegments,
       [] {
         return per_segment<E>(exact_segments(), exact_window(), [](const auto& s, const auto& w) {
           return clipkit::cohen_sutherland<E>(s, w);
         });
       }},
      {"clipkit_exact_cyrus_beck", Group::prefix_input, kSlowSegments,
       [] { return cyrus_beck<E>(exact_segments(), exact_window()); }},

      {"clipkit_lazy_liang_barsky", Group::prefix_input, kSlowSegments,
       [] {
         return per_segment<L>(lazy_segments(), lazy_window(), [](const auto& s, const auto& w) {
           return clipkit::liang_barsky<L>(s, w);
         });
       }},
      {"clipkit_lazy_cohen_sutherland", Group::prefix_input, kSlowSegments,
       [] {
         return per_segment<L>(lazy_segments(), lazy_window(), [](const auto& s, const auto& w) {
           return clipkit::cohen_sutherland<L>(s, w);
         });
       }},
      {"clipkit_lazy_cyrus_beck", Group::prefix_input, kSlowSegments,
       [] { return cyrus_beck<L>(lazy_segments(), lazy_window()); }},

      {"naive_liang_barsky", Group::float_input, kSegments,
       [] {
         std::span<const Segment2<double>> in = float_segments();
         return Pass([in] { return clip_each_naive(in, naive::liang_barsky); });
       }},
      {"naive_cohen_sutherland", Group::float_input, kSegments,
       [] {
         std::span<const Segment2<double>> in = float_segments();
         return Pass([in] { return clip_each_naive(in, naive::cohen_sutherland); });
       }},

      {"cgal_epick", Group::float_input, kSegments,
       [] {
         const CgalLineClip* c = &cgal_epick();
         return Pass([c] { return c->run(); });
       }},
      {"cgal_epeck", Group::prefix_input, kSlowSegments,
       [] {
         const CgalLineClip* c = &cgal_epeck();
         return Pass([c] { return c->run(); });
       }},

      {"memcpy", Group::memory, kSegments,
       [] {
         std::span<const Segment2<double>> in = float_segments();
         std::span<Segment2<double>> out = float_out();
         return Pass([in, out] {
           std::memcpy(out.data(), in.data(), in.size_bytes());
           benchmark::ClobberMemory();
           return Totals{in.size(), out.back().a.x};
         });
       }},
  };
  return v;
}

}  // namespace

void register_line_clip_rect() {
  for (const Impl& impl : impls()) {
    const std::string name = std::string("line_clip_rect/") + impl.name;
    benchmark::RegisterBenchmark(name.c_str(), [&impl](benchmark::State& state) {
      const Pass pass = impl.prepare();
      Totals t;
      for (auto _ : state) {
        t = pass();
        benchmark::DoNotOptimize(t);
      }
      state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                              static_cast<std::int64_t>(impl.segments));
      state.counters["segments"] = static_cast<double>(impl.segments);
      if (impl.group != Group::memory) state.counters["kept"] = static_cast<double>(t.nonempty);
    })->Unit(benchmark::kMillisecond);
  }
}

// Runs every implementation once and compares the non-empty counts: all
// float-input ones must agree with clipkit_float_liang_barsky (the naive ones
// could differ on near-degenerate input, but not on this data); the fixed ones
// with clipkit float on the grid-rounded inputs (fixed decides exactly on
// exactly those numbers); the exact ones and cgal_epeck with clipkit float on
// the same prefix.
bool check_line_clip_rect() {
  const auto start = std::chrono::steady_clock::now();
  bool ok = true;

  std::vector<std::pair<const Impl*, Totals>> results;
  for (const Impl& impl : impls())
    if (impl.group != Group::memory) results.emplace_back(&impl, impl.prepare()());

  auto float_lb = [](std::span<const Segment2<double>> in) {
    return clip_each<double>(in, [](const Segment2<double>& s) {
      return clipkit::liang_barsky<FloatKernel>(s, kFloatWindow);
    });
  };
  const std::size_t float_ref = float_lb(float_segments()).nonempty;
  const std::size_t prefix_ref = float_lb(float_prefix()).nonempty;
  std::vector<Segment2<double>> grid;  // the fixed inputs as (exact) doubles
  grid.reserve(kSegments);
  for (const auto& s : fixed_segments()) {
    auto d = [](std::int32_t v) { return FixedKernel::to_double(v, kFracBits); };
    grid.push_back({{d(s.a.x), d(s.a.y)}, {d(s.b.x), d(s.b.y)}});
  }
  const std::size_t grid_ref = float_lb(grid).nonempty;

  for (const auto& [impl, totals] : results) {
    std::size_t want = 0;
    const char* ref = nullptr;
    switch (impl->group) {
      case Group::float_input:
        want = float_ref;
        ref = "clipkit_float_liang_barsky";
        break;
      case Group::fixed_input:
        want = grid_ref;
        ref = "clipkit_float_liang_barsky on the grid-rounded inputs";
        break;
      case Group::prefix_input:
        want = prefix_ref;
        ref = "clipkit_float_liang_barsky on the same prefix";
        break;
      case Group::memory:
        continue;
    }
    if (totals.nonempty != want) {
      std::cerr << "clipkit_bench: warning: line_clip_rect/" << impl->name << ": "
                << totals.nonempty << " non-empty results, " << ref << ": " << want << "\n";
      ok = false;
    }
  }

  // Decisions and constructions of the float kernel against the exact kernel on
  // the prefix: the statuses must be identical, and every float coordinate
  // within 4 ulp(m) of the exact one (m: the largest input magnitude involved,
  // at least 1 for this window; the bound stated in FloatKernel::coord_at).
  std::size_t status_mismatches = 0;
  double worst_ulps = 0;
  {
    const auto in = float_prefix();
    const auto& ex = exact_segments();
    for (std::size_t i = 0; i < in.size(); ++i) {
      const auto f = clipkit::liang_barsky<FloatKernel>(in[i], kFloatWindow);
      const auto e = clipkit::liang_barsky<ExactKernel>(ex[i], exact_window());
      if (f.status != e.status) ++status_mismatches;
      if (f.status == ClipStatus::rejected || e.status == ClipStatus::rejected) continue;
      const auto& s = in[i];
      const double m =
          std::max({std::fabs(s.a.x), std::fabs(s.a.y), std::fabs(s.b.x), std::fabs(s.b.y), 1.0});
      const double ulp = std::ldexp(1.0, std::ilogb(m) - 52);
      auto err = [&](double got, const Rational& want) {
        const Rational d = clipkit::rational_from_double(got) - want;
        worst_ulps = std::max(worst_ulps, std::fabs(clipkit::round_to_double(d)) / ulp);
      };
      err(f.segment.a.x, e.segment.a.x);
      err(f.segment.a.y, e.segment.a.y);
      err(f.segment.b.x, e.segment.b.x);
      err(f.segment.b.y, e.segment.b.y);
    }
  }
  if (status_mismatches != 0) {
    std::cerr << "clipkit_bench: warning: line_clip_rect: clipkit float and exact Liang-Barsky "
                 "return different statuses on "
              << status_mismatches << " of " << kSlowSegments << " segments\n";
    ok = false;
  }
  if (worst_ulps >= 4) {
    std::cerr << "clipkit_bench: warning: line_clip_rect: a clipkit float coordinate is "
              << worst_ulps << " ulp(m) from the exact one (bound: 4)\n";
    ok = false;
  }

  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string summary =
      std::to_string(float_ref) + " of " + std::to_string(kSegments) + " (float inputs), " +
      std::to_string(grid_ref) + " of " + std::to_string(kSegments) + " (fixed, 16 frac bits), " +
      std::to_string(prefix_ref) + " of " + std::to_string(kSlowSegments) + " (exact prefix)";
  std::cerr << "clipkit_bench: line_clip_rect sanity check " << (ok ? "passed" : "FAILED") << " in "
            << seconds << " s: non-empty results " << summary << "\n";
  if (grid_ref != float_ref)
    std::cerr << "clipkit_bench: note: rounding the inputs to the 2^-16 grid changes "
              << (grid_ref > float_ref ? grid_ref - float_ref : float_ref - grid_ref)
              << " segment(s) between empty and non-empty (expected; not an error)\n";
  std::cerr << "clipkit_bench: line_clip_rect float vs exact (first " << kSlowSegments
            << "): worst coordinate error " << worst_ulps << " ulp(m), status mismatches "
            << status_mismatches << "\n";
  benchmark::AddCustomContext("line_clip_rect.nonempty", summary);
  benchmark::AddCustomContext("line_clip_rect.float_vs_exact_worst_ulps",
                              std::to_string(worst_ulps));
  return ok;
}

}  // namespace clipkit_bench
