// Chapter 4 of the demo report: rasterization. DDA and Bresenham on the
// seed's two slopes, the fill rules on a pentagram, the tie rule on two
// triangles sharing an edge through pixel centres, a triangle mesh covering
// every pixel once, and the agreement of every kernel with the exact
// coverage oracle on random cases.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "cases.hpp"
#include "clipkit/raster/fill.hpp"
#include "clipkit/raster/line.hpp"
#include "clipkit/raster/triangle.hpp"
#include "clipkit/testing/raster_cases.hpp"
#include "report.hpp"

namespace clipkit::cli {
namespace {

using raster::CoverageMask;
using raster::FillRule;
using raster::TieRule;
using RRing = Ring<Rational>;

// A w x h pixel grid (y up) with pixels filled by class; `classes[k]` for
// pixel k (empty: not drawn), pixel centres as small dots.
Svg pixel_grid(int w, int h, const std::vector<std::string>& classes, double width_px) {
  Svg s(0, 0, w, h, width_px);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const auto& c = classes[static_cast<std::size_t>(j * w + i)];
      s.rect(i, j, i + 1, j + 1, c.empty() ? "pxg" : c);
    }
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) s.dot({i + 0.5, j + 0.5}, 1.2, "ctr");
  return s;
}

std::vector<Svg::Pt> pts(const RRing& r) {
  std::vector<Svg::Pt> out;
  for (const auto& p : r) out.push_back({round_to_double(p.x), round_to_double(p.y)});
  return out;
}

std::vector<Ring<std::int32_t>> fixed_rings(const std::vector<RRing>& rings) {
  return testing::to_kernel<FixedKernel>(rings, 8).rings;
}

// ---- lines ----

std::string line_figure(raster::Pixel a, raster::Pixel b, int w, int h, std::string& note) {
  const auto bres = raster::bresenham_line(a, b);
  const auto dda = raster::dda_line(a.x, a.y, b.x, b.y);
  std::vector<std::string> cls(static_cast<std::size_t>(w * h));
  for (const auto& p : bres) cls[static_cast<std::size_t>(p.y * w + p.x)] = "px0";
  Svg s = pixel_grid(w, h, cls, 300);
  for (const auto& p : dda) s.dot({p.x + 0.5, p.y + 0.5}, 3.2, "end");
  s.line({a.x + 0.5, a.y + 0.5}, {b.x + 0.5, b.y + 0.5}, "in");
  note += dda == bres ? "identical" : "DIFFERENT";
  return s.str("DDA and Bresenham");
}

// ---- the agreement rows ----

std::vector<std::uint8_t> case_bytes(CaseRng& rng) {
  std::vector<std::uint8_t> b(static_cast<std::size_t>(rng.uniform(8, 160)));
  for (auto& x : b) x = static_cast<std::uint8_t>(rng.uniform(0, 255));
  return b;
}

template <Kernel K>
void fill_rows(const DemoOptions& opt, std::vector<AgreementRow>& rows) {
  CaseRng rng(opt.seed * 7919 + 17);
  const auto row = [](std::string check, std::string algorithm) {
    AgreementRow r;
    r.check = std::move(check);
    r.kernel = std::string(K::name);
    r.algorithm = std::move(algorithm);
    return r;
  };
  AgreementRow fill = row("polygon fill / exact coverage", "edge table + AEL");
  AgreementRow tri = row("triangle / exact coverage", "edge functions");
  AgreementRow mesh = row("mesh / covered exactly once", "edge functions");
  const long n = std::max(50L, opt.cases / 10);
  for (long k = 0; k < n; ++k) {
    const auto bytes = case_bytes(rng);
    testing::ByteReader b(bytes.data(), bytes.size());
    const auto c = testing::decode_raster_case(b, k % 2 == 1);
    ++fill.checked;
    if (const auto f = testing::check_coverage<K>(c)) {
      ++fill.status_mismatches;
      if (fill.examples.size() < 3) fill.examples.push_back(testing::text_of(c) + ": " + *f);
    }
    for (const auto& r : c.rings) {
      if (r.size() < 3) continue;
      const RRing t(r.begin(), r.begin() + 3);
      const auto in = testing::to_kernel<K>({t}, 8);
      raster::TriangleOptions o;
      o.tie = c.tie;
      const auto& q = in.rings.front();
      ++tri.checked;
      if (raster::triangle_coverage<K>(q[0], q[1], q[2], c.width, c.height, o) !=
          oracle::exact_coverage(in.exact, c.width, c.height, FillRule::nonzero, c.tie)) {
        ++tri.status_mismatches;
        if (tri.examples.size() < 3) tri.examples.push_back("triangle " + testing::text_of(t));
      }
    }
    testing::ByteReader b2(bytes.data(), bytes.size());
    const auto m = testing::decode_raster_mesh(b2);
    raster::TriangleOptions o;
    o.tie = m.tie;
    raster::FillOptions fo;
    fo.tie = m.tie;
    auto cover = [&](const RRing& r) {
      const auto in = testing::to_kernel<K>({r}, 8);
      const auto& q = in.rings.front();
      if (q.size() == 3)
        return raster::triangle_coverage<K>(q[0], q[1], q[2], m.width, m.height, o);
      return raster::coverage<K>(in.rings, m.width, m.height, fo);
    };
    ++mesh.checked;
    if (const auto f = testing::check_watertight(m, cover, "mesh")) {
      ++mesh.status_mismatches;
      if (mesh.examples.size() < 3) mesh.examples.push_back(*f);
    }
  }
  for (auto* r : {&fill, &tri, &mesh}) rows.push_back(std::move(*r));
}

}  // namespace

void chapter_rasterization(Report& r, const DemoOptions& opt) {
  r.begin_chapter("raster", "Rasterization: lines, fill rules, triangles");
  std::string& h = r.html();
  const int n = r.chapter_number();

  // ---- DDA and Bresenham ----
  h += "<h3>" + std::to_string(n) +
       ".1 DDA and Bresenham</h3>\n"
       "<p>The seed's two cases: a slope of at most 1 steps in x and picks the nearest y, "
       "a slope above 1 swaps the roles of x and y. Squares: Bresenham's pixels (integers "
       "only, the decision variable d<sub>0</sub> = 2&Delta;y &minus; &Delta;x); dots: the DDA's "
       "(floating point, each minor coordinate computed as k&Delta;y/&Delta;x and rounded half "
       "up, which decides exactly for endpoints below 2<sup>25</sup>, "
       "<code>raster/line.hpp</code>). Both take a tie (the ideal line exactly halfway between "
       "two pixels) to the larger coordinate, so the pixel set does not depend on the drawing "
       "direction.</p>\n<div class=\"grid grid2\">";
  {
    std::string a, b;
    const std::string fa = line_figure({1, 1}, {14, 6}, 16, 8, a);
    const std::string fb = line_figure({2, 1}, {6, 14}, 8, 16, b);
    h += figure(fa,
                "(1, 1) &rarr; (14, 6), slope 5/13: one pixel per column; DDA and "
                "Bresenham " +
                    a);
    h += figure(fb,
                "(2, 1) &rarr; (6, 14), slope 13/4: one pixel per row; DDA and "
                "Bresenham " +
                    b);
  }
  h += "</div>\n";

  // ---- fill rules ----
  h += "<h3>" + std::to_string(n) +
       ".2 Fill rules</h3>\n"
       "<p>A pentagram drawn as one self-intersecting ring: its points have winding number 1, "
       "its inner pentagon 2. Even-odd fills odd winding numbers and leaves the centre empty; "
       "non-zero fills it. A pixel is covered iff its centre (the dot) is inside. All three "
       "kernels give these pixels (the vertices are on the 1/256 grid).</p>\n"
       "<div class=\"grid grid2\">";
  {
    RRing star;
    const int w = 24;
    for (int k = 0; k < 5; ++k) {
      const double a = M_PI / 2 + (2 * M_PI / 5) * ((2 * k) % 5);
      star.push_back({ratio(std::lround(256 * (12 + 11.3 * std::cos(a))), 256),
                      ratio(std::lround(256 * (11.6 + 11.3 * std::sin(a))), 256)});
    }
    for (FillRule f : {FillRule::even_odd, FillRule::nonzero}) {
      raster::FillOptions o;
      o.fill = f;
      const auto m = raster::coverage<FixedKernel>(fixed_rings({star}), w, w, o);
      std::vector<std::string> cls(m.size());
      long count = 0;
      for (std::size_t k = 0; k < m.size(); ++k) {
        if (m[k]) cls[k] = "px0";
        count += m[k];
      }
      Svg s = pixel_grid(w, w, cls, 300);
      s.polygon(pts(star), "in");
      h += figure(s.str(std::string(to_string(f))), "<code>--fill " + std::string(to_string(f)) +
                                                        "</code>: " + std::to_string(count) +
                                                        " pixels");
    }
  }
  h += "</div>\n";

  // ---- tie rule ----
  h += "<h3>" + std::to_string(n) +
       ".3 Pixel centres on edges: the tie rule</h3>\n"
       "<p>The square [1.5, 5.5]&sup2; as two triangles whose edges all run through pixel "
       "centres. A centre exactly on an edge is decided by moving it infinitesimally right "
       "and up (bottom-left, the default) or right and down (top-left): the moved point is on "
       "no edge, so each centre on the shared diagonal goes to exactly one triangle and the "
       "two triangles together cover the square's pixels once. Bottom-left is what Mesa's "
       "llvmpipe renders in OpenGL's lower-left-origin window coordinates (left and bottom "
       "edges inside; measured through OSMesa, docs/ALGORITHMS.md).</p>\n"
       "<div class=\"grid grid2\">";
  {
    const RRing lower = {
        {ratio(3, 2), ratio(3, 2)}, {ratio(11, 2), ratio(3, 2)}, {ratio(11, 2), ratio(11, 2)}};
    const RRing upper = {
        {ratio(3, 2), ratio(3, 2)}, {ratio(11, 2), ratio(11, 2)}, {ratio(3, 2), ratio(11, 2)}};
    for (TieRule t : {TieRule::bottom_left, TieRule::top_left}) {
      raster::TriangleOptions o;
      o.tie = t;
      std::vector<std::string> cls(64);
      int both = 0;
      const auto fl = fixed_rings({lower, upper});
      const auto a = raster::triangle_coverage<FixedKernel>(fl[0][0], fl[0][1], fl[0][2], 8, 8, o);
      const auto b = raster::triangle_coverage<FixedKernel>(fl[1][0], fl[1][1], fl[1][2], 8, 8, o);
      for (std::size_t k = 0; k < 64; ++k) {
        if (a[k]) cls[k] = "px0";
        if (b[k]) cls[k] = "px1";
        both += a[k] & b[k];
      }
      Svg s = pixel_grid(8, 8, cls, 260);
      s.polygon(pts(lower), "in");
      s.polygon(pts(upper), "in");
      h += figure(s.str(std::string(to_string(t))),
                  "<code>--tie " + std::string(to_string(t)) +
                      "</code>: lower-right triangle red, upper-left green; pixels in both: " +
                      std::to_string(both));
    }
  }
  h += "</div>\n";

  // ---- mesh ----
  h += "<h3>" + std::to_string(n) +
       ".4 A triangle mesh with shared edges</h3>\n"
       "<p>A jittered 6&times;4 grid of quads, each split along a diagonal, drawn triangle by "
       "triangle with the fixed-point edge-function rasterizer (8 subpixel bits, "
       "<code>raster/triangle.hpp</code>); vertices sit on pixel centres and corners. The "
       "colours alternate by triangle; a pixel drawn twice would be black, a pixel inside "
       "the outline and drawn by no triangle would be white with a red frame.</p>\n";
  {
    const int w = 28, hgt = 20, nx = 6, ny = 4;
    CaseRng rng(opt.seed + 99);
    std::vector<Point2<Rational>> node;
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const Rational jx = ratio(rng.uniform(-3, 3), 8);
        const Rational jy = ratio(rng.uniform(-3, 3), 8);
        const bool centre = rng.percent(40);
        node.push_back({Rational(2 + 4 * i) + (centre ? ratio(1, 2) : jx),
                        Rational(2 + 4 * j) + (centre ? ratio(1, 2) : jy)});
      }
    auto at = [&](int i, int j) { return node[static_cast<std::size_t>(j * (nx + 1) + i)]; };
    std::vector<RRing> tris;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if ((i + j) % 2 == 0) {
          tris.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
          tris.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        } else {
          tris.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
          tris.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
        }
      }
    RRing outline;
    for (int i = 0; i < nx; ++i) outline.push_back(at(i, 0));
    for (int j = 0; j < ny; ++j) outline.push_back(at(nx, j));
    for (int i = nx; i > 0; --i) outline.push_back(at(i, ny));
    for (int j = ny; j > 0; --j) outline.push_back(at(0, j));
    const auto inside = raster::coverage<FixedKernel>(fixed_rings({outline}), w, hgt, {});
    std::vector<int> count(inside.size(), 0);
    std::vector<std::string> cls(inside.size());
    const auto ft = fixed_rings(tris);
    for (std::size_t t = 0; t < ft.size(); ++t) {
      const auto m = raster::triangle_coverage<FixedKernel>(ft[t][0], ft[t][1], ft[t][2], w, hgt);
      for (std::size_t k = 0; k < m.size(); ++k)
        if (m[k]) {
          ++count[k];
          cls[k] = "px" + std::to_string(t % 3);
        }
    }
    long twice = 0, missed = 0, outside = 0;
    for (std::size_t k = 0; k < count.size(); ++k) {
      if (count[k] > 1) {
        ++twice;
        cls[k] = "pxbad";
      }
      if (count[k] == 0 && inside[k]) {
        ++missed;
        cls[k] = "pxmiss";
      }
      if (count[k] > 0 && !inside[k]) ++outside;
    }
    Svg s = pixel_grid(w, hgt, cls, 560);
    for (const auto& t : tris) s.polygon(pts(t), "in");
    h += figure(s.str("triangle mesh"),
                std::to_string(tris.size()) +
                    " triangles; pixels drawn twice: " + std::to_string(twice) +
                    ", inside the outline but missed: " + std::to_string(missed) +
                    ", outside it: " + std::to_string(outside));
    AgreementRow row;
    row.check = "demo mesh / covered exactly once";
    row.kernel = "fixed";
    row.algorithm = "edge functions";
    row.checked = 1;
    row.status_mismatches = (twice + missed + outside) > 0 ? 1 : 0;
    r.add_agreement(row);
  }

  // ---- agreement ----
  h += "<h3>" + std::to_string(n) +
       ".5 Agreement with the exact coverage oracle</h3>\n"
       "<p>Random cases from the fuzz_raster decoder (<code>testing/raster_cases.hpp</code>): "
       "up to three rings of up to nine vertices on pixel centres, corners, one subpixel off "
       "them, far outside, with horizontal and vertical edges and repeated vertices, every fill "
       "rule and both tie rules; half of them off the 1/256 grid (the float kernel then covers "
       "its rounded input and the fixed kernel its snapped input, each compared with the "
       "oracle on that input). The oracle locates each pixel centre in a CGAL arrangement of "
       "the edges with per-face winding numbers. Meshes: fans and jittered quad grids, drawn "
       "triangle by triangle, must cover each pixel of their outline exactly once. Here \"status "
       "mismatches\" counts the cases whose pixels differ from the oracle's (or, for meshes, that "
       "cover a pixel twice, miss one or cover one outside).</p>\n";
  std::vector<AgreementRow> rows;
  fill_rows<FloatKernel>(opt, rows);
  fill_rows<FixedKernel>(opt, rows);
  fill_rows<ExactKernel>(opt, rows);
  append_agreement_table(r, rows);
  for (auto& row : rows) r.add_agreement(std::move(row));
  r.end_chapter();
}

}  // namespace clipkit::cli
