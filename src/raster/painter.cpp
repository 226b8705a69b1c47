// Depth sort (include/clipkit/raster/painter.hpp): Newell, Newell and Sancha's
// list-priority algorithm with exact tests, exact splitting, and the painting
// of the pieces with draw_triangles' colours.
#include "clipkit/raster/painter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "clipkit/core/error.hpp"
#include "clipkit/core/kernel.hpp"
#include "clipkit/core/polygon.hpp"
#include "clipkit/raster/fill.hpp"

namespace clipkit::raster {

namespace {

using i128 = clipkit::int128;

// ---- filtered exact signs ---------------------------------------------------
//
// A rational coordinate is carried with its nearest double. When every double
// of an expression is 0 exactly where the rational is, and otherwise of
// magnitude in [2^-200, 2^200] (`ok`), the expressions below neither overflow
// nor underflow into the subnormals (a nonzero difference of such doubles is at
// least 2^-253, a product of three at least 2^-759), so every operation has
// relative error at most u = 2^-53 and the forward bounds hold:
//   orient2d  (b.x - a.x)(c.y - a.y) - (b.y - a.y)(c.x - a.x) with each input
//             rounded once: |error| <= 6.001u ((|b.x| + |a.x|)(|c.y| + |a.y|)
//             + (|b.y| + |a.y|)(|c.x| + |a.x|)) (a difference of rounded inputs
//             errs by <= 2.0001u (|p| + |q|), a product of two by <= 5.0004u
//             A1 A2, the final difference adds u |result|);
//   plane     det(p1 - p0, p2 - p0, v - p0) = sum_k (v_k - p0_k) C_k, the
//             cofactors C_k (2x2 determinants, each within 6.001u P_k of its
//             permanent P_k as above) computed once per plane: |error| <=
//             6.001u sum_k A_k (|C_k| + P_k), A_k = |v_k| + |p0_k|.
// The bounds are evaluated in double with kErrCoeff = 1e-15 > 9u instead of
// 6.001u, which covers the rounding of the bound itself. A sign the bound does
// not settle is computed in GMP rationals.
constexpr double kErrCoeff = 1e-15;
constexpr double kFilterMax = 0x1p200, kFilterMin = 0x1p-200;

bool filter_range(double d, const Rational& r) {
  if (sgn(r) == 0) return d == 0;
  const double a = std::fabs(d);
  return a >= kFilterMin && a <= kFilterMax;
}

int sign_of(const Rational& r) {
  const int s = sgn(r);
  return (s > 0) - (s < 0);
}

constexpr std::uint32_t kNoPlane = std::numeric_limits<std::uint32_t>::max();

struct Vert {
  Point3R p;
  std::array<double, 3> d{};  // nearest doubles
  bool ok = false;            // the filters apply (see above)
  // Planes the vertex lies on exactly, whose side tests would otherwise go
  // to rationals every time: for a split's new vertex, the cutting plane and
  // a plane its edge lay in (both ends on it: an earlier cut's edge).
  std::array<std::uint32_t, 2> on_plane{kNoPlane, kNoPlane};
  bool on(std::uint32_t plane) const { return on_plane[0] == plane || on_plane[1] == plane; }
};

Vert make_vert(Point3R p) {
  Vert v;
  v.ok = true;
  for (int k = 0; k < 3; ++k) {
    v.d[k] = round_to_double(p[k]);
    v.ok = v.ok && filter_range(v.d[k], p[k]);
  }
  v.p = std::move(p);
  return v;
}

// Compares coordinate k of a and b: rounding to double is monotone, so
// doubles that differ decide; equal doubles are equal values when both are
// exact (`exact`), and are compared as rationals otherwise.
int compare_coord(const Vert& a, const Vert& b, int k, bool exact) {
  if (a.d[k] < b.d[k]) return -1;
  if (a.d[k] > b.d[k]) return 1;
  if (exact) return 0;
  const int c = mpq_cmp(a.p[k].get_mpq_t(), b.p[k].get_mpq_t());
  return (c > 0) - (c < 0);
}

// Sign of orient(a, b, c) in (x, y): > 0 counter-clockwise.
int orient_xy(const Vert& a, const Vert& b, const Vert& c) {
  if (a.ok && b.ok && c.ok) {
    const double l = (b.d[0] - a.d[0]) * (c.d[1] - a.d[1]);
    const double r = (b.d[1] - a.d[1]) * (c.d[0] - a.d[0]);
    const double det = l - r;
    const double m =
        (std::fabs(b.d[0]) + std::fabs(a.d[0])) * (std::fabs(c.d[1]) + std::fabs(a.d[1])) +
        (std::fabs(b.d[1]) + std::fabs(a.d[1])) * (std::fabs(c.d[0]) + std::fabs(a.d[0]));
    const double bound = kErrCoeff * m;
    if (det > bound) return 1;
    if (det < -bound) return -1;
    if (m == 0) return 0;
  }
  const Rational det =
      (b.p[0] - a.p[0]) * (c.p[1] - a.p[1]) - (b.p[1] - a.p[1]) * (c.p[0] - a.p[0]);
  return sign_of(det);
}

// ---- polygons and planes -------------------------------------------------------

struct Poly {
  std::vector<Vert> v;                // convex, no two consecutive equal
  std::array<std::uint32_t, 3> lo{};  // the vertex with the least x, y, z
  std::array<std::uint32_t, 3> hi{};  // and the greatest
  std::uint32_t source = 0;
  std::uint32_t plane = 0;  // index into the planes (one per source)
  int orient = 0;           // sign of the (x, y) area
  bool whole = true;        // not split
  bool exact = false;       // every vertex double is its exact value
  bool flat = false;        // constant depth: z_min == z_max

  const Vert& lo_vert(int k) const { return v[lo[k]]; }
  const Vert& hi_vert(int k) const { return v[hi[k]]; }
};

void compute_extents(Poly& p) {
  for (int k = 0; k < 3; ++k) {
    std::uint32_t lo = 0, hi = 0;
    for (std::uint32_t i = 1; i < p.v.size(); ++i) {
      if (compare_coord(p.v[i], p.v[lo], k, p.exact) < 0) lo = i;
      if (compare_coord(p.v[i], p.v[hi], k, p.exact) > 0) hi = i;
    }
    p.lo[k] = lo;
    p.hi[k] = hi;
  }
  p.flat = compare_coord(p.lo_vert(2), p.hi_vert(2), 2, p.exact) == 0;
}

// The plane of a polygon through three of its vertices (vi, not collinear in
// (x, y)): the double data of the filter, and the exact cofactors on demand.
struct Plane {
  std::uint32_t poly = 0;  // the polygon whose vertices vi span it (never destroyed)
  std::array<std::uint32_t, 3> vi{};
  int orient = 0;  // sign of orient_xy of the three
  bool ok = false;
  std::array<double, 3> o{};          // vertex vi[0]
  std::array<double, 3> c{}, perm{};  // cofactors of det(p1 - p0, p2 - p0, .), their permanents
  mutable std::unique_ptr<std::array<Rational, 3>> exact;
};

// Axis pairs (y, z), (z, x), (x, y) of the cofactors C_x, C_y, C_z.
constexpr int kCofA[3] = {1, 2, 0}, kCofB[3] = {2, 0, 1};

Plane make_plane(const Poly& src, std::uint32_t poly, std::array<std::uint32_t, 3> vi, int orient) {
  const Vert &a = src.v[vi[0]], &b = src.v[vi[1]], &c = src.v[vi[2]];
  Plane pl;
  pl.poly = poly;
  pl.vi = vi;
  pl.orient = orient;
  pl.ok = a.ok && b.ok && c.ok;
  pl.o = a.d;
  for (int k = 0; k < 3; ++k) {
    const int i = kCofA[k], j = kCofB[k];
    pl.c[k] = (b.d[i] - a.d[i]) * (c.d[j] - a.d[j]) - (b.d[j] - a.d[j]) * (c.d[i] - a.d[i]);
    pl.perm[k] = (std::fabs(b.d[i]) + std::fabs(a.d[i])) * (std::fabs(c.d[j]) + std::fabs(a.d[j])) +
                 (std::fabs(b.d[j]) + std::fabs(a.d[j])) * (std::fabs(c.d[i]) + std::fabs(a.d[i]));
  }
  return pl;
}

// det(p1 - p0, p2 - p0, v - p0) exactly = D (z_v - z_plane(x_v, y_v)), D the
// (x, y) orientation determinant of p0 p1 p2. src holds the plane's vertices.
Rational plane_det(const Vert& v, const Plane& pl, const Poly& src) {
  const Point3R& a = src.v[pl.vi[0]].p;
  if (!pl.exact) {
    const Point3R &b = src.v[pl.vi[1]].p, &c = src.v[pl.vi[2]].p;
    auto ce = std::make_unique<std::array<Rational, 3>>();
    for (int k = 0; k < 3; ++k) {
      const int i = kCofA[k], j = kCofB[k];
      (*ce)[k] = (b[i] - a[i]) * (c[j] - a[j]) - (b[j] - a[j]) * (c[i] - a[i]);
    }
    pl.exact = std::move(ce);
  }
  const auto& ce = *pl.exact;
  return (v.p[0] - a[0]) * ce[0] + (v.p[1] - a[1]) * ce[1] + (v.p[2] - a[2]) * ce[2];
}

// +1: v is strictly on the far side of the plane (larger z), -1 near, 0 on it.
int depth_side(const Vert& v, const Plane& pl, const Poly& src) {
  if (v.ok && pl.ok) {
    double t = 0, m = 0;
    for (int k = 0; k < 3; ++k) {
      t += (v.d[k] - pl.o[k]) * pl.c[k];
      m += (std::fabs(v.d[k]) + std::fabs(pl.o[k])) * (std::fabs(pl.c[k]) + pl.perm[k]);
    }
    const double bound = kErrCoeff * m;
    if (t > bound) return pl.orient;
    if (t < -bound) return -pl.orient;
    if (m == 0) return 0;
  }
  return pl.orient * sign_of(plane_det(v, pl, src));
}

// ---- screen-space bins -----------------------------------------------------------
//
// A uniform grid over the input's (x, y) extent. Each piece is registered in
// every cell its double bounding box meets. The cell of a coordinate is
// floor((x - x0) * scale), clamped: monotone in x (each step rounds
// monotonically), so two pieces whose exact boxes overlap with positive
// length on both axes (then their double boxes overlap or touch) share a
// cell. Cells hold singly linked lists of piece ids in one node pool; the
// nodes of pieces that are gone are unlinked while a list is walked and
// reused.
class BinGrid {
 public:
  using Box = std::array<double, 3>;

  // Sizes the cells for these boxes: about the average box's width and
  // height, at most 2n + 16 cells.
  void size_for(std::span<const Box> lo, std::span<const Box> hi) {
    const std::size_t n = lo.size();
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    double sum_w = 0, sum_h = 0;
    for (std::size_t i = 0; i < n; ++i) {
      x0 = std::min(x0, lo[i][0]);
      y0 = std::min(y0, lo[i][1]);
      x1 = std::max(x1, hi[i][0]);
      y1 = std::max(y1, hi[i][1]);
      sum_w += hi[i][0] - lo[i][0];
      sum_h += hi[i][1] - lo[i][1];
    }
    if (n == 0) return;
    x0_ = x0;
    y0_ = y0;
    const double w = x1 - x0, h = y1 - y0;
    double nx = sum_w > 0 ? w / (sum_w / double(n)) : 1,
           ny = sum_h > 0 ? h / (sum_h / double(n)) : 1;
    nx = std::clamp(nx, 1.0, 4096.0);
    ny = std::clamp(ny, 1.0, 4096.0);
    const double cap = 2.0 * double(n) + 16;
    if (nx * ny > cap) {
      const double f = std::sqrt(cap / (nx * ny));
      nx = std::max(1.0, nx * f);
      ny = std::max(1.0, ny * f);
    }
    nx_ = static_cast<int>(nx);
    ny_ = static_cast<int>(ny);
    sx_ = w > 0 ? nx_ / w : 0;
    sy_ = h > 0 ? ny_ / h : 0;
    head_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), kNone);
    nodes_.clear();
    nodes_.reserve(4 * n);
    free_ = kNone;
  }

  void add(std::uint32_t id, const Box& lo, const Box& hi) {
    const int c0 = col(lo[0]), c1 = col(hi[0]), r0 = row(lo[1]), r1 = row(hi[1]);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) {
        std::uint32_t& head = head_[cell(c, r)];
        std::uint32_t node = free_;
        if (node != kNone) {
          free_ = nodes_[node].next;
          nodes_[node] = {id, head};
        } else {
          node = static_cast<std::uint32_t>(nodes_.size());
          nodes_.push_back({id, head});
        }
        head = node;
      }
  }

  std::size_t cells() const { return head_.size(); }
  std::size_t cells_met(const Box& lo, const Box& hi) const {
    return static_cast<std::size_t>(col(hi[0]) - col(lo[0]) + 1) *
           static_cast<std::size_t>(row(hi[1]) - row(lo[1]) + 1);
  }

  // visit(id) for every live id in the cells the box meets (an id once per
  // cell it is in); ids with alive(id) false are unlinked.
  template <class Alive, class Visit>
  void for_each_in(const Box& lo, const Box& hi, Alive alive, Visit visit) {
    const int c0 = col(lo[0]), c1 = col(hi[0]), r0 = row(lo[1]), r1 = row(hi[1]);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) {
        std::uint32_t* link = &head_[cell(c, r)];
        while (*link != kNone) {
          Node& nd = nodes_[*link];
          if (!alive(nd.id)) {
            const std::uint32_t dead = *link;
            *link = nd.next;
            nd.next = free_;
            free_ = dead;
            continue;
          }
          visit(nd.id);
          link = &nd.next;
        }
      }
  }

 private:
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  struct Node {
    std::uint32_t id, next;
  };
  int col(double x) const { return index(x, x0_, sx_, nx_); }
  int row(double y) const { return index(y, y0_, sy_, ny_); }
  static int index(double v, double v0, double scale, int n) {
    const double t = std::floor((v - v0) * scale);
    return t <= 0 ? 0 : (t >= n - 1 ? n - 1 : static_cast<int>(t));
  }
  std::size_t cell(int c, int r) const {
    return static_cast<std::size_t>(r) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(c);
  }

  double x0_ = 0, y0_ = 0, sx_ = 0, sy_ = 0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> head_{kNone};
  std::vector<Node> nodes_;
  std::uint32_t free_ = kNone;
};

// ---- the depth sort -----------------------------------------------------------------

class DepthSorter {
 public:
  DepthSorter(const char* who, std::vector<Poly> polys, std::vector<Plane> planes,
              DepthSortStats& stats, const DepthSortOptions& options)
      : who_(who), polys_(std::move(polys)), planes_(std::move(planes)), st_(stats) {
    // The pieces of a polygon are unions of the cells that the other m
    // planes' lines cut it into, at most 1 + m + m (m - 1) / 2, and every
    // split makes one more: a bound that only a bug could exceed (it turns
    // a broken termination argument into an error instead of a hang).
    const std::size_t m = planes_.empty() ? 0 : planes_.size() - 1;
    split_budget_ = polys_.size() * (m + m * (m - 1) / 2);
    use_grid_ = options.spatial_index;
    max_pieces_ = options.max_pieces != 0 ? options.max_pieces : 16 * st_.input + 65536;
    max_comparisons_ = options.max_comparisons != 0
                           ? options.max_comparisons
                           : 2048 * std::uint64_t{st_.input} + (std::uint64_t{1} << 28);
  }

  std::vector<PainterPiece> run();

 private:
  enum class Mark : std::uint8_t { listed, moved, gone };
  // Where a polygon's vertices are relative to a plane: some strictly far,
  // some strictly near (neither: it lies in the plane).
  struct Sides {
    bool far = false, near = false;
    bool coplanar() const { return !far && !near; }
  };
  // A list entry: the polygon and its extents as doubles (scanned in order).
  struct Entry {
    std::uint32_t id = 0;
    std::array<double, 3> lo{}, hi{};
  };

  Entry entry_of(std::uint32_t id) const;
  // How Q's z-extent meets P's: -1 Q is nowhere farther than P is anywhere
  // (nor is any later Q in list order), 0 they only touch and it cannot
  // matter, 1 they overlap: compare.
  int z_relation(const Entry& ep, const Entry& eq) const;
  // Compares head P with Q; true when Q blocks P (then the swap or split is
  // done).
  bool blocks(std::uint32_t p, const Entry& ep, const Entry& eq);
  // The candidates for head P from the bins, in list order, into cand_.
  void gather(std::uint32_t p, const Entry& ep);
  void add_piece(std::uint32_t id);
  // The list order: farthest z (max z) first; ties by id.
  bool farther_first(const Entry& a, const Entry& b) const;
  void sort_by_farthest_z();
  // The head P: the last moved polygon, or the farthest listed one (marked
  // as moved). False when every polygon is painted.
  bool next_head();
  // max_k(a) <= min_k(b): a lies (weakly) before b along axis k.
  bool before_on_axis(const Entry& a, const Entry& b, int k) const;
  Sides sides_of(const Poly& x, std::uint32_t plane) const;
  // Tests 1..5 in order; the first that shows P can be painted before Q, or 0.
  int first_passing_test(const Entry& ep, const Entry& eq, Sides& pq, Sides& qp) const;
  // Tests 3' and 4' (after 1..5 failed): Q can be painted before P.
  static bool reversed_test_passes(const Poly& p, const Poly& q, const Sides& pq, const Sides& qp);
  bool projections_disjoint(const Poly& a, const Poly& b) const;
  bool separated_by_an_edge_of(const Poly& a, const Poly& b) const;
  // Cuts polygon x by the plane of polygon y (x strictly straddles it).
  void split(std::uint32_t x, std::uint32_t y);
  // chain_[from ..] is a cycle: split one member by the plane of another.
  void split_cycle(std::size_t from);
  void output(std::uint32_t p);
  void insert_listed(std::uint32_t id);

  const char* who_;          // the public function, for messages
  std::vector<Poly> polys_;  // never shrinks: planes refer to vertices of the originals
  std::vector<Plane> planes_;
  std::vector<Mark> mark_;
  std::vector<Entry> order_;          // by farther_first; gone entries stay until compacted
  std::size_t first_ = 0;             // order_[.. first_) is gone
  std::size_t live_ = 0;              // listed or moved
  std::vector<std::uint32_t> chain_;  // the moved polygons, in order of moving; P last
  std::vector<std::uint32_t> out_;    // painting order
  std::size_t split_budget_ = 0;
  bool use_grid_ = true;
  std::size_t max_pieces_ = 0;
  std::uint64_t max_comparisons_ = 0;
  std::vector<Entry> entries_;  // by id
  BinGrid grid_;
  std::vector<std::uint32_t> stamp_;  // by id: the query that last saw it
  std::uint32_t query_ = 0;
  std::vector<Entry> cand_;
  DepthSortStats& st_;
};

DepthSorter::Entry DepthSorter::entry_of(std::uint32_t id) const {
  const Poly& p = polys_[id];
  Entry e;
  e.id = id;
  for (int k = 0; k < 3; ++k) {
    e.lo[k] = p.lo_vert(k).d[k];
    e.hi[k] = p.hi_vert(k).d[k];
  }
  return e;
}

bool DepthSorter::farther_first(const Entry& a, const Entry& b) const {
  if (a.hi[2] != b.hi[2]) return a.hi[2] > b.hi[2];
  const Poly &pa = polys_[a.id], &pb = polys_[b.id];
  const int c = compare_coord(pa.hi_vert(2), pb.hi_vert(2), 2, pa.exact && pb.exact);
  return c != 0 ? c > 0 : a.id < b.id;
}

void DepthSorter::sort_by_farthest_z() {
  const std::size_t n = polys_.size();
  entries_.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) entries_[i] = entry_of(i);
  order_ = entries_;
  std::sort(order_.begin(), order_.end(),
            [this](const Entry& a, const Entry& b) { return farther_first(a, b); });
  mark_.assign(n, Mark::listed);
  live_ = n;
  if (!use_grid_) return;
  std::vector<BinGrid::Box> lo(n), hi(n);
  for (std::size_t i = 0; i < n; ++i) {
    lo[i] = entries_[i].lo;
    hi[i] = entries_[i].hi;
  }
  grid_.size_for(lo, hi);
  stamp_.assign(n, 0);
  for (std::uint32_t i = 0; i < n; ++i) grid_.add(i, entries_[i].lo, entries_[i].hi);
}

void DepthSorter::add_piece(std::uint32_t id) {
  entries_.push_back(entry_of(id));
  mark_.push_back(Mark::listed);
  ++live_;
  if (use_grid_) {
    stamp_.push_back(0);
    grid_.add(id, entries_[id].lo, entries_[id].hi);
  }
  insert_listed(id);
}

int DepthSorter::z_relation(const Entry& ep, const Entry& eq) const {
  // Where the extents only touch, a tie is possible, and it matters (the
  // index rule) only for two polygons in one plane: both of constant depth.
  if (eq.hi[2] < ep.lo[2]) return -1;
  if (eq.hi[2] > ep.lo[2]) return 1;
  const Poly &pp = polys_[ep.id], &pq = polys_[eq.id];
  const int zc = compare_coord(pq.hi_vert(2), pp.lo_vert(2), 2, pq.exact && pp.exact);
  return zc != 0 ? zc : (pp.flat && pq.flat ? 1 : 0);
}

void DepthSorter::gather(std::uint32_t p, const Entry& ep) {
  cand_.clear();
  if (++query_ == 0) {  // wrapped: no stamp may look current
    std::fill(stamp_.begin(), stamp_.end(), 0);
    query_ = 1;
  }
  stamp_[p] = query_;
  grid_.for_each_in(
      ep.lo, ep.hi, [this](std::uint32_t q) { return mark_[q] != Mark::gone; },
      [&](std::uint32_t q) {
        if (stamp_[q] == query_) return;
        stamp_[q] = query_;
        const Entry& eq = entries_[q];
        if (z_relation(ep, eq) > 0) cand_.push_back(eq);
      });
  // A heap with the first in list order on top: the scan usually stops
  // after a few (linear set-up, log per candidate taken).
  std::make_heap(cand_.begin(), cand_.end(),
                 [this](const Entry& a, const Entry& b) { return farther_first(b, a); });
}

bool DepthSorter::blocks(std::uint32_t p, const Entry& ep, const Entry& eq) {
  if (++st_.comparisons > max_comparisons_)
    throw LimitExceeded(std::string(who_) + ": the depth order needs more than " +
                        std::to_string(max_comparisons_) +
                        " comparisons (DepthSortOptions::max_comparisons; default 2048 per "
                        "triangle + 2^28): the triangles overlap in depth and on screen too "
                        "often for the painter's algorithm; use the z-buffer or raise the limit");
  const std::uint32_t q = eq.id;
  Sides pq, qp;
  const int t = first_passing_test(ep, eq, pq, qp);
  if (t != 0) {
    ++st_.passed_by_test[static_cast<std::size_t>(t - 1)];
    return false;
  }
  if (!reversed_test_passes(polys_[p], polys_[q], pq, qp)) {
    split(p, q);  // P and Q each straddle the other's plane
  } else if (mark_[q] == Mark::listed) {
    mark_[q] = Mark::moved;  // Q moves ahead of P and becomes P
    chain_.push_back(q);
    ++st_.swaps;
  } else {
    const auto it = std::find(chain_.begin(), chain_.end(), q);
    split_cycle(static_cast<std::size_t>(it - chain_.begin()));
  }
  return true;
}

bool DepthSorter::next_head() {
  if (!chain_.empty()) return true;
  while (first_ < order_.size() && mark_[order_[first_].id] == Mark::gone) ++first_;
  if (first_ == order_.size()) return false;
  const std::uint32_t p = order_[first_].id;
  mark_[p] = Mark::moved;
  chain_.push_back(p);
  return true;
}

bool DepthSorter::before_on_axis(const Entry& a, const Entry& b, int k) const {
  if (a.hi[k] != b.lo[k]) return a.hi[k] < b.lo[k];
  const Poly &pa = polys_[a.id], &pb = polys_[b.id];
  return compare_coord(pa.hi_vert(k), pb.lo_vert(k), k, pa.exact && pb.exact) <= 0;
}

DepthSorter::Sides DepthSorter::sides_of(const Poly& x, std::uint32_t plane) const {
  Sides s;
  const Plane& pl = planes_[plane];
  const Poly& src = polys_[pl.poly];
  for (const Vert& v : x.v) {
    const int d = v.on(plane) ? 0 : depth_side(v, pl, src);
    s.far = s.far || d > 0;
    s.near = s.near || d < 0;
    if (s.far && s.near) break;
  }
  return s;
}

int DepthSorter::first_passing_test(const Entry& ep, const Entry& eq, Sides& pq, Sides& qp) const {
  // 1, 2: the extents are disjoint (touching included).
  if (before_on_axis(ep, eq, 0) || before_on_axis(eq, ep, 0)) return 1;
  if (before_on_axis(ep, eq, 1) || before_on_axis(eq, ep, 1)) return 2;
  const Poly &p = polys_[ep.id], &q = polys_[eq.id];
  // Pieces of one polygon tile it: their interiors are disjoint (test 5).
  if (p.plane == q.plane) return 5;
  pq = sides_of(p, q.plane);
  if (pq.coplanar()) {
    // One plane: the lower source index is painted last (it wins the tie).
    if (p.source > q.source) return 3;  // and test 4 is the same question
  } else {
    // 3: no vertex of P strictly nearer than Q's plane.
    if (!pq.near) return 3;
    // 4: no vertex of Q strictly farther than P's plane.
    qp = sides_of(q, p.plane);
    if (!qp.far) return 4;
  }
  // 5: the projections do not overlap.
  if (projections_disjoint(p, q)) return 5;
  return 0;
}

bool DepthSorter::reversed_test_passes(const Poly& p, const Poly& q, const Sides& pq,
                                       const Sides& qp) {
  if (pq.coplanar()) return q.source > p.source;
  // 3': Q behind P's plane; 4': P in front of Q's plane.
  return !qp.near || !pq.far;
}

// Exact separating axis for convex polygons: the interiors are disjoint iff
// an edge line of one has the other on its closed outer side (the edges of
// the Minkowski difference are parallel to theirs).
bool DepthSorter::projections_disjoint(const Poly& a, const Poly& b) const {
  return separated_by_an_edge_of(a, b) || separated_by_an_edge_of(b, a);
}

bool DepthSorter::separated_by_an_edge_of(const Poly& a, const Poly& b) const {
  const std::size_t n = a.v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vert& s = a.v[i];
    const Vert& t = a.v[i + 1 == n ? 0 : i + 1];
    bool outside = true;
    for (const Vert& r : b.v) {
      if (a.orient * orient_xy(s, t, r) > 0) {
        outside = false;
        break;
      }
    }
    if (outside) return true;
  }
  return false;
}

void DepthSorter::split(std::uint32_t x, std::uint32_t y) {
  if (st_.splits == split_budget_)
    throw std::logic_error("depth_sort: more splits than the arrangement bound");
  if (polys_.size() - st_.splits >= max_pieces_)  // pieces: the originals + one per split
    throw LimitExceeded(std::string(who_) + ": the depth order needs more than " +
                        std::to_string(max_pieces_) +
                        " pieces (DepthSortOptions::max_pieces; default 16 per triangle + "
                        "65,536): the triangles interpenetrate or overlap cyclically so often "
                        "that splitting them grows without bound; use the z-buffer or raise the "
                        "limit");
  const Plane& pl = planes_[polys_[y].plane];
  const Poly& px = polys_[x];
  const std::size_t n = px.v.size();
  // det (= D * depth difference) per vertex, exactly; the side is its sign
  // times the plane's orientation, and the cut point of an edge whose ends
  // are strictly on both sides is at t = det_i / (det_i - det_j).
  std::vector<Rational> det(n);
  std::vector<int> side(n);
  const std::uint32_t cut = polys_[y].plane;
  for (std::size_t i = 0; i < n; ++i) {
    if (px.v[i].on(cut)) continue;  // det 0, side 0
    det[i] = plane_det(px.v[i], pl, polys_[pl.poly]);
    side[i] = pl.orient * sign_of(det[i]);
  }
  Poly a, b;  // far, near
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = i + 1 == n ? 0 : i + 1;
    if (side[i] >= 0) a.v.push_back(px.v[i]);
    if (side[i] <= 0) b.v.push_back(px.v[i]);
    if (side[i] * side[j] < 0) {
      const Rational t = det[i] / (det[i] - det[j]);
      Point3R c;
      for (int k = 0; k < 3; ++k) c[k] = px.v[i].p[k] + t * (px.v[j].p[k] - px.v[i].p[k]);
      Vert cv = make_vert(std::move(c));
      cv.on_plane[0] = cut;
      for (const std::uint32_t e : px.v[i].on_plane)
        if (e != kNoPlane && px.v[j].on(e)) cv.on_plane[1] = e;
      a.v.push_back(cv);
      b.v.push_back(std::move(cv));
    }
  }
  for (Poly* piece : {&a, &b}) {
    piece->source = px.source;
    piece->plane = px.plane;
    piece->orient = px.orient;
    piece->whole = false;
    piece->exact = false;
    compute_extents(*piece);
  }
  mark_[x] = Mark::gone;
  --live_;
  for (const std::uint32_t c : chain_)
    if (c != x) mark_[c] = Mark::listed;
  chain_.clear();
  ++st_.splits;
  if (order_.size() > 2 * live_ + 64) {
    order_.erase(std::remove_if(order_.begin(), order_.end(),
                                [this](const Entry& e) { return mark_[e.id] == Mark::gone; }),
                 order_.end());
    first_ = 0;
  }
  for (Poly* piece : {&a, &b}) {
    const auto id = static_cast<std::uint32_t>(polys_.size());
    polys_.push_back(std::move(*piece));
    add_piece(id);
  }
}

void DepthSorter::split_cycle(std::size_t from) {
  ++st_.cycles;
  // Some member strictly straddles the plane of another (docs/ALGORITHMS.md):
  // try the newest (P) first.
  for (std::size_t i = chain_.size(); i-- > from;) {
    for (std::size_t j = chain_.size(); j-- > from;) {
      const std::uint32_t x = chain_[i], y = chain_[j];
      if (polys_[x].plane == polys_[y].plane) continue;
      const Sides s = sides_of(polys_[x], polys_[y].plane);
      if (s.far && s.near) {
        split(x, y);
        return;
      }
    }
  }
  throw std::logic_error("depth_sort: a cycle with no polygon straddling another's plane");
}

// order_[first_ ..] is sorted by farther_first (gone entries included); the
// prefix before first_ is gone and free for reuse.
void DepthSorter::insert_listed(std::uint32_t id) {
  const Entry e = entry_of(id);
  const auto begin = order_.begin() + static_cast<std::ptrdiff_t>(first_);
  const auto it = std::lower_bound(begin, order_.end(), e, [this](const Entry& a, const Entry& b) {
    return farther_first(a, b);
  });
  const auto pos = static_cast<std::size_t>(it - order_.begin());
  if (first_ > 0 && pos - first_ < order_.size() - pos) {
    // A piece lands near the front (it is about as far as the head that was
    // split): shift the entries before it into the gone prefix.
    std::move(begin, it, begin - 1);
    --first_;
    order_[pos - 1] = e;
    return;
  }
  order_.insert(it, e);
}

void DepthSorter::output(std::uint32_t p) {
  out_.push_back(p);
  mark_[p] = Mark::gone;
  --live_;
  chain_.pop_back();
}

std::vector<PainterPiece> DepthSorter::run() {
  sort_by_farthest_z();
  while (next_head()) {
    const std::uint32_t p = chain_.back();
    const Entry ep = entries_[p];
    bool blocked = false;
    if (use_grid_ && grid_.cells_met(ep.lo, ep.hi) * 16 <= grid_.cells()) {
      // Only pieces sharing a bin can fail tests 1 and 2; taken in list
      // order, the first that blocks P is the one the full scan finds. (P
      // meeting a sixteenth of the bins or more: the scan, which stops at the
      // first blocking Q, is cheaper than gathering.)
      gather(p, ep);
      const auto after = [this](const Entry& a, const Entry& b) { return farther_first(b, a); };
      for (auto end = cand_.end(); end != cand_.begin(); --end) {
        std::pop_heap(cand_.begin(), end, after);
        if (blocks(p, ep, end[-1])) {
          blocked = true;
          break;
        }
      }
    } else {
      for (std::size_t k = first_; k < order_.size(); ++k) {
        const Entry& eq = order_[k];
        if (eq.id == p || mark_[eq.id] == Mark::gone) continue;
        // The list is in farthest-z order: from here on Q is nowhere
        // farther than P is anywhere, so P can be painted before it.
        const int z = z_relation(ep, eq);
        if (z < 0) break;
        if (z == 0) continue;
        if (blocks(p, ep, eq)) {
          blocked = true;
          break;
        }
      }
    }
    if (!blocked) output(p);
  }
  // The pieces, far to near. Only now may vertices move out: the planes read
  // the original polygons' vertices until the end.
  std::vector<PainterPiece> pieces(out_.size());
  for (std::size_t k = 0; k < out_.size(); ++k) {
    Poly& p = polys_[out_[k]];
    pieces[k].source = p.source;
    pieces[k].whole = p.whole;
    pieces[k].v.reserve(p.v.size());
    for (Vert& v : p.v) pieces[k].v.push_back(std::move(v.p));
  }
  st_.output = pieces.size();
  return pieces;
}

// ---- input ---------------------------------------------------------------------

void check_subpixel_bits(const char* who, int subpixel_bits) {
  if (subpixel_bits < 0 || subpixel_bits > FixedKernel::kMaxFracBits)
    throw InvalidInput(std::string(who) + ": subpixel_bits " + std::to_string(subpixel_bits) +
                       " outside [0, 24]");
}

Vert grid_vert(const Vertex& v, int bits) {
  Vert r;
  // v / 2^B: a dyadic rational, canonical as built (no gcd needed).
  mpq_set_si(r.p[0].get_mpq_t(), v.x, 1);
  mpq_div_2exp(r.p[0].get_mpq_t(), r.p[0].get_mpq_t(), static_cast<mp_bitcnt_t>(bits));
  mpq_set_si(r.p[1].get_mpq_t(), v.y, 1);
  mpq_div_2exp(r.p[1].get_mpq_t(), r.p[1].get_mpq_t(), static_cast<mp_bitcnt_t>(bits));
  mpq_set_d(r.p[2].get_mpq_t(), v.z);
  // x / 2^B and z are doubles exactly; x, y are inside the filter's range,
  // z when it is 0 or at least 2^-200.
  r.d = {std::ldexp(static_cast<double>(v.x), -bits), std::ldexp(static_cast<double>(v.y), -bits),
         v.z};
  r.ok = v.z == 0 || v.z >= kFilterMin;
  return r;
}

std::vector<PainterPiece> sort_unchecked(const char* who, std::span<const Vertex> vertices,
                                         std::span<const std::uint32_t> indices, int bits,
                                         DepthSortStats& st, const DepthSortOptions& options) {
  std::vector<Poly> polys;
  std::vector<Plane> planes;
  const std::size_t n = indices.size() / 3;
  polys.reserve(n);
  planes.reserve(n);
  st.input = n;
  for (std::size_t t = 0; t < n; ++t) {
    const Vertex* v[3] = {&vertices[indices[3 * t]], &vertices[indices[3 * t + 1]],
                          &vertices[indices[3 * t + 2]]};
    const i128 area2 = i128(i128(v[1]->x) - v[0]->x) * (i128(v[2]->y) - v[0]->y) -
                       i128(i128(v[1]->y) - v[0]->y) * (i128(v[2]->x) - v[0]->x);
    if (area2 == 0) {
      ++st.dropped_degenerate;
      continue;
    }
    Poly p;
    p.v.reserve(3);
    for (const Vertex* q : v) p.v.push_back(grid_vert(*q, bits));
    p.orient = area2 > 0 ? 1 : -1;
    p.source = static_cast<std::uint32_t>(t);
    p.plane = static_cast<std::uint32_t>(planes.size());
    p.exact = true;
    compute_extents(p);
    planes.push_back(make_plane(p, static_cast<std::uint32_t>(polys.size()), {0, 1, 2}, p.orient));
    polys.push_back(std::move(p));
  }
  return DepthSorter(who, std::move(polys), std::move(planes), st, options).run();
}

std::string describe(const Point3R& p) {
  return "(" + clipkit::to_string(p[0]) + ", " + clipkit::to_string(p[1]) + ", " +
         clipkit::to_string(p[2]) + ")";
}

// ---- painting --------------------------------------------------------------------

struct Shader {
  Framebuffer* fb;
  const detail::FixedSetup* s;
  const detail::VaryingSetup* vs;
  bool depth_write;

  // Pixels x0 .. x1 - 1 of row j, each value as draw_triangles' shade_span.
  void span(int j, int x0, int x1) const {
    const int v = j - s->jy0;
    const double zr = vs->z.row(v), qr = vs->q.row(v);
    std::array<double, kMaxVaryings> fr;
    for (std::size_t k = 0; k < kMaxVaryings; ++k) fr[k] = vs->f[k].row(v);
    for (int i = x0; i < x1; ++i) {
      const double u = i - s->ix0;
      const double z = std::clamp(zr + vs->z.du * double(i - s->ix0), 0.0, 1.0);
      std::array<float, kMaxVaryings> a4;
      if (vs->perspective) {
        const double inv = 1.0 / (qr + vs->q.du * u);
        for (std::size_t k = 0; k < kMaxVaryings; ++k)
          a4[k] = static_cast<float>((fr[k] + vs->f[k].du * u) * inv);
      } else {
        for (std::size_t k = 0; k < kMaxVaryings; ++k)
          a4[k] = static_cast<float>(fr[k] + vs->f[k].du * u);
      }
      fb->write(i, j, fragment_color(a4));
      if (depth_write) fb->set_depth(i, j, z);
    }
  }
  static void span_fn(void* ctx, int j, int x0, int x1) {
    static_cast<const Shader*>(ctx)->span(j, x0, x1);
  }
};

void draw_unchecked(Framebuffer& fb, std::span<const Vertex> vertices,
                    std::span<const std::uint32_t> indices, std::span<const PainterPiece> pieces,
                    const DrawOptions& o) {
  const int width = fb.width(), height = fb.height();
  FillOptions fo;
  fo.fill = FillRule::nonzero;
  fo.tie = o.tie;
  std::vector<Ring<Rational>> rings(1);
  for (const PainterPiece& piece : pieces) {
    const Vertex& v0 = vertices[indices[3 * std::size_t{piece.source}]];
    const Vertex& v1 = vertices[indices[3 * std::size_t{piece.source} + 1]];
    const Vertex& v2 = vertices[indices[3 * std::size_t{piece.source} + 2]];
    detail::FixedSetup s;
    if (!detail::setup_fixed({v0.x, v0.y}, {v1.x, v1.y}, {v2.x, v2.y}, width, height, o.tie,
                             o.subpixel_bits, EdgeArithmetic::automatic, s))
      continue;
    detail::VaryingSetup vs;
    detail::setup_varyings(v0, v1, v2, s, o.subpixel_bits, o.interpolation, vs);
    Shader sh{&fb, &s, &vs, o.depth_write};
    if (piece.whole) {
      detail::traverse_fixed(s, Traversal::rows, &Shader::span_fn, &sh);
      continue;
    }
    Ring<Rational>& ring = rings[0];
    ring.clear();
    for (const Point3R& p : piece.v) ring.push_back({p[0], p[1]});
    for (const Span& sp : scan_convert<ExactKernel>(rings, width, height, fo))
      sh.span(sp.y, sp.x0, sp.x1);
  }
}

void check_pieces(std::span<const PainterPiece> pieces, std::size_t triangles) {
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (pieces[k].source >= triangles)
      throw InvalidInput("draw_depth_sorted: piece " + std::to_string(k) + " source " +
                         std::to_string(pieces[k].source) + " is not below the triangle count " +
                         std::to_string(triangles));
    if (pieces[k].v.size() < 3)
      throw InvalidInput("draw_depth_sorted: piece " + std::to_string(k) + " has " +
                         std::to_string(pieces[k].v.size()) + " vertices (at least 3)");
  }
}

}  // namespace

std::vector<PainterPiece> depth_sort(std::span<const Vertex> vertices,
                                     std::span<const std::uint32_t> indices, int subpixel_bits,
                                     DepthSortStats* stats, const DepthSortOptions& options) {
  check_subpixel_bits("depth_sort", subpixel_bits);
  detail::check_triangles("depth_sort", vertices, indices, false);
  DepthSortStats local;
  DepthSortStats& st = stats != nullptr ? *stats : local;
  st = DepthSortStats{};
  return sort_unchecked("depth_sort", vertices, indices, subpixel_bits, st, options);
}

std::vector<PainterPiece> depth_sort_polygons(std::span<const std::vector<Point3R>> polygons,
                                              DepthSortStats* stats,
                                              const DepthSortOptions& options) {
  DepthSortStats local;
  DepthSortStats& st = stats != nullptr ? *stats : local;
  DepthSortStats counts;
  counts.input = polygons.size();
  std::vector<Poly> polys;
  std::vector<Plane> planes;
  for (std::size_t g = 0; g < polygons.size(); ++g) {
    const std::string where = "depth_sort_polygons: polygon " + std::to_string(g);
    Poly p;
    for (const Point3R& q : polygons[g])
      if (p.v.empty() || p.v.back().p != q) p.v.push_back(make_vert(q));
    while (p.v.size() > 1 && p.v.back().p == p.v.front().p) p.v.pop_back();
    const std::size_t n = p.v.size();
    // The (x, y) area, twice, exactly; zero: degenerate.
    Rational area2;
    for (std::size_t i = 0; i < n; ++i) {
      const Point3R &a = p.v[i].p, &b = p.v[(i + 1) % n].p;
      area2 += a[0] * b[1] - a[1] * b[0];
    }
    if (n < 3 || sgn(area2) == 0) {
      ++counts.dropped_degenerate;
      continue;
    }
    p.orient = sgn(area2) > 0 ? 1 : -1;
    // Convexity: every turn has the area's sign or is straight ahead (no
    // spike), and the direction turns once around: dy changes sign twice.
    int changes = 0, last_dy = 0, first_dy = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vert &a = p.v[i], &b = p.v[(i + 1) % n], &c = p.v[(i + 2) % n];
      const int o = orient_xy(a, b, c);
      const Rational dot =
          (b.p[0] - a.p[0]) * (c.p[0] - b.p[0]) + (b.p[1] - a.p[1]) * (c.p[1] - b.p[1]);
      if (o == -p.orient || (o == 0 && sgn(dot) < 0))
        throw InvalidInput(where + " is not convex at vertex " + std::to_string((i + 1) % n) + " " +
                           describe(b.p));
      const int dy = sign_of(b.p[1] - a.p[1]);
      if (dy != 0) {
        if (last_dy != 0 && dy != last_dy) ++changes;
        if (first_dy == 0) first_dy = dy;
        last_dy = dy;
      }
    }
    if (last_dy != first_dy) ++changes;
    if (changes != 2)
      throw InvalidInput(where + " is not convex: its boundary winds " +
                         std::to_string(changes / 2) + " times");
    // The plane through three vertices not collinear in (x, y): the first
    // vertex, the next, and the first after them off their line.
    std::uint32_t third = 2;
    while (orient_xy(p.v[0], p.v[1], p.v[third]) == 0) ++third;  // exists: area != 0
    Plane pl = make_plane(p, static_cast<std::uint32_t>(polys.size()), {0, 1, third},
                          orient_xy(p.v[0], p.v[1], p.v[third]));
    for (std::size_t i = 0; i < n; ++i)
      if (depth_side(p.v[i], pl, p) != 0)
        throw InvalidInput(where + " is not planar: vertex " + std::to_string(i) + " " +
                           describe(p.v[i].p) + " is not in the plane of vertices 0, 1, " +
                           std::to_string(third));
    p.source = static_cast<std::uint32_t>(g);
    p.plane = static_cast<std::uint32_t>(planes.size());
    compute_extents(p);
    planes.push_back(std::move(pl));
    polys.push_back(std::move(p));
  }
  st = counts;
  return DepthSorter("depth_sort_polygons", std::move(polys), std::move(planes), st, options).run();
}

void draw_depth_sorted(Framebuffer& fb, std::span<const Vertex> vertices,
                       std::span<const std::uint32_t> indices, std::span<const PainterPiece> pieces,
                       const DrawOptions& options) {
  detail::check_raster_args(fb.width(), fb.height(), options.subpixel_bits);
  detail::check_triangles("draw_depth_sorted", vertices, indices, true);
  check_pieces(pieces, indices.size() / 3);
  draw_unchecked(fb, vertices, indices, pieces, options);
}

void draw_painter(Framebuffer& fb, std::span<const Vertex> vertices,
                  std::span<const std::uint32_t> indices, const DrawOptions& options,
                  DepthSortStats* stats, const DepthSortOptions& sort_options) {
  detail::check_raster_args(fb.width(), fb.height(), options.subpixel_bits);
  detail::check_triangles("draw_painter", vertices, indices, true);
  DepthSortStats local;
  DepthSortStats& st = stats != nullptr ? *stats : local;
  st = DepthSortStats{};
  const std::vector<PainterPiece> pieces =
      sort_unchecked("draw_painter", vertices, indices, options.subpixel_bits, st, sort_options);
  draw_unchecked(fb, vertices, indices, pieces, options);
}

}  // namespace clipkit::raster
