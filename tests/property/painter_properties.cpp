// Depth sort / painter's algorithm properties against the exact
// nearest-surface oracle (clipkit/testing/depth_oracle.hpp): random small
// scenes (2 .. 12 triangles, 32 x 32, 4 or 8 subpixel bits, both tie rules)
// biased to the hard cases -- shared vertices and edges, exactly coplanar
// triangles, vertices on pixel centres and corners, depths from a coarse set
// (ties) or any float, degenerate triangles -- and the laws:
//   - the painter shows the exactly nearest surface at every pixel that is
//     not an exact tie, and one of the tied surfaces where it is;
//   - its picture does not depend on the input order (untied pixels);
//   - every piece is convex, exactly in its triangle's plane, and the pieces
//     of a triangle tile it (pixels covered once each, exact areas add up);
//   - the z-buffer (draw_triangles, GL_LESS) agrees wherever the oracle's
//     depth gap is far above float rounding.
// Sized by RC_PARAMS=max_success=N (tests/CMakeLists.txt).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "clipkit/core/polygon.hpp"
#include "clipkit/core/rational.hpp"
#include "clipkit/raster/fill.hpp"
#include "clipkit/raster/framebuffer.hpp"
#include "clipkit/raster/painter.hpp"
#include "clipkit/raster/triangle.hpp"
#include "clipkit/testing/depth_oracle.hpp"

namespace ck = clipkit;
namespace ckr = clipkit::raster;
namespace ckt = clipkit::testing;

namespace {

constexpr int kSize = 32;
constexpr ckr::Rgba8 kBackground{0, 0, 0, 0};

struct Scene {
  int bits = 8;
  ckr::TieRule tie = ckr::TieRule::bottom_left;
  std::vector<ckr::Vertex> v;
  std::vector<std::uint32_t> idx;
  std::vector<ckr::Rgba8> colour;  // per triangle: flat, distinct

  std::size_t triangles() const { return idx.size() / 3; }
  ckr::DrawOptions options() const {
    ckr::DrawOptions o;
    o.tie = tie;
    o.subpixel_bits = bits;
    o.interpolation = ckr::Interpolation::screen;
    return o;
  }
  std::string text() const {
    std::ostringstream os;
    os << "bits " << bits << " tie " << ckr::to_string(tie) << "\n";
    for (std::size_t t = 0; t < triangles(); ++t) {
      os << "  t" << t << ":";
      for (int k = 0; k < 3; ++k) {
        const ckr::Vertex& p = v[idx[3 * t + static_cast<std::size_t>(k)]];
        os << " (" << p.x << ", " << p.y << ", " << ck::format_double(p.z) << ")";
      }
      os << "\n";
    }
    return os.str();
  }
};

std::array<float, 4> colour_of(std::size_t t) {
  const auto k = static_cast<int>(t);
  return {static_cast<float>(20 * k + 10) / 255.0f, static_cast<float>(255 - 17 * k) / 255.0f,
          static_cast<float>((53 * k) % 256) / 255.0f, 1.0f};
}

// A coordinate in subpixel units: pixel corners and centres often, any
// subpixel value otherwise, a little outside the framebuffer sometimes.
std::int32_t gen_coord(int bits) {
  const int one = 1 << bits;
  switch (*rc::gen::inRange(0, 4)) {
    case 0:
      return *rc::gen::inRange(-1, kSize + 2) * one;  // corner
    case 1:
      return *rc::gen::inRange(-1, kSize + 1) * one + one / 2;  // centre
    case 2:
      return *rc::gen::inRange(0, 4 * kSize + 1) * (one / 4);  // quarters
    default:
      return *rc::gen::inRange(-one, (kSize + 1) * one);  // any
  }
}

// A depth: from a coarse set (ties between triangles), or any float in [0, 1].
float gen_depth() {
  if (*rc::gen::inRange(0, 2) == 0) return static_cast<float>(*rc::gen::inRange(0, 9)) / 8.0f;
  return static_cast<float>(*rc::gen::inRange(0, (1 << 24) + 1)) / static_cast<float>(1 << 24);
}

// A plane z = c + a x + b y (x, y in pixels) with dyadic a, b, c of few bits:
// its value at grid points is exactly a float.
struct GridPlane {
  int a = 0, b = 0, c = 0;  // a / 2^8, b / 2^8, c / 2^4
  // z at subpixel (x, y), or -1 when outside [0, 1].
  float at(std::int32_t x, std::int32_t y, int bits) const {
    // c / 16 + (a x + b y) / 2^(8 + bits): exact in double and in float
    // (|numerator| < 2^24 over 2^(12 + bits)).
    const double z =
        std::ldexp(static_cast<double>(c), -4) +
        std::ldexp(static_cast<double>(a) * x + static_cast<double>(b) * y, -(8 + bits));
    return z >= 0 && z <= 1 ? static_cast<float>(z) : -1.0f;
  }
};

GridPlane gen_plane() {
  return {*rc::gen::inRange(-2, 3), *rc::gen::inRange(-2, 3), *rc::gen::inRange(6, 11)};
}

Scene gen_scene() {
  Scene s;
  s.bits = *rc::gen::element(4, 8);
  s.tie = *rc::gen::element(ckr::TieRule::bottom_left, ckr::TieRule::top_left);
  const int n = *rc::gen::inRange(2, 13);
  std::vector<GridPlane> planes;
  auto add_vertex = [&](std::int32_t x, std::int32_t y, float z) {
    ckr::Vertex p;
    p.x = x;
    p.y = y;
    p.z = z;
    s.v.push_back(p);
    return static_cast<std::uint32_t>(s.v.size() - 1);
  };
  for (int t = 0; t < n; ++t) {
    std::array<std::uint32_t, 3> tri{};
    const int kind = *rc::gen::inRange(0, 10);
    bool done = false;
    if (kind >= 6 && kind <= 7) {
      // In a plane of grid depths: a new one, or one used before (coplanar).
      const GridPlane pl = (kind == 7 && !planes.empty())
                               ? planes[*rc::gen::inRange<std::size_t>(0, planes.size())]
                               : gen_plane();
      done = true;
      for (auto& k : tri) {
        const std::int32_t x = gen_coord(s.bits), y = gen_coord(s.bits);
        const float z = pl.at(x, y, s.bits);
        if (z < 0) done = false;
        k = add_vertex(x, y, std::max(z, 0.0f));
      }
      if (done) planes.push_back(pl);
    }
    if (!done && kind >= 8 && s.v.size() >= 3) {
      // Sharing an edge with an earlier triangle (or any two vertices).
      const std::size_t e = *rc::gen::inRange<std::size_t>(0, s.idx.size());
      const std::size_t base = e - e % 3;
      tri[0] = s.idx[e];
      tri[1] = s.idx[base + (e - base + 1) % 3];
      tri[2] = add_vertex(gen_coord(s.bits), gen_coord(s.bits), gen_depth());
      done = true;
    }
    if (!done) {
      for (auto& k : tri) {
        // Reuse an earlier vertex sometimes (shared vertices).
        if (!s.v.empty() && *rc::gen::inRange(0, 4) == 0)
          k = *rc::gen::inRange<std::uint32_t>(0, static_cast<std::uint32_t>(s.v.size()));
        else
          k = add_vertex(gen_coord(s.bits), gen_coord(s.bits), gen_depth());
      }
    }
    for (const auto k : tri) s.idx.push_back(k);
  }
  // Flat colours: give every triangle its own vertices (copies) so that a
  // shared position keeps one colour per triangle.
  std::vector<ckr::Vertex> flat;
  for (std::size_t t = 0; t < s.triangles(); ++t) {
    for (int k = 0; k < 3; ++k) {
      ckr::Vertex p = s.v[s.idx[3 * t + static_cast<std::size_t>(k)]];
      p.attr = colour_of(t);
      flat.push_back(p);
    }
    s.colour.push_back(ckr::fragment_color(colour_of(t)));
  }
  s.v = std::move(flat);
  std::iota(s.idx.begin(), s.idx.end(), 0u);
  return s;
}

// Triangle u lies in the plane of triangle t (exactly).
bool same_plane(const Scene& s, std::size_t t, std::size_t u) {
  auto point = [&](std::size_t tri, std::size_t k) {
    const ckr::Vertex& p = s.v[s.idx[3 * tri + k]];
    return std::array<ck::Rational, 3>{ck::FixedKernel::to_rational(p.x, s.bits),
                                       ck::FixedKernel::to_rational(p.y, s.bits),
                                       ck::Rational(static_cast<double>(p.z))};
  };
  const auto a = point(t, 0), b = point(t, 1), c = point(t, 2);
  for (std::size_t k = 0; k < 3; ++k) {
    const auto v = point(u, k);
    std::array<ck::Rational, 3> r1, r2, r3;
    for (int i = 0; i < 3; ++i) {
      r1[i] = b[i] - a[i];
      r2[i] = c[i] - a[i];
      r3[i] = v[i] - a[i];
    }
    const ck::Rational det = r1[0] * (r2[1] * r3[2] - r2[2] * r3[1]) -
                             r1[1] * (r2[0] * r3[2] - r2[2] * r3[0]) +
                             r1[2] * (r2[0] * r3[1] - r2[1] * r3[0]);
    if (sgn(det) != 0) return false;
  }
  return true;
}

ckr::Framebuffer paint(const Scene& s, ckr::DepthSortStats* st = nullptr) {
  ckr::Framebuffer fb(kSize, kSize);
  ckr::draw_painter(fb, s.v, s.idx, s.options(), st);
  return fb;
}

std::string picture(const ckr::Framebuffer& fb, const Scene& s) {
  std::string pic;
  for (int j = kSize - 1; j >= 0; --j) {
    pic += "    ";
    for (int i = 0; i < kSize; ++i) {
      const ckr::Rgba8 c = fb.pixel(i, j);
      char ch = '.';
      for (std::size_t t = 0; t < s.colour.size(); ++t)
        if (c == s.colour[t]) ch = static_cast<char>('a' + t);
      pic += ch;
    }
    pic += '\n';
  }
  return pic;
}

}  // namespace

RC_GTEST_PROP(RasterPainter, shows_the_exactly_nearest_surface, ()) {
  const Scene s = gen_scene();
  ckr::DepthSortStats st;
  const ckr::Framebuffer fb = paint(s, &st);
  const ckt::NearestSurface ns = ckt::nearest_surface(s.v, s.idx, kSize, kSize, s.bits, s.tie);
  RC_CLASSIFY(st.splits > 0, "split");
  RC_CLASSIFY(st.cycles > 0, "cycle");
  RC_CLASSIFY(std::count(ns.tied.begin(), ns.tied.end(), 1) > 0, "tied pixels");
  bool coplanar_tie = false;
  for (int j = 0; j < kSize; ++j) {
    for (int i = 0; i < kSize; ++i) {
      const std::size_t p = ns.at(i, j);
      const ckr::Rgba8 got = fb.pixel(i, j);
      bool ok = false;
      if (ns.tied[p]) {
        // Tied surfaces all in one plane: the lowest index wins; otherwise
        // any of them.
        bool one_plane = true;
        for (const auto t : ns.tied_with[p])
          one_plane = one_plane && same_plane(s, static_cast<std::size_t>(ns.tied_with[p][0]),
                                              static_cast<std::size_t>(t));
        coplanar_tie = coplanar_tie || one_plane;
        if (one_plane) {
          ok = got == s.colour[static_cast<std::size_t>(ns.nearest[p])];
        } else {
          for (const auto t : ns.tied_with[p])
            ok = ok || got == s.colour[static_cast<std::size_t>(t)];
        }
      } else {
        ok = got ==
             (ns.nearest[p] < 0 ? kBackground : s.colour[static_cast<std::size_t>(ns.nearest[p])]);
      }
      if (!ok)
        RC_FAIL("pixel (" + std::to_string(i) + ", " + std::to_string(j) + "): nearest " +
                std::to_string(ns.nearest[p]) + (ns.tied[p] ? " (tied)" : "") + "\n" + s.text() +
                picture(fb, s));
    }
  }
  RC_CLASSIFY(coplanar_tie, "coplanar tie");
  RC_ASSERT(st.input == s.triangles());
  RC_ASSERT(st.output >= st.input - st.dropped_degenerate);
  RC_ASSERT(st.output == st.input - st.dropped_degenerate + st.splits);
}

RC_GTEST_PROP(RasterPainter, picture_does_not_depend_on_input_order, ()) {
  const Scene s = gen_scene();
  std::vector<std::size_t> perm(s.triangles());
  std::iota(perm.begin(), perm.end(), std::size_t{0});
  for (std::size_t k = perm.size(); k > 1; --k)  // Fisher-Yates
    std::swap(perm[k - 1], perm[*rc::gen::inRange<std::size_t>(0, k)]);
  Scene r = s;
  r.idx.clear();
  r.colour.clear();
  for (const std::size_t t : perm) {
    for (std::size_t k = 0; k < 3; ++k) r.idx.push_back(s.idx[3 * t + k]);
    r.colour.push_back(s.colour[t]);
  }
  const ckr::Framebuffer a = paint(s), b = paint(r);
  const ckt::NearestSurface ns = ckt::nearest_surface(s.v, s.idx, kSize, kSize, s.bits, s.tie);
  for (std::size_t p = 0; p < ns.tied.size(); ++p)
    if (!ns.tied[p] && !(a.colors()[p] == b.colors()[p]))
      RC_FAIL("pixel " + std::to_string(p) + " differs\n" + s.text() + picture(a, s) + "\n" +
              picture(b, s));
}

// The screen-space bins change nothing but the count of pairs tests 1 and 2
// decide: the same pieces in the same order as the full scan.
RC_GTEST_PROP(RasterPainter, spatial_index_gives_the_full_scans_pieces, ()) {
  const Scene s = gen_scene();
  ckr::DepthSortOptions scan;
  scan.spatial_index = false;
  ckr::DepthSortStats a, b;
  const std::vector<ckr::PainterPiece> pa = ckr::depth_sort(s.v, s.idx, s.bits, &a);
  const std::vector<ckr::PainterPiece> pb = ckr::depth_sort(s.v, s.idx, s.bits, &b, scan);
  RC_ASSERT(pa.size() == pb.size());
  for (std::size_t k = 0; k < pa.size(); ++k) {
    RC_ASSERT(pa[k].source == pb[k].source);
    RC_ASSERT(pa[k].whole == pb[k].whole);
    RC_ASSERT(pa[k].v == pb[k].v);
  }
  RC_ASSERT(a.swaps == b.swaps && a.splits == b.splits && a.cycles == b.cycles);
  for (std::size_t t = 2; t < 5; ++t) RC_ASSERT(a.passed_by_test[t] == b.passed_by_test[t]);
  RC_ASSERT(a.comparisons <= b.comparisons);
  RC_ASSERT(b.comparisons - a.comparisons ==
            b.passed_by_test[0] + b.passed_by_test[1] - a.passed_by_test[0] - a.passed_by_test[1]);
}

RC_GTEST_PROP(RasterPainter, pieces_are_convex_planar_and_tile_their_triangle, ()) {
  const Scene s = gen_scene();
  const std::vector<ckr::PainterPiece> pieces = ckr::depth_sort(s.v, s.idx, s.bits);
  ckr::FillOptions fo;
  fo.tie = s.tie;
  ckr::TriangleOptions to;
  to.tie = s.tie;
  to.subpixel_bits = s.bits;
  const std::size_t npix = std::size_t{kSize} * kSize;
  std::vector<std::vector<int>> count(s.triangles(), std::vector<int>(npix, 0));
  std::vector<ck::Rational> area(s.triangles());
  for (const ckr::PainterPiece& piece : pieces) {
    RC_ASSERT(piece.source < s.triangles());
    RC_ASSERT(piece.v.size() >= 3u);
    std::array<std::array<ck::Rational, 3>, 3> tri;
    for (std::size_t k = 0; k < 3; ++k) {
      const ckr::Vertex& p = s.v[s.idx[3 * piece.source + k]];
      tri[k] = {ck::FixedKernel::to_rational(p.x, s.bits),
                ck::FixedKernel::to_rational(p.y, s.bits), ck::Rational(static_cast<double>(p.z))};
    }
    const auto& a = tri[0];
    const auto& b = tri[1];
    const auto& c = tri[2];
    const ck::Rational d = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    const int orient = sgn(d);
    RC_ASSERT(orient != 0);
    const std::size_t n = piece.v.size();
    ck::Ring<ck::Rational> ring;
    ck::Rational a2;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& p = piece.v[i];
      const auto& q = piece.v[(i + 1) % n];
      const auto& r = piece.v[(i + 2) % n];
      // In the triangle's plane: the barycentric blend of its depths at (x, y).
      const ck::Rational l1 = ((b[0] - p[0]) * (c[1] - p[1]) - (b[1] - p[1]) * (c[0] - p[0])) / d;
      const ck::Rational l2 = ((c[0] - p[0]) * (a[1] - p[1]) - (c[1] - p[1]) * (a[0] - p[0])) / d;
      const ck::Rational l3 = 1 - l1 - l2;
      const ck::Rational z = l1 * a[2] + l2 * b[2] + l3 * c[2];
      const bool planar = z == p[2];
      RC_ASSERT(planar);
      // Inside the triangle (closed), and strictly convex, turning its way.
      const bool inside = sgn(l1) >= 0 && sgn(l2) >= 0 && sgn(l3) >= 0;
      RC_ASSERT(inside);
      const ck::Rational turn = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
      const int turn_sign = sgn(turn);
      RC_ASSERT(turn_sign == orient);
      ring.push_back({p[0], p[1]});
      a2 += p[0] * q[1] - p[1] * q[0];
    }
    area[piece.source] += abs(a2);
    const std::vector<ck::Ring<ck::Rational>> rings{ring};
    const ckr::CoverageMask m = ckr::coverage<ck::ExactKernel>(rings, kSize, kSize, fo);
    for (std::size_t p = 0; p < npix; ++p) count[piece.source][p] += m[p];
  }
  for (std::size_t t = 0; t < s.triangles(); ++t) {
    const ckr::Vertex& a = s.v[s.idx[3 * t]];
    const ckr::Vertex& b = s.v[s.idx[3 * t + 1]];
    const ckr::Vertex& c = s.v[s.idx[3 * t + 2]];
    const ckr::CoverageMask want = ckr::triangle_coverage<ck::FixedKernel>(
        {a.x, a.y}, {b.x, b.y}, {c.x, c.y}, kSize, kSize, to);
    for (std::size_t p = 0; p < npix; ++p)
      if (count[t][p] != want[p])
        RC_FAIL("triangle " + std::to_string(t) + " pixel " + std::to_string(p) + ": covered " +
                std::to_string(count[t][p]) + " times by its pieces, " +
                std::to_string(int(want[p])) + " by the triangle\n" + s.text());
    auto r = [&](std::int32_t v) { return ck::FixedKernel::to_rational(v, s.bits); };
    const ck::Rational d =
        (r(b.x) - r(a.x)) * (r(c.y) - r(a.y)) - (r(b.y) - r(a.y)) * (r(c.x) - r(a.x));
    // Dropped (zero-area) triangles have no pieces and no area.
    const bool area_equal = area[t] == abs(d);
    RC_ASSERT(area_equal);
  }
}

// draw_triangles (GL_LESS, float depth) shows the same surface as the painter
// wherever the next surface is more than 2^-20 behind: far above the float
// rounding of interpolated depth (< 2^-24 relative, plus the double plane).
// The depth buffer's clear value 1 acts as one more surface under GL_LESS, so
// pixels whose nearest depth is within 2^-20 of 1 are skipped too.
RC_GTEST_PROP(RasterPainter, zbuffer_agrees_where_surfaces_are_apart, ()) {
  const Scene s = gen_scene();
  const ckr::Framebuffer p = paint(s);
  ckr::Framebuffer z(kSize, kSize);
  ckr::draw_triangles(z, s.v, s.idx, s.options());
  const ckt::NearestSurface ns = ckt::nearest_surface(s.v, s.idx, kSize, kSize, s.bits, s.tie);
  std::size_t compared = 0;
  for (std::size_t k = 0; k < ns.gap.size(); ++k) {
    if (ns.tied[k] || !(ns.gap[k] > 0x1p-20) || ns.depth[k] > 1 - 0x1p-20) continue;
    ++compared;
    if (!(p.colors()[k] == z.colors()[k]))
      RC_FAIL("pixel " + std::to_string(k) + " gap " + ck::format_double(ns.gap[k]) + "\n" +
              s.text() + picture(p, s) + "\n" + picture(z, s));
  }
  RC_CLASSIFY(compared > 0, "compared pixels");
}
