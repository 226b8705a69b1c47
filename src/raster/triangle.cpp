// Triangle rasterization (include/clipkit/raster/triangle.hpp): the fixed
// edge-function path (setup in int128, traversal in int32 or int64, tiled or
// scanline), the float path (per-row boundaries confirmed by the exact
// orientation predicate) and the exact path (per-row GMP divisions).
#include "clipkit/raster/triangle.hpp"

#include <bit>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#if defined(__SSE2__)
#include <emmintrin.h>
#include <immintrin.h>  // AVX2 (the common span loop, chosen at run time)
#endif
#if defined(__SSE2__) && (defined(__GNUC__) || defined(__clang__))
#define CLIPKIT_SPAN_AVX2 1  // target attributes and __builtin_cpu_supports
#endif

#include "clipkit/core/error.hpp"
#include "clipkit/core/parallel.hpp"
#include "clipkit/core/rational.hpp"

namespace clipkit::raster {

namespace {

using i64 = std::int64_t;
using i128 = clipkit::int128;

constexpr int kTile = 8;
// draw_triangles bins draws of at least kMinBinnedTriangles triangles into
// screen tiles of at least DrawOptions::bin_size pixels (draw_binned);
// smaller draws, Binning::never, and coherent ones on one thread under
// Binning::automatic take the one-thread loop. Bins never hold more than
// kBinEntriesPerTriangle entries per triangle (plus kBinEntriesSlack): the
// tiles grow until they do, or until one tile is the framebuffer.
constexpr std::size_t kMinBinnedTriangles = 64;
constexpr std::size_t kBinEntriesPerTriangle = 4;
constexpr std::size_t kBinEntriesSlack = std::size_t{1} << 16;
// On one thread, a draw whose consecutive triangles mostly share a tile is
// not binned (coherent(): judged on this many pairs).
constexpr std::size_t kCoherenceSamples = 256;

void check_size(int width, int height) {
  if (width < 1 || height < 1 || width > 65536 || height > 65536)
    throw InvalidInput("triangle rasterization: framebuffer size " + std::to_string(width) + "x" +
                       std::to_string(height) + " outside 1x1 .. 65536x65536");
}

void check_fixed_coordinate(std::int32_t v, std::size_t vertex, const char* axis) {
  if (!FixedKernel::valid(v))
    FixedKernel::validate(v, "triangle vertex " + std::to_string(vertex) + " " + axis);
}

// ---- fixed path: traversal --------------------------------------------------

// One tile row at a time: the covered run of each of its (up to) 8 pixel rows
// is the union of the runs found in its tiles (a row of a convex region is
// one run), emitted when the tile row is done.
template <class T>
void traverse_tiled(const detail::FixedSetup& s, detail::SpanFn fn, void* ctx) {
  T a[3], b[3], lo_off[3], hi_off[3];
  for (int k = 0; k < 3; ++k) {
    a[k] = static_cast<T>(s.edge[k].a);
    b[k] = static_cast<T>(s.edge[k].b);
    // Extremes of a u + b v over one tile, u, v in [0, 7]: within S (header).
    const T au = static_cast<T>(a[k] * (kTile - 1)), bv = static_cast<T>(b[k] * (kTile - 1));
    lo_off[k] = static_cast<T>(std::min<T>(au, 0) + std::min<T>(bv, 0));
    hi_off[k] = static_cast<T>(std::max<T>(au, 0) + std::max<T>(bv, 0));
  }
#if defined(__SSE2__)
  // a c for the columns c = 0..3 and 4..7 of a tile (int32 path).
  __m128i col_lo[3], col_hi[3];
  if constexpr (std::is_same_v<T, std::int32_t>)
    for (int k = 0; k < 3; ++k) {
      col_lo[k] = _mm_setr_epi32(0, a[k], 2 * a[k], 3 * a[k]);
      col_hi[k] = _mm_setr_epi32(4 * a[k], 5 * a[k], 6 * a[k], 7 * a[k]);
    }
#endif
  const int ncols = s.ix1 - s.ix0 + 1, nrows = s.jy1 - s.jy0 + 1;
  for (int ty = 0; ty < s.nty; ++ty) {
    const int v = ty * kTile;
    const int rows = std::min(kTile, nrows - v);
    int lo[kTile], hi[kTile];
    for (int r = 0; r < kTile; ++r) {
      lo[r] = INT_MAX;
      hi[r] = INT_MIN;
    }
    bool seen = false;
    for (int tx = 0; tx < s.ntx; ++tx) {
      const int u = tx * kTile;
      const int cols = std::min(kTile, ncols - u);
      T t[3];
      for (int k = 0; k < 3; ++k)  // int64: exact, and inside the box, so within T
        t[k] = static_cast<T>(s.edge[k].f0 + s.edge[k].a * u + s.edge[k].b * v);
      if (static_cast<T>(t[0] + hi_off[0]) < 0 || static_cast<T>(t[1] + hi_off[1]) < 0 ||
          static_cast<T>(t[2] + hi_off[2]) < 0) {
        if (seen) break;  // past the run of tiles that meet the triangle
        continue;
      }
      seen = true;
      if ((static_cast<T>(t[0] + lo_off[0]) | static_cast<T>(t[1] + lo_off[1]) |
           static_cast<T>(t[2] + lo_off[2])) >= 0) {  // trivially accepted
        for (int r = 0; r < rows; ++r) {
          lo[r] = std::min(lo[r], u);
          hi[r] = std::max(hi[r], u + cols);
        }
        continue;
      }
      const unsigned colmask = (1u << cols) - 1u;
      for (int r = 0; r < rows; ++r) {
        const T r0 = static_cast<T>(t[0] + b[0] * r), r1 = static_cast<T>(t[1] + b[1] * r),
                r2 = static_cast<T>(t[2] + b[2] * r);
        unsigned mask = 0;
#if defined(__SSE2__)
        if constexpr (std::is_same_v<T, std::int32_t>) {
          // The row's 8 pixels as two vectors of 4 lanes: the sign bits of
          // the three edge values ORed (the same sums as below, in range).
          const __m128i e_lo =
              _mm_or_si128(_mm_or_si128(_mm_add_epi32(_mm_set1_epi32(r0), col_lo[0]),
                                        _mm_add_epi32(_mm_set1_epi32(r1), col_lo[1])),
                           _mm_add_epi32(_mm_set1_epi32(r2), col_lo[2]));
          const __m128i e_hi =
              _mm_or_si128(_mm_or_si128(_mm_add_epi32(_mm_set1_epi32(r0), col_hi[0]),
                                        _mm_add_epi32(_mm_set1_epi32(r1), col_hi[1])),
                           _mm_add_epi32(_mm_set1_epi32(r2), col_hi[2]));
          const unsigned neg = static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(e_lo))) |
                               static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(e_hi))) << 4;
          mask = ~neg & colmask;
        } else
#endif
        {
          for (int c = 0; c < kTile; ++c) {
            const T e =
                static_cast<T>(static_cast<T>(r0 + a[0] * c) | static_cast<T>(r1 + a[1] * c) |
                               static_cast<T>(r2 + a[2] * c));
            mask |= static_cast<unsigned>(e >= 0) << c;
          }
          mask &= colmask;
        }
        if (mask == 0) continue;
        lo[r] = std::min(lo[r], u + std::countr_zero(mask));
        hi[r] = std::max(hi[r], u + 32 - std::countl_zero(mask));
      }
    }
    for (int r = 0; r < rows; ++r)
      if (lo[r] < hi[r]) fn(ctx, s.jy0 + v + r, s.ix0 + lo[r], s.ix0 + hi[r]);
  }
}

// Every row of the box, left to right: skip to the run, walk to its end.
template <class T>
void traverse_scanline(const detail::FixedSetup& s, detail::SpanFn fn, void* ctx) {
  T a[3];
  for (int k = 0; k < 3; ++k) a[k] = static_cast<T>(s.edge[k].a);
  const int ncols = s.ix1 - s.ix0 + 1, nrows = s.jy1 - s.jy0 + 1;
  for (int v = 0; v < nrows; ++v) {
    T r[3];
    for (int k = 0; k < 3; ++k) r[k] = static_cast<T>(s.edge[k].f0 + s.edge[k].b * v);
    auto inside = [&](int c) {
      return static_cast<T>(static_cast<T>(r[0] + a[0] * c) | static_cast<T>(r[1] + a[1] * c) |
                            static_cast<T>(r[2] + a[2] * c)) >= 0;
    };
    int c = 0;
    while (c < ncols && !inside(c)) ++c;
    const int start = c;
    while (c < ncols && inside(c)) ++c;
    if (c > start) fn(ctx, s.jy0 + v, s.ix0 + start, s.ix0 + c);
  }
}

// Each row's run from the edges' bounds (Traversal::rows). An edge with
// a > 0 passes on u >= ceil(-(f0 + b v) / a), one with a < 0 on
// u <= floor((f0 + b v) / -a), one with a = 0 on the whole row or none. Each
// bound is floor(M(v) / d) for M(v) = M0 + s v and d > 0, kept as a quotient
// and a remainder in [0, d) that move by floor(s / d) and s mod d per row:
// two divisions per edge, then additions. Every M lies within S + |a| of 0
// on the box (|F| <= S there, header), and within S + |a| + |b| + 1 one row
// past it (the last update): T = int32 when S <= 2^30 for every edge (then
// each value is below 2^30 (1 + 2/7) + 1 < 2^31, since |a|, |b| <= S / 7 on a
// box padded to 8x8 tiles), int64 otherwise. A box cut from it (draw_binned)
// lies inside it, so the bound carries over. The runs are the tiled
// traversal's, row for row.
template <class T>
struct RowBound {
  T q, r, dq, dr, d;  // floor(M(v) / d) = q, M(v) - q d = r; per row + dq, + dr (mod d)
  // Branch-free: whether the remainder carries is as good as random from
  // row to row (a fractional slope), a mispredicted branch per edge and row.
  void next() {
    r = static_cast<T>(r + dr);
    const T carry = static_cast<T>(-static_cast<T>(r >= d));  // all ones or 0
    q = static_cast<T>(q + dq - carry);
    r = static_cast<T>(r - (d & carry));
  }
};

// floor(m / d), m mod d for d > 0 and |m| < 2^52, without an integer
// division (tens of cycles, not pipelined; six of them per triangle cost
// more than the rest of its traversal). The double quotient is m / d within
// a relative 2^-53, so less than 1/2 away: truncated, it is floor(m / d) - 1,
// floor(m / d) or floor(m / d) + 1, and the exact remainder m - t d says
// which (below 0, in [0, d), at least d).
template <class T>
void floor_divmod(T m, T d, T& q, T& r) {
  using W = std::int64_t;  // t d is within d of m: no overflow in int64
  W t = static_cast<W>(static_cast<double>(m) / static_cast<double>(d));
  W rem = W(m) - t * W(d);
  const bool low = rem < 0, high = rem >= W(d);
  t += W(high) - W(low);
  rem += (low ? W(d) : 0) - (high ? W(d) : 0);
  q = static_cast<T>(t);
  r = static_cast<T>(rem);
}

// The rows v0 .. v1 with NL lower and NU upper bounds (counts fixed at
// compile time, so the bounds stay in registers).
template <class T, int NL, int NU>
void rows_loop(const detail::FixedSetup& s, RowBound<T>* lower, RowBound<T>* upper, int v0, int v1,
               T ncols, detail::SpanFn fn, void* ctx) {
  RowBound<T> lb[NL > 0 ? NL : 1], ub[NU > 0 ? NU : 1];
  for (int k = 0; k < NL; ++k) lb[k] = lower[k];
  for (int k = 0; k < NU; ++k) ub[k] = upper[k];
  for (int v = v0; v <= v1; ++v) {
    T lo = 0, hi = ncols;
    for (int k = 0; k < NL; ++k) {
      lo = std::max(lo, lb[k].q);
      lb[k].next();
    }
    for (int k = 0; k < NU; ++k) {
      hi = std::min(hi, static_cast<T>(ub[k].q + 1));
      ub[k].next();
    }
    if (lo < hi) fn(ctx, s.jy0 + v, s.ix0 + static_cast<int>(lo), s.ix0 + static_cast<int>(hi));
  }
}

// rows_loop<T, k / 3, k % 3> for k = 0 .. 8.
template <class T, int... K>
constexpr auto rows_loops(std::integer_sequence<int, K...>) {
  using Loop = void (*)(const detail::FixedSetup&, RowBound<T>*, RowBound<T>*, int, int, T,
                        detail::SpanFn, void*);
  return std::array<Loop, sizeof...(K)>{&rows_loop<T, K / 3, K % 3>...};
}

template <class T>
void traverse_rows(const detail::FixedSetup& s, detail::SpanFn fn, void* ctx) {
  const int ncols = s.ix1 - s.ix0 + 1, nrows = s.jy1 - s.jy0 + 1;
  // Rows: an edge with a = 0 passes on the whole row iff f0 + b v >= 0,
  // so it limits the rows instead (a dropped edge, (0, 0, 0), passes on all).
  T v0 = 0, v1 = static_cast<T>(nrows - 1);
  for (const detail::FixedEdge& e : s.edge) {
    if (e.a != 0) continue;
    const T f0 = static_cast<T>(e.f0), b = static_cast<T>(e.b);
    T q, r;
    if (b > 0) {  // v >= ceil(-f0 / b)
      floor_divmod(static_cast<T>(b - 1 - f0), b, q, r);
      v0 = std::max(v0, q);
    } else if (b < 0) {  // v <= floor(f0 / -b)
      floor_divmod(f0, static_cast<T>(-b), q, r);
      v1 = std::min(v1, q);
    } else if (f0 < 0) {
      return;
    }
  }
  if (v0 > v1) return;
  RowBound<T> lower[3], upper[3];
  int nl = 0, nu = 0;
  const auto bound = [&](T m0, T step, T d) {
    RowBound<T> b;
    b.d = d;
    // M(v0) = m0 + step v0: a value of F (plus a - 1) inside the box.
    floor_divmod(static_cast<T>(m0 + step * v0), d, b.q, b.r);
    floor_divmod(step, d, b.dq, b.dr);
    return b;
  };
  for (const detail::FixedEdge& e : s.edge) {
    const T f0 = static_cast<T>(e.f0), a = static_cast<T>(e.a), b = static_cast<T>(e.b);
    if (a > 0)
      lower[nl++] = bound(static_cast<T>(a - 1 - f0), static_cast<T>(-b), a);
    else if (a < 0)
      upper[nu++] = bound(f0, b, static_cast<T>(-a));
  }
  const int r0 = static_cast<int>(v0), r1 = static_cast<int>(v1);
  const T nc = static_cast<T>(ncols);
  // At most two lower and two upper bounds: the dy of the three edges sum to 0.
  constexpr auto loops = rows_loops<T>(std::make_integer_sequence<int, 9>{});
  loops[static_cast<std::size_t>(nl * 3 + nu)](s, lower, upper, r0, r1, nc, fn, ctx);
}

// ---- float path -------------------------------------------------------------

struct FloatEdge {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int sdy = 0;  // sign of y1 - y0 (exact)
  bool incl = false;
};

FloatEdge float_edge(const Point2<double>& p, const Point2<double>& q, TieRule tie) {
  FloatEdge e{p.x, p.y, q.x, q.y, FloatKernel::compare(q.y, p.y), false};
  const int sdx = FloatKernel::compare(q.x, p.x);
  e.incl = e.sdy < 0 || (e.sdy == 0 && (tie == TieRule::bottom_left ? sdx > 0 : sdx < 0));
  return e;
}

// The edge test at sample (sx, sy), exact (Shewchuk's filter + expansions).
bool passes(const FloatEdge& e, double sx, double sy) {
  const int s = FloatKernel::diff_det_sign(e.x1, e.x0, sy, e.y0, e.y1, e.y0, sx, e.x0);
  return s > 0 || (s == 0 && e.incl);
}

// First i in [lo, hi] with p(i) for p monotone (false... true...), or hi + 1;
// starts at the guess g and gallops, so a good guess costs two tests.
template <class P>
int first_true(int lo, int hi, int g, P&& p) {
  g = std::clamp(g, lo, hi + 1);
  int f, t;  // p(f) false or f = lo - 1; p(t) true or t = hi + 1
  if (g == hi + 1 || p(g)) {
    t = g;
    for (int step = 1;; step *= 2) {
      const int m = t - step;
      if (m < lo) {
        f = lo - 1;
        break;
      }
      if (!p(m)) {
        f = m;
        break;
      }
      t = m;
    }
  } else {
    f = g;
    for (int step = 1;; step *= 2) {
      const int m = f + step;
      if (m > hi) {
        t = hi + 1;
        break;
      }
      if (p(m)) {
        t = m;
        break;
      }
      f = m;
    }
  }
  while (t - f > 1) {
    const int m = f + (t - f) / 2;
    if (p(m))
      t = m;
    else
      f = m;
  }
  return t;
}

int clamp_to_int(double v, int lo, int hi) {
  if (!(v >= lo)) return lo;  // also NaN
  if (v > hi) return hi;
  return static_cast<int>(v);
}

std::vector<Span> float_spans(Point2<double> a, Point2<double> b, Point2<double> c, int width,
                              int height, TieRule tie) {
  std::vector<Span> out;
  const int o = orient<FloatKernel>(a, b, c);
  if (o == 0) return out;
  if (o < 0) std::swap(b, c);
  const FloatEdge e[3] = {float_edge(a, b, tie), float_edge(b, c, tie), float_edge(c, a, tie)};
  // Samples that can be covered lie in [xmin, xmax) x [ymin, ymax]; one pixel of slack.
  const double xmin = std::min({a.x, b.x, c.x}), xmax = std::max({a.x, b.x, c.x});
  const double ymin = std::min({a.y, b.y, c.y}), ymax = std::max({a.y, b.y, c.y});
  const int clo = clamp_to_int(std::floor(xmin) - 1, 0, width - 1);
  const int chi = clamp_to_int(std::ceil(xmax), 0, width - 1);
  const int jlo = clamp_to_int(std::floor(ymin) - 1, 0, height - 1);
  const int jhi = clamp_to_int(std::ceil(ymax), 0, height - 1);
  if (xmax < 0 || ymax < 0 || xmin > width || ymin > height) return out;
  for (int j = jlo; j <= jhi; ++j) {
    const double sy = j + 0.5;
    int lo = clo, hi = chi;
    for (const FloatEdge& ed : e) {
      if (lo > hi) break;
      if (ed.sdy == 0) {  // the test does not depend on x
        if (!passes(ed, lo + 0.5, sy)) hi = lo - 1;
        continue;
      }
      // Where the edge's line crosses the row; the first sample right of it.
      const double xc = ed.x0 + (ed.x1 - ed.x0) * ((sy - ed.y0) / (ed.y1 - ed.y0));
      const int g = clamp_to_int(std::ceil(xc - 0.5), lo, hi + 1);
      auto pass = [&](int i) { return passes(ed, i + 0.5, sy); };
      if (ed.sdy < 0) {  // E grows with x: passing samples are a suffix
        lo = first_true(lo, hi, g, pass);
      } else {  // a prefix
        hi = first_true(lo, hi, g, [&](int i) { return !pass(i); }) - 1;
      }
    }
    if (lo <= hi) out.push_back(Span{j, lo, hi + 1});
  }
  return out;
}

// ---- exact path -------------------------------------------------------------

// E(i, j) * L = a i + b j + c with integers (L > 0 the common denominator);
// the edge passes at (i, j) iff a i + b j + c >= t, t = 0 if included else 1.
struct ExactEdge {
  mpz_class a, b, c;  // c already has t subtracted
};

ExactEdge exact_edge(const Point2<Rational>& p, const Point2<Rational>& q, TieRule tie) {
  const Rational dx = q.x - p.x, dy = q.y - p.y;
  const int sdx = sgn(dx), sdy = sgn(dy);
  const bool incl = sdy < 0 || (sdy == 0 && (tie == TieRule::bottom_left ? sdx > 0 : sdx < 0));
  const Rational half(1, 2);
  const Rational cc = dx * (half - p.y) - dy * (half - p.x);
  mpz_class l;
  mpz_lcm(l.get_mpz_t(), dx.get_den_mpz_t(), dy.get_den_mpz_t());
  mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), cc.get_den_mpz_t());
  const Rational lq(l);
  ExactEdge e;
  e.a = Rational(-dy * lq).get_num();
  e.b = Rational(dx * lq).get_num();
  e.c = Rational(cc * lq).get_num();
  if (!incl) e.c -= 1;
  return e;
}

int floor_clamped(const Rational& v, int lo, int hi, bool ceil) {
  mpz_class q;
  if (ceil)
    mpz_cdiv_q(q.get_mpz_t(), v.get_num_mpz_t(), v.get_den_mpz_t());
  else
    mpz_fdiv_q(q.get_mpz_t(), v.get_num_mpz_t(), v.get_den_mpz_t());
  if (cmp(q, lo) < 0) return lo;
  if (cmp(q, hi) > 0) return hi;
  return static_cast<int>(q.get_si());
}

std::vector<Span> exact_spans(Point2<Rational> a, Point2<Rational> b, Point2<Rational> c, int width,
                              int height, TieRule tie) {
  std::vector<Span> out;
  const int o = orient<ExactKernel>(a, b, c);
  if (o == 0) return out;
  if (o < 0) std::swap(b, c);
  const ExactEdge e[3] = {exact_edge(a, b, tie), exact_edge(b, c, tie), exact_edge(c, a, tie)};
  auto mn = [](const Rational& p, const Rational& q) -> const Rational& { return p < q ? p : q; };
  auto mx = [](const Rational& p, const Rational& q) -> const Rational& { return p < q ? q : p; };
  const Rational& ymin = mn(a.y, mn(b.y, c.y));
  const Rational& ymax = mx(a.y, mx(b.y, c.y));
  // Rows whose sample can be covered: j + 1/2 in [ymin, ymax], with slack.
  const int jlo = std::max(floor_clamped(ymin, -1, height, false) - 1, 0);
  const int jhi = std::min(floor_clamped(ymax, -1, height, true), height - 1);
  mpz_class r, q;
  for (int j = jlo; j <= jhi; ++j) {
    long lo = 0, hi = width - 1;
    for (const ExactEdge& ed : e) {
      // r = b j + c; the edge passes at i iff a i + r >= 0.
      mpz_mul_si(r.get_mpz_t(), ed.b.get_mpz_t(), j);
      r += ed.c;
      const int sa = sgn(ed.a);
      if (sa == 0) {
        if (sgn(r) < 0) hi = lo - 1;
      } else if (sa > 0) {  // i >= ceil(-r / a)
        mpz_neg(r.get_mpz_t(), r.get_mpz_t());
        mpz_cdiv_q(q.get_mpz_t(), r.get_mpz_t(), ed.a.get_mpz_t());
        if (cmp(q, hi) > 0)
          lo = hi + 1;
        else if (cmp(q, lo) > 0)
          lo = q.get_si();
      } else {  // i <= floor(r / -a)
        mpz_neg(q.get_mpz_t(), ed.a.get_mpz_t());
        mpz_fdiv_q(q.get_mpz_t(), r.get_mpz_t(), q.get_mpz_t());
        if (cmp(q, lo) < 0)
          hi = lo - 1;
        else if (cmp(q, hi) < 0)
          hi = q.get_si();
      }
      if (lo > hi) break;
    }
    if (lo <= hi)
      out.push_back(Span{j, static_cast<std::int32_t>(lo), static_cast<std::int32_t>(hi + 1)});
  }
  return out;
}

// ---- fixed path: spans ------------------------------------------------------

std::vector<Span> fixed_spans(Point2<std::int32_t> a, Point2<std::int32_t> b,
                              Point2<std::int32_t> c, int width, int height,
                              const TriangleOptions& o) {
  std::vector<Span> out;
  detail::FixedSetup s;
  if (!detail::setup_fixed(a, b, c, width, height, o.tie, o.subpixel_bits, o.arithmetic, s))
    return out;
  out.reserve(static_cast<std::size_t>(s.jy1 - s.jy0 + 1));
  detail::traverse_fixed(
      s, o.traversal,
      [](void* ctx, int j, int x0, int x1) {
        static_cast<std::vector<Span>*>(ctx)->push_back(Span{j, x0, x1});
      },
      &out);
  return out;
}

void check_fixed_args(Point2<std::int32_t> a, Point2<std::int32_t> b, Point2<std::int32_t> c,
                      int width, int height, int subpixel_bits) {
  check_size(width, height);
  FixedKernel::check_frac_bits(subpixel_bits);
  const Point2<std::int32_t> p[3] = {a, b, c};
  for (std::size_t k = 0; k < 3; ++k) {
    check_fixed_coordinate(p[k].x, k, "x");
    check_fixed_coordinate(p[k].y, k, "y");
  }
}

void check_unit(float v, std::size_t vertex, const char* what) {
  if (!(v >= 0.0f && v <= 1.0f))
    throw InvalidInput("vertex " + std::to_string(vertex) + " " + what + " = " + format_double(v) +
                       " is not in [0, 1]");
}

}  // namespace

// ---- fixed path: setup ------------------------------------------------------

namespace detail {

bool setup_fixed(Point2<std::int32_t> a, Point2<std::int32_t> b, Point2<std::int32_t> c, int width,
                 int height, TieRule tie, int subpixel_bits, EdgeArithmetic arithmetic,
                 FixedSetup& s) {
  const i128 area2 =
      i128(i64(b.x) - a.x) * (i64(c.y) - a.y) - i128(i64(b.y) - a.y) * (i64(c.x) - a.x);
  s.area2 = area2;
  if (area2 == 0) return false;
  if (area2 < 0) std::swap(b, c);
  const int B = subpixel_bits;
  const i64 one = i64(1) << B;  // 2^B
  // Pixels whose sample (doubled: (2i + 1) 2^B) lies in [2 min, 2 max]:
  // ceil and floor of (2 v - 2^B) / 2^(B+1), as arithmetic shifts.
  auto first = [&](i64 mn) { return -((one - 2 * mn) >> (B + 1)); };
  auto last = [&](i64 mx) { return (2 * mx - one) >> (B + 1); };
  const i64 i0 = std::max<i64>(first(std::min({a.x, b.x, c.x})), 0);
  const i64 i1 = std::min<i64>(last(std::max({a.x, b.x, c.x})), width - 1);
  const i64 j0 = std::max<i64>(first(std::min({a.y, b.y, c.y})), 0);
  const i64 j1 = std::min<i64>(last(std::max({a.y, b.y, c.y})), height - 1);
  if (i0 > i1 || j0 > j1) return false;
  s.ix0 = static_cast<int>(i0);
  s.ix1 = static_cast<int>(i1);
  s.jy0 = static_cast<int>(j0);
  s.jy1 = static_cast<int>(j1);
  s.ntx = static_cast<int>((i1 - i0 + kTile) / kTile);
  s.nty = static_cast<int>((j1 - j0 + kTile) / kTile);
  const i64 wp1 = i64(s.ntx) * kTile - 1, hp1 = i64(s.nty) * kTile - 1;  // Wp - 1, Hp - 1
  const i64 ox2 = (2 * i0 + 1) << B, oy2 = (2 * j0 + 1) << B;            // first sample, doubled
  const Point2<std::int32_t> v[3] = {a, b, c};
  // The edge set-up in W = i64 or i128. int64 suffices when every product
  // fits: |v| < 2^26 subpixels and B <= 8 give |dx|, |dy| < 2^27 and
  // |first sample - 2 p| < 2^25 + 2^27 (the first sample is inside the
  // framebuffer: < 2 * 65536 * 2^8), so |g| < 2^56; with Wp, Hp <= 65536 + 8,
  // |au|, |bv| < 2^44: no sum reaches 2^62. Both give the same values.
  const auto edges = [&]<class W>() {
    bool fits32 = true, rows32 = true;
    for (int k = 0; k < 3; ++k) {
      const Point2<std::int32_t>& p = v[k];
      const Point2<std::int32_t>& q = v[k == 2 ? 0 : k + 1];
      const i64 dx = i64(q.x) - p.x, dy = i64(q.y) - p.y;
      // Bitwise, not ||: the sign of dy is as good as random per edge.
      const bool incl =
          (unsigned(dy < 0) |
           (unsigned(dy == 0) & unsigned(tie == TieRule::bottom_left ? dx > 0 : dx < 0))) != 0;
      const W g = W(dx) * (oy2 - 2 * i64(p.y)) - W(dy) * (ox2 - 2 * i64(p.x));
      const W qq = g >> (B + 1);  // floor (arithmetic shift)
      const W rem = g - (qq << (B + 1));
      const W f0 = qq - ((rem == 0 && !incl) ? 1 : 0);
      const i64 ea = -dy, eb = dx;
      const W au = W(ea) * wp1, bv = W(eb) * hp1;
      const W lo = f0 + std::min<W>(au, 0) + std::min<W>(bv, 0);
      const W hi = f0 + std::max<W>(au, 0) + std::max<W>(bv, 0);
      if (hi < 0) return false;  // the edge fails on the whole box
      if (lo >= 0) {             // passes on the whole box: drop it
        s.edge[k] = FixedEdge{0, 0, 0};
        continue;
      }
      // lo < 0 <= hi: |F| <= hi - lo = S < 2^50 on the box.
      s.edge[k] = FixedEdge{static_cast<i64>(f0), ea, eb};
      if (hi - lo > INT32_MAX) fits32 = false;
      if (hi - lo > (W(1) << 30)) rows32 = false;
    }
    s.int32 = fits32 && arithmetic == EdgeArithmetic::automatic;
    s.int32_rows = rows32 && arithmetic == EdgeArithmetic::automatic;
    return true;
  };
  constexpr i64 kSmall = i64(1) << 26;
  const auto small = [&](const Point2<std::int32_t>& p) {
    return p.x > -kSmall && p.x < kSmall && p.y > -kSmall && p.y < kSmall;
  };
  if (B <= 8 && small(a) && small(b) && small(c)) return edges.template operator()<i64>();
  return edges.template operator()<i128>();
}

void traverse_fixed(const FixedSetup& s, Traversal traversal, SpanFn fn, void* ctx) {
  if (traversal == Traversal::rows) {
    if (s.int32_rows)
      traverse_rows<std::int32_t>(s, fn, ctx);
    else
      traverse_rows<std::int64_t>(s, fn, ctx);
  } else if (traversal == Traversal::tiled) {
    if (s.int32)
      traverse_tiled<std::int32_t>(s, fn, ctx);
    else
      traverse_tiled<std::int64_t>(s, fn, ctx);
  } else {
    if (s.int32)
      traverse_scanline<std::int32_t>(s, fn, ctx);
    else
      traverse_scanline<std::int64_t>(s, fn, ctx);
  }
}

void setup_varyings(const Vertex& v0, const Vertex& v1, const Vertex& v2, const FixedSetup& s,
                    int subpixel_bits, Interpolation interpolation, VaryingSetup& out) {
  const int B = subpixel_bits;
  const i64 ox2 = (2 * i64(s.ix0) + 1) << B, oy2 = (2 * i64(s.jy0) + 1) << B;
  // Positions in pixels relative to the first sample: exact doubles (< 2^42 * 2^-(B+1)).
  const Vertex* v[3] = {&v0, &v1, &v2};
  const double half_unit = 1.0 / static_cast<double>(i64(2) << B);  // 2^-(B+1), exact
  double X[3], Y[3];
  for (int k = 0; k < 3; ++k) {
    X[k] = static_cast<double>(2 * i64(v[k]->x) - ox2) * half_unit;
    Y[k] = static_cast<double>(2 * i64(v[k]->y) - oy2) * half_unit;
  }
  const double dx1 = X[1] - X[0], dy1 = Y[1] - Y[0], dx2 = X[2] - X[0], dy2 = Y[2] - Y[0];
  // 2^-2B as (2 * 2^-(B+1))^2, exact; one rounding in the int128 -> double conversion.
  const double d = static_cast<double>(s.area2) * (4.0 * half_unit * half_unit);
  // One division per triangle: the gradients are (...) * (1 / d), two
  // roundings instead of one (a relative error of at most 2u more; the
  // planes are estimates in double either way, see the header).
  const double inv_d = 1.0 / d;
  auto plane = [&](double f0, double f1, double f2) {
    const double df1 = f1 - f0, df2 = f2 - f0;
    Plane p;
    p.du = (df1 * dy2 - df2 * dy1) * inv_d;
    p.dv = (df2 * dx1 - df1 * dx2) * inv_d;
    p.o = f0 - p.du * X[0] - p.dv * Y[0];
    return p;
  };
  out.z = plane(v0.z, v1.z, v2.z);
  out.perspective = interpolation == Interpolation::perspective && !(v0.w == v1.w && v1.w == v2.w);
  if (out.perspective) {
    const double q0 = 1.0 / v0.w, q1 = 1.0 / v1.w, q2 = 1.0 / v2.w;
    out.q = plane(q0, q1, q2);
    for (std::size_t k = 0; k < kMaxVaryings; ++k)
      out.f[k] = plane(v0.attr[k] * q0, v1.attr[k] * q1, v2.attr[k] * q2);
  } else {
    out.q = Plane{};
    for (std::size_t k = 0; k < kMaxVaryings; ++k)
      out.f[k] = plane(v0.attr[k], v1.attr[k], v2.attr[k]);
  }
}

void check_raster_args(int width, int height, int subpixel_bits) {
  check_size(width, height);
  FixedKernel::check_frac_bits(subpixel_bits);
}

namespace {
SpanIsa g_span_isa = SpanIsa::automatic;
}

void set_span_isa(SpanIsa isa) {
  g_span_isa = isa;
}

SpanIsa span_isa() {
#if defined(CLIPKIT_SPAN_AVX2)
  static const SpanIsa best = __builtin_cpu_supports("avx2") ? SpanIsa::avx2 : SpanIsa::sse2;
#else
  constexpr SpanIsa best = SpanIsa::sse2;
#endif
  if (g_span_isa == SpanIsa::automatic) return best;
  return g_span_isa == SpanIsa::avx2 ? best : SpanIsa::sse2;  // never an ISA the CPU lacks
}

void check_bin_size(int bin_size) {
  if (bin_size < kTile || bin_size > 65536 || bin_size % kTile != 0)
    throw InvalidInput("draw_triangles: bin_size " + std::to_string(bin_size) +
                       " is not a multiple of 8 in 8 .. 65536");
}

namespace {

// Whether check_vertex passes and, with unit_colours, every attribute is in
// [0, 1]; branch-free, throws nothing.
bool vertex_in_range(const Vertex& v, bool unit_colours) {
  // Non-short-circuit ANDs: one branch per vertex, not one per test.
  unsigned ok = unsigned(FixedKernel::valid(v.x)) & unsigned(FixedKernel::valid(v.y));
  const float z = static_cast<float>(v.z);  // as check_unit(v.z) sees it
  ok &= unsigned(z >= 0.0f) & unsigned(z <= 1.0f);
  ok &= unsigned(std::isfinite(v.w)) & unsigned(v.w > 0.0f);
  for (std::size_t k = 0; k < kMaxVaryings; ++k) {
    const float a = v.attr[k];
    ok &= unit_colours ? unsigned(a >= 0.0f) & unsigned(a <= 1.0f) : unsigned(std::isfinite(a));
  }
  return ok != 0;
}

}  // namespace

void check_triangles(const char* who, std::span<const Vertex> vertices,
                     std::span<const std::uint32_t> indices, bool unit_colours) {
  if (indices.size() % 3 != 0)
    throw InvalidInput(std::string(who) + ": " + std::to_string(indices.size()) +
                       " indices is not a multiple of 3");
  std::uint32_t largest = 0;
  for (const std::uint32_t i : indices) largest = std::max(largest, i);
  if (!indices.empty() && largest >= vertices.size())
    for (std::size_t k = 0; k < indices.size(); ++k)
      if (indices[k] >= vertices.size())
        throw InvalidInput(std::string(who) + ": index " + std::to_string(k) + " = " +
                           std::to_string(indices[k]) + " is not below the vertex count " +
                           std::to_string(vertices.size()));
  // The branch-free test of every vertex first; the checks that name the
  // first bad value only when one fails.
  unsigned all = 1;
  for (const Vertex& v : vertices) all &= unsigned(vertex_in_range(v, unit_colours));
  if (all != 0) return;
  static const char* const names[kMaxVaryings] = {"red", "green", "blue", "alpha"};
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    check_vertex(vertices[k], k);
    if (unit_colours)
      for (std::size_t c = 0; c < kMaxVaryings; ++c) check_unit(vertices[k].attr[c], k, names[c]);
  }
}

void check_vertex(const Vertex& v, std::size_t index) {
  check_fixed_coordinate(v.x, index, "x");
  check_fixed_coordinate(v.y, index, "y");
  check_unit(v.z, index, "z");
  if (!(std::isfinite(v.w) && v.w > 0.0f))
    throw InvalidInput("vertex " + std::to_string(index) + " w = " + format_double(v.w) +
                       " is not finite and > 0");
  for (std::size_t k = 0; k < kMaxVaryings; ++k)
    if (!std::isfinite(v.attr[k]))
      throw InvalidInput("vertex " + std::to_string(index) + " attribute " + std::to_string(k) +
                         " = " + format_double(v.attr[k]) + " is not finite");
}

}  // namespace detail

FixedPath fixed_triangle_path(Point2<std::int32_t> a, Point2<std::int32_t> b,
                              Point2<std::int32_t> c, int width, int height,
                              const TriangleOptions& o) {
  check_fixed_args(a, b, c, width, height, o.subpixel_bits);
  detail::FixedSetup s;
  if (!detail::setup_fixed(a, b, c, width, height, o.tie, o.subpixel_bits, o.arithmetic, s))
    return FixedPath::empty;
  return s.int32 ? FixedPath::int32 : FixedPath::int64;
}

// One rasterizer per kernel (each its own arithmetic: int32/int64/int128
// edge functions on the subpixel grid, exact float expansions, rationals):
// the kernel selects it by specialization.
template <>
std::vector<Span> triangle_spans<FixedKernel>(const Point2<std::int32_t>& a,
                                              const Point2<std::int32_t>& b,
                                              const Point2<std::int32_t>& c, int width, int height,
                                              const TriangleOptions& options) {
  check_fixed_args(a, b, c, width, height, options.subpixel_bits);
  return fixed_spans(a, b, c, width, height, options);
}
template <>
std::vector<Span> triangle_spans<FloatKernel>(const Point2<double>& a, const Point2<double>& b,
                                              const Point2<double>& c, int width, int height,
                                              const TriangleOptions& options) {
  check_size(width, height);
  const Point2<double> p[3] = {a, b, c};
  for (std::size_t k = 0; k < 3; ++k) {
    if ((int(FloatKernel::valid(p[k].x)) & int(FloatKernel::valid(p[k].y))) != 0) continue;
    FloatKernel::validate(p[k].x, "triangle vertex " + std::to_string(k) + " x");
    FloatKernel::validate(p[k].y, "triangle vertex " + std::to_string(k) + " y");
  }
  return float_spans(a, b, c, width, height, options.tie);
}
template <>
std::vector<Span> triangle_spans<ExactKernel>(const Point2<Rational>& a, const Point2<Rational>& b,
                                              const Point2<Rational>& c, int width, int height,
                                              const TriangleOptions& options) {
  check_size(width, height);
  return exact_spans(a, b, c, width, height, options.tie);
}

template <Kernel K>
CoverageMask triangle_coverage(const Point2<typename K::FT>& a, const Point2<typename K::FT>& b,
                               const Point2<typename K::FT>& c, int width, int height,
                               const TriangleOptions& options) {
  const std::vector<Span> spans = triangle_spans<K>(a, b, c, width, height, options);
  CoverageMask mask(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  for (const Span& sp : spans) {
    const std::size_t row = static_cast<std::size_t>(sp.y) * static_cast<std::size_t>(width);
    std::fill(mask.begin() + static_cast<std::ptrdiff_t>(row + sp.x0),
              mask.begin() + static_cast<std::ptrdiff_t>(row + sp.x1), std::uint8_t{1});
  }
  return mask;
}

template CoverageMask triangle_coverage<FloatKernel>(const Point2<double>&, const Point2<double>&,
                                                     const Point2<double>&, int, int,
                                                     const TriangleOptions&);
template CoverageMask triangle_coverage<FixedKernel>(const Point2<std::int32_t>&,
                                                     const Point2<std::int32_t>&,
                                                     const Point2<std::int32_t>&, int, int,
                                                     const TriangleOptions&);
template CoverageMask triangle_coverage<ExactKernel>(const Point2<Rational>&,
                                                     const Point2<Rational>&,
                                                     const Point2<Rational>&, int, int,
                                                     const TriangleOptions&);

// ---- the renderer -----------------------------------------------------------

namespace {

// unorm8 of a float clamped to [0, 1] (NaN to 0): c * 255 is exact in double
// (24 x 8 bits), and adding and subtracting 2^52 rounds it to the nearest
// integer, ties to even (the only tie, 127.5, goes to 128), in the default
// rounding mode: branch-free, for the per-fragment loop.
inline std::uint8_t to_unorm8(float c) {
  const double v = c > 0.0f ? (c < 1.0f ? static_cast<double>(c) : 1.0) : 0.0;
  const double r = (v * 255.0 + 0x1p52) - 0x1p52;
  return static_cast<std::uint8_t>(static_cast<int>(r));
}

inline Rgba8 pack_color(const std::array<float, kMaxVaryings>& attr) {
  return Rgba8{to_unorm8(attr[0]), to_unorm8(attr[1]), to_unorm8(attr[2]), to_unorm8(attr[3])};
}

}  // namespace

Rgba8 fragment_color(const std::array<float, kMaxVaryings>& attr) {
  return pack_color(attr);
}

namespace {

struct SpanCtx {
  Framebuffer* fb;
  const detail::FixedSetup* s;
  const detail::VaryingSetup* vs;
  int width;
  float* segmax = nullptr;  // coarse depth: max (min) depth per 8-pixel row segment, < 0 unknown
  int segs = 0;             // segments per row
  DepthFunc func = DepthFunc::less;
  int bits = 0;  // fixed depth formats: N
  bool incremental = false;
  bool avx2 = false;  // the common span loop in AVX2 (detail::span_isa)
};

constexpr int kSeg = 8;

#if defined(CLIPKIT_SPAN_AVX2)
// What the AVX2 span loop needs of a span: its rows, the first pixel's u
// and the planes' row values and steps.
struct SpanRun {
  float* drow;
  Rgba8* crow;
  double u0;  // u of the run's first pixel
  double zr, zdu, qr, qdu;
  std::array<double, kMaxVaryings> fr, du;
};

// The common case (GL_LESS, float depth, per-pixel depth, writes, COPY),
// four pixels a step, the pixels as lanes: z, the test, and the colour of
// the four pixels in vectors of four doubles, lane by lane the operations
// (and so the roundings) of the scalar loop; the depths and colours of the
// passing pixels stored by masked stores, and nothing read or written past
// the run's end (masked loads). True if a depth was written.
template <bool Perspective>
__attribute__((target("avx2"))) bool shade_run_avx2(const SpanRun& r, int a, int b) {
  __m256d u = _mm256_add_pd(_mm256_set1_pd(r.u0), _mm256_set_pd(3.0, 2.0, 1.0, 0.0));
  const __m256d four = _mm256_set1_pd(4.0), zero_d = _mm256_setzero_pd(),
                one_d = _mm256_set1_pd(1.0), k255 = _mm256_set1_pd(255.0);
  const __m256d zr = _mm256_set1_pd(r.zr), zdu = _mm256_set1_pd(r.zdu);
  const __m256d qr = _mm256_set1_pd(r.qr), qdu = _mm256_set1_pd(r.qdu);
  __m256d fr[kMaxVaryings], du[kMaxVaryings];
  for (std::size_t k = 0; k < kMaxVaryings; ++k) {
    fr[k] = _mm256_set1_pd(r.fr[k]);
    du[k] = _mm256_set1_pd(r.du[k]);
  }
  const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
  const __m128i lanes = _mm_set_epi32(3, 2, 1, 0);
  // RGBA bytes from [R0..R3 G0..G3 B0..B3 A0..A3].
  const __m128i interleave = _mm_setr_epi8(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15);
  __m128i any = _mm_setzero_si128();
  for (int i = a; i < b; i += 4, u = _mm256_add_pd(u, four)) {
    const __m128i valid = _mm_cmpgt_epi32(_mm_set1_epi32(b - i), lanes);
    // min(1, max(0, z)) in this operand order passes a NaN through (clamp).
    const __m256d zc =
        _mm256_min_pd(one_d, _mm256_max_pd(zero_d, _mm256_add_pd(zr, _mm256_mul_pd(zdu, u))));
    const __m128 z = _mm256_cvtpd_ps(zc);
    const __m128 stored = _mm_maskload_ps(r.drow + i, valid);
    const __m128i pass = _mm_and_si128(valid, _mm_castps_si128(_mm_cmp_ps(z, stored, _CMP_LT_OQ)));
    _mm_maskstore_ps(r.drow + i, pass, z);
    any = _mm_or_si128(any, pass);
    __m256d inv = one_d;
    if constexpr (Perspective) inv = _mm256_div_pd(one_d, _mm256_add_pd(qr, _mm256_mul_pd(qdu, u)));
    __m128i c[kMaxVaryings];
    for (std::size_t k = 0; k < kMaxVaryings; ++k) {
      __m256d v = _mm256_add_pd(fr[k], _mm256_mul_pd(du[k], u));
      if constexpr (Perspective) v = _mm256_mul_pd(v, inv);
      const __m128 f = _mm_min_ps(_mm_max_ps(_mm256_cvtpd_ps(v), zero), one);
      c[k] = _mm256_cvtpd_epi32(_mm256_mul_pd(_mm256_cvtps_pd(f), k255));
    }
    const __m128i bytes =
        _mm_packus_epi16(_mm_packs_epi32(c[0], c[1]), _mm_packs_epi32(c[2], c[3]));
    _mm_maskstore_epi32(reinterpret_cast<int*>(r.crow + i), pass,
                        _mm_shuffle_epi8(bytes, interleave));
  }
  return _mm_testz_si128(any, any) == 0;
}
#endif

float segment_max(const float* drow, int seg, int width) {
  const int a = seg * kSeg, b = std::min(width, a + kSeg);
  float m = drow[a];
  for (int i = a + 1; i < b; ++i) m = std::max(m, drow[i]);
  return m;
}

float segment_min(const float* drow, int seg, int width) {
  const int a = seg * kSeg, b = std::min(width, a + kSeg);
  float m = drow[a];
  for (int i = a + 1; i < b; ++i) m = std::min(m, drow[i]);
  return m;
}

// Depth storage of a format: float (float32) or std::uint32_t (fixed).
template <class D>
D* depth_row_of(Framebuffer& fb, int j) {
  if constexpr (std::is_same_v<D, float>)
    return fb.depth_row(j);
  else
    return fb.depth_row_fixed(j);
}

// Func: 1 (LESS, compiled in) or -1 (any function, from SpanCtx::func).
template <class D, int Func, bool DepthTest, bool DepthWrite, bool Copy, bool Perspective>
void shade_span(void* p, int j, int x0, int x1) {
  const SpanCtx& c = *static_cast<const SpanCtx*>(p);
  const detail::VaryingSetup& vs = *c.vs;
  const int v = j - c.s->jy0;
  const double zr = vs.z.row(v), qr = vs.q.row(v);
  std::array<double, kMaxVaryings> fr;
  for (std::size_t k = 0; k < kMaxVaryings; ++k) fr[k] = vs.f[k].row(v);
  D* drow = depth_row_of<D>(*c.fb, j);
  Rgba8* crow = c.fb->color_row(j);
  const LogicOp op = c.fb->logic_op();
  if (j < c.s->jy1) {  // the next row's span is usually about here: fetch both ends now
    __builtin_prefetch(drow + c.width + x0);
    __builtin_prefetch(drow + c.width + x1 - 1);
    __builtin_prefetch(crow + c.width + x0, 1);
    __builtin_prefetch(crow + c.width + x1 - 1, 1);
  }
  // The fragment depth of pixel i (screen space, per pixel), as rasterize_triangle's.
  const auto zd_at = [&](int i) {
    return std::clamp(zr + vs.z.du * double(i - c.s->ix0), 0.0, 1.0);
  };
  const auto z_at = [&](int i) { return static_cast<float>(zd_at(i)); };
  const auto convert = [&](double zd) {
    if constexpr (std::is_same_v<D, float>)
      return static_cast<float>(zd);
    else
      return depth_to_fixed(zd, c.bits);
  };
  // Locals, not loads through c and vs: the colour stores (bytes) may alias
  // anything, so the compiler would reload every member per pixel.
  const int ix0 = c.s->ix0;
  const bool incremental = c.incremental;
  const double zdu = vs.z.du, qdu = vs.q.du;
#if defined(__SSE2__)
  // The four attributes of a pixel as two vectors of two doubles: the same
  // roundings as the scalar loop below (lane by lane), then one conversion
  // to four floats, their clamp to [0, 1] (max, then min: NaN becomes 0, as
  // in to_unorm8) and the unorm8 rounding in two more vectors of doubles.
  const __m128d f01 = _mm_set_pd(fr[1], fr[0]), f23 = _mm_set_pd(fr[3], fr[2]);
  const __m128d d01 = _mm_set_pd(vs.f[1].du, vs.f[0].du);
  const __m128d d23 = _mm_set_pd(vs.f[3].du, vs.f[2].du);
  const __m128d k255 = _mm_set1_pd(255.0);
  const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
  static_assert(kMaxVaryings == 4 && sizeof(Rgba8) == sizeof(int));
#endif
#if defined(__SSE2__)
  // The colour of the fragment at u, in the low 32 bits.
  const auto color_bits = [&](double u) {
    const __m128d uu = _mm_set1_pd(u);
    __m128d a01 = _mm_add_pd(f01, _mm_mul_pd(d01, uu));
    __m128d a23 = _mm_add_pd(f23, _mm_mul_pd(d23, uu));
    if constexpr (Perspective) {
      const __m128d inv = _mm_set1_pd(1.0 / (qr + qdu * u));
      a01 = _mm_mul_pd(a01, inv);
      a23 = _mm_mul_pd(a23, inv);
    }
    __m128 f = _mm_movelh_ps(_mm_cvtpd_ps(a01), _mm_cvtpd_ps(a23));
    f = _mm_min_ps(_mm_max_ps(f, zero), one);
    const __m128d lo = _mm_cvtps_pd(f), hi = _mm_cvtps_pd(_mm_movehl_ps(f, f));
    // c * 255 is exact; cvtpd2dq rounds it to the nearest integer, ties to
    // even, in the default rounding mode: to_unorm8's 2^52 addition.
    const __m128i q = _mm_unpacklo_epi64(_mm_cvtpd_epi32(_mm_mul_pd(lo, k255)),
                                         _mm_cvtpd_epi32(_mm_mul_pd(hi, k255)));
    return _mm_packus_epi16(_mm_packs_epi32(q, q), _mm_setzero_si128());
  };
#endif
  // Pixels a .. b - 1; true if a depth was written.
  const auto shade = [&](int a, int b) {
    bool wrote = false;
    // Incremental depth (the seed's dz = -(a/c) dx): z at the first pixel
    // as per-pixel, then one addition per pixel.
    double zacc = zr + zdu * double(a - ix0);
#if defined(__SSE2__)
    if constexpr (std::is_same_v<D, float> && Func == 1 && DepthTest && DepthWrite && Copy) {
#if defined(CLIPKIT_SPAN_AVX2)
      // Incremental depth adds zdu pixel after pixel: not in lanes.
      if (c.avx2 && !incremental) {
        SpanRun run{drow, crow, double(a - ix0), zr, zdu, qr, qdu, fr, {}};
        for (std::size_t k = 0; k < kMaxVaryings; ++k) run.du[k] = vs.f[k].du;
        return shade_run_avx2<Perspective>(run, a, b);
      }
#endif
      // The common case (LESS, float depth, writes, COPY) without a branch
      // on the depth test, whose outcome is close to random when triangles
      // overlap in no particular depth order: every fragment's colour is
      // computed, and the test's mask selects the new or the stored depth
      // and colour (storing back the stored values where it fails: the
      // same bytes, and every pixel has one writer).
      __m128 any = _mm_setzero_ps();
      const __m128d zero_d = _mm_setzero_pd(), one_d = _mm_set_sd(1.0);
      double u = a - ix0;  // exact: integers below 2^17, one addition per pixel
      for (int i = a; i < b; ++i, u += 1.0) {
        const double zu = incremental ? zacc : zr + zdu * u;
        zacc += zdu;
        // std::clamp(zu, 0, 1) without branches: min(1, max(0, zu)) with
        // the operands in this order passes a NaN through, as clamp does.
        const __m128d zc = _mm_min_sd(one_d, _mm_max_sd(zero_d, _mm_set_sd(zu)));
        const __m128 z = _mm_cvtsd_ss(_mm_setzero_ps(), zc);
        const __m128 stored = _mm_load_ss(drow + i);
        const __m128 pass = _mm_cmplt_ss(z, stored);  // false on NaN, as z < stored
        any = _mm_or_ps(any, pass);
        _mm_store_ss(drow + i, _mm_or_ps(_mm_and_ps(pass, z), _mm_andnot_ps(pass, stored)));
        std::uint32_t old_bits;
        std::memcpy(&old_bits, static_cast<const void*>(crow + i), sizeof old_bits);
        const __m128i m = _mm_castps_si128(pass);
        const __m128i bits =
            _mm_or_si128(_mm_and_si128(m, color_bits(u)),
                         _mm_andnot_si128(m, _mm_cvtsi32_si128(static_cast<int>(old_bits))));
        const std::uint32_t new_bits = static_cast<std::uint32_t>(_mm_cvtsi128_si32(bits));
        std::memcpy(static_cast<void*>(crow + i), &new_bits, sizeof new_bits);
      }
      return (_mm_movemask_ps(any) & 1) != 0;
    }
#endif
    for (int i = a; i < b; ++i) {
      const double u = i - ix0;
      if constexpr (DepthTest) {
        const double zu = incremental ? zacc : zr + zdu * u;
        zacc += zdu;
        const D z = convert(std::clamp(zu, 0.0, 1.0));
        if constexpr (Func == 1) {
          if (!(z < drow[i])) continue;
        } else {
          if (!depth_passes(c.func, z, drow[i])) continue;
        }
        if constexpr (DepthWrite) {
          drow[i] = z;
          wrote = true;
        }
      }
      Rgba8 col;
#if defined(__SSE2__)
      col = std::bit_cast<Rgba8>(_mm_cvtsi128_si32(color_bits(u)));
#else
      {
        std::array<float, kMaxVaryings> a4;
        if constexpr (Perspective) {
          const double inv = 1.0 / (qr + qdu * u);
          for (std::size_t k = 0; k < kMaxVaryings; ++k)
            a4[k] = static_cast<float>((fr[k] + vs.f[k].du * u) * inv);
        } else {
          (void)qr;
          (void)qdu;
          for (std::size_t k = 0; k < kMaxVaryings; ++k)
            a4[k] = static_cast<float>(fr[k] + vs.f[k].du * u);
        }
        col = pack_color(a4);
      }
#endif
      if constexpr (Copy) {
        crow[i] = col;
      } else {
        crow[i] = apply_logic_op(op, col, crow[i]);
      }
    }
    return wrote;
  };
  if constexpr (DepthTest && std::is_same_v<D, float>) {
    if (c.segmax != nullptr && x1 - x0 >= 2 * kSeg) {
      // LESS / LEQUAL (segment maxima) or GREATER / GEQUAL (segment minima,
      // reverse-Z), per-pixel depth (draw_triangles sets segmax only then).
      // z is monotone along the row (a rounded affine function, clamped and
      // rounded to float), so the smallest and largest z of a part are at
      // its ends. Short spans skip this and do not update the bounds: under
      // LESS / LEQUAL writes only lower depths (a stored maximum stays an
      // upper bound), under GREATER / GEQUAL only raise them (a stored
      // minimum stays a lower bound).
      const DepthFunc f = Func == 1 ? DepthFunc::less : c.func;
      const bool greater = f == DepthFunc::greater || f == DepthFunc::gequal;
      float* smax = c.segmax + static_cast<std::size_t>(j) * static_cast<std::size_t>(c.segs);
      const auto bound = [&](int seg) {
        return greater ? segment_min(drow, seg, c.width) : segment_max(drow, seg, c.width);
      };
      for (int a = x0; a < x1;) {
        const int seg = a / kSeg, b = std::min(x1, (seg + 1) * kSeg);
        float& m = smax[seg];
        if (m < 0) m = bound(seg);
        const float za = z_at(a), zb = z_at(b - 1);
        bool rejected;
        switch (f) {
          case DepthFunc::lequal:
            rejected = std::min(za, zb) > m;
            break;
          case DepthFunc::greater:
            rejected = std::max(za, zb) <= m;
            break;
          case DepthFunc::gequal:
            rejected = std::max(za, zb) < m;
            break;
          default:  // less
            rejected = std::min(za, zb) >= m;
            break;
        }
        if (!rejected && shade(a, b)) m = bound(seg);
        a = b;
      }
      return;
    }
  }
  shade(x0, x1);
}

template <class D, int Func, int Variant, bool Perspective>
constexpr detail::SpanFn span_instance() {
  return &shade_span<D, Func, (Variant & 1) != 0, (Variant & 2) != 0, (Variant & 4) != 0,
                     Perspective>;
}

template <class D, int Func>
struct SpanTable {
  static constexpr detail::SpanFn table[2][8] = {
      {span_instance<D, Func, 0, false>(), span_instance<D, Func, 1, false>(),
       span_instance<D, Func, 2, false>(), span_instance<D, Func, 3, false>(),
       span_instance<D, Func, 4, false>(), span_instance<D, Func, 5, false>(),
       span_instance<D, Func, 6, false>(), span_instance<D, Func, 7, false>()},
      {span_instance<D, Func, 0, true>(), span_instance<D, Func, 1, true>(),
       span_instance<D, Func, 2, true>(), span_instance<D, Func, 3, true>(),
       span_instance<D, Func, 4, true>(), span_instance<D, Func, 5, true>(),
       span_instance<D, Func, 6, true>(), span_instance<D, Func, 7, true>()}};
};

// The shade_span instance for the options (bit 0 depth test, 1 depth write,
// 2 COPY), the interpolation, the depth format and function.
detail::SpanFn span_fn(int variant, bool perspective, bool fixed_depth, bool less) {
  const int p = perspective ? 1 : 0;
  if (fixed_depth)
    return less ? SpanTable<std::uint32_t, 1>::table[p][variant]
                : SpanTable<std::uint32_t, -1>::table[p][variant];
  return less ? SpanTable<float, 1>::table[p][variant] : SpanTable<float, -1>::table[p][variant];
}

// The traversal box of s cut to the pixels [x_lo, x_hi] x [y_lo, y_hi]
// (which it meets), with the same edge values at every pixel: f0 moves to
// the cut's first pixel, f0 + a du + b dv, exact in int64 because that pixel
// lies in the box (so |F| <= S there). The int32 bound of the traversal (|F|
// <= S over the box's padded tiles) does not cover a cut whose padded tiles
// reach past the box's own (up to 7 pixels, right or up): the cut takes
// int64 then.
bool meets(const detail::FixedSetup& s, int x_lo, int x_hi, int y_lo, int y_hi) {
  return s.ix1 >= x_lo && s.ix0 <= x_hi && s.jy1 >= y_lo && s.jy0 <= y_hi;
}

detail::FixedSetup cut_box(const detail::FixedSetup& s, int x_lo, int x_hi, int y_lo, int y_hi) {
  detail::FixedSetup cut = s;
  const int du = std::max(s.ix0, x_lo) - s.ix0, dv = std::max(s.jy0, y_lo) - s.jy0;
  cut.ix0 = s.ix0 + du;
  cut.ix1 = std::min(s.ix1, x_hi);
  cut.jy0 = s.jy0 + dv;
  cut.jy1 = std::min(s.jy1, y_hi);
  cut.ntx = (cut.ix1 - cut.ix0 + kTile) / kTile;
  cut.nty = (cut.jy1 - cut.jy0 + kTile) / kTile;
  for (auto& e : cut.edge) e.f0 += e.a * du + e.b * dv;
  cut.int32 = s.int32 && cut.ix0 + kTile * cut.ntx <= s.ix0 + kTile * s.ntx &&
              cut.jy0 + kTile * cut.nty <= s.jy0 + kTile * s.nty;
  return cut;
}

// Whether consecutive triangles mostly land in the same screen tile (of
// `tile` pixels), judged on up to kCoherenceSamples pairs spread over the
// draw: a mesh drawn in its own order keeps its colour and depth in the cache
// without bins, and binning it on one thread costs more than it saves
// (pipeline/mesh, docs/BENCHMARKS.md). True when more than a quarter of the
// pairs' first vertices share a tile.
bool coherent(std::span<const Vertex> vertices, std::span<const std::uint32_t> indices, int tile,
              int subpixel_bits) {
  const std::size_t n = indices.size() / 3;
  const std::size_t samples = std::min<std::size_t>(kCoherenceSamples, n - 1);
  const i64 unit = i64(tile) << subpixel_bits;  // subpixels per tile
  std::size_t same = 0;
  for (std::size_t k = 0; k < samples; ++k) {
    const std::size_t t = k * (n - 1) / samples;
    const Vertex& a = vertices[indices[3 * t]];
    const Vertex& b = vertices[indices[3 * t + 3]];
    same += floor_div<i64>(a.x, unit) == floor_div<i64>(b.x, unit) &&
            floor_div<i64>(a.y, unit) == floor_div<i64>(b.y, unit);
  }
  return 4 * same > samples;
}

// draw_triangles_unchecked by screen tiles (sort-middle; kept out of line,
// so the one-thread loop compiles as it did). Each triangle is listed in
// the bins of the tiles its vertex extent meets (conservative: one pixel
// more on each side), in submission order; then each tile draws its
// triangles with its colour and depth rows resident in the cache, on up to
// `threads` threads, one tile at a time (busiest first when threaded). Every
// pixel belongs to one tile, so it sees the same fragments in the same order
// as in the one-thread loop, from the same set-up (edge functions and planes
// relative to the whole traversal box): the output is bit-identical,
// whatever the tile size and thread count. Tiles are multiples of 8 pixels
// wide (or whole rows: `bands`), so each coarse-depth row segment lies in
// one tile.
[[gnu::noinline]] void draw_binned(const SpanCtx& ctx, std::span<const Vertex> vertices,
                                   std::span<const std::uint32_t> indices, const DrawOptions& o,
                                   detail::SpanFn fn_p, detail::SpanFn fn_s, unsigned threads,
                                   bool bands) {
  const int width = ctx.fb->width(), height = ctx.fb->height();
  const std::size_t n = indices.size() / 3;
  const int B = o.subpixel_bits;
  // The tile size: bin_size, doubled while the triangles meet more than 1.5
  // tiles on average (each extra tile is an extra set-up and cut spans; a
  // draw of large triangles ends with one tile, the unbinned loop's order)
  // as long as the doubled tiles still number 4 per thread, and always
  // while the bins would hold more than kBinEntriesPerTriangle entries per
  // triangle (plus kBinEntriesSlack): the bins stay O(triangles).
  // Incremental depth accumulates from the start of each row's span, so a
  // span must not be cut: its tiles are then whole rows of the framebuffer
  // (bands), tile_w = width. So are they when the caller asks for bands.
  const bool whole_rows = bands || o.depth_step == DepthStep::incremental;
  const auto width_of = [&](int t) { return whole_rows ? width : t; };
  const auto tiles_of = [&](int t) {
    return std::size_t((width + width_of(t) - 1) / width_of(t)) * std::size_t((height + t - 1) / t);
  };
  const std::size_t hard_cap = kBinEntriesPerTriangle * n + kBinEntriesSlack;
  int tile = o.bin_size;
  while ((tile < width || tile < height) && tiles_of(tile) > hard_cap) tile *= 2;
  // Pass 1: pixel extents (x0 > x1 for a triangle that misses the
  // framebuffer), with the bins' counts at the first tile size.
  std::vector<std::array<std::int32_t, 4>> ext(n);
  std::vector<std::size_t> start(tiles_of(tile) + 1, 0);
  std::size_t entries = 0;
  {
    const int tw = width_of(tile);
    const std::size_t tiles_x = std::size_t((width + tw - 1) / tw);
    for (std::size_t t = 0; t < n; ++t) {
      const Vertex& a = vertices[indices[3 * t]];
      const Vertex& b = vertices[indices[3 * t + 1]];
      const Vertex& c = vertices[indices[3 * t + 2]];
      const i64 x0 = (i64(std::min({a.x, b.x, c.x})) >> B) - 1;
      const i64 x1 = (i64(std::max({a.x, b.x, c.x})) >> B) + 1;
      const i64 y0 = (i64(std::min({a.y, b.y, c.y})) >> B) - 1;
      const i64 y1 = (i64(std::max({a.y, b.y, c.y})) >> B) + 1;
      if (x1 < 0 || x0 >= width || y1 < 0 || y0 >= height) {
        ext[t] = {1, 1, 0, 0};
        continue;
      }
      const auto& e = ext[t] = {static_cast<std::int32_t>(std::max<i64>(x0, 0)),
                                static_cast<std::int32_t>(std::max<i64>(y0, 0)),
                                static_cast<std::int32_t>(std::min<i64>(x1, width - 1)),
                                static_cast<std::int32_t>(std::min<i64>(y1, height - 1))};
      for (int ty = e[1] / tile; ty <= e[3] / tile; ++ty)
        for (int tx = e[0] / tw; tx <= e[2] / tw; ++tx) {
          ++start[std::size_t(ty) * tiles_x + std::size_t(tx) + 1];
          ++entries;
        }
    }
  }
  const std::size_t min_tiles = threads > 1 ? 4 * std::size_t{threads} : 1;
  bool grown = false;
  while (tile < width || tile < height) {
    // The bins' start offsets count too.
    if (entries + tiles_of(tile) <= hard_cap &&
        (2 * entries <= 3 * n || tiles_of(2 * tile) < min_tiles))
      break;
    tile *= 2;
    grown = true;
    const int tw = width_of(tile);
    entries = 0;
    for (const auto& e : ext)
      if (e[0] <= e[2])
        entries +=
            std::size_t(e[2] / tw - e[0] / tw + 1) * std::size_t(e[3] / tile - e[1] / tile + 1);
  }
  const int tile_w = width_of(tile);
  const int tiles_x = (width + tile_w - 1) / tile_w, tiles_y = (height + tile - 1) / tile;
  const std::size_t tiles = std::size_t(tiles_x) * std::size_t(tiles_y);
  if (grown) {
    start.assign(tiles + 1, 0);
    for (const auto& e : ext) {
      if (e[0] > e[2]) continue;
      for (int ty = e[1] / tile; ty <= e[3] / tile; ++ty)
        for (int tx = e[0] / tile_w; tx <= e[2] / tile_w; ++tx)
          ++start[std::size_t(ty) * std::size_t(tiles_x) + std::size_t(tx) + 1];
    }
  }
  for (std::size_t k = 0; k < tiles; ++k) start[k + 1] += start[k];
  // Each entry is the triangle's three vertex indices (no second indirection
  // through `indices` when the tile is drawn).
  std::vector<std::array<std::uint32_t, 3>> binned(start.back());
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < n; ++t) {
      const auto& e = ext[t];
      if (e[0] > e[2]) continue;
      for (int ty = e[1] / tile; ty <= e[3] / tile; ++ty)
        for (int tx = e[0] / tile_w; tx <= e[2] / tile_w; ++tx)
          binned[fill[std::size_t(ty) * std::size_t(tiles_x) + std::size_t(tx)]++] = {
              indices[3 * t], indices[3 * t + 1], indices[3 * t + 2]};
    }
  }
  ext.clear();
  ext.shrink_to_fit();
  const auto draw_tile = [&](std::size_t k) {
    SpanCtx c = ctx;
    const int tx = static_cast<int>(k % std::size_t(tiles_x));
    const int ty = static_cast<int>(k / std::size_t(tiles_x));
    const int x_lo = tx * tile_w, x_hi = std::min(width, x_lo + tile_w) - 1;
    const int y_lo = ty * tile, y_hi = std::min(height, y_lo + tile) - 1;
    const std::size_t end = start[k + 1];
    for (std::size_t m = start[k]; m < end; ++m) {
      // A tile's triangles are scattered over the vertex array: fetch the
      // vertices 8 triangles ahead (not for bands: their draws are coherent).
      if (!bands && m + 8 < end)
        for (const std::uint32_t q : binned[m + 8]) {
          __builtin_prefetch(&vertices[q]);
          __builtin_prefetch(reinterpret_cast<const char*>(&vertices[q]) + sizeof(Vertex) - 1);
        }
      const Vertex& v0 = vertices[binned[m][0]];
      const Vertex& v1 = vertices[binned[m][1]];
      const Vertex& v2 = vertices[binned[m][2]];
      detail::FixedSetup s;
      if (!detail::setup_fixed({v0.x, v0.y}, {v1.x, v1.y}, {v2.x, v2.y}, width, height, o.tie,
                               o.subpixel_bits, EdgeArithmetic::automatic, s) ||
          !meets(s, x_lo, x_hi, y_lo, y_hi))
        continue;
      // Most boxes lie inside their tile: traversed as they are.
      const bool inside = s.ix0 >= x_lo && s.ix1 <= x_hi && s.jy0 >= y_lo && s.jy1 <= y_hi;
      detail::VaryingSetup vs;
      detail::setup_varyings(v0, v1, v2, s, o.subpixel_bits, o.interpolation, vs);
      c.s = &s;
      c.vs = &vs;
      const detail::SpanFn fn = vs.perspective ? fn_p : fn_s;
      if (inside)
        detail::traverse_fixed(s, Traversal::rows, fn, &c);
      else
        detail::traverse_fixed(cut_box(s, x_lo, x_hi, y_lo, y_hi), Traversal::rows, fn, &c);
    }
  };
  if (threads <= 1 || tiles == 1) {
    for (std::size_t k = 0; k < tiles; ++k) draw_tile(k);
    return;
  }
  // Busiest first (longest processing time first: the threads finish
  // together); any order gives the same output.
  std::vector<std::uint32_t> order(tiles);
  for (std::size_t k = 0; k < tiles; ++k) order[k] = static_cast<std::uint32_t>(k);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) {
    return start[x + 1] - start[x] > start[y + 1] - start[y];
  });
  parallel_for(tiles, threads, [&](std::size_t k) { draw_tile(order[k]); });
}

}  // namespace

void draw_triangles(Framebuffer& fb, std::span<const Vertex> vertices,
                    std::span<const std::uint32_t> indices, const DrawOptions& o) {
  detail::check_raster_args(fb.width(), fb.height(), o.subpixel_bits);
  detail::check_bin_size(o.bin_size);
  detail::check_triangles("draw_triangles", vertices, indices, true);
  detail::draw_triangles_unchecked(fb, vertices, indices, o);
}

void detail::draw_triangles_unchecked(Framebuffer& fb, std::span<const Vertex> vertices,
                                      std::span<const std::uint32_t> indices,
                                      const DrawOptions& o) {
  const int width = fb.width(), height = fb.height();
  // One span: z first (screen space), the depth test, then the colour of the
  // passing fragments only. Values as rasterize_triangle's Fragment. The
  // options are template arguments so the per-fragment loop has no tests of
  // them (one instance per combination, chosen once per draw).
  const bool copy = fb.logic_op() == LogicOp::copy;
  const int variant = (o.depth_test ? 1 : 0) | (o.depth_write ? 2 : 0) | (copy ? 4 : 0);
  const bool fixed_depth = fb.depth_format() != DepthFormat::float32;
  const bool incremental = o.depth_step == DepthStep::incremental;
  const bool less = o.depth_func == DepthFunc::less;
  SpanCtx ctx{&fb, nullptr, nullptr, width};
  ctx.func = o.depth_func;
  ctx.bits = depth_bits(fb.depth_format());
  ctx.incremental = incremental;
  ctx.avx2 = detail::span_isa() == detail::SpanIsa::avx2;
  std::vector<float> segmax;
  if (o.depth_test && o.coarse_depth && !fixed_depth && !incremental &&
      (o.depth_func == DepthFunc::less || o.depth_func == DepthFunc::lequal ||
       o.depth_func == DepthFunc::greater || o.depth_func == DepthFunc::gequal) &&
      indices.size() / 3 >= 32) {
    ctx.segs = (width + kSeg - 1) / kSeg;
    segmax.assign(static_cast<std::size_t>(ctx.segs) * static_cast<std::size_t>(height), -1.0f);
    ctx.segmax = segmax.data();
  }
  const unsigned threads = resolve_jobs(o.threads);
  if (o.binning != Binning::never && indices.size() / 3 >= kMinBinnedTriangles) {
    // A coherent draw under Binning::automatic: unbinned on one thread, in
    // bands of whole rows on several (fewer cut triangles and bins than
    // square tiles; its colour and depth stay in the cache without them).
    const bool coherent_draw =
        o.binning == Binning::automatic && coherent(vertices, indices, o.bin_size, o.subpixel_bits);
    if (threads > 1 || !coherent_draw) {
      draw_binned(ctx, vertices, indices, o, span_fn(variant, true, fixed_depth, less),
                  span_fn(variant, false, fixed_depth, less), threads, coherent_draw);
      return;
    }
  }
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const Vertex& v0 = vertices[indices[t]];
    const Vertex& v1 = vertices[indices[t + 1]];
    const Vertex& v2 = vertices[indices[t + 2]];
    detail::FixedSetup s;
    if (!detail::setup_fixed({v0.x, v0.y}, {v1.x, v1.y}, {v2.x, v2.y}, width, height, o.tie,
                             o.subpixel_bits, EdgeArithmetic::automatic, s))
      continue;
    detail::VaryingSetup vs;
    detail::setup_varyings(v0, v1, v2, s, o.subpixel_bits, o.interpolation, vs);
    ctx.s = &s;
    ctx.vs = &vs;
    detail::traverse_fixed(s, Traversal::rows, span_fn(variant, vs.perspective, fixed_depth, less),
                           &ctx);
  }
}

}  // namespace clipkit::raster
