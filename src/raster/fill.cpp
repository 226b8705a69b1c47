// Polygon scan conversion (include/clipkit/raster/fill.hpp): edge table +
// active edge list, one crossing stepper per kernel.
#include "clipkit/raster/fill.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>

#include "clipkit/core/error.hpp"
#include "clipkit/core/parallel.hpp"
#include "clipkit/core/rational.hpp"

namespace clipkit::raster {

std::string_view to_string(TieRule r) {
  return r == TieRule::bottom_left ? "bottom-left" : "top-left";
}

std::optional<TieRule> parse_tie_rule(std::string_view s) {
  if (s == "bottom-left") return TieRule::bottom_left;
  if (s == "top-left") return TieRule::top_left;
  return std::nullopt;
}

namespace {

using i64 = std::int64_t;
using i128 = clipkit::int128;

i64 clamp_row(i64 j, int height) {
  return j < 0 ? 0 : (j > height ? height : j);
}

// ---- per-kernel edge state --------------------------------------------------
//
// Each state is created for an edge from lo to hi (lo.y < hi.y) at its first
// row j0 and answers index(): the smallest pixel i whose sample (i + 1/2,
// j + 1/2) is on or right of the edge's crossing of the current row j (the
// crossing counts for pixels i >= index), clamped to [0, width]; step()
// moves it to row j + 1.

// Fixed: doubled grid units. With s = 2^B, the sample row is Y = (2j + 1) s
// (twice the centre's y in grid units), the crossing's doubled x is
// 2 xl + (Y - 2 yl) dx / den, and pixel i counts iff (2i + 1) s >= that, i.e.
// i >= N / D with N = 2 xl den + (Y - 2 yl) dx - s den, D = 2 s den. The
// state keeps q = ceil(N / D) and rem = q D - N in [0, D); one row adds
// S = 2 s dx = a D + b (0 <= b < D) to N. Ranges (B <= 24, int32 input):
// den < 2^32, D < 2^57, |S| < 2^58, rem < D: int64; N at set-up needs int128.
struct FixedState {
  i64 q = 0, rem = 0, a = 0, b = 0, d = 0;

  FixedState(const Point2<std::int32_t>& lo, const Point2<std::int32_t>& hi, i64 j0, int bits) {
    const i64 s = i64(1) << bits;
    const i64 den = i64(hi.y) - lo.y, dx = i64(hi.x) - lo.x;
    d = 2 * s * den;
    const i128 y2 = i128(2 * j0 + 1) * s;
    const i128 n = i128(2) * lo.x * den + (y2 - i128(2) * lo.y) * dx - i128(s) * den;
    const i128 qq = ceil_div<i128>(n, d);
    q = static_cast<i64>(qq);
    rem = static_cast<i64>(qq * d - n);
    const i64 step = 2 * s * dx;
    a = floor_div(step, d);
    b = step - a * d;
  }
  i64 index(int width) const { return q < 0 ? 0 : (q > width ? width : q); }
  void step() {
    q += a;
    rem -= b;
    if (rem < 0) {
      rem += d;
      ++q;
    }
  }
};

// Float: the crossing x is stepped in double (x += dx/dy per row, the seed's
// coherence) as an estimate only; index() confirms the pixel boundary with
// the exact orientation predicate: pixel i counts iff orient(lo, hi, (i +
// 1/2, y)) <= 0 (the sample is on or right of the upward edge). The predicate
// is monotone in i, so a wrong estimate falls back to a binary search.
struct FloatState {
  Point2<double> lo, hi;
  double y, x, dxdy;

  FloatState(const Point2<double>& l, const Point2<double>& h, i64 j0, int /*bits*/)
      : lo(l), hi(h), y(static_cast<double>(j0) + 0.5) {
    dxdy = (hi.x - lo.x) / (hi.y - lo.y);
    x = lo.x + (y - lo.y) * dxdy;
  }
  bool counts(i64 i) const {
    return orient<FloatKernel>(lo, hi, Point2<double>{static_cast<double>(i) + 0.5, y}) <= 0;
  }
  i64 index(int width) const {
    i64 e = 0;
    const double est = std::ceil(x - 0.5);
    if (est >= width) {
      e = width;
    } else if (est > 0) {
      e = static_cast<i64>(est);
    }  // also NaN (an overflowing estimate) -> 0
    // The answer is the smallest i in [0, width] with counts(i) (width: none).
    const bool at_e = e == width || counts(e);
    if (at_e && (e == 0 || !counts(e - 1))) return e;
    i64 lo_i = 0, hi_i = width;  // invariant: answer in [lo_i, hi_i]
    if (at_e) {
      hi_i = e - 1;
    } else {
      lo_i = e + 1;
    }
    while (lo_i < hi_i) {
      const i64 mid = lo_i + (hi_i - lo_i) / 2;
      if (counts(mid)) {
        hi_i = mid;
      } else {
        lo_i = mid + 1;
      }
    }
    return lo_i;
  }
  void step() {
    y += 1.0;
    x += dxdy;
  }
};

// Exact: x as a rational, stepped by the exact slope; index = ceil(x - 1/2).
struct ExactState {
  Rational x, dxdy;

  ExactState(const Point2<Rational>& lo, const Point2<Rational>& hi, i64 j0, int /*bits*/) {
    dxdy = (hi.x - lo.x) / (hi.y - lo.y);
    const Rational y = Rational(mpz_class(2 * j0 + 1), mpz_class(2));
    x = lo.x + (y - lo.y) * dxdy - Rational(1, 2);  // kept shifted by -1/2
  }
  i64 index(int width) const {
    mpz_class c;
    mpz_cdiv_q(c.get_mpz_t(), x.get_num_mpz_t(), x.get_den_mpz_t());
    if (c <= 0) return 0;
    if (c >= width) return width;
    return c.get_si();
  }
  void step() { x += dxdy; }
};

template <Kernel K>
struct StateOf;
template <>
struct StateOf<FixedKernel> {
  using type = FixedState;
};
template <>
struct StateOf<FloatKernel> {
  using type = FloatState;
};
template <>
struct StateOf<ExactKernel> {
  using type = ExactState;
};

// ---- first row of an edge end ------------------------------------------------
//
// The edge meets row j iff y_lo <= j + 1/2 < y_hi (bottom-left) or y_lo <
// j + 1/2 <= y_hi (top-left), so its rows are [first(y_lo), first(y_hi))
// with first(y) the smallest j with y <= j + 1/2 (bottom-left: ceil(y -
// 1/2)) or y < j + 1/2 (top-left: floor(y - 1/2) + 1).

i64 first_row(std::int32_t v, TieRule tie, int bits, int height) {
  // Grid units: y = v / s; compare 2v with (2j + 1) s.
  const i64 s = i64(1) << bits;
  const i64 n = 2 * i64(v) - s, d = 2 * s;
  const i64 j = tie == TieRule::bottom_left ? static_cast<i64>(ceil_div(n, d))
                                            : static_cast<i64>(floor_div(n, d)) + 1;
  return clamp_row(j, height);
}

i64 first_row(double y, TieRule tie, int /*bits*/, int height) {
  if (y <= -1.0) return 0;
  if (y >= height + 1.0) return height;
  const double fl = std::floor(y), fr = y - fl;  // both exact
  const bool up = tie == TieRule::bottom_left ? fr > 0.5 : fr >= 0.5;
  return clamp_row(static_cast<i64>(fl) + (up ? 1 : 0), height);
}

i64 first_row(const Rational& y, TieRule tie, int /*bits*/, int height) {
  const Rational v = y - Rational(1, 2);
  mpz_class j;
  if (tie == TieRule::bottom_left) {
    mpz_cdiv_q(j.get_mpz_t(), v.get_num_mpz_t(), v.get_den_mpz_t());
  } else {
    mpz_fdiv_q(j.get_mpz_t(), v.get_num_mpz_t(), v.get_den_mpz_t());
    j += 1;
  }
  if (j <= 0) return 0;
  if (j >= height) return height;
  return j.get_si();
}

template <class State>
struct Edge {
  i64 index = 0;  // crossing index of the current row (sort key)
  std::int32_t begin = 0, end = 0;
  int winding = 0;  // +1: the edge runs downward (a CCW ring's left side)
  State state;
};

void check_size(int width, int height) {
  if (width < 1 || height < 1 || width > 65536 || height > 65536)
    throw InvalidInput("scan conversion: framebuffer size " + std::to_string(width) + "x" +
                       std::to_string(height) + " outside 1x1 .. 65536x65536");
}

template <Kernel K>
void check_vertex(const typename K::Point& p, std::size_t ring, std::size_t vertex) {
  if ((int(K::valid(p.x)) & int(K::valid(p.y))) != 0) return;  // no message built
  const std::string where = "ring " + std::to_string(ring) + " vertex " + std::to_string(vertex);
  K::validate(p.x, where + " x");
  K::validate(p.y, where + " y");
}

template <Kernel K>
void check_rings(std::span<const Ring<typename K::FT>> rings) {
  for (std::size_t r = 0; r < rings.size(); ++r)
    for (std::size_t v = 0; v < rings[r].size(); ++v) check_vertex<K>(rings[r][v], r, v);
}

// The edge table of rows [r0, r1): every non-horizontal edge meeting one of
// them, its rows cut to [r0, r1), its state set up at its first row there
// (every state is exact when set up at any row: the same as stepping to
// it), sorted by first row.
template <Kernel K>
std::vector<Edge<typename StateOf<K>::type>> edge_table(std::span<const Ring<typename K::FT>> rings,
                                                        i64 r0, i64 r1, int height,
                                                        const FillOptions& o) {
  using State = typename StateOf<K>::type;
  std::vector<Edge<State>> edges;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const auto& ring = rings[r];
    if (ring.size() < 2) continue;
    for (std::size_t v = 0; v < ring.size(); ++v) {
      const auto& p = ring[v];
      const auto& q = ring[v + 1 == ring.size() ? 0 : v + 1];
      const int c = K::compare(p.y, q.y);
      if (c == 0) continue;  // horizontal: never meets a perturbed row
      const auto& lo = c < 0 ? p : q;
      const auto& hi = c < 0 ? q : p;
      const i64 b = std::max(first_row(lo.y, o.tie, o.subpixel_bits, height), r0);
      const i64 e = std::min(first_row(hi.y, o.tie, o.subpixel_bits, height), r1);
      if (b >= e) continue;
      edges.push_back(Edge<State>{0, static_cast<std::int32_t>(b), static_cast<std::int32_t>(e),
                                  c > 0 ? 1 : -1, State(lo, hi, b, o.subpixel_bits)});
    }
  }
  std::stable_sort(edges.begin(), edges.end(),
                   [](const auto& a, const auto& b) { return a.begin < b.begin; });
  return edges;
}

// Walks rows [r0, r1) of the table: the active edge list gains the edges
// starting at the row, is kept sorted by crossing index (insertion sort: the
// order changes only where edges cross), and is swept left to right
// accumulating the winding number; emit(y, x0, x1) gets each maximal run of
// filled pixels.
template <class E, class Emit>
void walk_rows(std::vector<E>& table, i64 r1, int width, FillRule fill, Emit&& emit) {
  std::vector<E> active;
  std::size_t next = 0;
  i64 j = table.empty() ? r1 : table.front().begin;
  while (j < r1) {
    if (active.empty()) {
      if (next == table.size()) break;
      j = std::max<i64>(j, table[next].begin);
    }
    while (next < table.size() && table[next].begin == j)
      active.push_back(std::move(table[next++]));
    for (auto& e : active) e.index = e.state.index(width);
    for (std::size_t k = 1; k < active.size(); ++k) {
      if (active[k - 1].index <= active[k].index) continue;
      E moving = std::move(active[k]);
      std::size_t m = k;
      for (; m > 0 && active[m - 1].index > moving.index; --m) active[m] = std::move(active[m - 1]);
      active[m] = std::move(moving);
    }
    int w = 0;
    i64 start = -1;
    for (std::size_t k = 0; k < active.size(); ++k) {
      w += active[k].winding;
      const i64 pos = active[k].index;
      if (k + 1 < active.size() && active[k + 1].index == pos) continue;
      const bool in = fills(fill, w);
      if (in && start < 0) {
        start = pos;
      } else if (!in && start >= 0) {
        if (pos > start)
          emit(static_cast<std::int32_t>(j), static_cast<std::int32_t>(start),
               static_cast<std::int32_t>(pos));
        start = -1;
      }
    }
    // The windings of a set of closed rings sum to 0 left of every crossing
    // list's end (clamped crossings included), so no run is left open.
    ++j;
    std::size_t keep = 0;
    for (std::size_t k = 0; k < active.size(); ++k) {
      if (active[k].end == j) continue;
      active[k].state.step();
      if (keep != k) active[keep] = std::move(active[k]);
      ++keep;
    }
    active.erase(active.begin() + static_cast<std::ptrdiff_t>(keep), active.end());
  }
}

// Bands of rows for the options: one band [0, height) on one thread, or
// about 4 per thread of at least kMinBandRows rows, for fills of at least
// g_min_banded_rows rows and g_min_banded_edges edges (below that, starting
// the threads costs more than they save; tests lower the limits).
constexpr int kMinBandRows = 16;
int g_min_banded_rows = 128;
std::size_t g_min_banded_edges = 512;

template <Kernel K>
int band_rows(std::span<const Ring<typename K::FT>> rings, int height, unsigned threads) {
  std::size_t edges = 0;
  for (const auto& r : rings) edges += r.size();
  if (threads <= 1 || height < g_min_banded_rows || edges < g_min_banded_edges) return height;
  const int bands = static_cast<int>(std::min<unsigned>(4 * threads, 1u << 16));
  return std::max(kMinBandRows, (height + bands - 1) / bands);
}

// Validates, then scan-converts in bands of rows (band_rows), on up to
// options.threads threads: emit(band, y, x0, x1) for each maximal run, rows
// bottom-up within a band. bands(n) is called first with the band count.
template <Kernel K, class Bands, class Emit>
void walk(std::span<const Ring<typename K::FT>> rings, int width, int height, const FillOptions& o,
          Bands&& bands, Emit&& emit) {
  check_size(width, height);
  if constexpr (K::kGridded) K::check_frac_bits(o.subpixel_bits);  // the grid's subpixel bits
  check_rings<K>(rings);
  const unsigned threads = resolve_jobs(o.threads);
  const int rows = band_rows<K>(rings, height, threads);
  const std::size_t n = static_cast<std::size_t>((height + rows - 1) / rows);
  bands(n);
  const auto band = [&](std::size_t k) {
    const i64 r0 = static_cast<i64>(k) * rows, r1 = std::min<i64>(r0 + rows, height);
    auto table = edge_table<K>(rings, r0, r1, height, o);
    walk_rows(table, r1, width, o.fill,
              [&](std::int32_t y, std::int32_t x0, std::int32_t x1) { emit(k, y, x0, x1); });
  };
  if (n == 1)
    band(0);
  else
    parallel_for(n, threads, band);
}

}  // namespace

void detail::set_fill_band_limits(int min_rows, std::size_t min_edges) {
  g_min_banded_rows = min_rows;
  g_min_banded_edges = min_edges;
}

template <Kernel K>
std::vector<Span> scan_convert(std::span<const Ring<typename K::FT>> rings, int width, int height,
                               const FillOptions& options) {
  std::vector<std::vector<Span>> per_band;
  walk<K>(
      rings, width, height, options, [&](std::size_t n) { per_band.resize(n); },
      [&](std::size_t band, std::int32_t y, std::int32_t x0, std::int32_t x1) {
        per_band[band].push_back(Span{y, x0, x1});
      });
  if (per_band.size() == 1) return std::move(per_band[0]);
  std::size_t total = 0;
  for (const auto& b : per_band) total += b.size();
  std::vector<Span> spans;
  spans.reserve(total);
  for (const auto& b : per_band) spans.insert(spans.end(), b.begin(), b.end());
  return spans;
}

template <Kernel K>
CoverageMask coverage(std::span<const Ring<typename K::FT>> rings, int width, int height,
                      const FillOptions& options) {
  check_size(width, height);
  CoverageMask mask(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  walk<K>(
      rings, width, height, options, [](std::size_t) {},
      [&](std::size_t, std::int32_t y, std::int32_t x0, std::int32_t x1) {
        auto* row = mask.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
        std::fill(row + x0, row + x1, std::uint8_t{1});
      });
  return mask;
}

template <Kernel K>
void fill_rings(Framebuffer& fb, std::span<const Ring<typename K::FT>> rings, Rgba8 c,
                const FillOptions& options) {
  // Bands write distinct rows (write_span keeps no state between calls).
  walk<K>(
      rings, fb.width(), fb.height(), options, [](std::size_t) {},
      [&](std::size_t, std::int32_t y, std::int32_t x0, std::int32_t x1) {
        fb.write_span(y, x0, x1, c);
      });
}

#define CLIPKIT_FILL_INSTANTIATE(K)                                                              \
  template std::vector<Span> scan_convert<K>(std::span<const Ring<K::FT>>, int, int,             \
                                             const FillOptions&);                                \
  template CoverageMask coverage<K>(std::span<const Ring<K::FT>>, int, int, const FillOptions&); \
  template void fill_rings<K>(Framebuffer&, std::span<const Ring<K::FT>>, Rgba8,                 \
                              const FillOptions&);
CLIPKIT_FILL_INSTANTIATE(FloatKernel)
CLIPKIT_FILL_INSTANTIATE(FixedKernel)
CLIPKIT_FILL_INSTANTIATE(ExactKernel)
#undef CLIPKIT_FILL_INSTANTIATE

}  // namespace clipkit::raster
