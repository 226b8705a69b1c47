// An exact per-pixel nearest-surface oracle for hidden-surface removal: for
// triangles in window space (what draw_triangles and draw_painter get), which
// triangle is nearest at each pixel centre, whether that is an exact tie, and
// how far the next surface is behind it.
//
// COVERAGE is triangle_spans<FixedKernel> (exact, the rasterizer's tie rule).
// DEPTH of triangle t at the centre s = (i + 1/2, j + 1/2) of a covered pixel
// is the exact barycentric blend of its vertex depths,
//   z(s) = (E0 z0 + E1 z1 + E2 z2) / D,
// E_k the integer edge function of the edge opposite vertex k at s and D their
// sum (twice the area), in doubled subpixel units (integers for every B) --
// a different formula from the painter's plane determinants. s lies in the
// closed triangle, so every E_k / D >= 0 and the double evaluation (6
// roundings of nonnegative terms; no underflow when every z_k is 0 or >=
// 2^-900, as E_k >= 1 and D < 2^86) has relative error <= 6u; the oracle
// brackets each depth by
// [z^ (1 - 2e-15), z^ (1 + 2e-15)] and computes exact rationals only for the
// surfaces whose brackets overlap the nearest one's. O(covered pixels) plus
// the exact work at near-ties (and for triangles with a depth below 2^-900,
// which are always computed exactly): meant for tests and benchmark checks.
#pragma once

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "clipkit/core/geometry.hpp"
#include "clipkit/core/rational.hpp"
#include "clipkit/raster/fill.hpp"
#include "clipkit/raster/triangle.hpp"

namespace clipkit::testing {

struct NearestSurface {
  int width = 0, height = 0;
  // Per pixel, row-major from the bottom row (row j at j * width):
  std::vector<std::int32_t> nearest;    // triangle index (lowest of an exact tie), -1: none
  std::vector<std::uint8_t> tied;       // 1: two or more triangles attain the nearest depth
  std::vector<std::uint32_t> covering;  // how many triangles cover the pixel
  // A lower bound of (second-nearest depth - nearest depth), both exact: 0
  // when tied, +infinity when fewer than two triangles cover the pixel. A
  // z-buffer whose depths err by less than gap / 2 shows `nearest` there.
  std::vector<double> gap;
  // The nearest depth, within a relative 2e-15 of the exact value (NaN where
  // nothing covers): e.g. to skip pixels whose depth is near a z-buffer's
  // clear value 1, which GL_LESS treats like one more surface.
  std::vector<double> depth;
  // The tied triangles (ascending) where tied, empty elsewhere.
  std::vector<std::vector<std::int32_t>> tied_with;

  std::size_t at(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(i);
  }
};

namespace depth_oracle_detail {

inline mpz_class mpz_of(int128 v) {
  return mpz_from_int128(v);
}

// The edge functions at the centre of pixel (i, j) and D, in doubled subpixel
// units, with D > 0 (signs flipped for a clockwise triangle).
struct Bary {
  int128 e[3];
  int128 d;
};

inline Bary barycentric(const raster::Vertex& a, const raster::Vertex& b, const raster::Vertex& c,
                        int i, int j, int bits) {
  const int128 sx = (2 * int128(i) + 1) << bits, sy = (2 * int128(j) + 1) << bits;
  const int128 x[3] = {2 * int128(a.x), 2 * int128(b.x), 2 * int128(c.x)};
  const int128 y[3] = {2 * int128(a.y), 2 * int128(b.y), 2 * int128(c.y)};
  Bary r;
  for (int k = 0; k < 3; ++k) {
    const int p = (k + 1) % 3, q = (k + 2) % 3;  // edge p -> q, opposite vertex k
    r.e[k] = (x[q] - x[p]) * (sy - y[p]) - (y[q] - y[p]) * (sx - x[p]);
  }
  r.d = r.e[0] + r.e[1] + r.e[2];
  if (r.d < 0) {
    for (auto& e : r.e) e = -e;
    r.d = -r.d;
  }
  return r;
}

inline double lower_double(const Rational& r) {
  double d = round_to_double(r);
  if (Rational(d) > r) d = std::nextafter(d, -std::numeric_limits<double>::infinity());
  return d;
}

// The depth bracket of a sample is [z (1 - 2e-15), z (1 + 2e-15)], or
// everything when z is NaN (a depth the filter cannot bound: exact always).
struct Sample {
  std::uint32_t pixel;
  std::int32_t t;
  double z;
  double lo() const {
    return std::isnan(z) ? -std::numeric_limits<double>::infinity() : z - z * 2e-15;
  }
  double hi() const {
    return std::isnan(z) ? std::numeric_limits<double>::infinity() : z + z * 2e-15;
  }
};

}  // namespace depth_oracle_detail

// The exact depth of triangle t at the centre of pixel (i, j) (the plane's
// value there; meaningful where the triangle covers the pixel, any pixel
// otherwise). The triangle must have nonzero area.
inline Rational depth_at_centre(std::span<const raster::Vertex> vertices,
                                std::span<const std::uint32_t> indices, std::size_t t, int i, int j,
                                int subpixel_bits) {
  namespace od = depth_oracle_detail;
  const raster::Vertex& a = vertices[indices[3 * t]];
  const raster::Vertex& b = vertices[indices[3 * t + 1]];
  const raster::Vertex& c = vertices[indices[3 * t + 2]];
  const od::Bary w = od::barycentric(a, b, c, i, j, subpixel_bits);
  Rational n = Rational(od::mpz_of(w.e[0])) * Rational(a.z) +
               Rational(od::mpz_of(w.e[1])) * Rational(b.z) +
               Rational(od::mpz_of(w.e[2])) * Rational(c.z);
  return n / Rational(od::mpz_of(w.d));
}

inline NearestSurface nearest_surface(std::span<const raster::Vertex> vertices,
                                      std::span<const std::uint32_t> indices, int width, int height,
                                      int subpixel_bits, raster::TieRule tie) {
  namespace od = depth_oracle_detail;
  NearestSurface out;
  out.width = width;
  out.height = height;
  const std::size_t npix = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  out.nearest.assign(npix, -1);
  out.tied.assign(npix, 0);
  out.covering.assign(npix, 0);
  out.gap.assign(npix, std::numeric_limits<double>::infinity());
  out.depth.assign(npix, std::numeric_limits<double>::quiet_NaN());
  out.tied_with.assign(npix, {});

  raster::TriangleOptions to;
  to.tie = tie;
  to.subpixel_bits = subpixel_bits;
  std::vector<od::Sample> samples;
  const std::size_t n = indices.size() / 3;
  for (std::size_t t = 0; t < n; ++t) {
    const raster::Vertex& a = vertices[indices[3 * t]];
    const raster::Vertex& b = vertices[indices[3 * t + 1]];
    const raster::Vertex& c = vertices[indices[3 * t + 2]];
    const auto tiny = [](double z) { return z != 0 && z < 0x1p-900; };
    const bool filtered = !(tiny(a.z) || tiny(b.z) || tiny(c.z));
    const auto spans =
        raster::triangle_spans<FixedKernel>({a.x, a.y}, {b.x, b.y}, {c.x, c.y}, width, height, to);
    for (const raster::Span& sp : spans) {
      for (int i = sp.x0; i < sp.x1; ++i) {
        const od::Bary w = od::barycentric(a, b, c, i, sp.y, subpixel_bits);
        const double z =
            !filtered ? std::numeric_limits<double>::quiet_NaN()
                      : (static_cast<double>(w.e[0]) * a.z + static_cast<double>(w.e[1]) * b.z +
                         static_cast<double>(w.e[2]) * c.z) /
                            static_cast<double>(w.d);
        const auto pixel = static_cast<std::uint32_t>(out.at(i, sp.y));
        samples.push_back({pixel, static_cast<std::int32_t>(t), z});
        ++out.covering[pixel];
      }
    }
  }
  // Bucket the samples by pixel (counting sort; triangle order kept).
  std::vector<std::size_t> start(npix + 1, 0);
  for (std::size_t p = 0; p < npix; ++p) start[p + 1] = start[p] + out.covering[p];
  std::vector<od::Sample> by_pixel(samples.size());
  {
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for (const od::Sample& s : samples) by_pixel[next[s.pixel]++] = s;
  }
  const double inf = std::numeric_limits<double>::infinity();
  const auto down = [inf](double v) { return std::max(0.0, std::nextafter(v, -inf)); };
  std::vector<std::int32_t> cand;
  std::vector<Rational> exact;
  for (std::size_t p = 0; p < npix; ++p) {
    const std::size_t b = start[p], e = start[p + 1];
    if (b == e) continue;
    const int i = static_cast<int>(p % static_cast<std::size_t>(width));
    const int j = static_cast<int>(p / static_cast<std::size_t>(width));
    double min_hi = inf;
    for (std::size_t k = b; k < e; ++k) min_hi = std::min(min_hi, by_pixel[k].hi());
    cand.clear();
    for (std::size_t k = b; k < e; ++k)
      if (by_pixel[k].lo() <= min_hi) cand.push_back(static_cast<std::int32_t>(k - b));
    if (cand.size() == 1) {
      const od::Sample& s = by_pixel[b + static_cast<std::size_t>(cand[0])];
      out.nearest[p] = s.t;
      out.depth[p] = std::isnan(s.z)
                         ? round_to_double(depth_at_centre(vertices, indices, std::size_t(s.t), i,
                                                           j, subpixel_bits))
                         : s.z;
      for (std::size_t k = b; k < e; ++k)
        if (by_pixel[k].t != s.t)
          out.gap[p] = std::min(out.gap[p], down(by_pixel[k].lo() - s.hi()));
      continue;
    }
    // Near-ties: exact depths of the candidates.
    exact.clear();
    for (const std::int32_t c : cand)
      exact.push_back(depth_at_centre(vertices, indices,
                                      static_cast<std::size_t>(by_pixel[b + std::size_t(c)].t), i,
                                      j, subpixel_bits));
    std::size_t best = 0;
    for (std::size_t k = 1; k < cand.size(); ++k)
      if (exact[k] < exact[best]) best = k;
    const od::Sample& s = by_pixel[b + static_cast<std::size_t>(cand[best])];
    std::vector<std::int32_t> ties;
    for (std::size_t k = 0; k < cand.size(); ++k) {
      const std::int32_t t = by_pixel[b + static_cast<std::size_t>(cand[k])].t;
      if (exact[k] == exact[best]) {
        ties.push_back(t);
      } else {
        out.gap[p] = std::min(out.gap[p], std::max(0.0, od::lower_double(exact[k] - exact[best])));
      }
    }
    std::sort(ties.begin(), ties.end());
    out.nearest[p] = ties.front();
    out.depth[p] = round_to_double(exact[best]);
    if (ties.size() > 1) {
      out.tied[p] = 1;
      out.gap[p] = 0;
      out.tied_with[p] = std::move(ties);
    } else {
      for (std::size_t k = b; k < e; ++k) {
        if (std::find(cand.begin(), cand.end(), static_cast<std::int32_t>(k - b)) != cand.end())
          continue;
        out.gap[p] = std::min(out.gap[p], down(by_pixel[k].lo() - s.hi()));
      }
    }
  }
  return out;
}

}  // namespace clipkit::testing
