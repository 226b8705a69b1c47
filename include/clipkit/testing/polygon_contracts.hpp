// Contract checkers for polygon clipping against a convex window
// (clip/polygon_clip.hpp) with respect to the exact oracles
// (oracle/polygon_oracle.hpp). Public, so users can hold their own polygon
// clippers to the same contracts. check_polygon_clip returns std::nullopt when
// the contract holds, or a message saying which part broke.
//
// The input is a multipolygon (each member clipped on its own); W the closed
// window; M the largest magnitude among the input's and the window's
// coordinates; delta the kernel's rounding bound per coordinate: 0 (exact),
// 1/2 grid unit (fixed), 4 ulp(M) (float). "The oracle" below is, for every
// member, CGAL's regularized intersection member ∩ W, canonicalized
// (oracle::intersect_convex): it applies when every member is a valid
// polygon (oracle::is_valid_polygon).
//
// Split mode, valid members:
//   exact  result == oracle, vertex for vertex;
//   fixed  result == canonical_order(oracle with each vertex rounded to the
//          nearest grid unit, ties to even);
//   float  the same number of polygons, holes per polygon and vertices per
//          ring as the oracle, each vertex within delta = 4 ulp(M) of the
//          matching oracle vertex (per coordinate). Matching: first the
//          canonical order of the oracle rounded to doubles; where rounding
//          reorders nearly equal vertices, a search over ring rotations and
//          hole and polygon permutations.
//   Pieces that touch at a point (a hole touching the outer ring, two pieces
//   sharing a vertex) have more than one exact representation. When the
//   result differs from the oracle only in that way (exact kernel: canonical
//   vertices, the same region by the even-odd oracle, and the same directed
//   boundary edges after splitting every edge at every vertex on it; rounded
//   kernels: the rounding of such an exact result, found by mapping every
//   result vertex back to an oracle vertex that rounds to it) it is accepted.
//   For the rounded kernels that representation is pinned: when the result
//   is not the oracle's rounding, clipkit's exact result on the same input
//   must match the oracle as above, and the rounded result must be that
//   exact result rounded (fixed: exactly; float: within delta), since all
//   three kernels take the same decisions.
// Split mode, several members whose own results together are not a valid
//   set (they overlap or touch inside the window): clip merges them. Each
//   member's result meets its own contract (as a one-member input), and the
//   result meets the Boolean contract (check_boolean_polygons) of the union
//   of those results under the non-zero rule: exact = oracle::reference_boolean
//   vertex for vertex; rounded = valid, canonical, on the snap grid, every
//   vertex within g/2 of a vertex or crossing of the members' pieces, area
//   within the snapping bound. (The checks below then do not apply.)
// Split mode, exact kernel, any members: the result is in canonical form
// (result == canonicalize(result)).
// Split mode, any members (also the fallback for invalid ones):
//   exact  sum over result pieces of even_odd_area(piece rings) ==
//          sum over members of even_odd_area_in_window(member rings, W); and
//          for a single member the regions are equal: the even-odd area of
//          the result rings together with the member's rings, inside W, is 0;
//   fixed, float  the areas agree within the sweep bound E below.
// Raw mode, any members (the winding identity): with c = +1 for outer rings
// and -1 for holes,
//   sum over result rings c * signed_area(ring)
//     == sum over input rings c * integral over W of winding(ring)
// (oracle::winding_integral_in_window; Sutherland-Hodgman preserves the
// winding number inside each half-plane, so this holds for any ring). For
// valid members this is the documented identity: area<K>(result) (outer rings
// positive, holes negative) == the exact area of the oracle's pieces; raw
// rings keep the input ring's orientation (checked ring by ring when the
// result has one polygon per input member and one ring per input ring).
//
// Bounds for the rounded kernels (both sound, derived in docs/ROBUSTNESS.md):
//   signed area: if each of the n vertices q_i of a ring is within delta
//     (per coordinate) of the exact vertex p_i, then
//       |A(q) - A(p)| <= (delta / 2) sum_i |q_{i+1} - q_{i-1}|_1 + n delta^2
//     (2A(p) - 2A(q) = sum_i e_i x (q_{i-1} - q_{i+1}) + sum_i e_i x e_{i+1},
//     e_i = q_i - p_i, |e x v| <= delta |v|_1);
//   even-odd area E: moving every vertex by at most delta changes the
//     even-odd region only inside the regions the edges sweep, each within
//     the Minkowski sum of the exact edge and a square of half-side delta:
//       |EO(q) - EO(p)| <= sum_edges (2 delta |q_{i+1} - q_i|_1 + 12 delta^2).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "clipkit/clip/polygon_clip.hpp"
#include "clipkit/clip/simple_rings.hpp"
#include "clipkit/oracle/polygon_oracle.hpp"
#include "clipkit/testing/boolean_cases.hpp"
#include "clipkit/testing/contracts.hpp"

namespace clipkit {

namespace testing::detail {
inline std::string coord_text(double v) {
  return format_double(v);
}
inline std::string coord_text(std::int32_t v) {
  return std::to_string(v);
}
inline std::string coord_text(const Rational& v) {
  return to_string(v);
}
template <class T>
void write_ring(std::ostream& os, const Ring<T>& r) {
  os << "(";
  for (std::size_t i = 0; i < r.size(); ++i)
    os << (i ? ", " : "") << coord_text(r[i].x) << " " << coord_text(r[i].y);
  os << ")";
}
template <class T>
void write_polygon_body(std::ostream& os, const Polygon<T>& p) {
  if (p.num_rings() == 0) {
    os << "EMPTY";
    return;
  }
  os << "(";
  for (std::size_t i = 0; i < p.num_rings(); ++i) {
    if (i) os << ", ";
    write_ring(os, p.ring(i));
  }
  os << ")";
}
}  // namespace testing::detail

// WKT-like text with exact coordinates (open rings: the closing vertex is not
// repeated; exact rationals as p/q).
template <class T>
std::ostream& operator<<(std::ostream& os, const Polygon<T>& p) {
  os << "POLYGON ";
  testing::detail::write_polygon_body(os, p);
  return os;
}
template <class T>
std::ostream& operator<<(std::ostream& os, const MultiPolygon<T>& mp) {
  os << "MULTIPOLYGON ";
  if (mp.empty()) return os << "EMPTY";
  os << "(";
  for (std::size_t i = 0; i < mp.size(); ++i) {
    if (i) os << ", ";
    testing::detail::write_polygon_body(os, mp[i]);
  }
  return os << ")";
}
inline std::ostream& operator<<(std::ostream& os, PolygonClipMode m) {
  return os << to_string(m);
}

namespace testing {

template <class T>
std::string text_of(const T& v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// ---- kernel values as exact rationals (fixed: grid units) ----

template <Kernel K>
Ring<Rational> exact_ring(const Ring<typename K::FT>& r) {
  Ring<Rational> out;
  out.reserve(r.size());
  for (const auto& p : r) out.push_back(exact_of<K>(p));
  return out;
}
template <Kernel K>
Polygon<Rational> exact_polygon(const Polygon<typename K::FT>& p) {
  if (p.num_rings() == 0) return {};
  std::vector<Ring<Rational>> holes;
  for (const auto& h : p.holes()) holes.push_back(exact_ring<K>(h));
  return Polygon<Rational>(exact_ring<K>(p.outer()), std::move(holes));
}
template <Kernel K>
MultiPolygon<Rational> exact_multipolygon(const MultiPolygon<typename K::FT>& mp) {
  MultiPolygon<Rational> out;
  for (const auto& p : mp) out.push_back(exact_polygon<K>(p));
  return out;
}

// An exact coordinate rounded as kernel K rounds a constructed coordinate
// (fixed: nearest grid unit, ties to even; float: nearest double).
template <Kernel K>
typename K::FT round_exact(const Rational& v) {
  return K::nearest(v);
}
// Every vertex rounded, then canonical order (no vertex removed).
template <Kernel K>
MultiPolygon<typename K::FT> round_vertices(const MultiPolygon<Rational>& mp) {
  using FT = typename K::FT;
  MultiPolygon<FT> out;
  auto ring = [](const Ring<Rational>& r) {
    Ring<FT> o;
    o.reserve(r.size());
    for (const auto& p : r) o.push_back({round_exact<K>(p.x), round_exact<K>(p.y)});
    return o;
  };
  for (const auto& p : mp) {
    std::vector<Ring<FT>> holes;
    for (const auto& h : p.holes()) holes.push_back(ring(h));
    out.emplace_back(ring(p.outer()), std::move(holes));
  }
  return canonical_order<K>(std::move(out));
}

// The per-coordinate rounding bound delta of kernel K for magnitude M.
template <Kernel K>
Rational rounding_bound(double m) {
  return K::construction_bound(m);
}

// Bound on |signed area(rounded ring) - signed area(exact ring)| (see top).
inline Rational area_rounding_bound(const Ring<Rational>& q, const Rational& delta) {
  if (delta == 0 || q.size() < 3) return Rational(0);
  const std::size_t n = q.size();
  Rational sum(0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = q[(i + n - 1) % n];
    const auto& b = q[(i + 1) % n];
    sum += abs(Rational(b.x - a.x)) + abs(Rational(b.y - a.y));
  }
  return delta / 2 * sum + Rational(static_cast<long>(n)) * delta * delta;
}
// Bound on the change of the even-odd area of rings whose vertices moved by
// at most delta (see top).
inline Rational even_odd_rounding_bound(const std::vector<Ring<Rational>>& rings,
                                        const Rational& delta) {
  if (delta == 0) return Rational(0);
  Rational sum(0);
  for (const auto& q : rings) {
    const std::size_t n = q.size();
    for (std::size_t i = 0; i < n && n >= 2; ++i) {
      const auto& a = q[i];
      const auto& b = q[(i + 1) % n];
      sum += 2 * delta * (abs(Rational(b.x - a.x)) + abs(Rational(b.y - a.y))) + 12 * delta * delta;
    }
  }
  return sum;
}

namespace detail {

template <Kernel K>
bool coordinate_close(const typename K::FT& got, const Rational& want, const Rational& delta) {
  return abs(Rational(K::exact_value(got) - want)) <= delta;
}

// Ring `got` equals ring `want` rotated by `shift`, vertex by vertex within delta.
template <Kernel K>
bool ring_close(const Ring<typename K::FT>& got, const Ring<Rational>& want, std::size_t shift,
                const Rational& delta) {
  if (got.size() != want.size()) return false;
  const std::size_t n = got.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& w = want[(i + shift) % n];
    if (!coordinate_close<K>(got[i].x, w.x, delta) || !coordinate_close<K>(got[i].y, w.y, delta))
      return false;
  }
  return true;
}
template <Kernel K>
bool ring_close_any_rotation(const Ring<typename K::FT>& got, const Ring<Rational>& want,
                             const Rational& delta) {
  if (got.size() != want.size()) return false;
  for (std::size_t s = 0; s < std::max<std::size_t>(want.size(), 1); ++s)
    if (ring_close<K>(got, want, s, delta)) return true;
  return false;
}

// Backtracking matching of got[i..] to unused elements of want.
template <class G, class W, class Match>
bool match_all(const std::vector<G>& got, const std::vector<W>& want, std::vector<bool>& used,
               std::size_t i, const Match& match) {
  if (i == got.size()) return true;
  for (std::size_t j = 0; j < want.size(); ++j) {
    if (used[j] || !match(got[i], want[j])) continue;
    used[j] = true;
    if (match_all(got, want, used, i + 1, match)) return true;
    used[j] = false;
  }
  return false;
}

template <Kernel K>
bool polygon_close(const Polygon<typename K::FT>& got, const Polygon<Rational>& want,
                   const Rational& delta) {
  if (got.holes().size() != want.holes().size()) return false;
  if (!ring_close_any_rotation<K>(got.outer(), want.outer(), delta)) return false;
  std::vector<bool> used(want.holes().size(), false);
  return match_all(got.holes(), want.holes(), used, 0,
                   [&](const Ring<typename K::FT>& g, const Ring<Rational>& w) {
                     return ring_close_any_rotation<K>(g, w, delta);
                   });
}

// The float comparison: canonical order first, then a permutation search.
template <Kernel K>
std::optional<std::string> multipolygon_close(const MultiPolygon<typename K::FT>& got,
                                              const MultiPolygon<Rational>& want,
                                              const Rational& delta) {
  std::ostringstream os;
  if (got.size() != want.size()) {
    os << "got " << got.size() << " polygon(s), oracle " << want.size();
    return os.str();
  }
  // Structure: the multisets of (hole count, ring sizes) must agree.
  auto shape = [](const auto& mp) {
    std::vector<std::vector<std::size_t>> s;
    for (const auto& p : mp) {
      std::vector<std::size_t> rs;
      for (const auto& h : p.holes()) rs.push_back(h.size());
      std::sort(rs.begin(), rs.end());
      rs.insert(rs.begin(), p.outer().size());
      rs.insert(rs.begin(), p.holes().size());
      s.push_back(std::move(rs));
    }
    std::sort(s.begin(), s.end());
    return s;
  };
  if (shape(got) != shape(want)) return std::string("ring counts or ring sizes differ");
  const MultiPolygon<typename K::FT> rounded = round_vertices<K>(want);
  // Fast path: equal to the oracle rounded to nearest (within delta by itself)
  // in canonical order.
  if (got == round_vertices<K>(want)) return std::nullopt;
  std::vector<bool> used(want.size(), false);
  if (match_all(got, want, used, 0,
                [&](const Polygon<typename K::FT>& g, const Polygon<Rational>& w) {
                  return polygon_close<K>(g, w, delta);
                }))
    return std::nullopt;
  os << "no matching of the result's vertices to the oracle's within " << to_string(delta);
  return os.str();
}

// The boundary as atomic directed edges: every edge of every ring split at
// every vertex of `vertices` lying inside it, sorted. Two representations of
// the same pieces that differ only in how they touch at points (a hole
// touching the outer ring, one weakly simple ring or two rings sharing a
// vertex, a hole touching the outer ring twice) have the same atomic edges.
inline std::vector<std::pair<Point2<Rational>, Point2<Rational>>> atomic_edges(
    const MultiPolygon<Rational>& mp, const std::vector<Point2<Rational>>& vertices) {
  using P = Point2<Rational>;
  std::vector<std::pair<P, P>> out;
  for (const auto& r : oracle::rings_of(mp))
    for (std::size_t i = 0; i < r.size(); ++i) {
      const P& a = r[i];
      const P& b = r[(i + 1) % r.size()];
      if (a == b) continue;
      std::vector<P> chain{a};
      for (const P& v : vertices)
        if (orient<ExactKernel>(a, b, v) == 0 && dot_sign<ExactKernel>(a, v, a, b) > 0 &&
            dot_sign<ExactKernel>(b, v, b, a) > 0)
          chain.push_back(v);
      std::sort(chain.begin() + 1, chain.end(), [&](const P& u, const P& v) {
        return dot_sign<ExactKernel>(u, v, a, b) > 0;  // u before v along a -> b
      });
      chain.erase(std::unique(chain.begin(), chain.end()), chain.end());
      chain.push_back(b);
      for (std::size_t k = 0; k + 1 < chain.size(); ++k) out.emplace_back(chain[k], chain[k + 1]);
    }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) {
    if (x.first != y.first) return ::clipkit::detail::lex_less(x.first, y.first);
    return ::clipkit::detail::lex_less(x.second, y.second);
  });
  return out;
}

// Canonical vertices (core/polygon.hpp): no repeated consecutive vertex, no
// vertex collinear with its neighbours, outer rings counter-clockwise, holes
// clockwise.
inline bool vertex_canonical(const MultiPolygon<Rational>& mp) {
  for (const auto& p : mp)
    for (std::size_t i = 0; i < p.num_rings(); ++i) {
      Ring<Rational> r = p.ring(i);
      ::clipkit::detail::remove_degenerate_vertices<ExactKernel>(r);
      if (r != p.ring(i)) return false;
      if (ring_area_sign<ExactKernel>(r) != (i == 0 ? 1 : -1)) return false;
    }
  return true;
}

// Same region (even-odd) and the same atomic boundary edges: the
// pinch-equivalence above.
inline bool pinch_equivalent(const MultiPolygon<Rational>& a, const MultiPolygon<Rational>& b) {
  std::vector<Ring<Rational>> both = oracle::rings_of(a);
  for (auto& r : oracle::rings_of(b)) both.push_back(std::move(r));
  std::vector<Point2<Rational>> vertices;
  for (const auto& r : both) vertices.insert(vertices.end(), r.begin(), r.end());
  if (atomic_edges(a, vertices) != atomic_edges(b, vertices)) return false;
  return oracle::even_odd_area(both) == 0;
}

}  // namespace detail

// The even-odd regions of a and b are equal (their symmetric difference has
// zero area). The contract between two exact results of invalid input, whose
// pieces keep the region but not necessarily the representation at points
// where the input touches itself.
inline bool same_even_odd_region(const MultiPolygon<Rational>& a, const MultiPolygon<Rational>& b) {
  std::vector<Ring<Rational>> both = oracle::rings_of(a);
  for (auto& r : oracle::rings_of(b)) both.push_back(std::move(r));
  return oracle::even_odd_area(both) == 0;
}

// The oracle answers for one (input, window) pair, computed once and shared
// by checks of several results (modes, options).
template <Kernel K>
class PolygonClipOracle {
 public:
  using FT = typename K::FT;

  PolygonClipOracle(const MultiPolygon<FT>& input, std::vector<Point2<Rational>> window_ring,
                    double m)
      : input_(exact_multipolygon<K>(input)),
        window_(std::move(window_ring)),
        m_(m),
        delta_(rounding_bound<K>(m)) {
    valid_ = true;
    for (const auto& p : input_) valid_ = valid_ && oracle::is_valid_polygon(p);
  }

  // Which members went through the Boolean machinery (clip/polygon_clip.hpp,
  // "Input"): set by make_polygon_oracle, which has the kernel's window.
  void set_noded(bool v) { noded_ = v; }

  // Some member went through the Boolean machinery.
  bool noded() const { return noded_; }

  // Several members whose pieces together are not a valid set: clip merges
  // them by the union (clip/polygon_clip.hpp, "Members"). `pieces`: every
  // member's own result, in canonical order; `failure`: the first member
  // whose own result breaks its contract. Set by make_polygon_oracle.
  void set_merged(MultiPolygon<FT> pieces, std::optional<std::string> failure) {
    merged_ = true;
    member_pieces_ = std::move(pieces);
    member_failure_ = std::move(failure);
  }
  bool merged() const { return merged_; }

  bool valid() const { return valid_; }
  double magnitude() const { return m_; }
  const MultiPolygon<Rational>& exact_input() const { return input_; }
  const std::vector<Point2<Rational>>& window_ring() const { return window_; }

  // clipkit's exact kernel on the same (converted) input and window.
  MultiPolygon<Rational> exact_result() const {
    return clip<Rational, ExactKernel>(input_, ConvexWindow<ExactKernel>::make(window_));
  }

  // The oracle's pieces (valid input only).
  const MultiPolygon<Rational>& pieces() const {
    if (!pieces_) pieces_ = oracle::intersect_convex(input_, window_);
    return *pieces_;
  }

  std::optional<std::string> check(const MultiPolygon<FT>& result, PolygonClipMode mode) const {
    auto v = mode == PolygonClipMode::split ? check_split(result) : check_raw(result);
    if (!v) return v;
    std::ostringstream os;
    os << to_string(mode) << " mode: " << *v << "\n  input:  " << input_
       << "\n  result: " << result;
    if (valid_ && !noded_ && mode == PolygonClipMode::split) os << "\n  oracle: " << pieces();
    return os.str();
  }

 private:
  std::optional<std::string> check_split(const MultiPolygon<FT>& result) const {
    if constexpr (K::kExactConstructions) {
      if (canonicalize<K>(result) != result)
        return "result is not in canonical form; canonical: " + text_of(canonicalize<K>(result));
    }
    if (merged_) {
      // Each member to its own contract, and the result the Boolean union
      // (non-zero rule) of the members' pieces, to the Boolean contract.
      if (member_failure_) return "a member's own pieces: " + *member_failure_;
      // In the union's own coordinates (detail::scale_for_union: float
      // pieces scaled by a power of two into the Boolean domain).
      MultiPolygon<FT> scaled = member_pieces_;
      MultiPolygon<FT> scaled_result = result;
      if (const int e = clipkit::detail::scale_for_union<K>(scaled); e != 0) {
        // The same exact power-of-two scaling of the result (exact in the
        // kernel: scale_for_union chose e so).
        const Rational f = e > 0 ? Rational(mpz_class(1) << e) : Rational(1, mpz_class(1) << -e);
        for (auto& p : scaled_result) {
          std::vector<Ring<FT>> rings;
          for (std::size_t r = 0; r < p.num_rings(); ++r) {
            Ring<FT> q;
            for (const auto& v : p.ring(r))
              q.push_back(
                  {K::nearest(K::exact_value(v.x) * f), K::nearest(K::exact_value(v.y) * f)});
            rings.push_back(std::move(q));
          }
          Ring<FT> outer = std::move(rings.front());
          rings.erase(rings.begin());
          p = Polygon<FT>(std::move(outer), std::move(rings));
        }
      }
      BooleanCase bc;
      bc.a = oracle::rings_of(exact_multipolygon<K>(scaled));
      bc.op = BooleanOp::union_;
      bc.fa = bc.fb = FillRule::nonzero;
      bc.kind = "clip";
      const MultiPolygon<Rational> ref = oracle::reference_boolean(bc.op, bc.a, bc.b, bc.fa, bc.fb);
      if (auto bad = check_boolean_polygons<K>(bc, scaled_result, false, ref, "union"))
        return "members meet inside the window, union of their pieces: " + *bad;
      return std::nullopt;
    }
    if (noded_ && input_.size() == 1) {
      // The Boolean contract: intersection of the member's even-odd region
      // with the window (boolean_cases.hpp).
      BooleanCase bc;
      bc.a = oracle::rings_of(input_);
      bc.b = {window_};
      bc.kind = "clip";
      const MultiPolygon<Rational> ref = oracle::reference_boolean(bc.op, bc.a, bc.b, bc.fa, bc.fb);
      if (auto bad = check_boolean_polygons<K>(bc, result, false, ref, "boolean"))
        return "rings meet near the window, Boolean contract: " + *bad;
      return std::nullopt;
    }
    if (valid_ && !noded_) {
      const auto& want = pieces();
      if constexpr (K::kExactConstructions) {
        if (result == want) return std::nullopt;
        if (!detail::vertex_canonical(result) || canonical_order<K>(result) != result)
          return std::string("result differs from the oracle and is not in canonical form");
        if (detail::pinch_equivalent(result, want)) return std::nullopt;
        return std::string("result differs from the oracle");
      } else {
        if constexpr (K::kNearestConstructions) {
          if (result == round_vertices<K>(want)) return std::nullopt;
        } else {
          if (!detail::multipolygon_close<K>(result, want, delta_)) return std::nullopt;
        }
        // The rounded kernels make the exact kernel's decisions: their result
        // is the exact result (checked against the oracle here, up to how
        // pieces touching at a point are written) with each vertex rounded.
        // Comparing with it pins the pinch representation the oracle leaves
        // open.
        const MultiPolygon<Rational> exact = exact_result();
        if (exact != want &&
            !(detail::vertex_canonical(exact) && canonical_order<ExactKernel>(exact) == exact &&
              detail::pinch_equivalent(exact, want)))
          return std::string("the exact kernel's result differs from the oracle");
        if constexpr (K::kNearestConstructions) {
          if (result == round_vertices<K>(exact)) return std::nullopt;
          return std::string(
              "result differs from the exact result with each vertex rounded to "
              "the grid");
        } else {
          auto bad = detail::multipolygon_close<K>(result, exact, delta_);
          if (bad) return "against the exact result: " + *bad;
          return std::nullopt;
        }
      }
    }
    // Any input: the even-odd region of all result rings together is the
    // even-odd region of all input rings inside the window (pieces of a
    // self-intersecting ring may overlap; pieces of different members are
    // added by parity, as their members are). Area and symmetric difference,
    // both within the sweep bound E (exact: equal, and empty).
    const MultiPolygon<Rational> exact_result = exact_multipolygon<K>(result);
    const std::vector<Ring<Rational>> result_rings = oracle::rings_of(exact_result);
    const Rational want = oracle::even_odd_area_in_window(oracle::rings_of(input_), window_);
    const Rational got = oracle::even_odd_area(result_rings);
    Rational bound = even_odd_rounding_bound(result_rings, delta_);
    if (noded_ && !K::kExactConstructions) bound += snapping_bound();
    std::ostringstream os;
    if (abs(Rational(got - want)) > bound) {
      os << "even-odd area of the result rings " << to_string(got) << ", of input ∩ window "
         << to_string(want) << " (bound " << to_string(bound) << ")";
      return os.str();
    }
    std::vector<Ring<Rational>> both = result_rings;
    for (auto& r : oracle::rings_of(input_)) both.push_back(std::move(r));
    const Rational x = oracle::even_odd_area_in_window(both, window_);
    if (x > bound) {
      os << "the result and input ∩ window differ by a region of area " << to_string(x)
         << " (bound " << to_string(bound) << ")";
      return os.str();
    }
    return std::nullopt;
  }

  std::optional<std::string> check_raw(const MultiPolygon<FT>& result) const {
    const MultiPolygon<Rational> exact_result = exact_multipolygon<K>(result);
    // Winding identity: outer rings counted +1, holes -1 (holes reversed).
    if (!winding_) {
      std::vector<Ring<Rational>> signed_rings;
      for (const auto& p : input_) {
        if (p.num_rings() == 0) continue;
        signed_rings.push_back(p.outer());
        for (auto h : p.holes()) {
          std::reverse(h.begin(), h.end());
          signed_rings.push_back(std::move(h));
        }
      }
      winding_ = oracle::winding_integral_in_window(signed_rings, window_);
    }
    Rational got(0), bound(0);
    for (const auto& p : exact_result)
      for (std::size_t i = 0; i < p.num_rings(); ++i) {
        const Rational a = twice_signed_area<ExactKernel>(p.ring(i)) / 2;
        got += i == 0 ? a : Rational(-a);
        bound += area_rounding_bound(p.ring(i), delta_);
      }
    std::ostringstream os;
    if (abs(Rational(got - *winding_)) > bound) {
      os << "sum of signed ring areas (holes negated) " << to_string(got)
         << ", winding integral over the window " << to_string(*winding_) << " (bound "
         << to_string(bound) << ")";
      return os.str();
    }
    if (!valid_) return std::nullopt;
    // Valid input: the documented identity against the BSO oracle.
    const Rational want = area<ExactKernel>(pieces());
    const Rational have = area<ExactKernel>(exact_result);
    if (abs(Rational(have - want)) > bound) {
      os << "area of the raw rings (holes negative) " << to_string(have) << ", oracle area "
         << to_string(want) << " (bound " << to_string(bound) << ")";
      return os.str();
    }
    // Orientation: each raw ring keeps its input ring's orientation (exact
    // kernel; a rounded ring of tiny area may flip).
    if constexpr (K::kExactConstructions) {
      if (exact_result.size() == input_.size()) {
        for (std::size_t j = 0; j < input_.size(); ++j) {
          if (exact_result[j].num_rings() != input_[j].num_rings()) continue;
          for (std::size_t i = 0; i < input_[j].num_rings(); ++i) {
            const int s = ring_area_sign<ExactKernel>(exact_result[j].ring(i));
            if (s != 0 && s != ring_area_sign<ExactKernel>(input_[j].ring(i))) {
              os << "raw ring " << i << " of polygon " << j << " has the opposite orientation";
              return os.str();
            }
          }
        }
      }
    }
    return std::nullopt;
  }

  // Snap rounding's area bound (boolean.hpp) over the input's and the
  // window's edges, on the Boolean operation's grid.
  Rational snapping_bound() const {
    const double g = snap_grid_unit<K>(m_);
    const double b =
        snapping_area_bound(oracle::rings_of(input_), g) + snapping_area_bound({window_}, g);
    return Rational(b * 1.000001);
  }

  MultiPolygon<Rational> input_;
  std::vector<Point2<Rational>> window_;
  bool noded_ = false;
  bool merged_ = false;
  MultiPolygon<FT> member_pieces_;
  std::optional<std::string> member_failure_;
  double m_;
  Rational delta_;
  bool valid_ = false;
  mutable std::optional<MultiPolygon<Rational>> pieces_;
  mutable std::optional<Rational> winding_;
};

template <Kernel K>
double polygon_magnitude(const MultiPolygon<typename K::FT>& mp) {
  double m = 0;
  for (const auto& p : mp)
    for (std::size_t i = 0; i < p.num_rings(); ++i)
      for (const auto& v : p.ring(i)) m = std::max(m, max_magnitude<K>({v.x, v.y}));
  return m;
}

// Whether clip sends some member of `input` to the Boolean machinery: the
// splitter's pieces (assume_simple) are not a valid set (the library's own
// exact test, is_valid_polygon_set, which the SimpleRings properties check
// against the definition).
template <Kernel K, class Window>
bool some_member_noded(const MultiPolygon<typename K::FT>& input, const Window& w) {
  PolygonClipOptions o;
  o.assume_simple = true;
  for (const auto& p : input)
    if (!is_valid_polygon_set<K>(clip_polygon<K>(p, w, o))) return true;
  return false;
}

template <Kernel K>
PolygonClipOracle<K> make_polygon_oracle(const MultiPolygon<typename K::FT>& input,
                                         const Box2<typename K::FT>& w);
template <Kernel K>
PolygonClipOracle<K> make_polygon_oracle(const MultiPolygon<typename K::FT>& input,
                                         const ConvexWindow<K>& w);

// Whether clip merges the members' pieces by the union: several members
// whose own results, together, are not a valid set.
template <Kernel K, class Window>
bool members_merged(const MultiPolygon<typename K::FT>& input, const Window& w) {
  using FT = typename K::FT;
  if (input.size() < 2) return false;
  MultiPolygon<FT> all;
  for (const auto& p : input)
    for (auto& q : clip_polygon<K>(p, w)) all.push_back(std::move(q));
  return !is_valid_polygon_set<K>(canonical_order<K>(std::move(all)));
}

// Several members: whether clip merges their pieces (members_merged), and
// then each member's result against its own contract.
template <Kernel K, class Window>
void set_members(PolygonClipOracle<K>& o, const MultiPolygon<typename K::FT>& input,
                 const Window& w) {
  using FT = typename K::FT;
  if (input.size() < 2) return;
  std::vector<MultiPolygon<FT>> results;
  MultiPolygon<FT> all;
  for (const auto& p : input) {
    results.push_back(clip_polygon<K>(p, w));
    for (const auto& q : results.back()) all.push_back(q);
  }
  all = canonical_order<K>(std::move(all));
  if (is_valid_polygon_set<K>(all)) return;
  std::optional<std::string> failure;
  for (std::size_t i = 0; i < input.size() && !failure; ++i)
    if (auto bad = make_polygon_oracle<K>(MultiPolygon<FT>{input[i]}, w)
                       .check(results[i], PolygonClipMode::split))
      failure = "member " + std::to_string(i + 1) + ": " + *bad;
  o.set_merged(std::move(all), std::move(failure));
}

template <Kernel K>
PolygonClipOracle<K> make_polygon_oracle(const MultiPolygon<typename K::FT>& input,
                                         const Box2<typename K::FT>& w) {
  const double m =
      std::max(polygon_magnitude<K>(input), max_magnitude<K>({w.xmin, w.ymin, w.xmax, w.ymax}));
  PolygonClipOracle<K> o(input, oracle::box_ring(exact_of<K>(w)), m);
  o.set_noded(some_member_noded<K>(input, w));
  set_members<K>(o, input, w);
  return o;
}
template <Kernel K>
PolygonClipOracle<K> make_polygon_oracle(const MultiPolygon<typename K::FT>& input,
                                         const ConvexWindow<K>& w) {
  double m = polygon_magnitude<K>(input);
  std::vector<Point2<Rational>> ring;
  for (const auto& p : w.vertices()) {
    ring.push_back(exact_of<K>(p));
    m = std::max(m, max_magnitude<K>({p.x, p.y}));
  }
  PolygonClipOracle<K> o(input, std::move(ring), m);
  o.set_noded(some_member_noded<K>(input, w));
  set_members<K>(o, input, w);
  return o;
}

// The contract of clip(input, window, {mode}) = result (see the top).
template <Kernel K>
std::optional<std::string> check_polygon_clip(const MultiPolygon<typename K::FT>& input,
                                              const Box2<typename K::FT>& window,
                                              const MultiPolygon<typename K::FT>& result,
                                              PolygonClipMode mode) {
  return make_polygon_oracle<K>(input, window).check(result, mode);
}
template <Kernel K>
std::optional<std::string> check_polygon_clip(const MultiPolygon<typename K::FT>& input,
                                              const ConvexWindow<K>& window,
                                              const MultiPolygon<typename K::FT>& result,
                                              PolygonClipMode mode) {
  return make_polygon_oracle<K>(input, window).check(result, mode);
}

}  // namespace testing
}  // namespace clipkit
