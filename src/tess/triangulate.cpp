// Tessellation (include/clipkit/tess/triangulate.hpp; docs/ALGORITHMS.md,
// "Tessellation"). One sweep over the vertices in lexicographic order (x,
// then y: a sweep line turned infinitesimally clockwise, so vertical edges
// need no special case) does four things at once:
//   - labels every edge with the winding number of the face above it (left
//     of its lexicographic direction), so each face's fill is known;
//   - splits edges at vertices lying on them and merges collinear overlaps
//     (the touching path), which needs no new points;
//   - detects a proper crossing (Shamos-Hoey: the leftmost crossing pair is
//     adjacent in the sweep status before the sweep reaches it) and stops:
//     the caller then nodes the input (exact crossings, or snap rounding)
//     and sweeps again;
//   - adds the diagonals of a monotone decomposition (the helper rule of de
//     Berg et al., Computational Geometry ch. 3, generalized to vertices of
//     any degree and to faces of any winding number).
// Then the faces of edges + diagonals are traced (exact angular order at
// each vertex) and each filled face, monotone in the sweep order, is
// triangulated by the stack algorithm of Garey, Johnson, Preparata and
// Tarjan. Every decision is an exact predicate of the kernel.
#include "clipkit/tess/triangulate.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory_resource>
#include <numeric>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "clipkit/core/error.hpp"
#include "clipkit/core/rational.hpp"
#include "planar.hpp"
#include "snap_round.hpp"

namespace clipkit::tess {

std::string_view to_string(TessPath p) {
  switch (p) {
    case TessPath::simple:
      return "simple";
    case TessPath::touching:
      return "touching";
    case TessPath::general:
      return "general";
  }
  return "?";
}

namespace {

using namespace detail;
using clipkit::detail::lex_less;

// ---------------------------------------------------------------------------
// Faces and their triangulation.
// ---------------------------------------------------------------------------

// Triangulates the monotone face `cyc` (counter-clockwise, vertex ids in
// sweep order) with the stack algorithm; triangles counter-clockwise.
template <class Orient>
void triangulate_monotone(const Orient& orient3, const std::vector<std::uint32_t>& cyc,
                          std::vector<Triangle>& out,
                          std::vector<std::pair<std::uint32_t, int>>& seq,
                          std::vector<std::pair<std::uint32_t, int>>& stack) {
  const std::size_t n = cyc.size();
  if (n < 3) throw std::logic_error("tessellation: a face with fewer than 3 vertices");
  const std::size_t L =
      static_cast<std::size_t>(std::min_element(cyc.begin(), cyc.end()) - cyc.begin());
  const std::size_t R =
      static_cast<std::size_t>(std::max_element(cyc.begin(), cyc.end()) - cyc.begin());
  // Lower chain: L forward to R (chain 0); upper chain: R forward to L (chain
  // 1), merged into sweep order. L and R belong to both.
  // seq and stack are sized once and indexed (n entries each at most).
  seq.resize(n);
  {
    // Lower forward, upper backward (no division: an increment and a wrap).
    std::size_t i = L + 1 == n ? 0 : L + 1, j = L == 0 ? n - 1 : L - 1;
    std::size_t k = 0;
    seq[k++] = {cyc[L], 0};
    std::uint32_t last_lo = cyc[L], last_up = cyc[L];
    while (i != R || j != R) {
      const bool take_lo = j == R || (i != R && cyc[i] < cyc[j]);
      if (take_lo) {
        if (cyc[i] < last_lo) throw std::logic_error("tessellation: face not monotone");
        last_lo = cyc[i];
        seq[k++] = {cyc[i], 0};
        i = i + 1 == n ? 0 : i + 1;
      } else {
        if (cyc[j] < last_up) throw std::logic_error("tessellation: face not monotone");
        last_up = cyc[j];
        seq[k++] = {cyc[j], 1};
        j = j == 0 ? n - 1 : j - 1;
      }
    }
    seq[k] = {cyc[R], 0};  // k = n - 1: the chains hold the n - 2 other positions
  }
  auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const int o = orient3(a, b, c);
    if (o == 0) throw std::logic_error("tessellation: degenerate triangle in a monotone face");
    if (o > 0)
      out.push_back({a, b, c});
    else
      out.push_back({a, c, b});
  };
  stack.resize(n);
  std::size_t top = 0;  // stack[0, top)
  stack[top++] = seq[0];
  stack[top++] = seq[1];
  for (std::size_t j = 2; j + 1 < n; ++j) {
    const auto u = seq[j];
    if (u.second != stack[top - 1].second) {
      for (std::size_t i = 0; i + 1 < top; ++i) emit(u.first, stack[i].first, stack[i + 1].first);
      top = 0;
      stack[top++] = seq[j - 1];
      stack[top++] = u;
    } else {
      auto last = stack[--top];
      while (top > 0) {
        const auto t = stack[top - 1];
        const int o = orient3(t.first, last.first, u.first);
        // Lower chain: the diagonal u-t is inside iff t, last, u turn left.
        if (u.second == 0 ? o <= 0 : o >= 0) break;
        emit(t.first, last.first, u.first);
        last = t;
        --top;
      }
      stack[top++] = last;
      stack[top++] = u;
    }
  }
  const auto u = seq[n - 1];
  for (std::size_t i = 0; i + 1 < top; ++i) emit(u.first, stack[i].first, stack[i + 1].first);
}

// Traces the faces of the swept subdivision (edges + diagonals) and
// triangulates the filled ones. Triangles in graph vertex ids.
template <Kernel K>
std::vector<Triangle> triangulate_faces(const std::vector<typename K::Point>& pts,
                                        const Sweep<K>& s, FillRule rule) {
  const RuleFill filled{rule};
  // Undirected edges: half-edge 2u runs a -> b (its left is the face above),
  // 2u + 1 runs b -> a.
  SweepSpace& ws = s.space();
  auto& und = ws.und;
  auto& left = ws.left;  // per half-edge: filled face on its left
  // Sized first and written by index (no push_back per element).
  std::size_t live = 0;
  for (std::size_t e = 0; e < s.edges.size(); ++e) live += s.live[e];
  und.resize(live + s.diagonals.size());
  left.resize(2 * und.size());
  std::size_t u = 0;
  for (std::size_t e = 0; e < s.edges.size(); ++e) {
    if (!s.live[e]) continue;
    und[u] = {s.edges[e].a, s.edges[e].b};
    left[2 * u] = filled(s.wind[e]);
    left[2 * u + 1] = filled(s.wind[e] - s.edges[e].w);
    ++u;
  }
  for (const auto& d : s.diagonals) {
    und[u] = d;
    left[2 * u] = left[2 * u + 1] = 1;
    ++u;
  }
  const std::size_t H = und.size() * 2;
  auto origin = [&](std::size_t h) { return und[h / 2][h % 2]; };
  auto dest = [&](std::size_t h) { return und[h / 2][1 - h % 2]; };
  const std::size_t n = pts.size();
  auto& start = ws.start;
  auto& list = ws.list;
  auto& pos = ws.pos;
  start.assign(n + 1, 0);
  list.resize(H);
  pos.resize(H);
  for (std::size_t h = 0; h < H; ++h) ++start[origin(h) + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  {
    auto& fill = ws.fill;
    fill.assign(start.begin(), start.end() - 1);
    for (std::size_t h = 0; h < H; ++h) list[fill[origin(h)]++] = static_cast<std::uint32_t>(h);
  }
  for (std::uint32_t v = 0; v < n; ++v) {
    auto b = list.begin() + start[v], e = list.begin() + start[v + 1];
    if (e - b > 2) {  // with two half-edges either order gives the same next()
      std::sort(b, e, [&](std::uint32_t h1, std::uint32_t h2) {
        const std::uint32_t d1 = dest(h1), d2 = dest(h2);
        const int g1 = d1 > v ? 0 : 1, g2 = d2 > v ? 0 : 1;  // right half first, then left
        if (g1 != g2) return g1 < g2;
        return s.orient3(v, d1, d2) > 0;
      });
    }
    for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) pos[list[i]] = i;
  }
  auto next = [&](std::size_t h) {
    const std::size_t t = h ^ 1;  // leaves dest(h)
    const std::uint32_t v = origin(t);
    // The half-edge before t around v, cyclically (no division).
    const std::uint32_t i = pos[t];
    return static_cast<std::size_t>(list[i == start[v] ? start[v + 1] - 1 : i - 1]);
  };
  std::vector<Triangle> tris;
  tris.reserve(H / 3 + 2);
  auto& seen = ws.seen;
  seen.assign(H, 0);
  auto& cyc = ws.cyc;
  auto& seq = ws.seq;
  auto& stack = ws.stack;
  for (std::size_t h0 = 0; h0 < H; ++h0) {
    if (!left[h0] || seen[h0]) continue;
    cyc.clear();
    std::size_t h = h0;
    do {
      if (!left[h]) throw std::logic_error("tessellation: a filled face meets an empty one");
      seen[h] = 1;
      cyc.push_back(origin(h));
      h = next(h);
    } while (h != h0);
    triangulate_monotone(
        [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) { return s.orient3(a, b, c); }, cyc,
        tris, seq, stack);
  }
  return tris;
}

// ---------------------------------------------------------------------------
// Constrained Delaunay flips (the in-circle sign is the kernel's: K::incircle).
// ---------------------------------------------------------------------------

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(a) << 32) | b;
}

// Lawson flips of every unconstrained edge to the constrained Delaunay
// triangulation. Terminates: each flip makes the triangulation's sorted
// angle vector lexicographically larger (exact in-circle).
template <Kernel K>
void delaunay_flips(const std::vector<typename K::Point>& pts, std::vector<Triangle>& tris,
                    const std::unordered_set<std::uint64_t>& constrained) {
  std::unordered_map<std::uint64_t, std::array<std::uint32_t, 2>> adj;
  adj.reserve(tris.size() * 2);
  for (std::uint32_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      auto [it, fresh] = adj.try_emplace(edge_key(tris[t][k], tris[t][(k + 1) % 3]),
                                         std::array<std::uint32_t, 2>{t, kNone});
      if (!fresh) it->second[1] = t;
    }
  std::vector<std::uint64_t> work;
  for (const auto& [key, ts] : adj)
    if (ts[1] != kNone && !constrained.count(key)) work.push_back(key);
  auto third = [&](std::uint32_t t, std::uint32_t a, std::uint32_t b) {
    for (int k = 0; k < 3; ++k)
      if (tris[t][k] != a && tris[t][k] != b) return tris[t][k];
    return kNone;
  };
  auto replace = [&](std::uint64_t key, std::uint32_t from, std::uint32_t to) {
    auto& ts = adj.at(key);
    if (ts[0] == from)
      ts[0] = to;
    else if (ts[1] == from)
      ts[1] = to;
  };
  while (!work.empty()) {
    const std::uint64_t key = work.back();
    work.pop_back();
    auto it = adj.find(key);
    if (it == adj.end() || it->second[1] == kNone) continue;
    std::uint32_t t1 = it->second[0], t2 = it->second[1];
    std::uint32_t a = static_cast<std::uint32_t>(key >> 32), b = static_cast<std::uint32_t>(key);
    // Orient so that t1 = (a, b, c) counter-clockwise.
    {
      const auto& T = tris[t1];
      bool ab = false;
      for (int k = 0; k < 3; ++k) ab |= T[k] == a && T[(k + 1) % 3] == b;
      if (!ab) std::swap(a, b);
    }
    const std::uint32_t c = third(t1, a, b), d = third(t2, a, b);
    if (K::incircle(pts[a], pts[b], pts[c], pts[d]) <= 0) continue;
    if (orient<K>(pts[a], pts[d], pts[c]) <= 0 || orient<K>(pts[d], pts[b], pts[c]) <= 0) continue;
    tris[t1] = {a, d, c};
    tris[t2] = {d, b, c};
    adj.erase(it);
    adj[edge_key(c, d)] = {t1, t2};
    replace(edge_key(a, d), t2, t1);
    replace(edge_key(b, c), t1, t2);
    for (std::uint64_t k2 : {edge_key(a, d), edge_key(d, b), edge_key(b, c), edge_key(c, a)})
      if (!constrained.count(k2)) work.push_back(k2);
  }
}

// ---------------------------------------------------------------------------
// The driver.
// ---------------------------------------------------------------------------

template <Kernel K>
struct Swept {
  // The graph lives in per-thread storage (reused capacity, as SweepSpace):
  // valid until the next tessellation on this thread.
  explicit Swept(Graph<K>& g) : graph(g) {}
  Graph<K>& graph;
  std::vector<Triangle> tris;            // graph ids
  std::vector<typename K::Point> input;  // output positions of the input vertices
  TessPath path = TessPath::simple;
  std::unordered_set<std::uint64_t> constrained;
};

template <Kernel K>
// `no_general`: return with path general and no triangles instead of noding.
Swept<K> tessellate(std::span<const Ring<typename K::FT>> rings, const TessOptions& opts,
                    bool no_general = false) {
  using P = typename K::Point;
  check_rings<K>(rings, "triangulate: ring ");
  Swept<K> res(graph_space<K>());
  for (const auto& r : rings) res.input.insert(res.input.end(), r.begin(), r.end());
  const std::size_t N = res.input.size();
  Graph<K>& g = res.graph;
  sort_points(g, res.input);
  add_ring_edges(g, rings, 0, 1);
  // Not merged here: the sweep merges equal edges (and drops those that
  // cancel) as it meets them, at the cost of one angular sort per vertex.

  auto finish = [&](Sweep<K>& s) {
    if (opts.delaunay)
      for (std::size_t e = 0; e < s.edges.size(); ++e)
        if (s.live[e]) res.constrained.insert(edge_key(s.edges[e].a, s.edges[e].b));
    res.tris = triangulate_faces<K>(g.pts, s, opts.fill);
  };
  {
    Sweep<K> s(g.pts, g.edges, RuleFill{opts.fill});
    if (s.run()) {
      res.path = s.repaired() ? TessPath::touching : TessPath::simple;
      finish(s);
      return res;
    }
  }
  res.path = TessPath::general;
  if (no_general) return res;
  if constexpr (K::kExactConstructions) {
    g = node_exact(g);
  } else {
    const Grid<K> grid = grid_for<K>(g.pts);
    snap(g, grid);
    for (std::size_t i = 0; i < N; ++i) {
      res.input[i] = grid.from_grid(grid.to_grid(res.input[i]));
      const auto it = std::lower_bound(g.pts.begin(), g.pts.end(), res.input[i], lex_less<P>);
      std::uint32_t& s = g.src[static_cast<std::size_t>(it - g.pts.begin())];
      s = std::min(s, static_cast<std::uint32_t>(i));
    }
  }
  // g.edges is not read again: the sweep takes it over (no copy at the peak).
  Sweep<K> s(g.pts, g.edges, typename Sweep<K>::TakeEdges{}, RuleFill{opts.fill});
  if (!s.run()) throw std::logic_error("tessellation: edges still cross after noding");
  finish(s);
  return res;
}

// Graph ids -> output indices: input vertices keep theirs, the Steiner points
// used are appended in sweep (lexicographic) order, so Delaunay flips keep
// the vertex array.
template <Kernel K>
std::vector<std::uint32_t> output_ids(Swept<K>& sw, std::vector<typename K::Point>& vertices,
                                      const std::vector<Triangle>& tris) {
  vertices = std::move(sw.input);
  std::vector<std::uint32_t> id(sw.graph.pts.size(), kNone);
  for (const Triangle& t : tris)
    for (std::uint32_t v : t) id[v] = sw.graph.src[v] != kNone ? sw.graph.src[v] : kNone - 1;
  // Reserved to size (growing a vector of rationals copies every element) and
  // moved out of the graph, which is not read again.
  vertices.reserve(vertices.size() +
                   static_cast<std::size_t>(std::count(id.begin(), id.end(), kNone - 1)));
  for (std::size_t v = 0; v < id.size(); ++v)  // Steiner points in sweep order
    if (id[v] == kNone - 1) {
      id[v] = static_cast<std::uint32_t>(vertices.size());
      vertices.push_back(std::move(sw.graph.pts[v]));
    }
  return id;
}

// Hertel-Mehlhorn on triangles given in `ids` over `pts`.
template <Kernel K>
std::vector<std::vector<std::uint32_t>> merge_convex(const std::vector<typename K::Point>& pts,
                                                     const std::vector<Triangle>& tris) {
  const std::size_t H = tris.size() * 3;
  std::vector<std::uint32_t> nxt(H), prv(H), twin(H, kNone);
  auto org = [&](std::size_t h) { return tris[h / 3][h % 3]; };
  auto dst = [&](std::size_t h) { return tris[h / 3][(h % 3 + 1) % 3]; };
  std::unordered_map<std::uint64_t, std::uint32_t> first;
  first.reserve(H);
  for (std::size_t h = 0; h < H; ++h) {
    nxt[h] = static_cast<std::uint32_t>(h / 3 * 3 + (h % 3 + 1) % 3);
    prv[h] = static_cast<std::uint32_t>(h / 3 * 3 + (h % 3 + 2) % 3);
    auto [it, fresh] = first.try_emplace(edge_key(org(h), dst(h)), static_cast<std::uint32_t>(h));
    if (!fresh) {
      twin[h] = it->second;
      twin[it->second] = static_cast<std::uint32_t>(h);
    }
  }
  std::vector<std::uint8_t> gone(H, 0);
  // Pieces as a union-find over triangles: an edge with the same piece on
  // both sides is never deleted (the piece would stop being a disk).
  std::vector<std::uint32_t> piece(tris.size());
  std::iota(piece.begin(), piece.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (piece[x] != x) x = piece[x] = piece[piece[x]];
    return x;
  };
  for (std::size_t h = 0; h < H; ++h) {
    const std::uint32_t t = twin[h];
    if (t == kNone || t < h || gone[h]) continue;
    const std::uint32_t fa = find(static_cast<std::uint32_t>(h / 3)), fb = find(t / 3);
    if (fa == fb) continue;
    const std::uint32_t u = org(h), v = dst(h);
    // Around u the merged face runs prv[h] -> nxt[t]; around v prv[t] -> nxt[h].
    // The angle there must stay <= 180 degrees; when the two neighbours are
    // the same vertex it would be 360 (u would hang inside the piece).
    const std::uint32_t pu = org(prv[h]), nu = dst(nxt[t]);
    const std::uint32_t pv = org(prv[t]), nv = dst(nxt[h]);
    if (pu == nu || pv == nv) continue;
    if (orient<K>(pts[pu], pts[u], pts[nu]) < 0) continue;
    if (orient<K>(pts[pv], pts[v], pts[nv]) < 0) continue;
    piece[fa] = fb;
    const std::uint32_t ph = prv[h], nh = nxt[h], pt = prv[t], nt = nxt[t];
    nxt[ph] = nt;
    prv[nt] = ph;
    nxt[pt] = nh;
    prv[nh] = pt;
    gone[h] = gone[t] = 1;
  }
  std::vector<std::vector<std::uint32_t>> pieces;
  std::vector<std::uint8_t> seen(H, 0);
  for (std::size_t h0 = 0; h0 < H; ++h0) {
    if (gone[h0] || seen[h0]) continue;
    std::vector<std::uint32_t> piece;
    std::size_t h = h0;
    do {
      seen[h] = 1;
      piece.push_back(org(h));
      h = nxt[h];
    } while (h != h0);
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

}  // namespace

namespace {

// A kernel with expensive predicates (the exact kernel), every coordinate
// exactly a float kernel value (data that came from doubles or integers):
// without crossings the float kernel makes the same decisions (its
// predicates are exact) and constructs nothing, so its triangles are K's;
// the vertex array is K's input. nullopt when a coordinate is not a float
// kernel value or the input needs Steiner points.
template <Kernel K>
std::optional<Triangulation<typename K::FT>> via_doubles(
    std::span<const Ring<typename K::FT>> rings, const TessOptions& opts) {
  std::vector<Ring<double>> d(rings.size());
  for (std::size_t r = 0; r < rings.size(); ++r) {
    d[r].resize(rings[r].size());
    for (std::size_t j = 0; j < rings[r].size(); ++j) {
      const auto x = K::as_float(rings[r][j].x);
      const auto y = K::as_float(rings[r][j].y);
      if (!x || !y) return std::nullopt;
      d[r][j] = {*x, *y};
    }
  }
  const WorkspaceTrim<FloatKernel> trim_on_exit;
  Swept<FloatKernel> sw = tessellate<FloatKernel>(std::span<const Ring<double>>(d), opts, true);
  if (sw.path == TessPath::general) return std::nullopt;
  if (opts.delaunay) delaunay_flips<FloatKernel>(sw.graph.pts, sw.tris, sw.constrained);
  Triangulation<typename K::FT> out;
  out.num_input_vertices = sw.input.size();
  out.path = sw.path;
  out.vertices.reserve(sw.input.size());
  for (const auto& r : rings) out.vertices.insert(out.vertices.end(), r.begin(), r.end());
  out.triangles.reserve(sw.tris.size());
  for (const Triangle& t : sw.tris)
    out.triangles.push_back({sw.graph.src[t[0]], sw.graph.src[t[1]], sw.graph.src[t[2]]});
  return out;
}

}  // namespace

template <Kernel K>
Triangulation<typename K::FT> triangulate(std::span<const Ring<typename K::FT>> rings,
                                          const TessOptions& opts) {
  if constexpr (!K::kCheapPredicates) {
    // Expensive predicates: input that is all doubles is tessellated by the
    // float kernel's exact predicates (the same decisions) and mapped back.
    if (auto t = via_doubles<K>(rings, opts)) return std::move(*t);
  }
  const WorkspaceTrim<K> trim_on_exit;  // after the result is built
  Swept<K> sw = tessellate<K>(rings, opts);
  if (opts.delaunay) delaunay_flips<K>(sw.graph.pts, sw.tris, sw.constrained);
  Triangulation<typename K::FT> out;
  out.num_input_vertices = sw.input.size();
  out.path = sw.path;
  out.triangles = std::move(sw.tris);  // remapped in place to output indices
  if (sw.path != TessPath::general) {  // no Steiner points: every vertex is an input one
    out.vertices = std::move(sw.input);
    for (Triangle& t : out.triangles)
      for (std::uint32_t& i : t) i = sw.graph.src[i];
    return out;
  }
  const auto id = output_ids<K>(sw, out.vertices, out.triangles);
  for (Triangle& t : out.triangles)
    for (std::uint32_t& i : t) i = id[i];
  return out;
}

template <Kernel K>
Triangulation<typename K::FT> triangulate(const MultiPolygon<typename K::FT>& mp,
                                          const TessOptions& opts) {
  const auto rings = rings_of_polygons(mp);
  return triangulate<K>(std::span<const Ring<typename K::FT>>(rings), opts);
}

template <Kernel K>
ConvexPartition<typename K::FT> convex_partition(const Triangulation<typename K::FT>& t) {
  ConvexPartition<typename K::FT> out;
  out.vertices = t.vertices;
  out.num_input_vertices = t.num_input_vertices;
  out.path = t.path;
  out.pieces = merge_convex<K>(t.vertices, t.triangles);
  return out;
}

template <Kernel K>
ConvexPartition<typename K::FT> convex_partition(std::span<const Ring<typename K::FT>> rings,
                                                 const TessOptions& opts) {
  TessOptions o = opts;
  o.delaunay = false;
  return convex_partition<K>(triangulate<K>(rings, o));
}

template <Kernel K>
ConvexPartition<typename K::FT> convex_partition(const MultiPolygon<typename K::FT>& mp,
                                                 const TessOptions& opts) {
  const auto rings = rings_of_polygons(mp);
  return convex_partition<K>(std::span<const Ring<typename K::FT>>(rings), opts);
}

#define CLIPKIT_TESS_INSTANTIATE(K)                                                               \
  template Triangulation<K::FT> triangulate<K>(std::span<const Ring<K::FT>>, const TessOptions&); \
  template Triangulation<K::FT> triangulate<K>(const MultiPolygon<K::FT>&, const TessOptions&);   \
  template ConvexPartition<K::FT> convex_partition<K>(std::span<const Ring<K::FT>>,               \
                                                      const TessOptions&);                        \
  template ConvexPartition<K::FT> convex_partition<K>(const MultiPolygon<K::FT>&,                 \
                                                      const TessOptions&);                        \
  template ConvexPartition<K::FT> convex_partition<K>(const Triangulation<K::FT>&);

CLIPKIT_TESS_INSTANTIATE(FloatKernel)
CLIPKIT_TESS_INSTANTIATE(FixedKernel)
CLIPKIT_TESS_INSTANTIATE(ExactKernel)

}  // namespace clipkit::tess
