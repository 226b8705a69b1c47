// Homogeneous frustum clipping of polygons with attributes (see the header for
// the contract). One Sutherland-Hodgman stage per clip plane; every vertex
// carries its provenance so that decisions about input and edge vertices are
// exact predicates on the input.
#include "clipkit/clip/polygon_homogeneous.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

namespace clipkit {

std::string_view to_string(HVertexKind k) {
  switch (k) {
    case HVertexKind::input:
      return "input";
    case HVertexKind::edge:
      return "edge";
    case HVertexKind::interior:
      return "interior";
  }
  return "input";
}

namespace {

// Attribute arithmetic: exact rationals for the exact kernel, doubles otherwise.
template <Kernel K>
struct AttrType {
  using type = double;
};
template <>
struct AttrType<ExactKernel> {
  using type = Rational;
};

template <Kernel K>
constexpr bool kRounded = !K::kExactConstructions;

CLIPKIT_ALWAYS_INLINE double lerp_attr(double a, double b, double t) {
  const double v = a + t * (b - a);
  return std::clamp(v, std::min(a, b), std::max(a, b));
}
inline Rational lerp_attr(const Rational& a, const Rational& b, const Rational& t) {
  return Rational(a + t * (b - a));
}

// Puts h exactly on plane m: coord[axis] = -s_m w.
template <Kernel K>
void snap_to_plane(typename K::HP& h, int m) {
  h[plane_axis(m)] = plane_sign(m) > 0 ? K::neg(h.w) : h.w;
}

template <Kernel K>
class Pipeline {
 public:
  using FT = typename K::FT;
  using HP = typename K::HP;
  using A = typename AttrType<K>::type;

  explicit Pipeline(const HPolygon<FT>& in)
      : in_(in), n_(in.vertices.size()), na_(in.attribute_count) {
    pool_.reserve((n_ + 8) * na_);
    for (double a : in.attributes) pool_.push_back(A(a));
    ring_.reserve(n_ + 8);
    for (std::size_t i = 0; i < n_; ++i) {
      Node v;
      v.p = in.vertices[i];
      v.src = {HVertexKind::input, static_cast<std::int32_t>(i), -1};
      v.edge_on = static_cast<std::int32_t>(i);
      v.row = i;
      ring_.push_back(v);
    }
  }

  HPolygonClip<FT> run() {
    std::vector<Node> next;
    std::vector<int> side;
    next.reserve(ring_.size() + 8);
    for (int k = 0; k < kNumClipPlanes && !ring_.empty(); ++k) {
      const std::size_t m = ring_.size();
      side.resize(m);
      bool any_out = false, any_in = false;
      for (std::size_t i = 0; i < m; ++i) {
        side[i] = side_of(ring_[i], k);
        any_out |= side[i] < 0;
        any_in |= side[i] >= 0;
      }
      if (!any_out) continue;  // the stage changes nothing
      next.clear();
      if (any_in) {
        for (std::size_t i = 0; i < m; ++i) {
          const std::size_t j = i + 1 == m ? 0 : i + 1;
          const Node& s = ring_[i];
          const int ss = side[i], se = side[j];
          if (ss >= 0) {
            next.push_back(s);
            if (ss == 0 && se < 0) next.back().edge_on = -1;
          }
          if ((ss > 0 && se < 0) || (ss < 0 && se > 0)) {
            Node x =
                s.edge_on >= 0 ? edge_crossing(s, ss, k) : interior_crossing(s, ring_[j], ss, k);
            x.edge_on = ss < 0 ? s.edge_on : -1;
            next.push_back(std::move(x));
          }
        }
      }
      ring_.swap(next);
    }
    return finish();
  }

 private:
  struct Node {
    HP p;
    HVertexSource src;
    int den_sign = 0;           // edge vertex: sign of d_plane(P) - d_plane(Q)
    std::int32_t edge_on = -1;  // input edge holding the ring edge to the next node
    std::size_t row = 0;        // attribute row in pool_
  };

  std::size_t next_index(std::size_t i) const { return i + 1 == n_ ? 0 : i + 1; }

  // The exact side of a pipeline vertex (input and edge vertices from the
  // input coordinates).
  int side_of(const Node& v, int m) const {
    switch (v.src.kind) {
      case HVertexKind::input:
        return plane_side<K>(in_.vertices[static_cast<std::size_t>(v.src.index)], m);
      case HVertexKind::edge: {
        if (m == v.src.plane) return 0;
        const std::size_t e = static_cast<std::size_t>(v.src.index);
        // d_m(X) = (d_k(P) d_m(Q) - d_m(P) d_k(Q)) / (d_k(P) - d_k(Q)).
        return v.den_sign *
               plane_param_det<K>(in_.vertices[e], in_.vertices[next_index(e)], m, v.src.plane);
      }
      case HVertexKind::interior:
        break;
    }
    return plane_side<K>(v.p, m);
  }

  // Appends the attribute row a + t (b - a) and returns its index.
  std::size_t lerp_row(std::size_t ra, std::size_t rb, const typename K::Param& t) {
    const std::size_t r = na_ == 0 ? 0 : pool_.size() / na_;
    for (std::size_t c = 0; c < na_; ++c) {
      A v = lerp_attr(pool_[ra * na_ + c], pool_[rb * na_ + c], t);
      pool_.push_back(std::move(v));
    }
    return r;
  }

  // Input edge s.edge_on crosses plane k strictly between s and its successor.
  Node edge_crossing(const Node& s, int ss, int k) {
    const std::size_t e = static_cast<std::size_t>(s.edge_on);
    const std::size_t f = next_index(e);
    const HP& P = in_.vertices[e];
    const HP& Q = in_.vertices[f];
    Node x;
    x.p = K::hpoint(P, Q, k);
    if constexpr (kRounded<K>) {
      for (int m = 0; m < kNumClipPlanes; ++m)
        if (m != k && plane_param_det<K>(P, Q, m, k) == 0) snap_to_plane<K>(x.p, m);
    }
    x.src = {HVertexKind::edge, static_cast<std::int32_t>(e), k};
    x.den_sign = ss;  // s precedes its successor along P -> Q
    const bool swap = detail::hlex_less(Q, P);
    x.row = swap ? lerp_row(f, e, K::hparam(Q, P, k)) : lerp_row(e, f, K::hparam(P, Q, k));
    return x;
  }

  // A direction-independent order of pipeline vertices: coordinates, then
  // attributes (rounding can make distinct vertices coincide).
  bool node_less(const Node& a, const Node& b) const {
    if (detail::hlex_less(a.p, b.p)) return true;
    if (detail::hlex_less(b.p, a.p)) return false;
    for (std::size_t c = 0; c < na_; ++c) {
      const A& x = pool_[a.row * na_ + c];
      const A& y = pool_[b.row * na_ + c];
      if (x < y) return true;
      if (y < x) return false;
    }
    return false;
  }

  // A pipeline-made edge s -> e (symbolic sides strictly opposite) crosses
  // plane k. Built from the kernel coordinates; when rounding put an edge
  // vertex on the wrong side of plane k, the endpoint that is (within its
  // rounding) on the plane is used, put exactly on it.
  Node interior_crossing(const Node& s, const Node& e, int ss, int k) {
    Node x;
    x.src = {HVertexKind::interior, -1, k};
    const int rs = plane_side<K>(s.p, k), re = plane_side<K>(e.p, k);
    const bool s_first = !node_less(e, s);
    if (rs == 0 || re == 0) {
      const Node& d = (rs == 0 && re == 0) ? (s_first ? s : e) : (rs == 0 ? s : e);
      x.p = d.p;
      x.row = d.row;
    } else if (rs != re) {
      x.p = K::hpoint(s.p, e.p, k);
      x.row = s_first ? lerp_row(s.row, e.row, K::hparam(s.p, e.p, k))
                      : lerp_row(e.row, s.row, K::hparam(e.p, s.p, k));
    } else {
      const Node& d = rs != ss ? s : e;  // the one rounding moved across the plane
      x.p = d.p;
      snap_to_plane<K>(x.p, k);
      x.row = d.row;
    }
    return x;
  }

  HPolygonClip<FT> finish() {
    HPolygonClip<FT> out;
    out.polygon.attribute_count = na_;
    auto& verts = out.polygon.vertices;
    verts.reserve(ring_.size());
    out.source.reserve(ring_.size());
    out.edge_on.reserve(ring_.size());
    out.polygon.attributes.reserve(ring_.size() * na_);
    bool dropped_first = false;
    for (const Node& v : ring_) {
      HP p = v.p;
      if constexpr (kRounded<K>) {
        if (K::sign(p.w) < 0) p.w = FT(0);
        for (int i = 0; i < 3; ++i) {
          if (K::compare(p[i], p.w) > 0)
            p[i] = p.w;
          else if (K::compare(p[i], K::neg(p.w)) < 0)
            p[i] = K::neg(p.w);
        }
      }
      if (K::sign(p.w) == 0) {  // sealed: w = 0 only at the origin
        out.origin_removed = true;
        if (out.edge_on.empty())
          dropped_first = true;
        else
          out.edge_on.back() = -1;
        continue;
      }
      verts.push_back(p);
      out.source.push_back(v.src);
      out.edge_on.push_back(v.edge_on);
      for (std::size_t c = 0; c < na_; ++c) {
        const A& a = pool_[v.row * na_ + c];
        if constexpr (std::is_same_v<A, double>)
          out.polygon.attributes.push_back(a);
        else
          out.polygon.attributes.push_back(round_to_double(a));
      }
    }
    if (dropped_first && !out.edge_on.empty()) out.edge_on.back() = -1;
    return out;
  }

  const HPolygon<FT>& in_;
  std::size_t n_, na_;
  std::vector<A> pool_;
  std::vector<Node> ring_;
};

}  // namespace

template <Kernel K>
void validate_hpolygon(const HPolygon<typename K::FT>& p, std::string_view where) {
  const std::string w(where);
  const std::size_t n = p.vertices.size(), na = p.attribute_count;
  if (n > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw InvalidInput(w + ": " + std::to_string(n) + " vertices (at most 2^31 - 1)");
  if (na != 0 && n > std::numeric_limits<std::size_t>::max() / na)
    throw InvalidInput(w + ": attribute count " + std::to_string(na) + " is too large");
  if (p.attributes.size() != n * na)
    throw InvalidInput(w + ": attribute array holds " + std::to_string(p.attributes.size()) +
                       " values, expected " + std::to_string(n) + " vertices x " +
                       std::to_string(na) + " attributes = " + std::to_string(n * na));
  for (std::size_t i = 0; i < n; ++i) {
    const std::string at = w + " vertex " + std::to_string(i + 1);
    validate_hpoint<K>(p.vertices[i], at);
    for (std::size_t c = 0; c < na; ++c) {
      const double a = p.attributes[i * na + c];
      if (std::isnan(a))
        throw InvalidInput(at + ": attribute " + std::to_string(c + 1) + " is not a number");
      if (!(std::fabs(a) <= kMaxAttributeMagnitude))
        throw InvalidInput(at + ": attribute " + std::to_string(c + 1) + " = " + format_double(a) +
                           (std::isinf(a) ? " is not finite" : " exceeds the limit 2^1000"));
    }
  }
}

template <Kernel K>
HPolygonClip<typename K::FT> clip_polygon_homogeneous_unchecked(const HPolygon<typename K::FT>& p) {
  return Pipeline<K>(p).run();
}

template <Kernel K>
HPolygonClip<typename K::FT> clip_polygon_homogeneous(const HPolygon<typename K::FT>& p) {
  validate_hpolygon<K>(p);
  return clip_polygon_homogeneous_unchecked<K>(p);
}

#define CLIPKIT_INSTANTIATE_POLYGON_HOMOGENEOUS(K)                                            \
  template void validate_hpolygon<K>(const HPolygon<K::FT>&, std::string_view);               \
  template HPolygonClip<K::FT> clip_polygon_homogeneous_unchecked<K>(const HPolygon<K::FT>&); \
  template HPolygonClip<K::FT> clip_polygon_homogeneous<K>(const HPolygon<K::FT>&);
CLIPKIT_INSTANTIATE_POLYGON_HOMOGENEOUS(FloatKernel)
CLIPKIT_INSTANTIATE_POLYGON_HOMOGENEOUS(FixedKernel)
CLIPKIT_INSTANTIATE_POLYGON_HOMOGENEOUS(ExactKernel)
#undef CLIPKIT_INSTANTIATE_POLYGON_HOMOGENEOUS

}  // namespace clipkit
