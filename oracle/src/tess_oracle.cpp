// CGAL-backed reference tessellation. See tess_oracle.hpp for the contract.
#include "clipkit/oracle/tess_oracle.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "cgal_exact.hpp"
#include "magnitude.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace clipkit::oracle {
namespace {

// The lazy exact kernel: interval-filtered predicates, exact constructions
// (the intersection points) evaluated in rationals when a coordinate is asked
// for. Its predicates are exact, so every decision below is.
using K = CGAL::Epeck;
using ET = CGAL::Epeck_ft;  // the exact number type behind K::FT (mpq_class or Gmpq)
using Pt = K::Point_2;

struct FaceInfo {
  long winding = 0;
  bool filled = false;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K>;
using Fb =
    CGAL::Triangulation_face_base_with_info_2<FaceInfo, K,
                                              CGAL::Constrained_triangulation_face_base_2<K>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_intersections_tag>;
using Cdtp = CGAL::Constrained_triangulation_plus_2<Cdt>;

using cgal::from_exact;
using cgal::to_exact;

Pt to_pt(const Point2<Rational>& p) {
  return Pt(K::FT(to_exact<ET>(p.x)), K::FT(to_exact<ET>(p.y)));
}

Point2<Rational> exact_point(const Pt& p) {
  return {from_exact(CGAL::exact(p.x())), from_exact(CGAL::exact(p.y()))};
}

// The input edges, directed as in their rings, bucketed by y for the
// crossing count. A bucket index is a monotone function of a double (a
// rounded subtraction and division by positive constants, then floor), and
// an edge is listed in every bucket from that of the lower end of its
// y-interval (CGAL's certified interval of each endpoint) to that of the
// upper end. A point whose exact y lies in an edge's exact y-span has an
// interval whose bucket range overlaps the edge's, so the query reads the
// buckets of its own interval and counts an edge only in the first bucket
// both share: each candidate edge exactly once, whatever the rounding.
//
// The tests are filtered: first in interval arithmetic on the certified
// intervals (CGAL::Interval_nt, one rounding-mode switch per query instead of
// one per predicate, which is what made the lazy kernel's own filter slow
// here: ~10^8 tests on random1000), and only when an interval result is
// uncertain, exactly (the lazy kernel's predicate on the exact points).
class WindingCounter {
 public:
  explicit WindingCounter(std::vector<std::array<Pt, 2>> edges) : edges_(std::move(edges)) {
    std::vector<std::pair<double, double>> span(edges_.size());
    iedges_.resize(edges_.size());
    double y0 = 0, y1 = 0;
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      const auto& [a, b] = edges_[e];
      iedges_[e] = {I(CGAL::to_interval(a.x())), I(CGAL::to_interval(a.y())),
                    I(CGAL::to_interval(b.x())), I(CGAL::to_interval(b.y()))};
      const IEdge& ie = iedges_[e];
      span[e] = {std::min(ie.ay.inf(), ie.by.inf()), std::max(ie.ay.sup(), ie.by.sup())};
      y0 = e == 0 ? span[e].first : std::min(y0, span[e].first);
      y1 = e == 0 ? span[e].second : std::max(y1, span[e].second);
    }
    y0_ = y0;
    // About one bucket per edge (at most 2^16), so that short edges (a fine
    // polygon) land in one or two buckets each; but with edges spanning
    // L = sum of y-spans / (y1 - y0) rows on average (L is what a horizontal
    // line meets, the cost of a query whatever the buckets), at most
    // 32 E / L buckets, which keeps the lists at E + B L <= 33 E entries.
    double spans = 0;
    for (const auto& [lo, hi] : span) spans += hi - lo;
    double b = static_cast<double>(std::min<std::size_t>(edges_.size(), std::size_t{1} << 16));
    if (spans > 0) b = std::min(b, 32 * static_cast<double>(edges_.size()) * (y1 - y0) / spans);
    buckets_ = b >= 1 ? static_cast<std::size_t>(b) : 1;
    h_ = (y1 - y0) / static_cast<double>(buckets_);
    // Coordinates beyond the double range, or all y equal: one bucket.
    if (!(std::isfinite(y0) && std::isfinite(y1) && std::isfinite(h_) && h_ > 0)) buckets_ = 1;
    first_.resize(edges_.size());
    std::vector<std::size_t> count(buckets_ + 1, 0);
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      first_[e] = bucket(span[e].first);
      for (std::size_t k = first_[e], k1 = bucket(span[e].second); k <= k1; ++k) ++count[k + 1];
    }
    for (std::size_t k = 0; k < buckets_; ++k) count[k + 1] += count[k];
    start_ = count;
    ids_.resize(count[buckets_]);
    for (std::size_t e = 0; e < edges_.size(); ++e)
      for (std::size_t k = first_[e], k1 = bucket(span[e].second); k <= k1; ++k)
        ids_[count[k]++] = static_cast<std::uint32_t>(e);
  }

  // Winding number of the centroid of triangle (t0, t1, t2), which must not
  // lie on any input edge: the signed number of edges crossing the ray from
  // it to the right. An edge counts when exactly one endpoint is strictly
  // above the point (half-open, so a ray through a vertex counts the two
  // edges there once between them) and the point is strictly to its left
  // (upward edge, +1) or right (downward edge, -1).
  long centroid_winding(const Pt& t0, const Pt& t1, const Pt& t2) const {
    std::optional<Pt> c;  // the exact centroid, built on the first uncertain test
    const auto centroid = [&]() -> const Pt& {
      if (!c) c = CGAL::centroid(t0, t1, t2);
      return *c;
    };
    I px, py;
    {
      const I::Protector upward;  // interval arithmetic: rounding towards +infinity
      px = (I(CGAL::to_interval(t0.x())) + I(CGAL::to_interval(t1.x())) +
            I(CGAL::to_interval(t2.x()))) /
           I(3);
      py = (I(CGAL::to_interval(t0.y())) + I(CGAL::to_interval(t1.y())) +
            I(CGAL::to_interval(t2.y()))) /
           I(3);
    }
    // In the default rounding mode, as the edges' buckets were: the same
    // monotone function on both sides.
    const std::size_t q0 = bucket(py.inf()), q1 = bucket(py.sup());
    const I::Protector upward;
    long w = 0;
    for (std::size_t k = q0; k <= q1; ++k)
      for (std::size_t i = start_[k]; i < start_[k + 1]; ++i) {
        const std::uint32_t e = ids_[i];
        if (std::max(q0, first_[e]) != k) continue;  // counted in an earlier bucket
        const IEdge& ie = iedges_[e];
        const bool a_above = above(ie.ay > py, edges_[e][0], centroid);
        const bool b_above = above(ie.by > py, edges_[e][1], centroid);
        if (a_above == b_above) continue;
        CGAL::Sign o = CGAL::ZERO;
        const CGAL::Uncertain<CGAL::Sign> io =
            CGAL::sign((ie.bx - ie.ax) * (py - ie.ay) - (ie.by - ie.ay) * (px - ie.ax));
        if (CGAL::is_certain(io)) {
          o = CGAL::get_certain(io);
        } else {
          const Exact nearest;
          o = CGAL::orientation(edges_[e][0], edges_[e][1], centroid());
        }
        if (o == CGAL::ZERO)
          throw std::logic_error("tess oracle: a face centroid lies on an input edge");
        if (b_above && o == CGAL::POSITIVE) ++w;  // upward edge, centroid on its left
        if (a_above && o == CGAL::NEGATIVE) --w;  // downward edge, centroid on its right
      }
    return w;
  }

 private:
  using I = CGAL::Interval_nt<false>;  // unprotected: the caller sets the rounding mode
  struct IEdge {
    I ax, ay, bx, by;
  };
  // Back to round-to-nearest around an exact fallback (the lazy kernel
  // expects it, and sets its own mode for its filter).
  struct Exact {
    CGAL::Protect_FPU_rounding<true> mode{CGAL_FE_TONEAREST};
  };

  // v.y > centroid.y: the interval answer if certain, else exact.
  template <class Centroid>
  static bool above(CGAL::Uncertain<bool> u, const Pt& v, const Centroid& centroid) {
    if (CGAL::is_certain(u)) return CGAL::get_certain(u);
    const Exact nearest;
    return CGAL::compare(v.y(), centroid().y()) == CGAL::LARGER;
  }

  std::size_t bucket(double v) const {
    if (buckets_ == 1) return 0;
    const double t = std::floor((v - y0_) / h_);
    if (!(t > 0)) return 0;
    if (t >= static_cast<double>(buckets_ - 1)) return buckets_ - 1;
    return static_cast<std::size_t>(t);
  }

  std::vector<std::array<Pt, 2>> edges_;  // lazy exact points, for the exact fallback
  std::vector<IEdge> iedges_;             // their certified intervals
  double y0_ = 0, h_ = 1;
  std::size_t buckets_ = 1;
  std::vector<std::size_t> first_;  // first bucket of each edge
  std::vector<std::size_t> start_;  // bucket k holds ids_[start_[k] .. start_[k + 1])
  std::vector<std::uint32_t> ids_;
};

}  // namespace

TessReference reference_tessellation(const std::vector<Ring<Rational>>& rings, FillRule rule) {
  // Magnitudes beyond Epeck's interval filters: scaled by 2^-s and back
  // (magnitude.hpp); the triangle count does not change.
  if (const long s = detail::scale_shift({&rings}); s > 0) {
    TessReference r = reference_tessellation(detail::scaled(rings, -s), rule);
    detail::scale(r.area, 2 * s);
    for (auto& seg : r.boundary)
      for (auto& q : seg) detail::scale(q, s);
    return r;
  }
  // Input points (repeats included: CGAL merges them into one vertex) and
  // edges as index pairs; zero-length edges carry no winding and are dropped.
  std::vector<Pt> points;
  std::vector<std::pair<std::size_t, std::size_t>> constraints;
  std::vector<std::array<Pt, 2>> edges;
  for (const auto& r : rings) {
    const std::size_t base = points.size();
    for (const auto& p : r) points.push_back(to_pt(p));
    for (std::size_t i = 0; i < r.size(); ++i) {
      const std::size_t j = (i + 1) % r.size();
      if (r[i] == r[j]) continue;
      constraints.emplace_back(base + i, base + j);
      edges.push_back({points[base + i], points[base + j]});
    }
  }
  TessReference out;
  out.area = 0;
  if (constraints.empty()) return out;

  Cdtp cdt;
  cdt.insert_constraints(points.begin(), points.end(), constraints.begin(), constraints.end());
  if (cdt.dimension() < 2) return out;  // all collinear: no area

  // Exact coordinates of every vertex (input points and crossings), once.
  std::vector<Point2<Rational>> exact;
  exact.reserve(cdt.number_of_vertices());
  for (auto v : cdt.finite_vertex_handles()) {
    v->info() = exact.size();
    exact.push_back(exact_point(v->point()));
  }

  const WindingCounter counter(std::move(edges));
  Rational twice_area = 0;
  for (auto f : cdt.finite_face_handles()) {
    f->info().winding = counter.centroid_winding(f->vertex(0)->point(), f->vertex(1)->point(),
                                                 f->vertex(2)->point());
    f->info().filled = fills(rule, static_cast<int>(f->info().winding));
    if (!f->info().filled) continue;
    ++out.triangles;
    const Point2<Rational>& a = exact[f->vertex(0)->info()];
    const Point2<Rational>& b = exact[f->vertex(1)->info()];
    const Point2<Rational>& d = exact[f->vertex(2)->info()];
    twice_area += (b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x);
  }
  out.area = twice_area / 2;

  // Boundary, and the consistency check: the outside (infinite faces) winds
  // 0, and the winding number changes only across constrained edges.
  const auto info = [&](Cdtp::Face_handle f) {
    return cdt.is_infinite(f) ? FaceInfo{} : f->info();
  };
  for (const auto& e : cdt.finite_edges()) {
    const FaceInfo fi = info(e.first);
    const FaceInfo gi = info(e.first->neighbor(e.second));
    if (!cdt.is_constrained(e)) {
      if (fi.winding != gi.winding)
        throw std::logic_error("tess oracle: winding number changes across an unconstrained edge");
      continue;
    }
    if (fi.filled == gi.filled) continue;
    out.boundary.push_back({exact[e.first->vertex(Cdtp::cw(e.second))->info()],
                            exact[e.first->vertex(Cdtp::ccw(e.second))->info()]});
  }
  return out;
}

}  // namespace clipkit::oracle
