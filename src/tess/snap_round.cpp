// Snap rounding on an integer grid (src/tess/snap_round.hpp). All decisions
// are exact: orientations in int128, pixel membership as exact comparisons of
// fractions in int128, crossing pixels in int128 when the coordinates allow
// (|v| <= 2^40) and in GMP integers otherwise. Doubles only choose which
// bucket cells to look in, with a margin that covers their rounding.
#include "snap_round.hpp"

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <utility>

#include "clipkit/core/geometry.hpp"
#include "clipkit/core/rational.hpp"

namespace clipkit::tess::detail {

namespace {

using i64 = std::int64_t;

int orient(const GridPoint& a, const GridPoint& b, const GridPoint& c) {
  const int128 v = int128(b[0] - a[0]) * (c[1] - a[1]) - int128(b[1] - a[1]) * (c[0] - a[0]);
  return (v > 0) - (v < 0);
}

bool lex_less(const GridPoint& a, const GridPoint& b) {
  return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]);
}

// The interiors cross at one point (four strict, alternating orientations).
bool properly_cross(const GridPoint& p, const GridPoint& q, const GridPoint& a,
                    const GridPoint& b) {
  const int o1 = orient(p, q, a), o2 = orient(p, q, b);
  if (o1 == 0 || o2 == 0 || o1 == o2) return false;
  const int o3 = orient(a, b, p), o4 = orient(a, b, q);
  return o3 != 0 && o4 != 0 && o3 != o4;
}

// The hot pixel of the crossing of pq and ab (which cross properly): the
// grid point nearest to it, halves rounded up (floor(v + 1/2)). With
// t = N / D, v = p + t (q - p): X = floor((2 p.x D + 2 N dx + D) / 2D), D > 0.
GridPoint crossing_pixel(const GridPoint& p, const GridPoint& q, const GridPoint& a,
                         const GridPoint& b, bool small) {
  const i64 dx = q[0] - p[0], dy = q[1] - p[1];
  const i64 ex = b[0] - a[0], ey = b[1] - a[1];
  if (small) {  // |coordinates| <= 2^40: every term below is < 2^126
    int128 d = int128(dx) * ey - int128(dy) * ex;
    int128 n = int128(a[0] - p[0]) * ey - int128(a[1] - p[1]) * ex;
    if (d < 0) d = -d, n = -n;
    const int128 x = floor_div<int128>(2 * int128(p[0]) * d + 2 * n * dx + d, 2 * d);
    const int128 y = floor_div<int128>(2 * int128(p[1]) * d + 2 * n * dy + d, 2 * d);
    return {static_cast<i64>(x), static_cast<i64>(y)};
  }
  mpz_class d = mpz_from_int128(int128(dx) * ey - int128(dy) * ex);
  mpz_class n = mpz_from_int128(int128(a[0] - p[0]) * ey - int128(a[1] - p[1]) * ex);
  if (sgn(d) < 0) d = -d, n = -n;
  const mpz_class d2 = 2 * d;
  mpz_class x = 2 * mpz_from_int128(p[0]) * d + 2 * n * mpz_from_int128(dx) + d;
  mpz_class y = 2 * mpz_from_int128(p[1]) * d + 2 * n * mpz_from_int128(dy) + d;
  mpz_fdiv_q(x.get_mpz_t(), x.get_mpz_t(), d2.get_mpz_t());
  mpz_fdiv_q(y.get_mpz_t(), y.get_mpz_t(), d2.get_mpz_t());
  return {static_cast<i64>(x.get_si()), static_cast<i64>(y.get_si())};
}

struct ActiveEdge {
  i64 xmax, ymin, ymax;
  std::uint32_t edge;
};

// A bound on the segment parameter s: num / den (den > 0), closed or open.
struct Bound {
  int128 num, den;
  bool closed;
};

int compare(const Bound& a, const Bound& b) {
  const int128 l = a.num * b.den, r = b.num * a.den;
  return (l > r) - (l < r);
}

// Does segment pq (grid points) meet the half-open pixel centred at c?
// Doubled coordinates keep the pixel's sides integral: x in [2cx - 1, 2cx + 1).
bool meets_pixel(const GridPoint& p, const GridPoint& q, const GridPoint& c) {
  Bound lo{0, 1, true}, hi{1, 1, true};
  auto tighten_lo = [&](Bound b) {
    const int s = compare(b, lo);
    if (s > 0 || (s == 0 && !b.closed)) lo = b;
  };
  auto tighten_hi = [&](Bound b) {
    const int s = compare(b, hi);
    if (s < 0 || (s == 0 && !b.closed)) hi = b;
  };
  for (int k = 0; k < 2; ++k) {
    const int128 P = 2 * int128(p[k]), D = 2 * (int128(q[k]) - p[k]);
    const int128 L = 2 * int128(c[k]) - 1, H = 2 * int128(c[k]) + 1;
    if (D == 0) {
      if (P < L || P >= H) return false;
    } else if (D > 0) {
      tighten_lo({L - P, D, true});
      tighten_hi({H - P, D, false});
    } else {
      tighten_hi({P - L, -D, true});
      tighten_lo({P - H, -D, false});
    }
  }
  const int s = compare(lo, hi);
  return s < 0 || (s == 0 && lo.closed && hi.closed);
}

}  // namespace

void snap_round(const GridGraph& in, GridGraph& out) {
  const auto& P = in.pts;
  const auto& E = in.edges;
  i64 mag = 0;
  for (const auto& p : P) mag = std::max<i64>({mag, std::llabs(p[0]), std::llabs(p[1])});
  const bool small = mag <= (i64(1) << 40);

  // 1. Hot pixels: every vertex, every proper crossing (candidate pairs by a
  //    sweep over the edges' x-intervals; vertices are sorted by x already).
  // Working storage kept per thread between calls (capacity only): large
  // buffers are not handed back to the system and faulted in again.
  thread_local struct {
    std::vector<GridPoint> hot, cell_pts;
    std::vector<std::uint32_t> order, cell_start, cell_items, fill;
    std::vector<ActiveEdge> active_edges;
    std::vector<GraphEdge> frags;
    std::vector<std::pair<int128, std::uint32_t>> hits;
  } ws;
  std::vector<GridPoint>& hot = ws.hot;
  hot.assign(P.begin(), P.end());
  {
    std::vector<std::uint32_t>& order = ws.order;
    order.resize(E.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) {
      return E[i].a < E[j].a;  // a's x is the edge's x minimum
    });
    // Active edges with their extents inline (no indirection in the scan).
    std::vector<ActiveEdge>& active = ws.active_edges;
    active.clear();
    for (std::uint32_t i : order) {
      const GridPoint& p = P[E[i].a];
      const GridPoint& q = P[E[i].b];
      const i64 ylo = std::min(p[1], q[1]), yhi = std::max(p[1], q[1]);
      std::size_t keep = 0;
      for (std::size_t k = 0; k < active.size(); ++k) {
        const ActiveEdge& ae = active[k];
        if (ae.xmax < p[0]) continue;  // ended left of this edge: drop
        active[keep++] = ae;
        if (ae.ymax < ylo || ae.ymin > yhi) continue;
        const GridPoint& a = P[E[ae.edge].a];
        const GridPoint& b = P[E[ae.edge].b];
        if (properly_cross(p, q, a, b)) hot.push_back(crossing_pixel(p, q, a, b, small));
      }
      active.resize(keep);
      active.push_back({q[0], ylo, yhi, i});
    }
  }
  std::sort(hot.begin(), hot.end(),
            [](const GridPoint& a, const GridPoint& b) { return lex_less(a, b); });
  hot.erase(std::unique(hot.begin(), hot.end()), hot.end());

  // 2. Buckets: about one hot pixel per cell of an S x S grid.
  const i64 minx = hot.front()[0], maxx = hot.back()[0];
  i64 miny = hot.front()[1], maxy = miny;
  for (const auto& h : hot) miny = std::min(miny, h[1]), maxy = std::max(maxy, h[1]);
  const i64 extent = std::max(maxx - minx, maxy - miny) + 1;
  const i64 cells_per_side =
      std::max<i64>(1, static_cast<i64>(std::ceil(std::sqrt(static_cast<double>(hot.size())))));
  const i64 S = std::max<i64>(1, (extent + cells_per_side - 1) / cells_per_side);
  const i64 ncx = (maxx - minx) / S + 1, ncy = (maxy - miny) / S + 1;
  std::vector<std::uint32_t>& cell_start = ws.cell_start;
  cell_start.assign(static_cast<std::size_t>(ncx * ncy) + 1, 0);
  auto cell_of = [&](const GridPoint& h) {
    return static_cast<std::size_t>(((h[0] - minx) / S) * ncy + (h[1] - miny) / S);
  };
  for (const auto& h : hot) ++cell_start[cell_of(h) + 1];
  std::partial_sum(cell_start.begin(), cell_start.end(), cell_start.begin());
  std::vector<std::uint32_t>& cell_items = ws.cell_items;
  cell_items.resize(hot.size());
  {
    std::vector<std::uint32_t>& fill = ws.fill;
    fill.assign(cell_start.begin(), cell_start.end() - 1);
    for (std::uint32_t i = 0; i < hot.size(); ++i) cell_items[fill[cell_of(hot[i])]++] = i;
  }
  // The points themselves in cell order: a column's cells are contiguous,
  // so the scan below reads memory in order.
  std::vector<GridPoint>& cell_pts = ws.cell_pts;
  cell_pts.resize(hot.size());
  for (std::size_t k = 0; k < hot.size(); ++k) cell_pts[k] = hot[cell_items[k]];

  // 3. Each edge through the hot pixels it meets, in order along it.
  std::vector<GraphEdge>& frags = ws.frags;
  frags.clear();
  frags.reserve(E.size() * 2);
  std::vector<std::pair<int128, std::uint32_t>>& hits = ws.hits;
  for (const GraphEdge& e : E) {
    const GridPoint& p = P[e.a];
    const GridPoint& q = P[e.b];
    const i64 dx = q[0] - p[0], dy = q[1] - p[1];  // dx >= 0 (a < b)
    const double ddx = double(dx), ddy = double(dy);
    const double half_l1 = (std::fabs(ddx) + std::fabs(ddy)) * (0.5 + 0x1p-50);
    hits.clear();
    const double margin =
        2.0 + 1e-12 * (std::fabs(double(p[1])) + std::fabs(double(q[1])) + std::fabs(double(dy)));
    for (i64 cx = (p[0] - minx) / S; cx <= (q[0] - minx) / S; ++cx) {
      const i64 x0 = std::max(p[0], minx + cx * S), x1 = std::min(q[0], minx + (cx + 1) * S - 1);
      double ya, yb;
      if (dx == 0) {
        ya = double(std::min(p[1], q[1]));
        yb = double(std::max(p[1], q[1]));
      } else {
        const double slope = double(dy) / double(dx);
        const double y0 = double(p[1]) + (double(x0 - p[0]) - 0.5) * slope;
        const double y1 = double(p[1]) + (double(x1 - p[0]) + 0.5) * slope;
        ya = std::max(std::min(y0, y1), double(std::min(p[1], q[1])));
        yb = std::min(std::max(y0, y1), double(std::max(p[1], q[1])));
      }
      const double lo = std::max(double(miny), std::floor(ya - margin));
      const double hi = std::min(double(maxy), std::ceil(yb + margin));
      if (lo > hi) continue;
      const i64 cy0 = (static_cast<i64>(lo) - miny) / S, cy1 = (static_cast<i64>(hi) - miny) / S;
      for (i64 cy = cy0; cy <= cy1; ++cy) {
        const std::size_t c = static_cast<std::size_t>(cx * ncy + cy);
        for (std::uint32_t k = cell_start[c]; k < cell_start[c + 1]; ++k) {
          const GridPoint& h = cell_pts[k];
          if (h[0] < x0 || h[0] > x1) continue;
          // Distance filter: the pixel meets the segment's line only if
          // |cross(q - p, h - p)| <= (|dx| + |dy|) / 2 (half the pixel's
          // width projected on the normal); in doubles the cross product is
          // off by at most 2^-50 of its terms' magnitude.
          {
            const double hx = double(h[0] - p[0]), hy = double(h[1] - p[1]);
            const double t1 = ddx * hy, t2 = ddy * hx;
            const double cr = std::fabs(t1 - t2);
            if (cr > half_l1 + 0x1p-50 * (std::fabs(t1) + std::fabs(t2)) + 1) continue;
          }
          if (!meets_pixel(p, q, h)) continue;
          const int128 key = int128(h[0] - p[0]) * dx + int128(h[1] - p[1]) * dy;
          hits.emplace_back(key, cell_items[k]);
        }
      }
    }
    std::sort(hits.begin(), hits.end());
    // p's and q's own pixels are hot and met, with the smallest and largest keys.
    for (std::size_t i = 0; i + 1 < hits.size(); ++i) {
      const std::uint32_t u = hits[i].second, v = hits[i + 1].second;
      if (u == v) continue;
      if (u < v)
        frags.push_back({u, v, e.w});
      else
        frags.push_back({v, u, -e.w});
    }
  }

  // 4. Merge coincident fragments.
  std::sort(frags.begin(), frags.end(), [](const GraphEdge& x, const GraphEdge& y) {
    return x.a < y.a || (x.a == y.a && x.b < y.b);
  });
  out.pts = hot;
  out.edges.clear();
  for (const GraphEdge& f : frags) {
    if (!out.edges.empty() && out.edges.back().a == f.a && out.edges.back().b == f.b)
      out.edges.back().w += f.w;
    else
      out.edges.push_back(f);
  }
  std::erase_if(out.edges, [](const GraphEdge& g) { return g.w == 0; });
}

GridGraph snap_round(const GridGraph& in) {
  GridGraph out;
  snap_round(in, out);
  return out;
}

}  // namespace clipkit::tess::detail
