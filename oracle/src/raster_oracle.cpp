// CGAL-backed exact raster coverage: arrangement faces with winding numbers,
// point location, and a symbolic reading of the tie-rule perturbation. See
// raster_oracle.hpp for the contract.
#include "clipkit/oracle/raster_oracle.hpp"

// CGAL's arrangement handles downcast Arr_face to the arrangement's Face (a
// derived class that adds no members): formally UB, flagged by UBSan's vptr
// check, in CGAL's code and wherever a face handle is used. Exempt this
// translation unit's functions from that one check (see polygon_oracle.cpp and
// oracle/CMakeLists.txt); the pop is at the end of the file.
#if defined(__clang__)
#pragma clang diagnostic push
#pragma clang diagnostic ignored "-Wignored-attributes"  // (for already-defined std functions)
#pragma clang attribute push(__attribute__((no_sanitize("vptr"))), apply_to = function)
#endif
#include <CGAL/Arr_batched_point_location.h>
#include <CGAL/Arr_curve_data_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_point_location_result.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arr_walk_along_line_point_location.h>
#include <CGAL/Arrangement_2.h>

#include "cgal_exact.hpp"
#include "overlap_free.hpp"

#include <algorithm>
#include <climits>
#include <cstddef>
#include <iterator>
#include <stdexcept>
#include <utility>

namespace clipkit::oracle {
namespace {

using cgal::EK;
using cgal::P2;
using cgal::Q;
using raster::TieRule;

using SegTraits = CGAL::Arr_segment_traits_2<EK>;
// Each curve is a piece of overlap_free (no two share more than a point:
// overlap_free.hpp says why) and carries the piece's signed multiplicity:
// the number of input segments on it running left to right minus those
// running right to left.
using Traits = CGAL::Arr_curve_data_traits_2<SegTraits, int>;
using Dcel = CGAL::Arr_face_extended_dcel<Traits, int>;  // face data: winding number
using Arr = CGAL::Arrangement_2<Traits, Dcel>;
using Segment = Traits::Curve_2;
using Location = CGAL::Arr_point_location_result<Arr>::Type;

// The point with canonical coordinates (a caller's mpq_class(n, d) need not
// be reduced, and CGAL's comparisons assume it is).
P2 to_p(const Point2<Rational>& p) {
  Rational x = p.x, y = p.y;
  x.canonicalize();
  y.canonicalize();
  return cgal::to_p({x, y});
}

constexpr int kMaxSide = 4096;
constexpr int kUnset = INT_MIN;

void check_size(int width, int height) {
  if (width < 1 || width > kMaxSide || height < 1 || height > kMaxSide)
    throw std::invalid_argument("raster oracle: width and height must be in [1, 4096]");
}

// The signed number of input segments on the edge of halfedge h: +1 for each
// segment running the same way as h, -1 for each running against it. The
// face on h's left winds that much more than the face on its right.
int signed_multiplicity(Arr::Halfedge_const_handle h) {
  const int m = h->curve().data();  // for the left-to-right direction
  return h->direction() == CGAL::ARR_LEFT_TO_RIGHT ? m : -m;
}

// The arrangement of all ring edges, each face carrying its winding number.
class WindingArrangement {
 public:
  explicit WindingArrangement(const std::vector<Ring<Rational>>& rings) {
    std::vector<std::pair<Point2<Rational>, Point2<Rational>>> segments;
    for (const auto& r : rings) {
      for (std::size_t i = 0; i < r.size(); ++i) {
        const P2 a = to_p(r[i]);
        const P2 b = to_p(r[(i + 1) % r.size()]);
        if (a == b) continue;  // zero-length: no crossing, no winding
        segments.emplace_back(cgal::from_p(a), cgal::from_p(b));
        extend_bounds(a);
      }
    }
    const OverlapFreeSegments pieces = overlap_free(segments);
    const auto curves = piece_curves<Segment>(pieces, [&](const OverlapFreePiece& p, std::size_t) {
      int m = 0;
      for (std::size_t k = p.first; k < p.last; ++k) m += pieces.covers[k].forward ? 1 : -1;
      return Segment(SegTraits::Curve_2(cgal::to_p(p.a), cgal::to_p(p.b)), m);
    });
    CGAL::insert(arr_, curves.begin(), curves.end());
    assign_windings();
  }

  const Arr& arrangement() const { return arr_; }

  // Whether p may lie off the unbounded face: inside the closed bounding box
  // of the edges.
  bool may_be_bounded(const P2& p) const {
    return have_bounds_ && p.x() >= lo_.x() && p.x() <= hi_.x() && p.y() >= lo_.y() &&
           p.y() <= hi_.y();
  }

  // The winding number of s' for a sample p located at `loc`.
  int winding_of(const Location& loc, TieRule tie) const {
    if (const auto* f = boost::get<Arr::Face_const_handle>(&loc)) return (*f)->data();
    if (const auto* h = boost::get<Arr::Halfedge_const_handle>(&loc)) return on_edge(*h, tie);
    if (const auto* v = boost::get<Arr::Vertex_const_handle>(&loc)) return at_vertex(*v, tie);
    throw std::logic_error("raster oracle: empty point-location result");
  }

 private:
  void extend_bounds(const P2& p) {
    if (!have_bounds_) {
      lo_ = hi_ = p;
      have_bounds_ = true;
      return;
    }
    lo_ = P2(CGAL::min(lo_.x(), p.x()), CGAL::min(lo_.y(), p.y()));
    hi_ = P2(CGAL::max(hi_.x(), p.x()), CGAL::max(hi_.y(), p.y()));
  }

  // Breadth-first search over faces from the unbounded face, across every
  // halfedge of every boundary component (outer and inner CCBs).
  void assign_windings() {
    for (auto f = arr_.faces_begin(); f != arr_.faces_end(); ++f) f->set_data(kUnset);
    std::vector<Arr::Face_handle> queue{arr_.unbounded_face()};
    arr_.unbounded_face()->set_data(0);
    auto cross_ccb = [&](Arr::Ccb_halfedge_circulator first, int w) {
      auto c = first;
      do {
        const Arr::Halfedge_handle h = c;
        const int w_right = w - signed_multiplicity(h);
        const Arr::Face_handle g = h->twin()->face();
        if (g->data() == kUnset) {
          g->set_data(w_right);
          queue.push_back(g);
        } else if (g->data() != w_right) {
          throw std::logic_error("raster oracle: inconsistent winding numbers");
        }
      } while (++c != first);
    };
    for (std::size_t qi = 0; qi < queue.size(); ++qi) {
      const Arr::Face_handle f = queue[qi];
      const int w = f->data();
      if (!f->is_unbounded()) cross_ccb(f->outer_ccb(), w);
      for (auto ic = f->inner_ccbs_begin(); ic != f->inner_ccbs_end(); ++ic) cross_ccb(*ic, w);
    }
    if (queue.size() != arr_.number_of_faces())
      throw std::logic_error("raster oracle: face search missed faces");
  }

  // The sample is inside the edge of h. s' = s + eps * d, d = (1, sigma * eps)
  // (sigma = +1 for bottom_left, -1 for top_left), lies left of h iff
  // cross(u, d) = u.x * sigma * eps - u.y > 0 for u = target - source: for a
  // non-horizontal edge iff u.y < 0 (h runs downwards; a vertical edge thus
  // sends s' to its right), for a horizontal one iff sigma * u.x > 0.
  static int on_edge(Arr::Halfedge_const_handle h, TieRule tie) {
    const P2& a = h->source()->point();
    const P2& b = h->target()->point();
    bool left = false;
    const CGAL::Comparison_result cy = CGAL::compare(a.y(), b.y());
    if (cy != CGAL::EQUAL) {
      left = cy == CGAL::LARGER;  // runs downwards
    } else {
      const bool runs_right = CGAL::compare(a.x(), b.x()) == CGAL::SMALLER;
      left = runs_right == (tie == TieRule::bottom_left);
    }
    return (left ? h->face() : h->twin()->face())->data();
  }

  // Angular rank of the ray from v to w (w != v) for the tie rule: the rays
  // around the vertex are ordered by (rank, counter-clockwise angle within
  // the rank), and the ray just clockwise of d is the greatest. Rank 0 is
  // the half-open upper half plane of directions [0, pi), rank 1 the lower
  // [pi, 2 pi). For bottom_left, d sits just above +x, so a ray exactly
  // along +x is the one just clockwise of d: it gets rank 2, above all.
  // For top_left, d sits just below +x, and a ray along +x is the last one
  // reached turning clockwise from d: it keeps its angle 0 (rank 0).
  static int rank(const P2& v, const P2& w, TieRule tie) {
    const CGAL::Comparison_result cy = CGAL::compare(w.y(), v.y());
    if (cy == CGAL::EQUAL && CGAL::compare(w.x(), v.x()) == CGAL::LARGER)
      return tie == TieRule::bottom_left ? 2 : 0;
    return cy == CGAL::LARGER ? 0 : 1;  // a ray along -x (angle pi) is in the lower half
  }

  // The sample is the vertex v. s' = v + eps * d lies in the wedge between
  // the ray just clockwise of d and the next ray counter-clockwise, which is
  // the face on the left of the outgoing halfedge along the former.
  static int at_vertex(Arr::Vertex_const_handle v, TieRule tie) {
    if (v->is_isolated()) return v->face()->data();  // not produced by segments
    const P2& p = v->point();
    Arr::Halfedge_const_handle best;
    int best_rank = -1;
    auto c = v->incident_halfedges();  // halfedges whose target is v
    const auto first = c;
    do {
      const Arr::Halfedge_const_handle out = c->twin();  // source v
      const P2& w = out->target()->point();
      const int r = rank(p, w, tie);
      // Same rank: the counter-clockwise later ray is greater; two rays of
      // one rank are never collinear (distinct edges, within a half plane).
      if (r > best_rank ||
          (r == best_rank && CGAL::orientation(p, best->target()->point(), w) == CGAL::LEFT_TURN)) {
        best = out;
        best_rank = r;
      }
    } while (++c != first);
    return best->face()->data();
  }

  Arr arr_;
  bool have_bounds_ = false;
  P2 lo_, hi_;
};

// floor(q) for a pixel-centre coordinate (i + 1/2 with |i| <= 4096).
long floor_of(const Q& q) {
  mpz_t z;
  mpz_init(z);
  mpz_fdiv_q(z, mpq_numref(q.mpq()), mpq_denref(q.mpq()));
  const long r = mpz_get_si(z);
  mpz_clear(z);
  return r;
}

}  // namespace

int perturbed_winding(const std::vector<Ring<Rational>>& rings, const Point2<Rational>& sample,
                      raster::TieRule tie) {
  const WindingArrangement wa(rings);
  const P2 p = to_p(sample);
  if (!wa.may_be_bounded(p)) return 0;
  const CGAL::Arr_walk_along_line_point_location<Arr> pl(wa.arrangement());
  return wa.winding_of(pl.locate(p), tie);
}

std::vector<int> perturbed_windings(const std::vector<Ring<Rational>>& rings, int width, int height,
                                    raster::TieRule tie) {
  check_size(width, height);
  std::vector<int> out(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  const WindingArrangement wa(rings);
  // Samples outside the bounding box of the edges are in the unbounded face
  // (winding 0, the initial value); the rest are located in batches of
  // whole rows, one sweep of the arrangement per batch, to bound memory.
  const int rows_per_batch = std::max(1, (1 << 16) / width);
  std::vector<P2> samples;
  std::vector<std::pair<P2, Location>> located;
  for (int j0 = 0; j0 < height; j0 += rows_per_batch) {
    const int j1 = std::min(height, j0 + rows_per_batch);
    samples.clear();
    for (int j = j0; j < j1; ++j) {
      const Q y = Q(2 * j + 1) / Q(2);
      for (int i = 0; i < width; ++i) {
        P2 p(Q(2 * i + 1) / Q(2), y);
        if (wa.may_be_bounded(p)) samples.push_back(std::move(p));
      }
    }
    if (samples.empty()) continue;
    located.clear();
    located.reserve(samples.size());
    CGAL::locate(wa.arrangement(), samples.begin(), samples.end(), std::back_inserter(located));
    if (located.size() != samples.size())
      throw std::logic_error("raster oracle: batched point location lost samples");
    for (const auto& [p, loc] : located) {
      const long i = floor_of(p.x());
      const long j = floor_of(p.y());
      if (i < 0 || i >= width || j < j0 || j >= j1)
        throw std::logic_error("raster oracle: located sample outside the batch");
      out[static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
          static_cast<std::size_t>(i)] = wa.winding_of(loc, tie);
    }
  }
  return out;
}

raster::CoverageMask exact_coverage(const std::vector<Ring<Rational>>& rings, int width, int height,
                                    raster::FillRule rule, raster::TieRule tie) {
  const std::vector<int> w = perturbed_windings(rings, width, height, tie);
  raster::CoverageMask mask(w.size(), 0);
  for (std::size_t k = 0; k < w.size(); ++k) mask[k] = raster::fills(rule, w[k]) ? 1 : 0;
  return mask;
}

}  // namespace clipkit::oracle

#if defined(__clang__)
#pragma clang attribute pop
#pragma clang diagnostic pop
#endif
