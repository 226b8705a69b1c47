// An independent, exact validity checker for triangulations of a polygonal
// region (for the tessellation work of issue 5; header-only, GMP rationals,
// no CGAL). The region R is given by its boundary, either as rings (even-odd:
// every ring edge is part of the boundary) or as segments (each a piece of
// the boundary, e.g. oracle::reference_tessellation's `boundary`; a point is
// in R iff a ray from it crosses the segments an odd number of times), with
// R's exact area given by the caller (e.g. from the CGAL oracle). A
// triangulation is accepted iff:
//   1  every index is in range and every triangle is counter-clockwise with
//      positive area (exact orientation);
//   2  triangle interiors are pairwise disjoint (exact separating axis: an
//      edge line of one triangle with the other on its closed outer side);
//   3  no boundary edge meets the interior of a triangle (so every triangle
//      lies in one face of the boundary's arrangement) and every triangle's
//      centroid is inside R (even-odd, exact): every triangle lies in R;
//   4  the triangles' total area equals R's area exactly: with 2 and 3 their
//      union is R (up to a set of measure zero);
//   5  no T-junction: no vertex used by a triangle lies in the relative
//      interior of another triangle's edge;
//   6  every boundary edge is covered by collinear triangle edges.
// The first violation is returned as text naming the triangles or edges;
// nullopt when all hold. O(t^2 + t v + b t) with bounding-box rejection:
// meant for tests and fuzzing.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "clipkit/core/geometry.hpp"
#include "clipkit/core/polygon.hpp"
#include "clipkit/core/rational.hpp"

namespace clipkit::oracle {

namespace tricheck_detail {

using P = Point2<Rational>;

// sign((b - a) x (c - a)), in integers over unreduced common denominators
// (no gcd per operation, as rational arithmetic would do; reused storage).
inline int orient(const P& a, const P& b, const P& c) {
  thread_local mpz_class n1, d1, n2, d2, n3, d3, n4, d4, l, r;
  auto diff = [](const Rational& u, const Rational& v, mpz_class& n, mpz_class& d) {
    n = u.get_num() * v.get_den();
    n -= v.get_num() * u.get_den();
    d = u.get_den() * v.get_den();  // > 0
  };
  diff(b.x, a.x, n1, d1);
  diff(c.y, a.y, n2, d2);
  diff(b.y, a.y, n3, d3);
  diff(c.x, a.x, n4, d4);
  l = n1 * n2;
  l *= d3;
  l *= d4;
  r = n3 * n4;
  r *= d1;
  r *= d2;
  const int s = cmp(l, r);
  return (s > 0) - (s < 0);
}

// Appended piece by piece: at -O3, GCC 12 reports a false -Wrestrict on
// "(" + std::string&& (an inlined insert at position 0).
inline std::string text(const P& p) {
  std::string s = "(";
  s.append(p.x.get_str()).append(" ").append(p.y.get_str()).append(")");
  return s;
}

struct Box {
  Rational x0, y0, x1, y1;
  bool overlaps(const Box& o) const {  // closed boxes
    return !(x1 < o.x0 || o.x1 < x0 || y1 < o.y0 || o.y1 < y0);
  }
};

inline Box box_of(std::initializer_list<const P*> pts) {
  const P* f = *pts.begin();
  Box b{f->x, f->y, f->x, f->y};
  for (const P* p : pts) {
    b.x0 = std::min(b.x0, p->x);
    b.y0 = std::min(b.y0, p->y);
    b.x1 = std::max(b.x1, p->x);
    b.y1 = std::max(b.y1, p->y);
  }
  return b;
}

// Some edge of ccw triangle t has every point of `other` on its closed outer side.
inline bool separated_by_edge_of(const std::array<const P*, 3>& t,
                                 std::span<const P* const> other) {
  for (int e = 0; e < 3; ++e) {
    const P& a = *t[static_cast<std::size_t>(e)];
    const P& b = *t[static_cast<std::size_t>((e + 1) % 3)];
    bool all_out = true;
    for (const P* q : other) all_out = all_out && orient(a, b, *q) <= 0;
    if (all_out) return true;
  }
  return false;
}

// p strictly inside segment ab (collinear and strictly between).
inline bool in_open_segment(const P& p, const P& a, const P& b) {
  if (orient(a, b, p) != 0) return false;
  if (p == a || p == b) return false;
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

using Segment = std::array<P, 2>;

// Even-odd inside test of a point known not to be on the boundary: the
// parity of the segments crossing the ray from p to the right. Half-open in
// y (a segment counts when exactly one endpoint is strictly above p), so a
// ray through a vertex shared by two segments counts them once between them,
// and horizontal segments never count.
inline bool inside(const P& p, std::span<const Segment> boundary) {
  bool in = false;
  for (const auto& [a, b] : boundary)
    if ((a.y > p.y) != (b.y > p.y)) {
      // x of the crossing > p.x, decided exactly by the orientation.
      const int o = orient(a, b, p);
      if ((b.y > a.y) ? o > 0 : o < 0) in = !in;
    }
  return in;
}

// The rings' edges as segments, zero-length edges dropped.
inline std::vector<Segment> segments_of(std::span<const Ring<Rational>> rings) {
  std::vector<Segment> s;
  for (const auto& r : rings)
    for (std::size_t i = 0; i < r.size(); ++i) {
      const P& a = r[i];
      const P& b = r[(i + 1) % r.size()];
      if (a != b) s.push_back({a, b});
    }
  return s;
}

}  // namespace tricheck_detail

// The region bounded by `boundary_segments` (even-odd over the segments).
inline std::optional<std::string> check_triangulation(
    std::span<const Point2<Rational>> vertices,
    std::span<const std::array<std::uint32_t, 3>> triangles,
    std::span<const std::array<Point2<Rational>, 2>> boundary_segments,
    const Rational& region_area) {
  namespace d = tricheck_detail;
  using P = d::P;
  const auto tname = [](std::size_t t) { return "triangle " + std::to_string(t); };
  std::vector<std::array<const P*, 3>> tri;
  std::vector<d::Box> box;
  Rational total = 0;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    std::array<const P*, 3> v{};
    for (std::size_t k = 0; k < 3; ++k) {
      if (triangles[t][k] >= vertices.size())
        return tname(t) + ": index " + std::to_string(triangles[t][k]) + " out of range";
      v[k] = &vertices[triangles[t][k]];
    }
    if (d::orient(*v[0], *v[1], *v[2]) <= 0)
      return tname(t) + " " + d::text(*v[0]) + d::text(*v[1]) + d::text(*v[2]) +
             " is not counter-clockwise with positive area";
    total +=
        ((v[1]->x - v[0]->x) * (v[2]->y - v[0]->y) - (v[1]->y - v[0]->y) * (v[2]->x - v[0]->x)) / 2;
    tri.push_back(v);
    box.push_back(d::box_of({v[0], v[1], v[2]}));
  }
  // 2: interiors pairwise disjoint.
  for (std::size_t a = 0; a < tri.size(); ++a)
    for (std::size_t b = a + 1; b < tri.size(); ++b) {
      if (!box[a].overlaps(box[b])) continue;
      const std::array<const P*, 3> ob = tri[b], oa = tri[a];
      if (!d::separated_by_edge_of(tri[a], ob) && !d::separated_by_edge_of(tri[b], oa))
        return tname(a) + " and " + tname(b) + " overlap";
    }
  // 3: boundary edges avoid triangle interiors; centroids inside the region.
  for (const auto& [p, q] : boundary_segments) {
    if (p == q) continue;
    const d::Box sb = d::box_of({&p, &q});
    for (std::size_t t = 0; t < tri.size(); ++t) {
      if (!sb.overlaps(box[t])) continue;
      const P* seg[2] = {&p, &q};
      if (d::separated_by_edge_of(tri[t], seg)) continue;
      int pos = 0, neg = 0;
      for (const P* v : tri[t]) {
        const int o = d::orient(p, q, *v);
        pos += o > 0;
        neg += o < 0;
      }
      if (pos == 0 || neg == 0) continue;  // the triangle lies on one side of the line
      return "boundary edge " + d::text(p) + d::text(q) + " crosses the interior of " + tname(t);
    }
  }
  for (std::size_t t = 0; t < tri.size(); ++t) {
    const P c{(tri[t][0]->x + tri[t][1]->x + tri[t][2]->x) / 3,
              (tri[t][0]->y + tri[t][1]->y + tri[t][2]->y) / 3};
    if (!d::inside(c, boundary_segments)) return tname(t) + " lies outside the region";
  }
  // 4: areas.
  if (total != region_area)
    return "the triangles' area " + total.get_str() + " differs from the region's " +
           region_area.get_str();
  // 5: no T-junctions.
  std::vector<const P*> used;
  for (const auto& t : tri) used.insert(used.end(), t.begin(), t.end());
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  for (std::size_t t = 0; t < tri.size(); ++t)
    for (int e = 0; e < 3; ++e) {
      const P& a = *tri[t][static_cast<std::size_t>(e)];
      const P& b = *tri[t][static_cast<std::size_t>((e + 1) % 3)];
      for (const P* v : used)
        if (d::in_open_segment(*v, a, b))
          return "T-junction: vertex " + d::text(*v) + " on the edge " + d::text(a) + d::text(b) +
                 " of " + tname(t);
    }
  // 6: boundary edges covered by collinear triangle edges.
  for (const auto& [p, q] : boundary_segments) {
    if (p == q) continue;
    const Rational dx = q.x - p.x, dy = q.y - p.y, len2 = dx * dx + dy * dy;
    std::vector<std::pair<Rational, Rational>> cover;
    for (const auto& t : tri)
      for (int e = 0; e < 3; ++e) {
        const P& a = *t[static_cast<std::size_t>(e)];
        const P& b = *t[static_cast<std::size_t>((e + 1) % 3)];
        if (d::orient(p, q, a) != 0 || d::orient(p, q, b) != 0) continue;
        Rational ta = ((a.x - p.x) * dx + (a.y - p.y) * dy) / len2;
        Rational tb = ((b.x - p.x) * dx + (b.y - p.y) * dy) / len2;
        if (tb < ta) std::swap(ta, tb);
        cover.emplace_back(ta, tb);
      }
    std::sort(cover.begin(), cover.end());
    Rational reach = 0;
    for (const auto& [lo, hi] : cover)
      if (lo <= reach) reach = std::max(reach, hi);
    if (reach < 1)
      return "boundary edge " + d::text(p) + d::text(q) +
             " is not covered by triangle edges (covered up to t = " + reach.get_str() + ")";
  }
  return std::nullopt;
}

// The region bounded by `boundary` rings (even-odd over all ring edges).
inline std::optional<std::string> check_triangulation(
    std::span<const Point2<Rational>> vertices,
    std::span<const std::array<std::uint32_t, 3>> triangles,
    std::span<const Ring<Rational>> boundary, const Rational& region_area) {
  const std::vector<tricheck_detail::Segment> s = tricheck_detail::segments_of(boundary);
  return check_triangulation(vertices, triangles, std::span<const tricheck_detail::Segment>(s),
                             region_area);
}

}  // namespace clipkit::oracle
