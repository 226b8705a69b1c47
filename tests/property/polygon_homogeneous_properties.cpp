// Homogeneous frustum clipping of polygons with attributes
// (clip/polygon_homogeneous.hpp), for every kernel: against the exact segment
// oracle (oracle::clip_segment_homogeneous) edge by edge, against an
// independent exact construction of triangle ∩ view volume, between kernels,
// and crack-freeness of clipped meshes. Sized by RC_PARAMS=max_success=N (see
// tests/CMakeLists.txt).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "clipkit/clip/polygon_homogeneous.hpp"
#include "clipkit/testing/contracts.hpp"
#include "clipkit/testing/generators.hpp"

namespace ck = clipkit;
namespace ckt = clipkit::testing;
using ck::HVertexKind;
using ck::Rational;

namespace {

using EH = ck::HPoint<Rational>;

// ---- generators ----

// Attribute values: small grid values mostly, some arbitrary doubles, some
// huge and tiny magnitudes.
rc::Gen<double> gen_attribute() {
  return rc::gen::weightedOneOf<double>({
      {8, rc::gen::map(rc::gen::inRange(-8, 9), [](int v) { return double(v); })},
      {4, rc::gen::map(rc::gen::inRange(-64, 65), [](int v) { return v / 8.0; })},
      {3, rc::gen::map(rc::gen::inRange(-1000000, 1000001), [](int v) { return v / 997.0; })},
      {1,
       rc::gen::map(rc::gen::pair(rc::gen::inRange(-1000, 1001), rc::gen::inRange(-1060, 990)),
                    [](std::pair<int, int> v) { return std::ldexp(double(v.first), v.second); })},
  });
}

// Polygons: mostly triangles and quads of ckt::gen_hpoint vertices (small
// grid, often on a plane), with repeated and antipodal vertices (edges
// through the 4D origin) now and then.
template <ck::Kernel K>
rc::Gen<ck::HPolygon<typename K::FT>> gen_hpolygon() {
  return rc::gen::exec([] {
    ck::HPolygon<typename K::FT> p;
    const int n = *rc::gen::weightedElement<int>({{1, 1}, {1, 2}, {8, 3}, {4, 4}, {2, 5}, {1, 7}});
    for (int i = 0; i < n; ++i) {
      const int kind = *rc::gen::inRange(0, 12);
      if (i > 0 && kind == 0) {
        p.vertices.push_back(p.vertices[std::size_t(*rc::gen::inRange(0, i))]);
      } else if (i > 0 && kind == 1) {
        auto v = p.vertices[std::size_t(*rc::gen::inRange(0, i))];
        for (int c = 0; c < 4; ++c) v[c] = K::neg(v[c]);
        p.vertices.push_back(v);
      } else {
        p.vertices.push_back(*ckt::gen_hpoint<K>());
      }
    }
    p.attribute_count = std::size_t(*rc::gen::inRange(0, 4));
    for (std::size_t i = 0; i < p.vertices.size() * p.attribute_count; ++i)
      p.attributes.push_back(*gen_attribute());
    return p;
  });
}

// ---- exact helpers ----

template <ck::Kernel K>
EH ex(const ck::HPoint<typename K::FT>& h) {
  return ckt::exact_of<K>(h);
}

Rational dist(const EH& h, int k) {
  const int a = ck::plane_axis(k);
  return ck::plane_sign(k) > 0 ? Rational(h.w + h[a]) : Rational(h.w - h[a]);
}

bool in_volume(const EH& h) {
  for (int k = 0; k < ck::kNumClipPlanes; ++k)
    if (sgn(dist(h, k)) < 0) return false;
  return true;
}

template <class T>
std::string show(const ck::HPolygon<T>& p) {
  std::ostringstream os;
  os << "{";
  for (std::size_t i = 0; i < p.vertices.size(); ++i) {
    os << (i ? ", " : "") << p.vertices[i];
    for (std::size_t c = 0; c < p.attribute_count; ++c)
      os << " " << ck::format_double(p.attributes_of(i)[c]);
  }
  return os.str() + "}";
}

// Exact a(P) + t (a(Q) - a(P)) per attribute.
Rational lerp(double a, double b, const Rational& t) {
  const Rational ra = ck::rational_from_double(a), rb = ck::rational_from_double(b);
  return Rational(ra + t * (rb - ra));
}

// The documented bound for rounded kernels at edge vertices.
bool attribute_within_bound(double got, const Rational& want, double a, double b) {
  const double m = std::max(std::fabs(a), std::fabs(b));
  const Rational err = abs(Rational(ck::rational_from_double(got) - want));
  return err <= ck::rational_from_double(std::ldexp(m, -50)) +
                    ck::rational_from_double(std::ldexp(1.0, -1072));
}

template <ck::Kernel K>
void check_attribute(double got, const Rational& want, double a, double b, const char* what) {
  if constexpr (std::is_same_v<K, ck::ExactKernel>) {
    if (got != ck::round_to_double(want))
      RC_FAIL(std::string(what) + ": got " + ck::format_double(got) + ", exact " +
              ck::to_string(want));
  } else {
    if (!attribute_within_bound(got, want, a, b))
      RC_FAIL(std::string(what) + ": got " + ck::format_double(got) + ", exact " +
              ck::to_string(want) + " (bound 2^-50 M)");
  }
}

// ---- 1. every input edge against the segment oracle ----

// Every output vertex is in the closed volume with w > 0; each input edge's
// clipped portion (oracle) is exactly one output edge labelled with it (a
// single-point portion: an output vertex), within the kernel's coordinate
// contract; edges labelled -1 lie on a clip plane (exact kernel); attributes
// of input vertices are the input's, those of edge vertices the exact
// interpolation at the exact parameter (exact: correctly rounded; fixed and
// float: within 2^-50 M), those of interior vertices within the input range.
template <ck::Kernel K>
void edges_match_oracle() {
  const auto in = *gen_hpolygon<K>();
  const auto r = ck::clip_polygon_homogeneous_unchecked<K>(in);
  const auto& out = r.polygon;
  const std::size_t n = in.vertices.size(), m = out.vertices.size(), na = in.attribute_count;
  RC_ASSERT(r.source.size() == m);
  RC_ASSERT(r.edge_on.size() == m);
  RC_ASSERT(out.attribute_count == na);
  RC_ASSERT(out.attributes.size() == m * na);
  for (const auto& v : out.vertices) {
    for (int k = 0; k < ck::kNumClipPlanes; ++k) RC_ASSERT(ck::plane_side<K>(v, k) >= 0);
    RC_ASSERT(K::sign(v.w) > 0);
  }
  for (std::size_t e = 0; e < n; ++e) {
    const auto& P = in.vertices[e];
    const auto& Q = in.vertices[(e + 1) % n];
    const auto want = ck::oracle::clip_segment_homogeneous({ex<K>(P), ex<K>(Q)});
    std::vector<std::size_t> labelled;
    for (std::size_t j = 0; j < m; ++j)
      if (r.edge_on[j] == std::int32_t(e)) labelled.push_back(j);
    const double mag = ckt::max_magnitude<K>({P.x, P.y, P.z, P.w, Q.x, Q.y, Q.z, Q.w});
    auto matches = [&](const ck::HPoint<typename K::FT>& got, const EH& w) {
      for (int c = 0; c < 4; ++c)
        if (ckt::coordinate_violation<K>(got[c], w[c], mag, nullptr, "c")) return false;
      return true;
    };
    // The w > 0 guard removes the origin (in the fixed kernel also what
    // rounds to it): a portion ending there loses that endpoint and its label.
    auto removed = [&](const EH& w) {
      if constexpr (std::is_same_v<K, ck::FixedKernel>) {
        for (int c = 0; c < 4; ++c)
          if (ck::round_to_grid_mpz(w[c], 0) != 0) return false;
        return true;
      } else {
        return sgn(w.x) == 0 && sgn(w.y) == 0 && sgn(w.z) == 0 && sgn(w.w) == 0;
      }
    };
    if (want.empty) {
      RC_ASSERT(labelled.empty());
      for (const auto& s : r.source)
        RC_ASSERT(!(s.kind == HVertexKind::edge && s.index == std::int32_t(e)));
      continue;
    }
    if (removed(want.a) || removed(want.b)) {
      RC_ASSERT(r.origin_removed);
      RC_ASSERT(labelled.empty());
      for (const auto* w : {&want.a, &want.b}) {
        if (removed(*w)) continue;
        bool found = false;
        for (const auto& v : out.vertices) found |= matches(v, *w);
        if (!found) RC_FAIL("edge " + std::to_string(e) + ": endpoint missing: " + show(out));
      }
      continue;
    }
    if (want.t0 == want.t1) {
      RC_ASSERT(labelled.empty());
      bool found = false;
      for (const auto& v : out.vertices) found |= matches(v, want.a);
      if (!found) RC_FAIL("edge " + std::to_string(e) + ": point portion missing: " + show(out));
      continue;
    }
    if (labelled.size() != 1)
      RC_FAIL("edge " + std::to_string(e) + ": " + std::to_string(labelled.size()) +
              " output edges labelled with it; in " + show(in) + " out " + show(out));
    const std::size_t j = labelled[0];
    if (!matches(out.vertices[j], want.a) || !matches(out.vertices[(j + 1) % m], want.b))
      RC_FAIL("edge " + std::to_string(e) + ": portion differs from the oracle; in " + show(in) +
              " out " + show(out));
  }
  // Boundary edges lie on a clip plane (exact: rounded kernels interpolate
  // interior vertices from rounded ones).
  if constexpr (std::is_same_v<K, ck::ExactKernel>) {
    if (!r.origin_removed)
      for (std::size_t j = 0; j < m; ++j) {
        if (r.edge_on[j] >= 0) continue;
        bool on = false;
        for (int k = 0; k < ck::kNumClipPlanes; ++k)
          on |= ck::plane_side<K>(out.vertices[j], k) == 0 &&
                ck::plane_side<K>(out.vertices[(j + 1) % m], k) == 0;
        if (!on) RC_FAIL("output edge " + std::to_string(j) + " on no plane: " + show(out));
      }
  }
  // Attributes.
  std::vector<double> lo(na, HUGE_VAL), hi(na, -HUGE_VAL);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t c = 0; c < na; ++c) {
      lo[c] = std::min(lo[c], in.attributes_of(i)[c]);
      hi[c] = std::max(hi[c], in.attributes_of(i)[c]);
    }
  for (std::size_t j = 0; j < m; ++j) {
    const auto s = r.source[j];
    const double* got = out.attributes_of(j);
    if (s.kind == HVertexKind::input) {
      RC_ASSERT(out.vertices[j] == in.vertices[std::size_t(s.index)]);
      for (std::size_t c = 0; c < na; ++c)
        RC_ASSERT(got[c] == in.attributes_of(std::size_t(s.index))[c]);
    } else if (s.kind == HVertexKind::edge) {
      const std::size_t e = std::size_t(s.index), f = (e + 1) % n;
      const EH P = ex<K>(in.vertices[e]), Q = ex<K>(in.vertices[f]);
      const Rational dp = dist(P, s.plane), dq = dist(Q, s.plane);
      RC_ASSERT(sgn(dp) * sgn(dq) < 0);
      const Rational t = dp / (dp - dq);
      for (std::size_t c = 0; c < na; ++c) {
        const double a = in.attributes_of(e)[c], b = in.attributes_of(f)[c];
        check_attribute<K>(got[c], lerp(a, b, t), a, b, "edge vertex attribute");
      }
    } else {
      for (std::size_t c = 0; c < na; ++c) RC_ASSERT(got[c] >= lo[c] && got[c] <= hi[c]);
    }
  }
}

// ---- 2. triangles against an independent exact construction ----

// Solves X = A + u (B - A) + v (C - A) for (u, v) when X is on the triangle's
// plane; false otherwise.
bool barycentric(const EH& A, const EH& B, const EH& C, const EH& X, Rational& u, Rational& v) {
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      const Rational b0 = B[i] - A[i], c0 = C[i] - A[i], b1 = B[j] - A[j], c1 = C[j] - A[j];
      const Rational det = b0 * c1 - c0 * b1;
      if (sgn(det) == 0) continue;
      const Rational x0 = X[i] - A[i], x1 = X[j] - A[j];
      u = (x0 * c1 - c0 * x1) / det;
      v = (b0 * x1 - x0 * b1) / det;
      for (int k = 0; k < 4; ++k)
        if (X[k] != A[k] + u * (B[k] - A[k]) + v * (C[k] - A[k])) return false;
      return true;
    }
  return false;
}

// For a non-degenerate triangle, the extreme points of triangle ∩ volume are
// (a) the endpoints of its edges' clipped portions (segment oracle) and
// (b) the points of the triangle's plane on two clip planes (a 2x2 system)
// that lie in the triangle and the volume. The exact kernel's output, as a
// set, is exactly that set minus the origin; every output vertex's attributes
// are the barycentric interpolation of the input's, correctly rounded.
void triangle_is_the_exact_intersection() {
  using K = ck::ExactKernel;
  auto in = *gen_hpolygon<K>();
  RC_PRE(in.vertices.size() >= 3u);
  in.vertices.resize(3);
  in.attributes.resize(3 * in.attribute_count);
  const EH A = in.vertices[0], B = in.vertices[1], C = in.vertices[2];
  Rational u, v;
  if (!barycentric(A, B, C, A, u, v)) return;  // collinear: not a triangle
  const auto r = ck::clip_polygon_homogeneous_unchecked<K>(in);
  std::set<std::vector<Rational>> want, got;
  auto key = [](const EH& h) { return std::vector<Rational>{h.x, h.y, h.z, h.w}; };
  for (int e = 0; e < 3; ++e) {
    const auto s = ck::oracle::clip_segment_homogeneous(
        {in.vertices[std::size_t(e)], in.vertices[std::size_t((e + 1) % 3)]});
    if (s.empty) continue;
    want.insert(key(s.a));
    want.insert(key(s.b));
  }
  for (int j = 0; j < ck::kNumClipPlanes; ++j)
    for (int k = j + 1; k < ck::kNumClipPlanes; ++k) {
      const Rational aj = dist(A, j), ak = dist(A, k);
      const Rational bj = dist(B, j) - aj, cj = dist(C, j) - aj;
      const Rational bk = dist(B, k) - ak, ck_ = dist(C, k) - ak;
      const Rational det = bj * ck_ - cj * bk;
      if (sgn(det) == 0) continue;
      const Rational uu = (-aj * ck_ + cj * ak) / det, vv = (-bj * ak + aj * bk) / det;
      if (sgn(uu) < 0 || sgn(vv) < 0 || uu + vv > 1) continue;
      EH X;
      for (int c = 0; c < 4; ++c) X[c] = A[c] + uu * (B[c] - A[c]) + vv * (C[c] - A[c]);
      if (in_volume(X)) want.insert(key(X));
    }
  want.erase(key(EH{}));
  for (std::size_t i = 0; i < r.polygon.vertices.size(); ++i) {
    const EH& X = r.polygon.vertices[i];
    got.insert(key(X));
    RC_ASSERT(barycentric(A, B, C, X, u, v));
    RC_ASSERT(sgn(u) >= 0 && sgn(v) >= 0 && u + v <= 1);
    for (std::size_t c = 0; c < in.attribute_count; ++c) {
      const Rational a0 = ck::rational_from_double(in.attributes_of(0)[c]);
      const Rational a1 = ck::rational_from_double(in.attributes_of(1)[c]);
      const Rational a2 = ck::rational_from_double(in.attributes_of(2)[c]);
      const Rational a = a0 + u * (a1 - a0) + v * (a2 - a0);
      RC_ASSERT(r.polygon.attributes_of(i)[c] == ck::round_to_double(a));
    }
  }
  if (got != want)
    RC_FAIL("vertex set differs from the exact intersection: " + show(in) + " -> " +
            show(r.polygon));
}

// ---- 3. kernels make the same decisions ----

// Grid input (fixed units, exact in every kernel): the input and edge
// vertices, their order, sources and edge labels are identical in the three
// kernels; fixed coordinates are the exact ones rounded to the grid, float
// ones within 4 ulp(M).
void kernels_decide_alike() {
  const auto pf = *gen_hpolygon<ck::FixedKernel>();
  ck::HPolygon<double> pd;
  ck::HPolygon<Rational> pe;
  pd.attribute_count = pe.attribute_count = pf.attribute_count;
  pd.attributes = pe.attributes = pf.attributes;
  for (const auto& h : pf.vertices) {
    pd.vertices.push_back({double(h.x), double(h.y), double(h.z), double(h.w)});
    pe.vertices.push_back({Rational(h.x), Rational(h.y), Rational(h.z), Rational(h.w)});
  }
  const auto re = ck::clip_polygon_homogeneous_unchecked<ck::ExactKernel>(pe);
  const auto rd = ck::clip_polygon_homogeneous_unchecked<ck::FloatKernel>(pd);
  const auto rx = ck::clip_polygon_homogeneous_unchecked<ck::FixedKernel>(pf);
  auto skeleton = [](const auto& r) {
    std::vector<std::pair<ck::HVertexSource, std::int32_t>> s;
    std::vector<std::size_t> at;
    for (std::size_t i = 0; i < r.source.size(); ++i)
      if (r.source[i].kind != HVertexKind::interior) {
        s.push_back({r.source[i], r.edge_on[i]});
        at.push_back(i);
      }
    return std::make_pair(s, at);
  };
  const auto se = skeleton(re), sd = skeleton(rd), sx = skeleton(rx);
  if (sd.first != se.first)
    RC_FAIL("float decisions differ: " + show(pd) + " float " + show(rd.polygon) + " exact " +
            show(re.polygon));
  const std::size_t n = pf.vertices.size();
  for (std::size_t i = 0; i < se.second.size(); ++i) {
    const auto& want = re.polygon.vertices[se.second[i]];
    const auto& got = rd.polygon.vertices[sd.second[i]];
    const auto s = se.first[i].first;
    const std::size_t e = std::size_t(s.index);
    const auto& P = pd.vertices[e];
    const auto& Q = pd.vertices[s.kind == HVertexKind::input ? e : (e + 1) % n];
    const double mag =
        ckt::max_magnitude<ck::FloatKernel>({P.x, P.y, P.z, P.w, Q.x, Q.y, Q.z, Q.w});
    for (int c = 0; c < 4; ++c)
      if (auto bad =
              ckt::coordinate_violation<ck::FloatKernel>(got[c], want[c], mag, nullptr, "float"))
        RC_FAIL(*bad + " in " + show(pd));
  }
  // Fixed: a vertex that rounds to the origin is removed (the w > 0 guard),
  // which only the fixed kernel does.
  if (rx.origin_removed)
    for (const auto& v : re.polygon.vertices) {
      bool zero = true;
      for (int c = 0; c < 4; ++c) zero &= ck::round_to_grid_mpz(v[c], 0) == 0;
      if (zero) return;
    }
  if (sx.first != se.first)
    RC_FAIL("fixed decisions differ: " + show(pf) + " fixed " + show(rx.polygon) + " exact " +
            show(re.polygon));
  for (std::size_t i = 0; i < se.second.size(); ++i) {
    const auto& want = re.polygon.vertices[se.second[i]];
    const auto& got = rx.polygon.vertices[sx.second[i]];
    for (int c = 0; c < 4; ++c) RC_ASSERT(mpz_class(got[c]) == ck::round_to_grid_mpz(want[c], 0));
  }
}

// ---- 4. meshes stay crack-free ----

struct Mesh {
  int vertices = 0;
  std::vector<std::array<int, 3>> triangles;
};

// A closed cube (12 triangles), a closed-rim fan, or a grid of quads split in
// two: the topology; coordinates are drawn per vertex.
Mesh gen_mesh_topology() {
  Mesh m;
  const int kind = *rc::gen::inRange(0, 3);
  if (kind == 0) {
    m.vertices = 8;  // corner i has bits (x, y, z)
    const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                             {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    for (const auto& f : faces) {
      m.triangles.push_back({f[0], f[1], f[2]});
      m.triangles.push_back({f[0], f[2], f[3]});
    }
  } else if (kind == 1) {
    const int k = *rc::gen::inRange(3, 7);
    m.vertices = k + 1;
    for (int i = 0; i < k; ++i) m.triangles.push_back({0, 1 + i, 1 + (i + 1) % k});
  } else {
    const int rows = *rc::gen::inRange(1, 4), cols = *rc::gen::inRange(1, 4);
    m.vertices = (rows + 1) * (cols + 1);
    auto id = [&](int r, int c) { return r * (cols + 1) + c; };
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        m.triangles.push_back({id(r, c), id(r, c + 1), id(r + 1, c + 1)});
        m.triangles.push_back({id(r, c), id(r + 1, c + 1), id(r + 1, c)});
      }
  }
  return m;
}

template <class T>
struct VertexData {
  ck::HPoint<T> p;
  std::vector<std::uint64_t> attr;  // bit patterns: bit-identical means equal
  friend bool operator==(const VertexData&, const VertexData&) = default;
  friend bool operator<(const VertexData& a, const VertexData& b) {
    if (ck::detail::hlex_less(a.p, b.p)) return true;
    if (ck::detail::hlex_less(b.p, a.p)) return false;
    return a.attr < b.attr;
  }
};

template <class T>
struct EdgeRecord {
  bool has_portion = false;
  VertexData<T> from, to;                // oriented from the lower mesh vertex id
  std::vector<VertexData<T>> crossings;  // edge vertices on it, sorted
  friend bool operator==(const EdgeRecord&, const EdgeRecord&) = default;
};

// Every triangle of a mesh clipped on its own, each listing its vertices in a
// random rotation and orientation: each shared mesh edge gets the same
// clipped portion (coordinates and attributes, bit for bit) and the same
// crossing vertices from every triangle that has it.
template <ck::Kernel K>
void meshes_are_crack_free() {
  using FT = typename K::FT;
  const Mesh mesh = gen_mesh_topology();
  const std::size_t na = std::size_t(*rc::gen::inRange(0, 3));
  std::vector<ck::HPoint<FT>> pos;
  std::vector<double> attr;
  for (int i = 0; i < mesh.vertices; ++i) {
    pos.push_back(*ckt::gen_hpoint<K>());
    for (std::size_t c = 0; c < na; ++c) attr.push_back(*gen_attribute());
  }
  std::map<std::pair<int, int>, EdgeRecord<FT>> seen;
  std::size_t shared = 0;
  for (auto tri : mesh.triangles) {
    if (*rc::gen::arbitrary<bool>()) std::swap(tri[1], tri[2]);
    std::rotate(tri.begin(), tri.begin() + *rc::gen::inRange(0, 3), tri.end());
    ck::HPolygon<FT> p;
    p.attribute_count = na;
    for (int id : tri) {
      p.vertices.push_back(pos[std::size_t(id)]);
      for (std::size_t c = 0; c < na; ++c) p.attributes.push_back(attr[std::size_t(id) * na + c]);
    }
    const auto r = ck::clip_polygon_homogeneous_unchecked<K>(p);
    const std::size_t m = r.polygon.vertices.size();
    auto data = [&](std::size_t j) {
      VertexData<FT> d{r.polygon.vertices[j], {}};
      for (std::size_t c = 0; c < na; ++c)
        d.attr.push_back(std::bit_cast<std::uint64_t>(r.polygon.attributes_of(j)[c]));
      return d;
    };
    for (int e = 0; e < 3; ++e) {
      const int a = tri[std::size_t(e)], b = tri[std::size_t((e + 1) % 3)];
      EdgeRecord<FT> rec;
      for (std::size_t j = 0; j < m; ++j) {
        if (r.edge_on[j] == e) {
          rec.has_portion = true;
          rec.from = data(j);
          rec.to = data((j + 1) % m);
          if (a > b) std::swap(rec.from, rec.to);
        }
        if (r.source[j].kind == HVertexKind::edge && r.source[j].index == e)
          rec.crossings.push_back(data(j));
      }
      std::sort(rec.crossings.begin(), rec.crossings.end());
      const auto key = std::minmax(a, b);
      const auto it = seen.find(key);
      if (it == seen.end()) {
        seen.emplace(key, rec);
      } else {
        ++shared;
        if (!(it->second == rec))
          RC_FAIL("mesh edge " + std::to_string(key.first) + "-" + std::to_string(key.second) +
                  " clipped differently from its two triangles; last one " + show(p) + " -> " +
                  show(r.polygon));
      }
    }
  }
  RC_ASSERT(shared > 0u);
}

// ---- 5. direction independence and idempotence ----

template <class T>
bool same_cycle_reversed(const ck::HPolygon<T>& a, const ck::HPolygon<T>& b) {
  const std::size_t m = a.vertices.size(), na = a.attribute_count;
  if (b.vertices.size() != m) return false;
  if (m == 0) return true;
  for (std::size_t rot = 0; rot < m; ++rot) {
    bool ok = true;
    for (std::size_t i = 0; i < m && ok; ++i) {
      const std::size_t j = (rot + m - i) % m;  // b read backwards from rot
      ok = a.vertices[i] == b.vertices[j] &&
           std::equal(a.attributes_of(i), a.attributes_of(i) + na, b.attributes_of(j),
                      [](double x, double y) {
                        return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
                      });
    }
    if (ok) return true;
  }
  return false;
}

// The same polygon listed backwards from another start vertex clips to the
// same ring backwards, bit for bit.
template <ck::Kernel K>
void reversed_input_gives_reversed_ring() {
  const auto in = *gen_hpolygon<K>();
  const std::size_t n = in.vertices.size(), na = in.attribute_count;
  RC_PRE(n > 0u);
  const std::size_t start = std::size_t(*rc::gen::inRange<std::size_t>(0, n));
  ck::HPolygon<typename K::FT> rev;
  rev.attribute_count = na;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (start + n - i) % n;
    rev.vertices.push_back(in.vertices[j]);
    rev.attributes.insert(rev.attributes.end(), in.attributes_of(j), in.attributes_of(j) + na);
  }
  const auto a = ck::clip_polygon_homogeneous_unchecked<K>(in);
  const auto b = ck::clip_polygon_homogeneous_unchecked<K>(rev);
  if (!same_cycle_reversed(a.polygon, b.polygon))
    RC_FAIL("forward " + show(a.polygon) + " backward " + show(b.polygon));
}

// The result lies in the closed volume, so clipping it again changes nothing.
template <ck::Kernel K>
void clipping_is_idempotent() {
  const auto in = *gen_hpolygon<K>();
  const auto once = ck::clip_polygon_homogeneous_unchecked<K>(in);
  const auto twice = ck::clip_polygon_homogeneous<K>(once.polygon);  // valid input
  RC_ASSERT(twice.polygon == once.polygon);
  RC_ASSERT(!twice.origin_removed);
}

}  // namespace

#define CLIPKIT_KERNEL_PROPS(NAME)                   \
  RC_GTEST_PROP(PolygonHomogeneousFloat, NAME, ()) { \
    NAME<ck::FloatKernel>();                         \
  }                                                  \
  RC_GTEST_PROP(PolygonHomogeneousFixed, NAME, ()) { \
    NAME<ck::FixedKernel>();                         \
  }                                                  \
  RC_GTEST_PROP(PolygonHomogeneousExact, NAME, ()) { \
    NAME<ck::ExactKernel>();                         \
  }

CLIPKIT_KERNEL_PROPS(edges_match_oracle)
CLIPKIT_KERNEL_PROPS(meshes_are_crack_free)
CLIPKIT_KERNEL_PROPS(reversed_input_gives_reversed_ring)
CLIPKIT_KERNEL_PROPS(clipping_is_idempotent)

RC_GTEST_PROP(PolygonHomogeneousExact, triangle_is_the_exact_intersection, ()) {
  triangle_is_the_exact_intersection();
}

RC_GTEST_PROP(PolygonHomogeneous, kernels_decide_alike, ()) {
  kernels_decide_alike();
}
