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

using detail::GraphEdge;
using detail::GridGraph;
using detail::GridPoint;
constexpr std::uint32_t kNone = 0xffffffffu;

using clipkit::detail::lex_less;

// Sort by (a, b), sum multiplicities of equal pairs, drop zero.
void merge_edges(std::vector<GraphEdge>& edges) {
  std::sort(edges.begin(), edges.end(), [](const GraphEdge& x, const GraphEdge& y) {
    return x.a < y.a || (x.a == y.a && x.b < y.b);
  });
  std::size_t n = 0;
  for (const GraphEdge& e : edges) {
    if (n > 0 && edges[n - 1].a == e.a && edges[n - 1].b == e.b)
      edges[n - 1].w += e.w;
    else
      edges[n++] = e;
  }
  edges.resize(n);
  std::erase_if(edges, [](const GraphEdge& e) { return e.w == 0; });
}

// Points sorted and unique; src[i] = smallest input index at point i, or
// kNone for a Steiner point; edges a < b, merged.
template <Kernel K>
struct Graph {
  std::vector<typename K::Point> pts;
  std::vector<std::uint32_t> src;
  std::vector<GraphEdge> edges;
  std::vector<std::uint32_t> order, gid;  // scratch of the construction
  struct Keyed {
    typename K::FT x, y;
    std::uint32_t i;
  };
  std::vector<Keyed> keyed;
};

template <Kernel K>
Graph<K>& graph_space() {
  thread_local Graph<K> g;
  return g;
}

// Orientation of three graph vertices. The exact kernel caches, per vertex,
// whether it is exactly a double in the float domain (input that came from
// doubles or integers): then the float kernel's exact predicate decides, with
// no rational arithmetic and no per-call test of the operands.
template <Kernel K>
class Orienter {
 public:
  explicit Orienter(const std::vector<typename K::Point>& pts) : pts_(pts) {}
  int operator()(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    return orient<K>(pts_[a], pts_[b], pts_[c]);
  }

 private:
  const std::vector<typename K::Point>& pts_;
};

// Float kernel: vertices whose coordinates are integers below 2^26 in
// magnitude (integer data, pixel and map grids) are decided in int64 (exact:
// differences < 2^27, products < 2^54), which settles collinear triples
// without the filter's exact fallback; anything else goes to the kernel.
template <>
class Orienter<FloatKernel> {
 public:
  explicit Orienter(const std::vector<FloatKernel::Point>& pts) : pts_(pts) {
    ints_.resize(pts.size());
    small_.resize(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double x = pts[i].x, y = pts[i].y;
      small_[i] = std::fabs(x) < 0x1p26 && std::fabs(y) < 0x1p26 && x == std::trunc(x) &&
                  y == std::trunc(y);
      if (small_[i]) ints_[i] = {static_cast<std::int64_t>(x), static_cast<std::int64_t>(y)};
    }
  }
  int operator()(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    if (small_[a] & small_[b] & small_[c]) {
      const auto &p = ints_[a], &q = ints_[b], &r = ints_[c];
      const std::int64_t v = (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
      return (v > 0) - (v < 0);
    }
    return orient<FloatKernel>(pts_[a], pts_[b], pts_[c]);
  }

 private:
  const std::vector<FloatKernel::Point>& pts_;
  std::vector<Point2<std::int64_t>> ints_;
  std::vector<std::uint8_t> small_;
};

template <>
class Orienter<ExactKernel> {
 public:
  explicit Orienter(const std::vector<ExactKernel::Point>& pts) : pts_(pts) {
    approx_.resize(pts.size());
    err_.resize(pts.size());
    dyadic_.resize(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      dyadic_[i] = ExactKernel::as_double(pts[i].x, approx_[i].x) &&
                   ExactKernel::as_double(pts[i].y, approx_[i].y);
      if (dyadic_[i]) continue;
      // mpq_get_d truncates: |v - d| < ulp(d) <= 2^-52 |d|, plus an absolute
      // term for values at or below the normal range.
      approx_[i] = {pts[i].x.get_d(), pts[i].y.get_d()};
      err_[i] = {std::fabs(approx_[i].x) * 0x1p-52 + 0x1p-1021,
                 std::fabs(approx_[i].y) * 0x1p-52 + 0x1p-1021};
    }
  }
  int operator()(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    const auto &p = approx_[a], &q = approx_[b], &r = approx_[c];
    if (dyadic_[a] && dyadic_[b] && dyadic_[c])
      return fp::diff_det_sign(q.x, p.x, r.y, p.y, q.y, p.y, r.x, p.x);
    // Interval filter: each difference D carries |D - d| <= E (input errors
    // plus its rounding), each product and the final difference add their
    // rounding; the bound is itself computed with rounding, hence the slack.
    constexpr double u = 0x1p-53;
    const auto &ep = err_[a], &eq = err_[b], &er = err_[c];
    const double d1 = q.x - p.x, d2 = r.y - p.y, d3 = q.y - p.y, d4 = r.x - p.x;
    const double e1 = eq.x + ep.x + u * std::fabs(d1), e2 = er.y + ep.y + u * std::fabs(d2);
    const double e3 = eq.y + ep.y + u * std::fabs(d3), e4 = er.x + ep.x + u * std::fabs(d4);
    const double P = d1 * d2, Q = d3 * d4, det = P - Q;
    const double eP = std::fabs(d1) * e2 + std::fabs(d2) * e1 + e1 * e2 + u * std::fabs(P);
    const double eQ = std::fabs(d3) * e4 + std::fabs(d4) * e3 + e3 * e4 + u * std::fabs(Q);
    const double bound = (eP + eQ + u * std::fabs(det)) * (1 + 16 * u) + 0x1p-1000;
    if (std::isfinite(bound) && std::fabs(det) > bound) return det > 0 ? 1 : -1;
    return orient<ExactKernel>(pts_[a], pts_[b], pts_[c]);
  }

 private:
  const std::vector<ExactKernel::Point>& pts_;
  std::vector<Point2<double>> approx_, err_;  // err_: 0 for dyadic points
  std::vector<std::uint8_t> dyadic_;
};

// Per-thread working storage of the sweep and the face tracing: reused from
// call to call (cleared, capacity kept), so a tessellation allocates little
// beyond its result and does not hand pages back to the system and fault them
// in again on the next call. It keeps the capacity of the largest input seen
// on the thread. One sweep at a time per thread (a sweep never starts
// another one).
struct SweepSpace {
  std::vector<GraphEdge> edges;
  std::vector<std::int32_t> wind;
  std::vector<std::uint8_t> live, merge;
  std::vector<std::uint32_t> helper, out_start, out_list, fill, ins, outs;
  std::vector<std::array<std::uint32_t, 2>> diagonals;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> extra;  // a min-heap
  std::vector<std::byte> pool;
  // face tracing
  std::vector<std::array<std::uint32_t, 2>> und;
  std::vector<std::uint8_t> left, seen;
  std::vector<std::uint32_t> start, list, pos, cyc;
  std::vector<std::pair<std::uint32_t, int>> seq, stack;
};

SweepSpace& sweep_space() {
  thread_local SweepSpace space;
  return space;
}

// ---------------------------------------------------------------------------
// The sweep.
// ---------------------------------------------------------------------------
template <Kernel K>
class Sweep {
 public:
  using P = typename K::Point;

  Sweep(const std::vector<P>& pts, const std::vector<GraphEdge>& in, FillRule rule,
        SweepSpace& ws = sweep_space())
      : edges(ws.edges),
        wind(ws.wind),
        live(ws.live),
        diagonals(ws.diagonals),
        pts_(pts),
        orient_(pts),
        rule_(rule),
        ws_(ws),
        out_start_(ws.out_start),
        out_list_(ws.out_list),
        extra_(ws.extra),
        helper_(ws.helper),
        merge_(ws.merge),
        ins_(ws.ins),
        outs_(ws.outs),
        pool_bytes_(reserve_pool(ws, in.size())),
        pool_(ws.pool.data(), pool_bytes_, std::pmr::new_delete_resource()),
        status_(Cmp{this}, &pool_) {
    edges.assign(in.begin(), in.end());
    diagonals.clear();
    extra_.clear();
    const std::size_t n = pts_.size();
    out_start_.assign(n + 1, 0);
    for (const GraphEdge& e : edges) ++out_start_[e.a + 1];
    std::partial_sum(out_start_.begin(), out_start_.end(), out_start_.begin());
    out_list_.resize(edges.size());
    ws_.fill.assign(out_start_.begin(), out_start_.end() - 1);
    for (std::uint32_t i = 0; i < edges.size(); ++i) out_list_[ws_.fill[edges[i].a]++] = i;
    wind.assign(edges.size(), 0);
    live.assign(edges.size(), 0);
    helper_.assign(edges.size(), kNone);
    merge_.assign(edges.size(), 0);
  }
  Sweep(const Sweep&) = delete;
  Sweep& operator=(const Sweep&) = delete;

  // False when two edges cross at a point interior to both (nothing else is
  // usable then). True: `edges` (split and merged where they touched),
  // `wind`, `live` and `diagonals` describe a planar subdivision.
  bool run() {
    const std::uint32_t n = static_cast<std::uint32_t>(pts_.size());
    for (std::uint32_t v = 0; v < n; ++v) {
      if (!event(v)) return false;
    }
    return true;
  }
  bool repaired() const { return repaired_; }
  int orient3(std::uint32_t a, std::uint32_t b, std::uint32_t c) const { return orient_(a, b, c); }

  std::vector<GraphEdge>& edges;
  std::vector<std::int32_t>& wind;  // winding number of the face above (left of a -> b)
  std::vector<std::uint8_t>& live;  // swept (edges that were merged away or cancel are not)
  std::vector<std::array<std::uint32_t, 2>>& diagonals;
  SweepSpace& space() const { return ws_; }

 private:
  struct Key {
    std::uint32_t v;
  };
  struct Cmp {
    using is_transparent = void;
    const Sweep* s;
    bool operator()(std::uint32_t e1, std::uint32_t e2) const { return s->below(e1, e2); }
    bool operator()(std::uint32_t e, Key k) const { return s->side(e, k.v) > 0; }
    bool operator()(Key k, std::uint32_t e) const { return s->side(e, k.v) < 0; }
  };

  // > 0: vertex v is above edge e (left of a -> b); 0: on its line.
  int side(std::uint32_t e, std::uint32_t v) const { return orient3(edges[e].a, edges[e].b, v); }
  // Edge e1 below edge e2 on the sweep line (both active, not crossing).
  bool below(std::uint32_t e1, std::uint32_t e2) const {
    if (e1 == e2) return false;
    const GraphEdge& x = edges[e1];
    const GraphEdge& y = edges[e2];
    if (x.a == y.a) return orient3(x.a, x.b, y.b) > 0;
    if (x.a > y.a) {
      const int s = orient3(y.a, y.b, x.a);
      return s != 0 ? s < 0 : orient3(y.a, y.b, x.b) < 0;
    }
    const int s = orient3(x.a, x.b, y.a);
    return s != 0 ? s > 0 : orient3(x.a, x.b, y.b) > 0;
  }
  bool crossing(std::uint32_t e1, std::uint32_t e2) const {
    const GraphEdge& x = edges[e1];
    const GraphEdge& y = edges[e2];
    if (x.a == y.a || x.a == y.b || x.b == y.a || x.b == y.b) return false;
    const int o1 = orient3(x.a, x.b, y.a), o2 = orient3(x.a, x.b, y.b);
    if (o1 == 0 || o2 == 0 || o1 == o2) return false;
    const int o3 = orient3(y.a, y.b, x.a), o4 = orient3(y.a, y.b, x.b);
    return o3 != 0 && o4 != 0 && o3 != o4;
  }
  std::uint32_t add_edge(std::uint32_t a, std::uint32_t b, std::int32_t w) {
    edges.push_back({a, b, w});
    wind.push_back(0);
    live.push_back(0);
    helper_.push_back(kNone);
    merge_.push_back(0);
    return static_cast<std::uint32_t>(edges.size() - 1);
  }
  void add_diagonal(std::uint32_t u, std::uint32_t v) {
    diagonals.push_back({std::min(u, v), std::max(u, v)});
  }

  // The out-edges of v sorted bottom to top, collinear ones merged: the
  // shortest keeps the sum of their multiplicities, each longer one is cut to
  // start at the shorter one's far end (handled at that vertex).
  void collect_out(std::uint32_t v) {
    for (std::uint32_t i = out_start_[v]; i < out_start_[v + 1]; ++i) outs_.push_back(out_list_[i]);
    while (!extra_.empty() && extra_.front().first == v) {
      outs_.push_back(extra_.front().second);
      std::pop_heap(extra_.begin(), extra_.end(), std::greater<>());
      extra_.pop_back();
    }
    if (outs_.size() < 2) return;
    std::sort(outs_.begin(), outs_.end(), [&](std::uint32_t e1, std::uint32_t e2) {
      const int s = orient3(v, edges[e1].b, edges[e2].b);
      return s != 0 ? s > 0 : edges[e1].b < edges[e2].b;
    });
    std::size_t n = 0;
    for (std::size_t i = 0; i < outs_.size(); ++i) {
      const std::uint32_t e = outs_[i];
      if (n > 0) {
        const std::uint32_t f = outs_[n - 1];  // shorter or equal, same direction
        if (orient3(v, edges[f].b, edges[e].b) == 0) {
          repaired_ = true;
          edges[f].w += edges[e].w;
          if (edges[e].b != edges[f].b) {
            edges[e].a = edges[f].b;
            extra_.emplace_back(edges[e].a, e);
            std::push_heap(extra_.begin(), extra_.end(), std::greater<>());
          }
          continue;
        }
      }
      outs_[n++] = e;
    }
    outs_.resize(n);
  }

  bool event(std::uint32_t v) {
    outs_.clear();
    ins_.clear();
    auto [lo, hi] = status_.equal_range(Key{v});
    for (auto it = lo; it != hi; ++it) {
      const std::uint32_t e = *it;
      if (edges[e].b != v) {  // v lies inside e: split it there
        repaired_ = true;
        const std::uint32_t f = add_edge(v, edges[e].b, edges[e].w);
        edges[e].b = v;
        outs_.push_back(f);
      }
      ins_.push_back(e);
    }
    collect_out(v);
    std::erase_if(outs_, [&](std::uint32_t e) { return edges[e].w == 0; });
    const std::size_t k = ins_.size(), m = outs_.size();
    if (k == 0 && m == 0) return true;  // a point without edges
    const std::uint32_t B = lo == status_.begin() ? kNone : *std::prev(lo);
    const std::uint32_t A = hi == status_.end() ? kNone : *hi;
    const std::int32_t wb = B == kNone ? 0 : wind[B];
    const bool filled_b = fills(rule_, wb);

    // Monotone decomposition. The face above edge e has helper_[e], the last
    // vertex swept on its boundary; merge_[e] marks a helper where two filled
    // faces joined (it needs a diagonal to the next vertex of the face).
    if (k == 0) {
      if (filled_b) add_diagonal(helper_[B], v);  // split: v inside a filled face
    } else {
      if (B != kNone && merge_[B] && filled_b) add_diagonal(helper_[B], v);
      for (std::uint32_t e : ins_)
        if (merge_[e] && fills(rule_, wind[e])) add_diagonal(helper_[e], v);
    }
    if (B != kNone) {
      helper_[B] = v;
      merge_[B] = static_cast<std::uint8_t>(m == 0 && filled_b);
    }

    const auto hint = status_.erase(lo, hi);
    std::int32_t w = wb;
    for (std::uint32_t e : outs_) {
      w += edges[e].w;
      wind[e] = w;
      helper_[e] = v;
      merge_[e] = 0;
      live[e] = 1;
      status_.emplace_hint(hint, e);
    }
    if (m == 0) {
      if (B != kNone && A != kNone && crossing(B, A)) return false;
    } else {
      if (B != kNone && crossing(B, outs_.front())) return false;
      if (A != kNone && crossing(outs_.back(), A)) return false;
    }
    return true;
  }

  const std::vector<P>& pts_;
  Orienter<K> orient_;
  FillRule rule_;
  SweepSpace& ws_;
  std::vector<std::uint32_t>&out_start_, &out_list_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>>& extra_;  // min-heap by vertex
  std::vector<std::uint32_t>& helper_;
  std::vector<std::uint8_t>& merge_;
  std::vector<std::uint32_t>&ins_, &outs_;
  // Status nodes come from a monotonic arena over the workspace's buffer
  // (about 64 bytes per edge; beyond it, from the heap).
  static std::size_t reserve_pool(SweepSpace& ws, std::size_t edges) {
    ws.pool.resize(std::max<std::size_t>({4096, ws.pool.size(), edges * 64}));
    return ws.pool.size();
  }
  std::size_t pool_bytes_;
  std::pmr::monotonic_buffer_resource pool_;
  std::pmr::set<std::uint32_t, Cmp> status_;
  bool repaired_ = false;
};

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
  seq.clear();
  {
    std::size_t i = (L + 1) % n, j = (L + n - 1) % n;  // lower forward, upper backward
    seq.emplace_back(cyc[L], 0);
    std::uint32_t last_lo = cyc[L], last_up = cyc[L];
    while (i != R || j != R) {
      const bool take_lo = j == R || (i != R && cyc[i] < cyc[j]);
      if (take_lo) {
        if (cyc[i] < last_lo) throw std::logic_error("tessellation: face not monotone");
        last_lo = cyc[i];
        seq.emplace_back(cyc[i], 0);
        i = (i + 1) % n;
      } else {
        if (cyc[j] < last_up) throw std::logic_error("tessellation: face not monotone");
        last_up = cyc[j];
        seq.emplace_back(cyc[j], 1);
        j = (j + n - 1) % n;
      }
    }
    seq.emplace_back(cyc[R], 0);
  }
  auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const int o = orient3(a, b, c);
    if (o == 0) throw std::logic_error("tessellation: degenerate triangle in a monotone face");
    if (o > 0)
      out.push_back({a, b, c});
    else
      out.push_back({a, c, b});
  };
  stack.clear();
  stack.push_back(seq[0]);
  stack.push_back(seq[1]);
  for (std::size_t j = 2; j + 1 < n; ++j) {
    const auto u = seq[j];
    if (u.second != stack.back().second) {
      for (std::size_t i = 0; i + 1 < stack.size(); ++i)
        emit(u.first, stack[i].first, stack[i + 1].first);
      stack.clear();
      stack.push_back(seq[j - 1]);
      stack.push_back(u);
    } else {
      auto last = stack.back();
      stack.pop_back();
      while (!stack.empty()) {
        const auto top = stack.back();
        const int o = orient3(top.first, last.first, u.first);
        // Lower chain: the diagonal u-top is inside iff top, last, u turn left.
        if (u.second == 0 ? o <= 0 : o >= 0) break;
        emit(top.first, last.first, u.first);
        last = top;
        stack.pop_back();
      }
      stack.push_back(last);
      stack.push_back(u);
    }
  }
  const auto u = seq[n - 1];
  for (std::size_t i = 0; i + 1 < stack.size(); ++i)
    emit(u.first, stack[i].first, stack[i + 1].first);
}

// Traces the faces of the swept subdivision (edges + diagonals) and
// triangulates the filled ones. Triangles in graph vertex ids.
template <Kernel K>
std::vector<Triangle> triangulate_faces(const std::vector<typename K::Point>& pts,
                                        const Sweep<K>& s, FillRule rule) {
  // Undirected edges: half-edge 2u runs a -> b (its left is the face above),
  // 2u + 1 runs b -> a.
  SweepSpace& ws = s.space();
  auto& und = ws.und;
  auto& left = ws.left;  // per half-edge: filled face on its left
  und.clear();
  left.clear();
  for (std::size_t e = 0; e < s.edges.size(); ++e) {
    if (!s.live[e]) continue;
    und.push_back({s.edges[e].a, s.edges[e].b});
    left.push_back(fills(rule, s.wind[e]));
    left.push_back(fills(rule, s.wind[e] - s.edges[e].w));
  }
  for (const auto& d : s.diagonals) {
    und.push_back(d);
    left.push_back(1);
    left.push_back(1);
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
    if (e - b > 1) {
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
    const std::uint32_t deg = start[v + 1] - start[v];
    const std::uint32_t p = pos[t] - start[v];
    return static_cast<std::size_t>(list[start[v] + (p + deg - 1) % deg]);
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
// Noding (general path).
// ---------------------------------------------------------------------------

// Pairs of edges whose x-intervals and y-intervals overlap (a sweep over x).
template <class Pts, class F>
void candidate_pairs(const Pts& pts, const std::vector<GraphEdge>& edges, F&& f) {
  std::vector<std::uint32_t> order(edges.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t i, std::uint32_t j) { return edges[i].a < edges[j].a; });
  std::vector<std::uint32_t> active;
  for (std::uint32_t i : order) {
    const auto& p = pts[edges[i].a];
    const auto& q = pts[edges[i].b];
    const auto& ylo = p.y < q.y ? p.y : q.y;
    const auto& yhi = p.y < q.y ? q.y : p.y;
    std::size_t keep = 0;
    for (std::uint32_t j : active) {
      const auto& a = pts[edges[j].a];
      const auto& b = pts[edges[j].b];
      if (b.x < p.x) continue;
      active[keep++] = j;
      if ((a.y < b.y ? b.y : a.y) < ylo || yhi < (a.y < b.y ? a.y : b.y)) continue;
      f(i, j);
    }
    active.resize(keep);
    active.push_back(i);
  }
}

// Exact kernel: split every edge at its crossings with the others. Each
// crossing is constructed once; points are ordered once (merged with the
// vertices, which are sorted already), after which everything is integer ids
// (ids are in lexicographic order, and so is every point along an edge).
template <Kernel K>
Graph<K> node_exact(const Graph<K>& g) {
  using P = typename K::Point;
  const Orienter<K> orient3(g.pts);
  std::vector<std::vector<std::uint32_t>> on(g.edges.size());  // crossings on each edge
  std::vector<P> fresh;
  // Integer vertices below 2^40 (integer input): their crossings are built in
  // int128, p + (N / D)(q - p) with every term < 2^124, and reduced once.
  std::vector<std::array<std::int64_t, 2>> ints(g.pts.size());
  std::vector<std::uint8_t> is_int(g.pts.size(), 0);
  for (std::size_t i = 0; i < g.pts.size(); ++i) {
    const auto& p = g.pts[i];
    if (p.x.get_den() != 1 || p.y.get_den() != 1) continue;
    if (mpz_sizeinbase(p.x.get_num_mpz_t(), 2) > 40 || mpz_sizeinbase(p.y.get_num_mpz_t(), 2) > 40)
      continue;
    is_int[i] = 1;
    ints[i] = {p.x.get_num().get_si(), p.y.get_num().get_si()};
  }
  auto crossing = [&](std::uint32_t pi, std::uint32_t qi, std::uint32_t ai, std::uint32_t bi) {
    if (is_int[pi] & is_int[qi] & is_int[ai] & is_int[bi]) {
      const auto &p = ints[pi], &q = ints[qi], &a = ints[ai], &b = ints[bi];
      const int128 dx = q[0] - p[0], dy = q[1] - p[1], ex = b[0] - a[0], ey = b[1] - a[1];
      int128 d = dx * ey - dy * ex, n = int128(a[0] - p[0]) * ey - int128(a[1] - p[1]) * ex;
      if (d < 0) d = -d, n = -n;
      const mpz_class den = mpz_from_int128(d);
      Rational x(mpz_from_int128(int128(p[0]) * d + n * dx), den);
      Rational y(mpz_from_int128(int128(p[1]) * d + n * dy), den);
      x.canonicalize();
      y.canonicalize();
      return P{std::move(x), std::move(y)};
    }
    return K::intersect_lines(g.pts[pi], g.pts[qi], g.pts[ai], g.pts[bi]);
  };
  candidate_pairs(g.pts, g.edges, [&](std::uint32_t i, std::uint32_t j) {
    const GraphEdge& x = g.edges[i];
    const GraphEdge& y = g.edges[j];
    if (x.a == y.a || x.a == y.b || x.b == y.a || x.b == y.b) return;
    const int o1 = orient3(x.a, x.b, y.a), o2 = orient3(x.a, x.b, y.b);
    if (o1 == 0 || o2 == 0 || o1 == o2) return;
    const int o3 = orient3(y.a, y.b, x.a), o4 = orient3(y.a, y.b, x.b);
    if (o3 == 0 || o4 == 0 || o3 == o4) return;
    fresh.push_back(crossing(x.a, x.b, y.a, y.b));
    const auto f = static_cast<std::uint32_t>(fresh.size() - 1);
    on[i].push_back(f);
    on[j].push_back(f);
  });
  std::vector<std::uint32_t> ord(fresh.size());
  std::iota(ord.begin(), ord.end(), 0u);
  std::sort(ord.begin(), ord.end(),
            [&](std::uint32_t a, std::uint32_t b) { return lex_less(fresh[a], fresh[b]); });
  Graph<K> out;
  out.pts.reserve(g.pts.size() + fresh.size());
  out.src.reserve(g.pts.size() + fresh.size());
  std::vector<std::uint32_t> old_id(g.pts.size()), fresh_id(fresh.size());
  for (std::size_t i = 0, j = 0; i < g.pts.size() || j < ord.size();) {
    const bool old = j == ord.size() || (i < g.pts.size() && !lex_less(fresh[ord[j]], g.pts[i]));
    const P& p = old ? g.pts[i] : fresh[ord[j]];
    if (out.pts.empty() || !(out.pts.back() == p)) {  // equal points share an id
      out.src.push_back(old ? g.src[i] : kNone);
      out.pts.push_back(old ? g.pts[i] : std::move(fresh[ord[j]]));
    }
    const auto id = static_cast<std::uint32_t>(out.pts.size() - 1);
    if (old)
      old_id[i++] = id;
    else
      fresh_id[ord[j++]] = id;
  }
  std::vector<std::uint32_t> mid;
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    mid.clear();
    for (std::uint32_t f : on[e]) mid.push_back(fresh_id[f]);
    std::sort(mid.begin(), mid.end());
    mid.erase(std::unique(mid.begin(), mid.end()), mid.end());
    std::uint32_t prev = old_id[g.edges[e].a];
    for (std::uint32_t cur : mid) {
      out.edges.push_back({prev, cur, g.edges[e].w});
      prev = cur;
    }
    out.edges.push_back({prev, old_id[g.edges[e].b], g.edges[e].w});
  }
  merge_edges(out.edges);
  return out;
}

// Rounded kernels: the grid of the snap rounding.
template <Kernel K>
struct Grid {
  int exp = 0;  // float: grid unit 2^(exp - 52)
  GridPoint to_grid(const typename K::Point& p) const {
    if constexpr (std::is_same_v<K, FixedKernel>) {
      return {p.x, p.y};
    } else {
      return {round(p.x), round(p.y)};
    }
  }
  typename K::Point from_grid(const GridPoint& g) const {
    if constexpr (std::is_same_v<K, FixedKernel>) {
      return {static_cast<std::int32_t>(g[0]), static_cast<std::int32_t>(g[1])};
    } else {
      return {std::ldexp(static_cast<double>(g[0]), exp - 52),
              std::ldexp(static_cast<double>(g[1]), exp - 52)};
    }
  }

 private:
  std::int64_t round(double v) const {  // floor(v / unit + 1/2), exactly
    const double s = std::ldexp(v, 52 - exp);
    const double f = std::floor(s);
    return static_cast<std::int64_t>(s - f >= 0.5 ? f + 1 : f);
  }
};

template <Kernel K>
Graph<K> snap(const Graph<K>& g, const Grid<K>& grid) {
  GridGraph in;
  in.pts.reserve(g.pts.size());
  for (const auto& p : g.pts) in.pts.push_back(grid.to_grid(p));
  // Rounding keeps the order (weakly); equal neighbours merge.
  std::vector<std::uint32_t> remap(g.pts.size());
  {
    std::size_t n = 0;
    for (std::size_t i = 0; i < in.pts.size(); ++i) {
      if (n == 0 || in.pts[n - 1] != in.pts[i]) in.pts[n++] = in.pts[i];
      remap[i] = static_cast<std::uint32_t>(n - 1);
    }
    in.pts.resize(n);
  }
  for (const GraphEdge& e : g.edges) {
    const std::uint32_t a = remap[e.a], b = remap[e.b];
    if (a != b) in.edges.push_back({a, b, e.w});
  }
  merge_edges(in.edges);
  const GridGraph sn = detail::snap_round(in);
  Graph<K> out;
  out.pts.reserve(sn.pts.size());
  for (const auto& q : sn.pts) out.pts.push_back(grid.from_grid(q));
  out.edges = sn.edges;
  out.src.assign(sn.pts.size(), kNone);
  return out;
}

// ---------------------------------------------------------------------------
// In-circle (constrained Delaunay flips).
// ---------------------------------------------------------------------------

// > 0 iff d lies strictly inside the circle through the counter-clockwise a, b, c.
template <Kernel K>
int incircle(const typename K::Point& a, const typename K::Point& b, const typename K::Point& c,
             const typename K::Point& d) {
  if constexpr (!std::is_same_v<K, ExactKernel>) {
    // Shewchuk's filter: |error| <= (10 + 96 u) u * permanent for doubles
    // (the fixed kernel's int32 values and their differences are exact
    // doubles). Skipped when the permanent is tiny (underflow) .
    const double adx = double(a.x) - double(d.x), ady = double(a.y) - double(d.y);
    const double bdx = double(b.x) - double(d.x), bdy = double(b.y) - double(d.y);
    const double cdx = double(c.x) - double(d.x), cdy = double(c.y) - double(d.y);
    const double bc = bdx * cdy - cdx * bdy, ca = cdx * ady - adx * cdy, ab = adx * bdy - bdx * ady;
    const double al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy, cl = cdx * cdx + cdy * cdy;
    const double det = al * bc + bl * ca + cl * ab;
    const double perm = (std::fabs(bdx * cdy) + std::fabs(cdx * bdy)) * al +
                        (std::fabs(cdx * ady) + std::fabs(adx * cdy)) * bl +
                        (std::fabs(adx * bdy) + std::fabs(bdx * ady)) * cl;
    constexpr double u = 0x1p-53;
    const double bound = (10.0 + 96.0 * u) * u * perm;
    if (perm > 0x1p-800 && std::isfinite(perm)) {
      if (det > bound) return 1;
      if (-det > bound) return -1;
    }
  }
  const Rational dx = K::to_rational(d.x, 0), dy = K::to_rational(d.y, 0);
  const Rational adx = K::to_rational(a.x, 0) - dx, ady = K::to_rational(a.y, 0) - dy;
  const Rational bdx = K::to_rational(b.x, 0) - dx, bdy = K::to_rational(b.y, 0) - dy;
  const Rational cdx = K::to_rational(c.x, 0) - dx, cdy = K::to_rational(c.y, 0) - dy;
  const Rational det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                       (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                       (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
  return sgn(det);
}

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
    if (incircle<K>(pts[a], pts[b], pts[c], pts[d]) <= 0) continue;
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
void check_input(std::span<const Ring<typename K::FT>> rings) {
  std::size_t total = 0;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    total += rings[r].size();
    if constexpr (std::is_same_v<K, FloatKernel>) {
      for (std::size_t j = 0; j < rings[r].size(); ++j) {
        const auto& p = rings[r][j];
        if (FloatKernel::in_domain(p.x) && FloatKernel::in_domain(p.y)) [[likely]]
          continue;
        const std::string where =
            "triangulate: ring " + std::to_string(r) + " vertex " + std::to_string(j);
        FloatKernel::check(p.x, where);
        FloatKernel::check(p.y, where);
      }
    } else if constexpr (std::is_same_v<K, FixedKernel>) {
      for (std::size_t j = 0; j < rings[r].size(); ++j)
        if (rings[r][j].x == INT32_MIN || rings[r][j].y == INT32_MIN)
          throw InvalidInput("triangulate: ring " + std::to_string(r) + " vertex " +
                             std::to_string(j) +
                             ": coordinate -2147483648 is outside the fixed kernel range |v| <= "
                             "2^31 - 1");
    }
  }
  if (total >= kNone)
    throw InvalidInput("triangulate: " + std::to_string(total) +
                       " vertices; at most 2^32 - 2 are supported");
}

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
  check_input<K>(rings);
  Swept<K> res(graph_space<K>());
  for (const auto& r : rings) res.input.insert(res.input.end(), r.begin(), r.end());
  const std::size_t N = res.input.size();
  Graph<K>& g = res.graph;
  g.pts.clear();
  g.src.clear();
  g.edges.clear();
  std::vector<std::uint32_t>& gid = g.gid;
  gid.resize(N);
  {
    std::vector<std::uint32_t>& order = g.order;
    order.resize(N);
    std::iota(order.begin(), order.end(), 0u);
    if constexpr (std::is_same_v<K, ExactKernel>) {
      std::sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) {
        if (lex_less(res.input[i], res.input[j])) return true;
        if (lex_less(res.input[j], res.input[i])) return false;
        return i < j;
      });
    } else {  // sort the coordinates themselves (no indirection)
      auto& keyed = g.keyed;
      keyed.resize(N);
      for (std::uint32_t i = 0; i < N; ++i) keyed[i] = {res.input[i].x, res.input[i].y, i};
      std::sort(keyed.begin(), keyed.end(), [](const auto& p, const auto& q) {
        return p.x < q.x || (p.x == q.x && (p.y < q.y || (p.y == q.y && p.i < q.i)));
      });
      for (std::uint32_t i = 0; i < N; ++i) order[i] = keyed[i].i;
    }
    for (std::uint32_t i : order) {
      if (g.pts.empty() || !(g.pts.back() == res.input[i])) {
        g.pts.push_back(res.input[i]);
        g.src.push_back(i);
      }
      gid[i] = static_cast<std::uint32_t>(g.pts.size() - 1);
    }
  }
  {
    std::size_t base = 0;
    for (const auto& r : rings) {
      for (std::size_t j = 0; j < r.size(); ++j) {
        const std::uint32_t a = gid[base + j], b = gid[base + (j + 1) % r.size()];
        if (a < b)
          g.edges.push_back({a, b, 1});
        else if (b < a)
          g.edges.push_back({b, a, -1});
      }
      base += r.size();
    }
    // Not merged here: the sweep merges equal edges (and drops those that
    // cancel) as it meets them, at the cost of one angular sort per vertex.
  }

  auto finish = [&](Sweep<K>& s) {
    if (opts.delaunay)
      for (std::size_t e = 0; e < s.edges.size(); ++e)
        if (s.live[e]) res.constrained.insert(edge_key(s.edges[e].a, s.edges[e].b));
    res.tris = triangulate_faces<K>(g.pts, s, opts.fill);
  };
  {
    Sweep<K> s(g.pts, g.edges, opts.fill);
    if (s.run()) {
      res.path = s.repaired() ? TessPath::touching : TessPath::simple;
      finish(s);
      return res;
    }
  }
  res.path = TessPath::general;
  if (no_general) return res;
  if constexpr (std::is_same_v<K, ExactKernel>) {
    g = node_exact(g);
  } else {
    Grid<K> grid;
    if constexpr (std::is_same_v<K, FloatKernel>) {
      double mag = 0;
      for (const P& p : g.pts) mag = std::max({mag, std::fabs(p.x), std::fabs(p.y)});
      if (mag > 0) std::frexp(mag, &grid.exp);
    }
    g = snap(g, grid);
    for (std::size_t i = 0; i < N; ++i) {
      res.input[i] = grid.from_grid(grid.to_grid(res.input[i]));
      const auto it = std::lower_bound(g.pts.begin(), g.pts.end(), res.input[i], lex_less<P>);
      std::uint32_t& s = g.src[static_cast<std::size_t>(it - g.pts.begin())];
      s = std::min(s, static_cast<std::uint32_t>(i));
    }
  }
  Sweep<K> s(g.pts, g.edges, opts.fill);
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
  for (std::size_t v = 0; v < id.size(); ++v)  // Steiner points in sweep order
    if (id[v] == kNone - 1) {
      id[v] = static_cast<std::uint32_t>(vertices.size());
      vertices.push_back(sw.graph.pts[v]);
    }
  return id;
}

template <class T>
std::vector<Ring<T>> rings_of(const MultiPolygon<T>& mp) {
  std::vector<Ring<T>> rings;
  for (const auto& poly : mp)
    for (std::size_t i = 0; i < poly.num_rings(); ++i) rings.push_back(poly.ring(i));
  return rings;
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

// Exact kernel, every coordinate exactly a double (data that came from
// doubles or integers): without crossings the float kernel makes the same
// decisions (its predicates are exact) and constructs nothing, so its
// triangles are the exact kernel's; only the vertex array is rational.
// nullopt when a coordinate is not a double or the input needs Steiner points.
std::optional<Triangulation<Rational>> exact_via_doubles(std::span<const Ring<Rational>> rings,
                                                         const TessOptions& opts) {
  std::vector<Ring<double>> d(rings.size());
  for (std::size_t r = 0; r < rings.size(); ++r) {
    d[r].resize(rings[r].size());
    for (std::size_t j = 0; j < rings[r].size(); ++j)
      if (!ExactKernel::as_double(rings[r][j].x, d[r][j].x) ||
          !ExactKernel::as_double(rings[r][j].y, d[r][j].y))
        return std::nullopt;
  }
  Swept<FloatKernel> sw = tessellate<FloatKernel>(std::span<const Ring<double>>(d), opts, true);
  if (sw.path == TessPath::general) return std::nullopt;
  if (opts.delaunay) delaunay_flips<FloatKernel>(sw.graph.pts, sw.tris, sw.constrained);
  Triangulation<Rational> out;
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
  if constexpr (std::is_same_v<K, ExactKernel>) {
    if (auto t = exact_via_doubles(rings, opts)) return std::move(*t);
  }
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
  const auto rings = rings_of(mp);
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
  const auto rings = rings_of(mp);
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
