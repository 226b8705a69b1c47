// The Boolean-operations chapter of the demo report (seed section 7.5:
// "shadow generation and hidden-surface removal can require clipping of
// polygons against other polygons", Figure 7.9): a polygon's shadow on the
// ground by intersection and difference; every operation under every fill
// rule on a self-intersecting figure; the three kernels side by side against
// the exact oracle; and the agreement of every kernel with the oracle on
// random polygon sets.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <exception>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "cases.hpp"
#include "cli.hpp"
#include "clipkit/clip/boolean.hpp"
#include "clipkit/core/fill_rule.hpp"
#include "clipkit/core/polygon.hpp"
#include "clipkit/oracle/boolean_oracle.hpp"
#include "clipkit/testing/tess_cases.hpp"
#include "report.hpp"

namespace clipkit::cli {
namespace {

using RP = Point2<Rational>;
using RRing = Ring<Rational>;
using RMP = MultiPolygon<Rational>;

constexpr KernelId kKernels[] = {KernelId::float_kernel, KernelId::fixed_kernel,
                                 KernelId::exact_kernel};
constexpr FillRule kRules[] = {FillRule::even_odd, FillRule::nonzero, FillRule::positive,
                               FillRule::negative};
constexpr BooleanOp kOps[] = {BooleanOp::intersection, BooleanOp::union_, BooleanOp::difference,
                              BooleanOp::xor_};
constexpr std::size_t kMaxExamples = 3;

constexpr const char* kBoolStyle =
    "<style>"
    "svg .bo-ground { fill: #e4e7eb; stroke: #7b8794; stroke-width: 1; fill-rule: evenodd; }"
    "svg .bo-lit { fill: rgba(236, 201, 75, 0.6); stroke: #b7791f; stroke-width: 1.2; "
    "fill-rule: evenodd; stroke-linejoin: round; }"
    "svg .bo-shade { fill: rgba(31, 41, 51, 0.6); stroke: #1f2933; stroke-width: 1.2; "
    "fill-rule: evenodd; stroke-linejoin: round; }"
    "svg .bo-occ { fill: rgba(43, 108, 176, 0.35); stroke: #2b6cb0; stroke-width: 1.6; }"
    "svg .bo-occl { fill: none; stroke: #2b6cb0; stroke-width: 1.6; }"
    "svg .bo-shadow { fill: none; stroke: #c53030; stroke-width: 1.3; stroke-dasharray: 5 3; }"
    "svg .bo-ray { stroke: #d69e2e; stroke-width: 0.9; stroke-dasharray: 2 3; }"
    "svg .bo-light { fill: #ecc94b; stroke: #b7791f; stroke-width: 1.5; }"
    "svg .bo-a { fill: none; stroke: #2b6cb0; stroke-width: 1.1; stroke-dasharray: 4 3; }"
    "svg .bo-b { fill: none; stroke: #2f855a; stroke-width: 1.1; stroke-dasharray: 4 3; }"
    "svg .bo-r { fill: rgba(197, 48, 48, 0.3); stroke: #c53030; stroke-width: 1.4; "
    "fill-rule: evenodd; stroke-linejoin: round; }"
    "svg .bo-ra { fill: rgba(43, 108, 176, 0.25); stroke: #2b6cb0; stroke-width: 1.2; "
    "fill-rule: evenodd; stroke-linejoin: round; }"
    "</style>";

RRing rring(std::initializer_list<std::pair<long, long>> pts) {
  RRing r;
  for (auto [x, y] : pts) r.push_back({Rational(x), Rational(y)});
  return r;
}

RRing box(long x0, long y0, long x1, long y1) {
  return rring({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

RRing reversed(RRing r) {
  std::reverse(r.begin(), r.end());
  return r;
}

// ---- conversions and measures ----

// (Conversions: io/convert.hpp.)

// Every ring of a multipolygon, shells then holes, as written.
std::vector<RRing> rings_of(const RMP& mp) {
  std::vector<RRing> out;
  for (const auto& p : mp)
    for (std::size_t r = 0; r < p.num_rings(); ++r) out.push_back(p.ring(r));
  return out;
}

Rational mp_area(const RMP& mp) {
  Rational twice(0);
  for (const auto& p : mp)
    for (std::size_t r = 0; r < p.num_rings(); ++r)
      twice += twice_signed_area<ExactKernel>(p.ring(r));
  return twice / 2;
}

struct Counts {
  std::size_t polygons = 0, holes = 0, vertices = 0;
};
Counts counts(const RMP& mp) {
  Counts c;
  c.polygons = mp.size();
  for (const auto& p : mp) {
    c.holes += p.holes().size();
    c.vertices += p.num_vertices();
  }
  return c;
}

std::string short_num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string area_text(const Rational& a) {
  const std::string exact = to_string(a);
  return exact.size() <= 14 ? exact : "&asymp; " + short_num(round_to_double(a));
}

// The snapping grid unit of a rounded kernel's general path, in input units
// (clip/boolean.hpp): fixed 2^-F; float 2^(E - 52), 2^E the smallest power of
// two above the largest input magnitude.
template <Kernel K>
Rational grid_unit(const K& k, const std::vector<RRing>& a, const std::vector<RRing>& b) {
  double m = 0;
  for (const auto* rs : {&a, &b})
    for (const auto& r : *rs)
      for (const auto& p : r)
        m = std::max({m, std::fabs(round_to_double(p.x)), std::fabs(round_to_double(p.y))});
  if (m == 0) return Rational(0);
  // K::snap_unit in the kernel's units (input units times 2^grid_bits).
  return rational_from_double(K::snap_unit(std::ldexp(m, k.grid_bits()))) * io::grid_unit(k);
}

// How far snap rounding to a grid of unit u can move the area of op(A, B):
// a point changes sides only if an edge's path sweeps it, and every snapped
// edge stays within its Minkowski sum with the pixel square (side u), of
// area u^2 + u (|dx| + |dy|).
Rational snap_area_bound(const std::vector<RRing>& a, const std::vector<RRing>& b,
                         const Rational& u) {
  Rational bound(0);
  for (const auto* rs : {&a, &b})
    for (const auto& r : *rs)
      for (std::size_t i = 0; i < r.size(); ++i) {
        const RP& p = r[i];
        const RP& q = r[(i + 1) % r.size()];
        bound += u * u + u * (abs(q.x - p.x) + abs(q.y - p.y));
      }
  return bound;
}

// Nesting arrays sized and in range (clip/boolean.hpp, NESTING).
template <class T>
std::string nesting_defect(const BooleanResult<T>& r) {
  const std::size_t n = r.polygons.size();
  if (r.parent.size() != n || r.parent_hole.size() != n) return "parent arrays mis-sized";
  for (std::size_t i = 0; i < n; ++i) {
    const auto p = r.parent[i], h = r.parent_hole[i];
    if (p == -1 && h == -1) continue;
    if (p < 0 || static_cast<std::size_t>(p) >= n || static_cast<std::size_t>(p) == i || h < 0 ||
        static_cast<std::size_t>(h) >= r.polygons[static_cast<std::size_t>(p)].holes().size())
      return "polygon " + std::to_string(i) + " has a bad parent (" + std::to_string(p) + ", " +
             std::to_string(h) + ")";
  }
  return "";
}

std::string rings_wkt(const std::vector<RRing>& rings) {
  std::string s;
  for (const auto& r : rings) {
    if (r.empty()) continue;
    s += s.empty() ? "((" : ", ((";
    for (std::size_t i = 0; i <= r.size(); ++i)
      s += (i ? ", " : "") + to_string(r[i % r.size()].x) + " " + to_string(r[i % r.size()].y);
    s += "))";
  }
  return s.empty() ? "MULTIPOLYGON EMPTY" : "MULTIPOLYGON(" + s + ")";
}

std::string op_name(BooleanOp op) {
  return std::string(to_string(op));
}
std::string rule_name(FillRule f) {
  return std::string(to_string(f));
}
// The CLI spelling of a rule.
std::string rule_flag(FillRule f) {
  return f == FillRule::even_odd ? "evenodd" : rule_name(f);
}

std::string repro(BooleanOp op, const std::vector<RRing>& a, const std::vector<RRing>& b,
                  FillRule fa, FillRule fb, KernelId k, int F) {
  std::string s = "clipkit boolean --op " + op_name(op) + " --fill " + rule_flag(fa);
  if (fb != fa) s += " --clip-fill " + rule_flag(fb);
  s += " " + with_kernel(k, F, [](const auto& kv) { return io::kernel_flags(kv); });
  return s + " --stats '" + rings_wkt(a) + "' '" + rings_wkt(b) + "'";
}

// ---- running one case in one kernel ----

struct Outcome {
  RMP result;  // in input units, exact
  BooleanPath path = BooleanPath::simple;
  std::string nesting;            // defect, or empty
  std::vector<RRing> a_in, b_in;  // the kernel's input (after conversion), exact
};

template <Kernel K>
Outcome run_kernel(const K& k, BooleanOp op, const std::vector<RRing>& a,
                   const std::vector<RRing>& b, FillRule fa, FillRule fb) {
  using FT = typename K::FT;
  const auto ka = io::to_kernel(k, a);
  const auto kb = io::to_kernel(k, b);
  BooleanOptions o;
  o.fill = fa;
  o.clip_fill = fb;
  const auto r = boolean_op<K>(op, std::span<const Ring<FT>>(ka), std::span<const Ring<FT>>(kb), o);
  return {io::exact(k, r.polygons), r.path, nesting_defect(r), io::exact(k, ka), io::exact(k, kb)};
}

Outcome run_exact(BooleanOp op, const std::vector<RRing>& a, const std::vector<RRing>& b,
                  FillRule fa, FillRule fb) {
  return run_kernel(ExactKernel{}, op, a, b, fa, fb);
}

// The verdict on one kernel's outcome: empty when it holds. Exact kernel, or
// a path without crossings: equal to the oracle vertex for vertex. Rounded
// kernels' general path: OGC-valid and canonical, area within the snap bound.
// The oracle's answer for one input (as a kernel received it), with its
// area and validity; kernels whose conversion left the input unchanged share it.
struct Reference {
  std::vector<RRing> a, b;
  RMP mp;
  Rational area;
  std::string invalidity;
};

const Reference& reference(std::deque<Reference>& cache, BooleanOp op, const std::vector<RRing>& a,
                           const std::vector<RRing>& b, FillRule fa, FillRule fb) {
  for (const auto& r : cache)
    if (r.a == a && r.b == b) return r;
  Reference r{a, b, oracle::reference_boolean(op, a, b, fa, fb), Rational(0), ""};
  r.area = mp_area(r.mp);
  r.invalidity = oracle::ogc_invalidity(r.mp);
  cache.push_back(std::move(r));
  return cache.back();
}

struct Verdict {
  bool snapped = false;
  std::string defect;
};

Verdict judge(const Outcome& out, KernelId k, const Reference& reference, int F) {
  const RMP& ref = reference.mp;
  const Rational& ref_area = reference.area;
  const std::string& ref_invalidity = reference.invalidity;
  const std::vector<RRing>& a = reference.a;
  const std::vector<RRing>& b = reference.b;
  Verdict v;
  v.snapped = k != KernelId::exact_kernel && out.path == BooleanPath::general;
  if (!out.nesting.empty()) {
    v.defect = out.nesting;
    return v;
  }
  if (!v.snapped) {
    if (out.result != ref)
      v.defect = "differs from the oracle (" + std::to_string(out.result.size()) + " vs " +
                 std::to_string(ref.size()) + " polygons, area " + to_string(mp_area(out.result)) +
                 " vs " + to_string(ref_area) + ")";
    else if (!ref_invalidity.empty())
      v.defect = "invalid: " + ref_invalidity;
    return v;
  }
  if (canonicalize<ExactKernel>(out.result) != out.result) {
    v.defect = "not canonical";
    return v;
  }
  if (const std::string bad = oracle::ogc_invalidity(out.result); !bad.empty()) {
    v.defect = "invalid: " + bad;
    return v;
  }
  const Rational u = with_kernel(k, F, [&](const auto& kv) { return grid_unit(kv, a, b); });
  const Rational bound = snap_area_bound(a, b, u);
  const Rational diff = abs(mp_area(out.result) - ref_area);
  if (diff > bound) {
    v.defect = "area " + to_string(mp_area(out.result)) + " differs from the oracle's " +
               to_string(ref_area) + " by more than the snap bound " + to_string(bound);
    return v;
  }
  std::vector<RRing> input = a;
  input.insert(input.end(), b.begin(), b.end());
  if (auto why = testing::vertex_off_arrangement(out.result, input, u / 2)) v.defect = *why;
  return v;
}

void record(AgreementRow& row, const std::string& defect, const std::string& rep) {
  ++row.checked;
  if (defect.empty()) return;
  ++row.status_mismatches;
  if (row.examples.size() < kMaxExamples) row.examples.push_back(defect + ": " + rep);
}

// ---- drawing ----

std::string coord(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// Polygons with holes as one even-odd path each.
void draw_mp(Svg& svg, const RMP& mp, std::string_view cls) {
  for (const auto& p : mp) {
    std::string d;
    for (std::size_t r = 0; r < p.num_rings(); ++r) {
      const auto& ring = p.ring(r);
      for (std::size_t i = 0; i < ring.size(); ++i) {
        d += i == 0 ? (d.empty() ? "M" : " M") : " L";
        d += coord(svg.sx(round_to_double(ring[i].x))) + " " +
             coord(svg.sy(round_to_double(ring[i].y)));
      }
      d += " Z";
    }
    svg.raw("<path class=\"" + std::string(cls) + "\" d=\"" + d + "\"/>");
  }
}

void draw_rings(Svg& svg, const std::vector<RRing>& rings, std::string_view cls) {
  for (const auto& r : rings) {
    std::vector<Svg::Pt> p;
    for (const auto& q : r) p.push_back({round_to_double(q.x), round_to_double(q.y)});
    svg.polygon(p, cls);
  }
}

std::string counts_text(const RMP& mp) {
  const Counts c = counts(mp);
  return std::to_string(c.polygons) + " polygon" + (c.polygons == 1 ? "" : "s") + ", " +
         std::to_string(c.holes) + " hole" + (c.holes == 1 ? "" : "s") + ", area " +
         area_text(mp_area(mp));
}

// ---- the figures' inputs ----

// The shadow scene (Figure 7.9): a point light at height 12 above (4, 14); a
// concave awning at height 4; the ground (z = 0): a terrace with a pond and a
// slanted path. A point (x, y, 4) casts its shadow at L + 3/2 ((x, y) - L).
struct Scene {
  RP light{Rational(4), Rational(14)};
  RRing occluder = rring({{6, 8}, {12, 8}, {12, 10}, {9, 10}, {9, 13}, {6, 13}});
  std::vector<RRing> ground = {rring({{1, 1}, {14, 1}, {14, 10}, {8, 10}, {8, 15}, {1, 15}}),
                               reversed(box(3, 3, 9, 6)),
                               rring({{13, 0}, {17, 0}, {22, 12}, {18, 12}})};
  RRing shadow() const {
    RRing s;
    const Rational k = Rational(3) / 2;
    for (const auto& p : occluder)
      s.push_back({light.x + k * (p.x - light.x), light.y + k * (p.y - light.y)});
    return s;
  }
};

// The self-intersecting subject: a pentagram (winding +1 in its tips, +2 in
// its centre) and a clockwise rectangle across its right arm (winding -1,
// 0, +1 where it adds to outside, tip and centre); the clip: a square.
std::vector<RRing> star_subject() {
  RRing star = rring({{10, 19}, {16, 1}, {1, 12}, {19, 12}, {4, 1}});
  if (ring_area_sign<ExactKernel>(star) < 0) star = reversed(star);
  return {star, reversed(box(13, 5, 22, 9))};
}
std::vector<RRing> star_clip() {
  return {box(3, 3, 12, 15)};
}

// ---- sections ----

void shadow_section(Report& r, const std::string& num) {
  std::string& h = r.html();
  h += "<h3 id=\"bool-shadow\">" + num + " The shadow of a polygon (Figure 7.9)</h3>\n";
  h += "<p>The seed: <i>&ldquo;shadow generation and hidden-surface removal can require "
       "clipping of polygons against other polygons. For example, Figure 7.9 shows the shadow "
       "of a polygon that we create by clipping a polygon that is closer to the light source "
       "against polygons that are farther away.&rdquo;</i> Here, seen from above: a point light "
       "(yellow) 12 units above (4, 14), a concave awning (blue) at height 4, and on the ground "
       "a terrace with a pond (a clockwise hole) and a slanted path that overlaps it. "
       "Projecting the awning's corners from the light onto the ground (a point at height 4 "
       "lands at L + 3/2 (p &minus; L), dotted rays) gives the shadow polygon (dashed red). "
       "Clipping the shadow against the farther polygons is an <b>intersection</b>: ground "
       "&cap; shadow is the shadowed ground; the <b>difference</b> ground &minus; shadow is "
       "the lit ground. Both operands are polygon sets under the non-zero rule, so the "
       "overlapping terrace and path form one ground and the pond stays a hole. Seen from the "
       "light's side the awning itself hides part of both: subtracting it once more "
       "(&minus; awning) leaves what a viewer above sees.</p>\n";
  const Scene sc;
  const RRing shadow = sc.shadow();
  const std::vector<RRing> sh{shadow}, occ{sc.occluder};
  const FillRule nz = FillRule::nonzero;
  const Outcome shaded = run_exact(BooleanOp::intersection, sc.ground, sh, nz, nz);
  const Outcome lit = run_exact(BooleanOp::difference, sc.ground, sh, nz, nz);
  const Outcome shaded_seen =
      run_exact(BooleanOp::difference, rings_of(shaded.result), occ, nz, nz);
  const Outcome lit_seen = run_exact(BooleanOp::difference, rings_of(lit.result), occ, nz, nz);
  const Outcome ground = run_exact(BooleanOp::union_, sc.ground, {}, nz, nz);

  h += "<div class=\"grid grid2\">";
  {
    Svg svg(0, -0.5, 22.5, 16, 500);
    svg.raw(kBoolStyle);
    draw_mp(svg, ground.result, "bo-ground");
    draw_rings(svg, sh, "bo-shadow");
    const Svg::Pt l{round_to_double(sc.light.x), round_to_double(sc.light.y)};
    for (std::size_t i = 0; i < shadow.size(); ++i)
      svg.line(l, {round_to_double(shadow[i].x), round_to_double(shadow[i].y)}, "bo-ray");
    draw_rings(svg, occ, "bo-occ");
    svg.dot(l, 6, "bo-light");
    svg.text(l, "light", "lbl", 9, 4);
    h += figure(svg.str("shadow scene"),
                "the scene: ground (grey; the pond a hole), the awning (blue), its shadow "
                "(dashed), rays from the light");
  }
  {
    Svg svg(0, -0.5, 22.5, 16, 500);
    draw_mp(svg, lit.result, "bo-lit");
    draw_mp(svg, shaded.result, "bo-shade");
    draw_rings(svg, occ, "bo-occl");
    h += figure(svg.str("shadow result"),
                "ground &cap; shadow (dark): " + counts_text(shaded.result) +
                    "; ground &minus; shadow (yellow): " + counts_text(lit.result));
  }
  h += "</div>\n";
  h += "<p>Seen from above, (ground &cap; shadow) &minus; awning: " +
       counts_text(shaded_seen.result) +
       "; (ground &minus; shadow) &minus; awning: " + counts_text(lit_seen.result) +
       ". The shadowed and lit parts partition the ground: " +
       "their areas add up to the ground's, " + to_string(mp_area(ground.result)) + " = " +
       to_string(mp_area(shaded.result)) + " + " + to_string(mp_area(lit.result)) + " (" +
       (mp_area(shaded.result) + mp_area(lit.result) == mp_area(ground.result) ? "exactly"
                                                                               : "NOT equal") +
       ", exact kernel). Edges cross at rational points such as the shadow's corner (11.5, 8), so "
       "this is the <b>" +
       std::string(to_string(shaded.path)) + "</b> path.</p>\n";
  h += "<p class=\"note\">Reproduce: <code>clipkit boolean --op intersection --fill nonzero "
       "--kernel exact '" +
       rings_wkt(sc.ground) + "' '" + rings_wkt(sh) + "'</code></p>\n";
}

void rules_section(Report& r, const std::string& num) {
  std::string& h = r.html();
  h += "<h3 id=\"bool-rules\">" + num + " Every operation under every fill rule</h3>\n";
  h += "<p>The subject A (blue, dashed) is one pentagram ring, counter-clockwise, and one "
       "clockwise rectangle across its right arm: the winding number is 1 in the star's tips, "
       "2 in its centre, &minus;1 in the rectangle outside the star, 0 where the rectangle "
       "covers a tip and 1 where it covers the centre. The fill rule (<code>--fill</code>) "
       "picks A's region from those numbers: even-odd the odd ones, non-zero all but 0, "
       "positive &gt; 0, negative &lt; 0. The clip B (green, dashed) is a square under "
       "even-odd (<code>--clip-fill evenodd</code>). First column: A's region; then each "
       "operation (red).</p>\n";
  const auto a = star_subject();
  const auto b = star_clip();
  h += "<div class=\"grid\" style=\"grid-template-columns: 28px repeat(5, 1fr); align-items: "
       "center\">";
  h += "<div></div><div class=\"colhead\">region of A</div>";
  for (const BooleanOp op : kOps) h += "<div class=\"colhead\">" + op_name(op) + "</div>";
  std::string table =
      "<table>\n<tr><th>fill (A)</th><th>operation</th><th>path</th><th>polygons</th>"
      "<th>holes</th><th>vertices</th><th>area</th></tr>\n";
  for (const FillRule f : kRules) {
    h += "<div class=\"rowlabel\">" + rule_name(f) + "</div>";
    const Outcome region = run_exact(BooleanOp::union_, a, {}, f, FillRule::even_odd);
    {
      Svg svg(0, 0, 23, 20, 200);
      draw_mp(svg, region.result, "bo-ra");
      draw_rings(svg, a, "bo-a");
      h += figure(svg.str("region " + rule_name(f)), counts_text(region.result));
    }
    for (const BooleanOp op : kOps) {
      const Outcome o = run_exact(op, a, b, f, FillRule::even_odd);
      Svg svg(0, 0, 23, 20, 200);
      draw_mp(svg, o.result, "bo-r");
      draw_rings(svg, a, "bo-a");
      draw_rings(svg, b, "bo-b");
      h += figure(svg.str(op_name(op) + " " + rule_name(f)), counts_text(o.result));
      const Counts c = counts(o.result);
      table += "<tr><td>" + rule_name(f) + "</td><td>" + op_name(op) + "</td><td class=\"mono\">" +
               std::string(to_string(o.path)) + "</td><td class=\"num\">" +
               std::to_string(c.polygons) + "</td><td class=\"num\">" + std::to_string(c.holes) +
               "</td><td class=\"num\">" + std::to_string(c.vertices) +
               "</td><td class=\"num mono\">" + to_string(mp_area(o.result)) + "</td></tr>\n";
    }
  }
  h += "</div>\n";
  h += table + "</table>\n";
  h += "<p class=\"note\">Reproduce a row: <code>clipkit boolean --op xor --fill positive "
       "--clip-fill evenodd --kernel exact --stats '" +
       rings_wkt(a) + "' '" + rings_wkt(b) + "'</code></p>\n";
}

struct KernelCase {
  std::string name;
  BooleanOp op;
  std::vector<RRing> a, b;
  FillRule fa, fb;
};

std::vector<AgreementRow> kernel_section(Report& r, const DemoOptions& opt,
                                         const std::string& num) {
  const int F = opt.frac_bits;
  std::string& h = r.html();
  h += "<h3 id=\"bool-kernels\">" + num + " Every kernel against the oracle</h3>\n";
  h += "<p>The same cases in each kernel (fixed: F = " + std::to_string(F) +
       "). The reference is <code>clipkit::oracle::reference_boolean</code>: a CGAL "
       "arrangement of every edge of both operands with exact intersections, two winding "
       "numbers per face propagated from the unbounded face, the kept faces merged and their "
       "boundaries traced &mdash; nothing shared with clipkit's sweep. Validity is judged by "
       "<code>clipkit::oracle::ogc_invalidity</code> (simple rings, holes inside their shells, "
       "no crossing or shared edges, connected interiors). On a path without crossings "
       "(simple, touching) nothing is rounded and every kernel must return the oracle's "
       "polygons vertex for vertex. Where edges cross, the exact kernel still must, while the "
       "fixed and float kernels snap round: their output must be valid and canonical, and its "
       "area within the snap bound &sum; (u&sup2; + u(|dx| + |dy|)) over the input edges (u the "
       "grid unit) of the oracle's.</p>\n";
  const Scene sc;
  const std::vector<RRing> sh{sc.shadow()};
  const FillRule eo = FillRule::even_odd, nz = FillRule::nonzero;
  const std::vector<KernelCase> cases = {
      {"squares", BooleanOp::intersection, {box(0, 0, 2, 2)}, {box(1, 1, 3, 3)}, eo, eo},
      {"squares", BooleanOp::xor_, {box(0, 0, 2, 2)}, {box(1, 1, 3, 3)}, eo, eo},
      {"shared edge", BooleanOp::union_, {box(0, 0, 4, 4)}, {box(4, 1, 6, 3)}, eo, eo},
      {"hole covered",
       BooleanOp::xor_,
       {box(0, 0, 10, 10), box(3, 3, 7, 7)},
       {box(2, 2, 8, 8)},
       eo,
       eo},
      {"shadow: shadowed", BooleanOp::intersection, sc.ground, sh, nz, nz},
      {"shadow: lit", BooleanOp::difference, sc.ground, sh, nz, nz},
      {"star", BooleanOp::union_, star_subject(), star_clip(), nz, eo},
      {"star", BooleanOp::xor_, star_subject(), star_clip(), FillRule::positive, eo},
      {"star", BooleanOp::difference, star_subject(), star_clip(), FillRule::negative, eo},
  };
  std::vector<AgreementRow> rows;
  for (const KernelId k : kKernels) {
    AgreementRow row;
    row.check = "boolean / textbook cases";
    row.kernel = kernel_label(k, F);
    row.algorithm = "boolean_op";
    rows.push_back(row);
  }
  h += "<table>\n<tr><th>case</th><th>operation</th><th>fill</th><th>kernel</th><th>path</th>"
       "<th>polygons</th><th>holes</th><th>vertices</th><th>area</th><th>against the "
       "oracle</th><th>valid</th></tr>\n";
  for (const auto& c : cases) {
    std::deque<Reference> cache;
    for (std::size_t ki = 0; ki < std::size(kKernels); ++ki) {
      const KernelId k = kKernels[ki];
      Outcome o;
      Verdict v;
      const Reference* refp = nullptr;
      try {
        o = with_kernel(k, F,
                        [&](const auto& kv) { return run_kernel(kv, c.op, c.a, c.b, c.fa, c.fb); });
        refp = &reference(cache, c.op, o.a_in, o.b_in, c.fa, c.fb);
        v = judge(o, k, *refp, F);
      } catch (const std::exception& e) {
        v.defect = std::string("threw: ") + e.what();
      }
      const RMP& ref = refp ? refp->mp : o.result;
      const Rational ref_area = refp ? refp->area : Rational(0);
      const std::string ref_bad = refp ? refp->invalidity : std::string();
      record(rows[ki], v.defect, repro(c.op, c.a, c.b, c.fa, c.fb, k, F));
      const Counts n = counts(o.result);
      const bool equal = o.result == ref;
      std::string against;
      if (!v.defect.empty()) {
        against = "NO: " + html_escape(v.defect);
      } else if (equal) {
        against = "equal";
      } else {
        const Rational d = abs(mp_area(o.result) - ref_area);
        against = "snapped: area differs by " + short_num(round_to_double(d));
      }
      const std::string bad = equal ? ref_bad : oracle::ogc_invalidity(o.result);
      const std::string fill =
          rule_name(c.fa) + (c.fb != c.fa ? " / " + rule_name(c.fb) : std::string());
      h += "<tr><td>" + c.name + "</td><td>" + op_name(c.op) + "</td><td>" + fill + "</td><td>" +
           html_escape(kernel_label(k, F)) + "</td><td class=\"mono\">" +
           std::string(to_string(o.path)) + "</td><td class=\"num\">" + std::to_string(n.polygons) +
           "</td><td class=\"num\">" + std::to_string(n.holes) + "</td><td class=\"num\">" +
           std::to_string(n.vertices) + "</td><td class=\"num mono\">" +
           area_text(mp_area(o.result)) + "</td><td class=\"" + (v.defect.empty() ? "ok" : "bad") +
           "\">" + against + "</td><td class=\"" +
           (bad.empty() ? "ok\">yes" : "bad\">" + html_escape(bad)) + "</td></tr>\n";
    }
  }
  h += "</table>\n";
  return rows;
}

// ---- random cases ----

struct RandomCase {
  std::vector<RRing> a, b;
  FillRule fa = FillRule::even_odd, fb = FillRule::even_odd;
  BooleanOp op = BooleanOp::intersection;
};

// One ring: a box on the grid, random points (mostly self-intersecting),
// points on a few shared lines (collinear runs and overlapping edges), or
// points on the half grid; sometimes reversed, sometimes with a repeated
// vertex.
RRing random_ring(CaseRng& rng) {
  RRing r;
  const long kind = rng.uniform(0, 9);
  const long g = 8;
  if (kind < 3) {
    const long x0 = rng.uniform(0, g - 1), y0 = rng.uniform(0, g - 1);
    r = box(x0, y0, rng.uniform(x0 + 1, g), rng.uniform(y0 + 1, g));
  } else if (kind < 7) {
    const long n = rng.uniform(3, 7);
    for (long i = 0; i < n; ++i)
      r.push_back({Rational(rng.uniform(0, g)), Rational(rng.uniform(0, g))});
  } else if (kind < 9) {
    const long n = rng.uniform(3, 6);
    for (long i = 0; i < n; ++i) {
      const long t = rng.uniform(0, g);
      switch (rng.uniform(0, 2)) {
        case 0:
          r.push_back({Rational(t), Rational(2)});
          break;
        case 1:
          r.push_back({Rational(4), Rational(t)});
          break;
        default:
          r.push_back({Rational(t), Rational(t)});
      }
    }
  } else {
    const long n = rng.uniform(3, 6);
    for (long i = 0; i < n; ++i)
      r.push_back({Rational(rng.uniform(0, 2 * g)) / 2, Rational(rng.uniform(0, 2 * g)) / 2});
  }
  if (rng.percent(30)) std::reverse(r.begin(), r.end());
  if (rng.percent(10)) {
    const auto i = static_cast<std::size_t>(rng.uniform(0, static_cast<long>(r.size()) - 1));
    r.insert(r.begin() + static_cast<std::ptrdiff_t>(i), r[i]);
  }
  return r;
}

RandomCase random_case(CaseRng& rng, long i) {
  RandomCase c;
  const long na = rng.uniform(1, 3), nb = rng.uniform(1, 3);
  for (long k = 0; k < na; ++k) c.a.push_back(random_ring(rng));
  for (long k = 0; k < nb; ++k) c.b.push_back(random_ring(rng));
  c.fa = kRules[rng.uniform(0, 3)];
  c.fb = rng.percent(50) ? c.fa : kRules[rng.uniform(0, 3)];
  c.op = kOps[i % 4];
  return c;
}

std::vector<AgreementRow> random_agreement(const DemoOptions& opt, long n) {
  const int F = opt.frac_bits;
  struct Rows {
    AgreementRow exact, snapped;
  };
  std::vector<Rows> rows(std::size(kKernels));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    rows[k].exact.check = "boolean / exact oracle";
    rows[k].exact.kernel = kernel_label(kKernels[k], F);
    rows[k].exact.algorithm = "sweep (no rounding)";
    rows[k].snapped.check = "boolean / snapped, valid";
    rows[k].snapped.kernel = rows[k].exact.kernel;
    rows[k].snapped.algorithm = "snap rounding + sweep";
  }
  CaseRng rng(opt.seed * 7919 + 4);
  for (long i = 0; i < n; ++i) {
    const RandomCase c = random_case(rng, i);
    std::deque<Reference> cache;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const KernelId kid = kKernels[k];
      Outcome o;
      try {
        o = with_kernel(kid, F,
                        [&](const auto& kv) { return run_kernel(kv, c.op, c.a, c.b, c.fa, c.fb); });
      } catch (const InvalidInput&) {  // outside the kernel's range at this --frac-bits
        ++rows[k].exact.skipped;
        continue;
      } catch (const std::exception& e) {  // an internal error: a failure, with its reproducer
        record(rows[k].exact, std::string("threw: ") + e.what(),
               repro(c.op, c.a, c.b, c.fa, c.fb, kid, F));
        continue;
      }
      const Verdict v = judge(o, kid, reference(cache, c.op, o.a_in, o.b_in, c.fa, c.fb), F);
      record(v.snapped ? rows[k].snapped : rows[k].exact, v.defect,
             repro(c.op, c.a, c.b, c.fa, c.fb, kid, F));
    }
  }
  std::vector<AgreementRow> out;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    out.push_back(std::move(rows[k].exact));
    if (kKernels[k] != KernelId::exact_kernel) out.push_back(std::move(rows[k].snapped));
  }
  return out;
}

void agreement_section(Report& r, const DemoOptions& opt, const std::string& num,
                       std::vector<AgreementRow> rows) {
  const long n = std::min(opt.cases, 300L);
  std::vector<AgreementRow> random = random_agreement(opt, n);
  rows.insert(rows.end(), random.begin(), random.end());
  std::string& h = r.html();
  h += "<h3 id=\"bool-agreement\">" + num + " Agreement with the exact oracle</h3>\n";
  h += "<p>" + std::to_string(n) + " random cases (min(N, 300), seed " + std::to_string(opt.seed) +
       "), the operations in turn: each operand one to three rings on the grid 0..8 &mdash; "
       "boxes, random vertices (mostly self-intersecting), vertices on a few shared lines "
       "(collinear runs, overlapping and shared edges), vertices on the half grid &mdash; "
       "sometimes reversed or with a repeated vertex, each operand under a random fill rule "
       "(even-odd, non-zero, positive, negative). Each kernel is judged on its own input: the "
       "oracle runs on the coordinates the kernel received (at F = 8 the half grid is exact in "
       "every kernel; at F = 0 the fixed kernel rounds it). <b>exact oracle</b>: the exact "
       "kernel, and the rounded kernels whenever no edges cross, must return "
       "<code>clipkit::oracle::reference_boolean</code>'s polygons vertex for vertex (and the "
       "oracle's result must pass <code>ogc_invalidity</code>); <b>snapped, valid</b>: the "
       "rounded kernels' general path must be canonical, OGC-valid by "
       "<code>ogc_invalidity</code>, within the snap bound of the oracle's area, and every "
       "vertex within half a grid unit of an input vertex or an exact crossing of two input "
       "edges (<code>testing::vertex_off_arrangement</code>). Every "
       "kernel's nesting arrays (<code>parent</code>, <code>parent_hole</code>) must be in "
       "range. Here \"status mismatches\" counts the outputs that failed.</p>\n";
  append_agreement_table(r, rows);
  for (auto& row : rows) r.add_agreement(std::move(row));
}

}  // namespace

void chapter_boolean(Report& r, const DemoOptions& opt) {
  r.begin_chapter("boolean", "Boolean operations: polygons against polygons");
  r.html() +=
      "<p>Intersection, union, difference and symmetric difference (xor) of two polygon sets, "
      "each any set of rings under its own fill rule (<code>clip/boolean.hpp</code>; "
      "<code>clipkit boolean --op OP A B</code> writes op(A, B) as one canonical "
      "MULTIPOLYGON). The output is valid in the OGC sense: simple rings, holes inside their "
      "shells, polygon interiors disjoint and connected, shells counter-clockwise and holes "
      "clockwise, no parts of zero area.</p>\n";
  const std::string n = std::to_string(r.chapter_number());
  shadow_section(r, n + ".1");
  rules_section(r, n + ".2");
  std::vector<AgreementRow> rows = kernel_section(r, opt, n + ".3");
  agreement_section(r, opt, n + ".4", std::move(rows));
  r.end_chapter();
}

}  // namespace clipkit::cli
