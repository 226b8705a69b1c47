// Workloads tessellate/<shape>/<implementation>: the triangulation of one
// region (bench/tess_shapes.hpp: star1000, water, hilbert, star100k,
// random1000; all under even-odd) by
//
//   clipkit_float  clipkit::tess::triangulate<FloatKernel>: the grid integers
//                  as doubles
//   clipkit_fixed  triangulate<FixedKernel>: the grid integers as int32 grid
//                  units (on random1000 its snap-rounding grid is 2^-16 of a
//                  box unit)
//   clipkit_exact  triangulate<ExactKernel>: the integers as rationals
//   glu            the GLU tessellator (bench/tess_anchors.hpp)
//   cgal_epick     CGAL's constrained Delaunay triangulation on Epick with
//                  nesting-level domains (tess_anchors.hpp); on random1000
//                  wrapped in Constrained_triangulation_plus_2
//
// with default TessOptions apart from the fill rule (no Delaunay flips). One
// iteration is one call on the same input (GLU: one gluTessBeginPolygon ..
// gluTessEndPolygon on a tessellator object made once; CGAL: a new
// triangulation, built, marked and counted). Inputs are converted before any
// timing. Counters: triangles, vertices (of the output: input vertices and
// Steiner points; CGAL merges repeated points), steiner (vertices beyond the
// input's), degenerate (zero-area triangles: GLU emits them along collinear
// runs), area_ratio (the output's exact area / the region's),
// out_vertices (the distinct vertices that the output triangles use:
// `vertices` less any the output lists but no triangle references; the
// count every boolean and tessellate row shares), items_per_second = input
// vertices per second, and from one untimed call on a fresh thread before
// timing (bench/heap_counter.hpp; anchors: on a fresh anchor object)
// peak_bytes (the peak heap allocated and not yet freed during the call,
// above the level before it, result included) and kept_bytes (what stays
// allocated once the result is freed: per-thread caches, or what the anchor
// object keeps, e.g. GLU's index vector). GLU's tessellator allocates its
// mesh with malloc, which is not counted: glu's peak_bytes is only the
// anchor's C++ containers. clipkit's label names the path it took (simple,
// touching, general).
//
// Cross-check (untimed, once per implementation, in its benchmark, before
// timing): the exact sum of the output triangles' signed areas (each vertex
// coordinate taken exactly as a rational) against the region's exact area.
// The region's area: the shoelace formula on the simple shapes (shell minus
// holes), clipkit::oracle::reference_tessellation (a CGAL exact constrained
// triangulation with winding numbers counted at face centroids) on
// random1000; with CLIPKIT_BENCH_FULL_CHECK=1 the oracle also runs on every
// simple shape and must agree with the shoelace area and count n + 2h - 2
// faces. Tolerances:
//   - simple shapes: exact equality for every implementation (no Steiner
//     points, so every output vertex is an input vertex);
//   - random1000, clipkit_exact: exact equality;
//   - random1000, clipkit_fixed / clipkit_float: the snap-rounding bound.
//     A snapped edge stays within the Minkowski sum of the exact edge and a
//     hot pixel (side g, the kernel's grid: 1 unit for fixed, 2^(E - 52) for
//     float), and each vertex within its pixel, so winding numbers change
//     only inside the union of those tubes, of area at most
//     sum over edges (sqrt(2) len g + g^2); twice that is allowed;
//   - random1000, glu / cgal_epick: both build crossings in doubles with no
//     stated bound; the same tube formula with g = 2^10 ulp of the largest
//     coordinate (crossings within 2^9 ulp of exact) is used as a working
//     tolerance, not a proof.
// On a mismatch beyond the tolerance, or any triangle of negative area, the
// benchmark fails (state.SkipWithError, with both areas and the time the
// checked run took, so a failed implementation's speed is still on record).
// clipkit must also produce n + 2h - 2 triangles on the simple shapes (n
// vertices, h holes), and every timed pass must report the checked run's
// triangle and vertex counts.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <span>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "bench_common.hpp"
#include "clipkit/core/kernel.hpp"
#include "clipkit/oracle/tess_oracle.hpp"
#include "clipkit/tess/triangulate.hpp"
#include "heap_counter.hpp"
#include "tess_anchors.hpp"
#include "tess_shapes.hpp"

namespace clipkit_bench {
namespace {

using clipkit::ExactKernel;
using clipkit::FixedKernel;
using clipkit::FloatKernel;
using clipkit::Rational;
using clipkit::Ring;
namespace ts = tess_shapes;

// ---- the shapes and their references, built once on first use ----

struct ShapeData {
  ts::Shape shape;
  std::vector<Ring<double>> float_rings;  // also the anchors' input
  std::vector<Ring<Rational>> exact_rings;
  Rational area;                       // the region's exact area, grid units^2
  std::size_t expected_triangles = 0;  // n + 2h - 2 (simple shapes)
  double max_abs = 0;                  // largest coordinate magnitude
  double sum_len = 0;                  // total edge length, grid units
  std::size_t edges = 0;               // non-zero-length edges
};

std::string fmt(double v, int digits = 10) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

bool full_check() {
  const char* f = std::getenv("CLIPKIT_BENCH_FULL_CHECK");
  return f != nullptr && std::string(f) == "1";
}

ShapeData make_data(ts::Shape shape) {
  const auto start = std::chrono::steady_clock::now();
  ShapeData d;
  d.shape = std::move(shape);
  for (const auto& r : d.shape.rings) {
    Ring<double> f;
    Ring<Rational> e;
    for (const auto& p : r) {
      f.push_back({static_cast<double>(p.x), static_cast<double>(p.y)});
      e.push_back({Rational(p.x), Rational(p.y)});
      d.max_abs = std::max({d.max_abs, std::fabs(double(p.x)), std::fabs(double(p.y))});
    }
    for (std::size_t i = 0; i < r.size(); ++i) {
      const auto& a = r[i];
      const auto& b = r[(i + 1) % r.size()];
      if (a == b) continue;
      ++d.edges;
      d.sum_len += std::hypot(double(b.x) - a.x, double(b.y) - a.y);
    }
    d.float_rings.push_back(std::move(f));
    d.exact_rings.push_back(std::move(e));
  }
  const char* how = "shoelace";
  if (d.shape.simple) {
    // Shell minus holes, whatever their orientation.
    Rational twice = 0;
    for (std::size_t i = 0; i < d.shape.rings.size(); ++i) {
      const Rational a = abs(clipkit::twice_signed_area<FixedKernel>(d.shape.rings[i]));
      twice += i == 0 ? a : Rational(-a);
    }
    d.area = twice / 2;
    d.expected_triangles = d.shape.vertices() + 2 * d.shape.holes - 2;
  }
  if (!d.shape.simple || full_check()) {
    const clipkit::oracle::TessReference ref =
        clipkit::oracle::reference_tessellation(d.exact_rings, d.shape.rule);
    if (d.shape.simple) {
      if (ref.area != d.area || ref.triangles != d.expected_triangles)
        throw std::logic_error("tessellate/" + d.shape.name + ": the oracle's area " +
                               ref.area.get_str() + " and " + std::to_string(ref.triangles) +
                               " faces differ from the shoelace area " + d.area.get_str() +
                               " and n + 2h - 2 = " + std::to_string(d.expected_triangles));
      how = "shoelace, confirmed by the oracle";
    } else {
      d.area = ref.area;
      how = "oracle";
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "clipkit_bench: tessellate/" << d.shape.name << ": " << d.shape.vertices()
            << " vertices in " << d.shape.rings.size() << " rings, region area "
            << fmt(clipkit::round_to_double(d.area), 17) << " (" << how << ", prepared in "
            << fmt(s, 3) << " s)\n";
  return d;
}

struct ShapeDef {
  const char* name;
  std::function<ts::Shape()> make;
};

const std::vector<ShapeDef>& shape_defs() {
  static const std::vector<ShapeDef> v = {
      {"star1000", [] { return ts::make_star_shape("star1000", 1'000, 0x7374617231303030); }},
      {"water", [] { return ts::make_water(); }},
      {"hilbert", [] { return ts::make_hilbert(); }},
      {"star100k", [] { return ts::make_star_shape("star100k", 100'000, 0x7374617231303030); }},
      {"random1000", [] { return ts::make_random_ring(); }},
  };
  return v;
}

const ShapeData& data_of(const ShapeDef& def) {
  static std::map<const ShapeDef*, std::unique_ptr<ShapeData>> cache;
  auto& d = cache[&def];
  if (!d) d = std::make_unique<ShapeData>(make_data(def.make()));
  return *d;
}

// ---- the cross-check ----

struct Counts {
  std::size_t triangles = 0, vertices = 0;
};

struct Verdict {
  bool ok = false;
  std::string message;
  double area_ratio = 0;
  std::size_t triangles = 0, vertices = 0, steiner = 0, degenerate = 0;
  std::size_t out_vertices = 0;  // distinct vertices used by the triangles
  std::string path;              // clipkit only
  HeapUse heap;                  // one measured call (bench/heap_counter.hpp)
};

// Exact signed area of index triangles, how many have negative (the
// wrong orientation) or zero area, and how many distinct vertices they use.
struct AreaSum {
  Rational area;
  std::size_t negative = 0, zero = 0, used = 0;
};

template <class T, class ToRational>
AreaSum triangles_area(std::span<const clipkit::Point2<T>> v,
                       std::span<const std::array<std::uint32_t, 3>> tris, const ToRational& q) {
  std::vector<clipkit::Point2<Rational>> ev;
  ev.reserve(v.size());
  for (const auto& p : v) ev.push_back({q(p.x), q(p.y)});
  AreaSum s;
  std::vector<bool> used(v.size());
  for (const auto& tr : tris)
    for (const std::uint32_t i : tr) used[i] = true;
  s.used = static_cast<std::size_t>(std::count(used.begin(), used.end(), true));
  Rational twice = 0, t;
  for (const auto& tr : tris) {
    const auto& a = ev[tr[0]];
    const auto& b = ev[tr[1]];
    const auto& c = ev[tr[2]];
    t = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    s.negative += sgn(t) < 0;
    s.zero += sgn(t) == 0;
    twice += t;
  }
  s.area = twice / 2;
  return s;
}

// Tolerance kinds of the area comparison (see the top of this file).
enum class Tol { exact, grid, double_constructions };

// The tube bound for snap rounding on a grid of side g.
double tube_bound(const ShapeData& d, double g) {
  return 2 * (std::sqrt(2.0) * d.sum_len * g + static_cast<double>(d.edges) * g * g);
}

// The float kernel's snap grid 2^(E - 52), 2^E the smallest power of two >=
// the largest magnitude (tess/triangulate.hpp).
double float_grid(const ShapeData& d) {
  int e = 0;
  const double m = std::frexp(d.max_abs, &e);  // max_abs = m 2^e, m in [0.5, 1)
  return std::ldexp(1.0, (m == 0.5 ? e - 1 : e) - 52);
}

// The verdict on one untimed run that took `seconds`. Zero-area triangles
// (GLU emits them along collinear runs) are counted but allowed; a triangle
// of negative area is a wrong result.
Verdict compare(const ShapeData& d, const std::string& impl, const AreaSum& a, Counts c, Tol tol,
                double g, double seconds) {
  Verdict v;
  v.triangles = c.triangles;
  v.vertices = c.vertices;
  v.steiner = c.vertices > d.shape.vertices() ? c.vertices - d.shape.vertices() : 0;
  v.degenerate = a.zero;
  v.out_vertices = a.used;
  Rational diff = a.area - d.area;
  if (diff < 0) diff = -diff;
  const double ref = clipkit::round_to_double(d.area);
  v.area_ratio = ref != 0 ? clipkit::round_to_double(Rational(a.area / d.area)) : 0;
  std::string rule = "must be exactly equal";
  if (d.shape.simple || tol == Tol::exact) {
    v.ok = diff == 0;
  } else {
    const double allowed = tube_bound(d, g);
    v.ok = clipkit::round_to_double(diff) <= allowed;
    rule = (tol == Tol::grid ? "snap-rounding bound " : "working tolerance ") + fmt(allowed, 3) +
           " (grid " + fmt(g, 3) + ")";
  }
  std::ostringstream os;
  os << "tessellate/" << d.shape.name << "/" << impl << ": " << c.triangles << " triangles, "
     << c.vertices << " vertices, area " << fmt(clipkit::round_to_double(a.area), 17) << ", region "
     << fmt(ref, 17) << ", difference " << fmt(clipkit::round_to_double(diff), 3) << " (relative "
     << fmt(ref != 0 ? clipkit::round_to_double(diff) / ref : 0, 3) << "; " << rule << ")";
  if (a.zero != 0) os << "; " << a.zero << " zero-area triangles";
  if (a.negative != 0) {
    v.ok = false;
    os << "; " << a.negative << " triangles of negative area";
  }
  os << "; the checked run took " << fmt(seconds, 3) << " s";
  v.message = os.str();
  return v;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// ---- the implementations ----

struct Prepared {
  std::function<Counts()> pass;  // timed
  std::function<Verdict()> check;
};

template <clipkit::Kernel K>
Prepared clipkit_impl(const ShapeData& d, const char* name,
                      const std::vector<Ring<typename K::FT>>& rings) {
  using FT = typename K::FT;
  const std::span<const Ring<FT>> in(rings);
  const clipkit::tess::TessOptions opts{d.shape.rule, false};
  const double g = std::is_same_v<K, FixedKernel> ? 1.0 : float_grid(d);
  const Tol tol = std::is_same_v<K, ExactKernel> ? Tol::exact : Tol::grid;
  return {[in, opts] {
            const auto t = clipkit::tess::triangulate<K>(in, opts);
            return Counts{t.triangles.size(), t.vertices.size()};
          },
          [&d, in, opts, name, g, tol] {
            const auto start = std::chrono::steady_clock::now();
            const auto t = clipkit::tess::triangulate<K>(in, opts);
            const double secs = seconds_since(start);
            const AreaSum a = triangles_area<FT>(t.vertices, t.triangles,
                                                 [](const FT& x) { return K::to_rational(x, 0); });
            Verdict v = compare(d, name, a, {t.triangles.size(), t.vertices.size()}, tol, g, secs);
            v.path = std::string(clipkit::tess::to_string(t.path));
            v.message += ", path " + v.path;
            if (d.shape.simple && t.triangles.size() != d.expected_triangles) {
              v.ok = false;
              v.message +=
                  "; expected n + 2h - 2 = " + std::to_string(d.expected_triangles) + " triangles";
            }
            // One more call, measured (heap_counter.hpp: on a fresh thread,
            // so that the peak includes the growth of clipkit's per-thread
            // workspace; the checked call above stays on the benchmark's
            // thread, whose workspace it warms for the timed loop as before).
            if (v.ok)
              v.heap = measure_heap(
                  0, [in, opts] { return clipkit::tess::triangulate<K>(in, opts); },
                  [](const auto&) {});
            v.message += v.ok ? ": ok" : ": MISMATCH";
            return v;
          }};
}

using AnchorFactory = std::function<std::unique_ptr<TessAnchor>()>;

// `g`: the working tolerance's grid, 2^10 ulp of the largest coordinate.
// `make` builds the anchor (input converted, tessellator set up): the timed
// one, and after the check a fresh one for the measured call (one run(),
// heap_counter.hpp), so that what the first keeps from the checked run (GLU's
// index vector) does not hide the call's own allocations.
Prepared anchor_impl(const ShapeData& d, const char* name, const AnchorFactory& make) {
  const double g = std::ldexp(float_grid(d), 10);
  const std::shared_ptr<TessAnchor> a = make();
  return {[a] {
            const TessCounts c = a->run();
            return Counts{c.triangles, c.vertices};
          },
          [&d, a, make, name, g] {
            const auto start = std::chrono::steady_clock::now();
            const TessTriangles t = a->triangles();
            const double secs = seconds_since(start);
            const AreaSum s = triangles_area<double>(
                t.vertices, t.triangles, [](double x) { return clipkit::rational_from_double(x); });
            Verdict v = compare(d, name, s, {t.triangles.size(), t.vertices.size()},
                                Tol::double_constructions, g, secs);
            if (v.ok) {
              const std::unique_ptr<TessAnchor> fresh = make();
              v.heap = measure_heap(
                  0, [&fresh] { return fresh->run(); }, [](const TessCounts&) {});
            }
            v.message += v.ok ? ": ok" : ": MISMATCH";
            return v;
          }};
}

struct ImplDef {
  const char* name;
  std::function<Prepared(const ShapeData&)> prepare;
};

const std::vector<ImplDef>& impl_defs() {
  static const std::vector<ImplDef> v = {
      {"clipkit_float",
       [](const ShapeData& d) {
         return clipkit_impl<FloatKernel>(d, "clipkit_float", d.float_rings);
       }},
      {"clipkit_fixed",
       [](const ShapeData& d) {
         return clipkit_impl<FixedKernel>(d, "clipkit_fixed", d.shape.rings);
       }},
      {"clipkit_exact",
       [](const ShapeData& d) {
         return clipkit_impl<ExactKernel>(d, "clipkit_exact", d.exact_rings);
       }},
      {"glu",
       [](const ShapeData& d) {
         return anchor_impl(d, "glu",
                            [&d] { return make_glu_anchor(d.float_rings, d.shape.rule); });
       }},
      {"cgal_epick",
       [](const ShapeData& d) {
         return anchor_impl(d, "cgal_epick", [&d] {
           return make_cgal_epick_anchor(d.float_rings, d.shape.rule, !d.shape.simple);
         });
       }},
  };
  return v;
}

struct Bench {
  const ShapeDef* shape;
  const ImplDef* impl;
};

using State = CheckedState<Prepared, Verdict>;

void run(benchmark::State& bstate, const Bench& b) {
  const std::string label = std::string("tessellate/") + b.shape->name + "/" + b.impl->name;
  State& s = checked_state<Prepared, Verdict>(&b, label,
                                              [&] { return b.impl->prepare(data_of(*b.shape)); });
  Counts c;
  if (!run_checked(bstate, s, [&] {
        c = s.prepared.pass();
        benchmark::DoNotOptimize(c);
      }))
    return;
  // The timed passes must give what the checked run gave (CGAL merges
  // repeated points: its vertex count is that of the triangulation).
  if (c.triangles != s.verdict.triangles || c.vertices != s.verdict.vertices) {
    bstate.SkipWithError((label + ": the timed run gave " + std::to_string(c.triangles) +
                          " triangles and " + std::to_string(c.vertices) +
                          " vertices, the checked run " + std::to_string(s.verdict.triangles) +
                          " and " + std::to_string(s.verdict.vertices))
                             .c_str());
    return;
  }
  const ShapeData& d = data_of(*b.shape);
  bstate.SetItemsProcessed(static_cast<std::int64_t>(bstate.iterations()) *
                           static_cast<std::int64_t>(d.shape.vertices()));
  bstate.counters["triangles"] = static_cast<double>(c.triangles);
  bstate.counters["vertices"] = static_cast<double>(c.vertices);
  bstate.counters["steiner"] = static_cast<double>(s.verdict.steiner);
  bstate.counters["area_ratio"] = s.verdict.area_ratio;
  bstate.counters["degenerate"] = static_cast<double>(s.verdict.degenerate);
  bstate.counters["out_vertices"] = static_cast<double>(s.verdict.out_vertices);
  set_heap_counters(bstate, s.verdict.heap);
  if (!s.verdict.path.empty()) bstate.SetLabel("path=" + s.verdict.path);
}

void register_tessellate() {
  static std::vector<Bench> benches;
  benches.reserve(shape_defs().size() * impl_defs().size());
  for (const ShapeDef& sh : shape_defs())
    for (const ImplDef& im : impl_defs()) benches.push_back({&sh, &im});
  for (const Bench& b : benches) {
    const std::string name = std::string("tessellate/") + b.shape->name + "/" + b.impl->name;
    benchmark::RegisterBenchmark(name.c_str(), [&b](benchmark::State& st) {
      run(st, b);
    })->Unit(benchmark::kMillisecond);
  }
}

// Registered before main() runs, so main.cpp needs no change for this workload.
[[maybe_unused]] const bool registered = (register_tessellate(), true);

}  // namespace
}  // namespace clipkit_bench
