// Workloads boolean_star/N/<implementation> and
// boolean_random/N/<rule>/<implementation> (issue 4): the intersection of
// two operands (bench/boolean_shapes.hpp) by
//
//   clipkit_float  clipkit::boolean_op<FloatKernel>: the grid integers as
//                  doubles
//   clipkit_fixed  boolean_op<FixedKernel>: the grid integers as int32 grid
//                  units (snap rounding on the unit grid)
//   clipkit_exact  boolean_op<ExactKernel>: the integers as rationals
//   clipper1       ClipperLib::Clipper (bench/boolean_anchors.hpp), the same
//                  integers (no scaling needed)
//   boost, geos, cgal_epeck
//                  boolean_star only (they need simple operands)
//
// with BooleanOptions{fill} (the same rule for both operands). One
// iteration is one call on the same input (anchors: operands converted to
// the library's types once, untimed; the result counted and dropped).
// Counters: polygons, rings, vertices (of the output; closing points counted
// once), out_vertices (the same count under the name every boolean and
// tessellate row shares), input_vertices, area (box units^2), rel_diff
// (|area - exact| / exact, against clipkit_exact's area), and from one
// untimed call on a fresh thread before timing (bench/heap_counter.hpp):
// peak_bytes (the peak heap allocated and not yet freed during the call,
// above the level before it, result included) and kept_bytes (what stays
// allocated once the result is freed: per-thread caches, or what an anchor
// object keeps). clipkit's label names its path.
//
// Cross-check (untimed, once per implementation, before timing): the
// area of its result against the exact area of the region, which is
// clipkit_exact's result (computed once per workload, in the first check
// that needs it). clipkit_exact is not run on the random workloads with
// N = 5000 (random/5000/evenodd: 58-79 s CPU at 8.2 GB resident per call
// since issue 16 step 4, unfinished after 289 s before;
// CLIPKIT_BENCH_BOOLEAN_EXACT5000=1 runs it): there the reference is
// clipkit_float's area, within its own snap-rounding bound of the exact one,
// and every tolerance below grows by that bound. Tolerances:
//   - clipkit_exact and cgal_epeck: both exact; their areas must be equal
//     (whichever is checked second compares; as Area, bench/boolean_anchors.hpp:
//     to 2^-200 relative). clipkit_exact's area is also compared with
//     oracle::reference_boolean_area (a CGAL arrangement; when the oracle is
//     built with it) on boolean_star/100 and /1000 and boolean_random/100,
//     and on every workload with CLIPKIT_BENCH_FULL_CHECK=1.
//   - clipkit_fixed and clipkit_float: the snap-rounding bound. Every edge
//     stays within the Minkowski sum of the exact edge and a hot pixel of
//     side g (1 grid unit for fixed, 2^(E - 52) for float), so each operand's
//     region changes only inside tubes of area at most
//     sum over edges (sqrt(2) len g + g^2); the intersection changes at most
//     by the two operands' changes; twice that is allowed.
//   - anchors (Clipper1 rounds crossings to its integer grid; Boost and
//     GEOS construct in doubles): the relative difference is reported, with
//     the tube formula (Clipper1: g = 1; Boost, GEOS: g = 2^10 ulp of the
//     largest coordinate) as a working tolerance, not a proof; the
//     benchmark fails only on a relative difference above 1e-3 (a wrong
//     answer, not rounding).
//   - boolean_random_scale1/5000 (the scale question of issue 4: the
//     coordinates are integers 0 .. 800, so Clipper1's and clipkit_fixed's
//     grid is one box unit): report only.
// Every timed pass must report the checked run's counts.
//
// Opt-in: boost and cgal_epeck on boolean_star/10000, and the
// boolean_random_scale1 workloads, run only with CLIPKIT_BENCH_BOOLEAN_SLOW=1
// (issue 4: Boost did not finish in 30 minutes, CGAL takes about 30 s per
// call; Clipper1 takes about 210 s per call at scale 1); otherwise they are
// skipped with that reason. cgal_epeck's benchmarks run on a thread with a 1 GiB stack
// (the whole benchmark: timing reads that thread's CPU clock): CGAL's sweep
// overflows the default 8 MiB stack on boolean_star/10000.
//
// Compiled a second time with CLIPKIT_BENCH_BOOLEAN_MEMORY defined, this
// file is clipkit_bench_boolean_memory instead (see the end of the file):
// the peak heap of one call per workload and kernel.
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
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "bench_common.hpp"
#include "boolean_anchors.hpp"
#include "boolean_shapes.hpp"
#include "clipkit/clip/boolean.hpp"
#include "clipkit/core/kernel.hpp"
#include "clipkit/core/polygon.hpp"
#include "heap_counter.hpp"
#if defined(CLIPKIT_BENCH_HAVE_BOOLEAN_ORACLE) && !defined(CLIPKIT_BENCH_BOOLEAN_MEMORY)
#include "clipkit/oracle/boolean_oracle.hpp"
#endif

namespace clipkit_bench {
namespace {

using clipkit::BooleanOp;
using clipkit::ExactKernel;
using clipkit::FillRule;
using clipkit::FixedKernel;
using clipkit::FloatKernel;
using clipkit::Rational;
using clipkit::Ring;
namespace bs = boolean_shapes;

std::string fmt(double v, int digits = 10) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

[[maybe_unused]] bool env_is_1(const char* name) {
  const char* f = std::getenv(name);
  return f != nullptr && std::string(f) == "1";
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// ---- the workloads and their inputs, built once on first use ----

enum class Kind { star, random, random_scale1 };

struct WorkloadDef {
  std::string name;  // without the implementation
  Kind kind;
  std::size_t n;
  FillRule fill;
  bs::Operands make() const {
    switch (kind) {
      case Kind::star:
        return bs::make_star_pair(n);
      case Kind::random:
        return bs::make_random_pair(n, 100'000, fill);
      case Kind::random_scale1:
        break;
    }
    return bs::make_random_pair(n, 1, fill);
  }
};

// The reference of every check: clipkit_exact's checked run (the exact
// region), or where clipkit_exact is not run (exact_runs below)
// clipkit_float's, whose area is within its snap-rounding bound (grid g) of
// the exact one.
struct Reference {
  std::string by = "clipkit_exact";
  double g = 0;  // the reference's snap grid (0: exact)
  Area area = zero_area();
  BoolCounts counts;
  std::string path;
  double seconds = 0;
};

struct Data {
  const WorkloadDef* def = nullptr;
  bs::Operands ops;
  std::vector<Ring<double>> float_subject, float_clip;
  std::vector<Ring<Rational>> exact_subject, exact_clip;
  double max_abs = 0;  // largest coordinate magnitude
  double sum_len = 0;  // total edge length of both operands, grid units
  std::size_t edges = 0;
  std::optional<Reference> reference;
  // Exact areas reported so far, by implementation (clipkit_exact,
  // cgal_epeck): equal or one of them is wrong.
  std::map<std::string, Area> exact_areas;
  std::string name() const { return def->name; }
};

Data make_data(const WorkloadDef& def) {
  Data d;
  d.def = &def;
  d.ops = def.make();
  const auto convert = [&d](const std::vector<bs::GridRing>& rings, std::vector<Ring<double>>& f,
                            std::vector<Ring<Rational>>& e) {
    for (const auto& r : rings) {
      Ring<double> fr;
      Ring<Rational> er;
      for (std::size_t i = 0; i < r.size(); ++i) {
        const auto& p = r[i];
        fr.push_back({static_cast<double>(p.x), static_cast<double>(p.y)});
        er.push_back({Rational(p.x), Rational(p.y)});
        d.max_abs = std::max({d.max_abs, std::fabs(double(p.x)), std::fabs(double(p.y))});
        const auto& q = r[(i + 1) % r.size()];
        if (p == q) continue;
        ++d.edges;
        d.sum_len += std::hypot(double(q.x) - p.x, double(q.y) - p.y);
      }
      f.push_back(std::move(fr));
      e.push_back(std::move(er));
    }
  };
  convert(d.ops.subject, d.float_subject, d.exact_subject);
  convert(d.ops.clip, d.float_clip, d.exact_clip);
  return d;
}

const std::vector<WorkloadDef>& workload_defs() {
  static const std::vector<WorkloadDef> v = [] {
    std::vector<WorkloadDef> w;
    for (std::size_t n : {100, 1'000, 10'000})
      w.push_back({"boolean_star/" + std::to_string(n), Kind::star, n, FillRule::even_odd});
    for (std::size_t n : {100, 1'000, 5'000})
      for (FillRule f : {FillRule::even_odd, FillRule::nonzero})
        w.push_back({"boolean_random/" + std::to_string(n) + "/" +
                         (f == FillRule::even_odd ? "evenodd" : "nonzero"),
                     Kind::random, n, f});
    for (FillRule f : {FillRule::even_odd, FillRule::nonzero})
      w.push_back({std::string("boolean_random_scale1/5000/") +
                       (f == FillRule::even_odd ? "evenodd" : "nonzero"),
                   Kind::random_scale1, 5'000, f});
    return w;
  }();
  return v;
}

Data& data_of(const WorkloadDef& def) {
  static std::map<const WorkloadDef*, std::unique_ptr<Data>> cache;
  auto& d = cache[&def];
  if (!d) {
    const auto start = std::chrono::steady_clock::now();
    d = std::make_unique<Data>(make_data(def));
    std::cerr << "clipkit_bench: " << def.name << ": " << d->ops.subject[0].size() << " + "
              << d->ops.clip[0].size() << " vertices, " << d->edges << " edges, "
              << (d->ops.simple ? "both operands verified simple" : "self-intersecting")
              << " (prepared in " << fmt(seconds_since(start), 3) << " s)\n";
  }
  return *d;
}

// ---- clipkit ----

template <clipkit::Kernel K>
struct ClipkitRun {
  clipkit::BooleanResult<typename K::FT> result;
  BoolCounts counts;
};

template <class T>
BoolCounts count(const clipkit::MultiPolygon<T>& mp) {
  BoolCounts c;
  c.polygons = mp.size();
  for (const auto& p : mp) {
    c.rings += p.num_rings();
    c.vertices += p.num_vertices();
  }
  return c;
}

template <clipkit::Kernel K>
std::span<const Ring<typename K::FT>> subject_of(const Data& d) {
  if constexpr (std::is_same_v<K, FixedKernel>)
    return d.ops.subject;
  else if constexpr (std::is_same_v<K, FloatKernel>)
    return d.float_subject;
  else
    return d.exact_subject;
}
template <clipkit::Kernel K>
std::span<const Ring<typename K::FT>> clip_of(const Data& d) {
  if constexpr (std::is_same_v<K, FixedKernel>)
    return d.ops.clip;
  else if constexpr (std::is_same_v<K, FloatKernel>)
    return d.float_clip;
  else
    return d.exact_clip;
}

template <clipkit::Kernel K>
clipkit::BooleanResult<typename K::FT> clipkit_call(const Data& d) {
  clipkit::BooleanOptions opts;
  opts.fill = d.ops.fill;  // both operands
  return clipkit::boolean_op<K>(BooleanOp::intersection, subject_of<K>(d), clip_of<K>(d), opts);
}

#ifndef CLIPKIT_BENCH_BOOLEAN_MEMORY

// The area of a result (as Area: each shoelace term exact, rounded once to
// 256 bits): shells counter-clockwise, holes clockwise.
template <clipkit::Kernel K>
Area area_of(const clipkit::MultiPolygon<typename K::FT>& mp) {
  Area twice = zero_area();
  std::vector<clipkit::Point2<Rational>> q;
  for (const auto& p : mp)
    for (std::size_t i = 0; i < p.num_rings(); ++i) {
      const auto& r = p.ring(i);
      q.clear();
      for (const auto& v : r) q.push_back({K::to_rational(v.x, 0), K::to_rational(v.y, 0)});
      for (std::size_t j = 0; j < q.size(); ++j) {
        const auto& u = q[j];
        const auto& w = q[(j + 1) % q.size()];
        add_shoelace_term(twice, u.x, u.y, w.x, w.y);
      }
    }
  mpf_div_2exp(twice.get_mpf_t(), twice.get_mpf_t(), 1);
  return twice;
}

// Two areas of the same region computed as Area agree to within this
// relative difference (about 2^-250 per term; far below any real difference).
bool same_area(const Area& a, const Area& b) {
  Area diff = a - b;
  diff = abs(diff);
  Area bound = abs(b);
  mpf_div_2exp(bound.get_mpf_t(), bound.get_mpf_t(), 200);
  return diff <= bound;
}

double tube_bound(const Data& d, double g) {
  return 2 * (std::sqrt(2.0) * d.sum_len * g + static_cast<double>(d.edges) * g * g);
}

// The float kernel's snap grid 2^(E - 52), 2^E the smallest power of two >=
// the largest magnitude (clip/boolean.hpp, KERNELS).
double float_grid(const Data& d) {
  int e = 0;
  const double m = std::frexp(d.max_abs, &e);  // max_abs = m 2^e, m in [0.5, 1)
  return std::ldexp(1.0, (m == 0.5 ? e - 1 : e) - 52);
}

// clipkit_exact runs on every workload but the random ones with N = 5000
// (boolean_random/5000/evenodd: 58-79 s CPU and 8.2 GB resident per call),
// unless CLIPKIT_BENCH_BOOLEAN_EXACT5000=1.
bool exact_runs(const WorkloadDef& w) {
  return w.kind == Kind::star || w.n < 5'000 || env_is_1("CLIPKIT_BENCH_BOOLEAN_EXACT5000");
}

template <clipkit::Kernel K>
Reference reference_by(Data& d, const char* by, double g) {
  const auto start = std::chrono::steady_clock::now();
  const auto r = clipkit_call<K>(d);
  Reference ref;
  ref.by = by;
  ref.g = g;
  ref.seconds = seconds_since(start);
  ref.counts = count(r.polygons);
  ref.path = std::string(clipkit::to_string(r.path));
  ref.area = area_of<K>(r.polygons);
  return ref;
}

const Reference& reference_of(Data& d) {
  if (!d.reference) {
    Reference ref = exact_runs(*d.def)
                        ? reference_by<ExactKernel>(d, "clipkit_exact", 0)
                        : reference_by<FloatKernel>(d, "clipkit_float", float_grid(d));
    std::cerr << "clipkit_bench: " << d.name() << ": reference region (" << ref.by << ") area "
              << fmt(ref.area.get_d() / (d.ops.unit * d.ops.unit), 17) << " box units^2, "
              << ref.counts.polygons << " polygons, " << ref.counts.vertices << " vertices, path "
              << ref.path << " (" << fmt(ref.seconds, 3) << " s)\n";
    d.reference = std::move(ref);
  }
  return *d.reference;
}

// ---- the cross-check ----

enum class Tol { exact, snap, working, report_only };

struct Verdict {
  bool ok = false;
  std::string message;
  BoolCounts counts;
  double area = 0;      // box units^2
  double rel_diff = 0;  // against the exact area
  std::string path;     // clipkit only
  HeapUse heap;         // one measured call (bench/heap_counter.hpp)
};

// `exact_result`: the implementation's area is exact (up to Area's
// rounding) and is recorded as such; all exact areas must agree.
Verdict compare(Data& d, const std::string& impl, const Area& area, BoolCounts c, Tol tol, double g,
                double seconds, bool exact_result) {
  const Reference& ref = reference_of(d);
  Verdict v;
  v.counts = c;
  const double u2 = d.ops.unit * d.ops.unit;
  v.area = area.get_d() / u2;
  const Area diff = abs(Area(area - ref.area));
  const double refd = ref.area.get_d();
  const double diffd = diff.get_d();
  v.rel_diff = refd != 0 ? diffd / refd : (diffd == 0 ? 0 : INFINITY);
  std::ostringstream os;
  os << d.name() << "/" << impl << ": " << c.polygons << " polygons, " << c.rings << " rings, "
     << c.vertices << " vertices, area " << fmt(v.area, 17) << " box units^2, "
     << (ref.g == 0 ? "exact " : ref.by + " (reference) ") << fmt(refd / u2, 17)
     << ", relative difference " << fmt(v.rel_diff, 3);
  switch (tol) {
    case Tol::exact:
      v.ok = ref.g == 0 && same_area(area, ref.area);
      os << " (must be 0: below 2^-200)";
      break;
    case Tol::snap: {
      const double allowed = tube_bound(d, g) + tube_bound(d, ref.g);
      v.ok = diffd <= allowed;
      os << " (snap-rounding bound " << fmt(allowed / refd, 3) << ", grid " << fmt(g, 3) << ")";
      break;
    }
    case Tol::working: {
      const double allowed = tube_bound(d, g) + tube_bound(d, ref.g);
      v.ok = v.rel_diff <= 1e-3;
      os << " (" << (diffd <= allowed ? "within" : "BEYOND") << " the working tolerance "
         << fmt(allowed / refd, 3) << ", grid " << fmt(g, 3) << "; fails above 1e-3)";
      break;
    }
    case Tol::report_only:
      v.ok = true;
      os << " (report only: " << fmt(refd != 0 ? area.get_d() / refd : 0, 6) << "x the exact area)";
      break;
  }
  if (exact_result) {
    for (const auto& [other, a] : d.exact_areas)
      if (!same_area(area, a)) {
        v.ok = false;
        os << "; differs from " << other << "'s exact area: one of them is wrong";
      }
    d.exact_areas.emplace(impl, area);
  }
  os << "; the checked run took " << fmt(seconds, 3) << " s";
  v.message = os.str();
  return v;
}

// ---- the implementations ----

struct Prepared {
  std::function<BoolCounts()> pass;  // timed
  std::function<Verdict()> check;
};

template <clipkit::Kernel K>
Prepared clipkit_impl(Data& d, const char* name) {
  const bool fixed = std::is_same_v<K, FixedKernel>;
  const bool exact = std::is_same_v<K, ExactKernel>;
  const double g = fixed ? 1.0 : float_grid(d);
  const Tol tol = d.def->kind == Kind::random_scale1 ? Tol::report_only
                  : exact                            ? Tol::exact
                                                     : Tol::snap;
  return {[&d] { return count(clipkit_call<K>(d).polygons); },
          [&d, name, g, tol, exact] {
            Verdict v;
            if constexpr (std::is_same_v<K, ExactKernel>) {
              const Reference& ref = reference_of(d);  // this run
              v = compare(d, name, ref.area, ref.counts, tol, g, ref.seconds, exact);
              v.path = ref.path;
#if defined(CLIPKIT_BENCH_HAVE_BOOLEAN_ORACLE) && !defined(CLIPKIT_BENCH_BOOLEAN_MEMORY)
              if (env_is_1("CLIPKIT_BENCH_FULL_CHECK") ||
                  d.def->n <= (d.def->kind == Kind::star ? 1'000u : 100u)) {
                const auto start = std::chrono::steady_clock::now();
                const Rational o = clipkit::oracle::reference_boolean_area(
                    BooleanOp::intersection, d.exact_subject, d.exact_clip, d.ops.fill, d.ops.fill);
                const bool same = same_area(Area(o, kAreaBits), ref.area);
                v.ok = v.ok && same;
                v.message += std::string("; oracle::reference_boolean_area ") +
                             (same ? "agrees" : "DISAGREES: " + o.get_str()) + " (" +
                             fmt(seconds_since(start), 3) + " s)";
              }
#endif
            } else {
              const auto start = std::chrono::steady_clock::now();
              const auto r = clipkit_call<K>(d);
              const double secs = seconds_since(start);
              v = compare(d, name, area_of<K>(r.polygons), count(r.polygons), tol, g, secs, false);
              v.path = std::string(clipkit::to_string(r.path));
            }
            // One more call, measured (heap_counter.hpp: on a fresh thread,
            // so that the peak includes the growth of clipkit's per-thread
            // workspaces; the checked call above stays on the benchmark's
            // thread, whose workspaces it warms for the timed loop as before).
            if (v.ok)
              v.heap = measure_heap(
                  0, [&d] { return clipkit_call<K>(d); },
                  [](const clipkit::BooleanResult<typename K::FT>&) {});
            v.message += ", path " + v.path + (v.ok ? ": ok" : ": MISMATCH");
            return v;
          }};
}

using AnchorFactory = std::function<std::unique_ptr<BooleanAnchor>()>;

// `make` builds the anchor (operands converted); the timed one, and a fresh
// one for the measured call (heap_counter.hpp: one run() on a thread with
// `stack` bytes of stack, after the check), so that what the first anchor
// keeps from the checked run does not hide the call's own allocations.
Prepared anchor_impl(Data& d, const char* name, const AnchorFactory& make, double g,
                     std::size_t stack) {
  const std::shared_ptr<BooleanAnchor> a = make();
  const Tol tol = d.def->kind == Kind::random_scale1                     ? Tol::report_only
                  : a->exact_area() && std::string(name) == "cgal_epeck" ? Tol::exact
                                                                         : Tol::working;
  return {[a] { return a->run(); },
          [&d, a, make, name, g, tol, stack] {
            const auto start = std::chrono::steady_clock::now();
            const BoolCounts c = a->run();
            const double secs = seconds_since(start);
            const Area area = a->area();
            Verdict v = compare(d, name, area, c, tol, g, secs, tol == Tol::exact);
            if (v.ok) {
              const std::unique_ptr<BooleanAnchor> fresh = make();
              v.heap = measure_heap(
                  stack, [&fresh] { return fresh->run(); }, [](const BoolCounts&) {});
            }
            v.message += v.ok ? ": ok" : ": MISMATCH";
            return v;
          }};
}

constexpr std::size_t kBigStack = std::size_t{1} << 30;

struct ImplDef {
  const char* name;
  bool big_stack = false;  // run the benchmark on a thread with a 1 GiB stack
  std::function<Prepared(Data&)> prepare;
};

double anchor_double_grid(const Data& d) {
  return std::ldexp(float_grid(d), 10);
}

const std::vector<ImplDef>& impl_defs() {
  static const std::vector<ImplDef> v = {
      {"clipkit_float", false,
       [](Data& d) { return clipkit_impl<FloatKernel>(d, "clipkit_float"); }},
      {"clipkit_fixed", false,
       [](Data& d) { return clipkit_impl<FixedKernel>(d, "clipkit_fixed"); }},
      {"clipkit_exact", false,
       [](Data& d) { return clipkit_impl<ExactKernel>(d, "clipkit_exact"); }},
      {"clipper1", false,
       [](Data& d) {
         return anchor_impl(
             d, "clipper1",
             [&d] {
               return make_clipper1_boolean_anchor(d.float_subject, d.float_clip, d.ops.fill,
                                                   /*scale_bits=*/0);
             },
             1.0, 0);
       }},
      {"boost", false,
       [](Data& d) {
         return anchor_impl(
             d, "boost",
             [&d] { return make_boost_boolean_anchor(d.float_subject[0], d.float_clip[0]); },
             anchor_double_grid(d), 0);
       }},
      {"geos", false,
       [](Data& d) {
         return anchor_impl(
             d, "geos",
             [&d] { return make_geos_boolean_anchor(d.float_subject[0], d.float_clip[0]); },
             anchor_double_grid(d), 0);
       }},
      {"cgal_epeck", true,
       [](Data& d) {
         return anchor_impl(
             d, "cgal_epeck",
             [&d] { return make_cgal_epeck_boolean_anchor(d.float_subject[0], d.float_clip[0]); },
             0.0, kBigStack);
       }},
  };
  return v;
}

struct Bench {
  const WorkloadDef* workload;
  const ImplDef* impl;
  std::string skip;  // non-empty: not run, for this reason
};

using State = CheckedState<Prepared, Verdict>;

void run(benchmark::State& bstate, const Bench& b) {
  const std::string label = b.workload->name + "/" + b.impl->name;
  if (!b.skip.empty()) {
    bstate.SkipWithError((label + ": " + b.skip).c_str());
    return;
  }
  Data& d = data_of(*b.workload);
  State& s = checked_state<Prepared, Verdict>(&b, label, [&] { return b.impl->prepare(d); });
  BoolCounts c;
  if (!run_checked(bstate, s, [&] {
        c = s.prepared.pass();
        benchmark::DoNotOptimize(c);
      }))
    return;
  if (!(c == s.verdict.counts)) {
    bstate.SkipWithError((label + ": the timed run gave " + std::to_string(c.polygons) +
                          " polygons and " + std::to_string(c.vertices) +
                          " vertices, the checked run " +
                          std::to_string(s.verdict.counts.polygons) + " and " +
                          std::to_string(s.verdict.counts.vertices))
                             .c_str());
    return;
  }
  bstate.counters["polygons"] = static_cast<double>(c.polygons);
  bstate.counters["rings"] = static_cast<double>(c.rings);
  bstate.counters["vertices"] = static_cast<double>(c.vertices);
  bstate.counters["out_vertices"] = static_cast<double>(c.vertices);
  bstate.counters["input_vertices"] = static_cast<double>(d.ops.vertices());
  bstate.counters["area"] = s.verdict.area;
  bstate.counters["rel_diff"] = s.verdict.rel_diff;
  set_heap_counters(bstate, s.verdict.heap);
  if (!s.verdict.path.empty()) bstate.SetLabel("path=" + s.verdict.path);
}

void register_boolean() {
  static std::vector<Bench> benches;
  const bool slow = env_is_1("CLIPKIT_BENCH_BOOLEAN_SLOW");
  for (const WorkloadDef& w : workload_defs())
    for (const ImplDef& im : impl_defs()) {
      const std::string n = im.name;
      const bool simple_only = !(n.starts_with("clipkit") || n == "clipper1");
      if (simple_only && w.kind != Kind::star) continue;
      std::string skip;
      if (n == "clipkit_exact" && !exact_runs(w))
        skip =
            "not run by default: on boolean_random/5000/evenodd one call takes 58-79 s CPU "
            "at 8.2 GB resident; set CLIPKIT_BENCH_BOOLEAN_EXACT5000=1";
      if (w.kind == Kind::random_scale1 && !slow)
        skip =
            "not run by default: Clipper1 alone takes about 210 s per call at scale 1; set "
            "CLIPKIT_BENCH_BOOLEAN_SLOW=1";
      if (w.kind == Kind::star && w.n == 10'000 && !slow) {
        if (n == "boost")
          skip =
              "not run by default: Boost.Geometry did not finish in 30 minutes (issue 4); set "
              "CLIPKIT_BENCH_BOOLEAN_SLOW=1";
        if (n == "cgal_epeck")
          skip =
              "not run by default: about 30 s per call (issue 4: 33 s) plus the exact area; set "
              "CLIPKIT_BENCH_BOOLEAN_SLOW=1";
      }
      benches.push_back({&w, &im, skip});
    }
  for (const Bench& b : benches) {
    const std::string name = b.workload->name + "/" + b.impl->name;
    auto* reg = benchmark::RegisterBenchmark(name.c_str(), [&b](benchmark::State& st) {
      if (b.impl->big_stack)
        run_on_thread(kBigStack, [&] { run(st, b); });
      else
        run(st, b);
    });
    reg->Unit(b.workload->n <= 100 ? benchmark::kMicrosecond : benchmark::kMillisecond);
  }
  benchmark::AddCustomContext("geos_version", geos_version());
}

// Registered before main() runs, so main.cpp needs no change for this workload.
[[maybe_unused]] const bool registered = (register_boolean(), true);

#endif  // !CLIPKIT_BENCH_BOOLEAN_MEMORY

}  // namespace
}  // namespace clipkit_bench

#ifdef CLIPKIT_BENCH_BOOLEAN_MEMORY
// ---- clipkit_bench_boolean_memory ----
//
//   clipkit_bench_boolean_memory [substring]
//
// For every workload above (those whose "<workload>/<implementation>" name
// contains `substring`), one call of each clipkit kernel and of Clipper1,
// after the inputs are built, measured by bench/heap_counter.hpp (the
// counter clipkit_bench's peak_bytes and kept_bytes come from): on a fresh
// thread (so clipkit's per-thread workspaces start empty), the peak of the
// bytes allocated and not yet freed during the call, above the level before
// it (the result, which is still alive at the end, is included); the
// result's own heap; and what stays allocated once the result is freed
// (clipkit's per-thread workspaces, kept for the next call on the thread).
// Counted, on the measuring thread: every global operator new / delete and
// every GMP allocation (mp_set_memory_functions), each block by
// malloc_usable_size, i.e. all of clipkit's heap use and that of the
// rationals' limbs. Not counted: the allocator's own overhead per block, and
// direct malloc calls (clipkit makes none). Compared with the input + output
// size, vertices x sizeof(Point2<FT>) (16 bytes for float, 8 for fixed, 64
// for exact, whose limbs come on top and are part of the measured heap;
// Clipper1's IntPoint: 16).
namespace clipkit_bench {
namespace {

struct Measurement {
  std::size_t in_vertices = 0, out_vertices = 0, point_bytes = 0;
  HeapUse heap;
};

template <clipkit::Kernel K>
Measurement measure_clipkit(const Data& d) {
  Measurement m;
  m.heap = measure_heap(
      0, [&d] { return clipkit_call<K>(d); },
      [&m](const clipkit::BooleanResult<typename K::FT>& r) {
        m.out_vertices = count(r.polygons).vertices;
      });
  m.in_vertices = d.ops.vertices();
  m.point_bytes = sizeof(clipkit::Point2<typename K::FT>);
  return m;
}

Measurement measure_clipper1(const Data& d) {
  const auto a = make_clipper1_boolean_anchor(d.float_subject, d.float_clip, d.ops.fill, 0);
  Measurement m;
  // The result is dropped inside run(): result ~ 0; `kept` is what the
  // Clipper object holds until its next Clear().
  m.heap = measure_heap(
      0, [&a] { return a->run(); }, [&m](const BoolCounts& c) { m.out_vertices = c.vertices; });
  m.in_vertices = d.ops.vertices();
  m.point_bytes = 16;  // ClipperLib::IntPoint
  return m;
}

void print(const std::string& name, const Measurement& m) {
  const double io = static_cast<double>((m.in_vertices + m.out_vertices) * m.point_bytes);
  const auto mib = [](std::int64_t b) { return static_cast<double>(b) / 1048576.0; };
  std::printf("| %s | %zu | %zu | %.3f | %.3f | %.1fx | %.3f | %.3f | %.3g |\n", name.c_str(),
              m.in_vertices, m.out_vertices, io / 1048576.0, mib(m.heap.peak),
              static_cast<double>(m.heap.peak) / io, mib(m.heap.result), mib(m.heap.kept),
              m.heap.seconds);
  std::fflush(stdout);
}

int memory_main(int argc, char** argv) {
  const std::string filter = argc > 1 ? argv[1] : "";
  std::printf(
      "| call | input vertices | output vertices | (in + out) x sizeof(point), MiB | peak heap "
      "during the call, MiB | peak / (in + out) | result's heap, MiB | kept after the result is "
      "freed, MiB | seconds |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  for (const WorkloadDef& w : workload_defs()) {
    const auto want = [&](const std::string& impl) {
      return (w.name + "/" + impl).find(filter) != std::string::npos;
    };
    if (!(want("clipkit_float") || want("clipkit_fixed") || want("clipkit_exact") ||
          want("clipper1")))
      continue;
    const Data& d = data_of(w);
    if (want("clipkit_float")) print(w.name + "/clipkit_float", measure_clipkit<FloatKernel>(d));
    if (want("clipkit_fixed")) print(w.name + "/clipkit_fixed", measure_clipkit<FixedKernel>(d));
    if (want("clipkit_exact")) print(w.name + "/clipkit_exact", measure_clipkit<ExactKernel>(d));
    if (want("clipper1")) print(w.name + "/clipper1", measure_clipper1(d));
  }
  return 0;
}

}  // namespace
}  // namespace clipkit_bench

// GMP's memory functions are installed by heap_counter.cpp.
int main(int argc, char** argv) {
  return clipkit_bench::memory_main(argc, argv);
}
#endif  // CLIPKIT_BENCH_BOOLEAN_MEMORY
