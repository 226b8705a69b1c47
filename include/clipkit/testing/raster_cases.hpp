// Rasterization test cases decoded from bytes (fuzz_raster and, through a
// byte-vector generator, the RapidCheck properties), and the coverage
// contract checked against the CGAL oracle (oracle::exact_coverage).
//
// Coordinates are drawn from a pool biased to where scan converters break:
// pixel centres (k + 1/2) and corners (k), points one subpixel (1/256) off
// them, quarters, values just outside the framebuffer and far outside it,
// so vertices sit on sample rows, edges run through centres, horizontal
// edges lie on sample rows and rings cross the framebuffer border. All pool
// values are multiples of 1/256 below 2^20 in magnitude, so every kernel
// (fixed with 8 subpixel bits) represents them exactly and all three
// kernels must agree pixel for pixel. A flag adds off-grid values (p/q with
// small odd q): the float kernel then covers its rounded input, the fixed
// kernel its snapped input, each checked against the oracle on its own input.
//
// Meshes for watertightness: a fan around a centre vertex (rim points at
// strictly increasing angles with every gap below a half turn, so the rim is
// a simple star-shaped ring and the triangles tile it), and a jittered grid
// of quads each split along a random diagonal (jitter below a quarter of the
// spacing keeps every quad convex). Either way the pieces tile the outline:
// every pixel must be covered exactly as often as the outline covers it
// (0 or 1 times).
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "clipkit/core/kernel.hpp"
#include "clipkit/core/polygon.hpp"
#include "clipkit/io/convert.hpp"
#include "clipkit/oracle/raster_oracle.hpp"
#include "clipkit/raster/fill.hpp"
#include "clipkit/testing/fuzz_decoder.hpp"

namespace clipkit::testing {

using RRing = Ring<Rational>;

struct RasterCase {
  int width = 1, height = 1;
  std::vector<RRing> rings;
  raster::FillRule fill = raster::FillRule::nonzero;
  raster::TieRule tie = raster::TieRule::bottom_left;
};

// A tiling of `outline` by `pieces` (triangles or quads as rings).
struct RasterMesh {
  int width = 1, height = 1;
  raster::TieRule tie = raster::TieRule::bottom_left;
  RRing outline;
  std::vector<RRing> pieces;
};

inline std::string text_of(const RRing& r) {
  std::ostringstream os;
  os << "(";
  for (std::size_t i = 0; i < r.size(); ++i)
    os << (i ? ", " : "") << to_string(r[i].x) << " " << to_string(r[i].y);
  os << ")";
  return os.str();
}

inline std::string text_of(const RasterCase& c) {
  std::ostringstream os;
  os << c.width << "x" << c.height << " " << raster::to_string(c.fill) << " "
     << raster::to_string(c.tie) << " rings";
  for (const auto& r : c.rings) os << " " << text_of(r);
  return os.str();
}

inline std::string picture(const raster::CoverageMask& m, int w, int h) {
  std::string s;
  for (int j = h - 1; j >= 0; --j) {
    s += "    ";
    for (int i = 0; i < w; ++i) {
      const unsigned v = m[static_cast<std::size_t>(j) * w + i];
      s += v == 0 ? '.' : (v == 1 ? '#' : char('0' + std::min(v, 9u)));
    }
    s += '\n';
  }
  return s;
}

namespace rastercase {

// A coordinate near the range [0, extent]: pool value in 1/256 units.
inline Rational pool_value(ByteReader& b, int extent, bool off_grid) {
  const std::int64_t k = b.consume_in_range<std::int64_t>(-2, extent + 2);
  Rational v(k);
  switch (b.consume_weighted({4, 3, 2, 2, 1, 1, 1})) {
    case 0:  // a pixel centre
      v += ratio(1, 2);
      break;
    case 1:  // a pixel corner
      break;
    case 2:  // one subpixel off a centre
      v += ratio(128 + (b.consume_bool() ? 1 : -1), 256);
      break;
    case 3:  // a multiple of 1/256 anywhere in the pixel
      v += ratio(b.consume_byte(), 256);
      break;
    case 4:  // quarters
      v += ratio(b.consume_in_range(0, 3), 4);
      break;
    case 5:  // far outside
      v = Rational(b.consume_bool() ? (1 << 19) : -(1 << 19)) + ratio(1, 2);
      break;
    default: {                                   // off the grid (only when allowed), else a centre
      const int num = b.consume_in_range(1, 6);  // (sequenced: the same bytes on every compiler)
      const int den = 2 * b.consume_in_range(1, 3) + 5;
      v += off_grid ? ratio(num, den) : ratio(1, 2);
      break;
    }
  }
  return v;
}

}  // namespace rastercase

// Up to 3 rings of 0..9 vertices (repeats and collinear runs included) in a
// framebuffer of 1..24 x 1..24 pixels.
inline RasterCase decode_raster_case(ByteReader& b, bool off_grid) {
  RasterCase c;
  c.width = b.consume_in_range(1, 24);
  c.height = b.consume_in_range(1, 24);
  c.fill = static_cast<raster::FillRule>(b.consume_in_range(0, 3));
  c.tie = b.consume_bool() ? raster::TieRule::top_left : raster::TieRule::bottom_left;
  const int nrings = b.consume_in_range(1, 3);
  for (int r = 0; r < nrings; ++r) {
    RRing ring;
    const int n = b.consume_in_range(0, 9);
    for (int i = 0; i < n; ++i) {
      switch (b.consume_weighted({8, 1, 1, 1})) {
        case 1:  // repeat the previous vertex
          if (!ring.empty()) {
            ring.push_back(ring.back());
            continue;
          }
          break;
        case 2:  // same y as the previous vertex: a horizontal edge
          if (!ring.empty()) {
            ring.push_back({rastercase::pool_value(b, c.width, off_grid), ring.back().y});
            continue;
          }
          break;
        case 3:  // same x: a vertical edge
          if (!ring.empty()) {
            ring.push_back({ring.back().x, rastercase::pool_value(b, c.height, off_grid)});
            continue;
          }
          break;
        default:
          break;
      }
      ring.push_back({rastercase::pool_value(b, c.width, off_grid),
                      rastercase::pool_value(b, c.height, off_grid)});
    }
    c.rings.push_back(std::move(ring));
  }
  return c;
}

namespace rastercase {
// Exact angle order around c: half plane (upper incl. +x axis first), then
// orientation.
inline bool angle_less(const Point2<Rational>& c, const Point2<Rational>& p,
                       const Point2<Rational>& q) {
  auto half = [&](const Point2<Rational>& v) {
    const Rational dy = v.y - c.y, dx = v.x - c.x;
    return (dy > 0 || (dy == 0 && dx > 0)) ? 0 : 1;
  };
  const int hp = half(p), hq = half(q);
  if (hp != hq) return hp < hq;
  return orient<ExactKernel>(c, p, q) > 0;
}
}  // namespace rastercase

// A fan (kind 0) or a jittered quad grid (kind 1) tiling its outline.
inline RasterMesh decode_raster_mesh(ByteReader& b) {
  RasterMesh m;
  m.width = b.consume_in_range(1, 20);
  m.height = b.consume_in_range(1, 20);
  m.tie = b.consume_bool() ? raster::TieRule::top_left : raster::TieRule::bottom_left;
  auto value = [&](int extent) { return rastercase::pool_value(b, extent, false); };
  if (b.consume_bool()) {
    const Point2<Rational> c{value(m.width), value(m.height)};
    // Rim points: 4 on the axes through c (gaps below a half turn), plus up
    // to 8 more anywhere; distinct angles only (the first of equal angles).
    std::vector<Point2<Rational>> rim;
    const Rational d(b.consume_in_range(1, 12));
    for (int k = 0; k < 4; ++k) {
      const Rational e = d + ratio(b.consume_byte() % 8, 4);
      rim.push_back(k == 0   ? Point2<Rational>{c.x + e, c.y}
                    : k == 1 ? Point2<Rational>{c.x, c.y + e}
                    : k == 2 ? Point2<Rational>{c.x - e, c.y}
                             : Point2<Rational>{c.x, c.y - e});
    }
    const int extra = b.consume_in_range(0, 8);
    for (int k = 0; k < extra; ++k) {
      const Point2<Rational> p{value(m.width), value(m.height)};
      if (p != c) rim.push_back(p);
    }
    std::stable_sort(rim.begin(), rim.end(),
                     [&](const auto& p, const auto& q) { return rastercase::angle_less(c, p, q); });
    std::vector<Point2<Rational>> uniq;
    for (const auto& p : rim)
      if (uniq.empty() || rastercase::angle_less(c, uniq.back(), p)) uniq.push_back(p);
    m.outline = uniq;
    for (std::size_t i = 0; i < uniq.size(); ++i)
      m.pieces.push_back({c, uniq[i], uniq[(i + 1) % uniq.size()]});
    return m;
  }
  const int nx = b.consume_in_range(1, 4), ny = b.consume_in_range(1, 4);
  const Rational x0 = value(m.width / 2), y0 = value(m.height / 2);
  const Rational sx(b.consume_in_range(2, 6)), sy(b.consume_in_range(2, 6));
  std::vector<Point2<Rational>> node(static_cast<std::size_t>((nx + 1) * (ny + 1)));
  auto at = [&](int i, int j) -> Point2<Rational>& {
    return node[static_cast<std::size_t>(j * (nx + 1) + i)];
  };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      // jitter in (-1/4, 1/4) of the spacing (in 1/8 steps of a pixel: |.| <= 3/8 < 2/4)
      const Rational jx =
          b.consume_weighted({2, 1}) == 0 ? Rational(0) : ratio(b.consume_in_range(-3, 3), 8);
      const Rational jy =
          b.consume_weighted({2, 1}) == 0 ? Rational(0) : ratio(b.consume_in_range(-3, 3), 8);
      at(i, j) = {x0 + sx * i + jx, y0 + sy * j + jy};
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const auto a = at(i, j), bb = at(i + 1, j), cc = at(i + 1, j + 1), dd = at(i, j + 1);
      if (b.consume_bool()) {
        m.pieces.push_back({a, bb, cc});
        m.pieces.push_back({a, cc, dd});
      } else {
        m.pieces.push_back({a, bb, dd});
        m.pieces.push_back({bb, cc, dd});
      }
    }
  for (int i = 0; i < nx; ++i) m.outline.push_back(at(i, 0));
  for (int j = 0; j < ny; ++j) m.outline.push_back(at(nx, j));
  for (int i = nx; i > 0; --i) m.outline.push_back(at(i, ny));
  for (int j = ny; j > 0; --j) m.outline.push_back(at(0, j));
  return m;
}

// ---- kernels ----------------------------------------------------------------

// The case's rings in kernel K (float: nearest double; fixed: nearest grid
// value, 2^-bits), and those values back as exact rationals (the input the
// kernel must cover exactly).
template <Kernel K>
struct KernelRings {
  std::vector<Ring<typename K::FT>> rings;
  std::vector<RRing> exact;
};

template <Kernel K>
KernelRings<K> to_kernel(const K& k, const std::vector<RRing>& rings) {
  KernelRings<K> out;
  out.rings = io::to_kernel(k, rings);
  out.exact = io::exact(k, out.rings);
  return out;
}
template <Kernel K>
KernelRings<K> to_kernel(const std::vector<RRing>& rings, int bits) {
  return to_kernel(K::with_grid(bits), rings);
}

// The coverage contract for one kernel: coverage<K> == the oracle's exact
// coverage of the kernel's input; scan_convert's spans are the same pixels,
// in order, maximal, inside the framebuffer. nullopt if it holds, else what
// failed.
template <Kernel K>
std::optional<std::string> check_coverage(const RasterCase& c, int bits = 8) {
  const auto in = to_kernel<K>(c.rings, bits);
  raster::FillOptions o;
  o.fill = c.fill;
  o.tie = c.tie;
  o.subpixel_bits = bits;
  const auto got = raster::coverage<K>(in.rings, c.width, c.height, o);
  const auto want = oracle::exact_coverage(in.exact, c.width, c.height, c.fill, c.tie);
  if (got != want) {
    raster::CoverageMask diff(got.size());
    for (std::size_t k = 0; k < got.size(); ++k) diff[k] = got[k] != want[k] ? 1 : 0;
    return std::string(K::name) + " coverage != oracle\n  got\n" + picture(got, c.width, c.height) +
           "  oracle\n" + picture(want, c.width, c.height) + "  differ\n" +
           picture(diff, c.width, c.height);
  }
  const auto spans = raster::scan_convert<K>(in.rings, c.width, c.height, o);
  raster::CoverageMask from_spans(got.size(), 0);
  for (std::size_t k = 0; k < spans.size(); ++k) {
    const auto& s = spans[k];
    if (!(s.y >= 0 && s.y < c.height && s.x0 >= 0 && s.x0 < s.x1 && s.x1 <= c.width))
      return std::string(K::name) + " span " + std::to_string(k) + " outside the framebuffer";
    if (k > 0) {
      const auto& p = spans[k - 1];
      if (p.y > s.y || (p.y == s.y && p.x1 >= s.x0))
        return std::string(K::name) + " spans " + std::to_string(k - 1) + ", " + std::to_string(k) +
               " out of order, overlapping or adjacent";
    }
    for (int i = s.x0; i < s.x1; ++i) from_spans[static_cast<std::size_t>(s.y) * c.width + i] = 1;
  }
  if (from_spans != got) return std::string(K::name) + " spans != coverage";
  return std::nullopt;
}

// Even-odd coverage is additive mod 2: rings A and B together cover the XOR
// of their separate even-odd coverages (every kernel; no oracle needed).
template <Kernel K>
std::optional<std::string> check_even_odd_xor(const RasterCase& c, int bits = 8) {
  if (c.rings.size() < 2) return std::nullopt;
  const auto in = to_kernel<K>(c.rings, bits);
  raster::FillOptions o;
  o.fill = raster::FillRule::even_odd;
  o.tie = c.tie;
  o.subpixel_bits = bits;
  const std::vector<Ring<typename K::FT>> a(in.rings.begin(), in.rings.begin() + 1),
      rest(in.rings.begin() + 1, in.rings.end());
  const auto ca = raster::coverage<K>(a, c.width, c.height, o);
  const auto cb = raster::coverage<K>(rest, c.width, c.height, o);
  const auto all = raster::coverage<K>(in.rings, c.width, c.height, o);
  for (std::size_t k = 0; k < all.size(); ++k)
    if (all[k] != (ca[k] ^ cb[k]))
      return std::string(K::name) + " even-odd(A + B) != even-odd(A) xor even-odd(B) at pixel " +
             std::to_string(k % c.width) + ", " + std::to_string(k / c.width);
  return std::nullopt;
}

// Watertightness: the pieces filled one by one (nonzero) cover every pixel
// exactly as often as the outline does (once inside, never outside).
// `cover(ring)` is the rasterizer under test, returning a CoverageMask.
template <class Cover>
std::optional<std::string> check_watertight(const RasterMesh& m, Cover&& cover,
                                            std::string_view what) {
  const auto outline = cover(m.outline);
  std::vector<std::uint8_t> count(outline.size(), 0);
  for (const auto& piece : m.pieces) {
    const auto c = cover(piece);
    for (std::size_t k = 0; k < c.size(); ++k) count[k] = std::uint8_t(count[k] + c[k]);
  }
  if (count != outline) {
    std::string s = std::string(what) + ": pieces do not tile the outline " + text_of(m.outline) +
                    "\n  outline\n" + picture(outline, m.width, m.height) +
                    "  pieces (coverage count)\n" + picture(count, m.width, m.height);
    return s;
  }
  return std::nullopt;
}

}  // namespace clipkit::testing
