// Workload polygon_clip_rect: 1,000 random star-shaped simple polygons of
// 1,000 vertices each (make_star_polygons in workloads.hpp: centre uniform in
// [0, 1000]^2, radius 50-300 per vertex, angles sorted; std::mt19937_64,
// fixed seed), each clipped to the window [250, 750]^2 by one call.
//
// Workload polygon_clip_convex: the same polygons against a regular 8-gon
// (kOctagon below: centre (500, 500), circumradius 250, a vertex at 22.5
// degrees, every vertex rounded to the 2^-16 grid so that all kernels and
// libraries clip the very same window). clipkit clips with a ConvexWindow;
// Clipper1, Boost (intersection(polygon, polygon)), GEOS (GEOSIntersection_r)
// and CGAL take the 8-gon as a polygon; GEOS ClipByRect has no convex form.
//
//   clipkit_<kernel>  clipkit::clip_polygon<K>(polygon, box): validates, then
//                     clips; split mode (the default); clipkit_lazy is the
//                     lazy exact kernel (LazyKernel) on the input doubles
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
// exact and lazy kernels and cgal_epeck are timed on the first 50 polygons
// only; the time reported is per polygon throughout (items = polygons).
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
#include <numbers>
#include <span>
#include <sstream>
#include <string>
#include <type_traits>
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
using clipkit::Lazy;
using clipkit::LazyKernel;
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
constexpr double kBoostConvexTolerance = 1e-8;  // see the boost row of make_impls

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

// The lazy exact kernel: the doubles as lazy numbers (no node).
const std::vector<Polygon<Lazy>>& lazy_polygons() {
  static const auto v = convert<Lazy>([](double d) { return Lazy(d); });
  return v;
}

// polygon_clip_convex's window: a regular 8-gon on the 2^-16 grid.
const std::vector<clipkit::Point2<double>>& octagon() {
  static const std::vector<clipkit::Point2<double>> v = [] {
    std::vector<clipkit::Point2<double>> r;
    for (int k = 0; k < 8; ++k) {
      const double a = std::numbers::pi / 8 + k * std::numbers::pi / 4;
      auto grid = [](double x) {
        return std::ldexp(std::nearbyint(std::ldexp(x, kFracBits)), -kFracBits);
      };
      r.push_back({grid(500 + 250 * std::cos(a)), grid(500 + 250 * std::sin(a))});
    }
    return r;
  }();
  return v;
}

template <clipkit::Kernel K, class Convert>
clipkit::ConvexWindow<K> octagon_as(const Convert& c) {
  std::vector<typename K::Point> v;
  for (const auto& p : octagon()) v.push_back({c(p.x), c(p.y)});
  return clipkit::ConvexWindow<K>::make(std::move(v), "polygon_clip_convex window");
}

constexpr Box2<double> kFloatWindow = kStarWindow;
constexpr Box2<std::int32_t> kFixedWindow{
    static_cast<std::int32_t>(kStarWindow.xmin * (1 << kFracBits)),
    static_cast<std::int32_t>(kStarWindow.ymin*(1 << kFracBits)),
    static_cast<std::int32_t>(kStarWindow.xmax*(1 << kFracBits)),
    static_cast<std::int32_t>(kStarWindow.ymax*(1 << kFracBits))};
const Box2<Lazy>& lazy_window() {
  static const Box2<Lazy> w{Lazy(kStarWindow.xmin), Lazy(kStarWindow.ymin), Lazy(kStarWindow.xmax),
                            Lazy(kStarWindow.ymax)};
  return w;
}
const Box2<Rational>& exact_window() {
  static const Box2<Rational> w{clipkit::rational_from_double(kStarWindow.xmin),
                                clipkit::rational_from_double(kStarWindow.ymin),
                                clipkit::rational_from_double(kStarWindow.xmax),
                                clipkit::rational_from_double(kStarWindow.ymax)};
  return w;
}

// ---- the clipkit passes ----

// A workload: its name and which window (the box, or the 8-gon).
struct Workload {
  const char* name;
  bool convex;
};
constexpr Workload kRect{"polygon_clip_rect", false};
constexpr Workload kConvex{"polygon_clip_convex", true};

// The workload's window in kernel K's coordinates: a Box2 or a ConvexWindow.
template <clipkit::Kernel K>
const Box2<typename K::FT>& box_window() {
  if constexpr (std::is_same_v<K, FloatKernel>) {
    return kFloatWindow;
  } else if constexpr (std::is_same_v<K, FixedKernel>) {
    return kFixedWindow;
  } else if constexpr (std::is_same_v<K, LazyKernel>) {
    return lazy_window();
  } else {
    return exact_window();
  }
}
template <clipkit::Kernel K>
const clipkit::ConvexWindow<K>& convex_window() {
  static const auto w = [] {
    if constexpr (std::is_same_v<K, FloatKernel>) {
      return octagon_as<K>([](double d) { return d; });
    } else if constexpr (std::is_same_v<K, FixedKernel>) {
      return octagon_as<K>(
          [](double d) { return FixedKernel::from_double(d, kFracBits, "polygon_clip_convex"); });
    } else if constexpr (std::is_same_v<K, LazyKernel>) {
      return octagon_as<K>([](double d) { return Lazy(d); });
    } else {
      return octagon_as<K>([](double d) { return clipkit::rational_from_double(d); });
    }
  }();
  return w;
}
// f(window) with the workload's window for kernel K.
template <clipkit::Kernel K, class F>
auto with_window(const Workload& wl, const F& f) {
  return wl.convex ? f(convex_window<K>()) : f(box_window<K>());
}

template <clipkit::Kernel K, class Window>
Totals clip_all(std::span<const Polygon<typename K::FT>> in, const Window& w) {
  Totals t;
  for (const auto& p : in) {
    const auto r = clipkit::clip_polygon<K>(p, w);
    t.nonempty += r.size();
    for (const auto& q : r) t.checksum += static_cast<double>(q.num_vertices());
  }
  return t;
}

// The exact area of clipkit's results, in input units squared.
template <clipkit::Kernel K, class Window>
Rational area_all(std::span<const Polygon<typename K::FT>> in, const Window& w) {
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
const std::vector<Rational>& reference_areas(const Workload& wl) {
  auto compute = [&wl] {
    const auto start = std::chrono::steady_clock::now();
    std::vector<Rational> a;
    a.reserve(exact_polygons().size());
    for (const auto& p : exact_polygons())
      a.push_back(with_window<ExactKernel>(wl, [&](const auto& w) {
        return clipkit::area<ExactKernel>(clipkit::clip_polygon<ExactKernel>(p, w));
      }));
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "clipkit_bench: " << wl.name << ": reference areas (clipkit exact, " << a.size()
              << " polygons) in " << s << " s\n";
    return a;
  };
  if (wl.convex) {
    static const std::vector<Rational> v = compute();
    return v;
  }
  static const std::vector<Rational> v = compute();
  return v;
}

Rational reference_area(const Workload& wl, std::size_t n) {
  Rational s(0);
  for (std::size_t i = 0; i < n; ++i) s += reference_areas(wl)[i];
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

Verdict compare(const Workload& wl, const char* name, const Rational& got, std::size_t n,
                double tolerance) {
  const Rational want = reference_area(wl, n);
  Rational d = got - want;
  if (d < 0) d = -d;
  Verdict v;
  v.checked = n;
  v.rel_err = clipkit::round_to_double(d / want);
  v.ok = tolerance == 0 ? got == want : v.rel_err <= tolerance;
  std::ostringstream os;
  os << wl.name << "/" << name << ": total area over " << n << " polygons "
     << format(clipkit::round_to_double(got), 17) << ", clipkit exact "
     << format(clipkit::round_to_double(want), 17) << ", relative difference "
     << format(v.rel_err, 3)
     << (tolerance == 0 ? " (must be exactly equal)" : " (tolerance " + format(tolerance, 3) + ")")
     << (v.ok ? ": ok" : ": MISMATCH");
  v.message = os.str();
  return v;
}
Verdict compare(const Workload& wl, const char* name, double got, std::size_t n, double tolerance) {
  return compare(wl, name, clipkit::rational_from_double(got), n, tolerance);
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
Prepared anchor_impl(const Workload& wl, const char* name, std::shared_ptr<Anchor> a,
                     std::size_t timed, double tolerance) {
  return {[a, timed] { return a->run(timed); },
          [&wl, a, name, tolerance] {
            return compare(wl, name, a->area(a->size()), a->size(), tolerance);
          }};
}

// clipkit with kernel K on the workload's window: all polygons, or the
// first kSlowPolygons (exact kernel).
template <clipkit::Kernel K>
Prepared clipkit_impl(const Workload& wl, const char* name,
                      std::span<const Polygon<typename K::FT>> in, double tolerance) {
  return Prepared{
      [&wl, in] { return with_window<K>(wl, [&](const auto& w) { return clip_all<K>(in, w); }); },
      [&wl, in, name, tolerance] {
        const Rational a = with_window<K>(wl, [&](const auto& w) { return area_all<K>(in, w); });
        return compare(wl, name, a, in.size(), tolerance);
      }};
}

// The implementations of a workload (rectangle: also GEOS ClipByRect).
std::vector<Impl> make_impls(const Workload& wl) {
  using F = FloatKernel;
  using X = FixedKernel;
  using E = ExactKernel;
  constexpr std::size_t kAll = kStarPolygons;
  const Workload* w = &wl;
  std::vector<Impl> v = {
      {"clipkit_float", kAll,
       [w] { return clipkit_impl<F>(*w, "clipkit_float", float_polygons(), kDoubleTolerance); }},
      {"clipkit_fixed", kAll,
       [w] { return clipkit_impl<X>(*w, "clipkit_fixed", fixed_polygons(), kGridTolerance); }},
      // The reference is clipkit exact itself: this checks that a second
      // run gives the same total, and the other implementations check it.
      {"clipkit_exact", kSlowPolygons,
       [w] {
         return clipkit_impl<E>(
             *w, "clipkit_exact",
             std::span<const Polygon<Rational>>(exact_polygons()).first(kSlowPolygons), 0);
       }},
      // The lazy exact kernel on the same prefix as clipkit_exact and
      // cgal_epeck; its area must equal the reference exactly.
      {"clipkit_lazy", kSlowPolygons,
       [w] {
         return clipkit_impl<LazyKernel>(
             *w, "clipkit_lazy",
             std::span<const Polygon<Lazy>>(lazy_polygons()).first(kSlowPolygons), 0);
       }},
      {"clipper1", kAll,
       [w] {
         auto a = w->convex ? make_clipper1_anchor(all_inputs(), octagon(), kFracBits)
                            : make_clipper1_anchor(all_inputs(), kStarWindow, kFracBits);
         return anchor_impl(*w, "clipper1", std::shared_ptr<PolygonAnchor>(std::move(a)), kAll,
                            kGridTolerance);
       }},
      {"boost", kAll,
       [w] {
         auto a = w->convex ? make_boost_anchor(all_inputs(), octagon())
                            : make_boost_anchor(all_inputs(), kStarWindow);
         // Boost.Geometry's polygon-polygon intersection against the 8-gon
         // loses 0.021 units^2 of 1.77e7 (1.2e-9 relative; every other
         // library agrees with the exact area to 1e-15): more than rounding
         // explains, so its tolerance there is kBoostConvexTolerance.
         return anchor_impl(*w, "boost", std::shared_ptr<PolygonAnchor>(std::move(a)), kAll,
                            w->convex ? kBoostConvexTolerance : kDoubleTolerance);
       }},
      {"geos", kAll,
       [w] {
         auto a = w->convex ? make_geos_anchor(all_inputs(), octagon())
                            : make_geos_anchor(all_inputs(), kStarWindow, GeosOp::intersection);
         return anchor_impl(*w, "geos", std::shared_ptr<PolygonAnchor>(std::move(a)), kAll,
                            kDoubleTolerance);
       }},
      {"cgal_epeck", kSlowPolygons,
       [w] {
         std::shared_ptr<CgalPolygonAnchor> a =
             w->convex ? make_cgal_epeck_polygon_anchor(all_inputs(), octagon())
                       : make_cgal_epeck_polygon_anchor(all_inputs(), kStarWindow);
         const char* full = std::getenv("CLIPKIT_BENCH_FULL_CHECK");
         const std::size_t checked =
             full != nullptr && std::string(full) == "1" ? a->size() : kSlowPolygons;
         return Prepared{[a] { return a->run(kSlowPolygons); },
                         [w, a, checked] {
                           return compare(*w, "cgal_epeck", a->exact_area(checked), checked, 0);
                         }};
       }},
  };
  if (!wl.convex) {
    v.insert(v.begin() + 6, Impl{"geos_cliprect", kAll, [w] {
                                   return anchor_impl(
                                       *w, "geos_cliprect",
                                       std::shared_ptr<PolygonAnchor>(make_geos_anchor(
                                           all_inputs(), kStarWindow, GeosOp::clip_by_rect)),
                                       kAll, kDoubleTolerance);
                                 }});
  }
  return v;
}

const std::vector<Impl>& impls(const Workload& wl) {
  if (wl.convex) {
    static const std::vector<Impl> v = make_impls(kConvex);
    return v;
  }
  static const std::vector<Impl> v = make_impls(kRect);
  return v;
}

using State = CheckedState<Prepared, Verdict>;

State& state_of(const Workload& wl, const Impl& impl) {
  return checked_state<Prepared, Verdict>(&impl, std::string(wl.name) + "/" + impl.name,
                                          [&] { return impl.prepare(); });
}

void run(benchmark::State& bstate, const Workload& wl, const Impl& impl) {
  State& s = state_of(wl, impl);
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

void register_polygon_clip(const Workload& wl) {
  for (const Impl& impl : impls(wl)) {
    const std::string name = std::string(wl.name) + "/" + impl.name;
    benchmark::RegisterBenchmark(name.c_str(), [&wl, &impl](benchmark::State& st) {
      run(st, wl, impl);
    })->Unit(benchmark::kMillisecond);
  }
}

// Registered before main() runs, so main.cpp needs no change for these workloads.
[[maybe_unused]] const bool registered =
    (register_polygon_clip(kRect), register_polygon_clip(kConvex), true);

}  // namespace
}  // namespace clipkit_bench
