// Sutherland-Hodgman polygon clipping with symbolic vertices, and the split
// of its output into the true pieces: the templates, instantiated per kernel
// in polygon_clip.cpp (float, fixed, exact) and polygon_clip_lazy.cpp (lazy;
// a translation unit of its own, so that the other kernels' code is compiled
// as before). See include/clipkit/clip/polygon_clip.hpp for the contract and
// docs/ALGORITHMS.md "Polygon clipping" for the method. Internal header.
#pragma once
#include "clipkit/clip/polygon_clip.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "clipkit/clip/boolean.hpp"
#include "clipkit/clip/simple_rings.hpp"
#include "clipkit/core/workspace.hpp"

namespace clipkit {

namespace {

// Line ids: >= 0 is the input edge starting at input vertex id; < 0 is window
// edge ~id (from window vertex ~id to the next, counter-clockwise).
constexpr std::int32_t kNoLine = INT32_MIN;

// A vertex in the pipeline. Exact (b == kNoLine): p is an input vertex or a
// window corner, exactly. Otherwise p is the kernel's rounding of the
// intersection of line a (the supporting line of the edge that was cut) with
// window line b. `out` is the supporting line of the edge leaving the vertex
// and `dir` its direction along that line (+1 from its first point to its
// second, -1 against).
template <class FT>
struct V {
  Point2<FT> p;
  std::int32_t a = kNoLine, b = kNoLine;
  std::int32_t out = kNoLine;
  std::int32_t dir = 1;
  std::int32_t on = kNoLine;  // a window line an exact vertex was found on
};

inline Rational to_exact(double v) {
  return rational_from_double(v);
}
inline Rational to_exact(std::int32_t v) {
  return Rational(v);
}

// ---------------------------------------------------------------------------
// The clipping context: input vertices, window, line table, predicates.
// ---------------------------------------------------------------------------

template <Kernel K>
class Clipper {
 public:
  using FT = typename K::FT;
  using Point = typename K::Point;
  using Vx = V<FT>;
  using VRing = std::vector<Vx>;

  // Window vertices counter-clockwise; `rect` when it is a box (vertex 0 at
  // (xmin, ymin)), which selects the axis-aligned stages.
  Clipper() = default;
  Clipper(std::span<const Point> window, bool rect) { set_window(window, rect); }
  void set_window(std::span<const Point> window, bool rect) {
    win_.assign(window.begin(), window.end());
    rect_ = rect;
    win_mag_ = 0;
    if constexpr (!K::kExactConstructions)
      for (const auto& w : win_)
        win_mag_ = std::max({win_mag_, std::fabs(double(w.x)), std::fabs(double(w.y))});
  }

  // Loads the rings of one polygon. `clean`: drop repeated, collinear and
  // spike vertices and orient the outer ring counter-clockwise and the holes
  // clockwise (split mode); otherwise rings are taken as they are (raw mode).
  void load(const Polygon<FT>& poly, bool clean) {
    skip_.assign(num_stages(), 0);
    if (!poly.empty()) {
      const Box2<FT>& e = poly.extent();
      const Point c[4] = {{e.xmin, e.ymin}, {e.xmax, e.ymin}, {e.xmax, e.ymax}, {e.xmin, e.ymax}};
      for (std::size_t k = 0; k < num_stages(); ++k) {
        const std::int32_t line =
            rect_ ? ~static_cast<std::int32_t>(kRectStageEdge[k]) : ~static_cast<std::int32_t>(k);
        bool inside = true;
        for (const Point& q : c)
          inside = inside && side(Vx{q, kNoLine, kNoLine, kNoLine, 1}, line) > 0;
        skip_[k] = inside;
      }
    }
    pts_.clear();
    nxt_.clear();
    ring_begin_.clear();
    ring_is_hole_.clear();
    // In split mode an outer ring that collapses leaves its holes as regions
    // of their own (the even-odd rule; only for invalid input), as in
    // canonicalize(): they are then loaded as outer rings.
    bool outer_collapsed = false;
    for (std::size_t r = 0; r < poly.num_rings(); ++r) {
      Ring<FT> ring = poly.ring(r);
      const bool hole = r > 0 && !outer_collapsed;
      if (clean) {
        detail::remove_degenerate_vertices<K>(ring);
        if (r == 0 && ring.empty()) outer_collapsed = true;
        const int s = ring_area_sign<K>(ring);
        if ((!hole && s < 0) || (hole && s > 0)) std::reverse(ring.begin(), ring.end());
      }
      if (ring.empty()) continue;
      const auto begin = static_cast<std::int32_t>(pts_.size());
      ring_begin_.push_back(begin);
      ring_is_hole_.push_back(hole);
      for (std::size_t i = 0; i < ring.size(); ++i) {
        pts_.push_back(ring[i]);
        nxt_.push_back(i + 1 < ring.size() ? begin + static_cast<std::int32_t>(i) + 1 : begin);
      }
    }
    ring_begin_.push_back(static_cast<std::int32_t>(pts_.size()));
  }

  std::size_t num_rings() const { return ring_begin_.size() - 1; }
  bool ring_is_hole(std::size_t r) const { return ring_is_hole_[r]; }

  VRing input_ring(std::size_t r) const {
    VRing v;
    v.reserve(static_cast<std::size_t>(ring_begin_[r + 1] - ring_begin_[r]) + 8);
    for (std::int32_t i = ring_begin_[r]; i < ring_begin_[r + 1]; ++i)
      v.push_back({pts_[i], kNoLine, kNoLine, i, 1});
    return v;
  }

  std::size_t num_stages() const { return win_.size(); }

  // One single-edge clipper: the ring against stage k's half-plane.
  void stage(const VRing& in, VRing& out, std::size_t k) const {
    out.clear();
    const std::size_t n = in.size();
    if (n == 0) return;
    out.reserve(n + n / 2 + 4);
    const std::int32_t line =
        rect_ ? ~static_cast<std::int32_t>(kRectStageEdge[k]) : ~static_cast<std::int32_t>(k);
    side_.resize(n);
    for (std::size_t i = 0; i < n; ++i) side_[i] = static_cast<signed char>(side(in[i], line));
    bool patch_last = false;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t si = i == 0 ? n - 1 : i - 1;
      const Vx& S = in[si];
      const Vx& E = in[i];
      const int ss = side_[si], se = side_[i];
      if (se >= 0) {
        if (ss < 0 && se > 0) {
          out.push_back(cut(S, line));  // entering: continue along S's edge
          out.back().out = S.out;
          out.back().dir = S.dir;
        } else if (ss == 0 && se == 0) {
          mark_along(out, i == 0, patch_last, line);
        }
        out.push_back(E);
        if (se == 0 && E.b == kNoLine) out.back().on = line;
      } else if (ss > 0) {
        out.push_back(cut(S, line));  // leaving: the boundary takes over
        out.back().out = line;
        out.back().dir = 0;
      } else if (ss == 0) {
        mark_along(out, i == 0, patch_last, line);
      }
    }
    if (patch_last && !out.empty()) {
      out.back().out = line;
      out.back().dir = 0;
    }
  }

  // The whole pipeline on one ring (its input vertices in `ring`); the result
  // is left in `ring`. Uses a member buffer, so repeated calls do not allocate.
  void run_pipeline(VRing& ring) const {
    VRing& tmp = pipe_tmp_;
    for (std::size_t k = 0; k < num_stages() && !ring.empty(); ++k) {
      // Every vertex the pipeline makes lies in the polygon's extent; a stage
      // whose open half-plane contains the extent changes nothing.
      if (skip_[k]) continue;
      stage(ring, tmp, k);
      ring.swap(tmp);
    }
  }
  // Input ring r into `out`.
  void input_ring(std::size_t r, VRing& out) const {
    out.clear();
    for (std::int32_t i = ring_begin_[r]; i < ring_begin_[r + 1]; ++i)
      out.push_back({pts_[i], kNoLine, kNoLine, i, 1});
  }

  // Split mode: the pieces of the loaded polygon inside the window.
  MultiPolygon<FT> split();

  // Releases the working buffers (not the window) when together they exceed
  // a quarter of the thread's workspace budget (core/workspace.hpp): a
  // thread keeps its buffers between calls on small polygons, and nothing
  // large after a call on a big one.
  void trim() {
    const std::size_t vx = abuf_.capacity() + ring_buf_.capacity() + kept_.capacity() +
                           pipe_tmp_.capacity() + clean_tmp_.capacity() + jv_.capacity();
    const std::size_t words = order_.capacity() + next_arc_.capacity() + stack_.capacity() +
                              outer_ids_.capacity() + hole_ids_.capacity() + jedge_.capacity() +
                              jstart_.capacity() + jends_.capacity() + jfill_.capacity() +
                              cov_.capacity();
    const std::size_t bytes =
        vx * sizeof(Vx) + words * sizeof(std::size_t) + arcs_.capacity() * sizeof(Arc) +
        bedges_.capacity() * sizeof(BEdge) + refs_.capacity() * sizeof(JRef) +
        kept_rings_.capacity() * sizeof(KeptRing) + keys_.capacity() * sizeof(Key) +
        (pts_.capacity() + area_pts_.capacity()) * sizeof(Point) +
        (jid_.capacity() + nxt_.capacity() + ring_begin_.capacity()) * sizeof(std::int32_t) +
        out_taken_.capacity() + stacked_.capacity() + side_.capacity() + skip_.capacity() +
        ring_is_hole_.capacity() / 8;
    if (bytes <= workspace_budget() / 4) {
      // Numbers that own memory (rationals, lazy nodes) are not kept
      // between calls, only the buffers' capacity.
      if constexpr (!std::is_trivially_destructible_v<FT>) {
        auto empty = [](auto&... v) { (v.clear(), ...); };
        empty(abuf_, ring_buf_, kept_, pipe_tmp_, clean_tmp_, jv_, pts_, area_pts_);
      }
      return;
    }
    auto release = [](auto&... v) { ((v = std::remove_reference_t<decltype(v)>{}), ...); };
    release(abuf_, ring_buf_, kept_, pipe_tmp_, clean_tmp_, jv_, order_, next_arc_, stack_,
            outer_ids_, hole_ids_, jedge_, jstart_, jends_, jfill_, cov_, arcs_, bedges_, refs_,
            kept_rings_, keys_, pts_, area_pts_, jid_, nxt_, ring_begin_, out_taken_, stacked_,
            side_, skip_, ring_is_hole_);
  }

  // Exact point of a vertex (for fallbacks).
  Point2<Rational> exact(const Vx& v) const {
    if constexpr (K::kExactConstructions) {
      return {K::exact_value(v.p.x), K::exact_value(v.p.y)};
    } else {
      if (v.b == kNoLine) return {to_exact(v.p.x), to_exact(v.p.y)};
      const Point2<Rational> p = rat(la(v.a)), q = rat(lb(v.a)), a = rat(la(v.b)), b = rat(lb(v.b));
      return ExactKernel::intersect_lines(p, q, a, b);
    }
  }

 private:
  // Stage k of the rectangle pipeline clips against window edge kRectStageEdge[k]:
  // x >= xmin (edge 3), x <= xmax (edge 1), y >= ymin (edge 0), y <= ymax (edge 2).
  static constexpr int kRectStageEdge[4] = {3, 1, 0, 2};

  const Point& la(std::int32_t id) const { return id >= 0 ? pts_[id] : win_[~id]; }
  const Point& lb(std::int32_t id) const {
    return id >= 0 ? pts_[nxt_[id]] : win_[(static_cast<std::size_t>(~id) + 1) % win_.size()];
  }
  Point2<Rational> rat(const Point& p) const { return {to_exact(p.x), to_exact(p.y)}; }

  // S and E both on the clip line: the edge S -> E runs along it. The copy
  // of S already emitted (or, for the wrap-around edge, the one emitted last)
  // takes the window line as its outgoing line.
  void mark_along(VRing& out, bool first, bool& patch_last, std::int32_t line) const {
    if (first) {
      patch_last = true;
    } else if (!out.empty()) {
      out.back().out = line;
      out.back().dir = 0;
    }
  }

  // Sign of the side of v relative to window line `line` (> 0 inside).
  int side(const Vx& v, std::int32_t line) const {
    const std::size_t e = static_cast<std::size_t>(~line);
    if (v.a == line || v.b == line) return 0;
    if (rect_) {
      // Axis-aligned: edge 0 y >= ymin, 1 x <= xmax, 2 y <= ymax, 3 x >= xmin.
      const bool vertical = e == 1 || e == 3;
      const FT& c = vertical ? win_[e].x : win_[e].y;
      const int sense = (e == 0 || e == 3) ? 1 : -1;
      const FT& coord = vertical ? v.p.x : v.p.y;
      // The coordinate across a vertical clip line is exact for every vertex
      // (x stages come first, and their cuts have x = the clip line's x).
      if (vertical || v.b == kNoLine || v.b == ~0 || v.b == ~2 || K::kExactConstructions)
        return sense * K::compare(coord, c);
      if constexpr (K::kMonotoneRounding) {
        // Rounding to the grid is monotone and c is on the grid: a rounded
        // value off c is on the same side as the exact one.
        const int r = K::compare(coord, c);
        if (r != 0) return sense * r;
      }
      // v = line a at x = v.p.x (exact): sign(y_a(x) - c).
      const Point& p = la(v.a);
      const Point& q = lb(v.a);
      const int s = K::diff_det_sign(v.p.x, p.x, q.y, p.y, c, p.y, q.x, p.x) * K::compare(q.x, p.x);
      return sense * s;
    }
    const Point& w0 = win_[e];
    const Point& w1 = win_[(e + 1) % win_.size()];
    if (v.b == kNoLine) return orient<K>(w0, w1, v.p);
    return side_of_cross(v.a, v.b, w0, w1);
  }

  // Side of the intersection of lines a and b relative to line (c0, c1)
  // (the kernel's degree-4 predicate).
  int side_of_cross(std::int32_t a, std::int32_t b, const Point& c0, const Point& c1) const {
    return K::orient_crossing(la(a), lb(a), la(b), lb(b), c0, c1);
  }

  // Where the edge leaving S crosses window line `line` (S and the edge's far
  // end strictly on opposite sides). Constructed once from input data.
  Vx cut(const Vx& S, std::int32_t line) const {
    const std::int32_t L = S.out;
    const std::size_t e = static_cast<std::size_t>(~line);
    const std::size_t m = win_.size();
    if (L < 0) {
      // A boundary edge meets the next clip line: at a window corner if the
      // lines are adjacent. Otherwise the point lies outside the window (two
      // non-adjacent edge lines of a convex polygon meet outside it) and a
      // later stage removes it; only its symbolic form is ever used.
      const std::size_t f = static_cast<std::size_t>(~L);
      if ((f + 1) % m == e) return {win_[e], kNoLine, kNoLine, kNoLine, 1};
      if ((e + 1) % m == f) return {win_[f], kNoLine, kNoLine, kNoLine, 1};
      return {S.p, L, line, kNoLine, 1};
    }
    const Point& p = la(L);
    const Point& q = lb(L);
    Point x;
    if (rect_) {
      if (e == 1 || e == 3) {
        x = {win_[e].x, K::y_at_x(p, q, win_[e].x)};
      } else {
        x = {K::x_at_y(p, q, win_[e].y), win_[e].y};
      }
    } else {
      x = K::crossing_point(p, q, win_[e], win_[(e + 1) % m]);
    }
    return {x, L, line, kNoLine, 1};
  }

  // ----- exact comparisons of vertices -----

  // Bound on |rounded - exact| per coordinate of v: 0 for an input vertex,
  // else K::construction_error(M) (float: 4 ulp(M) <= 2^-49 M; fixed: 1/2),
  // M the largest magnitude among the two lines' points (the window's are
  // precomputed).
  double vertex_err(const Vx& v) const {
    if (v.b == kNoLine) return 0;
    const Point& p = la(v.a);
    const Point& q = lb(v.a);
    const double m = std::max({win_mag_, std::fabs(double(p.x)), std::fabs(double(p.y)),
                               std::fabs(double(q.x)), std::fabs(double(q.y))});
    return K::construction_error(m);
  }

  // Filtered comparison of coordinate `axis` (0 x, 1 y): the exact sign when
  // the rounded coordinates decide it, 2 when they do not.
  int compare_coord_filtered(const Vx& u, const Vx& v, int axis) const {
    const FT& cu = axis == 0 ? u.p.x : u.p.y;
    const FT& cv = axis == 0 ? v.p.x : v.p.y;
    if constexpr (K::kExactConstructions) {
      return K::compare(cu, cv);
    } else {
      if (u.b == kNoLine && v.b == kNoLine) return K::compare(cu, cv);
      if constexpr (K::kMonotoneRounding) {
        // Rounding to the nearest grid unit is monotone: different rounded
        // values come from exact values in the same order.
        const int c = K::compare(cu, cv);
        return c != 0 ? c : 2;
      } else {
        const double d = double(cu) - double(cv);
        const double bound = 2.0 * (vertex_err(u) + vertex_err(v));
        if (d > bound) return 1;
        if (-d > bound) return -1;
        return 2;
      }
    }
  }

  // Exact comparison of coordinate `axis` of two vertices.
  int compare_coord(const Vx& u, const Vx& v, int axis) const {
    const int c = compare_coord_filtered(u, v, axis);
    if (c != 2) return c;
    return compare_exact(u, v, axis);
  }
  int compare_exact(const Vx& u, const Vx& v, int axis) const {
    const Point2<Rational> eu = exact(u), ev = exact(v);
    return axis == 0 ? sgn(Rational(eu.x - ev.x)) : sgn(Rational(eu.y - ev.y));
  }

  bool equal(const Vx& u, const Vx& v) const {
    if constexpr (K::kExactConstructions) {
      return u.p == v.p;
    } else {
      if (u.b == kNoLine && v.b == kNoLine) return u.p == v.p;
      const int cx = compare_coord_filtered(u, v, 0);
      if (cx == 1 || cx == -1) return false;
      const int cy = compare_coord_filtered(u, v, 1);
      if (cy == 1 || cy == -1) return false;
      const Point2<Rational> eu = exact(u), ev = exact(v);
      return eu == ev;
    }
  }

  bool same_line(std::int32_t l1, std::int32_t l2) const {
    if (l1 == l2) return true;
    const Point& a = la(l1);
    const Point& b = lb(l1);
    return orient<K>(a, b, la(l2)) == 0 && orient<K>(a, b, lb(l2)) == 0;
  }

  // Sign of the dot product of the directions of lines l1 and l2.
  int line_dot(std::int32_t l1, std::int32_t l2) const {
    return dot_sign<K>(la(l1), lb(l1), la(l2), lb(l2));
  }

  // Removes repeated vertices and vertices whose two edges lie on one line,
  // cyclically, keeping the outgoing line and direction of every edge right.
  // `dir` must be set (+1/-1) on every vertex.
  // `boundary_dirs`: the directions of edges along the window are known
  // (traced rings); in raw pipeline output only their extent matters.
  void cleanup(VRing& r, bool boundary_dirs) const;

  // Direction of an edge as a vector: dir * (lb - la) of line `line`.
  struct Dir {
    std::int32_t line;
    int sign;
  };
  int dir_half(const Dir& d) const {  // 0: angle in [0, pi), 1: [pi, 2 pi)
    const int sy = d.sign * K::compare(lb(d.line).y, la(d.line).y);
    const int sx = d.sign * K::compare(lb(d.line).x, la(d.line).x);
    return (sy > 0 || (sy == 0 && sx > 0)) ? 0 : 1;
  }
  int dir_cross(const Dir& a, const Dir& b) const {
    const Point& a0 = la(a.line);
    const Point& a1 = lb(a.line);
    const Point& b0 = la(b.line);
    const Point& b1 = lb(b.line);
    return a.sign * b.sign * K::diff_det_sign(a1.x, a0.x, b1.y, b0.y, a1.y, a0.y, b1.x, b0.x);
  }
  // Counter-clockwise angle order of directions from the positive x axis.
  bool dir_less(const Dir& a, const Dir& b) const {
    const int ha = dir_half(a), hb = dir_half(b);
    if (ha != hb) return ha < hb;
    return dir_cross(a, b) > 0;
  }
  // Exact sign of the signed area of the ring of exact points behind `r`.
  // Filter: the area of the rounded ring, off by at most
  // sum_i e_i |q_{i+1} - q_{i-1}|_1 + 2 sum_i e_i e_{i+1} (e_i the rounding
  // bound of vertex i, twice-area units) plus the evaluation error; else exact.
  int area_sign(const VRing& r) const {
    const std::size_t n = r.size();
    if constexpr (!K::kExactConstructions) {
      double perturb = 0, twice = 0, eval = 0;
      auto err = [&](const Vx& v) { return vertex_err(v); };
      int128 exact_twice = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const Vx& a = r[i];
        const Vx& b = r[i + 1 == n ? 0 : i + 1];
        const Vx& z = r[i == 0 ? n - 1 : i - 1];
        const double ea = err(a);
        if (ea != 0)
          perturb += ea * (std::fabs(double(b.p.x) - double(z.p.x)) +
                           std::fabs(double(b.p.y) - double(z.p.y))) +
                     2 * ea * err(b);
        // Kernel-type branch (1 of 2 here): int32 grid coordinates make the
        // twice-area sum exact in int128, cheaper than the float filter.
        if constexpr (std::is_same_v<K, FixedKernel>) {
          exact_twice += int128(a.p.x) * b.p.y - int128(a.p.y) * b.p.x;
        } else {
          const double l = a.p.x * b.p.y, q = a.p.y * b.p.x;
          twice += l - q;
          eval += std::fabs(l) + std::fabs(q);
        }
      }
      double bound = perturb * (1 + 1e-9);
      if constexpr (std::is_same_v<K, FixedKernel>) {  // (2 of 2: see above)
        twice = double(exact_twice);
        bound += std::fabs(twice) * 0x1p-52;
      } else {
        bound += (double(n) + 8) * 1.01 * fp::kEps * eval;
      }
      if (double(n) * fp::kEps < 0.01) {
        if (twice > bound) return 1;
        if (-twice > bound) return -1;
      }
    }
    if constexpr (K::kExactConstructions) {
      // The kernel's own exact area sign (lazy: filtered; exact: rationals).
      area_pts_.clear();
      for (const auto& v : r) area_pts_.push_back(v.p);
      return K::area_sign(std::span<const Point>(area_pts_));
    } else {
      Ring<Rational> ex;
      ex.reserve(n);
      for (const auto& v : r) ex.push_back(exact(v));
      return sgn(twice_signed_area<ExactKernel>(ex));
    }
  }

  // Exact point-in-ring: +1 inside, 0 on the boundary, -1 outside.
  static int point_in_ring(const Point2<Rational>& p, const std::vector<Point2<Rational>>& ring) {
    bool inside = false;
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = ring[i];
      const auto& b = ring[(i + 1) % n];
      const int o = orient<ExactKernel>(a, b, p);
      if (o == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
          std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y))
        return 0;
      if ((a.y > p.y) != (b.y > p.y)) {
        // Crossing of the horizontal ray to the right of p.
        if ((o > 0) == (b.y > a.y)) inside = !inside;
      }
    }
    return inside ? 1 : -1;
  }
  // The same in kernel K when its constructions are exact (its points are
  // the exact points; the lazy kernel decides by its filters).
  [[gnu::noinline]] static int point_in_ring_k(const typename K::Point& p,
                                               const std::vector<typename K::Point>& ring) {
    bool inside = false;
    const std::size_t n = ring.size();
    const auto between = [](const auto& u, const auto& w, const auto& t) {
      const int lo = K::compare(u, t), hi = K::compare(t, w);
      return (lo <= 0 && hi <= 0) || (lo >= 0 && hi >= 0);
    };
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = ring[i];
      const auto& b = ring[(i + 1) % n];
      const int o = orient<K>(a, b, p);
      if (o == 0 && between(a.x, b.x, p.x) && between(a.y, b.y, p.y)) return 0;
      const bool above_a = K::compare(a.y, p.y) > 0, above_b = K::compare(b.y, p.y) > 0;
      if (above_a != above_b) {
        // Crossing of the horizontal ray to the right of p.
        if ((o > 0) == (K::compare(b.y, a.y) > 0)) inside = !inside;
      }
    }
    return inside ? 1 : -1;
  }

  // ----- split mode's steps (see split()) -----

  // Arcs: chains and boundary intervals, vertices [begin, end) of abuf_
  // (from the start junction vertex to the end junction vertex).
  struct Arc {
    std::size_t begin = 0, end = 0;
    std::int32_t j0 = -1, j1 = -1;
    std::size_t r0 = 0, r1 = 0;  // chains: the junction refs of their ends
    bool used = false;
  };
  // An edge along the window boundary, between two junction refs.
  struct BEdge {
    std::size_t ru, rv;
    std::int32_t line;
  };
  // A junction ref: a boundary-edge endpoint or a window-boundary vertex of
  // a chain, located on the window boundary.
  struct JRef {
    std::size_t edge;
    int corner;  // 1: the corner starting `edge`; 0: inside the edge
    Vx v;
  };
  // A finished ring: vertices [begin, end) of kept_.
  struct KeptRing {
    std::size_t begin, end;
    bool outer;
  };
  JRef corner_ref(std::size_t c) const {
    return JRef{c, 1, Vx{win_[c], kNoLine, kNoLine, kNoLine, 1}};
  }
  // The corner shared by window lines f and e (adjacent).
  std::size_t shared_corner(std::size_t f, std::size_t e) const {
    return (f + 1) % win_.size() == e ? e : f;
  }
  void keep_ring(const VRing& r, bool outer) {
    kept_rings_.push_back({kept_.size(), kept_.size() + r.size(), outer});
    kept_.insert(kept_.end(), r.begin(), r.end());
  }
  JRef locate(const Vx& v, std::int32_t line) const;
  std::pair<int, int> along_axis(std::size_t e) const;
  int ref_cmp(std::size_t a, std::size_t b) const;
  Dir ray_dir(std::size_t code) const;
  void cut_into_arcs();                    // step 1
  std::int32_t order_junctions();          // step 2
  void add_boundary_arcs(std::int32_t J);  // step 3
  void link_arcs(std::int32_t J);          // step 4
  void trace_rings();                      // step 5
  MultiPolygon<FT> assemble_pieces();      // step 6

  std::vector<Point> win_;
  bool rect_ = false;
  double win_mag_ = 0;
  // Scratch buffers of split(), kept between calls.
  VRing abuf_, ring_buf_, kept_;
  mutable VRing pipe_tmp_, clean_tmp_;
  std::vector<Arc> arcs_;
  std::vector<BEdge> bedges_;
  std::vector<JRef> refs_;
  std::vector<KeptRing> kept_rings_;
  std::vector<std::size_t> order_, next_arc_, stack_, outer_ids_, hole_ids_;
  std::vector<std::int32_t> jid_;
  std::vector<Vx> jv_;              // representative vertex of each junction
  std::vector<std::size_t> jedge_;  // window edge of the interval starting there
  std::vector<long> cov_;
  std::vector<char> out_taken_, stacked_;
  std::vector<std::size_t> jstart_, jends_, jfill_;
  struct Key {
    double pos, err;  // position along the window edge and its rounding bound
  };
  std::vector<Key> keys_;
  std::vector<Point> pts_;
  mutable std::vector<Point> area_pts_;  // area_sign's points (exact constructions)
  std::vector<std::int32_t> nxt_;
  std::vector<std::int32_t> ring_begin_;
  std::vector<bool> ring_is_hole_;
  std::vector<char> skip_;  // stages that cannot change the loaded polygon
  mutable std::vector<signed char> side_;
};

template <Kernel K>
void Clipper<K>::cleanup(VRing& r, bool boundary_dirs) const {
  VRing& s = clean_tmp_;
  s.clear();
  s.reserve(r.size());
  // Merging w into the edge u -> v -> w (v removed): the edge u -> w keeps
  // u's line; its direction flips when v was the tip of a spike beyond u.
  auto merged_dir = [&](const Vx& u, const Vx& v, const Vx& w) {
    if (u.out < 0 && !boundary_dirs) return 1;  // raw boundary edges: extent only
    if (u.dir * v.dir * line_dot(u.out, v.out) > 0) return u.dir;  // straight on
    // Spike: w goes back past u or stops short of it. Compare along the line.
    const Point& a = la(u.out);
    const Point& b = lb(u.out);
    const int axis = K::compare(a.x, b.x) != 0 ? 0 : 1;
    const int along = (axis == 0 ? K::compare(b.x, a.x) : K::compare(b.y, a.y)) * u.dir;
    const int c = compare_coord(w, u, axis) * along;  // > 0: w ahead of u
    return c > 0 ? u.dir : -u.dir;
  };
  for (const Vx& v0 : r) {
    Vx v = v0;
    for (;;) {
      if (!s.empty() && equal(s.back(), v)) {
        s.back().out = v.out;
        s.back().dir = v.dir;
        goto next;
      }
      // Two consecutive input edges are never collinear (the input was
      // cleaned): only other pairs need the test.
      if (s.size() >= 2 &&
          !(s[s.size() - 2].out >= 0 && s.back().out >= 0 &&
            nxt_[static_cast<std::size_t>(s[s.size() - 2].out)] == s.back().out) &&
          same_line(s[s.size() - 2].out, s.back().out)) {
        const Vx mid = s.back();
        s.pop_back();
        s.back().dir = merged_dir(s.back(), mid, v);
        continue;
      }
      break;
    }
    s.push_back(v);
  next:;
  }
  while (s.size() >= 2) {
    const std::size_t n = s.size();
    if (equal(s[n - 1], s[0])) {
      s.pop_back();  // s[n-2] -> s[0] is the old s[n-2] -> s[n-1]
      continue;
    }
    if (n >= 3 && same_line(s[n - 2].out, s[n - 1].out)) {
      const Vx mid = s[n - 1];
      s.pop_back();
      s.back().dir = merged_dir(s.back(), mid, s[0]);
      continue;
    }
    if (n >= 3 && same_line(s[n - 1].out, s[0].out)) {
      const Vx mid = s[0];
      s.erase(s.begin());
      s.back().dir = merged_dir(s.back(), mid, s[0]);
      continue;
    }
    break;
  }
  if (s.size() < 3) s.clear();
  r.swap(s);
}

// Split mode, in six steps over the clipper's buffers (kept between calls,
// so a call allocates only its output): the pipeline cuts the rings into
// arcs (1), the arcs' ends on the window boundary become junctions (2), the
// boundary between junctions gets arcs by its net coverage (3), the arcs are
// linked at every junction (4) and traced into rings (5), and the holes go
// into the pieces that contain them (6). A polygon none of whose rings
// reaches the window boundary skips steps 2 to 5.
template <Kernel K>
MultiPolygon<typename K::FT> Clipper<K>::split() {
  abuf_.clear();
  arcs_.clear();
  bedges_.clear();
  refs_.clear();
  kept_.clear();
  kept_rings_.clear();
  cut_into_arcs();
  if (!arcs_.empty() || !bedges_.empty()) {
    const auto junctions = order_junctions();
    add_boundary_arcs(junctions);
    link_arcs(junctions);
    trace_rings();
  }
  return assemble_pieces();
}

// The window-boundary location of v, which lies on window line `line`: a
// corner, or a point inside window edge ~line.
template <Kernel K>
auto Clipper<K>::locate(const Vx& v, std::int32_t line) const -> JRef {
  const std::size_t m = win_.size();
  const std::size_t e = static_cast<std::size_t>(~line);
  const std::size_t e1 = (e + 1) % m;
  if (v.b == kNoLine) {
    for (std::size_t c : {e, e1})
      if (K::compare(v.p.x, win_[c].x) == 0 && K::compare(v.p.y, win_[c].y) == 0)
        return corner_ref(c);
    return JRef{e, 0, v};
  }
  const std::size_t fb = static_cast<std::size_t>(~v.b);
  if (v.a < 0) return corner_ref(shared_corner(static_cast<std::size_t>(~v.a), fb));
  if (fb != e) return corner_ref(shared_corner(fb, e));  // on two window lines
  // On window line e: a corner iff line a passes through it.
  for (std::size_t c : {e, e1})
    if (orient<K>(la(v.a), lb(v.a), win_[c]) == 0) return corner_ref(c);
  return JRef{e, 0, v};
}

// 1. The pipeline on every ring; rings that never touch the window boundary
// are kept whole, the others are cut into chains (runs of edges inside the
// window between window-boundary vertices) and boundary edges (along a
// window edge).
template <Kernel K>
void Clipper<K>::cut_into_arcs() {
  auto boundary_line = [](const Vx& v) { return v.b != kNoLine ? v.b : v.on; };
  auto add_ref = [&](const Vx& v, std::int32_t line) {
    refs_.push_back(locate(v, line));
    return refs_.size() - 1;
  };
  for (std::size_t r = 0; r < num_rings(); ++r) {
    VRing& ring = ring_buf_;
    input_ring(r, ring);
    run_pipeline(ring);
    for (auto& v : ring)
      if (v.dir == 0) v.dir = 1;  // boundary edges: only their extent matters
    cleanup(ring, false);
    if (ring.empty()) continue;
    const std::size_t n = ring.size();
    std::size_t first = n;
    for (std::size_t i = 0; i < n && first == n; ++i)
      if (ring[i].out < 0 || boundary_line(ring[i]) != kNoLine) first = i;
    if (first == n) {
      keep_ring(ring, !ring_is_hole(r));
      continue;
    }
    std::rotate(ring.begin(), ring.begin() + static_cast<std::ptrdiff_t>(first), ring.end());
    // ring[0] is on the window boundary. Walk the ring once; `here` is the
    // junction ref of the current vertex when it is on the boundary.
    std::size_t start_ref = 0, first_ref = 0;
    std::size_t chain_begin = 0;
    bool in_chain = false;
    for (std::size_t i = 0; i <= n; ++i) {
      const Vx& v = ring[i == n ? 0 : i];
      std::size_t here = SIZE_MAX;
      if (i == n) {
        here = first_ref;
      } else if (i > 0 && ring[i - 1].out < 0) {
        here = bedges_.back().rv;  // the end of the boundary edge just walked
      } else if (v.out < 0 || boundary_line(v) != kNoLine) {
        here = add_ref(v, v.out < 0 && boundary_line(v) == kNoLine ? v.out : boundary_line(v));
      }
      if (i == 0) first_ref = here;
      if (here != SIZE_MAX && in_chain) {
        abuf_.push_back(v);
        Arc a;
        a.begin = chain_begin;
        a.end = abuf_.size();
        a.r0 = start_ref;
        a.r1 = here;
        arcs_.push_back(a);
        in_chain = false;
      }
      if (i == n) break;
      if (v.out < 0) {
        const std::size_t rv = add_ref(ring[i + 1 == n ? 0 : i + 1], v.out);
        bedges_.push_back({here, rv, v.out});
      } else {
        if (!in_chain) {
          start_ref = here;
          chain_begin = abuf_.size();
          in_chain = true;
        }
        abuf_.push_back(v);
      }
    }
  }
}

// The axis along window edge e and the sense (+1 / -1) in which the
// counter-clockwise walk moves along it.
template <Kernel K>
std::pair<int, int> Clipper<K>::along_axis(std::size_t e) const {
  const Point& a = win_[e];
  const Point& b = win_[(e + 1) % win_.size()];
  const int cx = K::compare(b.x, a.x);
  return cx != 0 ? std::pair<int, int>{0, cx} : std::pair<int, int>{1, K::compare(b.y, a.y)};
}

// Counter-clockwise order of junction refs a and b from corner 0 (-1, 0, 1),
// by the sort keys where they decide and exactly otherwise.
template <Kernel K>
int Clipper<K>::ref_cmp(std::size_t a, std::size_t b) const {
  const JRef& x = refs_[a];
  const JRef& y = refs_[b];
  if (x.edge != y.edge) return x.edge < y.edge ? -1 : 1;
  if (x.corner != y.corner) return x.corner > y.corner ? -1 : 1;
  if (x.corner) return 0;
  if constexpr (!K::kExactConstructions) {
    const double d = keys_[a].pos - keys_[b].pos;
    if constexpr (K::kMonotoneRounding) {
      if (d != 0) return d > 0 ? 1 : -1;  // rounding to the grid is monotone
    } else {
      const double bound = 2.0 * (keys_[a].err + keys_[b].err);
      if (d > bound) return 1;
      if (-d > bound) return -1;
    }
  }
  const auto [axis, sense] = along_axis(x.edge);
  return compare_coord(x.v, y.v, axis) * sense;
}

// 2. Junctions: the refs and the window corners, sorted counter-clockwise
// from corner 0 and merged where they coincide. Returns their number (at
// least m; junction 0 is corner 0).
template <Kernel K>
std::int32_t Clipper<K>::order_junctions() {
  const std::size_t m = win_.size();
  for (std::size_t c = 0; c < m; ++c) refs_.push_back(corner_ref(c));
  // Sort keys: the position along the edge as a double (signed so that it
  // grows counter-clockwise) with its rounding bound; ties within the bound
  // are decided exactly.
  keys_.resize(refs_.size());
  for (std::size_t i = 0; i < refs_.size(); ++i) {
    const JRef& x = refs_[i];
    if (x.corner || K::kExactConstructions) {
      keys_[i] = {0, 0};
      continue;
    }
    const auto [axis, sense] = along_axis(x.edge);
    const FT& c = axis == 0 ? x.v.p.x : x.v.p.y;
    if constexpr (!K::kExactConstructions) {
      keys_[i].pos = sense * double(c);  // exact: |int32| < 2^53, or a double
      // (A correctly rounded kernel's order is decided without the error:
      // its rounding is monotone.)
      keys_[i].err = K::kMonotoneRounding ? 0 : vertex_err(x.v);
    }
  }
  order_.resize(refs_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = i;
  std::sort(order_.begin(), order_.end(),
            [&](std::size_t a, std::size_t b) { return ref_cmp(a, b) < 0; });
  jid_.resize(refs_.size());
  jv_.clear();
  jedge_.clear();
  for (std::size_t k = 0; k < order_.size(); ++k) {
    const JRef& x = refs_[order_[k]];
    if (k == 0 || ref_cmp(order_[k - 1], order_[k]) != 0) {
      jv_.push_back(x.v);
      jedge_.push_back(x.edge);
    }
    jid_[order_[k]] = static_cast<std::int32_t>(jv_.size() - 1);
  }
  return static_cast<std::int32_t>(jv_.size());
}

// 3. Net coverage of each interval (junction k to k + 1) by the boundary
// edges, counter-clockwise positive: the winding number just inside the
// window there. Emits |coverage| boundary arcs in its direction, and gives
// the chains their junctions.
template <Kernel K>
void Clipper<K>::add_boundary_arcs(std::int32_t J) {
  const std::size_t m = win_.size();
  cov_.assign(static_cast<std::size_t>(J) + 1, 0);
  for (const BEdge& be : bedges_) {
    std::int32_t ju = jid_[be.ru], jw = jid_[be.rv];
    if (static_cast<std::size_t>(~be.line) == m - 1) {  // ends at corner 0 = J
      if (ju == 0) ju = J;
      if (jw == 0) jw = J;
    }
    if (ju == jw) continue;
    const int d = ju < jw ? 1 : -1;
    cov_[static_cast<std::size_t>(std::min(ju, jw))] += d;
    cov_[static_cast<std::size_t>(std::max(ju, jw))] -= d;
  }
  long c = 0;
  for (std::int32_t k = 0; k < J; ++k) {
    c += cov_[static_cast<std::size_t>(k)];
    if (c == 0) continue;
    const std::int32_t k1 = (k + 1) % J;
    const auto e = static_cast<std::int32_t>(jedge_[static_cast<std::size_t>(k)]);
    for (long t = 0; t < std::labs(c); ++t) {
      Arc a;
      a.j0 = c > 0 ? k : k1;
      a.j1 = c > 0 ? k1 : k;
      Vx s = jv_[static_cast<std::size_t>(a.j0)];
      s.out = ~e;
      s.dir = c > 0 ? 1 : -1;
      a.begin = abuf_.size();
      abuf_.push_back(s);
      abuf_.push_back(jv_[static_cast<std::size_t>(a.j1)]);
      a.end = abuf_.size();
      arcs_.push_back(a);
    }
  }
  for (auto& a : arcs_)
    if (a.j0 < 0) {
      a.j0 = jid_[a.r0];
      a.j1 = jid_[a.r1];
    }
}

// The direction of arc end `code` (2 arc: its start, outgoing; 2 arc + 1:
// its end, pointing back along the arc).
template <Kernel K>
auto Clipper<K>::ray_dir(std::size_t code) const -> Dir {
  const Arc& a = arcs_[code / 2];
  if (code % 2 == 0) return {abuf_[a.begin].out, abuf_[a.begin].dir};
  const Vx& from = abuf_[a.end - 2];
  return {from.out, -from.dir};
}

// 4. At each junction every incoming arc continues with the first outgoing
// arc clockwise from its reversed direction (the sharpest left turn): the
// region stays on the left and pieces touching at a point stay apart.
// Matched as parentheses in clockwise order (twice around the junction).
// The arc ends at each junction are bucketed by junction (counting sort);
// only junctions with more than one way on are sorted.
template <Kernel K>
void Clipper<K>::link_arcs(std::int32_t J) {
  std::vector<std::size_t>& start = jstart_;
  std::vector<std::size_t>& ends = jends_;
  start.assign(static_cast<std::size_t>(J) + 1, 0);
  for (const auto& a : arcs_) {
    ++start[static_cast<std::size_t>(a.j0) + 1];
    ++start[static_cast<std::size_t>(a.j1) + 1];
  }
  for (std::size_t j = 0; j < static_cast<std::size_t>(J); ++j) start[j + 1] += start[j];
  ends.resize(2 * arcs_.size());
  jfill_.assign(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < arcs_.size(); ++i) {
    ends[jfill_[static_cast<std::size_t>(arcs_[i].j0)]++] = 2 * i;      // outgoing
    ends[jfill_[static_cast<std::size_t>(arcs_[i].j1)]++] = 2 * i + 1;  // incoming
  }
  next_arc_.assign(arcs_.size(), SIZE_MAX);
  out_taken_.assign(arcs_.size(), 0);
  stacked_.assign(arcs_.size(), 0);
  for (std::size_t j = 0; j < static_cast<std::size_t>(J); ++j) {
    const std::span<std::size_t> rays(ends.data() + start[j], start[j + 1] - start[j]);
    if (rays.size() == 2) {  // one in, one out: nothing to choose
      const std::size_t in = rays[0] % 2 ? rays[0] : rays[1];
      const std::size_t outc = rays[0] % 2 ? rays[1] : rays[0];
      if (in % 2 == 1 && outc % 2 == 0) {
        next_arc_[in / 2] = outc / 2;
        continue;
      }
    }
    std::sort(rays.begin(), rays.end(), [&](std::size_t x, std::size_t y) {
      const Dir dx = ray_dir(x), dy = ray_dir(y);
      if (dir_less(dy, dx)) return true;  // clockwise: decreasing angle
      if (dir_less(dx, dy)) return false;
      return (x % 2) > (y % 2);  // incoming first on ties
    });
    stack_.clear();
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t code : rays) {
        const std::size_t arc = code / 2;
        if (code % 2 == 1) {
          if (next_arc_[arc] == SIZE_MAX && !stacked_[arc]) {
            stack_.push_back(arc);
            stacked_[arc] = 1;
          }
        } else if (!out_taken_[arc] && !stack_.empty()) {
          next_arc_[stack_.back()] = arc;
          out_taken_[arc] = 1;
          stacked_[stack_.back()] = 0;
          stack_.pop_back();
        }
      }
  }
}

// 5. Trace the rings; counter-clockwise ones are outer rings, clockwise
// ones holes.
template <Kernel K>
void Clipper<K>::trace_rings() {
  VRing& ring = ring_buf_;
  for (std::size_t i = 0; i < arcs_.size(); ++i) {
    if (arcs_[i].used) continue;
    ring.clear();
    std::size_t a = i;
    while (a != SIZE_MAX && !arcs_[a].used) {
      arcs_[a].used = true;
      const Vx& junction = jv_[static_cast<std::size_t>(arcs_[a].j0)];
      Vx first = abuf_[arcs_[a].begin];
      first.p = junction.p;
      first.a = junction.a;
      first.b = junction.b;
      ring.push_back(first);
      ring.insert(ring.end(), abuf_.begin() + static_cast<std::ptrdiff_t>(arcs_[a].begin + 1),
                  abuf_.begin() + static_cast<std::ptrdiff_t>(arcs_[a].end - 1));
      a = next_arc_[a];
    }
    if (a != i) continue;  // not closed: impossible for balanced input
    cleanup(ring, true);
    if (ring.empty()) continue;
    // Outer rings are the counter-clockwise ones (exact area sign; for valid
    // input the pieces' outer rings, and for a self-crossing ring the sign
    // canonicalize() orients it by).
    keep_ring(ring, area_sign(ring) >= 0);
  }
}

// 6. Holes into the pieces that contain them; the pieces in canonical form.
template <Kernel K>
MultiPolygon<typename K::FT> Clipper<K>::assemble_pieces() {
  auto coords = [&](const KeptRing& k) {
    Ring<FT> c;
    c.reserve(k.end - k.begin);
    for (std::size_t i = k.begin; i < k.end; ++i) c.push_back(kept_[i].p);
    return c;
  };
  outer_ids_.clear();
  hole_ids_.clear();
  for (std::size_t r = 0; r < kept_rings_.size(); ++r)
    (kept_rings_[r].outer ? outer_ids_ : hole_ids_).push_back(r);
  // With one piece every hole is its hole (for valid input it lies inside;
  // for invalid input the even-odd region of the rings is the same either
  // way); with several, each goes to the piece that contains it.
  std::vector<std::vector<Ring<FT>>> hole_of(outer_ids_.size());
  std::vector<Ring<FT>> extra_outers;  // holes inside no piece (invalid input only)
  if (outer_ids_.size() == 1) {
    for (std::size_t h : hole_ids_) hole_of[0].push_back(coords(kept_rings_[h]));
  } else if (!hole_ids_.empty()) {
    // The pieces' exact points: the points themselves when the kernel's
    // constructions are exact, else the exact kernel's.
    using EP = std::conditional_t<K::kExactConstructions, Point, Point2<Rational>>;
    const auto exact_pt = [&](const Vx& v) -> EP {
      if constexpr (K::kExactConstructions) {
        return v.p;
      } else {
        return exact(v);
      }
    };
    const auto inside = [](const EP& q, const std::vector<EP>& ring) {
      if constexpr (K::kExactConstructions) {
        return point_in_ring_k(q, ring);
      } else {
        return point_in_ring(q, ring);
      }
    };
    std::vector<std::vector<EP>> ex(outer_ids_.size());
    for (std::size_t o = 0; o < outer_ids_.size(); ++o) {
      const KeptRing& k = kept_rings_[outer_ids_[o]];
      for (std::size_t i = k.begin; i < k.end; ++i) ex[o].push_back(exact_pt(kept_[i]));
    }
    for (std::size_t h : hole_ids_) {
      const KeptRing& k = kept_rings_[h];
      std::size_t found = SIZE_MAX;
      for (std::size_t o = 0; o < outer_ids_.size() && found == SIZE_MAX; ++o) {
        for (std::size_t i = k.begin; i < k.end; ++i) {
          const int s = inside(exact_pt(kept_[i]), ex[o]);
          if (s == 0) continue;
          if (s > 0) found = o;
          break;
        }
      }
      if (found != SIZE_MAX) {
        hole_of[found].push_back(coords(k));
      } else {
        // Inside no piece (only for invalid input): a piece of its own.
        Ring<FT> c = coords(k);
        std::reverse(c.begin(), c.end());
        extra_outers.push_back(std::move(c));
      }
    }
  }
  MultiPolygon<FT> out;
  out.reserve(outer_ids_.size() + extra_outers.size());
  for (std::size_t o = 0; o < outer_ids_.size(); ++o) {
    Ring<FT> outer = coords(kept_rings_[outer_ids_[o]]);
    canonical_ring_order<K>(outer, hole_of[o]);
    out.emplace_back(std::move(outer), std::move(hole_of[o]));
  }
  for (auto& outer : extra_outers) {
    std::vector<Ring<FT>> none;
    canonical_ring_order<K>(outer, none);
    out.emplace_back(std::move(outer), std::move(none));
  }
  sort_polygons<K>(out);
  return out;
}

template <Kernel K>
std::array<typename K::Point, 4> rect_window(const Box2<typename K::FT>& b) {
  return {{{b.xmin, b.ymin}, {b.xmax, b.ymin}, {b.xmax, b.ymax}, {b.xmin, b.ymax}}};
}

// One clipper per thread and kernel, so its buffers are reused across calls.
template <Kernel K>
Clipper<K>& thread_clipper(std::span<const typename K::Point> window, bool rect) {
  thread_local Clipper<K> c;
  c.set_window(window, rect);
  return c;
}

// Trims a clipper when the call using it returns, normally or by an exception.
template <Kernel K>
struct TrimOnExit {
  Clipper<K>& c;
  ~TrimOnExit() { c.trim(); }
};

// Box fast paths. Rejected: the extent is disjoint from the window.
// Accepted: the extent lies in the closed window; `strictly` when it does not
// touch the window boundary either (then no vertex is on it, and the split
// result is the polygon itself in canonical form; a polygon touching the
// boundary may run along it with overlapping edges that split mode resolves).
template <Kernel K>
PolygonPath box_path(const Box2<typename K::FT>& e, const Box2<typename K::FT>& w, bool& strictly) {
  if (K::compare(e.xmax, w.xmin) < 0 || K::compare(e.xmin, w.xmax) > 0 ||
      K::compare(e.ymax, w.ymin) < 0 || K::compare(e.ymin, w.ymax) > 0)
    return PolygonPath::rejected_by_box;
  const int a = K::compare(e.xmin, w.xmin), b = K::compare(w.xmax, e.xmax);
  const int c = K::compare(e.ymin, w.ymin), d = K::compare(w.ymax, e.ymax);
  if (a >= 0 && b >= 0 && c >= 0 && d >= 0) {
    strictly = a > 0 && b > 0 && c > 0 && d > 0;
    return PolygonPath::accepted_by_box;
  }
  return PolygonPath::clipped;
}

template <Kernel K>
PolygonPath box_path(const Box2<typename K::FT>& e, const ConvexWindow<K>& w, bool& strictly) {
  const auto& v = w.vertices();
  const std::size_t m = v.size();
  const typename K::Point c[4] = {
      {e.xmin, e.ymin}, {e.xmax, e.ymin}, {e.xmax, e.ymax}, {e.xmin, e.ymax}};
  bool all_in = true, all_strict = true;
  for (std::size_t i = 0; i < m; ++i) {
    int out = 0;
    for (const auto& p : c) {
      const int s = orient<K>(v[i], v[(i + 1) % m], p);
      if (s < 0) {
        ++out;
        all_in = false;
      }
      if (s <= 0) all_strict = false;
    }
    if (out == 4) return PolygonPath::rejected_by_box;
  }
  strictly = all_strict;
  return all_in ? PolygonPath::accepted_by_box : PolygonPath::clipped;
}

// Rings that meet: the even-odd region of the rings intersected with the
// window by the Boolean machinery.
template <Kernel K>
MultiPolygon<typename K::FT> boolean_clip(const Polygon<typename K::FT>& p,
                                          std::span<const typename K::Point> wv) {
  using FT = typename K::FT;
  std::vector<Ring<FT>> rings;
  rings.reserve(p.num_rings());
  for (std::size_t r = 0; r < p.num_rings(); ++r) rings.push_back(p.ring(r));
  const Ring<FT> window(wv.begin(), wv.end());
  BooleanOptions o;
  o.fill = FillRule::even_odd;
  return boolean_op<K>(BooleanOp::intersection, std::span<const Ring<FT>>(rings),
                       std::span<const Ring<FT>>(&window, 1), o)
      .polygons;
}

template <Kernel K, class Window>
MultiPolygon<typename K::FT> clip_impl(const Polygon<typename K::FT>& p, const Window& w,
                                       std::span<const typename K::Point> wv, bool rect,
                                       const PolygonClipOptions& opt) {
  using FT = typename K::FT;
  PolygonPath path = PolygonPath::clipped;
  bool strictly = false;
  MultiPolygon<FT> out;
  if (p.empty()) {
    path = PolygonPath::rejected_by_box;
  } else if (opt.box_fast_paths) {
    path = box_path<K>(p.extent(), w, strictly);
    if (path == PolygonPath::accepted_by_box && opt.mode == PolygonClipMode::split && !strictly)
      path = PolygonPath::clipped;
  }
  if (opt.path) *opt.path = path;
  if (p.empty() || path == PolygonPath::rejected_by_box) return out;
  if (opt.mode == PolygonClipMode::raw) {
    if (path == PolygonPath::accepted_by_box) return {p};
    Clipper<K>& c = thread_clipper<K>(wv, rect);
    const TrimOnExit<K> trim{c};
    c.load(p, false);
    Ring<FT> outer;
    std::vector<Ring<FT>> holes;
    for (std::size_t r = 0; r < c.num_rings(); ++r) {
      auto ring = c.input_ring(r);
      c.run_pipeline(ring);
      Ring<FT> coords;
      for (const auto& v : ring) coords.push_back(v.p);
      if (!c.ring_is_hole(r)) {
        outer = std::move(coords);
      } else if (!coords.empty()) {
        holes.push_back(std::move(coords));
      }
    }
    if (outer.empty() && holes.empty()) return out;
    out.emplace_back(std::move(outer), std::move(holes));
    return out;
  }
  if (path == PolygonPath::accepted_by_box) {
    out = canonicalize<K>(p);
  } else {
    Clipper<K>& c = thread_clipper<K>(wv, rect);
    const TrimOnExit<K> trim{c};
    c.load(p, true);
    out = c.split();
  }
  // The splitter's pieces cover the even-odd region of the rings inside the
  // window; they are a valid set unless the rings cross, touch or nest
  // wrongly there (or, rounded kernels, rounding made two of them touch).
  if (!opt.assume_simple && !is_valid_polygon_set<K>(out)) {
    if (opt.path) *opt.path = PolygonPath::boolean;
    return boolean_clip<K>(p, wv);
  }
  return out;
}

}  // namespace

template <Kernel K>
void validate_polygon(const Polygon<typename K::FT>& p, std::string_view where) {
  for (std::size_t r = 0; r < p.num_rings(); ++r) {
    const auto& ring = p.ring(r);
    bool ok = true;
    for (const auto& v : ring) ok &= (int(K::valid(v.x)) & int(K::valid(v.y))) != 0;
    if (ok) continue;
    for (std::size_t i = 0; i < ring.size(); ++i) {  // name the first bad one
      const std::string at = std::string(where) + " ring " + std::to_string(r + 1) + " vertex " +
                             std::to_string(i + 1);
      K::validate(ring[i].x, at);
      K::validate(ring[i].y, at);
    }
  }
}

namespace {
// Every coordinate of mp replaced by f(coordinate).
template <class F>
void map_coordinates(MultiPolygon<double>& mp, const F& f) {
  for (auto& p : mp) {
    Ring<double> outer;
    std::vector<Ring<double>> holes;
    for (std::size_t r = 0; r < p.num_rings(); ++r) {
      Ring<double> q;
      for (const auto& v : p.ring(r)) q.push_back({f(v.x), f(v.y)});
      if (r == 0) {
        outer = std::move(q);
      } else {
        holes.push_back(std::move(q));
      }
    }
    p = Polygon<double>(std::move(outer), std::move(holes));
  }
}
}  // namespace

template <Kernel K>
int detail::scale_for_union(MultiPolygon<typename K::FT>& pieces) {
  // Kernel-type branch: float pieces may lie outside the range in which the
  // Boolean engine's float grid is exact, and only the float kernel can be
  // scaled by a power of two without rounding (fixed and exact need none).
  if constexpr (std::is_same_v<K, FloatKernel>) {
    double m = 0;
    for (const auto& p : pieces)
      for (std::size_t r = 0; r < p.num_rings(); ++r)
        for (const auto& v : p.ring(r)) m = std::max({m, std::fabs(v.x), std::fabs(v.y)});
    if (m == 0) return 0;
    const int e = 100 - std::ilogb(m);
    map_coordinates(pieces, [e](double v) {
      const double w = std::ldexp(v, e);
      return std::fabs(w) < FloatKernel::kMinMagnitude ? 0.0 : w;
    });
    return e;
  } else {
    (void)pieces;
    return 0;
  }
}

template <Kernel K>
MultiPolygon<typename K::FT> union_of_pieces(const MultiPolygon<typename K::FT>& pieces) {
  using FT = typename K::FT;
  MultiPolygon<FT> scaled = pieces;
  const int e = detail::scale_for_union<K>(scaled);
  std::vector<Ring<FT>> rings;
  for (const auto& p : scaled)
    for (std::size_t r = 0; r < p.num_rings(); ++r) rings.push_back(p.ring(r));
  BooleanOptions o;
  o.fill = FillRule::nonzero;
  auto out = boolean_op<K>(BooleanOp::union_, std::span<const Ring<FT>>(rings),
                           std::span<const Ring<FT>>(), o)
                 .polygons;
  if constexpr (std::is_same_v<K, FloatKernel>) {  // (scale_for_union's inverse)
    if (e != 0) map_coordinates(out, [e](double v) { return std::ldexp(v, -e); });
  }
  return out;
}

template <Kernel K>
MultiPolygon<typename K::FT> clip_polygon(const Polygon<typename K::FT>& p,
                                          const Box2<typename K::FT>& window,
                                          const PolygonClipOptions& opt) {
  validate_window<K>(window);
  validate_polygon<K>(p);
  if constexpr (kEvaluatesLazily<K>) {
    if (opt.lazy) {
      return detail::clip_polygon_lazy(p, window, opt);
    }
  }
  const auto wv = rect_window<K>(window);
  return clip_impl<K>(p, window, std::span<const typename K::Point>(wv), true, opt);
}

template <Kernel K>
MultiPolygon<typename K::FT> clip_polygon(const Polygon<typename K::FT>& p,
                                          const ConvexWindow<K>& window,
                                          const PolygonClipOptions& opt) {
  validate_polygon<K>(p);
  if constexpr (kEvaluatesLazily<K>) {
    if (opt.lazy) {
      return detail::clip_polygon_lazy(p, window, opt);
    }
  }
  return clip_impl<K>(p, window, std::span<const typename K::Point>(window.vertices()), false, opt);
}

namespace {
template <Kernel K>
std::vector<Ring<typename K::FT>> stages_impl(const Ring<typename K::FT>& r,
                                              std::span<const typename K::Point> wv, bool rect) {
  using FT = typename K::FT;
  Clipper<K> c(wv, rect);
  c.load(Polygon<FT>(r), false);
  std::vector<Ring<FT>> out;
  out.push_back(r);
  if (c.num_rings() == 0) {
    for (std::size_t k = 0; k < c.num_stages(); ++k) out.emplace_back();
    return out;
  }
  auto ring = c.input_ring(0);
  typename Clipper<K>::VRing tmp;
  for (std::size_t k = 0; k < c.num_stages(); ++k) {
    c.stage(ring, tmp, k);
    ring.swap(tmp);
    Ring<FT> coords;
    for (const auto& v : ring) coords.push_back(v.p);
    out.push_back(std::move(coords));
  }
  return out;
}
}  // namespace

template <Kernel K>
std::vector<Ring<typename K::FT>> sutherland_hodgman_stages(const Ring<typename K::FT>& r,
                                                            const Box2<typename K::FT>& window) {
  validate_window<K>(window);
  validate_polygon<K>(Polygon<typename K::FT>(r), "ring");
  const auto wv = rect_window<K>(window);
  return stages_impl<K>(r, std::span<const typename K::Point>(wv), true);
}

template <Kernel K>
std::vector<Ring<typename K::FT>> sutherland_hodgman_stages(const Ring<typename K::FT>& r,
                                                            const ConvexWindow<K>& window) {
  validate_polygon<K>(Polygon<typename K::FT>(r), "ring");
  return stages_impl<K>(r, std::span<const typename K::Point>(window.vertices()), false);
}

// The explicit instantiations for kernel K (in namespace clipkit).
#define CLIPKIT_INSTANTIATE_POLYGON_CLIP(K)                                                   \
  template void validate_polygon<K>(const Polygon<K::FT>&, std::string_view);                 \
  template MultiPolygon<K::FT> clip_polygon<K>(const Polygon<K::FT>&, const Box2<K::FT>&,     \
                                               const PolygonClipOptions&);                    \
  template MultiPolygon<K::FT> clip_polygon<K>(const Polygon<K::FT>&, const ConvexWindow<K>&, \
                                               const PolygonClipOptions&);                    \
  template std::vector<Ring<K::FT>> sutherland_hodgman_stages<K>(const Ring<K::FT>&,          \
                                                                 const Box2<K::FT>&);         \
  template std::vector<Ring<K::FT>> sutherland_hodgman_stages<K>(const Ring<K::FT>&,          \
                                                                 const ConvexWindow<K>&);     \
  template MultiPolygon<K::FT> union_of_pieces<K>(const MultiPolygon<K::FT>&);                \
  template int detail::scale_for_union<K>(MultiPolygon<K::FT>&);

}  // namespace clipkit
