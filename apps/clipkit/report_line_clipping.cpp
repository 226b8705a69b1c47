// Chapter 1 of the demo report: line clipping (Angel, sec. 7.4).
#include <algorithm>
#include <array>

#include "cli.hpp"
#include "clipkit/clip/line_clip.hpp"
#include "line_agreement.hpp"
#include "report.hpp"

namespace clipkit::cli {
namespace {

using RP = Point2<Rational>;

Rational q(long p, long d = 1) {
  Rational r(p, d);
  r.canonicalize();
  return r;
}

Svg::Pt to_pt(const RP& p) {
  return {round_to_double(p.x), round_to_double(p.y)};
}

// One clip, as drawn and as printed (the same text `clipkit clip` writes).
struct Clipped {
  ClipStatus status = ClipStatus::rejected;
  Svg::Pt a{}, b{};
  std::string wkt;
};

template <Kernel K>
Clipped finish(const LineClipResult<K>& r, int F) {
  Clipped c;
  c.status = r.status;
  if (r.status == ClipStatus::rejected) {
    c.wkt = "LINESTRING EMPTY";
    return c;
  }
  const auto& s = r.segment;
  c.a = {K::with_grid(F).approx(s.a.x), K::with_grid(F).approx(s.a.y)};
  c.b = {K::with_grid(F).approx(s.b.x), K::with_grid(F).approx(s.b.y)};
  const auto st = io::NumberStyle::exact;
  c.wkt = "LINESTRING(" + io::format(K::with_grid(F), s.a.x, st) + " " +
          io::format(K::with_grid(F), s.a.y, st) + ", " + io::format(K::with_grid(F), s.b.x, st) +
          " " + io::format(K::with_grid(F), s.b.y, st) + ")";
  return c;
}

template <Kernel K>
typename K::Point kpoint(const RP& p, int F) {
  return {K::with_grid(F).read(p.x), K::with_grid(F).read(p.y)};
}

template <Kernel K>
Clipped clip_rect(const Segment2<Rational>& s, const Box2<Rational>& w, LineAlgorithm alg, int F) {
  using FT = typename K::FT;
  const Box2<FT> kw{K::with_grid(F).read(w.xmin), K::with_grid(F).read(w.ymin),
                    K::with_grid(F).read(w.xmax), K::with_grid(F).read(w.ymax)};
  const Segment2<FT> ks{kpoint<K>(s.a, F), kpoint<K>(s.b, F)};
  return finish<K>(clip<FT, K>(ks, kw, alg), F);
}

template <Kernel K>
Clipped clip_convex(const Segment2<Rational>& s, const std::vector<RP>& ring, int F) {
  using FT = typename K::FT;
  std::vector<typename K::Point> kr;
  for (const auto& p : ring) kr.push_back(kpoint<K>(p, F));
  const auto w = ConvexWindow<K>::make(kr);
  const Segment2<FT> ks{kpoint<K>(s.a, F), kpoint<K>(s.b, F)};
  return finish<K>(clip<FT, K>(ks, w), F);
}

struct Named {
  std::string a, b;  // endpoint letters
  Segment2<Rational> s;
};

constexpr KernelId kKernels[] = {KernelId::float_kernel, KernelId::fixed_kernel,
                                 KernelId::exact_kernel};
constexpr LineAlgorithm kAlgorithms[] = {LineAlgorithm::cohen_sutherland,
                                         LineAlgorithm::liang_barsky, LineAlgorithm::cyrus_beck};

std::string wkt_in(const Segment2<Rational>& s) {
  return "LINESTRING(" + to_string(s.a.x) + " " + to_string(s.a.y) + ", " + to_string(s.b.x) + " " +
         to_string(s.b.y) + ")";
}

std::string code_bits(std::uint8_t c) {  // b0 b1 b2 b3 = above, below, right, left
  std::string s;
  for (std::uint8_t bit : {kAbove, kBelow, kRight, kLeft}) s += (c & bit) ? '1' : '0';
  return s;
}

// Input segments (dashed), their endpoints and labels, and the clipped parts.
void draw_segments(Svg& svg, const std::vector<Named>& segs, const std::vector<Clipped>& out) {
  for (const auto& n : segs) svg.line(to_pt(n.s.a), to_pt(n.s.b), "in");
  for (std::size_t i = 0; i < segs.size(); ++i) {
    if (out[i].status == ClipStatus::rejected) continue;
    svg.line(out[i].a, out[i].b, "out");
  }
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const auto& n = segs[i];
    svg.dot(to_pt(n.s.a), 2.6, "end");
    svg.dot(to_pt(n.s.b), 2.6, "end");
    svg.text(to_pt(n.s.a), n.a, "lbl", -4, -6, "end");
    svg.text(to_pt(n.s.b), n.b, "lbl", 5, -6);
    if (out[i].status == ClipStatus::clipped) {
      svg.dot(out[i].a, 3, "cut");
      svg.dot(out[i].b, 3, "cut");
    }
  }
}

// ---------------------------------------------------------------- 1.1
void cohen_sutherland_section(Report& r, const DemoOptions& opt, const std::string& num) {
  const int F = opt.frac_bits;
  const Box2<Rational> w{q(0), q(0), q(6), q(4)};
  const std::vector<Named> segs = {
      {"A", "B", {{q(1), q(1)}, {q(4), q(3)}}},      // inside: accepted
      {"C", "D", {{q(4), q(1)}, {q(7), q(3)}}},      // one endpoint outside: shortened
      {"E", "F", {{q(1), q(5)}, {q(5), q(13, 2)}}},  // both above: rejected
      {"G", "H", {{q(-2), q(1)}, {q(4), q(6)}}},     // left and above, crossing: clipped
      {"I", "J", {{q(-2), q(3)}, {q(2), q(6)}}},     // left and above, missing: rejected
  };
  std::string& h = r.html();
  h += "<h3 id=\"cohen-sutherland\">" + num +
       " Cohen&ndash;Sutherland: the textbook's five segments</h3>\n";
  h += "<p>The window's sides, extended to infinity, cut the plane into nine regions, each "
       "with a 4-bit outcode <i>b</i><sub>0</sub><i>b</i><sub>1</sub><i>b</i><sub>2</sub>"
       "<i>b</i><sub>3</sub>: <i>b</i><sub>0</sub> = 1 above (<i>y</i> &gt; "
       "<i>y</i><sub>max</sub>), "
       "<i>b</i><sub>1</sub> = 1 below, <i>b</i><sub>2</sub> = 1 right, <i>b</i><sub>3</sub> = 1 "
       "left. <b>AB</b> has both codes zero and is accepted; <b>CD</b> has one endpoint outside "
       "and is shortened; <b>EF</b> has codes sharing a bit (both above) and is rejected without "
       "any intersection; <b>GH</b> and <b>IJ</b> have different non-zero codes, so one "
       "intersection is computed and its outcode re-tested: GH is clipped, IJ passes outside the "
       "corner and is rejected. clipkit never re-tests a <i>rounded</i> intersection point: the "
       "outcode of the cut point is decided exactly from the original line, so every kernel "
       "makes the same decisions. Dashed: input segments; solid red: what the clipper returns. "
       "The same picture is computed by all three algorithms in all three kernels.</p>\n";

  // results[k][a][i]
  std::array<std::array<std::vector<Clipped>, 3>, 3> res;
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t a = 0; a < 3; ++a)
      with_kernel(kKernels[k], [&]<Kernel K>() {
        for (const auto& n : segs) res[k][a].push_back(clip_rect<K>(n.s, w, kAlgorithms[a], F));
      });

  h += "<div class=\"grid grid3l\"><div></div>";
  for (const auto a : kAlgorithms)
    h += "<div class=\"colhead\">" + std::string(to_string(a)) + "</div>";
  for (std::size_t k = 0; k < 3; ++k) {
    h += "<div class=\"rowlabel\">" + html_escape(kernel_label(kKernels[k], F)) + "</div>";
    for (std::size_t a = 0; a < 3; ++a) {
      Svg svg(-3.5, -2.5, 9.5, 7.5, 340);
      for (double x : {0.0, 6.0}) svg.line({x, -2.5}, {x, 7.5}, "ext");
      for (double y : {0.0, 4.0}) svg.line({-3.5, y}, {9.5, y}, "ext");
      svg.rect(0, 0, 6, 4, "win");
      // Outcode of each region, written near its outer corner.
      const double cx[3] = {-3.3, 3, 9.3}, cy[3] = {-2.15, 0.35, 7.05};
      const char* anchor[3] = {"start", "middle", "end"};
      const std::uint8_t colc[3] = {kLeft, kInside, kRight}, rowc[3] = {kBelow, kInside, kAbove};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          svg.text({cx[i], j == 1 && i != 1 ? 2.0 : cy[j]},
                   code_bits(static_cast<std::uint8_t>(colc[i] | rowc[j])), "code", 0, 4,
                   anchor[i]);
      draw_segments(svg, segs, res[k][a]);
      const std::string label =
          std::string(to_string(kAlgorithms[a])) + ", " + kernel_label(kKernels[k], F);
      h += figure(svg.str("Cohen-Sutherland cases: " + label), html_escape(label));
    }
  }
  h += "</div>\n";

  // The numbers behind the figures.
  h += "<table>\n<tr><th>segment</th><th>input</th><th>outcodes</th><th>seed case</th>";
  for (const auto k : kKernels) h += "<th>" + html_escape(kernel_label(k, F)) + "</th>";
  h += "</tr>\n";
  bool all_agree = true;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const auto& n = segs[i];
    const std::uint8_t c0 = outcode<ExactKernel>(n.s.a, w), c1 = outcode<ExactKernel>(n.s.b, w);
    const char* kase = (c0 | c1) == 0         ? "1: both inside"
                       : (c0 == 0 || c1 == 0) ? "2: one inside"
                       : (c0 & c1) != 0       ? "3: same outside side"
                                              : "4: different outside sides";
    h += "<tr><td>" + n.a + n.b + "</td><td class=\"mono\">" + html_escape(wkt_in(n.s)) +
         "</td><td class=\"mono\">" + code_bits(c0) + " " + code_bits(c1) + "</td><td>" + kase +
         "</td>";
    for (std::size_t k = 0; k < 3; ++k) {
      const bool same =
          res[k][0][i].wkt == res[k][1][i].wkt && res[k][0][i].wkt == res[k][2][i].wkt;
      all_agree &= same;
      h += "<td class=\"mono\">";
      if (same) {
        h += html_escape(res[k][0][i].wkt);
      } else {
        for (std::size_t a = 0; a < 3; ++a)
          h += "<div class=\"examples\">" + std::string(to_string(kAlgorithms[a])) + ": " +
               html_escape(res[k][a][i].wkt) + "</div>";
      }
      h += "</td>";
    }
    h += "</tr>\n";
  }
  h += "</table>\n";
  h += std::string("<p class=\"note\">") +
       (all_agree ? "The three algorithms return identical results in each kernel."
                  : "<b>The algorithms disagree</b> where shown in red.") +
       " Exact output writes non-integers as <code>p/q</code>; fixed output is the exact value "
       "of the grid point (a multiple of 2<sup>&minus;" +
       std::to_string(F) +
       "</sup>), so 7/3 becomes 597/256; float output is the shortest decimal that reads back "
       "as the same double.</p>\n";
}

// ---------------------------------------------------------------- 1.2
struct Crossing {
  Rational t;
  std::string side;  // "x = xmin", ...
  bool entering;
};

// The four parameters where the segment's line crosses the extended sides
// (segment neither horizontal nor vertical), labelled a1..a4 as in the seed:
// a1 < a2 the entering ones, a3 < a4 the leaving ones.
std::array<Crossing, 4> crossings(const Segment2<Rational>& s, const Box2<Rational>& w) {
  const Rational dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  std::vector<Crossing> in, out;
  auto add = [&](const Rational& t, const char* side, bool entering) {
    (entering ? in : out).push_back({t, side, entering});
  };
  add((w.xmin - s.a.x) / dx, "x = xmin", dx > 0);
  add((w.xmax - s.a.x) / dx, "x = xmax", dx < 0);
  add((w.ymin - s.a.y) / dy, "y = ymin", dy > 0);
  add((w.ymax - s.a.y) / dy, "y = ymax", dy < 0);
  auto by_t = [](const Crossing& a, const Crossing& b) { return a.t < b.t; };
  std::sort(in.begin(), in.end(), by_t);
  std::sort(out.begin(), out.end(), by_t);
  return {in[0], in[1], out[0], out[1]};
}

void liang_barsky_section(Report& r, const DemoOptions& opt, const std::string& num) {
  const int F = opt.frac_bits;
  const Box2<Rational> w{q(0), q(0), q(6), q(3)};
  struct Fig {
    const char* tag;
    Segment2<Rational> s;
  };
  const Fig figs[2] = {{"(a)", {{q(-3), q(-2)}, {q(9), q(5)}}},
                       {"(b)", {{q(-5), q(-1)}, {q(7), q(11)}}}};
  std::string& h = r.html();
  h += "<h3 id=\"liang-barsky\">" + num +
       " Liang&ndash;Barsky: ordering the four intersections</h3>\n";
  h += "<p>Written parametrically, <i>p</i>(&alpha;) = (1 &minus; &alpha;) <i>p</i><sub>1</sub> + "
       "&alpha; <i>p</i><sub>2</sub>, the segment's line meets the four extended sides at "
       "&alpha;<sub>1</sub> &lt; &alpha;<sub>2</sub> (entering the slabs) and &alpha;<sub>3</sub> "
       "&lt; &alpha;<sub>4</sub> (leaving them). If the line enters both slabs before it leaves "
       "either (&alpha;<sub>2</sub> &lt; &alpha;<sub>3</sub>) the segment is clipped to "
       "[&alpha;<sub>2</sub>, &alpha;<sub>3</sub>]; if it leaves one slab before entering the "
       "other (&alpha;<sub>3</sub> &lt; &alpha;<sub>2</sub>) it misses the window. clipkit "
       "compares the parameters without dividing: the sign of "
       "&alpha;<sub><i>x</i></sub> &minus; &alpha;<sub><i>y</i></sub> is the sign of a 2&times;2 "
       "determinant of coordinate differences, decided exactly in every kernel.</p>\n";
  h += "<div class=\"grid grid2\">";
  std::vector<std::array<std::string, 3>> table;  // per figure, per kernel
  for (const Fig& f : figs) {
    const auto c = crossings(f.s, w);
    Svg svg(-6, -3, 10, 12, 520);
    for (double x : {0.0, 6.0}) svg.line({x, -3}, {x, 12}, "ext");
    for (double y : {0.0, 3.0}) svg.line({-6, y}, {10, y}, "ext");
    svg.rect(0, 0, 6, 3, "win");
    const Clipped exact = clip_rect<ExactKernel>(f.s, w, LineAlgorithm::liang_barsky, F);
    std::vector<Named> seg = {{"p1", "p2", f.s}};
    draw_segments(svg, seg, {exact});
    for (int i = 0; i < 4; ++i) {
      const Rational& t = c[static_cast<std::size_t>(i)].t;
      const RP p{f.s.a.x + t * (f.s.b.x - f.s.a.x), f.s.a.y + t * (f.s.b.y - f.s.a.y)};
      svg.dot(to_pt(p), 4, "par");
      // Alternate sides of the line so that close parameters stay readable.
      if (i % 2 == 0)
        svg.text(to_pt(p), "\xce\xb1" + std::to_string(i + 1), "plab", -8, -5, "end");
      else
        svg.text(to_pt(p), "\xce\xb1" + std::to_string(i + 1), "plab", 8, 13);
    }
    // The ordering, as in the seed: 1 > ... > 0, largest first.
    std::array<int, 4> order = {0, 1, 2, 3};
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return c[static_cast<std::size_t>(a)].t > c[static_cast<std::size_t>(b)].t;
    });
    std::string chain = "1 &gt; ";
    for (int i : order) chain += "&alpha;<sub>" + std::to_string(i + 1) + "</sub> &gt; ";
    chain += "0";
    std::string values;
    for (int i = 0; i < 4; ++i) {
      const auto& x = c[static_cast<std::size_t>(i)];
      values += std::string(i ? ", " : "") + "&alpha;<sub>" + std::to_string(i + 1) +
                "</sub> = " + to_string(x.t) + " (" + x.side + ")";
    }
    const bool accepted = c[1].t <= c[2].t;
    const bool library_agrees = (exact.status != ClipStatus::rejected) == accepted;
    std::string cap = std::string(f.tag) + " " + chain + ": " +
                      (accepted ? "the segment is clipped to [&alpha;<sub>2</sub>, "
                                  "&alpha;<sub>3</sub>]"
                                : "the line leaves the horizontal slab before it enters the "
                                  "vertical one, so the segment is rejected") +
                      ". " + values + "." +
                      (library_agrees ? "" : " <b class=\"examples\">liang_barsky disagrees!</b>");
    h += figure(svg.str(std::string("Liang-Barsky ordering ") + f.tag), cap);
    std::array<std::string, 3> row;
    for (std::size_t k = 0; k < 3; ++k)
      with_kernel(kKernels[k], [&]<Kernel K>() {
        row[k] = clip_rect<K>(f.s, w, LineAlgorithm::liang_barsky, F).wkt;
      });
    table.push_back(row);
  }
  h += "</div>\n<table>\n<tr><th>kernel</th><th>(a) " + html_escape(wkt_in(figs[0].s)) +
       "</th><th>(b) " + html_escape(wkt_in(figs[1].s)) + "</th></tr>\n";
  for (std::size_t k = 0; k < 3; ++k)
    h += "<tr><td>" + html_escape(kernel_label(kKernels[k], F)) + "</td><td class=\"mono\">" +
         html_escape(table[0][k]) + "</td><td class=\"mono\">" + html_escape(table[1][k]) +
         "</td></tr>\n";
  h += "</table>\n";
}

// ---------------------------------------------------------------- 1.3
void convex_section(Report& r, const DemoOptions& opt, const std::string& num) {
  const int F = opt.frac_bits;
  const std::vector<RP> ring = {
      {q(1), q(0)}, {q(5), q(0)}, {q(7), q(3)}, {q(4), q(6)}, {q(0), q(4)}};
  const std::vector<Named> segs = {
      {"K", "L", {{q(-1), q(1)}, {q(8), q(5)}}},  // crosses two edges
      {"M", "N", {{q(2), q(2)}, {q(4), q(4)}}},   // inside
      {"O", "P", {{q(6), q(5)}, {q(8), q(1)}}},   // touches one vertex
      {"Q", "R", {{q(3), q(-3)}, {q(9), q(6)}}},  // along an edge
      {"S", "T", {{q(-1), q(6)}, {q(1), q(7)}}},  // outside
      {"U", "V", {{q(3), q(3)}, {q(1), q(8)}}},   // leaves through a slanted edge
  };
  std::string& h = r.html();
  h += "<h3 id=\"convex-window\">" + num + " A convex window: Cyrus&ndash;Beck</h3>\n";
  h += "<p>A convex polygon window generalises the rectangle: the clipped segment is "
       "[max(0, <i>t</i><sub>enter</sub>), min(1, <i>t</i><sub>leave</sub>)]. clipkit finds "
       "the entry and exit edges from the sides of the segment's line that the window's "
       "vertices lie on (one orientation test each), so every decision stays a degree-2 sign; "
       "the intersection point is constructed once, at the end. The cases: KL crosses two "
       "edges, MN is inside, OP only touches the vertex (7, 3) and is clipped to that single "
       "point, QR runs along an edge, ST misses the window and UV leaves through a slanted "
       "edge at a non-grid point.</p>\n";
  std::array<std::vector<Clipped>, 3> res;
  for (std::size_t k = 0; k < 3; ++k)
    with_kernel(kKernels[k], [&]<Kernel K>() {
      for (const auto& n : segs) res[k].push_back(clip_convex<K>(n.s, ring, F));
    });
  Svg svg(-2, -4, 10, 8.5, 560);
  std::vector<Svg::Pt> poly;
  for (const auto& p : ring) poly.push_back(to_pt(p));
  svg.polygon(poly, "win");
  draw_segments(svg, segs, res[2]);
  h += "<div class=\"grid grid2\">";
  h += figure(svg.str("Cyrus-Beck against a convex pentagon"),
              "Cyrus&ndash;Beck against the pentagon (1,0) (5,0) (7,3) (4,6) (0,4), exact kernel "
              "(the float and fixed results coincide at this scale; see the table).");
  h += "<div><table>\n<tr><th>segment</th><th>kernel</th><th>result</th></tr>\n";
  for (std::size_t i = 0; i < segs.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      h += "<tr>";
      if (k == 0)
        h += "<td rowspan=\"3\">" + segs[i].a + segs[i].b + "<br><span class=\"mono\">" +
             html_escape(wkt_in(segs[i].s)) + "</span></td>";
      h += "<td>" + html_escape(kernel_label(kKernels[k], F)) + "</td><td class=\"mono\">" +
           html_escape(res[k][i].wkt) + "</td></tr>\n";
    }
  h += "</table></div></div>\n";
}

// ---------------------------------------------------------------- 1.4
void agreement_section(Report& r, const DemoOptions& opt, const std::string& num) {
  std::vector<AgreementRow> rows = line_agreement(opt);
  std::string& h = r.html();
  h += "<h3 id=\"line-agreement\">" + num + " Agreement with the exact oracle</h3>\n";
  h += "<p>" + std::to_string(opt.cases) + " random cases per family (seed " +
       std::to_string(opt.seed) +
       "), biased towards degeneracies: coordinates on a small integer grid, endpoints on "
       "window edges, corners, vertices and clip planes, axis-parallel, zero-length, "
       "along-an-edge and through-a-corner segments, and now and then decimals, p/q "
       "rationals, one far endpoint, or the whole case scaled by 2<sup>&plusmn;150</sup> or "
       "10<sup>&plusmn;30</sup>. Each case is converted to the kernel first and the oracle "
       "(CGAL, exact rationals, a different algorithm) is run on the converted input, so "
       "every difference is the kernel's own. The status is derived from the oracle (empty: "
       "rejected; <i>t</i><sub>0</sub> = 0 and <i>t</i><sub>1</sub> = 1: accepted; otherwise "
       "clipped) and must match in every kernel. Endpoints: <b>exact</b> must equal the "
       "oracle (and so must <i>t</i><sub>0</sub>, <i>t</i><sub>1</sub>); <b>fixed</b> must equal "
       "the oracle's point rounded to the nearest grid unit, ties to even; <b>float</b> must "
       "be within 4 ulp of <i>M</i>, the largest |coordinate| of the input segment and window. "
       "Skipped: cases that leave the kernel's domain after conversion: beyond the fixed "
       "range, a window that collapses on the fixed grid, or a convex window that is no "
       "longer convex once its vertices are rounded (ConvexWindow::make rejects it).</p>\n";
  append_agreement_table(r, rows);
  long bad = 0, checked = 0;
  for (const auto& row : rows) {
    bad += row.mismatches();
    checked += row.checked;
  }
  h += "<p class=\"note\">" + std::to_string(checked) + " comparisons, " + std::to_string(bad) +
       (bad == 0 ? " disagreements."
                 : " disagreements (the first of each row are listed with "
                   "a command that reproduces them).") +
       "</p>\n";
  for (auto& row : rows) r.add_agreement(std::move(row));
}

}  // namespace

void chapter_line_clipping(Report& r, const DemoOptions& opt) {
  r.begin_chapter("line-clipping", "Line clipping");
  const std::string n = std::to_string(r.chapter_number());
  r.html() +=
      "<p>Clipping is the pipeline stage between projection and rasterization: it decides "
      "which primitives, or which parts of them, can appear in the window and passes only "
      "those on. Primitives entirely inside are <b>accepted</b>, those entirely outside are "
      "<b>rejected</b> (culled), and the rest are <b>clipped</b>, shortened to the part inside. "
      "The decisions are topology and are made exactly in every kernel; only the coordinates "
      "of new endpoints are rounded, and only as the kernel says. Line segments come first; "
      "the same ideas clip polygons and, in homogeneous coordinates, whole view volumes.</p>\n";
  cohen_sutherland_section(r, opt, n + ".1");
  liang_barsky_section(r, opt, n + ".2");
  convex_section(r, opt, n + ".3");
  agreement_section(r, opt, n + ".4");
  r.end_chapter();
}

}  // namespace clipkit::cli
