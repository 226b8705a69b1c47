// clipkit tessellate: triangulates (or splits into convex pieces) the region
// a polygon set covers under a fill rule (tess/triangulate.hpp).
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "cli.hpp"
#include "clipkit/core/error.hpp"
#include "clipkit/core/fill_rule.hpp"
#include "clipkit/tess/triangulate.hpp"
#include "commands.hpp"

namespace clipkit::cli {
namespace {

constexpr const char* kTessellateHelp =
    R"(usage: clipkit tessellate [--fill RULE] [--convex] [--delaunay] [--format wkt|indices]
                          [--kernel K] [--frac-bits F] [--decimal] [--stats] [FILE|-]

Triangulates the region of each input polygon set. Reads one POLYGON or
MULTIPOLYGON per input line (from FILE, or stdin if FILE is '-' or absent);
all rings of a line, as written, form one polygon set: a point is in the
region when the fill rule accepts its winding number (the sum over the
rings, counter-clockwise +1, every ring with its own orientation; even-odd
ignores orientation). Rings may self-intersect, overlap, touch, repeat or
line up vertices; none of that is an error. Writes, per input line:
  --format wkt (default)  one MULTIPOLYGON of the triangles, each
      counter-clockwise, in output order ('MULTIPOLYGON EMPTY' if the region
      is empty); with --convex the convex pieces instead.
  --format indices        a block: 'vertices N', N lines 'x y', then
      'triangles T' and T lines 'i j k' (0-based, counter-clockwise), or with
      --convex 'pieces P' and P lines 'k i0 ... i(k-1)'. The first vertices
      are the input vertices in ring order (closing points not counted,
      repeated points included); Steiner points (edge crossings) follow.
Empty lines and lines whose first non-blank character is '#' are skipped.

Path, chosen per input: simple (no two edges meet except at shared
endpoints), touching (edges meet at vertices or overlap, never cross) or
general (crossings become Steiner points: exact in the exact kernel, snap
rounded to the grid in fixed and float, so the output covers the snapped
rings' region). Every decision is exact in every kernel.

Numbers are read as exact decimals or p/q rationals and converted per kernel:
float: nearest double; fixed: nearest multiple of 2^-F (ties to even);
exact: unchanged. Output as in 'clipkit clip': float shortest round trip,
fixed and exact as integers or p/q (decimals with --decimal).

options:
  --fill RULE      evenodd (default; also even-odd) | nonzero | positive | negative
                   | abs-geq-two (|winding| >= 2, GLU's ABS_GEQ_TWO)
  --convex         convex pieces (Hertel-Mehlhorn: triangles merged while
                   every piece stays convex) instead of triangles
  --delaunay       constrained Delaunay: flip non-input edges until no vertex
                   is strictly inside a neighbouring triangle's circumcircle
  --format F       wkt (default) | indices
  --kernel K       float (default) | fixed | exact
  --frac-bits F    fractional bits of the fixed kernel, 0..24 (default 8)
  --decimal        write fixed and exact coordinates as decimals instead of
                   exact p/q tokens
  --stats          after a successful run, one line per input geometry on
                   stderr: 'tessellate: line N: path=P vertices=V steiner=S
                   triangles=T' (with --convex also 'pieces=C'), then
                   'peak_rss_kib=K' (the process's peak resident set so far)
  -h, --help       this text

examples:
  echo 'POLYGON((0 0, 2 0, 2 2, 0 2, 0 0))' | clipkit tessellate
  MULTIPOLYGON(((2 0, 0 2, 0 0, 2 0)), ((2 2, 0 2, 2 0, 2 2)))
  echo 'POLYGON((0 0, 2 2, 2 0, 0 2, 0 0))' | clipkit tessellate --fill positive
  MULTIPOLYGON(((1 1, 0 2, 0 0, 1 1)))
  echo 'POLYGON((0 0, 1 0, 0 1, 3 2, 0 0))' | clipkit tessellate --kernel exact
  MULTIPOLYGON(((1 0, 3/5 2/5, 0 0, 1 0)), ((3 2, 0 1, 3/5 2/5, 3 2)))

exit status: 0 ok, 2 bad input or usage (nothing is written to stdout).
)";

enum class OutputFormat { wkt, indices };

struct TessSettings {
  Settings common;
  tess::TessOptions opts;
  bool convex = false;
  bool stats = false;
  OutputFormat format = OutputFormat::wkt;
};

// All rings of a POLYGON or MULTIPOLYGON (exact or the float kernel's fast
// reading), as written (closing points dropped), converted to the kernel.
template <Kernel K, class T>
std::vector<Ring<typename K::FT>> kernel_rings(const K& k, const io::BasicGeometry<T>& g) {
  std::vector<Ring<typename K::FT>> rings;
  for (std::size_t m = 0; m < g.polygons.size(); ++m) {
    const auto& in = g.polygons[m].rings;
    for (std::size_t r = 0; r < in.size(); ++r) {
      Ring<typename K::FT> ring;
      ring.reserve(in[r].size() - 1);
      for (std::size_t i = 0; i + 1 < in[r].size(); ++i)
        ring.push_back(kernel_point(k, in[r][i], [&] {
          return (g.polygons.size() > 1 ? "polygon " + std::to_string(m + 1) + " " : "") + "ring " +
                 std::to_string(r + 1) + " point " + std::to_string(i + 1);
        }));
      rings.push_back(std::move(ring));
    }
  }
  return rings;
}

template <Kernel K>
std::string point_text(const K& k, const Point2<typename K::FT>& p, const Settings& st) {
  return io::format(k, p.x, st.style) + " " + io::format(k, p.y, st.style);
}

// One MULTIPOLYGON of one-ring polygons (index cycles into `vertices`), each ring closed.
template <Kernel K, class Cycles>
std::string wkt_of(const K& k, const std::vector<Point2<typename K::FT>>& vertices,
                   const Cycles& cycles, const Settings& st) {
  if (cycles.empty()) return "MULTIPOLYGON EMPTY\n";
  std::string s = "MULTIPOLYGON(";
  for (std::size_t c = 0; c < cycles.size(); ++c) {
    s += c ? ", ((" : "((";
    const auto& cyc = cycles[c];
    for (std::size_t i = 0; i <= cyc.size(); ++i) {
      if (i) s += ", ";
      s += point_text(k, vertices[cyc[i % cyc.size()]], st);
    }
    s += "))";
  }
  return s + ")\n";
}

template <Kernel K>
std::string vertices_block(const K& k, const std::vector<Point2<typename K::FT>>& vertices,
                           const Settings& st) {
  std::string s = "vertices " + std::to_string(vertices.size()) + "\n";
  for (const auto& p : vertices) s += point_text(k, p, st) + "\n";
  return s;
}

// The output for one input geometry; `stats` gets its --stats line.
template <Kernel K, class T>
std::string tessellate_geometry(const K& k, const io::BasicGeometry<T>& g, const TessSettings& s,
                                std::string& stats) {
  const auto rings = kernel_rings(k, g);
  const auto t = tess::triangulate<K>(std::span<const Ring<typename K::FT>>(rings), s.opts);
  stats = "path=" + std::string(tess::to_string(t.path)) +
          " vertices=" + std::to_string(t.vertices.size()) +
          " steiner=" + std::to_string(t.num_steiner()) +
          " triangles=" + std::to_string(t.triangles.size());
  if (!s.convex) {
    if (s.format == OutputFormat::wkt) return wkt_of(k, t.vertices, t.triangles, s.common);
    std::string out = vertices_block(k, t.vertices, s.common);
    out += "triangles " + std::to_string(t.triangles.size()) + "\n";
    for (const auto& tr : t.triangles)
      out +=
          std::to_string(tr[0]) + " " + std::to_string(tr[1]) + " " + std::to_string(tr[2]) + "\n";
    return out;
  }
  const auto c = tess::convex_partition<K>(t);
  stats += " pieces=" + std::to_string(c.pieces.size());
  if (s.format == OutputFormat::wkt) return wkt_of(k, c.vertices, c.pieces, s.common);
  std::string out = vertices_block(k, c.vertices, s.common);
  out += "pieces " + std::to_string(c.pieces.size()) + "\n";
  for (const auto& piece : c.pieces) {
    out += std::to_string(piece.size());
    for (const std::uint32_t i : piece) out += " " + std::to_string(i);
    out += "\n";
  }
  return out;
}

}  // namespace

int run_tessellate(const std::vector<std::string>& args, std::string& out) {
  const ParsedArgs a = parse_args("tessellate", args,
                                  {{"fill", true},
                                   {"convex", false},
                                   {"delaunay", false},
                                   {"format", true},
                                   {"kernel", true},
                                   {"frac-bits", true},
                                   {"decimal", false},
                                   {"stats", false}});
  if (a.help) {
    out = kTessellateHelp;
    return 0;
  }
  TessSettings s;
  s.common = common_settings(a);
  if (a.has("fill")) {
    const auto f = parse_fill_rule(a.get("fill", ""));
    if (!f)
      throw CliError{"--fill",
                     "unknown fill rule '" + excerpt(a.get("fill", "")) +
                         "' (expected evenodd, nonzero, positive, negative or abs-geq-two)"};
    s.opts.fill = *f;
  }
  s.opts.delaunay = a.flag("delaunay");
  s.convex = a.flag("convex");
  s.stats = a.flag("stats");
  if (a.has("format")) {
    const std::string f = a.get("format", "");
    if (f == "wkt") {
      s.format = OutputFormat::wkt;
    } else if (f == "indices") {
      s.format = OutputFormat::indices;
    } else {
      throw CliError{"--format", "unknown format '" + excerpt(f) + "' (expected wkt or indices)"};
    }
  }
  const std::string text = read_input(input_path("tessellate", a));
  const auto lines = split_lines(text);
  std::string result, stats;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (skip_line(lines[i])) continue;
    const std::string where = input_line_where(i + 1);
    auto tessellate_line = [&](const auto& g) {
      if (g.type != io::GeometryType::polygon && g.type != io::GeometryType::multipolygon)
        throw InvalidInput("expected a POLYGON or a MULTIPOLYGON, got " +
                           std::string(g.empty() ? "" : "a ") + std::string(io::to_string(g.type)) +
                           (g.empty() ? " EMPTY" : ""));
      std::string line_stats;
      result += with_kernel(
          s.common, [&]<Kernel K>(const K& k) { return tessellate_geometry(k, g, s, line_stats); });
      return line_stats;
    };
    try {
      // The float kernel reads doubles directly where that is exact
      // (io::parse_wkt_float); everything else, and every error, the exact way.
      std::optional<io::GeometryD> fast;
      if (s.common.kernel == KernelId::float_kernel) fast = io::parse_wkt_float(lines[i]);
      const std::string line_stats =
          fast ? tessellate_line(*fast) : tessellate_line(io::parse_wkt(lines[i]));
      if (s.stats) stats += "tessellate: " + where + ": " + line_stats + peak_memory_field() + "\n";
    } catch (const InvalidInput& e) {
      throw CliError{where, e.what()};
    }
  }
  out = std::move(result);
  if (!stats.empty()) std::fputs(stats.c_str(), stderr);
  return 0;
}

}  // namespace clipkit::cli
