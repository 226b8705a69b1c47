// RapidCheck generators of polygons around a clipping window, biased to the
// inputs where polygon clippers break: vertices exactly on window edges and
// corners (the vertices are drawn from a pool of points related to the
// window: its vertices, points on its edges, combinations of its coordinates,
// small grid points), edges along window edges, concave combs that split into
// several pieces, holes, disjoint members, repeated and collinear vertices,
// both orientations, zero-area rings, and self-intersecting rings (bow-ties,
// pentagrams, arbitrary vertex orders) for the even-odd checks.
//
//   gen_valid_polygons<K>(window)   valid polygon sets (oracle::is_valid_polygon_set)
//   gen_any_polygons<K>(window)     anything the clipper accepts (often invalid)
//   gen_polygons<K>(window)         a mix, mostly valid
//
// Sizes are modest (outer rings up to 12 vertices, 0-2 holes, 1-2 members)
// so the CGAL oracles stay fast. Validity of the valid generators is by
// construction (star-shaped rings about an interior point, rectilinear combs,
// members on both sides of a line) and verified exactly with the oracle where
// construction alone does not guarantee it (holes, rounded hole vertices).
// Public (targets clipkit::testing and clipkit::oracle).
#pragma once

#include <rapidcheck.h>

#include <algorithm>
#include <functional>
#include <optional>
#include <vector>

#include "clipkit/oracle/polygon_oracle.hpp"
#include "clipkit/testing/fuzz_decoder.hpp"
#include "clipkit/testing/generators.hpp"
#include "clipkit/testing/polygon_contracts.hpp"
#include "clipkit/testing/polygon_fuzz_decoder.hpp"

namespace clipkit::testing {

// The window's vertices as exact points (counter-clockwise).
template <Kernel K>
std::vector<Point2<Rational>> exact_window(const Box2<typename K::FT>& w) {
  return oracle::box_ring(exact_of<K>(w));
}
template <Kernel K>
std::vector<Point2<Rational>> exact_window(const ConvexWindow<K>& w) {
  std::vector<Point2<Rational>> out;
  for (const auto& p : w.vertices()) out.push_back(exact_of<K>(p));
  return out;
}

namespace polygen {

using RPoint = Point2<Rational>;
using RRing = Ring<Rational>;

inline RPoint rp(int x, int y) {
  return {Rational(x), Rational(y)};
}

template <Kernel K>
bool representable(const RPoint& p) {
  return testing::detail::exact_value<K>(p.x).has_value() &&
         testing::detail::exact_value<K>(p.y).has_value();
}

// A point related to the window, exactly representable in K.
template <Kernel K>
rc::Gen<RPoint> gen_related_point(const std::vector<RPoint>& w) {
  // (rc::gen::inRange is size-scaled: small sizes would pick the first
  // choice every time, so the choices here run at the nominal size.)
  return rc::gen::resize(
      rc::kNominalSize, rc::gen::exec([w]() -> RPoint {
        const std::size_t n = w.size();
        auto vertex = [&] { return w[std::size_t(*rc::gen::inRange<int>(0, int(n)))]; };
        for (int attempt = 0; attempt < 4; ++attempt) {
          RPoint p;
          switch (*rc::gen::inRange(0, 10)) {
            case 0:
            case 1:  // a window vertex
              p = vertex();
              break;
            case 2: {  // on a window edge: midpoint, quarter points
              const std::size_t i = std::size_t(*rc::gen::inRange<int>(0, int(n)));
              const RPoint& a = w[i];
              const RPoint& b = w[(i + 1) % n];
              const Rational t = *rc::gen::element(Rational(1, 2), Rational(1, 4), Rational(3, 4));
              p = {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
              break;
            }
            case 3:  // the x of one vertex and the y of another (box edges and corners)
              p = {vertex().x, vertex().y};
              break;
            case 4: {  // outside: a vertex mirrored about another
              const RPoint a = vertex(), c = vertex();
              p = {2 * c.x - a.x, 2 * c.y - a.y};
              break;
            }
            case 5: {  // one grid unit off a vertex
              const RPoint a = vertex();
              p = {a.x + *rc::gen::inRange(-1, 2), a.y + *rc::gen::inRange(-1, 2)};
              break;
            }
            case 6: {  // a window coordinate and a small grid value
              const RPoint a = vertex();
              const Rational g(*rc::gen::inRange(-7, 8));
              p = *rc::gen::arbitrary<bool>() ? RPoint{a.x, g} : RPoint{g, a.y};
              break;
            }
            default:  // a small grid point
              p = rp(*rc::gen::inRange(-7, 8), *rc::gen::inRange(-7, 8));
              break;
          }
          if (representable<K>(p)) return p;
        }
        return rp(*rc::gen::inRange(-7, 8), *rc::gen::inRange(-7, 8));
      }));
}

// Repeated vertices, collinear (edge midpoint) vertices, a random start and
// orientation: none changes the region.
template <Kernel K>
void degenerate_ring(RRing& r, bool reverse) {
  if (*rc::gen::inRange(0, 4) == 0) {  // repeated vertex
    const std::size_t i = std::size_t(*rc::gen::inRange<int>(0, int(r.size())));
    r.insert(r.begin() + std::ptrdiff_t(i), r[i]);
  }
  if (*rc::gen::inRange(0, 4) == 0) {  // collinear vertex
    const std::size_t i = std::size_t(*rc::gen::inRange<int>(0, int(r.size())));
    const RPoint& a = r[i];
    const RPoint& b = r[(i + 1) % r.size()];
    const RPoint m{(a.x + b.x) / 2, (a.y + b.y) / 2};
    if (representable<K>(m)) r.insert(r.begin() + std::ptrdiff_t(i) + 1, m);
  }
  std::rotate(r.begin(), r.begin() + *rc::gen::inRange<int>(0, int(r.size())), r.end());
  if (reverse) std::reverse(r.begin(), r.end());
}

template <Kernel K>
Ring<typename K::FT> to_kernel_ring(const RRing& r) {
  auto value = [](const Rational& v) {
    return K::nearest_valid(v);  // (a rounded hole vertex may fall below 2^-200)
  };
  Ring<typename K::FT> out;
  for (const auto& p : r) out.push_back({value(p.x), value(p.y)});
  return out;
}
template <Kernel K>
RRing rounded(const RRing& r) {
  return exact_ring<K>(to_kernel_ring<K>(r));
}

// A star-shaped outer ring of 3..max_n pool points (nullopt if the draw is
// not star-shaped about its centroid).
template <Kernel K>
std::optional<RRing> gen_star(const std::vector<RPoint>& w, int max_n, RPoint* center,
                              const std::function<bool(const RPoint&)>& keep = nullptr) {
  const int n = *rc::gen::inRange(3, max_n + 1);
  std::vector<RPoint> pts;
  for (int i = 0; i < n; ++i) {
    const RPoint p = *gen_related_point<K>(w);
    if (!keep || keep(p)) pts.push_back(p);
  }
  return star_ring(std::move(pts), center);
}

// Up to two holes inside outer: the outer ring (or a triangle of it) shrunk
// toward the centre, rounded to the kernel, kept when the polygon stays valid.
template <Kernel K>
std::vector<RRing> gen_holes(const RRing& outer, const RPoint& c) {
  std::vector<RRing> holes;
  const int nh = *rc::gen::weightedElement<int>({{3, 0}, {3, 1}, {1, 2}});
  for (int k = 0; k < nh; ++k) {
    const Rational t = *rc::gen::element(Rational(1, 2), Rational(1, 3), Rational(2, 3));
    RRing h;
    if (*rc::gen::arbitrary<bool>()) {
      for (const auto& p : outer) h.push_back({c.x + t * (p.x - c.x), c.y + t * (p.y - c.y)});
    } else {  // a triangle: the centre's neighbourhood toward two outer vertices
      const std::size_t i = std::size_t(*rc::gen::inRange<int>(0, int(outer.size())));
      const RPoint& a = outer[i];
      const RPoint& b = outer[(i + 1) % outer.size()];
      const Rational s = t / 2;
      h = {{c.x + s * (a.x - c.x) / 2, c.y + s * (a.y - c.y) / 2},
           {c.x + t * (a.x - c.x), c.y + t * (a.y - c.y)},
           {c.x + t * (b.x - c.x), c.y + t * (b.y - c.y)}};
    }
    h = rounded<K>(h);
    std::vector<RRing> trial = holes;
    trial.push_back(h);
    if (oracle::is_valid_polygon(Polygon<Rational>(outer, trial))) holes = std::move(trial);
  }
  return holes;
}

// A rectilinear comb with 2..5 teeth across a window coordinate: splits into
// several pieces (the seed chapter's concave polygon is one of these).
template <Kernel K>
std::optional<RRing> gen_comb(const std::vector<RPoint>& w) {
  const bool transpose = *rc::gen::arbitrary<bool>();
  std::vector<Rational> us, vs;
  auto related = [&](bool first_axis) {
    const RPoint p = *gen_related_point<K>(w);
    return (first_axis != transpose) ? p.x : p.y;
  };
  const int teeth = *rc::gen::inRange(2, 6);
  for (int i = 0; i < 2 * teeth + 4; ++i) us.push_back(related(true));
  for (int i = 0; i < 5; ++i) vs.push_back(related(false));
  std::sort(us.begin(), us.end());
  us.erase(std::unique(us.begin(), us.end()), us.end());
  std::sort(vs.begin(), vs.end());
  vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
  if (us.size() < 4 || vs.size() < 3) return std::nullopt;
  const std::size_t k = std::min<std::size_t>(us.size() - 1, 2 * std::size_t(teeth) + 1);
  const Rational &lo = vs[0], &mid = vs[1],
                 &hi = vs[2 + std::size_t(*rc::gen::inRange<int>(0, int(vs.size()) - 2))];
  // Base from us[0] to us[k] at lo; teeth at odd intervals reach hi, gaps mid.
  RRing r{{us[0], lo}, {us[k], lo}};
  for (std::size_t i = k; i >= 1; --i) {
    const Rational& top = (i % 2 == 1) ? hi : mid;
    r.push_back({us[i], top});
    r.push_back({us[i - 1], top});
  }
  if (transpose)
    for (auto& p : r) std::swap(p.x, p.y);
  for (const auto& p : r)
    if (!representable<K>(p)) return std::nullopt;
  RRing clean;  // drop the repeated vertices the construction makes
  for (const auto& p : r)
    if (clean.empty() || !(clean.back() == p)) clean.push_back(p);
  while (clean.size() > 1 && clean.front() == clean.back()) clean.pop_back();
  return clean;
}

template <Kernel K>
Polygon<typename K::FT> to_kernel_polygon(const RRing& outer, const std::vector<RRing>& holes) {
  std::vector<Ring<typename K::FT>> hs;
  for (const auto& h : holes) hs.push_back(to_kernel_ring<K>(h));
  return Polygon<typename K::FT>(to_kernel_ring<K>(outer), std::move(hs));
}

// One valid polygon (exact form), degenerate-ring decorations applied.
template <Kernel K>
std::optional<Polygon<Rational>> gen_valid_member(
    const std::vector<RPoint>& w, const std::function<bool(const RPoint&)>& keep = nullptr) {
  RPoint c;
  std::optional<RRing> outer;
  std::vector<RRing> holes;
  if (!keep && *rc::gen::inRange(0, 4) == 0) {
    outer = gen_comb<K>(w);
  } else {
    outer = gen_star<K>(w, 12, &c, keep);
    if (outer) holes = gen_holes<K>(*outer, c);
  }
  if (!outer) return std::nullopt;
  degenerate_ring<K>(*outer, *rc::gen::inRange(0, 4) == 0);
  for (auto& h : holes) degenerate_ring<K>(h, *rc::gen::inRange(0, 4) != 0);
  return Polygon<Rational>(*outer, holes);
}

}  // namespace polygen

// Valid polygon sets around the window: one member most of the time, else
// two members on either side of a line through a related point (touching
// along it is allowed).
template <Kernel K>
rc::Gen<MultiPolygon<typename K::FT>> gen_valid_polygons(const std::vector<Point2<Rational>>& w) {
  using namespace polygen;
  return rc::gen::resize(
      rc::kNominalSize, rc::gen::exec([w] {
        MultiPolygon<Rational> mp;
        for (int attempt = 0; attempt < 8 && mp.empty(); ++attempt) {
          if (*rc::gen::inRange(0, 4) == 0) {
            const RPoint s = *gen_related_point<K>(w);
            const bool vertical = *rc::gen::arbitrary<bool>();
            auto side = [s, vertical](int sign) {
              return std::function<bool(const RPoint&)>([s, vertical, sign](const RPoint& p) {
                const int c = vertical ? cmp(p.x, s.x) : cmp(p.y, s.y);
                return sign * c >= 0;
              });
            };
            for (int sign : {-1, 1})
              if (auto m = gen_valid_member<K>(w, side(sign))) mp.push_back(*m);
          } else if (auto m = gen_valid_member<K>(w)) {
            mp.push_back(*m);
          }
          if (!mp.empty() && !oracle::is_valid_polygon_set(mp)) mp.clear();
        }
        if (mp.empty()) mp.emplace_back(*star_ring(w));  // the window itself: convex, valid
        MultiPolygon<typename K::FT> out;
        for (const auto& p : mp) out.push_back(to_kernel_polygon<K>(p.outer(), p.holes()));
        return out;
      }));
}

// Rings of any shape: self-intersecting (bow-ties, pentagrams, arbitrary
// vertex orders), zero-area (collinear, doubled-back, one repeated point),
// holes crossing the outer ring, overlapping members.
template <Kernel K>
rc::Gen<MultiPolygon<typename K::FT>> gen_any_polygons(const std::vector<Point2<Rational>>& w) {
  using namespace polygen;
  return rc::gen::resize(
      rc::kNominalSize, rc::gen::exec([w] {
        auto pool = [&](int n) {
          RRing r;
          for (int i = 0; i < n; ++i) r.push_back(*gen_related_point<K>(w));
          return r;
        };
        auto any_ring = [&]() -> RRing {
          switch (*rc::gen::inRange(0, 7)) {
            case 0: {  // bow-tie: a star ring with two consecutive vertices swapped
              RPoint c;
              if (auto s = gen_star<K>(w, 8, &c); s && s->size() >= 4) {
                const std::size_t i = std::size_t(*rc::gen::inRange<int>(0, int(s->size())));
                std::swap((*s)[i], (*s)[(i + 1) % s->size()]);
                return *s;
              }
              return pool(4);
            }
            case 1: {  // pentagram-like: every second vertex of a star ring
              RPoint c;
              if (auto s = gen_star<K>(w, 9, &c); s && s->size() >= 5 && s->size() % 2 == 1) {
                RRing r;
                for (std::size_t i = 0; i < s->size(); ++i) r.push_back((*s)[(2 * i) % s->size()]);
                return r;
              }
              return pool(5);
            }
            case 2: {  // zero area: collinear points, doubled back
              const RPoint a = *gen_related_point<K>(w), b = *gen_related_point<K>(w);
              RRing r{a, b};
              const RPoint m{(a.x + b.x) / 2, (a.y + b.y) / 2};
              if (representable<K>(m) && *rc::gen::arbitrary<bool>()) r = {a, m, b, m};
              return r;
            }
            case 3:  // a single repeated point
              return RRing(std::size_t(*rc::gen::inRange(1, 4)), *gen_related_point<K>(w));
            default:  // arbitrary order
              return pool(*rc::gen::inRange(3, 9));
          }
        };
        MultiPolygon<Rational> mp;
        const int members = *rc::gen::weightedElement<int>({{4, 1}, {1, 2}});
        for (int m = 0; m < members; ++m) {
          RRing outer;
          std::vector<RRing> holes;
          if (*rc::gen::inRange(0, 3) == 0) {  // a valid outer ring with a crossing hole
            RPoint c;
            auto s = gen_star<K>(w, 8, &c);
            outer = s ? *s : any_ring();
            holes.push_back(*rc::gen::arbitrary<bool>() ? any_ring() : pool(3));
          } else {
            outer = any_ring();
            if (*rc::gen::inRange(0, 4) == 0) holes.push_back(any_ring());
          }
          if (*rc::gen::arbitrary<bool>()) std::reverse(outer.begin(), outer.end());
          mp.emplace_back(outer, holes);
        }
        MultiPolygon<typename K::FT> out;
        for (const auto& p : mp) out.push_back(to_kernel_polygon<K>(p.outer(), p.holes()));
        return out;
      }));
}

// Mostly valid sets, sometimes anything.
template <Kernel K>
rc::Gen<MultiPolygon<typename K::FT>> gen_polygons(const std::vector<Point2<Rational>>& w) {
  return rc::gen::weightedOneOf<MultiPolygon<typename K::FT>>(
      {{3, gen_valid_polygons<K>(w)}, {1, gen_any_polygons<K>(w)}});
}

}  // namespace clipkit::testing
