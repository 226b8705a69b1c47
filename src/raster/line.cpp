#include "clipkit/raster/line.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "clipkit/clip/liang_barsky.hpp"
#include "clipkit/core/error.hpp"
#include "clipkit/core/rational.hpp"

namespace clipkit::raster {

std::vector<Pixel> bresenham_line(Pixel p0, Pixel p1) {
  std::vector<Pixel> out;
  const std::int64_t dx = std::int64_t(p1.x) - p0.x, dy = std::int64_t(p1.y) - p0.y;
  out.reserve(static_cast<std::size_t>(std::max(dx < 0 ? -dx : dx, dy < 0 ? -dy : dy)) + 1);
  for_each_bresenham_pixel(p0, p1, [&](Pixel p) { out.push_back(p); });
  return out;
}

std::vector<Pixel> dda_line(double x0, double y0, double x1, double y1) {
  std::vector<Pixel> out;
  for_each_dda_pixel(x0, y0, x1, y1, [&](Pixel p) { out.push_back(p); });
  return out;
}

namespace detail {
std::int32_t dda_coordinate(double v, const char* which) {
  constexpr double kLimit = 33554432.0;  // 2^25
  if (!std::isfinite(v) || v != std::floor(v) || !(v > -kLimit && v < kLimit))
    throw InvalidInput(std::string("dda_line: endpoint coordinate ") + which + " = " +
                       format_double(v) +
                       " is not an integer pixel position with |v| < 2^25 (the range in which "
                       "the double DDA decides exactly)");
  return static_cast<std::int32_t>(v);
}
}  // namespace detail

// ---- diamond exit ----

namespace {

// c0 + c1 eps + c2 eps^2 for an infinitesimal eps > 0.
struct EpsPoly {
  int128 c0 = 0, c1 = 0, c2 = 0;
};

int sign_of(const EpsPoly& p) {
  if (p.c0 != 0) return p.c0 > 0 ? 1 : -1;
  if (p.c1 != 0) return p.c1 > 0 ? 1 : -1;
  return (p.c2 > 0) - (p.c2 < 0);
}

// All lengths in "doubled" units of 2^-(F+1) pixel, so pixel centres
// ((2i + 1) S, (2j + 1) S) and the diamond's half-diagonal S = 2^F are integers.
struct DiamondExit {
  int128 ax, ay, dx, dy, S;

  // Does the segment (a - (eps, eps^2), b - (eps, eps^2)) meet the open
  // diamond of pixel (i, j) while b - (eps, eps^2) is outside it?
  bool produced(std::int64_t i, std::int64_t j) const {
    const int128 cx = (2 * int128(i) + 1) * S, cy = (2 * int128(j) + 1) * S;
    // For each sign pair: s1 (x - cx) + s2 (y - cy) < S along P(t) = a' + t d
    // reads t g < h(eps), g = s1 dx + s2 dy, h = S - s1 (ax - cx) - s2 (ay - cy)
    // + s1 eps + s2 eps^2.
    EpsPoly hl[4], hu[4];
    int128 gl[4], gu[4];
    int nl = 0, nu = 0;
    bool end_inside = true;
    for (const int s1 : {1, -1})
      for (const int s2 : {1, -1}) {
        const int128 g = s1 * dx + s2 * dy;
        const EpsPoly h{S - s1 * (ax - cx) - s2 * (ay - cy), s1, s2};
        if (sign_of({h.c0 - g, h.c1, h.c2}) <= 0) end_inside = false;  // t = 1 fails
        if (g > 0) {
          hu[nu] = h;
          gu[nu++] = g;  // t < h / g
        } else if (g < 0) {
          hl[nl] = h;
          gl[nl++] = g;  // t > h / g
        } else if (sign_of(h) <= 0) {
          return false;  // 0 < h fails for every t
        }
      }
    if (end_inside) return false;
    // [0, 1] meets every open half-line, pairwise (Helly in one dimension).
    for (int u = 0; u < nu; ++u)
      if (sign_of(hu[u]) <= 0) return false;  // 0 < h/g
    for (int l = 0; l < nl; ++l)
      if (sign_of({hl[l].c0 - gl[l], hl[l].c1, hl[l].c2}) <= 0) return false;  // h/g < 1
    for (int l = 0; l < nl; ++l)
      for (int u = 0; u < nu; ++u) {  // hl/gl < hu/gu, gl < 0 < gu
        const EpsPoly d{hl[l].c0 * gu[u] - hu[u].c0 * gl[l], hl[l].c1 * gu[u] - hu[u].c1 * gl[l],
                        hl[l].c2 * gu[u] - hu[u].c2 * gl[l]};
        if (sign_of(d) <= 0) return false;
      }
    return true;
  }
};

// The candidates of one column (x-major) or row (y-major) of a diamond-exit
// line, with the column range of the whole line: shared by the full and the
// clipped line.
struct DiamondColumns {
  DiamondExit de;
  int128 unit, a_maj, a_min, d_maj, d_min;
  bool x_major;
  std::int64_t lo, hi, step, mstep;

  DiamondColumns(std::int32_t xa, std::int32_t ya, std::int32_t xb, std::int32_t yb, int frac_bits)
      : de{2 * int128(xa), 2 * int128(ya), 2 * (int128(xb) - xa), 2 * (int128(yb) - ya),
           int128(std::int64_t(1) << frac_bits)} {
    unit = 2 * de.S;  // one pixel in doubled units
    x_major = (de.dx < 0 ? -de.dx : de.dx) >= (de.dy < 0 ? -de.dy : de.dy);
    a_maj = x_major ? de.ax : de.ay;
    a_min = x_major ? de.ay : de.ax;
    d_maj = x_major ? de.dx : de.dy;
    d_min = x_major ? de.dy : de.dx;
    const int128 b_maj = a_maj + d_maj;
    lo = static_cast<std::int64_t>(floor_div(std::min(a_maj, b_maj), unit)) - 1;
    hi = static_cast<std::int64_t>(floor_div(std::max(a_maj, b_maj), unit)) + 1;
    step = d_maj > 0 ? 1 : -1;
    mstep = d_min < 0 ? -1 : 1;
  }
  bool empty() const { return de.dx == 0 && de.dy == 0; }
  // Columns in drawing order: position p = 0 .. hi - lo.
  std::int64_t last_position() const { return hi - lo; }
  std::int64_t column_at(std::int64_t p) const { return d_maj > 0 ? lo + p : hi - p; }
  std::int64_t position_of(std::int64_t i) const { return d_maj > 0 ? i - lo : hi - i; }

  // The pixel column (row) i produces, if any (at most one).
  bool produce(std::int64_t i, Pixel& out) const {
    // Any pixel of this column/row the segment meets has its centre within
    // half a pixel of the line's minor coordinate at the column centre, since
    // |slope| <= 1; the rows around it are candidates, the predicate decides.
    const int128 cm = (2 * int128(i) + 1) * de.S;
    int128 num = a_min * d_maj + (cm - a_maj) * d_min, den = d_maj * unit;
    if (den < 0) {
      num = -num;
      den = -den;
    }
    const auto jc = static_cast<std::int64_t>(floor_div(num, den));
    for (std::int64_t k = -1; k <= 1; ++k) {
      const std::int64_t j = jc + k * mstep;
      if (de.produced(x_major ? i : j, x_major ? j : i)) {
        out = x_major ? Pixel{static_cast<std::int32_t>(i), static_cast<std::int32_t>(j)}
                      : Pixel{static_cast<std::int32_t>(j), static_cast<std::int32_t>(i)};
        return true;
      }
    }
    return false;
  }
};

void check_diamond_input(std::int32_t xa, std::int32_t ya, std::int32_t xb, std::int32_t yb,
                         int frac_bits) {
  if (frac_bits < 0 || frac_bits > 16)
    throw InvalidInput("diamond_exit_line: frac_bits " + std::to_string(frac_bits) +
                       " is not in [0, 16]");
  const std::int64_t one = std::int64_t(1) << frac_bits;  // a pixel in input units
  for (const std::int32_t v : {xa, ya, xb, yb}) {
    const std::int64_t px = v >= 0 ? v / one : -((-std::int64_t(v) + one - 1) / one);
    if (px - 2 < std::numeric_limits<std::int32_t>::min() ||
        px + 2 > std::numeric_limits<std::int32_t>::max())
      throw InvalidInput("diamond_exit_line: endpoint coordinate " + std::to_string(v) +
                         " is within 2 pixels of the int32 pixel-index limit");
  }
}

// ---- clipping a line to the framebuffer before stepping ----

bool inside(std::int64_t x, std::int64_t y, int width, int height) {
  return x >= 0 && y >= 0 && x < width && y < height;
}

// The parameters t0 <= t1 of the part of a -> b inside the closed box
// [0, bw] x [0, bh] (any one unit), exactly: clipkit's Liang-Barsky in the
// exact kernel. False when the segment misses the box.
bool clip_parameters(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by,
                     std::int64_t bw, std::int64_t bh, Rational& t0, Rational& t1) {
  auto q = [](std::int64_t v) { return Rational(static_cast<long>(v)); };
  const Segment2<Rational> s{{q(ax), q(ay)}, {q(bx), q(by)}};
  const Box2<Rational> box{q(0), q(0), q(bw), q(bh)};
  const LineClipResult<ExactKernel> r = liang_barsky<ExactKernel>(s, box);
  if (r.status == ClipStatus::rejected) return false;
  t0 = r.t0;
  t1 = r.t1;
  return true;
}

// floor(v) and ceil(v) of a rational that fits int64.
std::int64_t floor_of(const Rational& v) {
  mpz_class q;
  mpz_fdiv_q(q.get_mpz_t(), v.get_num_mpz_t(), v.get_den_mpz_t());
  return static_cast<std::int64_t>(q.get_si());
}
std::int64_t ceil_of(const Rational& v) {
  mpz_class q;
  mpz_cdiv_q(q.get_mpz_t(), v.get_num_mpz_t(), v.get_den_mpz_t());
  return static_cast<std::int64_t>(q.get_si());
}

// The major-axis steps k in [first, last] of a line of n steps between the
// centres of pixels p0 and p1 whose ideal point lies in the framebuffer's
// closed rectangle: every step whose pixel is inside is among them (its
// major coordinate is inside, its minor one within half a pixel of the
// ideal point). False when there is none.
bool visible_steps(Pixel p0, Pixel p1, std::int64_t n, int width, int height, std::int64_t& first,
                   std::int64_t& last) {
  first = 0;
  last = n;
  if (inside(p0.x, p0.y, width, height) && inside(p1.x, p1.y, width, height)) return true;
  Rational t0, t1;  // in half-pixel units the centres are the odd integers
  if (!clip_parameters(2 * std::int64_t(p0.x) + 1, 2 * std::int64_t(p0.y) + 1,
                       2 * std::int64_t(p1.x) + 1, 2 * std::int64_t(p1.y) + 1,
                       2 * std::int64_t(width), 2 * std::int64_t(height), t0, t1))
    return false;
  const Rational nq(static_cast<long>(n));
  first = ceil_of(t0 * nq);
  last = floor_of(t1 * nq);
  return first <= last;
}

// Nearest integer to num / den (den > 0), ties up or down.
std::int64_t nearest(int128 num, int128 den, bool ties_up) {
  return static_cast<std::int64_t>(ties_up ? floor_div(2 * num + den, 2 * den)
                                           : ceil_div(2 * num - den, 2 * den));
}

std::uint8_t interpolate_channel(std::uint8_t a, std::uint8_t b, std::uint64_t k, std::uint64_t n) {
  if (n <= 1) return a;
  const int128 d = int128(n) - 1;
  const int128 num = int128(a) * (d - int128(k)) + int128(b) * int128(k);  // >= 0
  int128 q = num / d;
  const int128 r2 = 2 * (num % d);
  if (r2 > d || (r2 == d && (q & 1) != 0)) ++q;  // nearest, ties to even
  return static_cast<std::uint8_t>(q);
}

void check_stipple(const LineStipple& st) {
  if (st.factor < 1 || st.factor > 256)
    throw InvalidInput("line stipple factor " + std::to_string(st.factor) + " outside [1, 256]");
}

bool stipple_bit(const LineStipple& st, std::uint32_t c) {
  return ((st.pattern >> ((c / static_cast<std::uint32_t>(st.factor)) % 16)) & 1) != 0;
}

}  // namespace

std::vector<Pixel> diamond_exit_line(std::int32_t xa, std::int32_t ya, std::int32_t xb,
                                     std::int32_t yb, int frac_bits) {
  check_diamond_input(xa, ya, xb, yb, frac_bits);
  std::vector<Pixel> out;
  const DiamondColumns dc(xa, ya, xb, yb, frac_bits);
  if (dc.empty()) return out;
  Pixel p;
  for (std::int64_t pos = 0; pos <= dc.last_position(); ++pos)
    if (dc.produce(dc.column_at(pos), p)) out.push_back(p);
  return out;
}

ClippedLine bresenham_line_in(Pixel p0, Pixel p1, int width, int height) {
  ClippedLine out;
  const std::int64_t dx = std::int64_t(p1.x) - p0.x, dy = std::int64_t(p1.y) - p0.y;
  const std::int64_t adx = dx < 0 ? -dx : dx, ady = dy < 0 ? -dy : dy;
  const bool x_major = adx >= ady;
  const std::int64_t major = x_major ? adx : ady, minor = x_major ? ady : adx;
  out.count = static_cast<std::uint64_t>(major) + 1;
  std::int64_t first = 0, last = 0;
  if (!visible_steps(p0, p1, major, width, height, first, last)) return out;
  const std::int64_t smaj = (x_major ? dx : dy) < 0 ? -1 : 1;
  const std::int64_t smin = (x_major ? dy : dx) < 0 ? -1 : 1;
  const bool tie_steps = smin > 0;  // at d == 0, step iff stepping goes up
  // The state at step `first`, exactly: the minor offset m is the nearest
  // integer to first * minor / major (ties by the rule), and Bresenham's
  // decision variable there is d = 2 (first + 1) minor - major - 2 major m
  // (docs/ALGORITHMS.md §12; |d| <= 2^33 although its terms reach 2^66).
  std::int64_t m = 0, d = 0;
  if (major > 0) {
    m = nearest(int128(first) * minor, major, tie_steps);
    d = static_cast<std::int64_t>(2 * (int128(first) + 1) * minor - major - 2 * int128(major) * m);
  }
  std::int64_t a = (x_major ? p0.x : p0.y) + first * smaj, b = (x_major ? p0.y : p0.x) + m * smin;
  out.pixels.reserve(static_cast<std::size_t>(std::min<std::int64_t>(last - first + 1, 1 << 16)));
  for (std::int64_t k = first;; ++k) {
    const std::int64_t x = x_major ? a : b, y = x_major ? b : a;
    if (inside(x, y, width, height)) {
      out.pixels.push_back({static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)});
      out.index.push_back(static_cast<std::uint64_t>(k));
    }
    if (k == last) break;
    if (d > 0 || (d == 0 && tie_steps)) {
      b += smin;
      d += 2 * (minor - major);
    } else {
      d += 2 * minor;
    }
    a += smaj;
  }
  return out;
}

ClippedLine dda_line_in(double x0d, double y0d, double x1d, double y1d, int width, int height) {
  const std::int32_t x0 = detail::dda_coordinate(x0d, "x0"), y0 = detail::dda_coordinate(y0d, "y0");
  const std::int32_t x1 = detail::dda_coordinate(x1d, "x1"), y1 = detail::dda_coordinate(y1d, "y1");
  ClippedLine out;
  const double dx = x1d - x0d, dy = y1d - y0d;  // exact: integers below 2^26
  const bool x_major = (dx < 0 ? -dx : dx) >= (dy < 0 ? -dy : dy);
  const double major = x_major ? dx : dy, minor = x_major ? dy : dx;
  const double steps = major < 0 ? -major : major;
  const std::int64_t smajor = major < 0 ? -1 : 1;
  const auto n = static_cast<std::int64_t>(steps);
  out.count = static_cast<std::uint64_t>(n) + 1;
  std::int64_t first = 0, last = 0;
  if (!visible_steps({x0, y0}, {x1, y1}, n, width, height, first, last)) return out;
  for (std::int64_t k = first; k <= last; ++k) {  // the DDA has no state but k
    const std::int64_t a = (x_major ? x0 : y0) + k * smajor,
                       b = (x_major ? y0 : x0) + detail::dda_minor_offset(k, minor, steps);
    const std::int64_t x = x_major ? a : b, y = x_major ? b : a;
    if (inside(x, y, width, height)) {
      out.pixels.push_back({static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)});
      out.index.push_back(static_cast<std::uint64_t>(k));
    }
  }
  return out;
}

ClippedLine diamond_exit_line_in(std::int32_t xa, std::int32_t ya, std::int32_t xb, std::int32_t yb,
                                 int frac_bits, int width, int height) {
  check_diamond_input(xa, ya, xb, yb, frac_bits);
  ClippedLine out;
  const DiamondColumns dc(xa, ya, xb, yb, frac_bits);
  if (dc.empty()) return out;
  const std::int64_t N = dc.last_position();
  // Positions evaluated: three columns after the first one and three before
  // the last one beyond the endpoints' columns (lo, hi are one column
  // outside them), and those that can hold a visible pixel. Every other
  // column is at least three columns from both endpoints' columns: the
  // perturbed segment crosses its centre line at a non-integer minor
  // coordinate, i.e. inside one pixel's diamond, and ends outside it, so it
  // produces exactly one fragment (and never two: at most one per column).
  struct Range {
    std::int64_t from, to;
  };
  std::vector<Range> eval{{0, std::min<std::int64_t>(3, N)}, {std::max<std::int64_t>(0, N - 3), N}};
  const std::int64_t one = std::int64_t(1) << frac_bits;
  const std::int64_t W = std::int64_t(width) * one, H = std::int64_t(height) * one;
  auto in_box = [&](std::int64_t x, std::int64_t y) {
    return x >= 0 && y >= 0 && x <= W && y <= H;
  };
  if (in_box(xa, ya) && in_box(xb, yb)) {
    eval.push_back({0, N});
  } else if (Rational t0, t1; clip_parameters(xa, ya, xb, yb, W, H, t0, t1)) {
    // A visible fragment's pixel square meets the clipped part, so its
    // column holds a point of it: i in [floor(m0) - 1, floor(m1)] for the
    // clipped part's major extent [m0, m1] in pixels.
    const Rational a_maj(static_cast<long>(dc.x_major ? xa : ya));
    const Rational d_maj(
        static_cast<long>(dc.x_major ? std::int64_t(xb) - xa : std::int64_t(yb) - ya));
    const Rational onq(static_cast<long>(one));
    const Rational m0 = (a_maj + t0 * d_maj) / onq, m1 = (a_maj + t1 * d_maj) / onq;
    const std::int64_t i0 = std::min(floor_of(m0), floor_of(m1)) - 1;
    const std::int64_t i1 = std::max(floor_of(m0), floor_of(m1)) + 1;
    const std::int64_t p0 =
        std::max<std::int64_t>(0, std::min(dc.position_of(i0), dc.position_of(i1)));
    const std::int64_t p1 = std::min(N, std::max(dc.position_of(i0), dc.position_of(i1)));
    if (p0 <= p1) eval.push_back({p0, p1});
  }
  std::sort(eval.begin(), eval.end(),
            [](const Range& u, const Range& v) { return u.from < v.from; });
  std::uint64_t produced = 0;  // fragments so far, evaluated or counted
  std::int64_t next = 0;       // the first position not yet accounted for
  Pixel px;
  for (const Range& r : eval) {
    if (r.to < next) continue;
    const std::int64_t from = std::max(r.from, next);
    produced += static_cast<std::uint64_t>(from - next);  // skipped: one fragment each
    for (std::int64_t pos = from; pos <= r.to; ++pos) {
      if (!dc.produce(dc.column_at(pos), px)) continue;
      if (inside(px.x, px.y, width, height)) {
        out.pixels.push_back(px);
        out.index.push_back(produced);
      }
      ++produced;
    }
    next = r.to + 1;
  }
  out.count = produced;  // the last range ends at position N
  return out;
}

void append_segment(ClippedLine& strip, const ClippedLine& segment, bool drop_first) {
  const std::uint64_t base = strip.count;
  for (std::size_t i = 0; i < segment.pixels.size(); ++i) {
    std::uint64_t k = segment.index[i];
    if (drop_first) {
      if (k == 0) continue;
      --k;
    }
    strip.pixels.push_back(segment.pixels[i]);
    strip.index.push_back(base + k);
  }
  strip.count += drop_first && segment.count > 0 ? segment.count - 1 : segment.count;
}

std::size_t draw_fragments(Framebuffer& fb, const ClippedLine& strip, const LineStyle& style,
                           std::uint32_t& stipple_counter) {
  const LineStipple& st = style.stipple;
  check_stipple(st);
  const bool solid_colour = style.c0 == style.c1;
  const std::uint64_t n = strip.count;
  std::size_t written = 0;
  for (std::size_t i = 0; i < strip.pixels.size(); ++i) {
    const std::uint64_t k = strip.index[i];
    // fragment k's stipple count, mod 2^32 like the stepped counter
    if (!stipple_bit(st, stipple_counter + static_cast<std::uint32_t>(k))) continue;
    const Pixel p = strip.pixels[i];
    if (!fb.contains(p.x, p.y)) continue;
    const Rgba8 col = solid_colour ? style.c0
                                   : Rgba8{interpolate_channel(style.c0.r, style.c1.r, k, n),
                                           interpolate_channel(style.c0.g, style.c1.g, k, n),
                                           interpolate_channel(style.c0.b, style.c1.b, k, n),
                                           interpolate_channel(style.c0.a, style.c1.a, k, n)};
    fb.write(p.x, p.y, col);
    ++written;
  }
  stipple_counter += static_cast<std::uint32_t>(n);
  return written;
}

std::size_t draw_fragments(Framebuffer& fb, const std::vector<Pixel>& fragments,
                           const LineStyle& style, std::uint32_t& stipple_counter) {
  const LineStipple& st = style.stipple;
  if (st.factor < 1 || st.factor > 256)
    throw InvalidInput("line stipple factor " + std::to_string(st.factor) + " outside [1, 256]");
  const std::int64_t n = static_cast<std::int64_t>(fragments.size());
  auto channel = [&](std::uint8_t a, std::uint8_t b, std::int64_t k) -> std::uint8_t {
    if (n <= 1) return a;
    const std::int64_t d = n - 1;
    const std::int64_t num = std::int64_t(a) * (d - k) + std::int64_t(b) * k;  // >= 0
    std::int64_t q = num / d;
    const std::int64_t r2 = 2 * (num % d);
    if (r2 > d || (r2 == d && (q & 1) != 0)) ++q;  // nearest, ties to even
    return static_cast<std::uint8_t>(q);
  };
  const bool solid_colour = style.c0 == style.c1;
  std::size_t written = 0;
  for (std::int64_t k = 0; k < n; ++k) {
    const std::uint32_t c = stipple_counter++;
    if (((st.pattern >> ((c / static_cast<std::uint32_t>(st.factor)) % 16)) & 1) == 0) continue;
    const Pixel p = fragments[static_cast<std::size_t>(k)];
    if (!fb.contains(p.x, p.y)) continue;
    const Rgba8 col =
        solid_colour
            ? style.c0
            : Rgba8{channel(style.c0.r, style.c1.r, k), channel(style.c0.g, style.c1.g, k),
                    channel(style.c0.b, style.c1.b, k), channel(style.c0.a, style.c1.a, k)};
    fb.write(p.x, p.y, col);
    ++written;
  }
  return written;
}

}  // namespace clipkit::raster
