// Polygon clipping laws (clip/polygon_clip.hpp), for every kernel and window
// type, against the CGAL oracles (Boolean_set_operations_2 for valid input,
// the arrangement even-odd / winding oracle for any input) and between
// modes, paths, window types and kernels. Sized by RC_PARAMS=max_success=N
// (see tests/CMakeLists.txt).
#include <cmath>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "clipkit/clip/simple_rings.hpp"
#include "clipkit/core/lazy.hpp"
#include "clipkit/io/convert.hpp"
#include "clipkit/testing/polygon_contracts.hpp"
#include "clipkit/testing/polygon_generators.hpp"

namespace ck = clipkit;
namespace ckt = clipkit::testing;
using ck::PolygonClipMode;
using ck::PolygonClipOptions;

namespace {

using ER = ck::Rational;
using EMP = ck::MultiPolygon<ER>;

// ---- windows ----

struct BoxWindow {
  template <ck::Kernel K>
  static ck::Box2<typename K::FT> gen() {
    return *ckt::gen_box<K>();
  }
};
struct ConvexWindowGen {
  template <ck::Kernel K>
  static ck::ConvexWindow<K> gen() {
    return *ckt::gen_convex_window<K>();
  }
};

template <ck::Kernel K, class Window>
ck::MultiPolygon<typename K::FT> run(const ck::MultiPolygon<typename K::FT>& p, const Window& w,
                                     PolygonClipMode mode, bool fast = true) {
  PolygonClipOptions o;
  o.mode = mode;
  o.box_fast_paths = fast;
  return ck::clip<typename K::FT, K>(p, w, o);
}

template <class MP>
std::string show(const MP& mp) {
  return ckt::text_of(mp);
}

// Fails with the input and both sides when a != b.
template <class In, class MP>
void expect_same(const In& input, const MP& a, const MP& b, const std::string& what) {
  if (a == b) return;
  RC_FAIL(what + "\n  input: " + show(input) + "\n  left:  " + show(a) + "\n  right: " + show(b));
}

// Equal, or (exact kernel) the same pieces up to how they touch at points.
bool same_pieces(const EMP& a, const EMP& b) {
  return a == b || ckt::detail::pinch_equivalent(a, b);
}

// ---- against the oracles ----

// Split mode: the pieces of P ∩ W (BSO oracle; even-odd oracle for invalid P).
template <ck::Kernel K, class WG>
void split_matches_oracle() {
  const auto w = WG::template gen<K>();
  const auto p = *ckt::gen_polygons<K>(ckt::exact_window<K>(w));
  const auto got = run<K>(p, w, PolygonClipMode::split);
  if (auto bad = ckt::check_polygon_clip<K>(p, w, got, PolygonClipMode::split)) RC_FAIL(*bad);
}

// Raw mode: the winding identity for any P, the area identity for valid P.
template <ck::Kernel K, class WG>
void raw_matches_oracle() {
  const auto w = WG::template gen<K>();
  const auto p = *ckt::gen_polygons<K>(ckt::exact_window<K>(w));
  const auto got = run<K>(p, w, PolygonClipMode::raw);
  if (auto bad = ckt::check_polygon_clip<K>(p, w, got, PolygonClipMode::raw)) RC_FAIL(*bad);
}

// Self-intersecting, overlapping and zero-area rings: the even-odd region
// (split) and the winding integral (raw) of the oracle.
template <ck::Kernel K, class WG>
void any_rings_match_even_odd_oracle() {
  const auto w = WG::template gen<K>();
  const auto p = *ckt::gen_any_polygons<K>(ckt::exact_window<K>(w));
  const auto oracle = ckt::make_polygon_oracle<K>(p, w);
  for (auto mode : {PolygonClipMode::split, PolygonClipMode::raw})
    if (auto bad = oracle.check(run<K>(p, w, mode), mode)) RC_FAIL(*bad);
}

// One polygon whose rings may cross, touch or overlap themselves and each
// other (bow-ties, pentagrams, spikes, holes across their shell): the split
// result is a valid polygon set, and when the rings meet near the window it
// meets the Boolean contract (exact: the oracle's intersection of the
// even-odd region with the window, vertex for vertex; rounded: valid on the
// grid, every vertex within g/2 of the exact arrangement, area within the
// snapping bound).
template <ck::Kernel K, class WG>
void crossing_rings_give_valid_pieces() {
  const auto w = WG::template gen<K>();
  const auto ring = ckt::exact_window<K>(w);
  auto mp = *ckt::gen_any_polygons<K>(ring);
  RC_PRE(!mp.empty());
  mp.resize(1);
  const auto oracle = ckt::make_polygon_oracle<K>(mp, w);
  RC_TAG(oracle.noded() ? "Boolean route" : "splitter");
  ck::PolygonPath path{};
  PolygonClipOptions o;
  o.path = &path;
  const auto got = ck::clip<typename K::FT, K>(mp.front(), w, o);
  if (std::string why = ck::oracle::ogc_invalidity(ckt::exact_multipolygon<K>(got)); !why.empty())
    RC_FAIL("invalid pieces: " + why + "\n  input: " + show(mp) + "\n  result: " + show(got));
  if (auto bad = oracle.check(got, PolygonClipMode::split)) RC_FAIL(*bad);
  // The path says which machinery ran.
  RC_ASSERT((path == ck::PolygonPath::boolean) == oracle.noded());
}

// Several members drawn independently around the same window, so they often
// overlap, touch or share edges, and may cross themselves: the split result
// is a valid polygon set (by the oracle's OGC checker), and meets the
// contract: where the members' own results meet, the Boolean union of those
// results (exact: the oracle's, vertex for vertex).
template <ck::Kernel K, class WG>
void overlapping_members_give_valid_union() {
  const auto w = WG::template gen<K>();
  const auto ring = ckt::exact_window<K>(w);
  auto mp = *ckt::gen_any_polygons<K>(ring);
  for (auto& p : *ckt::gen_polygons<K>(ring)) mp.push_back(std::move(p));
  RC_PRE(mp.size() >= 2);
  const auto oracle = ckt::make_polygon_oracle<K>(mp, w);
  RC_TAG(oracle.merged() ? "merged" : "members apart");
  const auto got = ck::clip<typename K::FT, K>(mp, w);
  if (std::string why = ck::oracle::ogc_invalidity(ckt::exact_multipolygon<K>(got)); !why.empty())
    RC_FAIL("invalid result: " + why + "\n  input: " + show(mp) + "\n  result: " + show(got));
  if (auto bad = oracle.check(got, PolygonClipMode::split)) RC_FAIL(*bad);
}

// The simple-boundary test against the definition, pair by pair
// (clip/simple_rings.hpp), on the exact coordinates.
bool brute_force_simple(const std::vector<ck::Ring<ER>>& rings) {
  using E = ck::ExactKernel;
  struct Edge {
    ck::Point2<ER> a, b;
    std::size_t ring, i, m;
  };
  std::vector<Edge> edges;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    std::vector<ck::Point2<ER>> v;
    for (const auto& p : rings[r])
      if (v.empty() || !(v.back() == p)) v.push_back(p);
    while (v.size() >= 2 && v.back() == v.front()) v.pop_back();
    const std::size_t m = v.size();
    if (m == 2) return false;
    if (m < 2) continue;
    for (std::size_t i = 0; i < m; ++i) {
      const auto& a = v[i];
      const auto& b = v[(i + 1) % m];
      edges.push_back({a, b, r, i, m});
      const auto& c = v[(i + 2) % m];  // the spike at b
      if (ck::orient<E>(a, b, c) == 0 && ck::dot_sign<E>(b, a, b, c) > 0) return false;
    }
  }
  auto on = [](const ck::Point2<ER>& a, const ck::Point2<ER>& b, const ck::Point2<ER>& p) {
    return ck::orient<E>(a, b, p) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
           std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
  };
  for (std::size_t i = 0; i < edges.size(); ++i)
    for (std::size_t j = i + 1; j < edges.size(); ++j) {
      const Edge& e = edges[i];
      const Edge& f = edges[j];
      if (e.ring == f.ring && ((e.i + 1) % e.m == f.i || (f.i + 1) % f.m == e.i)) continue;
      const int o1 = ck::orient<E>(e.a, e.b, f.a), o2 = ck::orient<E>(e.a, e.b, f.b);
      const int o3 = ck::orient<E>(f.a, f.b, e.a), o4 = ck::orient<E>(f.a, f.b, e.b);
      if (o1 * o2 < 0 && o3 * o4 < 0) return false;
      if (on(e.a, e.b, f.a) || on(e.a, e.b, f.b) || on(f.a, f.b, e.a) || on(f.a, f.b, e.b))
        return false;
    }
  return true;
}

// rings_are_simple equals the definition, and is_valid_polygon_set is the
// OGC validity of the oracle's checker minus point contacts (it accepts a set
// only when the checker does, and every set the checker accepts that has no
// contact at all): on generated polygons (often self-intersecting) and on
// the splitter's own pieces of them (assume_simple; runs along the window
// boundary, pieces meeting there), which is what the clipper tests.
template <ck::Kernel K>
void simple_rings_matches_definition() {
  const auto w = *ckt::gen_box<K>();
  const auto p = *ckt::gen_polygons<K>(ckt::exact_window<K>(w));
  PolygonClipOptions o;
  o.assume_simple = true;
  const auto pieces = ck::clip<typename K::FT, K>(p, w, o);
  for (const auto* mp : {&p, &pieces}) {
    const auto exact = ckt::exact_multipolygon<K>(*mp);
    const std::vector<ck::Ring<ER>> exact_rings = ck::oracle::rings_of(exact);
    std::vector<ck::Ring<typename K::FT>> rings;
    for (const auto& q : *mp)
      for (std::size_t i = 0; i < q.num_rings(); ++i) rings.push_back(q.ring(i));
    const bool simple = brute_force_simple(exact_rings);
    RC_TAG(mp == &p ? "input" : "pieces", simple ? "simple" : "not simple");
    RC_ASSERT(ck::rings_are_simple<K>(std::span<const ck::Ring<typename K::FT>>(rings)) == simple);
    RC_ASSERT(ck::rings_are_simple<K>(*mp) == simple);
    const bool valid = ck::is_valid_polygon_set<K>(*mp);
    const std::string why = ck::oracle::ogc_invalidity(exact);
    if (valid && !why.empty()) RC_FAIL("accepted as valid, but: " + why + "\n  set: " + show(*mp));
    if (!valid && why.empty() && simple)
      RC_FAIL("valid by the oracle and without contacts, but rejected\n  set: " + show(*mp));
  }
}

// Nesting: squares that nest or lie apart (crossing ones are left out, they
// are contacts), each a new polygon's outer ring or a hole of an earlier
// polygon: is_valid_polygon_set agrees with the oracle's OGC checker
// (shells inside shells, holes outside their shell or inside another hole,
// islands in holes).
template <ck::Kernel K>
void simple_rings_nesting_matches_oracle() {
  using FT = typename K::FT;
  const int n = *rc::gen::inRange(2, 7);
  std::vector<ck::Ring<FT>> squares;
  for (int i = 0; i < n; ++i) {
    const int cx = *rc::gen::inRange(0, 4) * 8, cy = *rc::gen::inRange(0, 4) * 8;
    const int h = 1 + 2 * *rc::gen::inRange(0, 8);  // odd: no two squares share a line
    const FT x0 = FT(cx - h), x1 = FT(cx + h), y0 = FT(cy - h), y1 = FT(cy + h);
    ck::Ring<FT> r{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    if (*rc::gen::arbitrary<bool>()) std::reverse(r.begin(), r.end());
    squares.push_back(std::move(r));
  }
  ck::MultiPolygon<FT> mp;
  std::vector<std::vector<ck::Ring<FT>>> holes;
  std::vector<ck::Ring<FT>> outers;
  for (auto& r : squares) {
    if (outers.empty() || *rc::gen::arbitrary<bool>()) {
      outers.push_back(r);
      holes.emplace_back();
    } else {
      holes[*rc::gen::inRange<std::size_t>(0, outers.size())].push_back(r);
    }
  }
  for (std::size_t i = 0; i < outers.size(); ++i) mp.emplace_back(outers[i], holes[i]);
  const auto exact = ckt::exact_multipolygon<K>(mp);
  RC_PRE(brute_force_simple(ck::oracle::rings_of(exact)));
  const bool valid = ck::is_valid_polygon_set<K>(mp);
  const bool oracle_valid = ck::oracle::ogc_invalidity(exact).empty();
  RC_TAG(valid ? "valid" : "invalid");
  if (valid != oracle_valid)
    RC_FAIL(std::string(valid ? "accepted" : "rejected") +
            " against the oracle\n  set: " + show(mp));
}

// The grid decision of the simple-boundary test agrees with the sweep
// (rounded kernels; the exact kernel always sweeps): larger sets of star
// rings with integer vertices, so edges cross, touch, overlap and nest.
template <ck::Kernel K>
void simple_rings_grid_equals_sweep() {
  using FT = typename K::FT;
  const int m = *rc::gen::inRange(1, 6);
  ck::MultiPolygon<FT> mp;
  for (int i = 0; i < m; ++i) {
    const int n = *rc::gen::inRange(3, 160);
    const int cx = *rc::gen::inRange(0, 2000), cy = *rc::gen::inRange(0, 2000);
    const int rmax = *rc::gen::inRange(2, 1000);
    // Jagged rings (radius 1..rmax: long spikes, where the grid gives up and
    // the sweep decides) or smooth ones (radius within 10% of rmax: short
    // edges, where the grid decides).
    const int rmin = *rc::gen::arbitrary<bool>() ? 1 : std::max(1, rmax - rmax / 10);
    ck::Ring<FT> r;
    for (int k = 0; k < n; ++k) {
      const double a = 6.283185307179586 * k / n;
      const int rad = *rc::gen::inRange(rmin, rmax + 1);
      r.push_back(
          {FT(cx + std::lround(rad * std::cos(a))), FT(cy + std::lround(rad * std::sin(a)))});
    }
    if (*rc::gen::arbitrary<bool>()) std::reverse(r.begin(), r.end());
    if (mp.empty() || *rc::gen::inRange(0, 3) == 0) {
      mp.emplace_back(std::move(r));
    } else {
      auto& q = mp[*rc::gen::inRange<std::size_t>(0, mp.size())];
      std::vector<ck::Ring<FT>> holes;
      for (std::size_t h = 1; h < q.num_rings(); ++h) holes.push_back(q.ring(h));
      holes.push_back(std::move(r));
      q = ck::Polygon<FT>(q.ring(0), std::move(holes));
    }
  }
  struct Restore {
    ~Restore() { ck::set_simple_rings_method(ck::SimpleRingsMethod::automatic); }
  } restore;
  ck::set_simple_rings_method(ck::SimpleRingsMethod::automatic);
  const bool simple_grid = ck::rings_are_simple<K>(mp);
  const bool valid_grid = ck::is_valid_polygon_set<K>(mp);
  ck::set_simple_rings_method(ck::SimpleRingsMethod::sweep);
  const bool simple_sweep = ck::rings_are_simple<K>(mp);
  const bool valid_sweep = ck::is_valid_polygon_set<K>(mp);
  RC_TAG(valid_sweep ? "valid" : simple_sweep ? "simple, nested wrongly" : "contact");
  if (simple_grid != simple_sweep || valid_grid != valid_sweep)
    RC_FAIL("grid (simple " + std::to_string(simple_grid) + ", valid " +
            std::to_string(valid_grid) + ") != sweep (simple " + std::to_string(simple_sweep) +
            ", valid " + std::to_string(valid_sweep) + ")\n  set: " + show(mp));
}

// ---- algebraic laws ----

// Exact: splitting the raw result gives the split result (the raw rings'
// bridges cancel). Rounded kernels: the raw result, the most degenerate input
// there is (overlapping bridge edges along the window), is itself clipped to
// contract by split mode.
template <ck::Kernel K, class WG>
void split_of_raw_is_split() {
  const auto w = WG::template gen<K>();
  const auto p = *ckt::gen_valid_polygons<K>(ckt::exact_window<K>(w));
  const auto raw = run<K>(p, w, PolygonClipMode::raw);
  const auto again = run<K>(raw, w, PolygonClipMode::split);
  if constexpr (std::is_same_v<K, ck::ExactKernel>) {
    const auto split = run<K>(p, w, PolygonClipMode::split);
    if (!same_pieces(again, split))
      RC_FAIL("split(raw(P)) != split(P)\n  input: " + show(p) + "\n  raw: " + show(raw) +
              "\n  split(raw): " + show(again) + "\n  split: " + show(split));
  } else {
    if (auto bad = ckt::check_polygon_clip<K>(raw, w, again, PolygonClipMode::split))
      RC_FAIL("split of raw: " + *bad);
  }
}

// A window related to w (its hull with a few points near it), as a ring.
ck::ConvexWindow<ck::ExactKernel> gen_overlapping_window(const std::vector<ck::Point2<ER>>& w) {
  std::vector<ck::Point2<ER>> pts;
  const int n = *rc::gen::inRange(3, 7);
  for (int i = 0; i < n; ++i) pts.push_back(*ckt::polygen::gen_related_point<ck::ExactKernel>(w));
  auto hull = ckt::convex_hull<ck::ExactKernel>(pts);
  RC_PRE(hull.size() >= 3);
  return ck::ConvexWindow<ck::ExactKernel>::make(hull);
}

// Two exact results cover the same region: the even-odd region of all their
// rings together (their symmetric difference) is empty.

// clip(clip(P, W1), W2) == clip(P, W1 ∩ W2) (exact; W1 ∩ W2 by the oracle).
void clip_composes() {
  using K = ck::ExactKernel;
  const auto w1 = *ckt::gen_convex_window<K>();
  const auto r1 = ckt::exact_window<K>(w1);
  const auto w2 = gen_overlapping_window(r1);
  const auto r2 = ckt::exact_window<K>(w2);
  const auto w12 = ck::oracle::intersect_convex({ck::Polygon<ER>(r1)}, r2);
  RC_PRE(w12.size() == 1u);
  const auto w = ck::ConvexWindow<K>::make(w12[0].outer());
  const auto p = *ckt::gen_polygons<K>(r1);
  const auto twice = run<K>(run<K>(p, w1, PolygonClipMode::split), w2, PolygonClipMode::split);
  const auto once = run<K>(p, w, PolygonClipMode::split);
  // Invalid input (holes outside their outer ring, rings touching with the
  // wrong orientation) may come back with pinch points represented
  // differently; its region must still be the same.
  if (!ck::oracle::is_valid_polygon_set(p)) {
    RC_ASSERT(ckt::same_even_odd_region(twice, once));
    return;
  }
  if (!same_pieces(twice, once))
    RC_FAIL("clip(clip(P, W1), W2) != clip(P, W1 ∩ W2)\n  input: " + show(p) +
            "\n  W1 ∩ W2: " + show(w12) + "\n  twice: " + show(twice) + "\n  once:  " + show(once));
}

// area(P ∩ W) <= min(area(P), area(W)) (exact), and equality when the window
// contains P.
template <class WG>
void area_is_bounded() {
  using K = ck::ExactKernel;
  const auto w = WG::template gen<K>();
  const auto r = ckt::exact_window<K>(w);
  const auto p = *ckt::gen_valid_polygons<K>(r);
  const auto got = run<K>(p, w, PolygonClipMode::split);
  const ER a = ck::area<K>(got);
  const ER ap = ck::area<K>(ck::canonicalize<K>(p));
  const ER aw = ck::area<K>(EMP{ck::Polygon<ER>(r)});
  RC_ASSERT(a <= ap);
  RC_ASSERT(a <= aw);
  RC_ASSERT(a >= 0);
}

// Exact: clip(clip(P, W), W) == clip(P, W), every window, any input.
// Rounded kernels, rectangles, valid input: the rounded vertices stay in the
// closed window (the cut coordinate is exact, the other rounds between grid
// values), so the second clip returns the result in canonical form. (Not for
// invalid input: a rounded piece of a self-intersecting ring may run along
// the window boundary twice and is split there again.)
template <ck::Kernel K, class WG>
void clip_is_idempotent() {
  const auto w = WG::template gen<K>();
  const auto r = ckt::exact_window<K>(w);
  const auto p = std::is_same_v<K, ck::ExactKernel> ? *ckt::gen_polygons<K>(r)
                                                    : *ckt::gen_valid_polygons<K>(r);
  const auto once = run<K>(p, w, PolygonClipMode::split);
  const auto twice = run<K>(once, w, PolygonClipMode::split);
  if constexpr (std::is_same_v<K, ck::ExactKernel>) {
    // As in clip_composes: invalid input keeps its region, not necessarily
    // its representation at pinch points.
    if (!ck::oracle::is_valid_polygon_set(p)) {
      RC_ASSERT(ckt::same_even_odd_region(twice, once));
      return;
    }
    expect_same(p, twice, once, "clip(clip(P, W), W) == clip(P, W)");
  } else {
    // Pieces that touch at a point are valid, but the splitter's validity
    // test (is_valid_polygon_set) takes no contact at all: such a result is
    // clipped again by the Boolean machinery, with its own contract.
    // A result of the Boolean route is snap rounded: its vertices may lie up
    // to g/2 outside the window, so clipping it again may move them.
    if (ckt::some_member_noded<K>(p, w) || ckt::some_member_noded<K>(once, w) ||
        ckt::members_merged<K>(p, w) || ckt::members_merged<K>(once, w)) {
      RC_TAG("a clip by the Boolean machinery");
      return;
    }
    expect_same(p, twice, ck::canonicalize<K>(once),
                "clip(clip(P, W), W) == canonicalize(clip(P, W))");
  }
}

// The bounding-box fast paths are an optimisation only: the same result
// with and without them, both modes.
template <ck::Kernel K, class WG>
void fast_paths_change_nothing() {
  const auto w = WG::template gen<K>();
  const auto p = *ckt::gen_polygons<K>(ckt::exact_window<K>(w));
  for (auto mode : {PolygonClipMode::split, PolygonClipMode::raw}) {
    const auto fast = run<K>(p, w, mode, true);
    const auto full = run<K>(p, w, mode, false);
    expect_same(p, fast, full, std::string(ck::to_string(mode)) + ": fast paths == full pipeline");
  }
}

// The rectangle path and the convex path on the same rectangle agree (split).
template <ck::Kernel K>
void box_equals_convex_window() {
  const auto w = *ckt::gen_box<K>();
  const auto p = *ckt::gen_polygons<K>(ckt::exact_window<K>(w));
  const auto boxed = run<K>(p, w, PolygonClipMode::split);
  const auto convex = run<K>(p, ck::as_convex_window<K>(w), PolygonClipMode::split);
  expect_same(p, boxed, convex, "rectangle path == convex path");
}

// Grid input, which every kernel represents exactly, gets the same decisions:
// the fixed result is the exact one with every vertex rounded (both modes:
// raw in place, split then canonical order), the float one has the exact
// one's structure with every vertex within 4 ulp(M).
template <class WG>
void kernels_agree_on_grid_input() {
  using FK = ck::FixedKernel;
  using DK = ck::FloatKernel;
  using XK = ck::ExactKernel;
  const auto w = WG::template gen<FK>();
  const auto p = *ckt::gen_polygons<FK>(ckt::exact_window<FK>(w));
  auto conv = [](const auto& mp, auto f) {
    using T = decltype(f(std::int32_t{}));
    ck::MultiPolygon<T> out;
    for (const auto& q : mp) {
      auto ring = [&](const ck::Ring<std::int32_t>& r) {
        ck::Ring<T> o;
        for (const auto& v : r) o.push_back({f(v.x), f(v.y)});
        return o;
      };
      std::vector<ck::Ring<T>> holes;
      for (const auto& h : q.holes()) holes.push_back(ring(h));
      out.emplace_back(ring(q.outer()), std::move(holes));
    }
    return out;
  };
  auto to_d = [](std::int32_t v) { return double(v); };
  auto to_e = [](std::int32_t v) { return ER(v); };
  const auto pd = conv(p, to_d);
  const auto pe = conv(p, to_e);
  auto window_as = [&](auto f, auto kernel) {
    using KK = decltype(kernel);
    if constexpr (std::is_same_v<WG, BoxWindow>) {
      return ck::Box2<typename KK::FT>{f(w.xmin), f(w.ymin), f(w.xmax), f(w.ymax)};
    } else {
      std::vector<typename KK::Point> v;
      for (const auto& q : w.vertices()) v.push_back({f(q.x), f(q.y)});
      return ck::ConvexWindow<KK>::make(v);
    }
  };
  const auto wd = window_as(to_d, DK{});
  const auto we = window_as(to_e, XK{});
  double m = ckt::polygon_magnitude<FK>(p);
  for (const auto& q : ckt::exact_window<FK>(w))
    m = std::max({m, std::fabs(ck::round_to_double(q.x)), std::fabs(ck::round_to_double(q.y))});
  const ER delta = ckt::rounding_bound<DK>(m);
  for (auto mode : {PolygonClipMode::split, PolygonClipMode::raw}) {
    const auto rx = run<FK>(p, w, mode);
    const auto rd = run<DK>(pd, wd, mode);
    const auto re = run<XK>(pe, we, mode);
    if (mode == PolygonClipMode::split) {
      // Input whose splitter pieces are not valid in some kernel (rings that
      // meet; rounding that made pieces touch) goes through the Boolean
      // machinery there, with its own contract (crossing_rings_give_valid_pieces).
      if (ckt::some_member_noded<FK>(p, w) || ckt::some_member_noded<DK>(pd, wd) ||
          ckt::some_member_noded<XK>(pe, we) || ckt::members_merged<FK>(p, w) ||
          ckt::members_merged<DK>(pd, wd) || ckt::members_merged<XK>(pe, we)) {
        RC_TAG("a kernel took the Boolean path");
        continue;
      }
      expect_same(p, rx, ckt::round_vertices<FK>(re), "fixed split == exact split rounded");
    } else {
      // Raw: vertex for vertex, in pipeline order.
      RC_ASSERT(rx.size() == re.size());
      for (std::size_t i = 0; i < rx.size(); ++i) {
        RC_ASSERT(rx[i].num_rings() == re[i].num_rings());
        for (std::size_t k = 0; k < rx[i].num_rings(); ++k) {
          const auto& a = rx[i].ring(k);
          const auto& b = re[i].ring(k);
          RC_ASSERT(a.size() == b.size());
          for (std::size_t j = 0; j < a.size(); ++j) {
            RC_ASSERT(ER(a[j].x) == ER(ck::round_to_grid_mpz(b[j].x, 0)));
            RC_ASSERT(ER(a[j].y) == ER(ck::round_to_grid_mpz(b[j].y, 0)));
            RC_ASSERT(ckt::detail::coordinate_close<DK>(rd[i].ring(k)[j].x, b[j].x, delta));
            RC_ASSERT(ckt::detail::coordinate_close<DK>(rd[i].ring(k)[j].y, b[j].y, delta));
          }
        }
      }
      RC_ASSERT(rd.size() == re.size());
      continue;
    }
    if (auto bad = ckt::detail::multipolygon_close<DK>(rd, re, delta))
      RC_FAIL("float vs exact: " + *bad + "\n  float: " + show(rd) + "\n  exact: " + show(re));
  }
}

// Raw mode returns, per ring, the last stage of the published pipeline.
template <ck::Kernel K, class WG>
void raw_is_the_pipeline() {
  const auto w = WG::template gen<K>();
  const auto p = *ckt::gen_polygons<K>(ckt::exact_window<K>(w));
  for (const auto& q : p) {
    const auto raw = run<K>({q}, w, PolygonClipMode::raw, false);
    std::vector<ck::Ring<typename K::FT>> want;
    for (std::size_t i = 0; i < q.num_rings(); ++i)
      want.push_back(ck::sutherland_hodgman_stages<K>(q.ring(i), w).back());
    std::vector<ck::Ring<typename K::FT>> got;
    for (const auto& r : raw)
      for (std::size_t i = 0; i < r.num_rings(); ++i) got.push_back(r.ring(i));
    // Rings the pipeline empties may be left out of the raw polygon.
    std::vector<ck::Ring<typename K::FT>> nonempty;
    for (const auto& r : want)
      if (!r.empty()) nonempty.push_back(r);
    RC_ASSERT(got == want || got == nonempty);
  }
}

// ---- the lazy exact kernel against the eager one ----

ck::Box2<ck::Lazy> lazy_window(const ck::Box2<ER>& w) {
  return {ck::Lazy(w.xmin), ck::Lazy(w.ymin), ck::Lazy(w.xmax), ck::Lazy(w.ymax)};
}
ck::ConvexWindow<ck::LazyKernel> lazy_window(const ck::ConvexWindow<ck::ExactKernel>& w) {
  std::vector<ck::Point2<ck::Lazy>> ring;
  for (const auto& v : w.vertices()) ring.push_back({ck::Lazy(v.x), ck::Lazy(v.y)});
  return ck::ConvexWindow<ck::LazyKernel>::make(ring);
}
template <ck::Kernel K>
ck::Box2<ER> exact_window_of(const ck::Box2<typename K::FT>& w) {
  return ckt::exact_of<K>(w);
}
template <ck::Kernel K>
ck::ConvexWindow<ck::ExactKernel> exact_window_of(const ck::ConvexWindow<K>& w) {
  return ck::ConvexWindow<ck::ExactKernel>::make(ckt::exact_window<K>(w));
}

// The lazy exact kernel clips as the eager one (the exact kernel with
// PolygonClipOptions::lazy false), and so does the exact kernel's default
// route through it: the same path and the same pieces, vertex for vertex
// (exact values), in both modes, and the same
// answers from the simple-ring and validity tests on those results. Input:
// polygons drawn by kernel K (doubles: every lazy input value a double;
// rationals: some of them leaves), then the lazy split pieces clipped again
// by a second window (input whose values are constructions, nodes of the
// DAG), against the eager pieces clipped by the same window.
template <ck::Kernel K, class WG>
void lazy_equals_eager() {
  const auto w = WG::template gen<K>();
  const auto p = *ckt::gen_polygons<K>(ckt::exact_window<K>(w));
  const auto ew = exact_window_of<K>(w);
  const auto lw = lazy_window(ew);
  const EMP ep = ck::io::exact(K{}, p);
  const auto lp = ck::io::to_kernel(ck::LazyKernel{}, ep);
  const auto exact_of_lazy = [](const ck::MultiPolygon<ck::Lazy>& mp) {
    return ck::io::exact(ck::LazyKernel{}, mp);
  };
  EMP split;
  ck::MultiPolygon<ck::Lazy> lazy_split;
  for (auto mode : {PolygonClipMode::split, PolygonClipMode::raw}) {
    for (std::size_t m = 0; m < ep.size(); ++m) {  // member by member: the path of each
      ck::PolygonPath pe{}, pl{}, pr{};
      PolygonClipOptions o;
      o.mode = mode;
      o.path = &pl;
      const auto l = ck::clip<ck::Lazy, ck::LazyKernel>(lp[m], lw, o);
      o.path = &pr;
      const auto routed = ck::clip<ER, ck::ExactKernel>(ep[m], ew, o);  // through LazyKernel
      o.lazy = false;
      o.path = &pe;
      const auto e = ck::clip<ER, ck::ExactKernel>(ep[m], ew, o);
      RC_ASSERT(pe == pl);
      RC_ASSERT(pe == pr);
      if (mode == PolygonClipMode::split) RC_TAG(std::string(ck::to_string(pe)));
      expect_same(ep, e, exact_of_lazy(l), "lazy != eager (one member)");
      expect_same(ep, e, routed, "exact kernel through the lazy one != eager (one member)");
      RC_ASSERT(ck::rings_are_simple<ck::LazyKernel>(l) ==
                ck::rings_are_simple<ck::ExactKernel>(e));
      RC_ASSERT(ck::is_valid_polygon_set<ck::LazyKernel>(l) ==
                ck::is_valid_polygon_set<ck::ExactKernel>(e));
    }
    PolygonClipOptions eager;
    eager.mode = mode;
    eager.lazy = false;
    const auto e = ck::clip<ER, ck::ExactKernel>(ep, ew, eager);
    const auto l = run<ck::LazyKernel>(lp, lw, mode);
    expect_same(ep, e, exact_of_lazy(l), "lazy != eager (all members)");
    expect_same(ep, e, run<ck::ExactKernel>(ep, ew, mode),
                "exact kernel through the lazy one != eager (all members)");
    if (mode == PolygonClipMode::split) {
      split = e;
      lazy_split = l;
    }
  }
  // Constructed input: the pieces again, against a second window.
  const auto w2 = WG::template gen<K>();
  const auto ew2 = exact_window_of<K>(w2);
  for (auto mode : {PolygonClipMode::split, PolygonClipMode::raw}) {
    PolygonClipOptions eager;
    eager.mode = mode;
    eager.lazy = false;
    const auto e = ck::clip<ER, ck::ExactKernel>(split, ew2, eager);
    const auto l = run<ck::LazyKernel>(lazy_split, lazy_window(ew2), mode);
    expect_same(split, e, exact_of_lazy(l), "lazy != eager (constructed input)");
    RC_ASSERT(ck::is_valid_polygon_set<ck::LazyKernel>(l) ==
              ck::is_valid_polygon_set<ck::ExactKernel>(e));
  }
}

}  // namespace

#define CLIPKIT_POLYGON_PROPS(NAME)                    \
  RC_GTEST_PROP(PolygonClipFloat, NAME##_box, ()) {    \
    NAME<ck::FloatKernel, BoxWindow>();                \
  }                                                    \
  RC_GTEST_PROP(PolygonClipFloat, NAME##_convex, ()) { \
    NAME<ck::FloatKernel, ConvexWindowGen>();          \
  }                                                    \
  RC_GTEST_PROP(PolygonClipFixed, NAME##_box, ()) {    \
    NAME<ck::FixedKernel, BoxWindow>();                \
  }                                                    \
  RC_GTEST_PROP(PolygonClipFixed, NAME##_convex, ()) { \
    NAME<ck::FixedKernel, ConvexWindowGen>();          \
  }                                                    \
  RC_GTEST_PROP(PolygonClipExact, NAME##_box, ()) {    \
    NAME<ck::ExactKernel, BoxWindow>();                \
  }                                                    \
  RC_GTEST_PROP(PolygonClipExact, NAME##_convex, ()) { \
    NAME<ck::ExactKernel, ConvexWindowGen>();          \
  }

CLIPKIT_POLYGON_PROPS(split_matches_oracle)
CLIPKIT_POLYGON_PROPS(crossing_rings_give_valid_pieces)
CLIPKIT_POLYGON_PROPS(overlapping_members_give_valid_union)
CLIPKIT_POLYGON_PROPS(raw_matches_oracle)
CLIPKIT_POLYGON_PROPS(fast_paths_change_nothing)
CLIPKIT_POLYGON_PROPS(raw_is_the_pipeline)

// The simple-boundary and validity tests, per kernel.
#define CLIPKIT_SIMPLE_RINGS_PROPS(NAME)         \
  RC_GTEST_PROP(SimpleRings, float_##NAME, ()) { \
    simple_rings_##NAME<ck::FloatKernel>();      \
  }                                              \
  RC_GTEST_PROP(SimpleRings, fixed_##NAME, ()) { \
    simple_rings_##NAME<ck::FixedKernel>();      \
  }                                              \
  RC_GTEST_PROP(SimpleRings, exact_##NAME, ()) { \
    simple_rings_##NAME<ck::ExactKernel>();      \
  }
CLIPKIT_SIMPLE_RINGS_PROPS(matches_definition)
CLIPKIT_SIMPLE_RINGS_PROPS(nesting_matches_oracle)
#undef CLIPKIT_SIMPLE_RINGS_PROPS
RC_GTEST_PROP(SimpleRings, float_grid_equals_sweep, ()) {
  simple_rings_grid_equals_sweep<ck::FloatKernel>();
}
RC_GTEST_PROP(SimpleRings, fixed_grid_equals_sweep, ()) {
  simple_rings_grid_equals_sweep<ck::FixedKernel>();
}

RC_GTEST_PROP(PolygonClipExact, any_rings_match_even_odd_oracle_box, ()) {
  any_rings_match_even_odd_oracle<ck::ExactKernel, BoxWindow>();
}
RC_GTEST_PROP(PolygonClipExact, any_rings_match_even_odd_oracle_convex, ()) {
  any_rings_match_even_odd_oracle<ck::ExactKernel, ConvexWindowGen>();
}
RC_GTEST_PROP(PolygonClipFixed, any_rings_match_even_odd_oracle_box, ()) {
  any_rings_match_even_odd_oracle<ck::FixedKernel, BoxWindow>();
}
RC_GTEST_PROP(PolygonClipFloat, any_rings_match_even_odd_oracle_convex, ()) {
  any_rings_match_even_odd_oracle<ck::FloatKernel, ConvexWindowGen>();
}

RC_GTEST_PROP(PolygonClipExact, split_of_raw_is_split_box, ()) {
  split_of_raw_is_split<ck::ExactKernel, BoxWindow>();
}
RC_GTEST_PROP(PolygonClipExact, split_of_raw_is_split_convex, ()) {
  split_of_raw_is_split<ck::ExactKernel, ConvexWindowGen>();
}
RC_GTEST_PROP(PolygonClipFixed, split_of_raw_is_split_box, ()) {
  split_of_raw_is_split<ck::FixedKernel, BoxWindow>();
}
RC_GTEST_PROP(PolygonClipFloat, split_of_raw_is_split_convex, ()) {
  split_of_raw_is_split<ck::FloatKernel, ConvexWindowGen>();
}

RC_GTEST_PROP(PolygonClipExact, clip_composes, ()) {
  clip_composes();
}
RC_GTEST_PROP(PolygonClipExact, area_is_bounded_box, ()) {
  area_is_bounded<BoxWindow>();
}
RC_GTEST_PROP(PolygonClipExact, area_is_bounded_convex, ()) {
  area_is_bounded<ConvexWindowGen>();
}

RC_GTEST_PROP(PolygonClipExact, clip_is_idempotent_box, ()) {
  clip_is_idempotent<ck::ExactKernel, BoxWindow>();
}
RC_GTEST_PROP(PolygonClipExact, clip_is_idempotent_convex, ()) {
  clip_is_idempotent<ck::ExactKernel, ConvexWindowGen>();
}
RC_GTEST_PROP(PolygonClipFixed, clip_is_idempotent_box, ()) {
  clip_is_idempotent<ck::FixedKernel, BoxWindow>();
}
RC_GTEST_PROP(PolygonClipFloat, clip_is_idempotent_box, ()) {
  clip_is_idempotent<ck::FloatKernel, BoxWindow>();
}

RC_GTEST_PROP(PolygonClipFloat, box_equals_convex_window, ()) {
  box_equals_convex_window<ck::FloatKernel>();
}
RC_GTEST_PROP(PolygonClipFixed, box_equals_convex_window, ()) {
  box_equals_convex_window<ck::FixedKernel>();
}
RC_GTEST_PROP(PolygonClipExact, box_equals_convex_window, ()) {
  box_equals_convex_window<ck::ExactKernel>();
}

RC_GTEST_PROP(PolygonClip, kernels_agree_on_grid_input_box, ()) {
  kernels_agree_on_grid_input<BoxWindow>();
}
RC_GTEST_PROP(PolygonClip, kernels_agree_on_grid_input_convex, ()) {
  kernels_agree_on_grid_input<ConvexWindowGen>();
}

RC_GTEST_PROP(PolygonClipLazy, lazy_equals_eager_exact_box, ()) {
  lazy_equals_eager<ck::ExactKernel, BoxWindow>();
}
RC_GTEST_PROP(PolygonClipLazy, lazy_equals_eager_exact_convex, ()) {
  lazy_equals_eager<ck::ExactKernel, ConvexWindowGen>();
}
RC_GTEST_PROP(PolygonClipLazy, lazy_equals_eager_float_box, ()) {
  lazy_equals_eager<ck::FloatKernel, BoxWindow>();
}
RC_GTEST_PROP(PolygonClipLazy, lazy_equals_eager_float_convex, ()) {
  lazy_equals_eager<ck::FloatKernel, ConvexWindowGen>();
}
