// Internal: the planar machinery shared by tessellation (src/tess/triangulate.cpp)
// and the Boolean operations (src/clip/boolean.cpp): the vertex-sorted edge
// graph, exact orientation of graph vertices, the sweep (winding labels,
// touching repair, crossing detection, monotone-decomposition diagonals),
// exact noding and snap rounding. See docs/ALGORITHMS.md, "Tessellation" and
// "Boolean operations".
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory_resource>
#include <numeric>
#include <optional>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "clipkit/core/error.hpp"
#include "clipkit/core/fill_rule.hpp"
#include "clipkit/core/homogeneous.hpp"
#include "clipkit/core/kernel.hpp"
#include "clipkit/core/polygon.hpp"
#include "clipkit/core/rational.hpp"
#include "snap_round.hpp"
#include "workspace.hpp"

namespace clipkit::tess::detail {

inline constexpr std::uint32_t kNone = 0xffffffffu;
using clipkit::detail::lex_less;

// Sort by (a, b), sum multiplicities of equal pairs, drop zero.
inline void merge_edges(std::vector<GraphEdge>& edges) {
  auto by_ends = [](const GraphEdge& x, const GraphEdge& y) {
    return x.a < y.a || (x.a == y.a && x.b < y.b);
  };
  // (Often sorted already: the edges of rounded points in order.)
  if (!std::is_sorted(edges.begin(), edges.end(), by_ends))
    std::sort(edges.begin(), edges.end(), by_ends);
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
  // After snap rounding (rounded kernels' general path): per edge, an input
  // segment whose g/sqrt2 tube contains it (GridGraph::src); else empty.
  std::vector<std::uint32_t> edge_src;
  std::vector<std::uint32_t> order, gid;  // scratch of the construction
  struct Keyed {
    typename K::FT x, y;
    std::uint32_t i;
  };
  std::vector<Keyed> keyed;
  std::vector<std::uint64_t> packed;  // int32 coordinates: (x, y, index) in one key
  struct RadixItem {
    std::uint64_t key[2];  // x's key (and y's for the float kernel; fixed: x, y in one)
    std::uint32_t i;
  };
  std::vector<RadixItem> radix, radix_tmp;
  void trim(std::size_t& budget) {
    pts.clear();  // exact kernel: frees the rationals' limbs
    keep_within_all(budget, pts, src, edges, edge_src, order, gid, keyed, packed, radix, radix_tmp);
  }
};

template <Kernel K>
Graph<K>& graph_space() {
  thread_local Graph<K> g;
  return g;
}

// Validates ring coordinates for kernel K (K::valid / K::validate: float NaN,
// infinite or outside the domain, fixed -2^31; InvalidInput naming `where` +
// "r vertex j"); more than 2^32 - 2 vertices in all (counting `already`
// vertices checked before). Returns the vertex count.
template <Kernel K>
std::size_t check_rings(std::span<const std::vector<typename K::Point>> rings,
                        std::string_view where, std::size_t already = 0) {
  std::size_t total = already;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    total += rings[r].size();
    for (std::size_t j = 0; j < rings[r].size(); ++j) {
      const auto& p = rings[r][j];
      if ((int(K::valid(p.x)) & int(K::valid(p.y))) != 0) [[likely]]
        continue;
      const std::string at =
          std::string(where) + std::to_string(r) + " vertex " + std::to_string(j);
      K::validate(p.x, at);
      K::validate(p.y, at);
    }
  }
  if (total >= kNone)
    throw InvalidInput(std::string(where.substr(0, where.find(':') + 1)) + " " +
                       std::to_string(total) + " vertices; at most 2^32 - 2 are supported");
  return total;
}

// Order-preserving unsigned keys of coordinates: equal values get equal
// keys (the float kernel's -0 and +0 are one value; NaN never gets here).
inline std::uint64_t radix_key(double v) {
  if (v == 0) v = 0;  // -0 -> +0
  const auto bits = std::bit_cast<std::uint64_t>(v);
  return bits >> 63 ? ~bits : bits | (std::uint64_t(1) << 63);
}

// g.order = the input indices sorted by (x, y, index): a least significant
// digit radix sort (stable, so equal points keep their index order) over
// the keys' bytes, y's first, skipping the bytes on which every key agrees.
// Integer coordinates (the fixed kernel's, and float data whose values are
// all integers in the int32 range) make one 64-bit key per point.
template <Kernel K>
void radix_order(Graph<K>& g, const std::vector<typename K::Point>& input) {
  const std::size_t N = input.size();
  auto &items = g.radix, &tmp = g.radix_tmp;
  items.resize(N);
  tmp.resize(N);
  auto pack = [](std::int32_t x, std::int32_t y) {
    const auto ux = static_cast<std::uint32_t>(x) ^ 0x80000000u;
    const auto uy = static_cast<std::uint32_t>(y) ^ 0x80000000u;
    return (std::uint64_t(ux) << 32) | uy;
  };
  int words = 1;
  if constexpr (std::is_same_v<typename K::FT, std::int32_t>) {  // int32 coordinates: one key
    for (std::uint32_t i = 0; i < N; ++i) items[i] = {{pack(input[i].x, input[i].y), 0}, i};
  } else {
    auto int32 = [](double v) { return v == std::trunc(v) && std::fabs(v) < 0x1p31; };
    bool ints = true;
    for (std::uint32_t i = 0; i < N && ints; ++i) ints = int32(input[i].x) && int32(input[i].y);
    if (ints) {
      for (std::uint32_t i = 0; i < N; ++i)
        items[i] = {
            {pack(static_cast<std::int32_t>(input[i].x), static_cast<std::int32_t>(input[i].y)), 0},
            i};
    } else {
      words = 2;
      for (std::uint32_t i = 0; i < N; ++i)
        items[i] = {{radix_key(input[i].x), radix_key(input[i].y)}, i};
    }
  }
  for (int w = words - 1; w >= 0; --w) {
    std::array<std::array<std::uint32_t, 256>, 8> count{};
    for (const auto& it : items)
      for (int b = 0; b < 8; ++b) ++count[b][(it.key[w] >> (8 * b)) & 0xff];
    for (int b = 0; b < 8; ++b) {
      auto& c = count[b];
      if (*std::max_element(c.begin(), c.end()) == N) continue;  // one digit everywhere
      std::uint32_t sum = 0;
      for (auto& v : c) {
        const std::uint32_t t = v;
        v = sum;
        sum += t;
      }
      for (const auto& it : items) tmp[c[(it.key[w] >> (8 * b)) & 0xff]++] = it;
      items.swap(tmp);
    }
  }
  for (std::size_t i = 0; i < N; ++i) g.order[i] = items[i].i;
}

// g.order by one sort of 64-bit integers for int32 coordinates whose
// ranges and index fit in 64 bits together (key = (x - min x, y - min y, i),
// so the integer order is the (x, y, index) order), up to 2^14 points
// (measured faster than the comparison sort on star1000's 1,000 points and
// than the radix sort on hilbert's 4,096; beyond 2^14 the radix sort's linear
// passes are kept, not measured against it). False, with g.order untouched,
// when that does not apply.
template <Kernel K>
bool packed_order(Graph<K>& g, const std::vector<typename K::Point>& input) {
  using FT = typename K::FT;
  if constexpr (!std::is_integral_v<FT> || sizeof(FT) > 4) {  // 32-bit integer coordinates
    return false;
  } else {
    const std::size_t N = input.size();
    if (N == 0 || N > (std::size_t(1) << 14)) return false;
    std::int64_t minx = input[0].x, maxx = minx, miny = input[0].y, maxy = miny;
    for (const auto& p : input) {
      minx = std::min<std::int64_t>(minx, p.x), maxx = std::max<std::int64_t>(maxx, p.x);
      miny = std::min<std::int64_t>(miny, p.y), maxy = std::max<std::int64_t>(maxy, p.y);
    }
    const int bi = std::bit_width(N - 1), by = std::bit_width(std::uint64_t(maxy - miny));
    const int bx = std::bit_width(std::uint64_t(maxx - minx));
    if (bx + by + bi > 64) return false;
    auto& keys = g.packed;
    keys.resize(N);
    const int ys = bi, xs = bi + by;  // (xs < 64: by + bi <= 64 - bx and bx >= 0; x's shift
                                      //  is 64 only when bx = 0, then x contributes nothing)
    for (std::uint32_t i = 0; i < N; ++i) {
      const auto dx = std::uint64_t(std::int64_t(input[i].x) - minx);
      const auto dy = std::uint64_t(std::int64_t(input[i].y) - miny);
      keys[i] = (xs < 64 ? dx << xs : 0) | (dy << ys) | i;
    }
    std::sort(keys.begin(), keys.end());
    const std::uint64_t mask = bi == 0 ? 0 : (std::uint64_t(1) << bi) - 1;
    for (std::size_t k = 0; k < N; ++k) g.order[k] = static_cast<std::uint32_t>(keys[k] & mask);
    return true;
  }
}

// Fills g.pts (the distinct input points, lexicographically sorted), g.src
// (the smallest input index at each) and g.gid (input index -> point id);
// clears g.edges.
template <Kernel K>
void sort_points(Graph<K>& g, const std::vector<typename K::Point>& input) {
  const std::size_t N = input.size();
  g.pts.clear();
  g.src.clear();
  g.edges.clear();
  g.edge_src.clear();
  std::vector<std::uint32_t>& gid = g.gid;
  gid.resize(N);
  std::vector<std::uint32_t>& order = g.order;
  order.resize(N);
  std::iota(order.begin(), order.end(), 0u);
  if constexpr (!std::is_arithmetic_v<typename K::FT>) {  // no radix key: compare
    std::sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) {
      if (lex_less(input[i], input[j])) return true;
      if (lex_less(input[j], input[i])) return false;
      return i < j;
    });
  } else if (!packed_order(g, input)) {
    if (N < 1024) {  // sort the coordinates themselves (no indirection)
      auto& keyed = g.keyed;
      keyed.resize(N);
      for (std::uint32_t i = 0; i < N; ++i) keyed[i] = {input[i].x, input[i].y, i};
      std::sort(keyed.begin(), keyed.end(), [](const auto& p, const auto& q) {
        return p.x < q.x || (p.x == q.x && (p.y < q.y || (p.y == q.y && p.i < q.i)));
      });
      for (std::uint32_t i = 0; i < N; ++i) order[i] = keyed[i].i;
    } else {
      radix_order(g, input);
    }
  }
  if constexpr (std::is_trivially_copyable_v<typename K::Point>) {
    // Written in place (no push_back per point), then cut to the distinct count.
    g.pts.resize(N);
    g.src.resize(N);
    std::size_t n = 0;
    for (std::uint32_t i : order) {
      if (n == 0 || !(g.pts[n - 1] == input[i])) {
        g.pts[n] = input[i];
        g.src[n++] = i;
      }
      gid[i] = static_cast<std::uint32_t>(n - 1);
    }
    g.pts.resize(n);
    g.src.resize(n);
  } else {
    for (std::uint32_t i : order) {
      if (g.pts.empty() || !(g.pts.back() == input[i])) {
        g.pts.push_back(input[i]);
        g.src.push_back(i);
      }
      gid[i] = static_cast<std::uint32_t>(g.pts.size() - 1);
    }
  }
}

// Appends the closed edges of `rings` (input indices from `base` on, as
// sort_points numbered them) with multiplicity +unit where the ring runs
// from the smaller point id to the larger, -unit the other way; edges
// between equal points are skipped. Returns the index after the last vertex.
template <Kernel K, class Rings>
std::size_t add_ring_edges(Graph<K>& g, const Rings& rings, std::size_t base, std::int64_t unit) {
  for (const auto& r : rings) {
    for (std::size_t j = 0; j < r.size(); ++j) {
      const std::uint32_t a = g.gid[base + j];
      const std::uint32_t b = g.gid[base + (j + 1 == r.size() ? 0 : j + 1)];
      if (a < b)
        g.edges.push_back({a, b, unit});
      else if (b < a)
        g.edges.push_back({b, a, -unit});
    }
    base += r.size();
  }
  return base;
}

// Every ring of every polygon (outer, then holes), as written.
template <class T>
std::vector<std::vector<Point2<T>>> rings_of_polygons(const std::vector<Polygon<T>>& mp) {
  std::vector<std::vector<Point2<T>>> rings;
  for (const auto& poly : mp)
    for (std::size_t i = 0; i < poly.num_rings(); ++i) rings.push_back(poly.ring(i));
  return rings;
}

// Orientation of three graph vertices. The exact kernel caches, per vertex,
// whether it is exactly a double in the float domain (input that came from
// doubles or integers): then the float kernel's exact predicate decides, with
// no rational arithmetic and no per-call test of the operands.
template <Kernel K>
class Orienter {
 public:
  explicit Orienter(const std::vector<typename K::Point>& pts) : pts_(pts) {}
  CLIPKIT_ALWAYS_INLINE int operator()(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    return orient<K>(pts_[a], pts_[b], pts_[c]);
  }

 private:
  const std::vector<typename K::Point>& pts_;
};

// Float kernel: vertices on a common power-of-two grid are held as int64
// multiples of its unit: the unit 1 when every vertex is an integer below
// 2^52 (integer data), else one unit in the last place of the largest
// magnitude, 2^(E - 52) with the magnitudes below 2^E (every vertex snap
// rounding makes is on it); |v| < 2^52 units, so differences are exact.
// Three vertices below 2^26 units: the determinant in int64 (products <
// 2^54). Otherwise the products in doubles (each difference exact as a
// double, each product off by at most 2^-53 of itself, their difference by
// 2^-53 of the result: |det - exact| < 2^-50 (|t1| + |t2|)); a determinant
// within that bound is decided in int128. Vertices off the grid go to the
// kernel's predicate.
template <>
class Orienter<FloatKernel> {
 public:
  explicit Orienter(const std::vector<FloatKernel::Point>& pts) : pts_(pts) {
    double mag = 0;
    bool ints = true;
    for (const auto& p : pts) {
      mag = std::max({mag, std::fabs(p.x), std::fabs(p.y)});
      ints = ints && p.x == std::trunc(p.x) && p.y == std::trunc(p.y);
    }
    int e = 52;  // unit 2^(e - 52)
    if (!ints || mag >= 0x1p52) {
      e = 0;
      if (mag > 0) std::frexp(mag, &e);
    }
    ints_.resize(pts.size());
    flags_.resize(pts.size());
    // Scaling by a power of two is exact unless it leaves the normal range;
    // the way back checks it.
    const bool by_factor = e - 52 >= -1000 && e - 52 <= 1000;
    const double up = by_factor ? std::ldexp(1.0, 52 - e) : 0,
                 down = by_factor ? std::ldexp(1.0, e - 52) : 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double px = pts[i].x, py = pts[i].y;
      const double x = by_factor ? px * up : std::ldexp(px, 52 - e);
      const double y = by_factor ? py * up : std::ldexp(py, 52 - e);
      const bool exact = by_factor ? x * down == px && y * down == py
                                   : std::ldexp(x, e - 52) == px && std::ldexp(y, e - 52) == py;
      if (!(x == std::trunc(x) && y == std::trunc(y) && exact)) {
        flags_[i] = 0;
        continue;
      }
      ints_[i] = {static_cast<std::int64_t>(x), static_cast<std::int64_t>(y)};
      flags_[i] = std::fabs(x) < 0x1p26 && std::fabs(y) < 0x1p26 ? 3 : 1;
    }
    all_ = 3;
    for (std::uint8_t f : flags_) all_ &= f;
  }
  CLIPKIT_ALWAYS_INLINE int operator()(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    // all_: the flags every vertex has (the usual case: no per-vertex loads).
    const unsigned f = all_ != 0 ? all_ : flags_[a] & flags_[b] & flags_[c];
    if (f != 0) [[likely]] {
      const auto &p = ints_[a], &q = ints_[b], &r = ints_[c];
      const std::int64_t d1 = q.x - p.x, d2 = r.y - p.y, d3 = q.y - p.y, d4 = r.x - p.x;
      if (f & 2) {
        const std::int64_t v = d1 * d2 - d3 * d4;
        return (v > 0) - (v < 0);
      }
      const double t1 = double(d1) * double(d2), t2 = double(d3) * double(d4);
      const double det = t1 - t2, bound = 0x1p-50 * (std::fabs(t1) + std::fabs(t2));
      if (det > bound) return 1;
      if (-det > bound) return -1;
      const int128 v = int128(d1) * d2 - int128(d3) * d4;
      return (v > 0) - (v < 0);
    }
    return orient<FloatKernel>(pts_[a], pts_[b], pts_[c]);
  }

 private:
  const std::vector<FloatKernel::Point>& pts_;
  std::vector<Point2<std::int64_t>> ints_;
  std::vector<std::uint8_t> flags_;  // bit 0: on the grid; bit 1: below 2^26 units too
  unsigned all_ = 0;                 // the AND of flags_ (3 for an empty input: never read)
};

// Fixed kernel: vertices below 2^30 in magnitude (differences < 2^31,
// products < 2^62) in int64; others in int128.
template <>
class Orienter<FixedKernel> {
 public:
  explicit Orienter(const std::vector<FixedKernel::Point>& pts) : pts_(pts) {
    constexpr std::int32_t L = 1 << 30;
    auto small = [](const FixedKernel::Point& p) {
      return p.x > -L && p.x < L && p.y > -L && p.y < L;
    };
    // The usual case: every vertex small, no per-vertex flags (none stored).
    all_small_ = std::all_of(pts.begin(), pts.end(), small);
    if (all_small_) return;
    small_.resize(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) small_[i] = small(pts[i]);
  }
  CLIPKIT_ALWAYS_INLINE int operator()(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    const auto &p = pts_[a], &q = pts_[b], &r = pts_[c];
    const std::int64_t d1 = std::int64_t(q.x) - p.x, d2 = std::int64_t(r.y) - p.y,
                       d3 = std::int64_t(q.y) - p.y, d4 = std::int64_t(r.x) - p.x;
    if (all_small_ || (small_[a] & small_[b] & small_[c])) [[likely]] {
      const std::int64_t v = d1 * d2 - d3 * d4;
      return (v > 0) - (v < 0);
    }
    const int128 v = int128(d1) * d2 - int128(d3) * d4;
    return (v > 0) - (v < 0);
  }

 private:
  const std::vector<FixedKernel::Point>& pts_;
  std::vector<std::uint8_t> small_;
  bool all_small_ = false;
};

template <>
class Orienter<ExactKernel> {
 public:
  explicit Orienter(const std::vector<ExactKernel::Point>& pts) : pts_(pts) {
    approx_.resize(pts.size());
    err_.resize(pts.size());
    dyadic_.resize(pts.size());
    // Others: a double and its error bound (ExactKernel::approx_with_error:
    // from the limbs for small numerators and denominators, the crossings
    // of integer segments; else mpq_get_d with a relative and an absolute
    // term).
    for (std::size_t i = 0; i < pts.size(); ++i) {
      dyadic_[i] = ExactKernel::as_double(pts[i].x, approx_[i].x) &&
                   ExactKernel::as_double(pts[i].y, approx_[i].y);
      if (dyadic_[i]) continue;
      ExactKernel::approx_with_error(pts[i].x, approx_[i].x, err_[i].x);
      ExactKernel::approx_with_error(pts[i].y, approx_[i].y, err_[i].y);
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
    // Undecided: a determinant that is exactly 0 defeats the filter. Two
    // equal ids (the usual case) need no arithmetic; otherwise the
    // fixed-width homogeneous determinant when every point has a form
    // (made here: this path is rare, so no per-vertex forms are kept).
    if (a == b || b == c || a == c) return 0;
    const auto hp = to_hom(pts_[a].x, pts_[a].y), hq = to_hom(pts_[b].x, pts_[b].y),
               hr = to_hom(pts_[c].x, pts_[c].y);
    if (hp && hq && hr) return orient_hom(*hp, *hq, *hr);
    return orient<ExactKernel>(pts_[a], pts_[b], pts_[c]);
  }

 private:
  const std::vector<ExactKernel::Point>& pts_;
  std::vector<Point2<double>> approx_, err_;  // err_: 0 for dyadic points
  std::vector<std::uint8_t> dyadic_;
};

// Per-thread working storage of the sweep and the face tracing: reused from
// call to call (cleared, capacity kept), so a tessellation allocates little
// beyond its result; trimmed to the budget when the call returns
// (WorkspaceTrim). One sweep at a time per thread (a sweep never starts
// another one).
struct SweepSpace {
  std::vector<GraphEdge> edges;
  std::vector<std::int64_t> wind;
  std::vector<std::uint8_t> live, merge;
  std::vector<std::uint32_t> helper, out_start, out_list, fill, ins, outs, flat, src;
  std::vector<std::array<std::uint32_t, 2>> diagonals;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> extra;  // a min-heap
  // face tracing
  std::vector<std::array<std::uint32_t, 2>> und;
  std::vector<std::uint8_t> left, seen;
  std::vector<std::uint32_t> start, list, pos, cyc;
  std::vector<std::pair<std::uint32_t, int>> seq, stack;
  void trim(std::size_t& budget) {
    keep_within_all(budget, edges, wind, live, merge, helper, out_start, out_list, fill, ins, outs,
                    flat, src, diagonals, extra, und, left, seen, start, list, pos, cyc, seq,
                    stack);
  }
};

inline SweepSpace& sweep_space() {
  thread_local SweepSpace space;
  return space;
}

// ---------------------------------------------------------------------------
// The sweep.
// ---------------------------------------------------------------------------
// The fill of a face from its winding value (tessellation: one fill rule).
struct RuleFill {
  FillRule rule;
  bool operator()(std::int64_t w) const { return fills(rule, static_cast<int>(w)); }
};

// Fixed-size blocks for the sweep status's tree nodes: carved from chunks
// (256 blocks, doubling to 65,536), a freed block is reused before a new one
// (a free list through the blocks), so the pool holds about the largest
// number of live nodes; everything goes back when the pool is destroyed.
// Requests larger than a block, or more aligned, go to the heap.
class NodePool final : public std::pmr::memory_resource {
 public:
  NodePool() = default;
  NodePool(const NodePool&) = delete;
  NodePool& operator=(const NodePool&) = delete;
  ~NodePool() override {
    for (void* c : chunks_) ::operator delete(c);
  }

 private:
  static constexpr std::size_t kBlock = 64, kAlign = alignof(std::max_align_t);
  struct Free {
    Free* next;
  };
  static bool pooled(std::size_t bytes, std::size_t align) {
    return bytes <= kBlock && align <= kAlign;
  }
  void* do_allocate(std::size_t bytes, std::size_t align) override {
    if (!pooled(bytes, align)) return std::pmr::new_delete_resource()->allocate(bytes, align);
    if (free_) {
      Free* f = free_;
      free_ = f->next;
      return f;
    }
    if (left_ == 0) {
      const std::size_t n = chunks_.empty() ? 256 : std::min<std::size_t>(next_ * 2, 65536);
      chunks_.reserve(chunks_.size() + 1);
      next_ = n;
      bump_ = static_cast<std::byte*>(::operator new(n* kBlock));
      chunks_.push_back(bump_);
      left_ = n;
    }
    void* p = bump_;
    bump_ += kBlock;
    --left_;
    return p;
  }
  void do_deallocate(void* p, std::size_t bytes, std::size_t align) override {
    if (!pooled(bytes, align)) return std::pmr::new_delete_resource()->deallocate(p, bytes, align);
    Free* f = static_cast<Free*>(p);
    f->next = free_;
    free_ = f;
  }
  bool do_is_equal(const std::pmr::memory_resource& o) const noexcept override {
    return this == &o;
  }
  std::vector<void*> chunks_;
  Free* free_ = nullptr;
  std::byte* bump_ = nullptr;
  std::size_t left_ = 0, next_ = 0;
};

// `Filled` decides whether a face with a given winding value is filled (it
// steers only the monotone-decomposition diagonals; `decompose` false skips
// them). Winding values are sums of edge multiplicities, so any additive
// encoding works (the Boolean operations pack two operands' windings).
template <Kernel K, class Filled = RuleFill>
class Sweep {
 public:
  using P = typename K::Point;

  Sweep(const std::vector<P>& pts, const std::vector<GraphEdge>& in, Filled filled,
        SweepSpace& ws = sweep_space())
      : Sweep(pts, filled, ws) {
    edges.assign(in.begin(), in.end());
    setup();
  }
  // The same, taking the edges over instead of copying them: `in` is left
  // holding the sweep's old storage (its contents unspecified).
  struct TakeEdges {};
  Sweep(const std::vector<P>& pts, std::vector<GraphEdge>& in, TakeEdges, Filled filled,
        SweepSpace& ws = sweep_space())
      : Sweep(pts, filled, ws) {
    edges.swap(in);
    setup();
  }

 private:
  Sweep(const std::vector<P>& pts, Filled filled, SweepSpace& ws)
      : edges(ws.edges),
        wind(ws.wind),
        live(ws.live),
        diagonals(ws.diagonals),
        src(ws.src),
        pts_(pts),
        orient_(pts),
        filled_(filled),
        ws_(ws),
        out_start_(ws.out_start),
        out_list_(ws.out_list),
        extra_(ws.extra),
        helper_(ws.helper),
        merge_(ws.merge),
        ins_(ws.ins),
        outs_(ws.outs),
        flat_(ws.flat) {}
  void setup() {
    flat_.clear();
    src.clear();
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
  }

 public:
  Sweep(const Sweep&) = delete;
  Sweep& operator=(const Sweep&) = delete;

  // No monotone-decomposition diagonals (callers that need only the labels).
  void skip_diagonals() { decompose_ = false; }
  // Keeps a source value per edge (`src`, one per input edge): the pieces
  // of an edge split at a vertex inherit it, so every edge after the sweep
  // lies on an input edge with that source.
  void track_sources(const std::vector<std::uint32_t>& sources) {
    src.assign(sources.begin(), sources.end());
    src.resize(edges.size(), kNone);
    track_ = true;
  }
  // The same, taking `sources` over (left holding the old storage).
  void take_sources(std::vector<std::uint32_t>& sources) {
    src.swap(sources);
    src.resize(edges.size(), kNone);
    track_ = true;
  }
  // Called at every vertex v with edges, after its out-edges are collected
  // (sorted bottom to top, merged) and before they enter the status: `below`
  // is the edge directly below v that does not end at v (kNone if none);
  // `ins` the edges ending at v, bottom to top (ins.front() is the one just
  // above `below`).
  using Hook = void (*)(void* ctx, std::uint32_t v, std::uint32_t below,
                        const std::vector<std::uint32_t>& ins,
                        const std::vector<std::uint32_t>& outs);
  void set_hook(Hook hook, void* ctx) {
    hook_ = hook;
    hook_ctx_ = ctx;
  }

  // False when two edges cross at a point interior to both (nothing else is
  // usable then). True: `edges` (split and merged where they touched),
  // `wind`, `live` and `diagonals` describe a planar subdivision.
  bool run() {
    if (decompose_) {  // (set up here: skip_diagonals() may come after the constructor)
      helper_.assign(edges.size(), kNone);
      merge_.assign(edges.size(), 0);
    }
    const std::uint32_t n = static_cast<std::uint32_t>(pts_.size());
    for (std::uint32_t v = 0; v < n; ++v) {
      if (!event(v)) return false;
    }
    release_status();
    return true;
  }
  bool repaired() const { return repaired_; }
  bool tracks_sources() const { return track_; }
  CLIPKIT_ALWAYS_INLINE int orient3(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    return orient_(a, b, c);
  }

  std::vector<GraphEdge>& edges;
  std::vector<std::int64_t>& wind;  // winding number of the face above (left of a -> b)
  std::vector<std::uint8_t>& live;  // swept (edges that were merged away or cancel are not)
  std::vector<std::array<std::uint32_t, 2>>& diagonals;
  std::vector<std::uint32_t>& src;  // per edge, with track_sources()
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
  CLIPKIT_ALWAYS_INLINE int side(std::uint32_t e, std::uint32_t v) const {
    return orient3(edges[e].a, edges[e].b, v);
  }
  // Edge e1 below edge e2 on the sweep line (both active, not crossing).
  CLIPKIT_ALWAYS_INLINE bool below(std::uint32_t e1, std::uint32_t e2) const {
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
  // crossing(o, f) for an edge f leaving v and a status neighbour o of v's
  // edges (B or A: o does not pass through v, and side(o, v) = s_v is known
  // and nonzero): f's far end must lie strictly on the other side of o's
  // line, which rejects most pairs in one orientation.
  bool crossing_from(std::uint32_t o, std::uint32_t f, int s_v) const {
    const GraphEdge& x = edges[o];
    const GraphEdge& y = edges[f];
    if (x.a == y.b || x.b == y.b) return false;
    if (orient3(x.a, x.b, y.b) != -s_v) return false;
    const int p = orient3(y.a, y.b, x.a), q = orient3(y.a, y.b, x.b);
    return p != 0 && q != 0 && p != q;
  }
  std::uint32_t add_edge(std::uint32_t a, std::uint32_t b, std::int64_t w, std::uint32_t parent) {
    if (track_) src.push_back(src[parent]);
    edges.push_back({a, b, w});
    wind.push_back(0);
    live.push_back(0);
    if (decompose_) {
      helper_.push_back(kNone);
      merge_.push_back(0);
    }
    return static_cast<std::uint32_t>(edges.size() - 1);
  }
  void add_diagonal(std::uint32_t u, std::uint32_t v) {
    diagonals.push_back({std::min(u, v), std::max(u, v)});
  }

  // The out-edges of v sorted bottom to top, collinear ones merged: the
  // shortest keeps the sum of their multiplicities, each longer one is cut to
  // start at the shorter one's far end (handled at that vertex).
  void collect_out(std::uint32_t v) {
    outs_.insert(outs_.end(), out_list_.begin() + out_start_[v],
                 out_list_.begin() + out_start_[v + 1]);
    while (!extra_.empty() && extra_.front().first == v) {
      outs_.push_back(extra_.front().second);
      std::pop_heap(extra_.begin(), extra_.end(), std::greater<>());
      extra_.pop_back();
    }
    if (outs_.size() < 2) return;
    auto lower = [&](std::uint32_t e1, std::uint32_t e2) {
      const int s = orient3(v, edges[e1].b, edges[e2].b);
      return s != 0 ? s > 0 : edges[e1].b < edges[e2].b;
    };
    if (outs_.size() == 2) {  // the usual case: one comparison, not a sort call
      if (lower(outs_[1], outs_[0])) std::swap(outs_[0], outs_[1]);
    } else {
      std::sort(outs_.begin(), outs_.end(), lower);
    }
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

  // The edges at v (those whose line passes through v), ins_ from them.
  CLIPKIT_ALWAYS_INLINE void take_in(std::uint32_t v, std::uint32_t e) {
    if (edges[e].b != v) {  // v lies inside e: split it there
      repaired_ = true;
      const std::uint32_t f = add_edge(v, edges[e].b, edges[e].w, e);
      edges[e].b = v;
      outs_.push_back(f);
    }
    ins_.push_back(e);
  }

  // The status: a sorted vector while it is short (binary search, a
  // memmove per event), a balanced tree once it holds more than
  // kFlatLimit edges (it stays a tree from then on).
  static constexpr std::size_t kFlatLimit = 512;
  // Once every vertex is swept the status is empty: its tree and node pool
  // go, and the buffers only the sweep used are trimmed to the thread's
  // budget (which lowers the peak of what follows; KeepWorkspace keeps them).
  void release_status() {
    status_.reset();
    pool_.reset();
    std::size_t budget = workspace_budget();
    keep_within_all(budget, helper_, merge_, out_start_, out_list_, flat_, extra_, ins_, outs_);
  }
  void to_tree() {
    // Tree nodes (one edge id each, 40 bytes with libstdc++) come from a
    // pool that reuses the nodes of edges that left the status (NodePool),
    // so it holds about the largest status, not every edge the sweep saw.
    pool_.emplace();
    status_.emplace(Cmp{this}, &*pool_);
    for (std::uint32_t e : flat_) status_->emplace_hint(status_->end(), e);
    flat_.clear();
  }

  bool event(std::uint32_t v) {
    outs_.clear();
    ins_.clear();
    std::uint32_t B, A;
    std::size_t flo = 0, fhi = 0;
    typename std::pmr::set<std::uint32_t, Cmp>::iterator lo, hi;
    if (!status_) [[likely]] {
      const auto first = flat_.begin();
      const auto l =
          std::partition_point(first, flat_.end(), [&](std::uint32_t e) { return side(e, v) > 0; });
      // The edges through v follow: usually few (the edges ending at v), so
      // a scan, not a second binary search.
      auto h = l;
      while (h != flat_.end() && side(*h, v) == 0) ++h;
      flo = static_cast<std::size_t>(l - first);
      fhi = static_cast<std::size_t>(h - first);
      for (std::size_t i = flo; i < fhi; ++i) take_in(v, flat_[i]);
      B = flo == 0 ? kNone : flat_[flo - 1];
      A = fhi == flat_.size() ? kNone : flat_[fhi];
    } else {
      std::tie(lo, hi) = status_->equal_range(Key{v});
      for (auto it = lo; it != hi; ++it) take_in(v, *it);
      B = lo == status_->begin() ? kNone : *std::prev(lo);
      A = hi == status_->end() ? kNone : *hi;
    }
    collect_out(v);
    std::erase_if(outs_, [&](std::uint32_t e) { return edges[e].w == 0; });
    const std::size_t k = ins_.size(), m = outs_.size();
    if (k == 0 && m == 0) return true;  // a point without edges
    if (hook_) hook_(hook_ctx_, v, B, ins_, outs_);
    const std::int64_t wb = B == kNone ? 0 : wind[B];
    if (decompose_) {
      // Monotone decomposition. The face above edge e has helper_[e], the
      // last vertex swept on its boundary; merge_[e] marks a helper where two
      // filled faces joined (it needs a diagonal to the next vertex of the
      // face).
      const bool filled_b = filled_(wb);
      if (k == 0) {
        if (filled_b) add_diagonal(helper_[B], v);  // split: v inside a filled face
      } else {
        if (B != kNone && merge_[B] && filled_b) add_diagonal(helper_[B], v);
        for (std::uint32_t e : ins_)
          if (merge_[e] && filled_(wind[e])) add_diagonal(helper_[e], v);
      }
      if (B != kNone) {
        helper_[B] = v;
        merge_[B] = static_cast<std::uint8_t>(m == 0 && filled_b);
      }
    }
    std::int64_t w = wb;
    if (decompose_) {
      for (std::uint32_t e : outs_) {
        w += edges[e].w;
        wind[e] = w;
        helper_[e] = v;
        merge_[e] = 0;
        live[e] = 1;
      }
    } else {
      for (std::uint32_t e : outs_) {
        w += edges[e].w;
        wind[e] = w;
        live[e] = 1;
      }
    }
    if (!status_) [[likely]] {  // flat_[flo, fhi) becomes outs_
      if (m > k)
        flat_.insert(flat_.begin() + static_cast<std::ptrdiff_t>(fhi), m - k, 0);
      else if (m < k)
        flat_.erase(flat_.begin() + static_cast<std::ptrdiff_t>(flo + m),
                    flat_.begin() + static_cast<std::ptrdiff_t>(fhi));
      std::copy(outs_.begin(), outs_.end(), flat_.begin() + static_cast<std::ptrdiff_t>(flo));
      if (flat_.size() > kFlatLimit) to_tree();
    } else {
      const auto hint = status_->erase(lo, hi);
      for (std::uint32_t e : outs_) status_->emplace_hint(hint, e);
    }
    if (m == 0) {
      if (B != kNone && A != kNone && crossing(B, A)) return false;
    } else {
      if (B != kNone && crossing_from(B, outs_.front(), 1)) return false;
      if (A != kNone && crossing_from(A, outs_.back(), -1)) return false;
    }
    return true;
  }

  const std::vector<P>& pts_;
  Orienter<K> orient_;
  Filled filled_;
  bool decompose_ = true;
  bool track_ = false;
  Hook hook_ = nullptr;
  void* hook_ctx_ = nullptr;
  SweepSpace& ws_;
  std::vector<std::uint32_t>&out_start_, &out_list_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>>& extra_;  // min-heap by vertex
  std::vector<std::uint32_t>& helper_;
  std::vector<std::uint8_t>& merge_;
  std::vector<std::uint32_t>&ins_, &outs_;
  std::vector<std::uint32_t>& flat_;  // the status while it is short
  // The tree's node pool, set up when the status outgrows the vector.
  std::optional<NodePool> pool_;
  std::optional<std::pmr::set<std::uint32_t, Cmp>> status_;
  bool repaired_ = false;
};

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

// Doubles for points of an exact-construction kernel by a monotone rounding
// (x <= y implies approx(x) <= approx(y), so approx(x) < approx(y) implies
// x < y): K::monotone_approx (the exact kernel's truncates toward zero:
// GMP's mpq_get_d).
template <Kernel K, class Pts>
std::vector<Point2<double>> approx_coords(const Pts& pts) {
  std::vector<Point2<double>> out(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    out[i] = {K::monotone_approx(pts[i].x), K::monotone_approx(pts[i].y)};
  return out;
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
  // A deque: growing it moves no point (a vector would copy every rational
  // on reallocation, gmpxx's moves not being noexcept).
  std::deque<P> fresh;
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
      P c;  // reduced in 128-bit integers and written in place
      set_reduced(c.x, int128(p[0]) * d + n * dx, d);
      set_reduced(c.y, int128(p[1]) * d + n * dy, d);
      return c;
    }
    return K::intersect_lines(g.pts[pi], g.pts[qi], g.pts[ai], g.pts[bi]);
  };
  // Orientation of three vertices; integer ones below 2^40 in int128
  // (differences below 2^41, products below 2^82).
  auto orient_v = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (is_int[a] & is_int[b] & is_int[c]) {
      const auto &p = ints[a], &q = ints[b], &r = ints[c];
      const int128 v = int128(q[0] - p[0]) * (r[1] - p[1]) - int128(q[1] - p[1]) * (r[0] - p[0]);
      return (v > 0) - (v < 0);
    }
    return orient3(a, b, c);
  };
  // The candidate search compares coordinates only to rule pairs out: on
  // rounded values it may keep more pairs, never fewer, as long as the
  // rounding is monotone (approx_coords).
  candidate_pairs(approx_coords<K>(g.pts), g.edges, [&](std::uint32_t i, std::uint32_t j) {
    const GraphEdge& x = g.edges[i];
    const GraphEdge& y = g.edges[j];
    if (x.a == y.a || x.a == y.b || x.b == y.a || x.b == y.b) return;
    const int o1 = orient_v(x.a, x.b, y.a), o2 = orient_v(x.a, x.b, y.b);
    if (o1 == 0 || o2 == 0 || o1 == o2) return;
    const int o3 = orient_v(y.a, y.b, x.a), o4 = orient_v(y.a, y.b, x.b);
    if (o3 == 0 || o4 == 0 || o3 == o4) return;
    fresh.push_back(crossing(x.a, x.b, y.a, y.b));
    const auto f = static_cast<std::uint32_t>(fresh.size() - 1);
    on[i].push_back(f);
    on[j].push_back(f);
  });
  std::vector<std::uint32_t> ord(fresh.size());
  std::iota(ord.begin(), ord.end(), 0u);
  {
    // Ordered by intervals around the coordinates where they are disjoint
    // (K::approx_with_error: |v - d| <= e), exactly where they overlap.
    std::vector<Point2<double>> d(fresh.size()), e(fresh.size());
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      K::approx_with_error(fresh[i].x, d[i].x, e[i].x);
      K::approx_with_error(fresh[i].y, d[i].y, e[i].y);
    }
    // -1 / 1: u < v / u > v certainly; 0: undecided.
    auto by_interval = [](double du, double eu, double dv, double ev) {
      return du + eu < dv - ev ? -1 : dv + ev < du - eu ? 1 : 0;
    };
    std::sort(ord.begin(), ord.end(), [&](std::uint32_t a, std::uint32_t b) {
      int c = by_interval(d[a].x, e[a].x, d[b].x, e[b].x);
      if (c == 0) c = K::compare(fresh[a].x, fresh[b].x);
      if (c != 0) return c < 0;
      c = by_interval(d[a].y, e[a].y, d[b].y, e[b].y);
      if (c == 0) c = K::compare(fresh[a].y, fresh[b].y);
      return c < 0;
    });
  }
  Graph<K> out;
  out.pts.reserve(g.pts.size() + fresh.size());
  out.src.reserve(g.pts.size() + fresh.size());
  std::vector<std::uint32_t> old_id(g.pts.size()), fresh_id(fresh.size());
  for (std::size_t i = 0, j = 0; i < g.pts.size() || j < ord.size();) {
    const bool old = j == ord.size() || (i < g.pts.size() && !lex_less(fresh[ord[j]], g.pts[i]));
    const P& p = old ? g.pts[i] : fresh[ord[j]];
    if (out.pts.empty() || !(out.pts.back() == p)) {  // equal points share an id
      out.src.push_back(old ? g.src[i] : kNone);
      if (old)
        out.pts.push_back(g.pts[i]);
      else
        out.pts.push_back(std::move(fresh[ord[j]]));  // (a conditional would copy)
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

// Rounded kernels: the grid of the snap rounding (the kernel's SnapGrid)
// for points `pts`.
template <Kernel K>
using Grid = typename K::SnapGrid;
template <Kernel K>
Grid<K> grid_for(const std::vector<typename K::Point>& pts) {
  return Grid<K>::for_points(std::span<const typename K::Point>(pts));
}

// Exact kernel: exact noding; rounded kernels: snap rounding on grid_for(pts).
template <Kernel K>
void node(Graph<K>& g) {
  if constexpr (K::kExactConstructions) {
    g = node_exact(g);
  } else {
    snap(g, grid_for<K>(g.pts));
  }
}

// The intermediate graphs of snap() (per thread; g's old arrays become the
// next call's scratch).
template <Kernel K>
struct SnapSpace {
  GridGraph in, sn;
  std::vector<std::uint32_t> remap;
  std::vector<std::uint8_t> on_grid;
  std::vector<GraphEdge> off;
  Graph<K> out;
  void trim(std::size_t& budget) {
    keep_within_all(budget, in.pts, in.edges, in.orig, sn.pts, sn.edges, sn.orig, sn.src, remap,
                    on_grid, off);
    out.trim(budget);
  }
};

template <Kernel K>
SnapSpace<K>& snap_space() {
  thread_local SnapSpace<K> space;
  return space;
}

// The rounded points `pts` sorted and made distinct; remap[i] = the new index
// of pts[i]. Out of line: rounding rarely reorders points (snap()).
[[gnu::noinline, gnu::cold]] inline void sort_rounded(std::vector<GridPoint>& pts,
                                                      std::vector<std::uint32_t>& remap) {
  std::vector<std::pair<GridPoint, std::uint32_t>> keyed(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) keyed[i] = {pts[i], static_cast<std::uint32_t>(i)};
  std::sort(keyed.begin(), keyed.end());
  pts.clear();
  for (const auto& [q, i] : keyed) {
    if (pts.empty() || pts.back() != q) pts.push_back(q);
    remap[i] = static_cast<std::uint32_t>(pts.size() - 1);
  }
}

// Snap rounding of g in place on `grid`, in per-thread storage.
template <Kernel K>
void snap(Graph<K>& g, const Grid<K>& grid) {
  SnapSpace<K>& space = snap_space<K>();
  GridGraph &in = space.in, &sn = space.sn;
  std::vector<std::uint32_t>& remap = space.remap;
  Graph<K>& out = space.out;
  in.pts.clear();
  in.edges.clear();
  in.orig.clear();
  in.shift = grid.shift();
  for (const auto& p : g.pts) in.pts.push_back(grid.to_grid(p));
  // Float kernel: input points with bits finer than the grid keep their
  // original segments (snap rounding works on those, not on the rounded
  // ones, so crossings are exact crossings of the input); equal original
  // segments still merge.
  std::vector<std::uint8_t>& on_grid = space.on_grid;
  on_grid.assign(g.pts.size(), 1);
  bool all_on_grid = true;
  if constexpr (!Grid<K>::kOnGrid) {
    for (std::size_t i = 0; i < g.pts.size(); ++i)
      if (!(grid.from_grid(in.pts[i]) == g.pts[i])) on_grid[i] = 0, all_on_grid = false;
  }
  // snap_round wants its points sorted and distinct. Rounding keeps the x
  // order (weakly) but not the lexicographic one: points whose x round
  // together may change their y order, so equal rounded points need not be
  // neighbours ((0.2, 9), (0.4, 1), (0.45, 9) round to (0, 9), (0, 1),
  // (0, 9)). In order (the usual case) equal neighbours merge; otherwise the
  // rounded points are sorted first.
  remap.resize(g.pts.size());
  if (std::is_sorted(in.pts.begin(), in.pts.end(), grid_less)) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < in.pts.size(); ++i) {
      if (n == 0 || !same_point(in.pts[n - 1], in.pts[i])) in.pts[n++] = in.pts[i];
      remap[i] = static_cast<std::uint32_t>(n - 1);
    }
    in.pts.resize(n);
  } else {
    sort_rounded(in.pts, remap);
  }
  std::vector<GraphEdge>& off = space.off;
  off.clear();
  // (When the rounding reordered points, an edge's ends may come out in the
  // other order: it is turned around, its multiplicity negated.)
  for (const GraphEdge& e : g.edges) {
    const std::uint32_t a = remap[e.a], b = remap[e.b];
    if (a == b) continue;  // inside one pixel: it meets no other hot pixel
    if (all_on_grid || (on_grid[e.a] && on_grid[e.b]))
      in.edges.push_back(a < b ? GraphEdge{a, b, e.w} : GraphEdge{b, a, -e.w});
    else
      off.push_back(e);
  }
  merge_edges(in.edges);
  merge_edges(off);  // by original ids: equal original segments
  for (const GraphEdge& e : off) {
    const bool keep = remap[e.a] < remap[e.b];
    const auto &p = g.pts[keep ? e.a : e.b], &q = g.pts[keep ? e.b : e.a];
    in.edges.push_back(keep ? GraphEdge{remap[e.a], remap[e.b], e.w}
                            : GraphEdge{remap[e.b], remap[e.a], -e.w});
    in.orig.push_back({double(p.x), double(p.y), double(q.x), double(q.y)});
  }
  detail::snap_round(in, sn);
  out.pts.clear();
  out.pts.reserve(sn.pts.size());
  for (const auto& q : sn.pts) out.pts.push_back(grid.from_grid(q));
  out.src.assign(sn.pts.size(), kNone);
  std::swap(g.pts, out.pts);
  std::swap(g.src, out.src);
  // The snapped edges and their sources move into g (g's old arrays become
  // the next call's scratch): no copy.
  std::swap(g.edges, sn.edges);
  std::swap(g.edge_src, sn.src);
  // Snap rounding's storage is not needed by the sweep that follows: large
  // buffers go back now, which lowers the call's peak.
  std::size_t budget = workspace_budget();
  trim_snap_round_space(budget);
  space.trim(budget);
}

// Trims the engine's per-thread storage to what is left of `budget`: the
// parts shared by every kernel (the sweep's, snap rounding's), and kernel K's
// (the tessellator's graph, snap()'s graphs).
inline void trim_shared_spaces(std::size_t& budget) {
  sweep_space().trim(budget);
  trim_snap_round_space(budget);
}
template <Kernel K>
void trim_kernel_spaces(std::size_t& budget) {
  graph_space<K>().trim(budget);
  snap_space<K>().trim(budget);
}

// Scope guard of a top-level call: on exit (return or exception) the
// per-thread storage is trimmed to the thread's budget; `extra` (if any)
// trims the caller's own storage first, from the same budget.
template <Kernel K>
class WorkspaceTrim {
 public:
  using Extra = void (*)(std::size_t& budget);
  explicit WorkspaceTrim(Extra extra = nullptr) : extra_(extra) {}
  WorkspaceTrim(const WorkspaceTrim&) = delete;
  WorkspaceTrim& operator=(const WorkspaceTrim&) = delete;
  ~WorkspaceTrim() {
    std::size_t budget = workspace_budget();
    if (extra_) extra_(budget);
    trim_shared_spaces(budget);
    trim_kernel_spaces<K>(budget);
  }

 private:
  Extra extra_;
};

}  // namespace clipkit::tess::detail
