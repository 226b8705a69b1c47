// Boolean operations on polygon sets (include/clipkit/clip/boolean.hpp;
// docs/ALGORITHMS.md, "Boolean operations"). Noding and face labelling:
//   1. Both operands' edges go into one vertex-sorted graph; an edge of the
//      subject carries multiplicity +-1, an edge of the clip +-2^32, so the
//      sum of multiplicities crossed (the sweep's winding value) packs the two
//      winding numbers w = wa + 2^32 wb (|wa| < 2^31: there are fewer than
//      2^32 edges). Equal edges merge, cancelling ones drop.
//   2. The tessellation sweep (src/tess/planar.hpp) labels every edge with
//      the winding value of the face above it, repairs touchings, and
//      detects a crossing; crossing input is noded (exact crossings) or snap
//      rounded (fixed, float) and swept again.
//   3. An edge is on the result boundary iff boolean_keeps(op, ...) differs
//      on its two sides; it is directed with the result on its left.
//   4. Rings: at each vertex every incoming boundary edge is paired with the
//      outgoing one next clockwise (the two bound the same result sector);
//      the closed walks so formed are split at repeated vertices into simple
//      cycles (OGC rings: a hole touching its shell is its own ring).
//      Counter-clockwise cycles are shells, clockwise ones holes.
//   5. Nesting: a second sweep over the cycles finds, at each cycle's
//      smallest vertex, the boundary edge directly below it; the innermost
//      cycle containing the cycle follows from that edge's direction.
// Every decision is an exact orientation of graph vertices.
#include "clipkit/clip/boolean.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "../tess/planar.hpp"
#include "clipkit/clip/polygon_clip.hpp"
#include "clipkit/core/error.hpp"

namespace clipkit {

std::string_view to_string(BooleanOp op) {
  switch (op) {
    case BooleanOp::intersection:
      return "intersection";
    case BooleanOp::union_:
      return "union";
    case BooleanOp::difference:
      return "difference";
    case BooleanOp::xor_:
      return "xor";
  }
  return "?";
}

std::optional<BooleanOp> parse_boolean_op(std::string_view s) {
  if (s == "intersection") return BooleanOp::intersection;
  if (s == "union") return BooleanOp::union_;
  if (s == "difference") return BooleanOp::difference;
  if (s == "xor") return BooleanOp::xor_;
  return std::nullopt;
}

std::string_view to_string(BooleanPath p) {
  switch (p) {
    case BooleanPath::simple:
      return "simple";
    case BooleanPath::touching:
      return "touching";
    case BooleanPath::general:
      return "general";
    case BooleanPath::convex:
      return "convex";
  }
  return "?";
}

namespace {

using tess::detail::check_rings;
using tess::detail::Graph;
using tess::detail::GraphEdge;
using tess::detail::kNone;
using tess::detail::Sweep;

constexpr std::int64_t kClipUnit = std::int64_t(1) << 32;

// The two winding numbers packed in a winding value w = wa + 2^32 wb.
inline std::int32_t wind_a(std::int64_t w) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<std::uint64_t>(w)));
}
inline std::int64_t wind_b(std::int64_t w) {
  return (w - wind_a(w)) / kClipUnit;
}

struct OpFill {
  BooleanOp op;
  FillRule fa, fb;
  CLIPKIT_ALWAYS_INLINE bool operator()(std::int64_t w) const {
    return boolean_keeps(op, fills(fa, wind_a(w)), fills(fb, static_cast<int>(wind_b(w))));
  }
};

// What the labelling sweep saw at each vertex with edges (in sweep order):
// the edge below it, the lowest edge ending at it, its out-edges bottom to
// top. The nesting pass replays it once the cycles are known.
struct SweepLog {
  // Per swept vertex with edges, in sweep order: the edge below it, the
  // lowest edge ending at it (kNone for none) and the end of its out-edges
  // in `outs` (they start where the previous vertex's end).
  struct Entry {
    std::uint32_t below, low_in, out_end;
  };
  std::vector<Entry> entries;
  std::vector<std::uint32_t> outs;
  void trim(std::size_t& budget) { tess::detail::keep_within_all(budget, entries, outs); }
  // Emptied, with room for a sweep over n vertices and m edges (grown once,
  // not by doubling: the storage may have been trimmed since the last call).
  void clear(std::size_t n, std::size_t m) {
    entries.clear();
    outs.clear();
    entries.reserve(n);
    outs.reserve(m + m / 8);
  }
  static void hook(void* ctx, std::uint32_t /*v*/, std::uint32_t below,
                   const std::vector<std::uint32_t>& ins, const std::vector<std::uint32_t>& outs) {
    auto& log = *static_cast<SweepLog*>(ctx);
    log.outs.insert(log.outs.end(), outs.begin(), outs.end());
    log.entries.push_back(
        {below, ins.empty() ? kNone : ins.front(), static_cast<std::uint32_t>(log.outs.size())});
  }
};

// The boundary of the result as simple cycles of graph vertex ids, each with
// the result on its left; per graph edge, its cycle (kNone: not boundary)
// and whether the cycle runs it from a to b.
struct Cycles {
  std::vector<std::uint32_t> start{0};  // cycle c: verts[start[c] .. start[c + 1])
  std::vector<std::uint32_t> verts;
  std::vector<std::uint32_t> via;       // per entry of verts: the graph edge to the next vertex
  std::vector<std::uint32_t> cycle_of;  // per graph edge
  std::vector<std::uint8_t> forward;    // per graph edge
  std::size_t count() const { return start.size() - 1; }
  void trim(std::size_t& budget) {
    tess::detail::keep_within_all(budget, start, verts, via, cycle_of, forward);
  }
};

// Steps 3 and 4: boundary edges, sector pairing, splitting at repeated
// vertices.
struct Dir {
  std::uint32_t from, to, edge;
};
namespace SimplifySpace {
struct Item {  // a boundary vertex in the bucket grid of simplify_cycles
  double x, y;
  std::uint32_t pos, vert;  // its entry in Cycles::verts, its graph id
};
}  // namespace SimplifySpace

// Per-thread working storage of the tracing (capacity kept between calls).
struct TraceSpace {
  std::vector<Dir> bd;
  std::vector<std::uint32_t> rstart, rays, fill, next, at, stack, below_of, above_of;
  std::vector<std::uint8_t> used, seen;
  // simplify_cycles
  std::vector<std::uint32_t> nxt, prv, size_of, cycle_at, cell_start, cand, first_at, next_at;
  std::vector<SimplifySpace::Item> cell_items;
  std::vector<std::uint8_t> occ;
  // assemble
  std::vector<std::uint32_t> ring_verts, ring_start, shells, hole_start, hole_list, poly_of,
      hole_index;
  void trim(std::size_t& budget) {
    tess::detail::keep_within_all(budget, bd, rstart, rays, fill, next, at, stack, below_of,
                                  above_of, used, seen, nxt, prv, size_of, cycle_at, cell_start,
                                  cell_items, cand, first_at, next_at, occ, ring_verts, ring_start,
                                  shells, hole_start, hole_list, poly_of, hole_index);
  }
};

// The Boolean operations' per-thread storage (capacity kept between calls,
// trimmed to the engine's budget when a call returns: tess/workspace.hpp).
template <Kernel K>
struct BooleanSpace {
  Graph<K> graph;
  SweepLog log;
  TraceSpace trace;
  Cycles cycles;
  static BooleanSpace& get() {
    thread_local BooleanSpace space;
    return space;
  }
  static void trim(std::size_t& budget) {
    BooleanSpace& s = get();
    s.graph.trim(budget);
    s.log.trim(budget);
    s.trace.trim(budget);
    s.cycles.trim(budget);
  }
};

template <Kernel K, class S>
void trace_cycles(const std::vector<typename K::Point>& pts, const S& s, const OpFill& keep,
                  TraceSpace& ws, Cycles& out) {
  out.start.assign(1, 0);
  out.verts.clear();
  out.via.clear();
  out.cycle_of.assign(s.edges.size(), kNone);
  out.forward.assign(s.edges.size(), 0);
  // Boundary edges: first marked (forward 1 or 2: the result above or below)
  // and counted, so that bd is sized to the boundary, not to every edge.
  std::size_t boundary = 0;
  for (std::uint32_t e = 0; e < s.edges.size(); ++e) {
    if (!s.live[e] || s.edges[e].w == 0) continue;
    const bool above = keep(s.wind[e]), below = keep(s.wind[e] - s.edges[e].w);
    if (above == below) continue;
    out.forward[e] = above ? 1 : 2;
    ++boundary;
  }
  std::vector<Dir>& bd = ws.bd;
  bd.clear();
  bd.reserve(boundary);
  for (std::uint32_t e = 0; e < s.edges.size(); ++e) {
    if (out.forward[e] == 0) continue;
    if (out.forward[e] == 1) {
      bd.push_back({s.edges[e].a, s.edges[e].b, e});
    } else {
      bd.push_back({s.edges[e].b, s.edges[e].a, e});
      out.forward[e] = 0;
    }
  }
  const std::size_t n = pts.size(), m = bd.size();
  // Rays at each vertex: 2i = edge i leaving its origin, 2i + 1 = edge i
  // arriving at its destination (pointing back to the origin).
  std::vector<std::uint32_t>&rstart = ws.rstart, &rays = ws.rays;
  rstart.assign(n + 1, 0);
  rays.resize(2 * m);
  for (const Dir& d : bd) ++rstart[d.from + 1], ++rstart[d.to + 1];
  std::partial_sum(rstart.begin(), rstart.end(), rstart.begin());
  {
    std::vector<std::uint32_t>& fill = ws.fill;
    fill.assign(rstart.begin(), rstart.end() - 1);
    for (std::uint32_t i = 0; i < m; ++i) {
      rays[fill[bd[i].from]++] = 2 * i;
      rays[fill[bd[i].to]++] = 2 * i + 1;
    }
  }
  auto far = [&](std::uint32_t r) { return r & 1 ? bd[r / 2].from : bd[r / 2].to; };
  std::vector<std::uint32_t>& next = ws.next;  // boundary edge -> the next one on its walk
  next.assign(m, kNone);
  for (std::uint32_t v = 0; v < n; ++v) {
    const std::uint32_t b = rstart[v], e = rstart[v + 1];
    if (e - b == 2) {  // one in, one out
      const std::uint32_t r0 = rays[b], r1 = rays[b + 1];
      if ((r0 & 1) == (r1 & 1)) throw std::logic_error("boolean: unbalanced boundary vertex");
      if (r0 & 1)
        next[r0 / 2] = r1 / 2;
      else
        next[r1 / 2] = r0 / 2;
      continue;
    }
    if (e == b) continue;
    // Counter-clockwise order from just after straight down: the right half
    // (far end after v) first, then the left half.
    std::sort(rays.begin() + b, rays.begin() + e, [&](std::uint32_t r1, std::uint32_t r2) {
      const std::uint32_t d1 = far(r1), d2 = far(r2);
      const int g1 = d1 > v ? 0 : 1, g2 = d2 > v ? 0 : 1;
      if (g1 != g2) return g1 < g2;
      return s.orient3(v, d1, d2) > 0;
    });
    const std::uint32_t deg = e - b;
    for (std::uint32_t i = 0; i < deg; ++i) {
      const std::uint32_t r = rays[b + i];
      if (!(r & 1)) continue;
      const std::uint32_t partner = rays[b + (i + deg - 1) % deg];  // next clockwise
      if (partner & 1) throw std::logic_error("boolean: boundary rays do not alternate");
      next[r / 2] = partner / 2;
    }
  }
  out.verts.reserve(m);
  std::vector<std::uint8_t>& used = ws.used;
  used.assign(m, 0);
  std::vector<std::uint32_t>& at = ws.at;  // position of a vertex on the stack
  at.assign(n, kNone);
  std::vector<std::uint32_t>& stack = ws.stack;  // boundary edges of the walk so far
  auto emit = [&](std::size_t from) {            // stack[from ..) closes into a cycle
    const auto c = static_cast<std::uint32_t>(out.count());
    for (std::size_t j = from; j < stack.size(); ++j) {
      const Dir& d = bd[stack[j]];
      out.verts.push_back(d.from);
      out.via.push_back(d.edge);
      out.cycle_of[d.edge] = c;
      at[d.from] = kNone;
    }
    out.start.push_back(static_cast<std::uint32_t>(out.verts.size()));
    stack.resize(from);
  };
  for (std::uint32_t e0 = 0; e0 < m; ++e0) {
    if (used[e0]) continue;
    stack.clear();
    std::uint32_t e = e0;
    do {
      if (e == kNone || used[e]) throw std::logic_error("boolean: boundary walk is not closed");
      used[e] = 1;
      const std::uint32_t v = bd[e].from;
      if (at[v] != kNone) emit(at[v]);  // back at v: the loop since its last visit
      at[v] = static_cast<std::uint32_t>(stack.size());
      stack.push_back(e);
      e = next[e];
    } while (e != e0);
    emit(0);
  }
}

// Rounded kernels' general path: snap rounding routes every edge through
// every hot pixel it meets, so a result edge also bends at the hot pixels of
// crossings that are not on the result (most of them, under non-zero). This
// removes such bends: a vertex v between u and w on a cycle goes when
//   - v occurs once on the whole boundary;
//   - the edges u -> v and v -> w carry the same source: both lie in the
//     g/sqrt2 tube of one input segment, a convex set, so u -> w does too
//     (and so does the triangle u v w, all that the region gains or loses:
//     the area bound of the snap rounding holds unchanged);
//   - the cycle keeps at least three vertices;
//   - no other boundary vertex lies in the closed triangle u v w;
//   - no boundary edge joins u and w already (two cycles that meet at u and
//     at w would come to share an edge).
// The last condition keeps the boundary a set of simple cycles that cross
// nowhere and meet only at shared vertices: an edge that crossed u -> w
// would cross neither u -> v nor v -> w (boundary edges do not cross), so it
// would end inside the triangle. Vertices are only removed, so every vertex
// stays a hot-pixel centre (the g/2 promise), and the nesting is unchanged.
// Candidates come from a bucket grid over the boundary vertices (each
// triangle visits the cells of its columns' y-ranges); every decision is an
// exact orientation.
template <Kernel K, class Orient>
void simplify_cycles(const std::vector<typename K::Point>& pts,
                     const std::vector<std::uint32_t>& edge_src, Cycles& cy, const Orient& orient3,
                     TraceSpace& ws) {
  const std::size_t C = cy.count(), P = cy.verts.size();
  if (P < 4) return;
  std::vector<std::uint8_t>& occ = ws.occ;
  occ.assign(pts.size(), 0);  // 0 once removed (a removed vertex occurred once)
  for (std::uint32_t v : cy.verts) occ[v] = static_cast<std::uint8_t>(std::min(occ[v] + 1, 2));
  auto src_at = [&](std::uint32_t i) { return edge_src[cy.via[i]]; };
  // Candidates: vertices that occur once, between two edges of one source
  // (removing a neighbour keeps the source of the merged edge, so this set
  // only shrinks), in cycle order. Nothing more is built without one.
  std::vector<std::uint32_t>& cand = ws.cand;
  cand.clear();
  for (std::uint32_t c = 0; c < C; ++c)
    for (std::uint32_t b = cy.start[c], e = cy.start[c + 1], i = b; i < e; ++i)
      if (occ[cy.verts[i]] == 1 && src_at(i == b ? e - 1 : i - 1) == src_at(i)) cand.push_back(i);
  // With candidates for under 1/64 of the vertices (at most that much to
  // gain) the bookkeeping below would cost more than it saves: nothing is
  // removed (the even-odd results of the benchmarks, the stars).
  if (cand.size() * 64 < P) return;
  std::vector<std::uint32_t>&nxt = ws.nxt, &prv = ws.prv, &size_of = ws.size_of,
  &cycle_at = ws.cycle_at;
  nxt.resize(P);
  prv.resize(P);
  cycle_at.resize(P);
  size_of.resize(C);
  for (std::uint32_t c = 0; c < C; ++c) {
    const std::uint32_t b = cy.start[c], e = cy.start[c + 1];
    size_of[c] = e - b;
    for (std::uint32_t i = b; i < e; ++i) {
      nxt[i] = i + 1 == e ? b : i + 1;
      prv[i] = i == b ? e - 1 : i - 1;
      cycle_at[i] = c;
    }
  }
  auto X = [&](std::uint32_t v) { return static_cast<double>(pts[v].x); };
  auto Y = [&](std::uint32_t v) { return static_cast<double>(pts[v].y); };
  // x in the closed triangle u v w of orientation `turn`.
  auto inside = [&](std::uint32_t u, std::uint32_t v, std::uint32_t w, int turn, std::uint32_t x) {
    return orient3(u, v, x) * turn >= 0 && orient3(v, w, x) * turn >= 0 &&
           orient3(w, u, x) * turn >= 0;
  };
  bool grid = false;
  double minx = 0, maxx = 0, miny = 0, maxy = 0, cw = 1, ch = 1, margin = 0;
  std::uint32_t side = 1;
  // Monotone in x (and y): truncation of a clamped non-negative value.
  auto col = [&](double x) {
    return static_cast<std::uint32_t>(std::clamp((x - minx) / cw, 0.0, double(side - 1)));
  };
  auto row = [&](double y) {
    return static_cast<std::uint32_t>(std::clamp((y - miny) / ch, 0.0, double(side - 1)));
  };
  std::vector<std::uint32_t>& cell_start = ws.cell_start;
  std::vector<SimplifySpace::Item>& cell_items = ws.cell_items;
  auto build_grid = [&] {
    grid = true;
    minx = maxx = X(cy.verts[0]), miny = maxy = Y(cy.verts[0]);
    for (std::uint32_t v : cy.verts) {
      minx = std::min(minx, X(v)), maxx = std::max(maxx, X(v));
      miny = std::min(miny, Y(v)), maxy = std::max(maxy, Y(v));
    }
    side = static_cast<std::uint32_t>(std::max(1.0, std::ceil(std::sqrt(P / 2.0))));
    cw = std::max((maxx - minx) / side, 0x1p-1000);
    ch = std::max((maxy - miny) / side, 0x1p-1000);
    // Interpolation in doubles is off by a few units in the last place of
    // the magnitudes involved; the cross ranges are widened by far more.
    margin =
        std::max({std::fabs(minx), std::fabs(maxx), std::fabs(miny), std::fabs(maxy)}) * 0x1p-40 +
        0x1p-1000;
    cell_start.assign(std::size_t(side) * side + 1, 0);
    auto cell = [&](std::uint32_t v) { return std::size_t(col(X(v))) * side + row(Y(v)); };
    for (std::uint32_t i = 0; i < P; ++i) ++cell_start[cell(cy.verts[i]) + 1];
    std::partial_sum(cell_start.begin(), cell_start.end(), cell_start.begin());
    cell_items.resize(P);
    std::vector<std::uint32_t>& fill = ws.fill;
    fill.assign(cell_start.begin(), cell_start.end() - 1);
    for (std::uint32_t i = 0; i < P; ++i) {
      const std::uint32_t v = cy.verts[i];
      cell_items[fill[cell(v)]++] = {X(v), Y(v), i, v};
    }
  };
  // Is a remaining boundary vertex other than u, v, w in the closed
  // triangle? The vertices looked at are those of a bucket grid over the
  // boundary's vertices (about two per cell, built on first need), walked in
  // strips along the triangle's longer axis (columns for a flat triangle,
  // rows for a steep one), each strip through the cells of its cross range,
  // so a thin triangle visits few cells in any direction.
  auto blocked = [&](std::uint32_t u, std::uint32_t v, std::uint32_t w, int turn) {
    const std::uint32_t t[3] = {u, v, w};
    const double txmin = std::min({X(u), X(v), X(w)}), txmax = std::max({X(u), X(v), X(w)});
    const double tymin = std::min({Y(u), Y(v), Y(w)}), tymax = std::max({Y(u), Y(v), Y(w)});
    if (!grid) build_grid();
    const bool rows = (tymax - tymin) / ch > (txmax - txmin) / cw;
    // Strip axis a, cross axis b.
    auto A = [&](std::uint32_t p) { return rows ? Y(p) : X(p); };
    auto B = [&](std::uint32_t p) { return rows ? X(p) : Y(p); };
    const double amin = rows ? tymin : txmin, amax = rows ? tymax : txmax;
    const double a0 = rows ? miny : minx, as = rows ? ch : cw;
    auto strip = [&](double a) { return rows ? row(a) : col(a); };
    auto cross = [&](double b) { return rows ? col(b) : row(b); };
    for (std::uint32_t k0 = strip(amin), k1 = strip(amax), k = k0; k <= k1; ++k) {
      // The strip's interval, widened by a hundredth of a cell.
      const double lo = std::max(amin, a0 + (double(k) - 0.01) * as),
                   hi = std::min(amax, a0 + (double(k) + 1.01) * as);
      double blo = HUGE_VAL, bhi = -HUGE_VAL;
      for (int e = 0; e < 3; ++e) {
        const double pa = A(t[e]), pb = B(t[e]), qa = A(t[(e + 1) % 3]), qb = B(t[(e + 1) % 3]);
        const double l = std::max(lo, std::min(pa, qa)), h = std::min(hi, std::max(pa, qa));
        if (l > h) continue;
        if (pa == qa) {
          blo = std::min({blo, pb, qb}), bhi = std::max({bhi, pb, qb});
          continue;
        }
        const double slope = (qb - pb) / (qa - pa);
        const double b1 = pb + (l - pa) * slope, b2 = pb + (h - pa) * slope;
        blo = std::min({blo, b1, b2}), bhi = std::max({bhi, b1, b2});
      }
      if (blo > bhi) continue;
      for (std::uint32_t q0 = cross(blo - margin), q1 = cross(bhi + margin), q = q0; q <= q1; ++q) {
        const std::size_t c = rows ? std::size_t(q) * side + k : std::size_t(k) * side + q;
        for (std::uint32_t j = cell_start[c]; j < cell_start[c + 1]; ++j) {
          const SimplifySpace::Item& it = cell_items[j];
          // The triangle's box first (exact: coordinates are exact doubles).
          if (it.x < txmin || it.x > txmax || it.y < tymin || it.y > tymax) continue;
          const std::uint32_t x = it.vert;
          if (occ[x] == 0 || x == u || x == v || x == w) continue;
          if (inside(u, v, w, turn, x)) return true;
        }
      }
    }
    return false;
  };
  // The entries of each vertex that occurs more than once, as lists
  // (first_at by vertex, then next_at; built on first need): another cycle
  // can hold an edge u - w only if both occur more than once.
  std::vector<std::uint32_t>&first_at = ws.first_at, &next_at = ws.next_at;
  bool lists = false;
  auto joined = [&](std::uint32_t u, std::uint32_t w) {  // an edge u - w on the boundary
    if (occ[u] < 2 || occ[w] < 2) return false;
    if (!lists) {
      lists = true;
      first_at.assign(pts.size(), kNone);
      next_at.resize(P);
      for (std::uint32_t i = 0; i < P; ++i) {
        const std::uint32_t v = cy.verts[i];
        if (occ[v] < 2) continue;
        next_at[i] = first_at[v];
        first_at[v] = i;
      }
    }
    for (std::uint32_t j = first_at[u]; j != kNone; j = next_at[j])
      if (cy.verts[nxt[j]] == w || cy.verts[prv[j]] == w) return true;
    return false;
  };
  auto attempt = [&](std::uint32_t i) {
    const std::uint32_t c = cycle_at[i];
    if (size_of[c] <= 3) return false;
    const std::uint32_t pi = prv[i], ni = nxt[i];
    const std::uint32_t u = cy.verts[pi], v = cy.verts[i], w = cy.verts[ni];
    // Two cycles that meet at u and w must not come to share the edge u - w.
    if (joined(u, w)) return false;
    const int turn = orient3(u, v, w);
    // Collinear: v lies on u -> w (between them: the boundary does not fold
    // back), and no vertex lies inside a boundary edge.
    if (turn != 0 && blocked(u, v, w, turn)) return false;
    occ[v] = 0;
    nxt[pi] = ni;
    prv[ni] = pi;
    --size_of[c];
    return true;
  };
  // Rounds over the candidates; in a round, the vertex right after one just
  // removed waits for the next round, so a run of k removable vertices goes
  // in about log2 k rounds with triangles that double in span, instead of
  // one triangle growing along the run (quadratic on long edges).
  for (bool changed = true; changed;) {
    changed = false;
    std::uint32_t wait = kNone;
    std::size_t kept = 0;
    for (const std::uint32_t i : cand) {
      if (i == wait) {
        cand[kept++] = i;
        continue;
      }
      if (attempt(i)) {
        changed = true;
        wait = nxt[i];
      } else {
        cand[kept++] = i;
      }
    }
    cand.resize(kept);
  }
  // Compact: each cycle from its first remaining entry.
  std::size_t n = 0;
  std::uint32_t out_start = 0;
  for (std::uint32_t c = 0; c < C; ++c) {
    std::uint32_t first = cy.start[c];
    while (occ[cy.verts[first]] == 0) ++first;  // removed
    cy.start[c] = out_start;
    std::uint32_t i = first;
    do {
      cy.verts[n] = cy.verts[i];
      cy.via[n++] = cy.via[i];
      i = nxt[i];
    } while (i != first);
    out_start = static_cast<std::uint32_t>(n);
  }
  cy.start[C] = out_start;
  cy.verts.resize(n);
  cy.via.resize(n);
}

// Step 5: the parent cycle of every cycle (kNone at top level) and its
// orientation, by replaying the sweep: for every edge, the innermost cycle
// containing the points just below and just above it, propagated upward
// through each vertex's out-edges from the face below the vertex.
struct Nesting {
  std::vector<std::uint32_t> parent;
  std::vector<std::uint8_t> ccw;
};

template <class Orient>
Nesting nest_cycles(const Cycles& cy, const SweepLog& log, std::size_t num_edges,
                    const Orient& orient3, TraceSpace& ws) {
  const std::size_t C = cy.count();
  Nesting nest;
  nest.parent.assign(C, kNone);
  nest.ccw.assign(C, 0);
  std::vector<std::uint8_t>& seen = ws.seen;
  seen.assign(C, 0);
  for (std::uint32_t c = 0; c < C; ++c) {
    const std::uint32_t b = cy.start[c], e = cy.start[c + 1];
    if (e - b < 3) throw std::logic_error("boolean: degenerate boundary cycle");
    const std::uint32_t mi = static_cast<std::uint32_t>(
        std::min_element(cy.verts.begin() + b, cy.verts.begin() + e) - cy.verts.begin());
    // The smallest vertex is a strict turn of a simple cycle: its sign is
    // the orientation.
    const int o = orient3(cy.verts[mi == b ? e - 1 : mi - 1], cy.verts[mi],
                          cy.verts[mi + 1 == e ? b : mi + 1]);
    if (o == 0) throw std::logic_error("boolean: a boundary cycle without a corner");
    nest.ccw[c] = o > 0 ? 1 : 0;
  }
  if (std::find(nest.ccw.begin(), nest.ccw.end(), 0) == nest.ccw.end())
    return nest;  // no holes, so no islands: every shell is at top level
  std::vector<std::uint32_t>&below_of = ws.below_of, &above_of = ws.above_of;
  below_of.assign(num_edges, kNone);
  above_of.assign(num_edges, kNone);
  std::uint32_t out_begin = 0;
  for (const SweepLog::Entry& at : log.entries) {
    std::uint32_t F = at.low_in != kNone  ? below_of[at.low_in]
                      : at.below != kNone ? above_of[at.below]
                                          : kNone;
    const std::uint32_t out_end = at.out_end;
    for (std::uint32_t k = std::exchange(out_begin, out_end); k < out_end; ++k) {
      const std::uint32_t o = log.outs[k];
      below_of[o] = F;
      const std::uint32_t X = cy.cycle_of[o];
      if (X != kNone) {
        if (!seen[X]) {  // X's lower edge at its smallest vertex: F is outside X
          seen[X] = 1;
          nest.parent[X] = F;
        }
        // Above o is X's bounded side iff X runs o left to right and is
        // counter-clockwise, or runs it right to left and is clockwise.
        F = (cy.forward[o] != 0) == (nest.ccw[X] != 0) ? X : nest.parent[X];
      }
      above_of[o] = F;
    }
  }
  for (std::uint32_t c = 0; c < C; ++c) {
    const std::uint32_t p = nest.parent[c];
    if (p != kNone && nest.ccw[p] == nest.ccw[c])
      throw std::logic_error("boolean: a cycle nested in one of the same orientation");
    if (p == kNone && !nest.ccw[c]) throw std::logic_error("boolean: a hole outside every shell");
  }
  return nest;
}

// Assembles the canonical result from the cycles (graph ids are in
// lexicographic point order, so ordering id sequences orders the rings).
// Working storage is flat (one array of ring vertices, one of holes by
// shell): the only allocations are the result's own rings.
template <Kernel K, class Orient>
BooleanResult<typename K::FT> assemble(const std::vector<typename K::Point>& pts, const Cycles& cy,
                                       const Nesting& nest, const Orient& orient3, TraceSpace& ws) {
  using FT = typename K::FT;
  const std::uint32_t C = static_cast<std::uint32_t>(cy.count());
  // Each cycle without its straight-through vertices, from its smallest:
  // ring c is rv[rs[c] .. rs[c + 1]).
  std::vector<std::uint32_t>&rv = ws.ring_verts, &rs = ws.ring_start;
  rv.clear();
  rv.reserve(cy.verts.size());
  rs.resize(C + 1);
  rs[0] = 0;
  for (std::uint32_t c = 0; c < C; ++c) {
    const std::uint32_t b = cy.start[c], e = cy.start[c + 1], len = e - b;
    const std::size_t first = rv.size();
    std::uint32_t p = cy.verts[e - 1];
    for (std::uint32_t i = 0; i < len; ++i) {
      const std::uint32_t v = cy.verts[b + i], q = cy.verts[i + 1 == len ? b : b + i + 1];
      if (orient3(p, v, q) != 0) rv.push_back(v);
      p = v;
    }
    if (rv.size() - first < 3)
      throw std::logic_error("boolean: a boundary cycle with under 3 corners");
    const auto r0 = rv.begin() + static_cast<std::ptrdiff_t>(first);
    std::rotate(r0, std::min_element(r0, rv.end()), rv.end());
    rs[c + 1] = static_cast<std::uint32_t>(rv.size());
  }
  auto ring_less = [&](std::uint32_t x, std::uint32_t y) {
    return std::lexicographical_compare(rv.begin() + rs[x], rv.begin() + rs[x + 1],
                                        rv.begin() + rs[y], rv.begin() + rs[y + 1]);
  };
  // Shells in ring order; the holes of each shell (hs[sh] .. hs[sh + 1]
  // in hl, by shell id), in ring order.
  std::vector<std::uint32_t>&shells = ws.shells, &hs = ws.hole_start, &hl = ws.hole_list;
  shells.clear();
  hs.assign(C + 1, 0);
  for (std::uint32_t c = 0; c < C; ++c) {
    if (nest.ccw[c])
      shells.push_back(c);
    else
      ++hs[nest.parent[c] + 1];
  }
  std::partial_sum(hs.begin(), hs.end(), hs.begin());
  hl.resize(hs[C]);
  {
    std::vector<std::uint32_t>& fill = ws.fill;
    fill.assign(hs.begin(), hs.end() - 1);
    for (std::uint32_t c = 0; c < C; ++c)
      if (!nest.ccw[c]) hl[fill[nest.parent[c]]++] = c;
  }
  for (std::uint32_t c = 0; c < C; ++c)
    if (hs[c + 1] - hs[c] > 1) std::sort(hl.begin() + hs[c], hl.begin() + hs[c + 1], ring_less);
  std::sort(shells.begin(), shells.end(), ring_less);  // distinct shells differ
  // poly_of: a shell's index in the result; hole_index: a hole's index among
  // its shell's holes.
  std::vector<std::uint32_t>&poly_of = ws.poly_of, &hole_index = ws.hole_index;
  poly_of.assign(C, kNone);
  hole_index.assign(C, kNone);
  for (std::uint32_t i = 0; i < shells.size(); ++i) {
    const std::uint32_t sh = shells[i];
    poly_of[sh] = i;
    for (std::uint32_t j = hs[sh]; j < hs[sh + 1]; ++j) hole_index[hl[j]] = j - hs[sh];
  }
  BooleanResult<FT> res;
  res.polygons.reserve(shells.size());
  res.parent.reserve(shells.size());
  res.parent_hole.reserve(shells.size());
  auto points = [&](std::uint32_t c) {
    Ring<FT> r;
    r.reserve(rs[c + 1] - rs[c]);
    for (std::uint32_t k = rs[c]; k < rs[c + 1]; ++k) r.push_back(pts[rv[k]]);
    return r;
  };
  for (std::uint32_t sh : shells) {
    std::vector<Ring<FT>> holes;
    holes.reserve(hs[sh + 1] - hs[sh]);
    for (std::uint32_t j = hs[sh]; j < hs[sh + 1]; ++j) holes.push_back(points(hl[j]));
    res.polygons.emplace_back(points(sh), std::move(holes));
    const std::uint32_t hole = nest.parent[sh];
    if (hole == kNone) {
      res.parent.push_back(-1);
      res.parent_hole.push_back(-1);
    } else {
      res.parent.push_back(static_cast<std::int32_t>(poly_of[nest.parent[hole]]));
      res.parent_hole.push_back(static_cast<std::int32_t>(hole_index[hole]));
    }
  }
  return res;
}

// +1 / -1: a strictly convex ring (at least 3 vertices, no repeated or
// collinear vertices, turning once) counter-clockwise / clockwise; 0: not.
template <Kernel K>
int convex_sign(const Ring<typename K::FT>& r) {
  const std::size_t n = r.size();
  if (n < 3) return 0;
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int o = orient<K>(r[i], r[(i + 1) % n], r[(i + 2) % n]);
    if (o == 0 || (sign != 0 && o != sign)) return 0;
    sign = o;
  }
  // Turning once (not a spiral): along the ring the sign of the edges' x
  // direction changes exactly twice, and so does the y direction's.
  for (int axis = 0; axis < 2; ++axis) {
    int first = 0, last = 0, changes = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& p = r[i];
      const auto& q = r[(i + 1) % n];
      const int d = axis == 0 ? K::compare(q.x, p.x) : K::compare(q.y, p.y);
      if (d == 0) continue;
      if (first == 0) first = d;
      if (last != 0 && d != last) ++changes;
      last = d;
    }
    if (last != first) ++changes;
    if (changes != 2) return 0;
  }
  return sign;
}

}  // namespace

namespace tess::detail {
void trim_boolean_workspaces(std::size_t& budget) {
  BooleanSpace<FloatKernel>::trim(budget);
  BooleanSpace<FixedKernel>::trim(budget);
  BooleanSpace<ExactKernel>::trim(budget);
}
}  // namespace tess::detail

template <Kernel K>
BooleanResult<typename K::FT> boolean_op(BooleanOp op,
                                         std::span<const Ring<typename K::FT>> subject,
                                         std::span<const Ring<typename K::FT>> clip,
                                         const BooleanOptions& opts) {
  using P = typename K::Point;
  const std::size_t na = check_rings<K>(subject, "boolean: subject ring ");
  check_rings<K>(clip, "boolean: clip ring ", na);
  const OpFill keep{op, opts.subject_rule(), opts.clip_rule()};

  // Convex-window fast path (exact kernel): each subject ring through the
  // Sutherland-Hodgman pipeline (raw mode keeps the winding number of every
  // point inside the window and gives 0 outside), then the subject's region
  // of the clipped rings. The regularized region is the same, and so is its
  // canonical form. The rounded kernels would round the pipeline's
  // crossings, so they take the general path.
  if constexpr (K::kExactConstructions) {
    if (opts.convex_fast_path && op == BooleanOp::intersection && clip.size() == 1) {
      const int sign = convex_sign<K>(clip[0]);
      if (sign != 0) {
        BooleanResult<typename K::FT> res;
        if (fills(opts.clip_rule(), sign)) {
          const ConvexWindow<K> window = ConvexWindow<K>::make(clip[0], "boolean: clip ring 0");
          PolygonClipOptions po;
          po.mode = PolygonClipMode::raw;
          std::vector<Ring<typename K::FT>> cut;
          for (const auto& r : subject) {
            if (r.size() < 3) continue;  // no area, no winding
            for (const auto& piece : clip_polygon<K>(Polygon<typename K::FT>(r), window, po))
              for (std::size_t i = 0; i < piece.num_rings(); ++i)
                if (piece.ring(i).size() >= 3) cut.push_back(piece.ring(i));
          }
          BooleanOptions inner;
          inner.fill = opts.subject_rule();
          inner.convex_fast_path = false;
          res = boolean_op<K>(BooleanOp::union_, std::span<const Ring<typename K::FT>>(cut), {},
                              inner);
        }
        res.path = BooleanPath::convex;
        return res;
      }
    }
  }

  const tess::detail::WorkspaceTrim<K> trim_on_exit(&BooleanSpace<K>::trim);
  BooleanSpace<K>& space = BooleanSpace<K>::get();
  Graph<K>& g = space.graph;
  {
    std::vector<P> input;
    input.reserve(na);
    for (const auto& r : subject) input.insert(input.end(), r.begin(), r.end());
    for (const auto& r : clip) input.insert(input.end(), r.begin(), r.end());
    tess::detail::sort_points(g, input);
  }
  tess::detail::add_ring_edges(g, clip, tess::detail::add_ring_edges(g, subject, 0, 1), kClipUnit);
  BooleanPath path = BooleanPath::simple;
  SweepLog& log = space.log;
  auto finish = [&](Sweep<K, OpFill>& s) {
    TraceSpace& ws = space.trace;
    Cycles& cy = space.cycles;
    trace_cycles<K>(g.pts, s, keep, ws, cy);
    auto orient3 = [&s](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      return s.orient3(a, b, c);
    };
    const Nesting nest = nest_cycles(cy, log, s.edges.size(), orient3, ws);
    if constexpr (!K::kExactConstructions)
      if (s.tracks_sources() && opts.simplify_snapped)
        simplify_cycles<K>(g.pts, s.src, cy, orient3, ws);
    BooleanResult<typename K::FT> res = assemble<K>(g.pts, cy, nest, orient3, ws);
    res.path = path;
    return res;
  };
  {
    log.clear(g.pts.size(), g.edges.size());
    Sweep<K, OpFill> s(g.pts, g.edges, keep);
    s.skip_diagonals();
    s.set_hook(&SweepLog::hook, &log);
    if (s.run()) {
      path = s.repaired() ? BooleanPath::touching : BooleanPath::simple;
      return finish(s);
    }
  }
  path = BooleanPath::general;
  tess::detail::node(g);
  log.clear(g.pts.size(), g.edges.size());
  // g.edges is not read again: the sweep takes it over (no copy at the peak).
  Sweep<K, OpFill> s(g.pts, g.edges, typename Sweep<K, OpFill>::TakeEdges{}, keep);
  s.skip_diagonals();
  if (!g.edge_src.empty()) s.take_sources(g.edge_src);
  s.set_hook(&SweepLog::hook, &log);
  if (!s.run()) throw std::logic_error("boolean: edges still cross after noding");
  return finish(s);
}

template <Kernel K>
BooleanResult<typename K::FT> boolean_op(BooleanOp op, const MultiPolygon<typename K::FT>& subject,
                                         const MultiPolygon<typename K::FT>& clip,
                                         const BooleanOptions& opts) {
  const auto a = tess::detail::rings_of_polygons(subject);
  const auto b = tess::detail::rings_of_polygons(clip);
  return boolean_op<K>(op, std::span<const Ring<typename K::FT>>(a),
                       std::span<const Ring<typename K::FT>>(b), opts);
}

// ---------------------------------------------------------------------------
// Polylines against a region (exact, then rounded).
// ---------------------------------------------------------------------------

template <Kernel K>
PolylineClipResult<typename K::FT> clip_polylines(std::span<const Polyline<typename K::FT>> lines,
                                                  std::span<const Ring<typename K::FT>> rings,
                                                  FillRule fill) {
  using FT = typename K::FT;
  using E = ExactKernel;
  using Q = E::Point;
  const tess::detail::WorkspaceTrim<ExactKernel> trim_on_exit;
  const std::size_t nr = check_rings<K>(rings, "clip_polylines: ring ");
  check_rings<K>(lines, "clip_polylines: polyline ", nr);
  auto exact = [](const Point2<FT>& p) {
    return Q{K::to_rational(p.x, 0), K::to_rational(p.y, 0)};
  };
  std::vector<Q> input;
  for (const auto& r : rings)
    for (const auto& p : r) input.push_back(exact(p));
  for (const auto& l : lines)
    for (const auto& p : l) input.push_back(exact(p));
  Graph<E> g;
  tess::detail::sort_points(g, input);
  std::size_t base = tess::detail::add_ring_edges(g, rings, 0, 1);
  const std::size_t line_base = base;
  for (const auto& l : lines) {
    for (std::size_t j = 0; j + 1 < l.size(); ++j) {
      const std::uint32_t a = g.gid[base + j], b = g.gid[base + j + 1];
      if (a != b) g.edges.push_back({std::min(a, b), std::max(a, b), kClipUnit});
    }
    base += l.size();
  }
  const std::vector<Q> original = input;  // for id lookup after noding
  const OpFill label{BooleanOp::intersection, fill, FillRule::nonzero};
  std::optional<Sweep<E, OpFill>> sw;
  sw.emplace(g.pts, g.edges, label);
  sw->skip_diagonals();
  if (!sw->run()) {
    sw.reset();
    g = tess::detail::node_exact(g);
    sw.emplace(g.pts, g.edges, label);
    sw->skip_diagonals();
    if (!sw->run()) throw std::logic_error("clip_polylines: edges still cross after noding");
  }
  Sweep<E, OpFill>& s = *sw;
  auto id_of = [&](const Q& p) {
    const auto it = std::lower_bound(g.pts.begin(), g.pts.end(), p, tess::detail::lex_less<Q>);
    return static_cast<std::uint32_t>(it - g.pts.begin());
  };
  // Polyline edges at each vertex, with their side.
  const std::size_t n = g.pts.size();
  std::vector<std::uint32_t> start(n + 1, 0), list;
  std::vector<std::uint32_t> pl;
  for (std::uint32_t e = 0; e < s.edges.size(); ++e)
    if (s.live[e] && wind_b(s.edges[e].w) != 0) pl.push_back(e);
  for (std::uint32_t e : pl) ++start[s.edges[e].a + 1], ++start[s.edges[e].b + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  list.resize(start[n]);
  {
    std::vector<std::uint32_t> f(start.begin(), start.end() - 1);
    for (std::uint32_t e : pl) list[f[s.edges[e].a]++] = e, list[f[s.edges[e].b]++] = e;
  }
  auto inside = [&](std::uint32_t e) {
    const std::int64_t up = s.wind[e], down = s.wind[e] - s.edges[e].w;
    return fills(fill, wind_a(up)) || fills(fill, wind_a(down));
  };
  PolylineClipResult<FT> res;
  auto round = [](const Q& q) {
    return Point2<FT>{K::from_rational(q.x, 0), K::from_rational(q.y, 0)};
  };
  base = line_base;
  for (const auto& l : lines) {
    Polyline<FT> cur;
    int side = -1;  // of `cur`
    auto flush = [&]() {
      if (cur.size() >= 2) (side ? res.inside : res.outside).push_back(std::move(cur));
      cur.clear();
    };
    auto append = [&](const Point2<FT>& p) {
      if (cur.empty() || !(cur.back() == p)) cur.push_back(p);
    };
    for (std::size_t j = 0; j + 1 < l.size(); ++j) {
      std::uint32_t c = id_of(original[base + j]);
      const std::uint32_t t = id_of(original[base + j + 1]);
      if (c == t) continue;
      while (c != t) {
        std::uint32_t step = kNone, to = kNone;
        for (std::uint32_t i = start[c]; i < start[c + 1]; ++i) {
          const std::uint32_t e = list[i];
          const std::uint32_t d = s.edges[e].a == c ? s.edges[e].b : s.edges[e].a;
          if (s.orient3(c, d, t) != 0) continue;
          if (c < t ? (d > c && d <= t) : (d < c && d >= t)) {
            step = e;
            to = d;
            break;
          }
        }
        if (step == kNone) throw std::logic_error("clip_polylines: lost the polyline's path");
        const int sd = inside(step) ? 1 : 0;
        if (sd != side) {
          Point2<FT> from = cur.empty() ? round(g.pts[c]) : cur.back();
          flush();
          side = sd;
          append(from);
        }
        append(round(g.pts[to]));
        c = to;
      }
    }
    flush();
    base += l.size();
  }
  // Pieces whose rounded points all coincide were dropped by flush().
  return res;
}

#define CLIPKIT_BOOLEAN_INSTANTIATE(K)                                                            \
  template BooleanResult<K::FT> boolean_op<K>(BooleanOp, std::span<const Ring<K::FT>>,            \
                                              std::span<const Ring<K::FT>>,                       \
                                              const BooleanOptions&);                             \
  template BooleanResult<K::FT> boolean_op<K>(BooleanOp, const MultiPolygon<K::FT>&,              \
                                              const MultiPolygon<K::FT>&, const BooleanOptions&); \
  template PolylineClipResult<K::FT> clip_polylines<K>(std::span<const Polyline<K::FT>>,          \
                                                       std::span<const Ring<K::FT>>, FillRule);
CLIPKIT_BOOLEAN_INSTANTIATE(FloatKernel)
CLIPKIT_BOOLEAN_INSTANTIATE(FixedKernel)
CLIPKIT_BOOLEAN_INSTANTIATE(ExactKernel)
#undef CLIPKIT_BOOLEAN_INSTANTIATE

}  // namespace clipkit
