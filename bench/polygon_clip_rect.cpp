// Workload polygon_clip_rect: 1,000 random star-shaped simple polygons of
// 1,000 vertices each (make_star_polygons in workloads.hpp: centre uniform in
// [0, 1000]^2, radius 50-300 per vertex, angles sorted; std::mt19937_64,
// fixed seed), each clipped to the window [250, 750]^2 by one call.
//
//   clipkit_<kernel>  clipkit::clip_polygon<K>(polygon, box): validates, then
//                     clips; split mode (the default)
//   clipper1          ClipperLib::Clipper intersection, coordinates x 2^16
//   boost             boost::geometry::intersection(polygon, box, multi_polygon)
//   geos_cliprect     GEOSClipByRect_r
//   geos              GEOSIntersection_r with the window as a polygon
//   cgal_epeck        CGAL::intersection(Polygon_2, Polygon_2) (Boolean_set_operations_2)
//
// Every implementation clips the same doubles. Fixed kernel: converted with
// FixedKernel::from_double(v, 16) (coordinates lie in [-300, 1300], so
// |v| 2^16 < 2^27); Clipper1 gets the very same integers (v * 2^16 rounded to
// nearest, ties to even). Exact kernel: the doubles as exact rationals. The
// exact kernel and cgal_epeck are timed on the first 50 polygons only (they
// are slow); the time reported is per polygon throughout (items = polygons).
//
// Cross-check (untimed, once per implementation, in its benchmark, before
// timing): the total result area must agree with clipkit exact's over the same
// polygons -- exactly for clipkit_exact and cgal_epeck, within a relative
// tolerance otherwise -- or the benchmark fails with state.SkipWithError. The
// reference is clipkit exact's area per polygon over all 1,000 (computed
// once; its time is printed). Every implementation is checked over all 1,000
// polygons except clipkit_exact and cgal_epeck, checked over their timed 50;
// with CLIPKIT_BENCH_FULL_CHECK=1 in the environment cgal_epeck is checked
// over all 1,000, an independent check of the reference itself.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "cgal_polygon_anchor.hpp"
#include "clipkit/clip/polygon_clip.hpp"
#include "polygon_anchors.hpp"
#include "workloads.hpp"

namespace clipkit_bench {
namespace {

using clipkit::Box2;
using clipkit::ExactKernel;
using clipkit::FixedKernel;
using clipkit::FloatKernel;
using clipkit::Polygon;
using clipkit::Rational;

constexpr std::size_t kSlowPolygons = 50;  // exact kernel and cgal_epeck: timed on a prefix
constexpr int kFracBits = 16;              // fixed kernel and Clipper1 (2^16 scale)

// Relative tolerances of the area cross-check against clipkit exact.
// Doubles: every library here constructs each result vertex from input
// doubles to within a few ulp (ulp(1300) ~ 2.3e-13), far below 1e-9 of the
// area. The 2^-16 grid: the inputs are rounded (<= 2^-17 per coordinate) and
// so is every result vertex; over ~4e5 result vertices these errors mostly
// cancel (measured ~1e-8: see docs/BENCHMARKS.md); 1e-6 leaves a wide margin
// while still catching a lost piece of more than ~25 units^2 (total ~2.5e7).
constexpr double kDoubleTolerance = 1e-9;
constexpr double kGridTolerance = 1e-6;

// ---- inputs: built on first use, always outside a timed region ----

template <class T, class Convert>
std::vector<Polygon<T>> convert(const Convert& c) {
  std::vector<Polygon<T>> out;
  out.reserve(star_polygons().size());
  for (const auto& poly : star_polygons()) {
    clipkit::Ring<T> r;
    r.reserve(poly.size());
    for (const auto& p : poly) r.push_back({c(p.x), c(p.y)});
    out.emplace_back(std::move(r));
  }
  return out;
}

const std::vector<Polygon<double>>& float_polygons() {
  static const auto v = convert<double>([](double d) { return d; });
  return v;
}
const std::vector<Polygon<std::int32_t>>& fixed_polygons() {
  static const auto v = convert<std::int32_t>(
      [](double d) { return FixedKernel::from_double(d, kFracBits, "polygon_clip_rect"); });
  return v;
}
const std::vector<Polygon<Rational>>& exact_polygons() {
  static const auto v =
      convert<Rational>([](double d) { return clipkit::rational_from_double(d); });
  return v;
}

constexpr Box2<double> kFloatWindow = kStarWindow;
constexpr Box2<std::int32_t> kFixedWindow{
    static_cast<std::int32_t>(kStarWindow.xmin * (1 << kFracBits)),
    static_cast<std::int32_t>(kStarWindow.ymin*(1 << kFracBits)),
    static_cast<std::int32_t>(kStarWindow.xmax*(1 << kFracBits)),
    static_cast<std::int32_t>(kStarWindow.ymax*(1 << kFracBits))};
const Box2<Rational>& exact_window() {
  static const Box2<Rational> w{clipkit::rational_from_double(kStarWindow.xmin),
                                clipkit::rational_from_double(kStarWindow.ymin),
                                clipkit::rational_from_double(kStarWindow.xmax),
                                clipkit::rational_from_double(kStarWindow.ymax)};
  return w;
}

// ---- the clipkit passes ----

template <clipkit::Kernel K>
Totals clip_all(std::span<const Polygon<typename K::FT>> in, const Box2<typename K::FT>& w) {
  Totals t;
  for (const auto& p : in) {
    const auto r = clipkit::clip_polygon<K>(p, w);
    t.nonempty += r.size();
    for (const auto& q : r) t.checksum += static_cast<double>(q.num_vertices());
  }
  return t;
}

// The exact area of clipkit's results, in input units squared.
template <clipkit::Kernel K>
Rational area_all(std::span<const Polygon<typename K::FT>> in, const Box2<typename K::FT>& w) {
  Rational a(0);
  for (const auto& p : in) a += clipkit::area<K>(clipkit::clip_polygon<K>(p, w));
  if constexpr (std::is_same_v<K, FixedKernel>) {
    a /= Rational(mpz_class(1) << (2 * kFracBits));
    a.canonicalize();
  }
  return a;
}

// clipkit exact's area per polygon over all 1,000: the reference. Computed
// once, on first use (by the first benchmark that checks its area).
const std::vector<Rational>& reference_areas() {
  static const std::vector<Rational> v = [] {
    const auto start = std::chrono::steady_clock::now();
    std::vector<Rational> a;
    a.reserve(exact_polygons().size());
    for (const auto& p : exact_polygons())
      a.push_back(
          clipkit::area<ExactKernel>(clipkit::clip_polygon<ExactKernel>(p, exact_window())));
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "clipkit_bench: polygon_clip_rect: reference areas (clipkit exact, " << a.size()
              << " polygons) in " << s << " s\n";
    return a;
  }();
  return v;
}

Rational reference_area(std::size_t n) {
  Rational s(0);
  for (std::size_t i = 0; i < n; ++i) s += reference_areas()[i];
  return s;
}

// ---- the cross-check ----

struct Verdict {
  bool ok = false;
  double rel_err = 0;       // |area - reference| / reference
  std::size_t checked = 0;  // polygons compared
  std::string message;
};

std::string format(double v, int digits = 10) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

Verdict compare(const char* name, const Rational& got, std::size_t n, double tolerance) {
  const Rational want = reference_area(n);
  Rational d = got - want;
  if (d < 0) d = -d;
  Verdict v;
  v.checked = n;
  v.rel_err = clipkit::round_to_double(d / want);
  v.ok = tolerance == 0 ? got == want : v.rel_err <= tolerance;
  std::ostringstream os;
  os << "polygon_clip_rect/" << name << ": total area over " << n << " polygons "
     << format(clipkit::round_to_double(got), 17) << ", clipkit exact "
     << format(clipkit::round_to_double(want), 17) << ", relative difference "
     << format(v.rel_err, 3)
     << (tolerance == 0 ? " (must be exactly equal)" : " (tolerance " + format(tolerance, 3) + ")")
     << (v.ok ? ": ok" : ": MISMATCH");
  v.message = os.str();
  return v;
}
Verdict compare(const char* name, double got, std::size_t n, double tolerance) {
  return compare(name, clipkit::rational_from_double(got), n, tolerance);
}

// ---- the implementations ----

using Pass = std::function<Totals()>;    // timed
using Check = std::function<Verdict()>;  // untimed

struct Prepared {
  Pass pass;
  Check check;
};

struct Impl {
  const char* name;
  std::size_t polygons;  // timed per iteration
  std::function<Prepared()> prepare;
};

std::span<const StarPolygon> all_inputs() {
  return star_polygons();
}

template <class Anchor>
Prepared anchor_impl(const char* name, std::shared_ptr<Anchor> a, std::size_t timed,
                     double tolerance) {
  return {[a, timed] { return a->run(timed); },
          [a, name, tolerance] { return compare(name, a->area(a->size()), a->size(), tolerance); }};
}

const std::vector<Impl>& impls() {
  using F = FloatKernel;
  using X = FixedKernel;
  using E = ExactKernel;
  constexpr std::size_t kAll = kStarPolygons;
  static const std::vector<Impl> v = {
      {"clipkit_float", kAll,
       [] {
         std::span<const Polygon<double>> in = float_polygons();
         return Prepared{[in] { return clip_all<F>(in, kFloatWindow); },
                         [in] {
                           return compare("clipkit_float", area_all<F>(in, kFloatWindow), in.size(),
                                          kDoubleTolerance);
                         }};
       }},
      {"clipkit_fixed", kAll,
       [] {
         std::span<const Polygon<std::int32_t>> in = fixed_polygons();
         return Prepared{[in] { return clip_all<X>(in, kFixedWindow); },
                         [in] {
                           return compare("clipkit_fixed", area_all<X>(in, kFixedWindow), in.size(),
                                          kGridTolerance);
                         }};
       }},
      {"clipkit_exact", kSlowPolygons,
       [] {
         const auto in = std::span<const Polygon<Rational>>(exact_polygons()).first(kSlowPolygons);
         // The reference is clipkit exact itself: this checks that a second
         // run gives the same total, and the other implementations check it.
         return Prepared{[in] { return clip_all<E>(in, exact_window()); },
                         [in] {
                           return compare("clipkit_exact", area_all<E>(in, exact_window()),
                                          in.size(), 0);
                         }};
       }},
      {"clipper1", kAll,
       [] {
         return anchor_impl("clipper1",
                            std::shared_ptr<PolygonAnchor>(
                                make_clipper1_anchor(all_inputs(), kStarWindow, kFracBits)),
                            kAll, kGridTolerance);
       }},
      {"boost", kAll,
       [] {
         return anchor_impl(
             "boost", std::shared_ptr<PolygonAnchor>(make_boost_anchor(all_inputs(), kStarWindow)),
             kAll, kDoubleTolerance);
       }},
      {"geos_cliprect", kAll,
       [] {
         return anchor_impl("geos_cliprect",
                            std::shared_ptr<PolygonAnchor>(
                                make_geos_anchor(all_inputs(), kStarWindow, GeosOp::clip_by_rect)),
                            kAll, kDoubleTolerance);
       }},
      {"geos", kAll,
       [] {
         return anchor_impl("geos",
                            std::shared_ptr<PolygonAnchor>(
                                make_geos_anchor(all_inputs(), kStarWindow, GeosOp::intersection)),
                            kAll, kDoubleTolerance);
       }},
      {"cgal_epeck", kSlowPolygons,
       [] {
         std::shared_ptr<CgalPolygonAnchor> a =
             make_cgal_epeck_polygon_anchor(all_inputs(), kStarWindow);
         const char* full = std::getenv("CLIPKIT_BENCH_FULL_CHECK");
         const std::size_t checked =
             full != nullptr && std::string(full) == "1" ? a->size() : kSlowPolygons;
         return Prepared{
             [a] { return a->run(kSlowPolygons); },
             [a, checked] { return compare("cgal_epeck", a->exact_area(checked), checked, 0); }};
       }},
  };
  return v;
}

using State = CheckedState<Prepared, Verdict>;

State& state_of(const Impl& impl) {
  return checked_state<Prepared, Verdict>(&impl, std::string("polygon_clip_rect/") + impl.name,
                                          [&] { return impl.prepare(); });
}

void run(benchmark::State& bstate, const Impl& impl) {
  State& s = state_of(impl);
  Totals t;
  if (!run_checked(bstate, s, [&] {
        t = s.prepared.pass();
        benchmark::DoNotOptimize(t);
      }))
    return;
  const auto n = static_cast<double>(impl.polygons);
  bstate.SetItemsProcessed(static_cast<std::int64_t>(bstate.iterations()) *
                           static_cast<std::int64_t>(impl.polygons));
  // CPU seconds per polygon (printed with an SI prefix, e.g. "21.3us").
  bstate.counters["per_polygon"] = benchmark::Counter(
      n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  bstate.counters["polygons"] = n;
  bstate.counters["pieces"] = static_cast<double>(t.nonempty);
  bstate.counters["vertices"] = t.checksum;
  bstate.counters["area_rel_err"] = s.verdict.rel_err;
  bstate.counters["area_checked"] = static_cast<double>(s.verdict.checked);
}

void register_polygon_clip_rect() {
  for (const Impl& impl : impls()) {
    const std::string name = std::string("polygon_clip_rect/") + impl.name;
    benchmark::RegisterBenchmark(name.c_str(), [&impl](benchmark::State& st) {
      run(st, impl);
    })->Unit(benchmark::kMillisecond);
  }
}

// Registered before main() runs, so main.cpp needs no change for this workload.
[[maybe_unused]] const bool registered = (register_polygon_clip_rect(), true);

}  // namespace
}  // namespace clipkit_bench
