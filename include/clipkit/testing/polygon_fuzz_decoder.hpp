// Byte decoders for polygon-clipping fuzz harnesses (the polygon counterpart
// of fuzz_decoder.hpp, reusing its ByteReader and value decoders): a window
// (rectangle or convex) and a multipolygon around it, biased to the same
// degeneracies as the RapidCheck generators (polygon_generators.hpp):
// vertices at window vertices and on window edges, coordinates copied from
// the window and from earlier vertices, repeated and collinear vertices,
// star-shaped (valid) rings and rings in arbitrary order (self-intersecting),
// holes shrunk from the outer ring or free, both orientations.
//
// Format (every choice one byte unless a value decoder says otherwise):
//   members   1 + byte % 2
//   per member:
//     shape   weighted {star 3, as decoded 2, star with two vertices swapped 1}
//     n       3 + byte % 10 outer vertices, each decode_polygon_vertex()
//     holes   byte % 3, each: weighted {outer shrunk toward its centroid by
//             t in {1/2, 1/3, 2/3} (a byte picks t) 2, free ring of
//             3 + byte % 4 vertices 1}
//     reverse byte & 1 (outer ring clockwise)
//   vertex: weighted {window vertex 3 (byte picks it), edge midpoint 2 (byte
//           picks the edge), previous vertex repeated 1, free x, y from
//           decode_value (related to the window's and earlier coordinates) 4,
//           x of one window vertex and y of another 1, midpoint of the
//           previous two vertices 1}
// Reading past the end yields zero bytes, so short inputs decode too.
// Whatever is returned is inside the kernel's domain. Public
// (target clipkit::testing).
#pragma once

#include <algorithm>
#include <optional>
#include <span>
#include <type_traits>
#include <vector>

#include "clipkit/core/polygon.hpp"
#include "clipkit/testing/fuzz_decoder.hpp"

namespace clipkit::testing {

namespace polygen {

// The points sorted by angle about their centroid, one per direction; a
// simple ring, star-shaped about the centroid, when every turn about the
// centroid is strictly less than pi (nullopt otherwise or with < 3 points).
inline std::optional<Ring<Rational>> star_ring(std::vector<Point2<Rational>> pts,
                                               Point2<Rational>* center = nullptr) {
  using RPoint = Point2<Rational>;
  std::sort(pts.begin(), pts.end(), ::clipkit::detail::lex_less<RPoint>);
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return std::nullopt;
  RPoint c{Rational(0), Rational(0)};
  for (const auto& p : pts) {
    c.x += p.x;
    c.y += p.y;
  }
  c.x /= Rational(static_cast<long>(pts.size()));
  c.y /= Rational(static_cast<long>(pts.size()));
  auto half = [&](const RPoint& p) { return (p.y > c.y || (p.y == c.y && p.x > c.x)) ? 0 : 1; };
  auto angle_less = [&](const RPoint& a, const RPoint& b) {
    const int ha = half(a), hb = half(b);
    if (ha != hb) return ha < hb;
    return orient<ExactKernel>(c, a, b) > 0;
  };
  pts.erase(std::remove(pts.begin(), pts.end(), c), pts.end());
  std::sort(pts.begin(), pts.end(), angle_less);
  Ring<Rational> r;
  for (const auto& p : pts)
    if (r.empty() || angle_less(r.back(), p)) r.push_back(p);  // one per direction
  if (r.size() < 3) return std::nullopt;
  for (std::size_t i = 0; i < r.size(); ++i)
    if (orient<ExactKernel>(c, r[i], r[(i + 1) % r.size()]) <= 0) return std::nullopt;
  if (center) *center = c;
  return r;
}

// v rounded to the nearest kernel value inside the kernel's domain.
template <Kernel K>
typename K::FT nearest_in_domain(const Rational& v) {
  return K::nearest_valid(v);
}

}  // namespace polygen

template <Kernel K>
std::vector<typename K::Point> window_points(const Box2<typename K::FT>& w) {
  return {{w.xmin, w.ymin}, {w.xmax, w.ymin}, {w.xmax, w.ymax}, {w.xmin, w.ymax}};
}
template <Kernel K>
std::vector<typename K::Point> window_points(const ConvexWindow<K>& w) {
  return w.vertices();
}

// One vertex of a ring around the window (see the format at the top).
template <Kernel K>
typename K::Point decode_polygon_vertex(ByteReader& r, const std::vector<typename K::Point>& w,
                                        const Ring<typename K::FT>& ring,
                                        std::vector<typename K::FT>& coords) {
  using FT = typename K::FT;
  auto pick = [&] { return r.consume_in_range<std::size_t>(0, w.size() - 1); };
  typename K::Point p;
  switch (r.consume_weighted({3, 2, 1, 4, 1, 1})) {
    case 0:
      p = w[pick()];
      break;
    case 1: {
      const std::size_t i = pick();
      const auto m = detail::midpoint<K>(w[i], w[(i + 1) % w.size()]);
      p = m ? *m : w[i];
      break;
    }
    case 2:
      p = ring.empty() ? w[pick()] : ring.back();
      break;
    case 4:
      p = {w[pick()].x, w[pick()].y};
      break;
    case 5: {
      std::optional<typename K::Point> m;
      if (ring.size() >= 2) m = detail::midpoint<K>(ring[ring.size() - 2], ring.back());
      p = m ? *m : w[pick()];
      break;
    }
    default: {
      const FT x = decode_value<K>(r, std::span<const FT>(coords));
      p = {x, decode_value<K>(r, std::span<const FT>(coords))};
      break;
    }
  }
  coords.push_back(p.x);
  coords.push_back(p.y);
  return p;
}

// A multipolygon around the window (see the format at the top). Any rings:
// valid, self-intersecting, zero-area; never empty.
template <Kernel K>
MultiPolygon<typename K::FT> decode_polygons(ByteReader& r,
                                             const std::vector<typename K::Point>& w) {
  using FT = typename K::FT;
  std::vector<FT> coords;
  for (const auto& p : w) {
    coords.push_back(p.x);
    coords.push_back(p.y);
  }
  auto exact = [](const Ring<FT>& ring) {
    Ring<Rational> e;
    for (const auto& p : ring) e.push_back({K::to_rational(p.x, 0), K::to_rational(p.y, 0)});
    return e;
  };
  auto back = [](const Ring<Rational>& ring) {  // exact points of K-values: exact conversion
    Ring<FT> o;
    for (const auto& p : ring)
      o.push_back({polygen::nearest_in_domain<K>(p.x), polygen::nearest_in_domain<K>(p.y)});
    return o;
  };
  auto free_ring = [&](int n) {
    Ring<FT> ring;
    for (int i = 0; i < n; ++i) ring.push_back(decode_polygon_vertex<K>(r, w, ring, coords));
    return ring;
  };
  MultiPolygon<FT> out;
  const int members = r.consume_in_range(1, 2);
  for (int m = 0; m < members; ++m) {
    const std::size_t shape = r.consume_weighted({3, 2, 1});
    Ring<FT> outer = free_ring(r.consume_in_range(3, 12));
    Point2<Rational> c;
    std::optional<Ring<Rational>> star;
    if (shape != 1) star = polygen::star_ring(exact(outer), &c);
    if (star) {
      if (shape == 2 && star->size() >= 4) {
        const std::size_t i = r.consume_in_range<std::size_t>(0, star->size() - 1);
        std::swap((*star)[i], (*star)[(i + 1) % star->size()]);
      }
      outer = back(*star);
    }
    std::vector<Ring<FT>> holes;
    const int nh = r.consume_in_range(0, 2);
    for (int h = 0; h < nh; ++h) {
      if (r.consume_weighted({2, 1}) == 0 && star) {
        const Rational t = r.pick({Rational(1, 2), Rational(1, 3), Rational(2, 3)});
        Ring<Rational> e;
        for (const auto& p : *star) e.push_back({c.x + t * (p.x - c.x), c.y + t * (p.y - c.y)});
        Ring<FT> hole = back(e);
        std::reverse(hole.begin(), hole.end());
        holes.push_back(std::move(hole));
      } else {
        holes.push_back(free_ring(r.consume_in_range(3, 6)));
      }
    }
    if (r.consume_bool()) std::reverse(outer.begin(), outer.end());
    out.emplace_back(std::move(outer), std::move(holes));
  }
  return out;
}

}  // namespace clipkit::testing
