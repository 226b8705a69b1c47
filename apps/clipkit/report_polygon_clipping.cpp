// Chapter 2 of the demo report: polygon clipping (Angel, sec. 7.5 and 7.6):
// the concave polygon raw and split, the pipeline stage by stage, bounding
// boxes, a convex window, and agreement with the exact oracle.
#include <array>

#include "cli.hpp"
#include "clipkit/clip/polygon_clip.hpp"
#include "clipkit/testing/seed_cases.hpp"
#include "polygon_agreement.hpp"
#include "report.hpp"

namespace clipkit::cli {
namespace {

using RP = Point2<Rational>;
using RRing = Ring<Rational>;

constexpr KernelId kKernels[] = {KernelId::float_kernel, KernelId::fixed_kernel,
                                 KernelId::exact_kernel};

RRing rring(std::initializer_list<std::pair<long, long>> pts) {
  RRing r;
  for (auto [x, y] : pts) r.push_back({Rational(x), Rational(y)});
  return r;
}

template <Kernel K, class G>
auto to_kernel(const G& g, int F) {
  return io::to_kernel(K::with_grid(F), g);  // (io/convert.hpp)
}

template <Kernel K>
std::vector<Svg::Pt> pts(const Ring<typename K::FT>& r, int F) {
  std::vector<Svg::Pt> out;
  for (const auto& p : r) out.push_back({K::with_grid(F).approx(p.x), K::with_grid(F).approx(p.y)});
  return out;
}

template <Kernel K>
std::string wkt(const MultiPolygon<typename K::FT>& mp, int F) {
  std::string s;
  for (const auto& p : mp) {
    s += s.empty() ? "(" : ", (";
    for (std::size_t r = 0; r < p.num_rings(); ++r) {
      const auto& ring = p.ring(r);
      s += r ? ", (" : "(";
      for (std::size_t i = 0; i <= ring.size() && !ring.empty(); ++i) {
        const auto& q = ring[i % ring.size()];
        s += (i ? ", " : "") + io::format(K::with_grid(F), q.x, io::NumberStyle::exact) + " " +
             io::format(K::with_grid(F), q.y, io::NumberStyle::exact);
      }
      s += ")";
    }
    s += ")";
  }
  return s.empty() ? "MULTIPOLYGON EMPTY" : "MULTIPOLYGON(" + s + ")";
}

template <Kernel K>
void draw_pieces(Svg& svg, const MultiPolygon<typename K::FT>& mp, int F) {
  for (std::size_t i = 0; i < mp.size(); ++i) {
    svg.polygon(pts<K>(mp[i].outer(), F), "piece" + std::to_string(i % 3));
    for (const auto& h : mp[i].holes()) svg.polygon(pts<K>(h, F), "hole");
  }
}

void draw_input(Svg& svg, const Polygon<Rational>& p) {
  svg.polygon(pts<ExactKernel>(p.outer(), 0), "pin");
  for (const auto& h : p.holes()) svg.polygon(pts<ExactKernel>(h, 0), "pin");
}

// The seed's Figure 7.10: a comb whose back lies above the window.
Polygon<Rational> seed_comb() {
  return Polygon<Rational>(clipkit::testing::seed_concave_comb());
}

// The same idea with slanted teeth: the cut points are thirds, off every grid.
Polygon<Rational> zigzag() {
  return Polygon<Rational>(
      rring({{1, 13}, {2, 4}, {3, 13}, {4, 4}, {5, 13}, {6, 4}, {7, 13}, {7, 15}, {1, 15}}));
}

const Box2<Rational> kWindow{Rational(0), Rational(0), Rational(10), Rational(10)};

// ---------------------------------------------------------------- 2.1
void concave_section(Report& r, const DemoOptions& opt, const std::string& num) {
  const int F = opt.frac_bits;
  std::string& h = r.html();
  h += "<h3 id=\"concave\">" + num + " A concave polygon: one raw polygon or three pieces</h3>\n";
  h += "<p>Sutherland&ndash;Hodgman clips a polygon against one window edge at a time; "
       "run on the seed's concave polygon (Figure 7.10) it returns a single polygon whose "
       "boundary runs back and forth along the top edge of the window: the overlapping "
       "&ldquo;bridge&rdquo; edges of Figure 7.11 (<code>--raw</code>, left). Its signed "
       "area is still right, because the bridges cancel, but a rasterizer or a tessellator "
       "downstream would see one self-touching polygon. The default split mode resolves the "
       "window boundary exactly &mdash; coverage along each window edge is summed, pieces are "
       "traced keeping the region on their left &mdash; and returns the three true pieces "
       "(right). All three kernels return the same pieces: every decision is exact.</p>\n";
  h += "<div class=\"grid grid2\">";
  for (int mode = 0; mode < 2; ++mode) {
    const bool raw = mode == 0;
    Svg svg(-1, -1, 12, 16, 360);
    svg.rect(0, 0, 10, 10, "win");
    draw_input(svg, seed_comb());
    const auto res = clip_polygon<ExactKernel>(
        seed_comb(), kWindow, {.mode = raw ? PolygonClipMode::raw : PolygonClipMode::split});
    if (raw) {
      for (const auto& p : res) svg.polygon(pts<ExactKernel>(p.outer(), 0), "raw");
      for (const auto& p : res)
        for (const auto& v : p.outer())
          svg.dot({round_to_double(v.x), round_to_double(v.y)}, 2.5, "cut");
    } else {
      draw_pieces<ExactKernel>(svg, res, 0);
    }
    h += figure(svg.str(raw ? "raw pipeline output" : "split pieces"),
                std::string(raw ? "raw: " : "split: ") + "<span class=\"mono\">" +
                    html_escape(wkt<ExactKernel>(res, 0)) + "</span>");
  }
  h += "</div>\n";
  h += "<p>With slanted teeth the cut points fall between grid points (thirds), so the kernels "
       "differ only in how they round each vertex &mdash; once, from the input data: float to "
       "the nearest double (within 4 ulp), fixed to the nearest multiple of 2<sup>&minus;" +
       std::to_string(F) +
       "</sup>, exact not at all.</p>\n<table>\n<tr><th>kernel</th><th>split "
       "result</th><th>raw result</th></tr>\n";
  for (const KernelId k : kKernels)
    with_kernel(k, [&]<Kernel K>() {
      const auto p = to_kernel<K>(zigzag(), F);
      const auto w = to_kernel<K>(kWindow, F);
      const auto split = clip_polygon<K>(p, w);
      const auto raw = clip_polygon<K>(p, w, {.mode = PolygonClipMode::raw});
      h += "<tr><td>" + html_escape(kernel_label(k, F)) + "</td><td class=\"mono\">" +
           html_escape(wkt<K>(split, F)) + "</td><td class=\"mono\">" +
           html_escape(wkt<K>(raw, F)) + "</td></tr>\n";
    });
  h += "</table>\n";
}

// ---------------------------------------------------------------- 2.2
void pipeline_section(Report& r, const DemoOptions&, const std::string& num) {
  std::string& h = r.html();
  h += "<h3 id=\"pipeline\">" + num + " The pipeline, stage by stage</h3>\n";
  h += "<p>The black-box view of the seed (Figure 7.14): four single-edge clippers in a row, "
       "each taking a polygon and passing a polygon on. Each stage keeps the vertices on the "
       "inside (or on) its line and inserts a vertex where an edge crosses it: the "
       "intersection (<i>x</i><sub>3</sub>, <i>y</i><sub>3</sub>) of Figure 7.15, for a "
       "vertical clip line <i>x</i> = <i>x</i><sub>max</sub> given by "
       "<i>y</i><sub>3</sub> = <i>y</i><sub>1</sub> + (<i>x</i><sub>max</sub> &minus; "
       "<i>x</i><sub>1</sub>)(<i>y</i><sub>2</sub> &minus; <i>y</i><sub>1</sub>) / "
       "(<i>x</i><sub>2</sub> &minus; <i>x</i><sub>1</sub>). clipkit computes it once from "
       "the input edge (never from an already clipped, rounded one) and decides every later "
       "in/out test on that vertex exactly from the input data.</p>\n";
  static constexpr const char* kStage[] = {"input", "x &ge; x<sub>min</sub>",
                                           "x &le; x<sub>max</sub>", "y &ge; y<sub>min</sub>",
                                           "y &le; y<sub>max</sub>"};
  // A polygon that every stage changes: a rotated square poking out of all sides.
  const Polygon<Rational> p(rring({{5, -3}, {13, 5}, {5, 13}, {-3, 5}}));
  const auto stages = sutherland_hodgman_stages<ExactKernel>(p.outer(), kWindow);
  h += "<div class=\"grid grid3l\" style=\"grid-template-columns: repeat(5, 1fr)\">";
  for (std::size_t k = 0; k < stages.size(); ++k) {
    Svg svg(-4, -4, 14, 14, 180);
    svg.rect(0, 0, 10, 10, "win");
    draw_input(svg, p);
    if (!stages[k].empty()) svg.polygon(pts<ExactKernel>(stages[k], 0), "piece0");
    h += figure(svg.str(std::string("stage ") + std::to_string(k)),
                std::to_string(k) + ". " + kStage[k] + ": " + std::to_string(stages[k].size()) +
                    " vertices");
  }
  h += "</div>\n";
}

// ---------------------------------------------------------------- 2.3
void extent_section(Report& r, const DemoOptions& opt, const std::string& num) {
  const int F = opt.frac_bits;
  std::string& h = r.html();
  h += "<h3 id=\"extents\">" + num + " Bounding boxes: trivial accept and reject</h3>\n";
  h += "<p>The seed's Figure 7.19: the extent (axis-aligned bounding box) of each polygon is "
       "computed once, when the polygon is built, and cached in it. A polygon whose extent is "
       "above the window is rejected and one whose extent is inside is accepted without "
       "looking at a single edge; only the straddling one is clipped in detail. The table "
       "shows the path each kernel took.</p>\n";
  struct Case {
    const char* name;
    Polygon<Rational> p;
  };
  const std::array<Case, 3> cases = {
      Case{"above", Polygon<Rational>(rring({{2, 12}, {6, 11}, {4, 15}}))},
      Case{"inside", Polygon<Rational>(rring({{6, 3}, {2, 2}, {4, 8}}))},
      Case{"straddling", Polygon<Rational>(rring({{7, 6}, {13, 4}, {11, 9}}))}};
  Svg svg(-1, -1, 14, 16, 420);
  svg.rect(0, 0, 10, 10, "win");
  for (const auto& c : cases) {
    const auto& e = c.p.extent();
    svg.rect(round_to_double(e.xmin), round_to_double(e.ymin), round_to_double(e.xmax),
             round_to_double(e.ymax), "ext");
    draw_input(svg, c.p);
    draw_pieces<ExactKernel>(svg, clip_polygon<ExactKernel>(c.p, kWindow), 0);
    svg.text({round_to_double(e.xmin), round_to_double(e.ymax)}, c.name, "lbl", 0, -4);
  }
  h += "<div class=\"grid grid2\">" +
       figure(svg.str("bounding box cases"),
              "Dashed: the extents. Filled: what each clip returns.") +
       "<div><table>\n<tr><th>polygon</th><th>kernel</th><th>path</th><th>result</th></tr>\n";
  for (const auto& c : cases)
    for (const KernelId k : kKernels)
      with_kernel(k, [&]<Kernel K>() {
        PolygonPath path{};
        const auto res =
            clip_polygon<K>(to_kernel<K>(c.p, F), to_kernel<K>(kWindow, F), {.path = &path});
        h += "<tr><td>" + std::string(c.name) + "</td><td>" + html_escape(kernel_label(k, F)) +
             "</td><td class=\"mono\">" + std::string(to_string(path)) +
             "</td><td class=\"mono\">" + html_escape(wkt<K>(res, F)) + "</td></tr>\n";
      });
  h += "</table></div></div>\n";
}

// ---------------------------------------------------------------- 2.4
void convex_section(Report& r, const DemoOptions&, const std::string& num) {
  std::string& h = r.html();
  h += "<h3 id=\"convex-polygon-window\">" + num + " A convex window, a polygon with holes</h3>\n";
  h += "<p>Any strictly convex window works the same way, one stage per window edge. Here a "
       "square with two holes is clipped by a hexagon: one hole is cut open by the window "
       "edge and becomes part of the outer boundary, the other stays a hole of its piece.</p>\n";
  const Polygon<Rational> p(
      rring({{0, 0}, {12, 0}, {12, 10}, {0, 10}}),
      {rring({{2, 2}, {2, 5}, {5, 5}, {5, 2}}), rring({{8, 6}, {8, 9}, {11, 9}, {11, 6}})});
  const auto w = ConvexWindow<ExactKernel>::make(
      rring({{1, -2}, {9, -2}, {13, 4}, {9, 11}, {1, 11}, {-2, 4}}));
  const auto res = clip_polygon<ExactKernel>(p, w);
  Svg svg(-3, -3, 14, 12, 420);
  std::vector<Svg::Pt> wp;
  for (const auto& v : w.vertices()) wp.push_back({round_to_double(v.x), round_to_double(v.y)});
  svg.polygon(wp, "win");
  draw_input(svg, p);
  draw_pieces<ExactKernel>(svg, res, 0);
  h += "<div class=\"grid grid2\">" +
       figure(svg.str("convex window with holes"),
              "<span class=\"mono\">" + html_escape(wkt<ExactKernel>(res, 0)) + "</span>") +
       "</div>\n";
}

// ---------------------------------------------------------------- 2.5
void agreement_section(Report& r, const DemoOptions& opt, const std::string& num) {
  std::vector<AgreementRow> rows = polygon_agreement(opt);
  std::string& h = r.html();
  h += "<h3 id=\"polygon-agreement\">" + num + " Agreement with the exact oracle</h3>\n";
  h += "<p>" + std::to_string(opt.cases) + " random polygons per family (seed " +
       std::to_string(opt.seed) +
       "): star-shaped and comb-shaped polygons on a small grid, with holes, vertices snapped "
       "onto window edges and corners, repeated and collinear vertices, either orientation, "
       "against rectangles and convex windows. The oracle is CGAL's Boolean_set_operations_2 "
       "with exact rationals (clipkit::oracle), run on the converted input. <b>exact</b> "
       "must equal it vertex for vertex; <b>fixed</b> must equal it with every vertex rounded "
       "to the grid; <b>float</b> must have the same pieces with every vertex within "
       "4&nbsp;ulp(M). Raw mode: the signed area with bridges cancelling must equal the "
       "exact area (exact kernel) or be within the rounding bound.</p>\n";
  append_agreement_table(r, rows);
  for (auto& row : rows) r.add_agreement(std::move(row));
}

}  // namespace

void chapter_polygon_clipping(Report& r, const DemoOptions& opt) {
  r.begin_chapter("polygon-clipping", "Polygon clipping");
  r.html() +=
      "<p>Polygons against a rectangle or a convex window (seed sections 7.5&ndash;7.6): "
      "Sutherland&ndash;Hodgman with exact decisions, concave results split into their true "
      "pieces, and bounding boxes for trivial accept and reject. <code>clipkit clip</code> "
      "takes POLYGON and MULTIPOLYGON lines and writes a MULTIPOLYGON per line.</p>\n";
  const std::string n = std::to_string(r.chapter_number());
  concave_section(r, opt, n + ".1");
  pipeline_section(r, opt, n + ".2");
  extent_section(r, opt, n + ".3");
  convex_section(r, opt, n + ".4");
  agreement_section(r, opt, n + ".5");
  r.end_chapter();
}

}  // namespace clipkit::cli
