#include "clipkit/raster/line.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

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

}  // namespace

std::vector<Pixel> diamond_exit_line(std::int32_t xa, std::int32_t ya, std::int32_t xb,
                                     std::int32_t yb, int frac_bits) {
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
  std::vector<Pixel> out;
  const DiamondExit de{2 * int128(xa), 2 * int128(ya), 2 * (int128(xb) - xa), 2 * (int128(yb) - ya),
                       int128(one)};
  if (de.dx == 0 && de.dy == 0) return out;
  const int128 unit = 2 * de.S;  // one pixel in doubled units
  const bool x_major = (de.dx < 0 ? -de.dx : de.dx) >= (de.dy < 0 ? -de.dy : de.dy);
  const int128 a_maj = x_major ? de.ax : de.ay, a_min = x_major ? de.ay : de.ax;
  const int128 d_maj = x_major ? de.dx : de.dy, d_min = x_major ? de.dy : de.dx;
  const int128 b_maj = a_maj + d_maj;
  const auto lo = static_cast<std::int64_t>(floor_div(std::min(a_maj, b_maj), unit)) - 1;
  const auto hi = static_cast<std::int64_t>(floor_div(std::max(a_maj, b_maj), unit)) + 1;
  const std::int64_t step = d_maj > 0 ? 1 : -1, mstep = d_min < 0 ? -1 : 1;
  for (std::int64_t i = d_maj > 0 ? lo : hi; d_maj > 0 ? i <= hi : i >= lo; i += step) {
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
      if (de.produced(x_major ? i : j, x_major ? j : i))
        out.push_back(x_major ? Pixel{static_cast<std::int32_t>(i), static_cast<std::int32_t>(j)}
                              : Pixel{static_cast<std::int32_t>(j), static_cast<std::int32_t>(i)});
    }
  }
  return out;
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
