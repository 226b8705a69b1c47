// clipkit clip.
#include <algorithm>
#include <cctype>
#include <optional>

#include "cli.hpp"
#include "clipkit/clip/line_clip.hpp"
#include "clipkit/clip/polygon_clip.hpp"
#include "clipkit/core/parallel.hpp"
#include "commands.hpp"

namespace clipkit::cli {
namespace {

constexpr const char* kClipHelp = R"(usage: clipkit clip --window WINDOW [options] [FILE|-]

Clips line segments and polygons against a window. Reads one WKT geometry
per input line (from FILE, or stdin if FILE is '-' or absent) and writes one
line per geometry:
  LINESTRING with exactly two points: the clipped LINESTRING (same direction
    as the input; a single point is written as a LINESTRING with two equal
    points), or 'LINESTRING EMPTY' if no point of it is in the closed window.
  POLYGON or MULTIPOLYGON: a MULTIPOLYGON of the pieces of polygon ∩ window
    (Sutherland-Hodgman with exact decisions; concave results are split into
    their true pieces, holes kept; outer rings counter-clockwise, holes
    clockwise, canonical order), or 'MULTIPOLYGON EMPTY'. Always valid: a
    polygon whose rings cross, touch, overlap or nest wrongly inside the
    window (a bow-tie) is clipped as the Boolean intersection of its even-odd
    region with the window instead (see 'clipkit boolean'; fixed and float
    then snap round). Members of a MULTIPOLYGON are clipped one by one;
    members that overlap or touch inside the window are merged into their
    union (the Boolean union of their pieces), so the output is valid
    for any input. With --raw: per input polygon the
    pipeline's single polygon, which may run along the window edge with
    overlapping "bridge" edges (rings of fewer than 3 vertices are omitted).
Empty lines and lines whose first non-blank character is '#' are skipped
(they produce no output line).

options:
  --window xmin,ymin,xmax,ymax   axis-aligned window (xmin < xmax, ymin < ymax)
  --window 'POLYGON((...))'      convex window (either orientation; implies
                                 --algorithm cyrus-beck)
  --algorithm A    cohen-sutherland | liang-barsky (default) | cyrus-beck
                   (for LINESTRING lines; polygons use Sutherland-Hodgman)
  --raw            polygons: the pipeline's output, not split into pieces
  --kernel K       float (default) | fixed | exact
  --frac-bits F    fractional bits of the fixed kernel, 0..24 (default 8)
  --jobs N         clip the lines on N threads (default, and 0: every
                   hardware thread); the output is the same for any N
  --decimal        write fixed and exact coordinates as decimals instead of
                   exact p/q tokens (exact for terminating decimals; others
                   are written as the shortest decimal of the nearest double)
  -h, --help       this text

Numbers are read as exact decimals or p/q rationals and converted per kernel:
float: nearest double; fixed: nearest multiple of 2^-F (ties to even);
exact: unchanged. Output: float coordinates as the shortest round-trip
decimal; fixed and exact as integers or p/q (or decimals with --decimal).

examples:
  echo 'LINESTRING(-1 1/3, 2 1/3)' | clipkit clip --window 0,0,1,1 --kernel exact
  LINESTRING(0 1/3, 1 1/3)
  echo 'POLYGON((-1 -1, 3 -1, 1 3, -1 -1))' | clipkit clip --window 0,0,2,2 --kernel exact
  MULTIPOLYGON(((0 0, 2 0, 2 1, 3/2 2, 1/2 2, 0 1, 0 0)))
  echo 'POLYGON((-1 -1, 1 1, 1 -1, -1 1, -1 -1))' | clipkit clip --window -1,-1,1,0 --kernel exact
  MULTIPOLYGON(((-1 -1, 0 0, -1 0, -1 -1)), ((0 0, 1 -1, 1 0, 0 0)))

exit status: 0 ok, 2 bad input or usage (nothing is written to stdout).
)";

// The --window argument: a box, or the vertices of a convex polygon.
struct WindowSpec {
  std::optional<Box2<Rational>> box;
  std::vector<Point2<Rational>> ring;  // closed ring as written
};

WindowSpec parse_window(const std::string& text) {
  WindowSpec w;
  // A WKT window starts with a geometry keyword; anything else (including a
  // word such as 'nan' or 'inf') is read as the four numbers of a box.
  const auto first = std::min(text.find_first_not_of(" \t"), text.size());
  std::size_t word_end = first;
  while (word_end < text.size() && std::isalpha(static_cast<unsigned char>(text[word_end])) != 0)
    ++word_end;
  std::string word = text.substr(first, word_end - first);
  for (char& c : word) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (word == "POLYGON" || word == "POINT" || word == "LINESTRING" || word == "MULTIPOLYGON") {
    const io::Geometry g = io::parse_wkt(text, "--window");
    if (g.type != io::GeometryType::polygon)
      throw CliError{"--window", "expected xmin,ymin,xmax,ymax or a POLYGON, got a " +
                                     std::string(io::to_string(g.type))};
    if (g.empty()) throw CliError{"--window", "POLYGON EMPTY is not a window"};
    if (g.polygons.front().rings.size() != 1)
      throw CliError{"--window", "a window polygon must not have holes"};
    w.ring = g.polygons.front().rings.front();
    return w;
  }
  std::vector<Rational> v;
  std::string_view rest = text;
  for (int i = 0;; ++i) {
    const auto comma = rest.find(',');
    std::string_view tok = rest.substr(0, comma);
    while (!tok.empty() && (tok.front() == ' ' || tok.front() == '\t')) tok.remove_prefix(1);
    while (!tok.empty() && (tok.back() == ' ' || tok.back() == '\t')) tok.remove_suffix(1);
    static constexpr const char* kNames[] = {"xmin", "ymin", "xmax", "ymax"};
    if (i < 4) {
      v.push_back(parse_rational(tok, std::string("--window: ") + kNames[i]));
    } else {
      v.emplace_back();
    }
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (v.size() != 4)
    throw CliError{"--window", "expected xmin,ymin,xmax,ymax (4 numbers) or a WKT POLYGON, got " +
                                   std::to_string(v.size()) + " numbers"};
  w.box = Box2<Rational>{v[0], v[1], v[2], v[3]};
  return w;
}

template <Kernel K>
std::string format_multipolygon(const K& k, const MultiPolygon<typename K::FT>& mp,
                                const Settings& st) {
  std::string out;
  for (const auto& p : mp) {
    std::string poly;
    for (std::size_t r = 0; r < p.num_rings(); ++r) {
      const auto& ring = p.ring(r);
      if (ring.size() < 3) {
        if (r == 0) break;  // a degenerate raw outer ring: the polygon is omitted
        continue;
      }
      poly += poly.empty() ? "(" : ", (";
      for (std::size_t i = 0; i <= ring.size(); ++i) {
        const auto& q = ring[i % ring.size()];
        if (i > 0) poly += ", ";
        poly += io::format(k, q.x, st.style) + " " + io::format(k, q.y, st.style);
      }
      poly += ")";
    }
    if (poly.empty()) continue;
    out += out.empty() ? "(" : ", (";
    out += poly + ")";
  }
  return out.empty() ? "MULTIPOLYGON EMPTY\n" : "MULTIPOLYGON(" + out + ")\n";
}

// One POLYGON or MULTIPOLYGON input line (exact or the float kernel's fast
// reading), clipped: the output line.
template <Kernel K, class T>
std::string clip_polygon_line(const K& k, const io::BasicGeometry<T>& g,
                              const std::optional<Box2<typename K::FT>>& box,
                              const std::optional<ConvexWindow<K>>& convex, bool raw,
                              const Settings& st) {
  using FT = typename K::FT;
  MultiPolygon<FT> in;
  for (std::size_t m = 0; m < g.polygons.size(); ++m) {
    Ring<FT> outer;
    std::vector<Ring<FT>> holes;
    const auto& rings = g.polygons[m].rings;
    for (std::size_t r = 0; r < rings.size(); ++r) {
      Ring<FT> ring;
      ring.reserve(rings[r].size() - 1);
      for (std::size_t i = 0; i + 1 < rings[r].size(); ++i)  // drop the closing point
        ring.push_back(kernel_point(k, rings[r][i], [&] {
          return (g.polygons.size() > 1 ? "polygon " + std::to_string(m + 1) + " " : "") + "ring " +
                 std::to_string(r + 1) + " point " + std::to_string(i + 1);
        }));
      if (r == 0) {
        outer = std::move(ring);
      } else {
        holes.push_back(std::move(ring));
      }
    }
    in.emplace_back(std::move(outer), std::move(holes));
  }
  PolygonClipOptions opt;
  opt.mode = raw ? PolygonClipMode::raw : PolygonClipMode::split;
  const MultiPolygon<FT> r = box ? clip<FT, K>(in, *box, opt) : clip<FT, K>(in, *convex, opt);
  return format_multipolygon(k, r, st);
}

template <Kernel K>
void clip_lines(const K& k, const std::vector<std::string_view>& lines, const WindowSpec& spec,
                LineAlgorithm alg, bool raw, const Settings& st, unsigned jobs, std::string& out) {
  using FT = typename K::FT;
  std::optional<Box2<FT>> box;
  std::optional<ConvexWindow<K>> convex;
  if (spec.box) {
    const Box2<Rational>& b = *spec.box;
    box = Box2<FT>{k.read(b.xmin, "--window: xmin"), k.read(b.ymin, "--window: ymin"),
                   k.read(b.xmax, "--window: xmax"), k.read(b.ymax, "--window: ymax")};
    if constexpr (K::kGridded) {
      const bool valid = b.xmin < b.xmax && b.ymin < b.ymax;
      if (valid && (box->xmin >= box->xmax || box->ymin >= box->ymax))
        throw InvalidInput("--window: the window collapses on the fixed grid of 2^-" +
                           std::to_string(k.grid_bits()) +
                           " (min and max round to the same grid value " +
                           "or cross); use a larger --frac-bits");
    }
    validate_window<K>(*box, "--window");
  } else {
    std::vector<typename K::Point> ring;
    for (std::size_t i = 0; i < spec.ring.size(); ++i) {
      const std::string at = "--window: vertex " + std::to_string(i + 1);
      ring.push_back(io::to_kernel(k, spec.ring[i], at));
    }
    convex = ConvexWindow<K>::make(std::move(ring), "--window");
  }
  // Each line read, clipped and written on its own, on `jobs` threads; the
  // output and the error (the first bad line's) are those of the lines in order.
  std::vector<std::string> res(lines.size());
  parallel_for(lines.size(), jobs, [&](std::size_t i) {
    if (skip_line(lines[i])) return;
    const std::string where = input_line_where(i + 1);
    std::string& line_out = res[i];
    auto clip_line = [&](const auto& g) {
      if (g.type == io::GeometryType::polygon || g.type == io::GeometryType::multipolygon) {
        line_out = clip_polygon_line(k, g, box, convex, raw, st);
        return;
      }
      if (g.type != io::GeometryType::linestring || g.points.size() != 2)
        throw InvalidInput(
            "expected a LINESTRING with exactly 2 points, a POLYGON or a MULTIPOLYGON, got " +
            (g.empty() ? std::string(io::to_string(g.type)) + " EMPTY"
                       : (g.type == io::GeometryType::linestring
                              ? "a LINESTRING with " + std::to_string(g.points.size()) + " points"
                              : "a " + std::string(io::to_string(g.type)))));
      Segment2<FT> s;
      s.a = kernel_point(k, g.points[0], [] { return "point 1"; });
      s.b = kernel_point(k, g.points[1], [] { return "point 2"; });
      const LineClipResult<K> r = box ? clip<FT, K>(s, *box, alg) : clip<FT, K>(s, *convex);
      if (r.status == ClipStatus::rejected) {
        line_out = "LINESTRING EMPTY\n";
        return;
      }
      line_out = "LINESTRING(";
      line_out += io::format(k, r.segment.a.x, st.style) + " " +
                  io::format(k, r.segment.a.y, st.style) + ", ";
      line_out += io::format(k, r.segment.b.x, st.style) + " " +
                  io::format(k, r.segment.b.y, st.style) + ")\n";
    };
    try {
      // The float kernel reads doubles directly where that is exact
      // (io::parse_wkt_float); everything else, and every error, the exact way.
      if (st.kernel == KernelId::float_kernel)
        if (const auto g = io::parse_wkt_float(lines[i])) {
          clip_line(*g);
          return;
        }
      clip_line(io::parse_wkt(lines[i]));
    } catch (const InvalidInput& e) {
      throw CliError{where, e.what()};
    }
  });
  for (const auto& r : res) out += r;
}

}  // namespace

int run_clip(const std::vector<std::string>& args, std::string& out) {
  const ParsedArgs a = parse_args("clip", args,
                                  {{"window", true},
                                   {"algorithm", true},
                                   {"kernel", true},
                                   {"frac-bits", true},
                                   {"raw", false},
                                   {"decimal", false},
                                   {"jobs", true}});
  if (a.help) {
    out = kClipHelp;
    return 0;
  }
  const Settings st = common_settings(a);
  if (!a.has("window")) throw CliError{"clip", "--window is required (see 'clipkit clip --help')"};
  WindowSpec window;
  try {
    window = parse_window(a.get("window", ""));
  } catch (const InvalidInput& e) {
    throw error_at("--window", e);
  }
  LineAlgorithm alg = window.box ? LineAlgorithm::liang_barsky : LineAlgorithm::cyrus_beck;
  if (a.has("algorithm")) {
    try {
      alg = parse_line_algorithm(a.get("algorithm", ""));
    } catch (const InvalidInput& e) {
      throw error_at("--algorithm", e);
    }
    if (!window.box && alg != LineAlgorithm::cyrus_beck)
      throw CliError{"--algorithm", "a POLYGON window is clipped by cyrus-beck only (got " +
                                        std::string(to_string(alg)) + ")"};
  }
  const unsigned jobs = parse_jobs(a);
  const std::string text = read_input(input_path("clip", a));
  const auto lines = split_lines(text);
  with_kernel(st, [&]<Kernel K>(const K& k) {
    try {
      clip_lines(k, lines, window, alg, a.flag("raw"), st, jobs, out);
    } catch (const InvalidInput& e) {
      throw error_at("--window", e);  // window conversion and validation
    }
  });
  return 0;
}

}  // namespace clipkit::cli
