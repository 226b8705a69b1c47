// The tessellation chapter of the demo report (seed section 7.5, Figure 7.12:
// "divide (tessellate) a given polygon into a set of convex polygons"): the
// seed's concave polygon as triangles, Delaunay triangles and convex pieces;
// a polygon with holes, one touching the shell; a self-intersecting star
// under even-odd and non-zero with its Steiner points, exact and snap
// rounded; a per-kernel table of paths, counts and exact areas; and the
// agreement of every kernel with an exact checker on random polygon sets.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cases.hpp"
#include "cli.hpp"
#include "clipkit/core/fill_rule.hpp"
#include "clipkit/core/polygon.hpp"
#include "clipkit/oracle/polygon_oracle.hpp"
#include "clipkit/oracle/tess_oracle.hpp"
#include "clipkit/oracle/triangulation_check.hpp"
#include "clipkit/tess/triangulate.hpp"
#include "clipkit/testing/raster_cases.hpp"
#include "clipkit/testing/seed_cases.hpp"
#include "report.hpp"

namespace clipkit::cli {
namespace {

using RP = Point2<Rational>;
using RRing = Ring<Rational>;

constexpr KernelId kKernels[] = {KernelId::float_kernel, KernelId::fixed_kernel,
                                 KernelId::exact_kernel};
constexpr std::size_t kMaxExamples = 3;

// Triangles and pieces; Steiner points and the snapping grid.
constexpr const char* kTessStyle =
    "<style>"
    "svg .tess-t0 { fill: rgba(43, 108, 176, 0.16); stroke: #2b6cb0; stroke-width: 1; "
    "stroke-linejoin: round; }"
    "svg .tess-t1 { fill: rgba(47, 133, 90, 0.16); stroke: #2b6cb0; stroke-width: 1; "
    "stroke-linejoin: round; }"
    "svg .tess-t2 { fill: rgba(214, 158, 46, 0.2); stroke: #2b6cb0; stroke-width: 1; "
    "stroke-linejoin: round; }"
    "svg .tess-t3 { fill: rgba(107, 70, 193, 0.16); stroke: #2b6cb0; stroke-width: 1; "
    "stroke-linejoin: round; }"
    "svg .tess-v { fill: #3e4c59; }"
    "svg .tess-s { fill: #c53030; stroke: #fff; stroke-width: 1; }"
    "svg .tess-g { fill: #bcccdc; }"
    "</style>";

RRing rring(std::initializer_list<std::pair<long, long>> pts) {
  RRing r;
  for (auto [x, y] : pts) r.push_back({Rational(x), Rational(y)});
  return r;
}

// ---- the figures' inputs ----

// The seed's Figure 7.10: a comb (as in the polygon-clipping chapter).
std::vector<RRing> seed_comb() {
  return {clipkit::testing::seed_concave_comb()};
}

// A house-shaped shell with three clockwise holes; the triangular one
// touches the shell's bottom edge with its vertex (7, 0).
std::vector<RRing> holes_case() {
  return {rring({{0, 0}, {14, 0}, {14, 10}, {7, 13}, {0, 10}}), rring({{7, 0}, {5, 4}, {9, 4}}),
          rring({{3, 6}, {3, 9}, {6, 9}, {6, 6}}), rring({{9, 6}, {9, 9}, {12, 9}, {12, 6}})};
}

// A pentagram: one ring through every second vertex of a pentagon.
std::vector<RRing> star_case() {
  return {rring({{10, 19}, {16, 1}, {1, 12}, {19, 12}, {4, 1}})};
}

// ---- conversions and exact measures ----

// (Conversions: io/convert.hpp.)
template <Kernel K>
std::vector<Ring<typename K::FT>> to_kernel(const std::vector<RRing>& rings, int F) {
  return io::to_kernel(K::with_grid(F), rings);
}
template <Kernel K>
std::vector<RP> exact_points(const std::vector<Point2<typename K::FT>>& pts, int F) {
  return io::exact(K::with_grid(F), pts);
}
template <Kernel K>
std::vector<RRing> exact_rings(const std::vector<Ring<typename K::FT>>& rings, int F) {
  return io::exact(K::with_grid(F), rings);
}

int orient(const RP& a, const RP& b, const RP& c) {
  return orient<ExactKernel>(a, b, c);
}

std::string text(const RP& p) {
  return "(" + to_string(p.x) + " " + to_string(p.y) + ")";
}

Rational twice_area(const RP& a, const RP& b, const RP& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

Rational triangles_area(const std::vector<RP>& v, const std::vector<tess::Triangle>& tris) {
  Rational twice(0);
  for (const auto& t : tris) twice += twice_area(v[t[0]], v[t[1]], v[t[2]]);
  return twice / 2;
}

// The exact area of the region under `rule`, from the CGAL oracle (even-odd
// and non-zero; nullopt for the others).
std::optional<Rational> region_area(const std::vector<RRing>& rings, FillRule rule) {
  if (rule != FillRule::even_odd && rule != FillRule::nonzero) return std::nullopt;
  std::vector<RRing> nonempty;
  for (const auto& r : rings)
    if (r.size() >= 3) nonempty.push_back(r);
  if (nonempty.empty()) return Rational(0);
  const oracle::RegionAreas a = oracle::region_areas(nonempty);
  return rule == FillRule::even_odd ? a.even_odd : a.nonzero;
}

// The snapping grid unit of a rounded kernel's general path, in input units
// (tess/triangulate.hpp): fixed 2^-F; float 2^(E - 52), 2^E the smallest power
// of two above the largest input magnitude.
template <Kernel K>
Rational grid_unit(const std::vector<RRing>& exact, int F) {
  const K k = K::with_grid(F);
  double m = 0;
  for (const auto& r : exact)
    for (const auto& p : r)
      m = std::max({m, std::fabs(round_to_double(p.x)), std::fabs(round_to_double(p.y))});
  if (m == 0) return Rational(0);
  // K::snap_unit in the kernel's units (input units times 2^grid_bits).
  return rational_from_double(K::snap_unit(std::ldexp(m, k.grid_bits()))) * io::grid_unit(k);
}

// An upper bound on the area a snap rounding to a grid of unit u can move:
// each edge stays inside its Minkowski sum with the pixel square (side u),
// whose area is u^2 + u (|dx| + |dy|).
Rational snap_area_bound(const std::vector<RRing>& exact, const Rational& u) {
  Rational b(0);
  for (const auto& r : exact)
    for (std::size_t i = 0; i < r.size(); ++i) {
      const RP& p = r[i];
      const RP& q = r[(i + 1) % r.size()];
      b += u * u + u * (abs(q.x - p.x) + abs(q.y - p.y));
    }
  return b;
}

// ---- the checks of the agreement table ----

// p on the closed segment ab.
bool on_segment(const RP& p, const RP& a, const RP& b) {
  return orient(a, b, p) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

using Segment = std::array<RP, 2>;

// The boundary of the triangles' union as segments: every triangle edge
// whose reverse is not a triangle edge (with multiplicity).
std::vector<Segment> own_boundary(const std::vector<RP>& v,
                                  const std::vector<tess::Triangle>& tris) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> count;
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) ++count[{t[k], t[(k + 1) % 3]}];
  std::vector<Segment> out;
  for (const auto& [e, n] : count) {
    const auto rev = count.find({e.second, e.first});
    const int m = n - (rev == count.end() ? 0 : rev->second);
    for (int i = 0; i < m; ++i) out.push_back({v[e.first], v[e.second]});
  }
  return out;
}

// A piece is a convex polygon, counter-clockwise, positive area (vertices at
// 180 degrees allowed): no zero-length edge, every turn left or straight
// (never back), and the edge direction turns around exactly once.
std::optional<std::string> check_convex(const std::vector<RP>& v,
                                        const std::vector<std::uint32_t>& c) {
  const std::size_t k = c.size();
  if (k < 3) return "has fewer than 3 vertices";
  for (const std::uint32_t i : c)
    if (i >= v.size()) return "has an index out of range";
  auto dir = [&](std::size_t i) {
    const RP& a = v[c[i % k]];
    const RP& b = v[c[(i + 1) % k]];
    return RP{b.x - a.x, b.y - a.y};
  };
  // 0: direction in [0, pi), 1: in [pi, 2 pi).
  auto half = [](const RP& d) { return d.y > 0 || (d.y == 0 && d.x > 0) ? 0 : 1; };
  int turns = 0;
  for (std::size_t i = 0; i < k; ++i) {
    const RP d0 = dir(i), d1 = dir(i + 1);
    if (d0.x == 0 && d0.y == 0) return "repeats the vertex " + text(v[c[i]]);
    const Rational cross = d0.x * d1.y - d0.y * d1.x;
    if (cross < 0) return "turns right at " + text(v[c[(i + 1) % k]]);
    if (cross == 0 && d0.x * d1.x + d0.y * d1.y < 0)
      return "turns back at " + text(v[c[(i + 1) % k]]);
    turns += half(d0) == 1 && half(d1) == 0;
  }
  if (turns != 1) return "winds " + std::to_string(turns) + " times";
  return std::nullopt;
}

// The pieces partition the triangles into convex polygons: each piece convex,
// each piece edge an edge of a triangle inside it, and the triangles reached
// from its edges without crossing them (its triangles) exactly fill it (equal
// exact areas); every triangle in exactly one piece. The triangles having been
// checked, the pieces then cover the region without overlaps or T-junctions.
std::optional<std::string> check_pieces(const std::vector<RP>& v,
                                        const std::vector<tess::Triangle>& tris,
                                        const std::vector<std::vector<std::uint32_t>>& pieces) {
  using Edge = std::pair<std::uint32_t, std::uint32_t>;
  std::map<Edge, std::size_t> tri_of;  // directed edge -> the triangle on its left
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) tri_of[{tris[t][k], tris[t][(k + 1) % 3]}] = t;
  std::vector<std::ptrdiff_t> owner(tris.size(), -1);
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    const auto& c = pieces[p];
    const std::string name = "piece " + std::to_string(p);
    if (const auto bad = check_convex(v, c)) return name + " " + *bad;
    std::map<Edge, bool> boundary;
    std::vector<std::size_t> frontier;
    Rational twice_piece(0), twice_tris(0);
    for (std::size_t i = 0; i < c.size(); ++i) {
      const Edge e{c[i], c[(i + 1) % c.size()]};
      const auto t = tri_of.find(e);
      if (t == tri_of.end())
        return name + ": its edge " + text(v[e.first]) + text(v[e.second]) +
               " is not a triangle edge";
      boundary[e] = true;
      frontier.push_back(t->second);
      twice_piece += v[e.first].x * v[e.second].y - v[e.first].y * v[e.second].x;
    }
    while (!frontier.empty()) {
      const std::size_t t = frontier.back();
      frontier.pop_back();
      if (owner[t] == static_cast<std::ptrdiff_t>(p)) continue;
      if (owner[t] >= 0)
        return "triangle " + std::to_string(t) + " is in piece " + std::to_string(owner[t]) +
               " and in " + name;
      owner[t] = static_cast<std::ptrdiff_t>(p);
      twice_tris += twice_area(v[tris[t][0]], v[tris[t][1]], v[tris[t][2]]);
      for (int k = 0; k < 3; ++k) {
        const Edge e{tris[t][k], tris[t][(k + 1) % 3]};
        if (boundary.count(e)) continue;
        const auto n = tri_of.find({e.second, e.first});
        if (n == tri_of.end())
          return name + " is not closed: its triangles reach the region's boundary at " +
                 text(v[e.first]) + text(v[e.second]);
        frontier.push_back(n->second);
      }
    }
    if (twice_piece != twice_tris) return name + " is not the union of its triangles";
  }
  for (std::size_t t = 0; t < tris.size(); ++t)
    if (owner[t] < 0) return "triangle " + std::to_string(t) + " is in no piece";
  return std::nullopt;
}

// Constrained Delaunay: across every triangle edge shared by two triangles
// and not on an input edge, the opposite vertex is not strictly inside the
// circumcircle.
std::optional<std::string> check_delaunay(const std::vector<RP>& v,
                                          const std::vector<tess::Triangle>& tris,
                                          const std::vector<RRing>& input) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> opposite;
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) opposite[{t[k], t[(k + 1) % 3]}] = t[(k + 2) % 3];
  for (const auto& [e, c] : opposite) {
    if (e.first > e.second) continue;
    const auto other = opposite.find({e.second, e.first});
    if (other == opposite.end()) continue;
    const RP& a = v[e.first];
    const RP& b = v[e.second];
    bool constrained = false;
    for (const auto& r : input)
      for (std::size_t i = 0; i < r.size() && !constrained; ++i) {
        const RP& p = r[i];
        const RP& q = r[(i + 1) % r.size()];
        constrained = p != q && on_segment(a, p, q) && on_segment(b, p, q);
      }
    if (constrained) continue;
    const RP& pc = v[c];
    const RP& d = v[other->second];
    // In-circle determinant of ccw (a, b, c) and d, translated to d.
    const Rational adx = a.x - d.x, ady = a.y - d.y, bdx = b.x - d.x, bdy = b.y - d.y,
                   cdx = pc.x - d.x, cdy = pc.y - d.y;
    const Rational det = (adx * adx + ady * ady) * (bdx * cdy - bdy * cdx) -
                         (bdx * bdx + bdy * bdy) * (adx * cdy - ady * cdx) +
                         (cdx * cdx + cdy * cdy) * (adx * bdy - ady * bdx);
    if (det > 0)
      return "not Delaunay: a vertex is strictly inside the circumcircle across the edge " +
             text(a) + text(b);
  }
  return std::nullopt;
}

// How the tessellations of one input are judged.
struct Judge {
  bool snapped = false;                        // a rounded kernel's general path
  const oracle::TessReference* ref = nullptr;  // the exact region of the kernel's input
  Rational bound;                              // snapped: how far the area may move
};

// The first failure, or an empty string when every check held.
std::string judge(const Judge& j, const std::vector<RP>& v,
                  const std::vector<tess::Triangle>& tris) {
  if (!j.snapped) {
    const auto bad = oracle::check_triangulation(v, tris, std::span<const Segment>(j.ref->boundary),
                                                 j.ref->area);
    return bad ? *bad : std::string();
  }
  // Snapped: a valid triangulation of its own region (counter-clockwise,
  // disjoint, no T-junctions), whose area is within the snap bound of the
  // exact region's.
  const Rational a = triangles_area(v, tris);
  const std::vector<Segment> own = own_boundary(v, tris);
  if (const auto bad = oracle::check_triangulation(v, tris, std::span<const Segment>(own), a))
    return *bad;
  if (abs(a - j.ref->area) > j.bound)
    return "the triangles' area " + to_string(a) + " differs from the exact region's " +
           to_string(j.ref->area) + " by more than the snap bound " + to_string(j.bound);
  return std::string();
}

// A MULTIPOLYGON with one member per ring (a ring of fewer than 3 vertices
// padded by repeating its last vertex, an empty ring left out).
std::string rings_wkt(const std::vector<RRing>& rings) {
  std::string s;
  for (const auto& r : rings) {
    if (r.empty()) continue;
    RRing q = r;
    while (q.size() < 3) q.push_back(q.back());
    s += s.empty() ? "((" : ", ((";
    for (std::size_t i = 0; i <= q.size(); ++i)
      s += (i ? ", " : "") + to_string(q[i % q.size()].x) + " " + to_string(q[i % q.size()].y);
    s += "))";
  }
  return s.empty() ? "MULTIPOLYGON EMPTY" : "MULTIPOLYGON(" + s + ")";
}

std::vector<std::uint8_t> case_bytes(CaseRng& rng) {
  std::vector<std::uint8_t> b(static_cast<std::size_t>(rng.uniform(8, 160)));
  for (auto& x : b) x = static_cast<std::uint8_t>(rng.uniform(0, 255));
  return b;
}

// The agreement rows of one kernel: [triangulation exact, snapped, Delaunay, convex].
struct KernelRows {
  AgreementRow tri, snapped, delaunay, convex;
};

// The same input vertices in the same order and the same Steiner points in any order.
template <Kernel K>
bool same_vertices(const tess::Triangulation<typename K::FT>& a,
                   const tess::Triangulation<typename K::FT>& b) {
  using P = Point2<typename K::FT>;
  if (a.num_input_vertices != b.num_input_vertices || a.vertices.size() != b.vertices.size())
    return false;
  const auto n = static_cast<std::ptrdiff_t>(a.num_input_vertices);
  if (!std::equal(a.vertices.begin(), a.vertices.begin() + n, b.vertices.begin())) return false;
  std::vector<P> sa(a.vertices.begin() + n, a.vertices.end()),
      sb(b.vertices.begin() + n, b.vertices.end());
  const auto less = [](const P& p, const P& q) { return ::clipkit::detail::lex_less(p, q); };
  std::sort(sa.begin(), sa.end(), less);
  std::sort(sb.begin(), sb.end(), less);
  return sa == sb;
}

void record(AgreementRow& row, const std::string& verdict, const std::string& repro) {
  ++row.checked;
  if (verdict.empty()) return;
  ++row.status_mismatches;
  if (row.examples.size() < kMaxExamples) row.examples.push_back(verdict + ": " + repro);
}

// Reference regions of one case, shared by the kernels whose input is the same.
using RefCache = std::vector<std::pair<std::vector<RRing>, oracle::TessReference>>;

const oracle::TessReference& reference(RefCache& cache, const std::vector<RRing>& rings,
                                       FillRule rule) {
  for (const auto& [r, ref] : cache)
    if (r == rings) return ref;
  cache.emplace_back(rings, oracle::reference_tessellation(rings, rule));
  return cache.back().second;
}

template <Kernel K>
void check_case(const testing::RasterCase& c, int F, RefCache& cache, KernelRows& rows) {
  using FT = typename K::FT;
  testing::KernelRings<K> in;
  try {
    in = testing::to_kernel<K>(c.rings, F);
  } catch (const InvalidInput&) {  // outside the kernel's range at this --frac-bits
    for (auto* r : {&rows.tri, &rows.snapped, &rows.delaunay, &rows.convex}) ++r->skipped;
    return;
  }
  const FillRule rule = c.fill;
  const std::string flags =
      "--fill " + std::string(to_string(rule)) + " " + io::kernel_flags(K::with_grid(F));
  const std::string repro = "echo '" + rings_wkt(c.rings) + "' | clipkit tessellate " + flags;
  const std::span<const Ring<FT>> rings(in.rings);

  const auto t = tess::triangulate<K>(rings, {.fill = rule});
  Judge j;
  j.ref = &reference(cache, in.exact, rule);
  j.snapped = !K::kExactConstructions && t.path == tess::TessPath::general;
  if (j.snapped) j.bound = snap_area_bound(in.exact, grid_unit<K>(in.exact, F));
  const std::vector<RP> v = exact_points<K>(t.vertices, F);
  record(j.snapped ? rows.snapped : rows.tri, judge(j, v, t.triangles), repro);

  // Delaunay: the same vertices and count, a valid triangulation, and no
  // vertex inside the circumcircle across an unconstrained edge.
  const auto d = tess::triangulate<K>(rings, {.fill = rule, .delaunay = true});
  std::string dv;
  if (!same_vertices<K>(t, d)) {
    dv = "--delaunay changed the vertices";
  } else if (d.triangles.size() != t.triangles.size()) {
    dv = "--delaunay changed the number of triangles (" + std::to_string(t.triangles.size()) +
         " -> " + std::to_string(d.triangles.size()) + ")";
  } else {
    const std::vector<RP> vd = exact_points<K>(d.vertices, F);
    dv = judge(j, vd, d.triangles);
    if (dv.empty() && !j.snapped)
      if (const auto bad = check_delaunay(vd, d.triangles, in.exact)) dv = *bad;
  }
  record(rows.delaunay, dv, repro + " --delaunay");

  // Convex pieces of the same triangulation (judged above).
  const auto cp = tess::convex_partition<K>(t);
  std::string cv;
  if (cp.vertices != t.vertices || cp.num_input_vertices != t.num_input_vertices) {
    cv = "the pieces' vertices differ from the triangulation's";
  } else if (cp.pieces.size() > t.triangles.size()) {
    cv = "more convex pieces than triangles";
  } else if (const auto bad = check_pieces(v, t.triangles, cp.pieces)) {
    cv = *bad;
  }
  record(rows.convex, cv, repro + " --convex");
}

std::vector<AgreementRow> tess_agreement(const DemoOptions& opt, long n) {
  const int F = opt.frac_bits;
  std::vector<KernelRows> rows(std::size(kKernels));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::string kl = kernel_label(kKernels[k], F);
    auto init = [&](AgreementRow& r, const char* check, const char* alg) {
      r.check = check;
      r.kernel = kl;
      r.algorithm = alg;
    };
    init(rows[k].tri, "triangulation / exact region", "monotone sweep");
    init(rows[k].snapped, "triangulation / snapped region", "snap rounding + sweep");
    init(rows[k].delaunay, "triangulation / Delaunay", "constrained Delaunay flips");
    init(rows[k].convex, "convex partition", "hertel-mehlhorn");
  }
  CaseRng rng(opt.seed * 104729 + 31);
  for (long i = 0; i < n; ++i) {
    const auto bytes = case_bytes(rng);
    testing::ByteReader b(bytes.data(), bytes.size());
    const testing::RasterCase c = testing::decode_raster_case(b, i % 2 == 1);
    RefCache cache;
    for (std::size_t k = 0; k < rows.size(); ++k)
      with_kernel(kKernels[k], [&]<Kernel K>() { check_case<K>(c, F, cache, rows[k]); });
  }
  std::vector<AgreementRow> out;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    out.push_back(std::move(rows[k].tri));
    if (kKernels[k] != KernelId::exact_kernel) out.push_back(std::move(rows[k].snapped));
    out.push_back(std::move(rows[k].delaunay));
    out.push_back(std::move(rows[k].convex));
  }
  return out;
}

// ---- drawing ----

// A colour per cycle, different from its neighbours' (sharing an edge) where
// four colours allow it (always, for triangles).
template <class Cycles>
std::vector<int> colours(const Cycles& cycles) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> by_edge;
  for (std::size_t c = 0; c < cycles.size(); ++c)
    for (std::size_t i = 0; i < cycles[c].size(); ++i) {
      std::uint32_t a = cycles[c][i], b = cycles[c][(i + 1) % cycles[c].size()];
      if (a > b) std::swap(a, b);
      by_edge[{a, b}].push_back(c);
    }
  std::vector<int> col(cycles.size(), -1);
  for (std::size_t c = 0; c < cycles.size(); ++c) {
    bool used[4] = {false, false, false, false};
    for (std::size_t i = 0; i < cycles[c].size(); ++i) {
      std::uint32_t a = cycles[c][i], b = cycles[c][(i + 1) % cycles[c].size()];
      if (a > b) std::swap(a, b);
      for (const std::size_t o : by_edge[{a, b}])
        if (col[o] >= 0) used[col[o]] = true;
    }
    col[c] = 0;
    while (col[c] < 3 && used[col[c]]) ++col[c];
  }
  return col;
}

template <Kernel K>
std::vector<Svg::Pt> svg_points(const std::vector<Point2<typename K::FT>>& v, int F) {
  std::vector<Svg::Pt> out;
  for (const auto& p : io::approx(K::with_grid(F), v)) out.push_back({p.x, p.y});
  return out;
}

template <class Cycles>
void draw_cycles(Svg& svg, const std::vector<Svg::Pt>& v, const Cycles& cycles) {
  const std::vector<int> col = colours(cycles);
  for (std::size_t c = 0; c < cycles.size(); ++c) {
    std::vector<Svg::Pt> p;
    for (std::size_t i = 0; i < cycles[c].size(); ++i) p.push_back(v[cycles[c][i]]);
    svg.polygon(p, "tess-t" + std::to_string(col[c]));
  }
}

void draw_outline(Svg& svg, const std::vector<RRing>& rings) {
  for (const auto& r : rings) {
    std::vector<Svg::Pt> p;
    for (const auto& q : r) p.push_back({round_to_double(q.x), round_to_double(q.y)});
    svg.polygon(p, "pin");
  }
}

// Input vertices small and dark, Steiner points large and red.
void draw_vertices(Svg& svg, const std::vector<Svg::Pt>& v, std::size_t num_input) {
  for (std::size_t i = 0; i < v.size(); ++i)
    svg.dot(v[i], i < num_input ? 2.0 : 3.6, i < num_input ? "tess-v" : "tess-s");
}

template <class T>
std::string counts(const tess::Triangulation<T>& t) {
  return std::string(tess::to_string(t.path)) + " path, " + std::to_string(t.vertices.size()) +
         " vertices (" + std::to_string(t.num_steiner()) + " Steiner), " +
         std::to_string(t.triangles.size()) + " triangles";
}

std::string rational_points(const std::vector<RP>& v, std::size_t from) {
  std::string s;
  for (std::size_t i = from; i < v.size(); ++i) s += (i > from ? ", " : "") + text(v[i]);
  return s;
}

// ---- sections ----

void concave_section(Report& r, const std::string& num) {
  std::string& h = r.html();
  h += "<h3 id=\"tess-concave\">" + num + " The concave polygon, tessellated</h3>\n";
  h += "<p>The seed's answer to concave polygons (Figure 7.12): forbid them, or divide "
       "(tessellate) them into convex polygons, which every later stage handles. Here the comb "
       "of Figure 7.10 &mdash; 16 vertices, none of whose edges meet except at shared endpoints "
       "&mdash; takes the <b>simple</b> path: one sweep over the vertices splits it into "
       "monotone pieces and triangulates each, n &minus; 2 = 14 triangles, no new vertices. The "
       "constrained Delaunay variant flips diagonals until no vertex lies inside a neighbouring "
       "triangle's circumcircle (exact in-circle test; same vertices, same count). "
       "Hertel&ndash;Mehlhorn then deletes every diagonal whose removal keeps both its "
       "endpoints convex: at most four times the minimum number of convex pieces. The input is "
       "on the integer grid and the path has no constructions, so all three kernels return "
       "these triangles exactly.</p>\n";
  const auto rings = seed_comb();
  const auto in = to_kernel<ExactKernel>(rings, 0);
  const std::span<const Ring<Rational>> sp(in);
  const auto t = tess::triangulate<ExactKernel>(sp);
  const auto d = tess::triangulate<ExactKernel>(sp, {.delaunay = true});
  const auto c = tess::convex_partition<ExactKernel>(t);
  h += "<div class=\"grid grid3\">";
  for (int f = 0; f < 3; ++f) {
    Svg svg(-0.5, 4.5, 11.5, 14.5, 330);
    if (f == 0) svg.raw(kTessStyle);
    const auto v = svg_points<ExactKernel>(f == 2 ? c.vertices : (f == 1 ? d : t).vertices, 0);
    std::string cap;
    if (f < 2) {
      draw_cycles(svg, v, (f == 1 ? d : t).triangles);
      cap = (f == 1 ? "constrained Delaunay: " : "sweep: ") + counts(f == 1 ? d : t);
    } else {
      draw_cycles(svg, v, c.pieces);
      cap = "convex pieces (Hertel&ndash;Mehlhorn): " + std::to_string(c.pieces.size());
    }
    draw_outline(svg, rings);
    draw_vertices(svg, v, t.num_input_vertices);
    h += figure(svg.str(f == 0 ? "comb triangles" : (f == 1 ? "comb Delaunay" : "comb convex")),
                cap);
  }
  h += "</div>\n";
}

void holes_section(Report& r, const std::string& num) {
  std::string& h = r.html();
  h += "<h3 id=\"tess-holes\">" + num + " Holes, one touching the shell</h3>\n";
  h += "<p>A shell with three clockwise holes. The triangular hole touches the shell: its "
       "vertex (7, 0) lies on the shell's bottom edge, so the region pinches to a point there "
       "and the bottom edge is not a triangle edge in one piece. No two edges cross, but they "
       "meet at a point that is not a shared endpoint: the <b>touching</b> path splits each "
       "edge at the vertices lying on it (here the bottom edge at (7, 0)) and sweeps as before, "
       "still without Steiner points or rounding. (A hole that shares a <i>vertex</i> with the "
       "shell, both rings listing the point, meets it at shared endpoints only and stays on "
       "the simple path.)</p>\n";
  const auto rings = holes_case();
  const auto in = to_kernel<ExactKernel>(rings, 0);
  const std::span<const Ring<Rational>> sp(in);
  const auto t = tess::triangulate<ExactKernel>(sp);
  const auto c = tess::convex_partition<ExactKernel>(t);
  h += "<div class=\"grid grid2\">";
  for (int f = 0; f < 2; ++f) {
    Svg svg(-0.5, -0.5, 14.5, 13.5, 420);
    const auto v = svg_points<ExactKernel>(f == 0 ? t.vertices : c.vertices, 0);
    if (f == 0) {
      draw_cycles(svg, v, t.triangles);
    } else {
      draw_cycles(svg, v, c.pieces);
    }
    draw_outline(svg, rings);
    draw_vertices(svg, v, t.num_input_vertices);
    h += figure(svg.str(f == 0 ? "holes triangles" : "holes convex"),
                f == 0 ? counts(t) : "convex pieces: " + std::to_string(c.pieces.size()));
  }
  h += "</div>\n";
}

void star_section(Report& r, const std::string& num) {
  std::string& h = r.html();
  h += "<h3 id=\"tess-star\">" + num + " A self-intersecting star: even-odd and non-zero</h3>\n";
  const auto rings = star_case();
  h += "<p>One ring through every second vertex of a pentagon crosses itself five times. "
       "The winding number is 1 in the tips and 2 in the central pentagon: even-odd fills the "
       "tips only, non-zero the whole star (<code>--fill</code>). Edges cross, so this is the "
       "<b>general</b> path: the crossings become Steiner points (red). The exact kernel "
       "computes them exactly; the fixed and float kernels snap round (Hobby): every vertex "
       "and crossing marks its hot pixel on the grid and each edge becomes the path through "
       "the centres of the hot pixels it meets, so the output is a valid triangulation of the "
       "snapped rings, within half a grid unit of the exact region. The third figure uses the "
       "fixed kernel with F = 0 (a grid of whole units, dots) so that the snapping shows; at "
       "F = 8 it moves each crossing by at most 1/512.</p>\n";
  const auto ex = to_kernel<ExactKernel>(rings, 0);
  const auto fx = to_kernel<FixedKernel>(rings, 0);
  const auto eo = tess::triangulate<ExactKernel>(std::span<const RRing>(ex));
  const auto nz =
      tess::triangulate<ExactKernel>(std::span<const RRing>(ex), {.fill = FillRule::nonzero});
  const auto sn = tess::triangulate<FixedKernel>(std::span<const Ring<std::int32_t>>(fx),
                                                 {.fill = FillRule::nonzero});
  h += "<div class=\"grid grid3\">";
  for (int f = 0; f < 3; ++f) {
    Svg svg(0, 0, 20, 20, 330);
    if (f == 2)
      for (int x = 0; x <= 20; ++x)
        for (int y = 0; y <= 20; ++y) svg.dot({double(x), double(y)}, 1.0, "tess-g");
    const auto v = f == 2 ? svg_points<FixedKernel>(sn.vertices, 0)
                          : svg_points<ExactKernel>((f == 0 ? eo : nz).vertices, 0);
    if (f == 2) {
      draw_cycles(svg, v, sn.triangles);
    } else {
      draw_cycles(svg, v, (f == 0 ? eo : nz).triangles);
    }
    draw_outline(svg, rings);
    draw_vertices(svg, v, f == 2 ? sn.num_input_vertices : eo.num_input_vertices);
    std::string cap;
    if (f == 0) {
      cap = "even-odd, exact: " + counts(eo) + "; Steiner points " +
            rational_points(exact_points<ExactKernel>(eo.vertices, 0), eo.num_input_vertices);
    } else if (f == 1) {
      cap = "non-zero, exact: " + counts(nz);
    } else {
      cap = "non-zero, fixed, F = 0: " + counts(sn) + "; Steiner points " +
            rational_points(exact_points<FixedKernel>(sn.vertices, 0), sn.num_input_vertices);
    }
    h += figure(svg.str(f == 0 ? "star even-odd" : (f == 1 ? "star non-zero" : "star snapped")),
                html_escape(cap));
  }
  h += "</div>\n";
  h += "<p class=\"note\">Reproduce: <code>echo 'POLYGON((10 19, 16 1, 1 12, 19 12, 4 1, 10 "
       "19))' | clipkit tessellate --fill nonzero --kernel exact --stats</code></p>\n";
}

struct Shape {
  const char* name;
  std::vector<RRing> rings;
  FillRule rule;
};

// One table row per shape and kernel; returns a textbook-shape agreement row per kernel.
std::vector<AgreementRow> kernel_table(Report& r, const DemoOptions& opt, const std::string& num) {
  const int F = opt.frac_bits;
  std::string& h = r.html();
  h += "<h3 id=\"tess-kernels\">" + num + " Every kernel</h3>\n";
  h += "<p>The same shapes in each kernel (fixed: F = " + std::to_string(F) +
       "). The path is chosen by exact predicates, so every kernel takes the same one. The "
       "last column compares the exact area of the triangles (their vertices as exact "
       "rationals) with the exact area of the region the input rings bound under the fill "
       "rule, computed independently by the CGAL oracle "
       "(<code>clipkit::oracle::region_areas</code>, an arrangement of the ring edges with "
       "per-face winding numbers). They are equal whenever nothing is rounded; on the general "
       "path the fixed and float kernels triangulate the snapped region, whose area may differ "
       "by at most the snap bound &sum; (u&sup2; + u(|dx| + |dy|)) over the edges (u the grid "
       "unit: each edge stays within its Minkowski sum with a pixel square).</p>\n";
  h += "<table>\n<tr><th>shape</th><th>fill</th><th>kernel</th><th>path</th><th>vertices</th>"
       "<th>Steiner points</th><th>triangles</th><th>convex pieces</th><th>area of the triangles "
       "= area of the region</th></tr>\n";
  const std::vector<Shape> shapes = {{"comb (Figure 7.10)", seed_comb(), FillRule::even_odd},
                                     {"holes, one touching", holes_case(), FillRule::even_odd},
                                     {"star", star_case(), FillRule::even_odd},
                                     {"star", star_case(), FillRule::nonzero}};
  std::vector<AgreementRow> rows;
  for (const KernelId k : kKernels) {
    AgreementRow row;
    row.check = "textbook shapes / region area";
    row.kernel = kernel_label(k, F);
    row.algorithm = "tessellate";
    rows.push_back(row);
  }
  for (const auto& s : shapes)
    for (std::size_t ki = 0; ki < std::size(kKernels); ++ki)
      with_kernel(kKernels[ki], [&]<Kernel K>() {
        const auto in = to_kernel<K>(s.rings, F);
        const auto exact_in = exact_rings<K>(in, F);
        const auto t =
            tess::triangulate<K>(std::span<const Ring<typename K::FT>>(in), {.fill = s.rule});
        const auto c = tess::convex_partition<K>(t);
        const Rational a = triangles_area(exact_points<K>(t.vertices, F), t.triangles);
        const Rational want = *region_area(exact_in, s.rule);
        const bool snapped = !K::kExactConstructions && t.path == tess::TessPath::general;
        std::string verdict;
        bool ok = true;
        if (a == want) {
          verdict = "yes: " + to_string(a);
        } else {
          const Rational bound = snap_area_bound(exact_in, grid_unit<K>(exact_in, F));
          ok = snapped && abs(a - want) <= bound;
          char buf[96];
          std::snprintf(buf, sizeof buf, "%.3g", round_to_double(abs(a - want)));
          verdict = std::string(ok ? "no (snapped): " : "NO: ") + "differs by " + buf +
                    (snapped ? std::string(ok ? " &le; " : " &gt; ") + "bound " : "");
          if (snapped) {
            std::snprintf(buf, sizeof buf, "%.3g", round_to_double(bound));
            verdict += buf;
          }
        }
        AgreementRow& row = rows[ki];
        ++row.checked;
        if (!ok) {
          ++row.status_mismatches;
          row.examples.push_back(std::string(s.name) + " (" + std::string(to_string(s.rule)) +
                                 "): area " + to_string(a) + ", region " + to_string(want));
        }
        h += "<tr><td>" + std::string(s.name) + "</td><td>" + std::string(to_string(s.rule)) +
             "</td><td>" + html_escape(kernel_label(kKernels[ki], F)) + "</td><td class=\"mono\">" +
             std::string(tess::to_string(t.path)) + "</td><td class=\"num\">" +
             std::to_string(t.vertices.size()) + "</td><td class=\"num\">" +
             std::to_string(t.num_steiner()) + "</td><td class=\"num\">" +
             std::to_string(t.triangles.size()) + "</td><td class=\"num\">" +
             std::to_string(c.pieces.size()) + "</td><td class=\"" + (ok ? "ok" : "bad") + "\">" +
             verdict + "</td></tr>\n";
      });
  h += "</table>\n";
  return rows;
}

void agreement_section(Report& r, const DemoOptions& opt, const std::string& num,
                       std::vector<AgreementRow> rows) {
  const long n = std::min(opt.cases, 300L);
  std::vector<AgreementRow> random = tess_agreement(opt, n);
  rows.insert(rows.end(), random.begin(), random.end());
  std::string& h = r.html();
  h += "<h3 id=\"tess-agreement\">" + num + " Agreement with the exact checker</h3>\n";
  h += "<p>" + std::to_string(n) + " random polygon sets (min(N, 300), seed " +
       std::to_string(opt.seed) +
       ") from the fuzz_raster decoder (<code>testing/raster_cases.hpp</code>): up to three "
       "rings of up to nine vertices on a 1/256 grid, with repeated vertices, horizontal and "
       "vertical runs, vertices far outside, self-intersections and overlapping edges, each "
       "under its own fill rule (even-odd, non-zero, positive or negative); every second set "
       "also off that grid (the float and fixed kernels then tessellate their rounded input, "
       "judged on that input). The reference is "
       "<code>clipkit::oracle::reference_tessellation</code>: a CGAL constrained "
       "triangulation of the ring edges with exact intersections, each face filled by the "
       "winding number of its centroid counted from the input rings; it gives the region's "
       "exact area and boundary. Each kernel's output is judged by "
       "<code>clipkit::oracle::check_triangulation</code>, an exact checker independent of "
       "both: counter-clockwise triangles with positive area, pairwise disjoint interiors, no "
       "boundary edge through a triangle, every triangle inside the region, total area equal "
       "to the region's, no T-junctions, every boundary edge covered by triangle edges. "
       "<b>snapped region</b>: the general path of the rounded kernels, whose output covers "
       "the snapped rings: checked as a valid triangulation of its own region (the same checker "
       "with the union's boundary) whose area is within the snap bound of the exact one. "
       "<b>Delaunay</b>: the same vertices and triangle count as without, valid, and (unless "
       "snapped) no vertex strictly inside the circumcircle across an edge that is not on an "
       "input edge (exact in-circle determinant). <b>Convex partition</b> (of the checked "
       "triangles): the same vertices, no more pieces than triangles, every piece convex and "
       "counter-clockwise (left or straight turns, turning once), each piece edge a triangle "
       "edge, each piece exactly the union of the triangles it encloses (equal exact areas), "
       "every triangle in exactly one piece. Sets outside the fixed kernel's range at "
       "this F are skipped. Here \"status mismatches\" counts the outputs that failed.</p>\n";
  append_agreement_table(r, rows);
  for (auto& row : rows) r.add_agreement(std::move(row));
}

}  // namespace

void chapter_tessellation(Report& r, const DemoOptions& opt) {
  r.begin_chapter("tessellation", "Tessellation: triangles and convex pieces");
  r.html() +=
      "<p>The region a set of rings covers under a fill rule, divided into triangles or "
      "convex pieces (<code>tess/triangulate.hpp</code>; <code>clipkit tessellate</code> "
      "reads POLYGON and MULTIPOLYGON lines and writes the triangles as a MULTIPOLYGON per "
      "line, or as vertex and index lists with <code>--format indices</code>). Any rings are "
      "valid input &mdash; self-intersecting, overlapping, touching, with repeated and "
      "collinear points &mdash; and every decision is exact in every kernel.</p>\n";
  const std::string n = std::to_string(r.chapter_number());
  concave_section(r, n + ".1");
  holes_section(r, n + ".2");
  star_section(r, n + ".3");
  std::vector<AgreementRow> rows = kernel_table(r, opt, n + ".4");
  agreement_section(r, opt, n + ".5", std::move(rows));
  r.end_chapter();
}

}  // namespace clipkit::cli
