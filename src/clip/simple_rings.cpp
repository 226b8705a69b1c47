// The simple-boundary test (include/clipkit/clip/simple_rings.hpp): a
// Shamos-Hoey sweep over the edges in lexicographic vertex order, with exact
// predicates, stopping at the first contact.
#include "clipkit/clip/simple_rings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "clipkit/core/expansion.hpp"
#include "clipkit/core/workspace.hpp"

namespace clipkit {
namespace {

// Per-thread scratch, given back when it outgrows a quarter of the
// workspace budget.
template <class P>
struct SimpleScratch {
  using FT = decltype(P::x);
  struct Key {
    FT x, y;
    std::uint32_t v;
  };
  // A vertex as the sweep reads it: the point itself for arithmetic
  // coordinates; for rationals a pointer with the value as a double when it
  // is exactly one (all input data that came from doubles), so most
  // comparisons and orientations run on doubles.
  struct XRef {
    const P* p;
    double x, y;  // nearest doubles
    double err;   // |x - p->x|, |y - p->y| <= err (0: exactly doubles)
    bool ex, ey;  // x, y (each) exactly the rational
    bool exact;   // both
    bool usable;  // x, y and err are in the range the filter takes
  };
  using Ref = std::conditional_t<std::is_arithmetic_v<FT>, P, XRef>;
  // A status entry: edge e with its ends (lexicographically smaller first),
  // by value (the binary search reads one contiguous entry per probe).
  struct Slot {
    Ref a, b;
    std::uint32_t e;
  };
  std::vector<const P*> pts;
  std::vector<Ref> refs;
  // Strict mode: the ring of every vertex, and per ring its polygon, whether
  // it is a hole, its orientation and its immediate container.
  struct RingInfo {
    std::uint32_t poly;
    bool hole;
    bool started = false;
    bool ccw = false;
    std::uint32_t parent = ~std::uint32_t(0);
  };
  std::vector<std::uint32_t> prev, next, lo, hi, order, pos, ring_of;
  std::vector<RingInfo> rings;
  std::vector<Slot> status;
  std::vector<Key> keys;  // arithmetic coordinates: events sorted by value
  struct DKey {
    double x, y;
    std::uint32_t v;
  };
  std::vector<DKey> dkeys;  // rationals: events sorted by their nearest doubles first
  void trim() {
    const std::size_t bytes = pts.capacity() * sizeof(const P*) + refs.capacity() * sizeof(Ref) +
                              keys.capacity() * sizeof(Key) + dkeys.capacity() * sizeof(DKey) +
                              status.capacity() * sizeof(Slot) +
                              rings.capacity() * sizeof(RingInfo) +
                              (prev.capacity() + next.capacity() + lo.capacity() + hi.capacity() +
                               order.capacity() + pos.capacity() + ring_of.capacity()) *
                                  sizeof(std::uint32_t);
    if (bytes > workspace_budget() / 4) *this = SimpleScratch{};
  }
};

// Edge e runs from vertex e to next[e]; lo[e] / hi[e] are its
// lexicographically smaller / larger ends.
template <Kernel K>
class SimpleTest {
 public:
  using FT = typename K::FT;
  using P = typename K::Point;

  // strict (the validity of a polygon set): a repeated consecutive vertex
  // or a ring of fewer than 3 vertices fails instead of being skipped, and
  // the nesting is checked too (every hole directly inside its own outer
  // ring, every outer ring at top level or directly inside a hole).
  SimpleTest(SimpleScratch<P>& s, bool strict) : s_(s), pts_(s.pts), strict_(strict) {}

  // for_each(f) calls f(ring, polygon index, is a hole) for every ring.
  template <class ForEach>
  bool run(ForEach&& for_each) {
    return collect(for_each) && no_spikes() && sorted_distinct_events() && sweep();
  }

 private:
  using Ref = typename SimpleScratch<P>::Ref;
  const Ref& rv(std::uint32_t v) const { return s_.refs[v]; }
  static const P& point(const P& q) { return q; }
  static const P& point(const typename SimpleScratch<P>::XRef& q) { return *q.p; }

  static bool same_point(const P& a, const P& b) {
    return K::compare(a.x, b.x) == 0 && K::compare(a.y, b.y) == 0;
  }
  static bool lex_less(const Ref& a, const Ref& b) {
    if constexpr (!std::is_arithmetic_v<FT>) {
      // Each coordinate by the doubles when both are exact, or apart by
      // more than the two errors; by the rationals otherwise.
      auto cmp = [](double u, double v, bool eu, bool ev, double tol, const Rational& ru,
                    const Rational& rv) {
        if ((eu && ev) || std::fabs(u - v) > tol) return (u > v) - (u < v);
        return K::compare(ru, rv);
      };
      const double tol = a.usable && b.usable ? a.err + b.err : HUGE_VAL;
      const int c = cmp(a.x, b.x, a.ex, b.ex, tol, a.p->x, b.p->x);
      return c < 0 || (c == 0 && cmp(a.y, b.y, a.ey, b.ey, tol, a.p->y, b.p->y) < 0);
    } else {
      const int c = K::compare(a.x, b.x);
      return c < 0 || (c == 0 && K::compare(a.y, b.y) < 0);
    }
  }
  static bool same(const Ref& a, const Ref& b) {
    if constexpr (!std::is_arithmetic_v<FT>) {
      if (a.exact && b.exact) return a.x == b.x && a.y == b.y;
    }
    return same_point(point(a), point(b));
  }
  // orient<K>: in int64 for fixed coordinates below 2^30 (products < 2^62);
  // by the exact float predicate for rationals that are doubles.
  CLIPKIT_ALWAYS_INLINE int orient3(const Ref& a, const Ref& b, const Ref& c) const {
    if constexpr (std::is_same_v<K, FixedKernel>) {
      if (small_) {
        const std::int64_t d =
            std::int64_t(b.x - a.x) * (c.y - a.y) - std::int64_t(b.y - a.y) * (c.x - a.x);
        return (d > 0) - (d < 0);
      }
      return K::diff_det_sign(b.x, a.x, c.y, a.y, b.y, a.y, c.x, a.x);
    } else if constexpr (std::is_arithmetic_v<FT>) {
      return K::diff_det_sign(b.x, a.x, c.y, a.y, b.y, a.y, c.x, a.x);
    } else {
      if (a.exact && b.exact && c.exact)
        return fp::diff_det_sign(b.x, a.x, c.y, a.y, b.y, a.y, c.x, a.x);
      if (a.usable && b.usable && c.usable) {
        if (const int s = approx_orient(a, b, c); s != 0) return s;
      }
      return orient<K>(*a.p, *b.p, *c.p);
    }
  }

  // The sign of orient(a, b, c) from the nearest doubles when it is certain,
  // else 0. With d1 = bx - ax, d2 = by - ay, d3 = cx - ax, d4 = cy - ay
  // computed in doubles from coordinates within delta of the true ones, each
  // true difference is within h_i = 2 delta + 1.01 u |d_i| of d_i (u = 2^-53),
  // and the rounded determinant fl(fl(d1 d4) - fl(d2 d3)) is within
  //   E = 4.2 u (|d1 d4| + |d2 d3|) + 2.001 delta (|d1| + |d2| + |d3| + |d4|)
  //       + 8 delta^2
  // of the true one (products of the h_i and the u^2 terms folded into the
  // factors). Every nonzero |d_i| lies in [2^-400, 2^400], so no product
  // underflows or overflows.
  static int approx_orient(const Ref& a, const Ref& b, const Ref& c) {
    const double d1 = b.x - a.x, d2 = b.y - a.y, d3 = c.x - a.x, d4 = c.y - a.y;
    for (const double d : {d1, d2, d3, d4}) {
      const double m = std::fabs(d);
      if (m != 0 && !(m >= 0x1p-400 && m <= 0x1p400)) return 0;
    }
    const double delta = std::max({a.err, b.err, c.err});
    const double p1 = d1 * d4, p2 = d2 * d3;
    const double det = p1 - p2;
    const double bound =
        0x1p-53 * 4.2 * (std::fabs(p1) + std::fabs(p2)) +
        2.001 * delta * (std::fabs(d1) + std::fabs(d2) + std::fabs(d3) + std::fabs(d4)) +
        8 * delta * delta;
    if (det > bound) return 1;
    if (det < -bound) return -1;
    return 0;
  }

  // Vertices (consecutive repeats dropped, or failing when strict), ring
  // neighbours and edge ends. False: a ring of two distinct vertices (it
  // overlaps itself), or a strict failure.
  template <class ForEach>
  bool collect(ForEach& for_each) {
    s_.prev.clear();
    s_.next.clear();
    s_.ring_of.clear();
    s_.rings.clear();
    pts_.clear();
    bool bad = false;
    for_each([&](const Ring<FT>& r, std::size_t poly, bool hole) {
      if (bad) return;
      const auto first = static_cast<std::uint32_t>(pts_.size());
      for (const P& q : r)
        if (pts_.size() == first || !same_point(*pts_.back(), q)) pts_.push_back(&q);
      while (pts_.size() - first >= 2 && same_point(*pts_.back(), *pts_[first])) pts_.pop_back();
      const auto m = static_cast<std::uint32_t>(pts_.size() - first);
      if ((strict_ && (m != r.size() || m < 3)) || m == 2) bad = true;
      if (m <= 2) {  // no edges to sweep
        pts_.resize(first);
        return;
      }
      for (std::uint32_t k = 0; k < m; ++k) {
        s_.prev.push_back(k == 0 ? first + m - 1 : first + k - 1);
        s_.next.push_back(k + 1 == m ? first : first + k + 1);
      }
      if (strict_) {
        s_.ring_of.resize(pts_.size(), static_cast<std::uint32_t>(s_.rings.size()));
        s_.rings.push_back({static_cast<std::uint32_t>(poly), hole});
      }
    });
    if (bad) return false;
    const auto n = static_cast<std::uint32_t>(pts_.size());
    auto& refs = s_.refs;
    refs.resize(n);
    for (std::uint32_t v = 0; v < n; ++v) {
      if constexpr (std::is_arithmetic_v<FT>) {
        refs[v] = *pts_[v];
      } else {
        auto& r = refs[v];
        r.p = pts_[v];
        r.ex = K::as_double(r.p->x, r.x);
        r.ey = K::as_double(r.p->y, r.y);
        r.exact = r.ex && r.ey;
        r.err = 0;
        r.usable = true;
        if (!r.exact) {
          // Nearest doubles, within half an ulp of the larger one (both
          // normal and far from overflow, or the filter is not used).
          if (!r.ex) r.x = round_to_double(r.p->x);
          if (!r.ey) r.y = round_to_double(r.p->y);
          const double m = std::max(std::fabs(r.x), std::fabs(r.y));
          r.usable = m >= 0x1p-300 && m <= 0x1p300 && (r.x == 0 || std::fabs(r.x) >= 0x1p-300) &&
                     (r.y == 0 || std::fabs(r.y) >= 0x1p-300);
          r.err = std::ldexp(1.0, std::ilogb(m) - 52);  // ulp(m) >= each half ulp
          if (!r.usable) r.err = HUGE_VAL;
        }
      }
    }
    s_.lo.resize(n);
    s_.hi.resize(n);
    for (std::uint32_t e = 0; e < n; ++e) {
      const std::uint32_t w = s_.next[e];
      const bool fwd = lex_less(rv(e), rv(w));
      s_.lo[e] = fwd ? e : w;
      s_.hi[e] = fwd ? w : e;
    }
    if constexpr (std::is_same_v<K, FixedKernel>) {
      constexpr std::int32_t kSmall = std::int32_t(1) << 30;
      small_ = true;
      for (const P& c : refs)
        small_ &= (c.x > -kSmall) & (c.x < kSmall) & (c.y > -kSmall) & (c.y < kSmall);
    }
    return true;
  }

  // Consecutive edges of a ring overlap when they are collinear and go back.
  bool no_spikes() const {
    for (std::uint32_t v = 0; v < pts_.size(); ++v) {
      const Ref& u = rv(s_.prev[v]);
      const Ref& w = rv(s_.next[v]);
      if (orient3(u, rv(v), w) == 0 &&
          dot_sign<K>(point(rv(v)), point(u), point(rv(v)), point(w)) > 0)
        return false;
    }
    return true;
  }

  // The vertices in lexicographic order; a point at two ring positions is a
  // contact of their edges.
  bool sorted_distinct_events() {
    const auto n = static_cast<std::uint32_t>(pts_.size());
    auto& order = s_.order;
    order.resize(n);
    if constexpr (std::is_arithmetic_v<FT>) {
      auto& keys = s_.keys;
      keys.resize(n);
      for (std::uint32_t v = 0; v < n; ++v) keys[v] = {rv(v).x, rv(v).y, v};
      std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) {
        return a.x < b.x || (a.x == b.x && a.y < b.y);
      });
      for (std::uint32_t i = 0; i < n; ++i) {
        if (i > 0 && keys[i].x == keys[i - 1].x && keys[i].y == keys[i - 1].y) return false;
        order[i] = keys[i].v;
      }
    } else {
      // Rounding to nearest is monotone, so the order of the nearest doubles
      // is the true order wherever their x differ; runs of equal x are then
      // put in order by the exact comparison.
      auto& keys = s_.dkeys;
      keys.resize(n);
      for (std::uint32_t v = 0; v < n; ++v) keys[v] = {rv(v).x, rv(v).y, v};
      std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) {
        return a.x < b.x || (a.x == b.x && a.y < b.y);
      });
      for (std::uint32_t i = 0; i < n; ++i) order[i] = keys[i].v;
      for (std::uint32_t i = 0; i < n;) {
        std::uint32_t j = i + 1;
        while (j < n && keys[j].x == keys[i].x) ++j;
        if (j - i > 1)
          std::sort(order.begin() + i, order.begin() + j,
                    [this](std::uint32_t a, std::uint32_t b) { return lex_less(rv(a), rv(b)); });
        i = j;
      }
      for (std::uint32_t i = 1; i < n; ++i)
        if (same(rv(order[i - 1]), rv(order[i]))) return false;
    }
    return true;
  }

  using Slot = typename SimpleScratch<P>::Slot;
  Slot slot(std::uint32_t e) const { return {rv(s_.lo[e]), rv(s_.hi[e]), e}; }

  bool share_vertex(std::uint32_t e, std::uint32_t f) const {
    return s_.next[e] == f || s_.next[f] == e;
  }

  // Closed segments ab and cd have a common point.
  bool meet(const Ref& a, const Ref& b, const Ref& c, const Ref& d) const {
    const int o1 = orient3(a, b, c), o2 = orient3(a, b, d);
    if (o1 * o2 > 0) return false;
    const int o3 = orient3(c, d, a), o4 = orient3(c, d, b);
    if (o3 * o4 > 0) return false;
    if (o1 != 0 || o2 != 0 || o3 != 0 || o4 != 0) return true;
    return !lex_less(b, c) && !lex_less(d, a);  // collinear: the intervals overlap
  }

  // Edges without a shared vertex that have a common point.
  bool contact(const Slot& x, const Slot& y) const {
    return !share_vertex(x.e, y.e) && meet(x.a, x.b, y.a, y.b);
  }

  // Side of the event point p against status edge g: > 0 above g, < 0
  // below; 0 when p is on g's line (g spans p, so p is on g).
  int side(const Slot& g, const Ref& p) const { return orient3(g.a, g.b, p); }

  // Status positions: pos[e] for every edge in the status, kept up to date
  // by every insertion and removal (they shift the entries behind).
  void renumber(std::size_t from) {
    auto& st = s_.status;
    for (std::size_t j = from; j < st.size(); ++j) s_.pos[st[j].e] = static_cast<std::uint32_t>(j);
  }

  // The pairs that became adjacent around position i have no contact.
  bool clear_around(std::size_t i) const {
    const auto& st = s_.status;
    return !(i > 0 && contact(st[i - 1], st[i])) &&
           !(i + 1 < st.size() && contact(st[i], st[i + 1]));
  }

  // Edge e ends at v where edge f starts: f takes e's place (no other edge
  // passes through v, so the order around it is the same).
  bool replace(std::uint32_t e, std::uint32_t f) {
    const std::uint32_t i = s_.pos[e];
    s_.status[i] = slot(f);
    s_.pos[f] = i;
    return clear_around(i);
  }

  // Both edges e and f end at v: they are neighbours in the status (an edge
  // between them would pass through v), and their two neighbours become
  // adjacent.
  bool remove_pair(std::uint32_t e, std::uint32_t f) {
    auto& st = s_.status;
    const std::uint32_t i = s_.pos[e], k = s_.pos[f];
    if (i + 1 != k && k + 1 != i) return false;
    const std::size_t lo = std::min(i, k);
    st.erase(st.begin() + static_cast<std::ptrdiff_t>(lo),
             st.begin() + static_cast<std::ptrdiff_t>(lo + 2));
    renumber(lo);
    return !(lo > 0 && lo < st.size() && contact(st[lo - 1], st[lo]));
  }

  // Both edges e and f start at v: e by binary search (the event point on a
  // probed edge is a contact), f next to it on the side its far end lies.
  bool insert_pair(std::uint32_t e, std::uint32_t f, std::uint32_t v) {
    auto& st = s_.status;
    const Ref& p = rv(v);
    std::size_t lo = 0, hi = st.size();
    while (lo < hi) {  // first edge above p
      const std::size_t mid = (lo + hi) / 2;
      const int s = side(st[mid], p);
      if (s == 0) return false;  // p on an edge
      if (s > 0) {
        lo = mid + 1;
      } else {
        hi = mid;
      }
    }
    if (strict_ && !nest(v, lo)) return false;
    const bool f_above = orient3(p, rv(s_.hi[e]), rv(s_.hi[f])) > 0;
    const Slot se = slot(e), sf = slot(f);
    const Slot pair[2] = {f_above ? se : sf, f_above ? sf : se};
    st.insert(st.begin() + static_cast<std::ptrdiff_t>(lo), pair, pair + 2);
    renumber(lo);
    return clear_around(lo) && clear_around(lo + 1);
  }

  // Strict mode, at the first event of vertex v's ring (its smallest vertex,
  // where both edges start), with the ring's edges going in at status
  // position `at`: the ring's immediate container is found from the edge
  // just below. If that edge's ring G has its interior above the edge, G
  // contains the new ring; otherwise the new ring is G's sibling and has
  // G's container. (The rings are disjoint so far: no contact was found.)
  // False when the nesting is not that of a valid polygon set.
  bool nest(std::uint32_t v, std::size_t at) {
    auto& ri = s_.rings[s_.ring_of[v]];
    if (ri.started) return true;
    ri.started = true;
    // At the smallest vertex the ring turns strictly (no spikes): its
    // orientation.
    ri.ccw = orient3(rv(s_.prev[v]), rv(v), rv(s_.next[v])) > 0;
    if (at > 0) {
      const std::uint32_t g = s_.status[at - 1].e;
      const auto& rg = s_.rings[s_.ring_of[g]];
      // Interior on the left of a counter-clockwise ring's edges; edge g
      // runs left to right when it starts at its smaller end.
      const bool interior_above = (s_.lo[g] == g) == rg.ccw;
      ri.parent = interior_above ? s_.ring_of[g] : rg.parent;
    }
    const bool top = ri.parent == ~std::uint32_t(0);
    if (ri.hole) {
      if (top) return false;
      const auto& pr = s_.rings[ri.parent];
      return !pr.hole && pr.poly == ri.poly;
    }
    return top || s_.rings[ri.parent].hole;
  }

  bool sweep() {
    s_.status.clear();
    s_.pos.resize(pts_.size());
    for (const std::uint32_t v : s_.order) {
      const std::uint32_t in = s_.prev[v], out = v;
      const bool in_ends = s_.hi[in] == v, out_ends = s_.hi[out] == v;
      bool ok;
      if (in_ends != out_ends) {
        ok = in_ends ? replace(in, out) : replace(out, in);
      } else if (in_ends) {
        ok = remove_pair(in, out);
      } else {
        ok = insert_pair(in, out, v);
      }
      if (!ok) return false;
    }
    return true;
  }

  SimpleScratch<P>& s_;
  std::vector<const P*>& pts_;
  bool strict_;
  bool small_ = false;  // fixed kernel: every coordinate below 2^30 in magnitude
};

template <Kernel K, class ForEach>
bool simple(bool strict, ForEach&& for_each) {
  thread_local SimpleScratch<typename K::Point> scratch;
  SimpleTest<K> t(scratch, strict);
  const bool ok = t.run(for_each);
  scratch.trim();
  return ok;
}

template <Kernel K>
bool simple_multipolygon(const MultiPolygon<typename K::FT>& mp, bool strict) {
  return simple<K>(strict, [&](auto&& f) {
    for (std::size_t i = 0; i < mp.size(); ++i)
      for (std::size_t r = 0; r < mp[i].num_rings(); ++r) f(mp[i].ring(r), i, r > 0);
  });
}

}  // namespace

template <Kernel K>
bool rings_are_simple(std::span<const Ring<typename K::FT>> rings) {
  return simple<K>(false, [&](auto&& f) {
    for (std::size_t i = 0; i < rings.size(); ++i) f(rings[i], i, false);
  });
}

template <Kernel K>
bool rings_are_simple(const MultiPolygon<typename K::FT>& mp) {
  return simple_multipolygon<K>(mp, false);
}

template <Kernel K>
bool is_valid_polygon_set(const MultiPolygon<typename K::FT>& mp) {
  return simple_multipolygon<K>(mp, true);
}

#define CLIPKIT_INSTANTIATE_SIMPLE_RINGS(K)                        \
  template bool rings_are_simple<K>(std::span<const Ring<K::FT>>); \
  template bool rings_are_simple<K>(const MultiPolygon<K::FT>&);   \
  template bool is_valid_polygon_set<K>(const MultiPolygon<K::FT>&);
CLIPKIT_INSTANTIATE_SIMPLE_RINGS(FloatKernel)
CLIPKIT_INSTANTIATE_SIMPLE_RINGS(FixedKernel)
CLIPKIT_INSTANTIATE_SIMPLE_RINGS(ExactKernel)
#undef CLIPKIT_INSTANTIATE_SIMPLE_RINGS

}  // namespace clipkit
