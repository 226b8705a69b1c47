// Boolean-operation test cases: one byte decoder for operand pairs biased to
// what breaks polygon clippers, and one contract checker, shared by the
// property tests, fuzz/fuzz_boolean.cpp and the demo report, so a case found
// by one reproduces in all. Public (targets clipkit::testing and
// clipkit::oracle).
//
// decode_boolean_case(bytes) draws the operation, the fill rules (one for
// both operands, or one each), the subject from decode_tess_case (random
// rings on small grids, stars with holes, cells sharing edges, grid walks,
// benchmark-style random rings, combs; repeats, midpoints, spikes,
// reversals, rotations, 2^k scaling), and the clip operand as one of:
//   tess     another decode_tess_case draw;
//   shifted  the subject moved by a small grid offset (often 0: identical),
//            possibly reversed (shared and collinear edges everywhere);
//   convex   a convex polygon or box over part of the subject's extent
//            (the convex-window fast path).
// Coordinates are integers below 2^31 in magnitude: every kernel takes them
// exactly.
//
// check_boolean<K>(case) runs boolean_op<K> and checks, exactly:
//   - the result is in canonical form, valid in the OGC sense by the
//     independent checker (oracle::ogc_invalidity), with a consistent
//     nesting tree (each island's shell lies in the hole it names);
//   - exact kernel: equal, vertex for vertex, to oracle::reference_boolean;
//   - fixed and float, no crossings in the input (path simple or touching):
//     equal to the exact kernel's result (no rounding happened);
//   - fixed and float, general path: every vertex on the snap grid and
//     within g/2 (each coordinate) of an input vertex or an exact crossing
//     of two input edges (vertex_off_arrangement), and the area within the
//     snapping bound of the exact area:
//     |area - exact| <= sum over input edges of (2 sqrt2 len + 2 pi) g^2.
#pragma once

#include <cmath>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "clipkit/clip/boolean.hpp"
#include "clipkit/oracle/boolean_oracle.hpp"
#include "clipkit/oracle/polygon_oracle.hpp"
#include "clipkit/testing/tess_cases.hpp"

namespace clipkit::testing {

struct BooleanCase {
  std::vector<Ring<Rational>> a, b;  // integer coordinates, |v| < 2^31
  BooleanOp op = BooleanOp::intersection;
  FillRule fa = FillRule::even_odd, fb = FillRule::even_odd;
  std::string kind;
  BooleanOptions options() const {
    BooleanOptions o;
    o.fill = fa;
    if (fb != fa) o.clip_fill = fb;
    return o;
  }
};

inline BooleanCase decode_boolean_case(ByteReader& in) {
  BooleanCase c;
  c.op = static_cast<BooleanOp>(in.consume_byte() % 4);
  const std::uint8_t rules = in.consume_byte();
  static constexpr FillRule kRules[] = {FillRule::even_odd, FillRule::nonzero, FillRule::positive,
                                        FillRule::negative};
  c.fa = kRules[rules & 3];
  c.fb = (rules & 16) ? kRules[(rules >> 2) & 3] : c.fa;
  TessCase ta = decode_tess_case(in);
  c.a = std::move(ta.rings);
  const std::size_t kind = in.consume_weighted({4, 3, 2});
  if (kind == 0) {
    c.b = decode_tess_case(in).rings;
    c.kind = ta.kind + "/tess";
  } else if (kind == 1) {
    const long dx = in.consume_in_range<long>(-2, 2) * (in.consume_bool() ? 1 : 0);
    const long dy = in.consume_in_range<long>(-2, 2) * (in.consume_bool() ? 1 : 0);
    const bool reverse = in.consume_bool();
    c.b = c.a;
    for (auto& r : c.b) {
      for (auto& p : r) {
        p.x += dx;
        p.y += dy;
      }
      if (reverse) std::reverse(r.begin(), r.end());
    }
    c.kind = ta.kind + "/shifted";
  } else {
    // A box or a diamond over part of the subject's extent.
    Rational x0 = 0, y0 = 0, x1 = 1, y1 = 1;
    bool first = true;
    for (const auto& r : c.a)
      for (const auto& p : r) {
        if (first || p.x < x0) x0 = p.x;
        if (first || p.y < y0) y0 = p.y;
        if (first || p.x > x1) x1 = p.x;
        if (first || p.y > y1) y1 = p.y;
        first = false;
      }
    const Rational w = x1 - x0, h = y1 - y0;
    auto floor_of = [](const Rational& v) {
      mpz_class q;
      mpz_fdiv_q(q.get_mpz_t(), v.get_num_mpz_t(), v.get_den_mpz_t());
      return Rational(q);
    };
    auto frac = [&](const Rational& lo, const Rational& span) {
      const long k = in.consume_in_range<long>(0, 8);
      return floor_of(lo + span * k / 8);
    };
    Rational ax = frac(x0, w), bx = frac(x0, w), ay = frac(y0, h), by = frac(y0, h);
    if (bx < ax) std::swap(ax, bx);
    if (by < ay) std::swap(ay, by);
    if (ax == bx) bx = ax + 1;
    if (ay == by) by = ay + 1;
    Ring<Rational> r;
    if (in.consume_bool()) {
      r = {{ax, ay}, {bx, ay}, {bx, by}, {ax, by}};
    } else {
      const Rational mx = floor_of((ax + bx) / 2), my = floor_of((ay + by) / 2);
      r = {{mx, ay - 1}, {bx + 1, my}, {mx, by + 1}, {ax - 1, my}};
    }
    if (in.consume_bool()) std::reverse(r.begin(), r.end());
    c.b = {std::move(r)};
    c.kind = ta.kind + "/convex";
  }
  return c;
}

inline BooleanCase decode_boolean_case(std::span<const std::uint8_t> bytes) {
  ByteReader in(bytes.data(), bytes.size());
  return decode_boolean_case(in);
}

inline std::string rings_text(const std::vector<Ring<Rational>>& rings) {
  std::ostringstream os;
  for (const auto& r : rings) {
    os << " (";
    for (std::size_t i = 0; i < r.size(); ++i)
      os << (i ? ", " : "") << r[i].x.get_str() << " " << r[i].y.get_str();
    os << ")";
  }
  return os.str();
}

inline std::string mp_text(const MultiPolygon<Rational>& mp) {
  std::ostringstream os;
  os << "[";
  for (const auto& p : mp) {
    os << " {";
    std::vector<Ring<Rational>> rings{p.outer()};
    rings.insert(rings.end(), p.holes().begin(), p.holes().end());
    os << rings_text(rings) << " }";
  }
  os << " ]";
  return os.str();
}

inline std::string text_of(const BooleanCase& c) {
  std::ostringstream os;
  os << c.kind << " " << to_string(c.op) << " fill " << to_string(c.fa) << "/" << to_string(c.fb)
     << " A:" << rings_text(c.a) << " B:" << rings_text(c.b);
  return os.str();
}

namespace boolcase_detail {

template <Kernel K>
MultiPolygon<Rational> exact_of(const MultiPolygon<typename K::FT>& mp) {
  MultiPolygon<Rational> out;
  auto conv = [](const Ring<typename K::FT>& r) {
    Ring<Rational> q;
    for (const auto& v : r) q.push_back({K::to_rational(v.x, 0), K::to_rational(v.y, 0)});
    return q;
  };
  for (const auto& p : mp) {
    std::vector<Ring<Rational>> holes;
    for (const auto& h : p.holes()) holes.push_back(conv(h));
    out.emplace_back(conv(p.outer()), std::move(holes));
  }
  return out;
}

// Winding number of ring r around p, p not on r (exact crossing count).
inline int winding(const Ring<Rational>& r, const Point2<Rational>& p) {
  int w = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const auto& a = r[i];
    const auto& b = r[(i + 1) % r.size()];
    const Rational o = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    if (a.y <= p.y) {
      if (b.y > p.y && o > 0) ++w;
    } else if (b.y <= p.y && o < 0) {
      --w;
    }
  }
  return w;
}

// A point inside the ring next to its smallest vertex b (a strict convex
// corner of a simple ring): 2^-20 of the way from b toward the centroid of b
// and its two neighbours. It is inside the ring unless another edge of the
// ring passes within that distance of b; should that ever happen, the
// nesting check reports a mismatch (a false alarm, never a missed error).
inline Point2<Rational> near_corner(const Ring<Rational>& r) {
  const auto& a = r.back();
  const auto& b = r[0];
  const auto& c = r[1];
  // Shrink toward the corner: b + (centroid - b) / 2^20.
  const Rational s(1, 1 << 20);
  return {b.x + ((a.x + b.x + c.x) / 3 - b.x) * s, b.y + ((a.y + b.y + c.y) / 3 - b.y) * s};
}

}  // namespace boolcase_detail

// The contract of a Boolean result's polygons (check_boolean without the
// nesting arrays): canonical form, OGC validity, exact == reference; rounded
// kernels: equal to the reference when `unrounded` (no crossing was snapped),
// else equal to it or within the snap-rounding contract (grid, g/2 from the
// exact arrangement, area bound). `path`: for messages.
template <Kernel K>
std::optional<std::string> check_boolean_polygons(const BooleanCase& c,
                                                  const MultiPolygon<typename K::FT>& polygons,
                                                  bool unrounded,
                                                  const MultiPolygon<Rational>& reference,
                                                  const std::string& path) {
  using namespace boolcase_detail;
  const std::string tag = std::string(K::name) + ": ";
  const auto a = rings_in<K>(c.a);
  const auto b = rings_in<K>(c.b);
  if (canonicalize<K>(polygons) != polygons) return tag + "result not in canonical form";
  const MultiPolygon<Rational> got = exact_of<K>(polygons);
  if (std::string why = oracle::ogc_invalidity(got); !why.empty())
    return tag + "invalid result: " + why;
  if constexpr (K::kExactConstructions) {
    if (got != reference) {
      std::ostringstream os;
      os << tag << "differs from the oracle (path " << path << "): got " << mp_text(got)
         << " expected " << mp_text(reference);
      return os.str();
    }
  } else {
    if (got == reference) return std::nullopt;
    if (unrounded) {
      std::ostringstream os;
      os << tag << "unrounded path " << path << " differs from the oracle: got " << mp_text(got)
         << " expected " << mp_text(reference);
      return os.str();
    }
    double mag = 0;
    for (const auto* rings : {&c.a, &c.b})
      for (const auto& ring : *rings)
        for (const auto& p : ring)
          mag = std::max({mag, std::fabs(p.x.get_d()), std::fabs(p.y.get_d())});
    const double g = snap_grid_unit<K>(mag);
    {
      std::vector<Ring<Rational>> input;  // the kernel's input, exactly
      for (const auto* rings : {&a, &b})
        for (const auto& ring : *rings) {
          Ring<Rational> q;
          for (const auto& v : ring) q.push_back({K::to_rational(v.x, 0), K::to_rational(v.y, 0)});
          input.push_back(std::move(q));
        }
      if (auto why = vertex_off_arrangement(got, input, Rational(g / 2)))
        return tag + "general path: " + *why;
    }
    const Rational gq = rational_from_double(g);
    for (const auto& p : got)
      for (std::size_t k = 0; k < p.num_rings(); ++k)
        for (const auto& v : p.ring(k))
          if (Rational(v.x / gq).get_den() != 1 || Rational(v.y / gq).get_den() != 1)
            return tag + "a vertex is off the snap grid";
    const double bound = snapping_area_bound(c.a, g) + snapping_area_bound(c.b, g);
    const Rational diff = abs(area<ExactKernel>(got) - area<ExactKernel>(reference));
    if (diff > Rational(bound * 1.000001))
      return tag + "area differs from the exact one by " + std::to_string(diff.get_d()) +
             ", more than the snapping bound " + std::to_string(bound);
  }
  return std::nullopt;
}

// nullopt when every contract holds, else what failed. `reference`: the
// case's oracle::reference_boolean when the caller has it already.
template <Kernel K>
std::optional<std::string> check_boolean(const BooleanCase& c,
                                         const MultiPolygon<Rational>* reference = nullptr) {
  using namespace boolcase_detail;
  using FT = typename K::FT;
  const std::string tag = std::string(K::name) + ": ";
  const auto a = rings_in<K>(c.a);
  const auto b = rings_in<K>(c.b);
  BooleanResult<FT> r;
  try {
    r = boolean_op<K>(c.op, std::span<const Ring<FT>>(a), std::span<const Ring<FT>>(b),
                      c.options());
  } catch (const std::exception& e) {
    return tag + "threw: " + e.what();
  }
  if (canonicalize<K>(r.polygons) != r.polygons) return tag + "result not in canonical form";
  const MultiPolygon<Rational> got = exact_of<K>(r.polygons);
  if (r.parent.size() != got.size() || r.parent_hole.size() != got.size())
    return tag + "nesting arrays of the wrong size";
  for (std::size_t i = 0; i < got.size(); ++i) {
    const Point2<Rational> q = near_corner(got[i].outer());
    std::optional<std::pair<std::size_t, std::size_t>> in_hole;  // innermost hole containing q
    Rational best_area = -1;
    for (std::size_t j = 0; j < got.size(); ++j) {
      if (j == i) continue;
      for (std::size_t h = 0; h < got[j].holes().size(); ++h) {
        const auto& hole = got[j].holes()[h];
        if (winding(hole, q) == 0) continue;
        const Rational ar = abs(twice_signed_area<ExactKernel>(hole));
        if (best_area < 0 || ar < best_area) best_area = ar, in_hole = {j, h};
      }
    }
    const std::int32_t want_p = in_hole ? static_cast<std::int32_t>(in_hole->first) : -1;
    const std::int32_t want_h = in_hole ? static_cast<std::int32_t>(in_hole->second) : -1;
    if (r.parent[i] != want_p || r.parent_hole[i] != want_h)
      return tag + "polygon " + std::to_string(i) + " nesting: parent " +
             std::to_string(r.parent[i]) + " hole " + std::to_string(r.parent_hole[i]) +
             ", expected " + std::to_string(want_p) + " hole " + std::to_string(want_h);
  }
  MultiPolygon<Rational> ref;
  if (reference == nullptr) {
    ref = oracle::reference_boolean(c.op, c.a, c.b, c.fa, c.fb);
    reference = &ref;
  }
  return check_boolean_polygons<K>(c, r.polygons, r.path != BooleanPath::general, *reference,
                                   std::string(to_string(r.path)));
}

}  // namespace clipkit::testing
