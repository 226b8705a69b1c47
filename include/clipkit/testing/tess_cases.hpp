// Tessellation test cases: one byte decoder for polygon sets biased to what
// breaks triangulators, and one contract checker, shared by the property
// tests, fuzz/fuzz_tessellate.cpp and the demo report, so a case found by one
// reproduces in all. Public (targets clipkit::testing and clipkit::oracle).
//
// decode_tess_case(bytes) draws one of:
//   random   1-3 rings of 3-12 vertices on a 4, 8, 16 or 1000 grid (crossings,
//            overlaps, repeats: anything)
//   star     a star-shaped shell (vertices in exact angular order about the
//            origin, no gap of 90 degrees or more) with 0-6 square or diamond
//            holes in cells near the centre, pairwise disjoint and inside it:
//            simple input, so the count n + 2h - 2 is checked
//   cells    a square shell with cell holes that share edges and corners with
//            each other and with the shell (touching path)
//   walk     a closed rectilinear grid walk (self-overlapping, collinear runs)
//   bench    one ring of 4-40 random vertices in a box (benchmark style)
//   comb     a comb or a spiral with collinear runs
// then optionally injects repeated vertices, collinear midpoints, spikes,
// reversed orientation and a rotated start (all rings), scales by 2^k, and
// picks the fill rule. Coordinates are integers below 2^31 in magnitude, so
// every kernel takes them exactly.
//
// check_tess<K>(case, opts) runs triangulate<K> (and convex_partition<K>)
// and checks, exactly, against clipkit::oracle::reference_tessellation:
//   - simple and touching paths: no Steiner points, the input vertices
//     unchanged; the triangulation valid for the oracle's region
//     (oracle::check_triangulation: positive ccw triangles, disjoint
//     interiors, inside the region, exact area, no T-junctions, boundary
//     covered); for `simple_expected` cases path simple and exactly
//     n + 2h - 2 triangles (the oracle's count);
//   - general path, exact kernel: valid for the oracle's region (exact area);
//   - general path, fixed and float (snap rounding): valid as a
//     triangulation of its own union, vertices on the snap grid and each
//     within g/2 of an input vertex or an exact crossing of two input edges
//     (vertex_off_arrangement), and the area
//     within the snapping bound of the exact region (docs/ALGORITHMS.md):
//     |area - exact| <= sum over input edges of (2 sqrt2 len + 2 pi) g^2
//     (a tube of radius sqrt2 g around every edge, g the grid unit);
//   - convex partition: every piece weakly convex with positive area, the
//     pieces (fanned) valid for the same region and area;
//   - with opts.delaunay: same count, valid, and locally Delaunay at every
//     edge that does not lie on an input edge (not checked on the rounded
//     general path, whose constraints are the snapped edges).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <map>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "clipkit/core/fill_rule.hpp"
#include "clipkit/core/kernel.hpp"
#include "clipkit/core/polygon.hpp"
#include "clipkit/oracle/tess_oracle.hpp"
#include "clipkit/oracle/triangulation_check.hpp"
#include "clipkit/tess/triangulate.hpp"
#include "clipkit/testing/fuzz_decoder.hpp"

namespace clipkit::testing {

struct TessCase {
  std::vector<Ring<Rational>> rings;  // integer coordinates, |v| < 2^31
  FillRule rule = FillRule::even_odd;
  bool simple_expected = false;  // one simple shell with disjoint holes, nothing injected
  std::string kind;
};

namespace tesscase_detail {

using RP = Point2<Rational>;

inline RP rp(long x, long y) {
  return {Rational(x), Rational(y)};
}

// Exact angular order about the origin (counter-clockwise from the +x axis).
inline bool angle_less(const std::array<long, 2>& a, const std::array<long, 2>& b) {
  auto half = [](const std::array<long, 2>& p) { return p[1] < 0 || (p[1] == 0 && p[0] < 0); };
  if (half(a) != half(b)) return half(b);
  return int128(a[0]) * b[1] - int128(a[1]) * b[0] > 0;
}

inline Ring<Rational> star(ByteReader& in, long R) {
  // Four vertices on the axes keep every angular gap below 90 degrees.
  std::vector<std::array<long, 2>> v;
  for (int q = 0; q < 4; ++q) {
    const long r = R / 2 + in.consume_in_range<long>(0, R / 2);
    v.push_back(q == 0   ? std::array<long, 2>{r, 0}
                : q == 1 ? std::array<long, 2>{0, r}
                : q == 2 ? std::array<long, 2>{-r, 0}
                         : std::array<long, 2>{0, -r});
  }
  const int extra = in.consume_in_range(0, 28);
  for (int i = 0; i < extra; ++i) {
    // A point in the annulus R/2 <= |p| <= R (integer, exact test).
    for (int tries = 0; tries < 4; ++tries) {
      const long x = in.consume_in_range<long>(-R, R), y = in.consume_in_range<long>(-R, R);
      const long d2 = x * x + y * y;
      if (4 * d2 >= R * R && d2 <= R * R) {
        v.push_back({x, y});
        break;
      }
    }
  }
  std::sort(v.begin(), v.end(), angle_less);
  // One vertex per direction (collinear with the centre: keep the first).
  std::vector<std::array<long, 2>> u;
  for (const auto& p : v)
    if (u.empty() || angle_less(u.back(), p)) u.push_back(p);
  Ring<Rational> r;
  for (const auto& p : u) r.push_back(rp(p[0], p[1]));
  return r;
}

}  // namespace tesscase_detail

inline TessCase decode_tess_case(ByteReader& in) {
  using namespace tesscase_detail;
  TessCase c;
  c.rule = static_cast<FillRule>(in.consume_byte() % 5);
  const std::size_t kind = in.consume_weighted({5, 4, 3, 2, 2, 2});
  switch (kind) {
    case 0: {
      c.kind = "random";
      static constexpr long kGrid[] = {4, 8, 16, 1000};
      const long G = kGrid[in.consume_byte() % 4];
      const int rings = in.consume_in_range(1, 3);
      for (int k = 0; k < rings; ++k) {
        Ring<Rational> r;
        const int n = in.consume_in_range(3, 12);
        for (int i = 0; i < n; ++i)
          r.push_back(rp(in.consume_in_range<long>(0, G), in.consume_in_range<long>(0, G)));
        c.rings.push_back(std::move(r));
      }
      break;
    }
    case 1: {
      c.kind = "star";
      const long R = 1000;
      c.rings.push_back(star(in, R));
      // Holes in the cells of a 4 x 4 grid over [-R/5, R/5]^2, each inside its cell.
      const int holes = in.consume_in_range(0, 6);
      const long cell = (2 * R / 5) / 4;
      std::vector<bool> used(16, false);
      for (int h = 0; h < holes; ++h) {
        const int idx = in.consume_in_range(0, 15);
        if (used[idx]) continue;
        used[idx] = true;
        const long x0 = -R / 5 + (idx % 4) * cell, y0 = -R / 5 + (idx / 4) * cell;
        const long m = 1 + in.consume_in_range<long>(0, cell / 4);
        const long x1 = x0 + cell - 1 - in.consume_in_range<long>(0, cell / 4);
        const long y1 = y0 + cell - 1 - in.consume_in_range<long>(0, cell / 4);
        const long xa = x0 + m, ya = y0 + m;
        if (in.consume_bool())  // clockwise square
          c.rings.push_back({rp(xa, ya), rp(xa, y1), rp(x1, y1), rp(x1, ya)});
        else  // clockwise diamond
          c.rings.push_back({rp((xa + x1) / 2, ya), rp(xa, (ya + y1) / 2), rp((xa + x1) / 2, y1),
                             rp(x1, (ya + y1) / 2)});
      }
      c.simple_expected = true;
      break;
    }
    case 2: {
      c.kind = "cells";
      const long n = in.consume_in_range(2, 5), s = 4;
      c.rings.push_back({rp(0, 0), rp(n * s, 0), rp(n * s, n * s), rp(0, n * s)});
      const std::uint32_t bits = in.consume_uint<std::uint32_t>();
      for (long i = 0; i < n * n; ++i) {
        if (!((bits >> (i % 32)) & 1)) continue;
        const long x = (i % n) * s, y = (i / n) * s;
        const long inset = (bits >> ((i + 7) % 32)) & 1;  // touch the cell border or not
        c.rings.push_back({rp(x + inset, y + inset), rp(x + inset, y + s - inset),
                           rp(x + s - inset, y + s - inset), rp(x + s - inset, y + inset)});
      }
      break;
    }
    case 3: {
      c.kind = "walk";
      Ring<Rational> r;
      long x = 0, y = 0;
      const int n = in.consume_in_range(2, 16);
      for (int i = 0; i < n; ++i) {
        r.push_back(rp(x, y));
        const long len = in.consume_in_range(1, 4);
        if (i % 2 == 0)
          x += in.consume_bool() ? len : -len;
        else
          y += in.consume_bool() ? len : -len;
      }
      r.push_back(rp(x, 0));  // close rectilinearly
      c.rings.push_back(std::move(r));
      break;
    }
    case 4: {
      c.kind = "bench";
      Ring<Rational> r;
      const int n = in.consume_in_range(4, 40);
      for (int i = 0; i < n; ++i)
        r.push_back(rp(in.consume_in_range<long>(0, 800), in.consume_in_range<long>(0, 600)));
      c.rings.push_back(std::move(r));
      break;
    }
    default: {
      c.kind = "comb";
      const long teeth = in.consume_in_range(1, 8);
      Ring<Rational> r;
      if (in.consume_bool()) {  // comb: base along y = 0, teeth up, collinear runs
        r.push_back(rp(0, 0));
        r.push_back(rp(2 * teeth, 0));
        for (long t = teeth; t >= 1; --t) {
          const long h = in.consume_in_range(1, 6);
          r.push_back(rp(2 * t, h));
          r.push_back(rp(2 * t - 1, h));
          r.push_back(rp(2 * t - 1, 1));
          r.push_back(rp(2 * t - 2, 1));
        }
      } else {  // rectilinear spiral, width 1
        long x0 = 0, y0 = 0, x1 = 4 * teeth + 2, y1 = 4 * teeth + 2;
        std::vector<RP> outer, inner;
        while (x1 - x0 >= 3 && y1 - y0 >= 3) {
          outer.push_back(rp(x0, y0));
          outer.push_back(rp(x1, y0));
          outer.push_back(rp(x1, y1));
          outer.push_back(rp(x0 + 2, y1));
          x0 += 2;
          y1 -= 2;
          x1 -= 2;
          y0 += 2;
        }
        r = Ring<Rational>(outer.begin(), outer.end());
        if (r.size() < 3) r = {rp(0, 0), rp(1, 0), rp(0, 1)};
      }
      c.rings.push_back(std::move(r));
      break;
    }
  }
  // Degeneracies that do not change the region.
  const std::uint8_t inject = in.consume_byte();
  if (inject & 4) c.simple_expected = false;  // a spike may touch or cross other edges
  for (auto& r : c.rings) {
    if (r.empty()) continue;
    if (inject & 1) {  // repeat a vertex
      const std::size_t i = in.consume_in_range<std::size_t>(0, r.size() - 1);
      r.insert(r.begin() + static_cast<long>(i), r[i]);
    }
    if ((inject & 2) && r.size() >= 2) {  // collinear midpoint (when integral)
      const std::size_t i = in.consume_in_range<std::size_t>(0, r.size() - 1);
      const RP& a = r[i];
      const RP& b = r[(i + 1) % r.size()];
      const Rational mx = (a.x + b.x) / 2, my = (a.y + b.y) / 2;
      if (mx.get_den() == 1 && my.get_den() == 1)
        r.insert(r.begin() + static_cast<long>(i) + 1, {mx, my});
    }
    if (inject & 4) {  // spike out and back
      const std::size_t i = in.consume_in_range<std::size_t>(0, r.size() - 1);
      const RP tip = rp(in.consume_in_range<long>(-8, 8), in.consume_in_range<long>(-8, 8));
      const RP tipabs{r[i].x + tip.x, r[i].y + tip.y};
      r.insert(r.begin() + static_cast<long>(i) + 1, {tipabs, r[i]});
    }
    if (inject & 8) std::reverse(r.begin(), r.end());
    if (inject & 16) std::rotate(r.begin(), r.begin() + static_cast<long>(r.size() / 2), r.end());
  }
  if (inject & 32) {  // scale by 2^k (k = 1..19): large coordinates, same structure
    const int k = 1 + in.consume_in_range(0, 18);
    for (auto& r : c.rings)
      for (auto& p : r) {
        p.x *= Rational(1L << k);
        p.y *= Rational(1L << k);
      }
  }
  return c;
}

inline TessCase decode_tess_case(std::span<const std::uint8_t> bytes) {
  ByteReader in(bytes.data(), bytes.size());
  return decode_tess_case(in);
}

inline std::string text_of(const TessCase& c) {
  std::ostringstream os;
  os << c.kind << " rule " << to_string(c.rule) << ":";
  for (const auto& r : c.rings) {
    os << " (";
    for (std::size_t i = 0; i < r.size(); ++i)
      os << (i ? ", " : "") << r[i].x.get_str() << " " << r[i].y.get_str();
    os << ")";
  }
  return os.str();
}

// Moves a case's integer coordinates (|v| < 2^31) to where the float
// kernel's snap grid is coarser than the input: every v becomes v 2^k + h(v),
// with 2^k the power of two that brings the largest |v| into [2^52, 2^53) and
// h(v) a hash of v (and `seed`) below 2^k. Equal values stay equal (shared
// edges stay shared); the grid unit is 2 (2^(E - 52), E = 53), so every odd
// coordinate lies off it. The values stay exact doubles. Incidences (a vertex
// on another edge) may be lost, so a simple input need not stay simple.
inline void with_bits_finer_than_the_float_grid(
    std::initializer_list<std::vector<Ring<Rational>>*> operands, std::uint64_t seed) {
  long mag = 1;
  for (auto* rings : operands)
    for (const auto& r : *rings)
      for (const auto& p : r)
        mag = std::max({mag, std::labs(p.x.get_num().get_si()), std::labs(p.y.get_num().get_si())});
  int k = 52;
  for (long m = mag; m > 1; m >>= 1) --k;  // mag 2^k in [2^52, 2^53)
  auto h = [&](const Rational& v, std::uint64_t salt) {
    const std::uint64_t x =
        (static_cast<std::uint64_t>(v.get_num().get_si()) + salt) * 0x9e3779b97f4a7c15ull + seed;
    return Rational(static_cast<long>((x >> 11) & ((std::uint64_t(1) << k) - 1)));
  };
  const Rational scale(static_cast<long>(std::uint64_t(1) << k));
  for (auto* rings : operands)
    for (auto& r : *rings)
      for (auto& p : r) {
        p.x = p.x * scale + h(p.x, 0);
        p.y = p.y * scale + h(p.y, 12345);
      }
}

// Snap rounding's grid unit for input of largest coordinate magnitude mag:
// 1 for the fixed kernel, 2^(E - 52) for the float kernel (2^E the smallest
// power of two above mag).
template <Kernel K>
double snap_grid_unit(double mag) {
  return K::snap_unit(mag);
}

// Snap rounding's area bound over the edges of `rings` (closing edges
// included): each edge sweeps at most a tube of radius sqrt2 g, so the area
// moves by at most sum of (2 sqrt2 len + 2 pi g) g.
inline double snapping_area_bound(const std::vector<Ring<Rational>>& rings, double g) {
  double bound = 0;
  for (const auto& r : rings)
    for (std::size_t i = 0; i < r.size(); ++i) {
      const auto& a = r[i];
      const auto& b = r[(i + 1) % r.size()];
      const double len = std::hypot(Rational(b.x - a.x).get_d(), Rational(b.y - a.y).get_d());
      bound += 2 * std::sqrt(2.0) * len * g + 2 * M_PI * g * g;
    }
  return bound;
}

// Snap rounding's vertex promise, checked directly: every point of `got`
// lies within `half` (in each coordinate: the closed square of side 2 half
// around it) of a vertex of `input` or of a proper crossing of two of its
// edges (rings closed). nullopt when it holds, else the first vertex that is
// farther and its distance to the nearest input vertex. Exact; O(V E) exact
// box tests plus the crossings of the few edges near each vertex.
inline std::optional<std::string> vertex_off_arrangement(const std::vector<Point2<Rational>>& got,
                                                         const std::vector<Ring<Rational>>& input,
                                                         const Rational& half) {
  struct Edge {
    Point2<Rational> p, q;
    double x0, x1, y0, y1;  // bounding box, outward-rounded by a relative 2^-40
  };
  std::vector<Edge> edges;
  struct Vert {
    const Point2<Rational>* p;
    double x, y;
  };
  std::vector<Vert> verts;
  auto widen = [](double lo, double hi, double& a, double& b) {
    const double m = (std::fabs(lo) + std::fabs(hi)) * 0x1p-40 + 0x1p-1000;
    a = lo - m;
    b = hi + m;
  };
  for (const auto& r : input)
    for (std::size_t i = 0; i < r.size(); ++i) {
      verts.push_back({&r[i], r[i].x.get_d(), r[i].y.get_d()});
      const auto& p = r[i];
      const auto& q = r[(i + 1) % r.size()];
      if (p == q) continue;
      Edge e{p, q, 0, 0, 0, 0};
      widen(std::min(p.x, q.x).get_d(), std::max(p.x, q.x).get_d(), e.x0, e.x1);
      widen(std::min(p.y, q.y).get_d(), std::max(p.y, q.y).get_d(), e.y0, e.y1);
      edges.push_back(std::move(e));
    }
  auto orient = [](const Point2<Rational>& a, const Point2<Rational>& b,
                   const Point2<Rational>& c) {
    return sgn((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  };
  const double hd = half.get_d();
  std::vector<std::size_t> near;
  for (const auto& v : got) {
    const Rational x0 = v.x - half, x1 = v.x + half, y0 = v.y - half, y1 = v.y + half;
    auto in_box = [&](const Point2<Rational>& p) {
      return x0 <= p.x && p.x <= x1 && y0 <= p.y && p.y <= y1;
    };
    const double vx = v.x.get_d(), vy = v.y.get_d();
    const double m = (std::fabs(vx) + std::fabs(vy)) * 0x1p-40 + 2 * hd;  // filter margin
    bool ok = false;
    for (const Vert& p : verts)
      if (std::fabs(p.x - vx) <= m && std::fabs(p.y - vy) <= m && in_box(*p.p)) {
        ok = true;
        break;
      }
    if (ok) continue;
    // The edges that meet the box: bounding boxes overlap and the box's
    // corners are not all strictly on one side of the edge's line.
    near.clear();
    for (std::size_t i = 0; i < edges.size(); ++i) {
      const Edge& e = edges[i];
      if (e.x1 < vx - m || e.x0 > vx + m || e.y1 < vy - m || e.y0 > vy + m) continue;
      const Point2<Rational> c[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
      int pos = 0, neg = 0;
      for (const auto& corner : c) {
        const int o = orient(e.p, e.q, corner);
        pos += o > 0;
        neg += o < 0;
      }
      if (pos == 4 || neg == 4) continue;
      near.push_back(i);
    }
    for (std::size_t i = 0; i < near.size() && !ok; ++i)
      for (std::size_t j = i + 1; j < near.size() && !ok; ++j) {
        const Edge& e = edges[near[i]];
        const Edge& f = edges[near[j]];
        const int o1 = orient(e.p, e.q, f.p), o2 = orient(e.p, e.q, f.q);
        const int o3 = orient(f.p, f.q, e.p), o4 = orient(f.p, f.q, e.q);
        if (o1 == 0 || o2 == 0 || o1 == o2 || o3 == 0 || o4 == 0 || o3 == o4) continue;
        const Rational dx = e.q.x - e.p.x, dy = e.q.y - e.p.y;
        const Rational fx = f.q.x - f.p.x, fy = f.q.y - f.p.y;
        const Rational t = ((f.p.x - e.p.x) * fy - (f.p.y - e.p.y) * fx) / (dx * fy - dy * fx);
        ok = in_box({e.p.x + t * dx, e.p.y + t * dy});
      }
    if (ok) continue;
    std::ostringstream os;
    os << "vertex (" << to_string(v.x) << ", " << to_string(v.y)
       << ") is farther than half a grid unit from every vertex and crossing of the input"
       << " (" << near.size() << " input edges pass within half a unit)";
    return os.str();
  }
  return std::nullopt;
}
inline std::optional<std::string> vertex_off_arrangement(const MultiPolygon<Rational>& got,
                                                         const std::vector<Ring<Rational>>& input,
                                                         const Rational& half) {
  std::vector<Point2<Rational>> pts;
  for (const auto& poly : got)
    for (std::size_t k = 0; k < poly.num_rings(); ++k)
      pts.insert(pts.end(), poly.ring(k).begin(), poly.ring(k).end());
  return vertex_off_arrangement(pts, input, half);
}

namespace tesscase_detail {

using Seg = std::array<Point2<Rational>, 2>;

inline Rational twice_area(const RP& a, const RP& b, const RP& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// The edges of the triangles that no other triangle shares (the boundary of
// their union when they are a valid triangulation of it).
inline std::vector<Seg> own_boundary(const std::vector<RP>& v,
                                     const std::vector<tess::Triangle>& t) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> count;
  for (const auto& tr : t)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = tr[k], b = tr[(k + 1) % 3];
      if (a > b) std::swap(a, b);
      ++count[{a, b}];
    }
  std::vector<Seg> s;
  for (const auto& [e, n] : count)
    if (n == 1) s.push_back({v[e.first], v[e.second]});
  return s;
}

template <Kernel K>
std::vector<RP> to_rational(const std::vector<typename K::Point>& pts) {
  std::vector<RP> v;
  v.reserve(pts.size());
  for (const auto& p : pts) v.push_back({K::to_rational(p.x, 0), K::to_rational(p.y, 0)});
  return v;
}

}  // namespace tesscase_detail

// Integer-coordinate rings in kernel K (exact conversions).
template <Kernel K>
std::vector<Ring<typename K::FT>> rings_in(const std::vector<Ring<Rational>>& rings) {
  std::vector<Ring<typename K::FT>> out;
  for (const auto& r : rings) {
    Ring<typename K::FT> q;
    for (const auto& p : r)
      q.push_back({K::from_rational(p.x, 0, "case", true), K::from_rational(p.y, 0, "case", true)});
    out.push_back(std::move(q));
  }
  return out;
}
// The case's rings in kernel K.
template <Kernel K>
std::vector<Ring<typename K::FT>> rings_in(const TessCase& c) {
  return rings_in<K>(c.rings);
}

// nullopt when every contract holds, else what failed.
// `reference`: the case's oracle::reference_tessellation when the caller has
// it already (it depends only on the case, not on the kernel).
template <Kernel K>
std::optional<std::string> check_tess(const TessCase& c, const tess::TessOptions& base = {},
                                      const oracle::TessReference* reference = nullptr) {
  using namespace tesscase_detail;
  tess::TessOptions opts = base;
  opts.fill = c.rule;
  const auto rings = rings_in<K>(c);
  const std::span<const Ring<typename K::FT>> span(rings);
  const tess::Triangulation<typename K::FT> t = tess::triangulate<K>(span, opts);
  oracle::TessReference own;
  if (!reference) own = oracle::reference_tessellation(c.rings, c.rule);
  const oracle::TessReference& ref = reference ? *reference : own;
  const std::vector<RP> v = to_rational<K>(t.vertices);
  std::size_t n_in = 0;
  for (const auto& r : c.rings) n_in += r.size();
  const std::string tag = std::string(K::name) + " " + std::string(to_string(t.path)) + ": ";
  if (t.num_input_vertices != n_in) return tag + "num_input_vertices is wrong";
  for (const auto& tr : t.triangles)
    for (std::uint32_t i : tr)
      if (i >= v.size()) return tag + "index out of range";

  const bool rounded_general = t.path == tess::TessPath::general && !K::kExactConstructions;
  std::vector<Seg> boundary;
  Rational area;
  if (!rounded_general) {
    if (t.path != tess::TessPath::general) {
      if (t.num_steiner() != 0) return tag + "Steiner points without crossings";
      std::size_t i = 0;
      for (const auto& r : c.rings)
        for (const auto& p : r) {
          if (v[i] != p) return tag + "input vertex " + std::to_string(i) + " moved";
          ++i;
        }
    }
    boundary = ref.boundary;
    area = ref.area;
    if (c.simple_expected) {
      if (t.path != tess::TessPath::simple) return tag + "simple input not on the simple path";
      if (t.triangles.size() != ref.triangles)
        return tag + std::to_string(t.triangles.size()) +
               " triangles, expected n + 2h - 2 = " + std::to_string(ref.triangles);
    }
  } else {
    boundary = own_boundary(v, t.triangles);
    for (const auto& tr : t.triangles) area += twice_area(v[tr[0]], v[tr[1]], v[tr[2]]);
    area /= 2;
    // Snapping bound (grid unit g): a tube of radius sqrt2 g around each edge.
    double mag = 0;
    for (const auto& r : rings)
      for (const auto& p : r)
        mag = std::max({mag, std::fabs(K::to_double(p.x, 0)), std::fabs(K::to_double(p.y, 0))});
    const double g = K::snap_unit(mag);
    const Rational gq = rational_from_double(g);
    for (const auto& p : t.vertices)
      for (const auto& x : {p.x, p.y})
        if (Rational(K::exact_value(x) / gq).get_den() != 1)
          return tag + "a vertex is off the snap grid";
    const double bound = snapping_area_bound(c.rings, g);
    const Rational diff = abs(area - ref.area);
    if (diff > Rational(bound * 1.000001))
      return tag + "area " + area.get_str() + " differs from the exact " + ref.area.get_str() +
             " by more than the snapping bound " + std::to_string(bound);
    std::vector<Ring<Rational>> input;  // the kernel's input, exactly
    for (const auto& r : rings) input.push_back(to_rational<K>(r));
    std::vector<RP> used;
    for (const auto& tr : t.triangles)
      for (std::uint32_t i : tr) used.push_back(v[i]);
    if (auto why = vertex_off_arrangement(used, input, Rational(g / 2))) return tag + *why;
  }
  if (auto r = oracle::check_triangulation(v, t.triangles, boundary, area))
    return tag + "triangulation: " + *r;

  if (opts.delaunay) {
    tess::TessOptions plain = opts;
    plain.delaunay = false;
    const auto t0 = tess::triangulate<K>(span, plain);
    if (t0.triangles.size() != t.triangles.size())
      return tag + "Delaunay flips changed the triangle count";
    if (t0.vertices != t.vertices) return tag + "Delaunay flips changed the vertex array";
    // Locally Delaunay at every edge shared by two triangles that is not an
    // edge of the plain triangulation's input (approximated by: flippable
    // edges are those not on any input ring segment).
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> opp;
    for (const auto& tr : t.triangles)
      for (int k = 0; k < 3; ++k) {
        std::uint32_t a = tr[k], b = tr[(k + 1) % 3];
        if (a > b) std::swap(a, b);
        opp[{a, b}].push_back(tr[(k + 2) % 3]);
      }
    std::vector<Seg> input_segs;
    for (const auto& r : c.rings)
      for (std::size_t i = 0; i < r.size(); ++i)
        input_segs.push_back({r[i], r[(i + 1) % r.size()]});
    auto on_input = [&](const RP& a, const RP& b) {
      for (const auto& s : input_segs) {
        if (twice_area(s[0], s[1], a) != 0 || twice_area(s[0], s[1], b) != 0) continue;
        auto within = [&](const RP& p) {
          return std::min(s[0].x, s[1].x) <= p.x && p.x <= std::max(s[0].x, s[1].x) &&
                 std::min(s[0].y, s[1].y) <= p.y && p.y <= std::max(s[0].y, s[1].y);
        };
        if (within(a) && within(b)) return true;
      }
      return false;
    };
    for (const auto& [e, o] : opp) {
      if (o.size() != 2) continue;
      const RP &a = v[e.first], &b = v[e.second], &p = v[o[0]], &q = v[o[1]];
      if (rounded_general || on_input(a, b)) continue;  // snapped constraints are not the input's
      // In-circle of (a, b, p) counter-clockwise against q.
      const RP *A = &a, *B = &b;
      if (twice_area(a, b, p) < 0) std::swap(A, B);
      const Rational adx = A->x - q.x, ady = A->y - q.y, bdx = B->x - q.x, bdy = B->y - q.y,
                     cdx = p.x - q.x, cdy = p.y - q.y;
      const Rational det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                           (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                           (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
      if (sgn(det) > 0) return tag + "Delaunay: an unconstrained edge is not locally Delaunay";
    }
  }

  // Convex partition of the same triangulation.
  const auto cp = tess::convex_partition<K>(tess::triangulate<K>(span, [&] {
    tess::TessOptions o = opts;
    o.delaunay = false;
    return o;
  }()));
  const std::vector<RP> cv = to_rational<K>(cp.vertices);
  std::vector<tess::Triangle> fan;
  for (const auto& piece : cp.pieces) {
    if (piece.size() < 3) return tag + "convex piece with fewer than 3 vertices";
    {
      std::vector<std::uint32_t> sorted(piece.begin(), piece.end());
      std::sort(sorted.begin(), sorted.end());
      if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
        return tag + "convex piece visits a vertex twice";
    }
    for (std::size_t i = 0; i < piece.size(); ++i) {
      const RP& a = cv[piece[i]];
      const RP& b = cv[piece[(i + 1) % piece.size()]];
      const RP& d = cv[piece[(i + 2) % piece.size()]];
      if (sgn(twice_area(a, b, d)) < 0) return tag + "convex piece has a reflex vertex";
    }
    // Each piece triangulated on its own (a weakly convex ring: the simple
    // path); the checker below validates the union independently.
    Ring<Rational> pr;
    for (std::uint32_t i : piece) pr.push_back(cv[i]);
    const std::vector<Ring<Rational>> one{pr};
    const auto pt = tess::triangulate<ExactKernel>(std::span<const Ring<Rational>>(one));
    if (pt.num_steiner() != 0) return tag + "convex piece is not simple";
    for (const auto& tr : pt.triangles) fan.push_back({piece[tr[0]], piece[tr[1]], piece[tr[2]]});
  }
  if (cp.pieces.size() > t.triangles.size()) return tag + "more convex pieces than triangles";
  std::vector<Seg> cboundary = rounded_general ? own_boundary(cv, fan) : boundary;
  if (auto r = oracle::check_triangulation(cv, fan, cboundary, area))
    return tag + "convex partition (fanned): " + *r;
  return std::nullopt;
}

}  // namespace clipkit::testing
