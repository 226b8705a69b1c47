// The simple-boundary test (include/clipkit/clip/simple_rings.hpp): a
// Shamos-Hoey sweep over the looked-at edges in lexicographic vertex order,
// with exact predicates, stopping at the first contact.
#include "clipkit/clip/simple_rings.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "clipkit/core/workspace.hpp"

namespace clipkit {
namespace {

// Per-thread scratch, given back when it outgrows a quarter of the
// workspace budget.
template <class P>
struct SimpleScratch {
  std::vector<const P*> pts;
  std::vector<std::uint32_t> prev, next, order, status;
  std::vector<std::uint8_t> looked;  // bit 0: edge v -> next[v] looked at; bit 1: vertex looked at
  void trim() {
    const std::size_t bytes =
        pts.capacity() * sizeof(const P*) +
        (prev.capacity() + next.capacity() + order.capacity() + status.capacity()) *
            sizeof(std::uint32_t) +
        looked.capacity();
    if (bytes > workspace_budget() / 4) *this = SimpleScratch{};
  }
};

template <Kernel K>
class SimpleTest {
 public:
  using FT = typename K::FT;
  using P = typename K::Point;

  SimpleTest(const Box2<FT>* within, SimpleScratch<P>& s) : within_(within), s_(s), pts_(s.pts) {}

  // for_each(f) calls f(ring) for every ring.
  template <class ForEach>
  bool run(ForEach&& for_each) {
    if (!collect(for_each)) return false;
    if (!no_spikes()) return false;
    sort_events();
    if (!distinct_points()) return false;
    return sweep();
  }

 private:
  const P& pt(std::uint32_t v) const { return *pts_[v]; }
  bool lex_less(const P& a, const P& b) const {
    const int c = K::compare(a.x, b.x);
    return c < 0 || (c == 0 && K::compare(a.y, b.y) < 0);
  }
  bool same(const P& a, const P& b) const {
    return K::compare(a.x, b.x) == 0 && K::compare(a.y, b.y) == 0;
  }
  // The edge v -> next[v], from its lexicographically smaller end.
  std::uint32_t left(std::uint32_t e) const {
    const std::uint32_t w = s_.next[e];
    return lex_less(pt(w), pt(e)) ? w : e;
  }
  std::uint32_t right(std::uint32_t e) const { return left(e) == e ? s_.next[e] : e; }
  bool edge_meets_box(const P& a, const P& b) const {
    const Box2<FT>& w = *within_;
    const bool ax = K::compare(a.x, b.x) <= 0;
    const bool ay = K::compare(a.y, b.y) <= 0;
    const FT& x0 = ax ? a.x : b.x;
    const FT& x1 = ax ? b.x : a.x;
    const FT& y0 = ay ? a.y : b.y;
    const FT& y1 = ay ? b.y : a.y;
    return K::compare(x1, w.xmin) >= 0 && K::compare(x0, w.xmax) <= 0 &&
           K::compare(y1, w.ymin) >= 0 && K::compare(y0, w.ymax) <= 0;
  }

  // Vertices without consecutive repeats, ring neighbours, and which edges
  // and vertices are looked at. False: a ring of two distinct vertices.
  template <class ForEach>
  bool collect(ForEach& for_each) {
    s_.prev.clear();
    s_.next.clear();
    s_.looked.clear();
    pts_.clear();
    bool two = false;  // a looked-at ring of two distinct vertices
    for_each([&](const Ring<FT>& r) {
      if (two) return;
      const std::size_t n = r.size();
      const auto first = static_cast<std::uint32_t>(pts_.size());
      for (std::size_t k = 0; k < n; ++k)
        if (pts_.size() == first || !same(*pts_.back(), r[k])) pts_.push_back(&r[k]);
      while (pts_.size() - first >= 2 && same(*pts_.back(), *pts_[first])) pts_.pop_back();
      const auto m = static_cast<std::uint32_t>(pts_.size() - first);
      if (m == 2 && (within_ == nullptr || edge_meets_box(*pts_[first], *pts_[first + 1])))
        two = true;
      if (m <= 2) {  // no edges to sweep
        pts_.resize(first);
        return;
      }
      for (std::uint32_t k = 0; k < m; ++k) {
        s_.prev.push_back(first + (k + m - 1) % m);
        s_.next.push_back(first + (k + 1) % m);
      }
    });
    if (two) return false;
    const auto n = static_cast<std::uint32_t>(pts_.size());
    s_.looked.assign(n, within_ == nullptr ? 3 : 0);
    if (within_ != nullptr) {
      for (std::uint32_t v = 0; v < n; ++v)
        if (edge_meets_box(pt(v), pt(s_.next[v]))) {
          s_.looked[v] |= 3;
          s_.looked[s_.next[v]] |= 2;
        }
    }
    return true;
  }

  // Consecutive edges of a ring overlap when they are collinear and go back.
  bool no_spikes() const {
    for (std::uint32_t v = 0; v < pts_.size(); ++v) {
      if ((s_.looked[v] & 2) == 0) continue;
      const P& u = pt(s_.prev[v]);
      const P& w = pt(s_.next[v]);
      if (orient<K>(u, pt(v), w) == 0 && dot_sign<K>(pt(v), u, pt(v), w) > 0) return false;
    }
    return true;
  }

  void sort_events() {
    s_.order.clear();
    for (std::uint32_t v = 0; v < pts_.size(); ++v)
      if ((s_.looked[v] & 2) != 0) s_.order.push_back(v);
    std::sort(s_.order.begin(), s_.order.end(),
              [this](std::uint32_t a, std::uint32_t b) { return lex_less(pt(a), pt(b)); });
  }

  // A point at two ring positions is a contact of their edges.
  bool distinct_points() const {
    for (std::size_t i = 1; i < s_.order.size(); ++i)
      if (same(pt(s_.order[i - 1]), pt(s_.order[i]))) return false;
    return true;
  }

  bool share_vertex(std::uint32_t e, std::uint32_t f) const {
    return s_.next[e] == f || s_.next[f] == e;
  }
  // Edge g has vertex v as an end.
  bool incident(std::uint32_t g, std::uint32_t v) const { return g == v || s_.next[g] == v; }

  // Closed segments e and f (edges without a shared vertex) have a common point.
  bool meet(std::uint32_t e, std::uint32_t f) const {
    const P& a = pt(e);
    const P& b = pt(s_.next[e]);
    const P& c = pt(f);
    const P& d = pt(s_.next[f]);
    const int o1 = orient<K>(a, b, c), o2 = orient<K>(a, b, d);
    if (o1 * o2 > 0) return false;
    const int o3 = orient<K>(c, d, a), o4 = orient<K>(c, d, b);
    if (o3 * o4 > 0) return false;
    if (o1 != 0 || o2 != 0 || o3 != 0 || o4 != 0) return true;
    // Collinear: overlap of the lexicographic intervals.
    const P& el = pt(left(e));
    const P& er = pt(right(e));
    const P& fl = pt(left(f));
    const P& fr = pt(right(f));
    return !lex_less(er, fl) && !lex_less(fr, el);
  }

  bool contact(std::uint32_t e, std::uint32_t f) const { return !share_vertex(e, f) && meet(e, f); }

  // Side of the event point p = pt(v) against status edge g: > 0 above g,
  // < 0 below; 0 when p is on g's line (g spans p, so p is on g).
  int side(std::uint32_t g, const P& p) const { return orient<K>(pt(left(g)), pt(right(g)), p); }

  bool remove(std::uint32_t e, std::uint32_t v) {
    auto& st = s_.status;
    const P& p = pt(v);
    std::size_t lo = 0, hi = st.size();
    while (lo < hi) {  // first edge not strictly below p
      const std::size_t mid = (lo + hi) / 2;
      if (st[mid] != e && side(st[mid], p) > 0) {
        lo = mid + 1;
      } else {
        hi = mid;
      }
    }
    std::size_t i = lo;
    for (; i < st.size() && st[i] != e; ++i) {
      // Only the other edge of v ends at p; anything else through p touches e.
      if (!incident(st[i], v) || side(st[i], p) != 0) return false;
    }
    if (i == st.size()) return false;  // not where the order says: a contact
    st.erase(st.begin() + static_cast<std::ptrdiff_t>(i));
    return !(i > 0 && i < st.size() && contact(st[i - 1], st[i]));
  }

  bool insert(std::uint32_t e, std::uint32_t v) {
    auto& st = s_.status;
    const P& p = pt(v);
    const P& b = pt(right(e));
    std::size_t lo = 0, hi = st.size();
    while (lo < hi) {  // first edge above e
      const std::size_t mid = (lo + hi) / 2;
      const std::uint32_t g = st[mid];
      int s = side(g, p);
      if (s == 0) {
        if (!incident(g, v)) return false;  // p on g
        s = orient<K>(p, pt(right(g)), b);  // g also starts at p
      }
      if (s > 0) {
        lo = mid + 1;
      } else {
        hi = mid;
      }
    }
    st.insert(st.begin() + static_cast<std::ptrdiff_t>(lo), e);
    if (lo > 0 && contact(st[lo - 1], e)) return false;
    if (lo + 1 < st.size() && contact(st[lo + 1], e)) return false;
    return true;
  }

  bool sweep() {
    s_.status.clear();
    for (const std::uint32_t v : s_.order) {
      const std::uint32_t in = s_.prev[v], out = v;
      const bool in_looked = (s_.looked[in] & 1) != 0, out_looked = (s_.looked[out] & 1) != 0;
      // Edges ending at v first, then edges starting at v.
      if (in_looked && right(in) == v && !remove(in, v)) return false;
      if (out_looked && right(out) == v && !remove(out, v)) return false;
      if (in_looked && left(in) == v && !insert(in, v)) return false;
      if (out_looked && left(out) == v && !insert(out, v)) return false;
    }
    return true;
  }

  const Box2<FT>* within_;
  SimpleScratch<P>& s_;
  std::vector<const P*>& pts_;
};

template <Kernel K, class ForEach>
bool simple(const Box2<typename K::FT>* within, ForEach&& for_each) {
  thread_local SimpleScratch<typename K::Point> scratch;
  SimpleTest<K> t(within, scratch);
  const bool ok = t.run(for_each);
  scratch.trim();
  return ok;
}

}  // namespace

template <Kernel K>
bool rings_are_simple(std::span<const Ring<typename K::FT>> rings,
                      const Box2<typename K::FT>* within) {
  return simple<K>(within, [&](auto&& f) {
    for (const auto& r : rings) f(r);
  });
}

template <Kernel K>
bool rings_are_simple(const Polygon<typename K::FT>& p, const Box2<typename K::FT>* within) {
  return simple<K>(within, [&](auto&& f) {
    for (std::size_t r = 0; r < p.num_rings(); ++r) f(p.ring(r));
  });
}

template <Kernel K>
bool rings_are_simple(const MultiPolygon<typename K::FT>& mp, const Box2<typename K::FT>* within) {
  return simple<K>(within, [&](auto&& f) {
    for (const auto& p : mp)
      for (std::size_t r = 0; r < p.num_rings(); ++r) f(p.ring(r));
  });
}

namespace {

// Exact crossing parity of the rightward ray from q with ring r (q not on r).
template <Kernel K>
bool inside_ring(const typename K::Point& q, const Ring<typename K::FT>& r) {
  bool in = false;
  const std::size_t n = r.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const auto& a = r[j];
    const auto& b = r[i];
    const bool ua = K::compare(a.y, q.y) > 0, ub = K::compare(b.y, q.y) > 0;
    if (ua == ub) continue;
    // The edge crosses the line y = q.y; to the right of q when q is on the
    // side of a -> b that points left of the upward direction.
    const int o = orient<K>(a, b, q);
    if ((o > 0) == ub) in = !in;
  }
  return in;
}

}  // namespace

template <Kernel K>
bool is_valid_polygon_set(const MultiPolygon<typename K::FT>& mp) {
  using FT = typename K::FT;
  for (const auto& p : mp)
    for (std::size_t r = 0; r < p.num_rings(); ++r) {
      const auto& ring = p.ring(r);
      if (ring.size() < 3) return false;
      for (std::size_t i = 0; i < ring.size(); ++i)
        if (ring[i] == ring[(i + 1) % ring.size()]) return false;
      for (std::size_t i = 0; i < ring.size(); ++i)
        if (orient<K>(ring[i], ring[(i + 1) % ring.size()], ring[(i + 2) % ring.size()]) == 0 &&
            dot_sign<K>(ring[(i + 1) % ring.size()], ring[i], ring[(i + 1) % ring.size()],
                        ring[(i + 2) % ring.size()]) > 0)
          return false;
    }
  if (!rings_are_simple<K>(mp)) return false;
  // The rings are disjoint: nesting by containment of one vertex each.
  struct R {
    const Ring<FT>* ring;
    Box2<FT> box;
    std::size_t poly;
    bool hole;
  };
  std::vector<R> rs;
  for (std::size_t i = 0; i < mp.size(); ++i)
    for (std::size_t r = 0; r < mp[i].num_rings(); ++r)
      rs.push_back({&mp[i].ring(r), extent_of(mp[i].ring(r)), i, r > 0});
  if (rs.size() <= 1) return true;
  std::vector<std::size_t> order(rs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return K::compare(rs[a].box.xmin, rs[b].box.xmin) < 0;
  });
  // containers[j]: the rings containing ring j's first vertex.
  std::vector<std::vector<std::size_t>> containers(rs.size());
  for (std::size_t oi = 0; oi < order.size(); ++oi) {
    const std::size_t i = order[oi];
    for (std::size_t oj = oi + 1; oj < order.size(); ++oj) {
      const std::size_t j = order[oj];
      if (K::compare(rs[j].box.xmin, rs[i].box.xmax) > 0) break;
      // i may contain j, or j contain i (xmin of j >= xmin of i: only when equal).
      for (const auto& [outer, inner] : {std::pair{i, j}, std::pair{j, i}}) {
        const Box2<FT>& a = rs[outer].box;
        const Box2<FT>& b = rs[inner].box;
        if (K::compare(b.xmin, a.xmin) < 0 || K::compare(a.xmax, b.xmax) < 0 ||
            K::compare(b.ymin, a.ymin) < 0 || K::compare(a.ymax, b.ymax) < 0)
          continue;
        if (inside_ring<K>(rs[inner].ring->front(), *rs[outer].ring))
          containers[inner].push_back(outer);
      }
    }
  }
  for (std::size_t j = 0; j < rs.size(); ++j) {
    std::size_t parent = rs.size();  // the container contained by all others
    for (const std::size_t c : containers[j])
      if (parent == rs.size() || containers[c].size() > containers[parent].size()) parent = c;
    if (rs[j].hole) {
      if (parent == rs.size() || rs[parent].hole || rs[parent].poly != rs[j].poly) return false;
    } else if (parent != rs.size() && !rs[parent].hole) {
      return false;
    }
  }
  return true;
}

#define CLIPKIT_INSTANTIATE_SIMPLE_RINGS(K)                                            \
  template bool rings_are_simple<K>(std::span<const Ring<K::FT>>, const Box2<K::FT>*); \
  template bool rings_are_simple<K>(const Polygon<K::FT>&, const Box2<K::FT>*);        \
  template bool rings_are_simple<K>(const MultiPolygon<K::FT>&, const Box2<K::FT>*);   \
  template bool is_valid_polygon_set<K>(const MultiPolygon<K::FT>&);
CLIPKIT_INSTANTIATE_SIMPLE_RINGS(FloatKernel)
CLIPKIT_INSTANTIATE_SIMPLE_RINGS(FixedKernel)
CLIPKIT_INSTANTIATE_SIMPLE_RINGS(ExactKernel)
#undef CLIPKIT_INSTANTIATE_SIMPLE_RINGS

}  // namespace clipkit
